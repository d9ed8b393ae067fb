"""fuzzyarm: realtime fuzzy PD + gravity control for robot arms.

The heavy lifting is in the compiled module ``fuzzyarm._core`` (C++17/Eigen);
this package adds construction helpers, file formats, tuning, plotting and the
command line. Submodules (``fuzzyarm.models``, ``fuzzyarm.fuzzy``, ``fuzzyarm.control``,
``fuzzyarm.sim``, ``fuzzyarm.tuning``) are imported on first use.
"""

from __future__ import annotations

import importlib

from . import _core

__version__ = _core.__version__
# The `kind` of every ValueError (MemoryError) the C++ core raises: docs/DESIGN.md, "Error kinds".
ErrorKind = _core.ErrorKind
_SUBMODULES = (
    "models",
    "fuzzy",
    "control",
    "sim",
    "metrics",
    "tuning",
    "gains",
    "stats",
    "experiment",
    "claims",
    "verdicts",
    "report",
    "reproduce",
    "plotting",
    "mujoco",
    "cli",
)


def __getattr__(name: str):
    if name in _SUBMODULES:
        return importlib.import_module(f".{name}", __name__)
    raise AttributeError(f"module 'fuzzyarm' has no attribute {name!r}")


__all__ = ["__version__", "ErrorKind", *_SUBMODULES]
