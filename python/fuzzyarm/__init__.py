"""fuzzyarm: realtime fuzzy PD + gravity control for robot arms.

The heavy lifting is in the compiled module ``fuzzyarm._core`` (C++17/Eigen);
this package adds construction helpers, file formats, tuning and plotting (the library:
``fuzzyarm.models``, ``fuzzyarm.fuzzy``, ``fuzzyarm.control``, ``fuzzyarm.sim``,
``fuzzyarm.tuning``, ``fuzzyarm.estimate``...), the paper's experiments
(``fuzzyarm.experiments``, which the library never imports) and the command line. Submodules
are imported on first use.
"""

from __future__ import annotations

import importlib

from . import _core

__version__ = _core.__version__
# The `kind` of every ValueError (MemoryError) the C++ core raises: docs/DESIGN.md, "Error kinds".
ErrorKind = _core.ErrorKind
# The library, then the paper's experiments (which the library never imports), then the CLI.
_SUBMODULES = (
    "models",
    "fuzzy",
    "control",
    "sim",
    "metrics",
    "tuning",
    "estimate",
    "stats",
    "spec",
    "outputs",
    "realtime",
    "experiments",
    "cli",
)
# Old paths of modules that moved, kept for one release (fuzzyarm._deprecated).
_MOVED = (
    "experiment",
    "tracking",
    "industrial",
    "claims",
    "verdicts",
    "report",
    "reproduce",
    "gains",
    "plotting",
    "fuzzyplot",
    "mujoco",
)


def __getattr__(name: str):
    if name in _SUBMODULES or name in _MOVED:
        return importlib.import_module(f".{name}", __name__)
    raise AttributeError(f"module 'fuzzyarm' has no attribute {name!r}")


__all__ = ["__version__", "ErrorKind", *_SUBMODULES]
