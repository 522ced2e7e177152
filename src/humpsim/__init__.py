"""humpsim: speed humps in SUMO, with a quarter-car ride model and ISO 2631 comfort.

Physics (pure functions): :mod:`profiles`, :mod:`vehicles`, :mod:`ride`, :mod:`comfort`,
:mod:`paper`. SUMO layer: :mod:`humpsim.traffic`. Command line: :mod:`humpsim.cli`.
"""

from importlib.metadata import PackageNotFoundError, version

try:
    __version__ = version("humpsim")
except PackageNotFoundError:  # running from a source tree without installing
    __version__ = "0+unknown"

from .compiled import ensure_cache_dir

ensure_cache_dir()  # before any module compiles: numba refuses cache=True it cannot write
