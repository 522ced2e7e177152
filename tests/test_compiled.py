"""Where numba may keep the compiled ride code: humpsim gives it a folder of the temporary
directory only where numba could write neither of its own (else numba refuses to import)."""

import tempfile
from pathlib import Path

from humpsim.compiled import fallback_cache_dir, writable

PACKAGE = Path("/site-packages/humpsim")
HOME = Path("/home/user")


def only(*writable_dirs):
    return lambda path: path in writable_dirs


def test_numba_keeps_its_own_cache_where_it_can_write():
    # the installation's __pycache__ (an editable or user install)
    assert fallback_cache_dir({}, PACKAGE, HOME, only(PACKAGE / "__pycache__")) is None
    # else the user's cache directory, ~/.cache/numba or $XDG_CACHE_HOME/numba
    assert fallback_cache_dir({}, PACKAGE, HOME, only(HOME / ".cache" / "numba")) is None
    xdg = {"XDG_CACHE_HOME": "/var/cache/me"}
    assert fallback_cache_dir(xdg, PACKAGE, HOME, only(Path("/var/cache/me/numba"))) is None
    # a directory the user chose is never replaced
    assert fallback_cache_dir({"NUMBA_CACHE_DIR": "/mine"}, PACKAGE, HOME, only()) is None


def test_read_only_installation_without_a_writable_home_gets_a_temporary_folder():
    chosen = fallback_cache_dir({}, PACKAGE, HOME, only())
    assert chosen is not None and Path(chosen).parent == Path(tempfile.gettempdir())
    # no home at all (no HOME, no password entry): the same
    assert fallback_cache_dir({}, PACKAGE, None, only()) == chosen
    # $XDG_CACHE_HOME set but read-only too
    assert fallback_cache_dir({"XDG_CACHE_HOME": "/ro"}, PACKAGE, HOME, only()) == chosen


def test_writable_looks_at_the_nearest_existing_folder(tmp_path):
    assert writable(tmp_path / "not" / "yet")  # would be created inside tmp_path
    (tmp_path / "file").write_text("")
    assert not writable(tmp_path / "file" / "below")  # a file is in the way
