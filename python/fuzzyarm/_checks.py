"""Argument checks of the Python layer, before a value reaches the compiled module.

Each raises TypeError (wrong kind) or ValueError (wrong value or shape) naming the argument and
what it got, so that no pybind11 cast message ("incompatible function arguments") reaches a
user. Numbers may be Python or numpy scalars or 0-d arrays.
"""

from __future__ import annotations

from typing import Any, Union

import numpy as np

from . import _core

ArmModel = Union[_core.Arm2, _core.Arm6, _core.Arm7, _core.ArmAny]
# The joint counts compiled as fixed sizes (the fast paths), and their arm classes; every other
# count from 1 to MAX_JOINTS runs through the run-time-sized classes (ArmAny, PIDAny, ...).
BOUND_DOFS: tuple[int, ...] = tuple(_core.BOUND_DOFS)
MAX_JOINTS: int = int(_core.MAX_JOINTS)
ARM_CLASSES: dict[int, Any] = {n: getattr(_core, f"Arm{n}") for n in BOUND_DOFS}
ALL_ARM_CLASSES: tuple = (*ARM_CLASSES.values(), _core.ArmAny)
JOINTS_TEXT = f"1 to {MAX_JOINTS}"


def suffix(n: int, what: str = "an arm") -> str:
    """The compiled classes' suffix for ``n`` joints: ``"6"`` (Arm6) for a fixed count, ``"Any"``
    (ArmAny) for any other count from 1 to MAX_JOINTS; ValueError naming ``what`` beyond."""
    if isinstance(n, (bool, np.bool_)) or not isinstance(n, (int, np.integer)) or not 1 <= n <= MAX_JOINTS:
        raise ValueError(f"{what} has {n!r} joints; an arm has {JOINTS_TEXT} joints")
    return str(int(n)) if int(n) in BOUND_DOFS else "Any"


def suffix_of(arm: Any, name: str = "arm") -> str:
    """The compiled classes' suffix for an arm model: its class's (an ArmAny of 6 joints, made
    with ``_core`` directly, takes the *Any controllers and simulator, not the 6-joint ones)."""
    n = dof_of(arm, name)
    return "Any" if isinstance(arm, _core.ArmAny) else str(n)


def arm_class(n: int, what: str = "an arm") -> Any:
    """The arm class for ``n`` joints (Arm2, Arm6, Arm7, or ArmAny)."""
    return getattr(_core, f"Arm{suffix(n, what)}")


def dof_of(arm: Any, name: str = "arm") -> int:
    """The joint count of an arm model; TypeError naming ``name`` for anything else."""
    if not isinstance(arm, ALL_ARM_CLASSES):
        names = "fuzzyarm.models." + ", ".join(f"Arm{n}" for n in BOUND_DOFS) + " or ArmAny"
        raise TypeError(
            f"{name} must be an arm model ({names}, e.g. models.pelican()), got {type(arm).__name__}"
        )
    model: Any = arm  # isinstance against a tuple of Any narrows to object
    return int(model.dof)


def number(x: Any, name: str) -> float:
    """A real number (bool, str and arrays of more than one value are not)."""
    if isinstance(x, (bool, np.bool_, str, bytes)) or np.ndim(x) != 0:
        raise TypeError(f"{name} must be a number, got {x!r}")
    try:
        return float(x)
    except (TypeError, ValueError):
        raise TypeError(f"{name} must be a number, got {x!r}") from None


def integer(x: Any, name: str, minimum: int | None = None) -> int:
    """An integer (int, numpy integer or 0-d integer array; not bool or float), at least ``minimum``."""
    if isinstance(x, np.ndarray) and x.ndim == 0:
        x = x[()]
    if isinstance(x, (bool, np.bool_)) or not isinstance(x, (int, np.integer)):
        raise TypeError(f"{name} must be an integer, got {x!r}")
    if minimum is not None and x < minimum:
        raise ValueError(f"{name} must be >= {minimum}, got {x}")
    return int(x)


def vector(x: Any, name: str, n: int | None = None, scalar: bool = False, empty: bool = False) -> np.ndarray:
    """A float vector of shape ``(n,)`` (any length when ``n`` is None, 0 only with ``empty``);
    with ``scalar``, one number stands for every entry."""
    if x is None or isinstance(x, (str, bytes)):
        raise TypeError(f"{name} must be a sequence of numbers, got {x!r}")
    try:
        v = np.asarray(x, dtype=float)
    except (TypeError, ValueError):
        raise TypeError(f"{name} must be a sequence of numbers, got {x!r}") from None
    if v.ndim == 0 and scalar and n is not None:
        return np.full(n, float(v))
    if v.ndim != 1 or (n is not None and v.shape[0] != n) or (v.shape[0] == 0 and not empty):
        expected = f"({n},)" if n is not None else "(n,)"
        raise ValueError(f"{name} has shape {v.shape}; expected {expected}")
    return v


def floats(x: Any, name: str) -> np.ndarray:
    """Numbers as a float array of any shape (the compiled side checks the shape and names it)."""
    if x is None or isinstance(x, (str, bytes)):
        raise TypeError(f"{name} must be numbers, got {x!r}")
    try:
        return np.asarray(x, dtype=float)
    except (TypeError, ValueError):
        raise TypeError(f"{name} must be numbers, got {x!r}") from None


def with_context(err: ValueError, message: str) -> ValueError:
    """A ValueError with ``message`` that keeps ``err``'s ``kind`` (a :class:`fuzzyarm.ErrorKind`,
    set on every error the C++ core raises), for code that adds where an error came from."""
    out = ValueError(message)
    kind = getattr(err, "kind", None)
    if kind is not None:
        out.kind = kind  # type: ignore[attr-defined]
    return out
