"""Result directories: written whole or not at all, replaced only when humpsim wrote them.

Results are written into a temporary sibling of the output directory and moved into place
only when complete (:func:`new_result_dir`), so an interrupted or failed command never leaves
a directory that looks finished, and an existing result is replaced only by a complete one.
Every directory humpsim writes holds a marker file (:data:`MARKER`) naming the process that
wrote it: ``--overwrite`` replaces only such a directory (:func:`check_result_dir`), and a
later command removes the leftovers of a killed one (:func:`recover_leftovers`). Used by
``humpsim run`` and ``humpsim calibrate``.
"""

from __future__ import annotations

import json
import os
import shutil
import socket
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

from . import __version__
from .filemodes import usual_mkdtemp

MARKER = ".humpsim-output"
"""The file in every directory humpsim writes results into: JSON with the writing process's
``pid`` and ``host``."""

PREVIOUS = ".humpsim-previous"
"""Where a replaced result waits, inside the new one, while the new one moves into place."""


def check_result_dir(out_dir: str | Path, overwrite: bool) -> None:
    """Clear away a killed command's leftovers at ``out_dir``, then raise ValueError (one line)
    unless ``out_dir`` may be written: new, empty, or (with ``overwrite``) humpsim's own."""
    out_dir = Path(out_dir)
    recover_leftovers(out_dir)
    if out_dir.exists() and not out_dir.is_dir():
        raise ValueError(f"{out_dir}: exists and is not a directory (choose another --out)")
    if out_dir.exists() and any(out_dir.iterdir()):
        if not overwrite:
            raise ValueError(
                f"{out_dir}: exists and is not empty (choose another --out or pass --overwrite)"
            )
        if not (out_dir / MARKER).is_file():
            raise ValueError(
                f"{out_dir}: not a humpsim result directory (no {MARKER} in it); "
                "--overwrite replaces only those: choose another --out"
            )


@contextmanager
def new_result_dir(out_dir: str | Path) -> Iterator[Path]:
    """A marked temporary sibling of ``out_dir`` to write into; moved to ``out_dir`` (an old
    result replaced only now) when the block ends, deleted if it raises."""
    out_dir = Path(out_dir)
    out_dir.parent.mkdir(parents=True, exist_ok=True)
    work = usual_mkdtemp(f".{out_dir.name}.partial-", out_dir.parent)
    try:
        write_marker(work)
        yield work
        replace_dir(work, out_dir)
    except BaseException:
        shutil.rmtree(work, ignore_errors=True)
        raise


def write_marker(directory):
    owner = {"pid": os.getpid(), "host": socket.gethostname(), "humpsim_version": __version__}
    (directory / MARKER).write_text(json.dumps(owner) + "\n")


def stale(directory) -> bool:
    """Whether ``directory`` was written by a humpsim process of this host that is no longer
    running (its marker names it). Anything else (no marker, another host, a live process)
    is not demonstrably a leftover and is left alone."""
    try:
        owner = json.loads((directory / MARKER).read_text())
        pid, host = int(owner["pid"]), owner["host"]
    except (OSError, ValueError, KeyError, TypeError):
        return False
    if host != socket.gethostname() or pid == os.getpid():
        return False
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return True
    except PermissionError:  # alive, another user's
        return False
    return False


def recover_leftovers(out_dir: str | Path) -> None:
    """Undo what a killed run into ``out_dir`` left behind: a result it was replacing is put
    back if ``out_dir`` went missing (a kill between the two renames of
    :func:`replace_dir`), else deleted; its unfinished ``.partial-`` directories are
    deleted. Only directories whose marker names a dead process of this host are touched."""
    out_dir = Path(out_dir)
    if not out_dir.parent.is_dir():
        return
    for partial in sorted(out_dir.parent.glob(f".{out_dir.name}.partial-*")):
        if not (partial.is_dir() and stale(partial)):
            continue
        previous = partial / PREVIOUS
        if previous.is_dir() and not out_dir.exists():
            previous.rename(out_dir)
        shutil.rmtree(partial, ignore_errors=True)
    if (out_dir / PREVIOUS).is_dir() and stale(out_dir):
        shutil.rmtree(out_dir / PREVIOUS, ignore_errors=True)


def replace_dir(new, target):
    """Move the finished ``new`` directory to ``target``, replacing an old one only now.
    The old one first moves inside ``new``, so that at every instant one of the two names
    holds it and a kill leaves something :func:`recover_leftovers` can put right."""
    if target.exists():
        target.rename(new / PREVIOUS)
        try:
            new.rename(target)
        except BaseException:
            (new / PREVIOUS).rename(target)  # the caller deletes ``new``: not the old result
            raise
        shutil.rmtree(target / PREVIOUS, ignore_errors=True)
    else:
        new.rename(target)
