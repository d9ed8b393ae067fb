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

Parameters have one path: each C++ ``Params`` struct is bound as ``<Class><N>.Params`` (e.g.
``_core.control.PDGravity2.Params``) from the single field table of the bindings: typed
properties with the C++ defaults, ``to_dict()`` / ``from_dict()``, ``fields``, ``docs`` and
``choices`` (enumeration names, from C++). ``Params.for_arm(arm, **fields)`` gives the
documented defaults for an arm (only FuzzyPDGravity's theta depends on it). A controller takes
a Params object (used whole) or keyword parameters (over the arm's defaults);
``controller.params`` is the dict, ``controller.parameters`` the object. The controller's name
(``pid``...) is its class's ``name`` attribute; :class:`fuzzyarm.spec.ControllerSpec` pairs it
with parameters and a label.
"""

from __future__ import annotations

from typing import Any, Callable

import numpy as np

from . import _core
from .spec import ControllerSpec

_cc = _core.control

__all__ = [
    "PID",
    "PDGravity",
    "ComputedTorque",
    "ModifiedPDGravity",
    "FuzzyPDGravity",
    "CONTROLLERS",
    "make",
    "to_spec",
    "from_spec",
    "params_class",
    "default_params",
    "ControllerSpec",
    "DISCRETIZATIONS",
    "RULE_BASES",
    "INERTIA_ESTIMATES",
    "TUNING_MODES",
    "boundary_derivative_coefficients",
    "boundary_derivative_response",
]

# Enumeration names, as the C++ bindings spell them.
DISCRETIZATIONS: tuple = tuple(_cc.DISCRETIZATIONS)
RULE_BASES: tuple = tuple(_cc.RULE_BASES)
INERTIA_ESTIMATES: tuple = tuple(_cc.INERTIA_ESTIMATES)
TUNING_MODES: tuple = tuple(_cc.TUNING_MODES)

_BASES = ("PID", "PDGravity", "ComputedTorque", "ModifiedPDGravity", "FuzzyPDGravity")
# controller name (the bound class's `name`) -> class name without its joint count
_BASE_OF_NAME = {getattr(_cc, f"{base}2").name: base for base in _BASES}


def _cls(base: str, arm: Any):
    dof = int(arm.dof)
    try:
        return getattr(_cc, f"{base}{dof}")
    except AttributeError:
        raise ValueError(f"{base} is bound for 2 and 6 joints only; the arm has {dof}") from None


def _base_of(name: str) -> str:
    try:
        return _BASE_OF_NAME[name]
    except (KeyError, TypeError):
        raise ValueError(f"unknown controller {name!r}; choose one of {', '.join(_BASE_OF_NAME)}") from None


def params_class(name: str, arm):
    """The bound Params class of the controller ``name`` for ``arm``'s number of joints."""
    return _cls(_base_of(name), arm).Params


def default_params(name: str, arm, validate: bool = True, **fixed) -> dict:
    """The full parameter dict of ``name`` for ``arm``: the documented defaults with ``fixed``
    over them, read from the Params class (no controller is built). Names and types are checked
    always; values too with ``validate`` (ValueError naming the first bad field, as
    :func:`make` would raise)."""
    params = params_class(name, arm).for_arm(arm, **fixed)
    if validate:
        params.validate(arm)
    return params.to_dict()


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
    1 + gamma ``|s|``)), ``literal`` (alpha = s exactly as eq. 30 prints it; it vanishes at the
    target and flips sign with e, so it is not the default), or ``off``.
    theta defaults to 5 % of each joint's torque limit.
    """
    return _cls("FuzzyPDGravity", arm)(arm, params, fuzzy_system)


CONTROLLERS: dict[str, Callable[..., Any]] = {
    _cc.PID2.name: PID,
    _cc.PDGravity2.name: PDGravity,
    _cc.ComputedTorque2.name: ComputedTorque,
    _cc.ModifiedPDGravity2.name: ModifiedPDGravity,
    _cc.FuzzyPDGravity2.name: FuzzyPDGravity,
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
    """``{"controller": name, "params": {...}}``: JSON-serializable (:class:`ControllerSpec`'s form)."""
    return ControllerSpec.of(controller).to_dict()


def from_spec(spec: dict, arm):
    """Inverse of :func:`to_spec` for the given arm model. A spec that is not a dict, lacks
    ``controller`` or has ``params`` that are not a dict of named values is a ValueError /
    TypeError naming what is wrong (never a KeyError)."""
    return ControllerSpec.from_dict(spec).build(arm)


def boundary_derivative_coefficients(Kf: float, A: float, Ts: float, method: str = "tustin"):
    """((b0, b1), (1, a1)) of the discretized eq. 24, H(s) = Kf s / (100 s + A)."""
    return _cc.boundary_derivative_coefficients(Kf, A, Ts, method)


def boundary_derivative_response(e, Kf: float, A: float, Ts: float, method: str = "tustin") -> np.ndarray:
    """The discretized eq. 24 applied to the samples ``e`` (shape (n,)), zero initial state."""
    return np.asarray(_cc.boundary_derivative_response(np.asarray(e, dtype=float), Kf, A, Ts, method))
