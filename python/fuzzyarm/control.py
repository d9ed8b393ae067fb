"""Controllers: thin factories over the C++ classes in ``fuzzyarm._core.control``.

Every controller takes the *controller's own* arm model (which may differ from the
simulated plant) and keyword parameters; ``controller.params`` gives them back as a
JSON-serializable dict. Error sign: ``e = q_d - q`` (the paper's eq. 11 writes
``q - q_d``, which with positive gains would be positive feedback).

``update(q, qd, q_d, qd_d=None, qdd_d=None)`` returns the torque as a numpy array of shape
``(dof,)``; it never returns a non-finite torque: a NaN/inf measurement or reference makes
it hold the last valid torque (zero before any) and set ``status["fault"]``; after
``max_hold_cycles`` (default 10) bad samples in a row it outputs zero and latches the
fault until ``reset()``. A finite but implausible measurement (beyond ``max_position``,
``max_velocity`` or the per-sample changes ``max_position_step``, ``max_velocity_step``;
defaults 100 rad, 1000 rad/s, ``max_velocity * Ts``, 2000 rad/s) is a bad sample too, and
``status["implausible"]`` names the checks that fired. Torques are saturated at the arm's torque limits (documented
clamping; ``status["saturated_mask"]`` says which joints).
"""
from __future__ import annotations

from typing import Any, Callable

import numpy as np

from . import _core

_cc = _core.control

__all__ = [
    "PID", "PDGravity", "ComputedTorque", "ModifiedPDGravity", "FuzzyPDGravity",
    "CONTROLLERS", "make", "to_spec", "from_spec", "boundary_derivative_coefficients",
    "boundary_derivative_response",
]


def _cls(base: str, arm: Any):
    dof = int(arm.dof)
    try:
        return getattr(_cc, f"{base}{dof}")
    except AttributeError:
        raise ValueError(f"{base} is bound for 2 and 6 joints only; the arm has {dof}") from None


def PID(arm, **params):
    """Independent-joint PID of eq. 12, derivative through the boundary filter of eq. 24.

    Defaults: Kp = 30 N m/rad, Ki = 20 N m/(rad s), Kv = 5 N m s/rad on every joint (our
    choice, stable on the Pelican); conditional-integration anti-windup.
    """
    return _cls("PID", arm)(arm, params)


def PDGravity(arm, **params):
    """PD + gravity (Takegaki and Arimoto): tau = Kp e + Kv (qd_d - qd) + G^(q).

    Defaults for the Pelican: Kp = diag(30, 30), Kv = diag(7, 3) (Kelly, Santibanez and
    Loria's example).
    """
    return _cls("PDGravity", arm)(arm, params)


def ComputedTorque(arm, **params):
    """Computed torque, eq. 13: tau = M^(q)(qdd_d + Kv de + Kp e) + N^(q, qd).

    Gains in acceleration units; defaults Kp = 100, Kv = 20 (critically damped at 10 rad/s).
    """
    return _cls("ComputedTorque", arm)(arm, params)


def ModifiedPDGravity(arm, **params):
    """The paper's modified PD + gravity (eqs. 24-25): tau = Kp e + Kv de_f + G^(q), with
    de_f = Kf s / (100 s + A) e, A = Kf = 20000 by default (Tustin)."""
    return _cls("ModifiedPDGravity", arm)(arm, params)


def FuzzyPDGravity(arm, fuzzy_system=None, **params):
    """The paper's proposed controller (eq. 26) with online tuning (eq. 30).

    tau = theta F(.) + M^(q)(qdd_d + alpha Kp e + alpha Kv de_f) + G^(q).
    ``rule_base="7"`` (default, the abstract's 7 rules on s = de_f + lambda e) or ``"49"``
    (the 49-rule PD table on (e/E, de_f/dE)); any 1- or 2-input fuzzy system can be given
    as ``fuzzy_system``. ``tuning_mode``: ``bounded`` (default, alpha = min(alpha_max,
    1 + gamma |s|)), ``literal`` (alpha = s exactly as eq. 30 prints it; it vanishes at the
    target and flips sign with e, so it is not the default), or ``off``.
    theta defaults to 5 % of each joint's torque limit.
    """
    return _cls("FuzzyPDGravity", arm)(arm, params, fuzzy_system)


CONTROLLERS: dict[str, Callable[..., Any]] = {
    "pid": PID,
    "pd-gravity": PDGravity,
    "computed-torque": ComputedTorque,
    "modified-pd-gravity": ModifiedPDGravity,
    "fuzzy-pd-gravity": FuzzyPDGravity,
}
_NAME_OF_CLASS = {
    "PID": "pid", "PDGravity": "pd-gravity", "ComputedTorque": "computed-torque",
    "ModifiedPDGravity": "modified-pd-gravity", "FuzzyPDGravity": "fuzzy-pd-gravity",
}


def make(name: str, arm, **params):
    """A controller by its command-line name (``pid``, ``pd-gravity``, ``computed-torque``,
    ``modified-pd-gravity``, ``fuzzy-pd-gravity``)."""
    try:
        factory = CONTROLLERS[name]
    except KeyError:
        raise ValueError(f"unknown controller {name!r}; choose one of {', '.join(CONTROLLERS)}") from None
    return factory(arm, **params)


def to_spec(controller) -> dict:
    """``{"controller": name, "params": {...}}``: JSON-serializable."""
    cls = type(controller).__name__.rstrip("0123456789")
    return {"controller": _NAME_OF_CLASS[cls], "params": controller.params}


def from_spec(spec: dict, arm):
    """Inverse of :func:`to_spec` for the given arm model. A spec that is not a dict, lacks
    ``controller`` or has ``params`` that are not a dict of named values is a ValueError /
    TypeError naming what is wrong (never a KeyError)."""
    if not isinstance(spec, dict):
        raise TypeError(f"a controller spec is a dict {{'controller': name, 'params': {{...}}}}, got {type(spec).__name__}")
    if "controller" not in spec:
        raise ValueError(f"controller spec has no 'controller' key (the controller's name); keys: {sorted(spec)}")
    params = spec.get("params", {})
    if not isinstance(params, dict) or not all(isinstance(k, str) for k in params):
        raise TypeError(f"controller spec 'params' must be a dict of named values, got {type(params).__name__}")
    if not isinstance(spec["controller"], str):
        raise TypeError(f"controller spec 'controller' must be a name, got {spec['controller']!r}")
    return make(spec["controller"], arm, **params)


def boundary_derivative_coefficients(Kf: float, A: float, Ts: float, method: str = "tustin"):
    """((b0, b1), (1, a1)) of the discretized eq. 24, H(s) = Kf s / (100 s + A)."""
    return _cc.boundary_derivative_coefficients(Kf, A, Ts, method)


def boundary_derivative_response(e, Kf: float, A: float, Ts: float, method: str = "tustin") -> np.ndarray:
    """The discretized eq. 24 applied to the samples ``e`` (shape (n,)), zero initial state."""
    return np.asarray(_cc.boundary_derivative_response(np.asarray(e, dtype=float), Kf, A, Ts, method))
