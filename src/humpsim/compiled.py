"""Where numba keeps the ride solver's compiled code (:mod:`humpsim.ride`, ``cache=True``).

numba writes it beside the source, in the package's ``__pycache__``, else in the user's cache
directory (``$XDG_CACHE_HOME/numba`` or ``~/.cache/numba``), and refuses to import a
``cache=True`` function at all when it can write neither ("no locator available"): an
installation on a read-only file system run by a user without a writable home, as in a
container. humpsim then points numba at a folder of the temporary directory, so that the
code is still compiled once and reused (numba documentation, "Cache Sharing" and
NUMBA_CACHE_DIR).
"""

from __future__ import annotations

import os
import sys
import tempfile
from collections.abc import Callable, Mapping
from pathlib import Path


def writable(path: Path) -> bool:
    """Whether a directory can be written or created at ``path``: its nearest existing
    ancestor (itself included) is a directory this process may write to."""
    for candidate in (path, *path.parents):
        if candidate.exists():
            return candidate.is_dir() and os.access(candidate, os.W_OK)
    return False


def fallback_cache_dir(
    environ: Mapping[str, str],
    package_dir: Path,
    home: Path | None,
    can_write: Callable[[Path], bool] = writable,
) -> str | None:
    """The NUMBA_CACHE_DIR humpsim has to give numba, or None where numba can cache by itself
    (``environ`` sets NUMBA_CACHE_DIR, or ``package_dir``'s ``__pycache__`` or the user's
    cache directory under ``home`` can be written)."""
    if environ.get("NUMBA_CACHE_DIR"):
        return None
    user_cache = Path(environ["XDG_CACHE_HOME"]) if environ.get("XDG_CACHE_HOME") else None
    if user_cache is None and home is not None:
        user_cache = home / ".cache"
    if can_write(package_dir / "__pycache__"):
        return None
    if user_cache is not None and can_write(user_cache / "numba"):
        return None
    user = os.getuid() if hasattr(os, "getuid") else environ.get("USERNAME", "user")  # Windows
    return str(Path(tempfile.gettempdir()) / f"humpsim-numba-{user}")


def ensure_cache_dir() -> None:
    """Give numba a cache directory if it has none it can write (:func:`fallback_cache_dir`);
    also when numba is loaded already, whose configuration is read at its import."""
    try:
        home: Path | None = Path.home()
    except (RuntimeError, KeyError):  # no HOME and no password entry
        home = None
    directory = fallback_cache_dir(os.environ, Path(__file__).parent, home)
    if directory is None:
        return
    os.environ["NUMBA_CACHE_DIR"] = directory
    if "numba" in sys.modules:
        sys.modules["numba"].config.CACHE_DIR = directory
