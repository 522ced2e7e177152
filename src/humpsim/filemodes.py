"""Directories humpsim creates for results get the modes any other program's would: what the
user's umask allows (typically 0o755), not the owner-only 0o700 of :func:`tempfile.mkdtemp`,
so that colleagues who may read the user's files may read the results too."""

from __future__ import annotations

import os
import tempfile
from pathlib import Path


def current_umask() -> int:
    """The process's umask, read without changing it where Linux says it (``/proc/self/status``,
    kernel 4.7 and later; setting and restoring it would race other threads' file creation),
    else by setting and restoring it."""
    try:
        with open("/proc/self/status", encoding="ascii") as status:
            for line in status:
                if line.startswith("Umask:"):
                    return int(line.split()[1], 8)
    except (OSError, ValueError):
        pass
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


def usual_mkdtemp(prefix: str, dir: str | Path) -> Path:
    """:func:`tempfile.mkdtemp` (a new, uniquely named directory in ``dir``), then given the
    mode ``mkdir`` would have given it (0o777 less the umask)."""
    path = Path(tempfile.mkdtemp(prefix=prefix, dir=dir))
    os.chmod(path, 0o777 & ~current_umask())
    return path
