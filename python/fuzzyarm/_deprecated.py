"""Old import paths that keep working for one release (0.2), each with a DeprecationWarning.

The modules of the paper's experiments moved into :mod:`fuzzyarm.experiments` (the library
never imports them); the CHANGELOG lists every old path and its new one.
"""

from __future__ import annotations

import importlib
import sys
import warnings

# old module path -> new module path
MOVED_MODULES = {
    "fuzzyarm.experiment": "fuzzyarm.experiments.steps",
    "fuzzyarm.tracking": "fuzzyarm.experiments.tracking",
    "fuzzyarm.industrial": "fuzzyarm.experiments.industrial",
    "fuzzyarm.claims": "fuzzyarm.experiments.claims",
    "fuzzyarm.report": "fuzzyarm.experiments.report",
    "fuzzyarm.reproduce": "fuzzyarm.experiments.reproduce",
    "fuzzyarm.gains": "fuzzyarm.experiments.gains",
    "fuzzyarm.plotting": "fuzzyarm.experiments.figures",
    "fuzzyarm.fuzzyplot": "fuzzyarm.fuzzy.plots",
    "fuzzyarm.mujoco": "fuzzyarm.sim.mujoco",
}
REMOVED_IN = "0.3"


def warn_moved(old: str, new: str, stacklevel: int = 3) -> None:
    """Warns that ``old`` is now ``new`` (a DeprecationWarning naming both)."""
    warnings.warn(
        f"{old} is deprecated and will be removed in fuzzyarm {REMOVED_IN}; use {new}",
        DeprecationWarning,
        stacklevel=stacklevel,
    )


def alias(old: str) -> None:
    """Makes the module ``old`` (being imported) the module it moved to, with a warning."""
    new = MOVED_MODULES[old]
    warn_moved(old, new, stacklevel=4)
    sys.modules[old] = importlib.import_module(new)
