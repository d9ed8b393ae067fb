"""Controllers: classes over the C++ ones in ``fuzzyarm._core.control``.

Every controller takes the *controller's own* arm model (which may differ from the
simulated plant) and keyword parameters; ``controller.params`` gives them back as a
JSON-serializable dict. ``PDGravity(arm, Kp=50)`` returns the compiled class for the arm's
joint count (``_core.control.PDGravity2`` or ``PDGravity6``), a virtual subclass of
:class:`PDGravity` and :class:`Controller`. Error sign: ``e = q_d - q`` (the paper's eq. 11
writes ``q - q_d``, which with positive gains would be positive feedback).

``update(q, qd, q_d, qd_d=None, qdd_d=None)`` returns the torque as a numpy array of shape
``(dof,)``; it never returns a non-finite torque: a NaN/inf measurement or reference makes
it hold the last valid torque (zero before any) and set ``status["fault"]``; after
``max_hold_cycles`` (default 10) bad samples in a row it outputs zero and latches the
fault until ``reset()``. A finite but implausible measurement (beyond ``max_position``,
``max_velocity`` or the per-sample changes ``max_position_step``, ``max_velocity_step``;
defaults 100 rad, 1000 rad/s, ``max_velocity * Ts``, 2000 rad/s) is a bad sample too, and
``status["implausible"]`` names the checks that fired. Torques are saturated at the arm's
torque limits (documented clamping; ``status["saturated_mask"]`` says which joints).

``controller.status`` is a new dict on each read, about the last ``update`` (all zero/false
before the first one and after ``reset()``):

``saturated_mask`` : int
    Bit ``i`` set: joint ``i``'s torque was clamped at its limit.
``saturated_joints`` : int
    How many joints were clamped (the bits set in ``saturated_mask``).
``fuzzy_no_rule`` : int
    Joints whose fuzzy system fired no rule (their fuzzy torque is the output's default);
    always 0 for the controllers without a fuzzy system.
``fault`` : bool
    This sample was rejected (non-finite or implausible input, or non-finite result): the
    torque is the last valid one, or zero once latched.
``fault_latched`` : bool
    ``max_hold_cycles`` bad samples in a row: zero torque until ``reset()``.
``consecutive_bad_samples`` : int
    Bad samples in a row up to this one (0 after a good one).
``implausible`` : list of str
    The plausibility checks that rejected this sample, among ``"position"``, ``"velocity"``,
    ``"position_step"`` and ``"velocity_step"`` (empty: none).
``implausible_joint`` : int
    The first joint that failed a plausibility check (-1: none).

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

import abc
import inspect
import keyword
import re
import textwrap
from collections.abc import Sequence
from typing import Any, Callable, ClassVar, TypeVar

import numpy as np
from numpy.typing import ArrayLike

from . import _checks, _core
from .models import Arm
from .spec import ControllerSpec

_cc = _core.control

__all__ = [
    "Controller",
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
    return getattr(_cc, f"{base}{_checks.suffix_of(arm)}")


def _base_of(name: str) -> str:
    try:
        return _BASE_OF_NAME[name]
    except (KeyError, TypeError):
        raise ValueError(f"unknown controller {name!r}; choose one of {', '.join(_BASE_OF_NAME)}") from None


def params_class(name: str, arm):
    """The bound Params class of the controller ``name`` for ``arm``'s number of joints.

    Parameters
    ----------
    name : str
        The controller's name (``pid``, ``pd-gravity``, ``computed-torque``,
        ``modified-pd-gravity``, ``fuzzy-pd-gravity``).
    arm : fuzzyarm.models.Arm
        The arm model; only its number of joints matters.

    Returns
    -------
    type
        The class ``<Class><N>.Params`` of ``fuzzyarm._core.control``, e.g.
        :class:`fuzzyarm._core.control.PID2.Params` for ``pid`` and a two-joint arm.

    Raises
    ------
    ValueError
        An unknown controller name.
    TypeError
        ``arm`` is not an arm model.
    """
    return _cls(_base_of(name), arm).Params


def default_params(name: str, arm, validate: bool = True, **fixed) -> dict:
    """The full parameter dict of ``name`` for ``arm``: the documented defaults with ``fixed``
    over them, read from the Params class (no controller is built).

    Names and types are checked always; values too with ``validate`` (ValueError naming the
    first bad field, as :func:`make` would raise).

    Parameters
    ----------
    name : str
        The controller's name (``pid``, ``pd-gravity``...), as in :func:`make`.
    arm : fuzzyarm.models.Arm
        The controller's arm model (FuzzyPDGravity's default theta depends on it).
    validate : bool, optional
        Check the values too, as the controller's constructor does. Default: ``True``.
    **fixed : dict
        Parameters by name, over the defaults.

    Returns
    -------
    dict
        Every parameter of the controller by name, JSON-serializable (a per-joint parameter as a
        list, one value per joint).

    Raises
    ------
    ValueError
        An unknown controller or parameter name, a value of the wrong type, or (with
        ``validate``) a bad value.
    TypeError
        ``arm`` is not an arm model.
    """
    params = params_class(name, arm).for_arm(arm, **fixed)
    if validate:
        params.validate(arm)
    return params.to_dict()


_C = TypeVar("_C", bound="Controller")


class Controller(abc.ABC):
    """Any fuzzyarm controller: the base of :class:`PID`, :class:`PDGravity`,
    :class:`ComputedTorque`, :class:`ModifiedPDGravity` and :class:`FuzzyPDGravity`.

    Calling one of those classes returns the compiled class for the arm's joint count
    (``fuzzyarm._core.control.PDGravity2`` or ``PDGravity6``...), registered as its virtual
    subclass, so ``isinstance(c, control.PDGravity)`` and ``isinstance(c, control.Controller)``
    hold for either. The members below are the compiled classes' (declared here for ``help()``
    and type checkers, which see this class's methods).

    Parameters
    ----------
    arm : fuzzyarm.models.Arm
        The controller's own arm model (it may differ from the simulated plant).
    **params : dict
        The controller's parameters by keyword, over the arm's defaults (each subclass documents
        its own).

    Raises
    ------
    TypeError
        ``Controller`` itself is abstract: build one of its subclasses.
    """

    #: The controller's name in specs and on the command line (``pid``, ``pd-gravity``...).
    name: ClassVar[str]
    _base: ClassVar[str]  # the compiled class's name without its joint count
    _arm_defaults: ClassVar[frozenset] = frozenset()  # parameters whose default None means the arm's

    # Typed as returning the class called (the compiled instance is its virtual subclass).
    def __new__(cls: type[_C], arm: Arm, **params: Any) -> _C:
        return cls._build(arm, params)

    @classmethod
    def _build(cls, arm: Arm, params: dict, *extra: Any) -> Any:
        if "_base" not in vars(cls):
            raise TypeError(f"{cls.__name__} is abstract; build one of {', '.join(_BASES)}")
        # None is the documented "default for the arm" of those parameters; the C++ side knows it.
        given = {k: v for k, v in params.items() if not (v is None and k in cls._arm_defaults)}
        return _cls(cls._base, arm)(arm, given, *extra)

    def update(
        self,
        q: ArrayLike,
        qd: ArrayLike,
        q_d: ArrayLike,
        qd_d: ArrayLike | None = None,
        qdd_d: ArrayLike | None = None,
    ) -> np.ndarray:
        """One control step: the torque, shape ``(dof,)``, for the measured state and the reference.

        Parameters
        ----------
        q, qd : list of float or numpy.ndarray
            Measured joint positions [rad] and velocities [rad/s], shape ``(dof,)``.
        q_d, qd_d, qdd_d : list of float or numpy.ndarray
            Desired position [rad], velocity [rad/s] and acceleration [rad/s^2], shape ``(dof,)``;
            ``qd_d`` and ``qdd_d`` may be ``None`` (the default): zero.

        Returns
        -------
        numpy.ndarray
            The torque [N m], shape ``(dof,)``, saturated at the arm's limits; never non-finite.
        """
        raise NotImplementedError  # never called: the compiled classes implement it

    def reset(self, q: ArrayLike | None = None, qd: ArrayLike | None = None) -> None:
        """Clears the internal states and a latched fault.

        Parameters
        ----------
        q, qd : list of float or numpy.ndarray or None
            The arm's state at the restart, shape ``(dof,)`` (``qd`` defaults to zero; ``qd``
            without ``q`` is a ValueError): the first update is checked for a step against it.
            Neither: the controller forgets the arm's state.
        """
        raise NotImplementedError  # never called: the compiled classes implement it

    @property
    def status(self) -> dict[str, Any]:
        """What the last update did besides its torque: the dict described in :mod:`fuzzyarm.control`."""
        raise NotImplementedError  # never called: the compiled classes implement it

    @property
    def params(self) -> dict[str, Any]:
        """The parameters as a JSON-serializable dict (accepted back as keyword arguments)."""
        raise NotImplementedError  # never called: the compiled classes implement it

    @property
    def parameters(self) -> Any:
        """The parameters as the compiled class's ``Params`` object (a copy)."""
        raise NotImplementedError  # never called: the compiled classes implement it

    @property
    def torque_limits(self) -> np.ndarray:
        """The torque limits [N m] the output is saturated at, shape ``(dof,)``."""
        raise NotImplementedError  # never called: the compiled classes implement it

    @property
    def sample_time(self) -> float:
        """The sample time ``Ts`` [s]."""
        raise NotImplementedError  # never called: the compiled classes implement it

    @property
    def dof(self) -> int:
        """The number of joints."""
        raise NotImplementedError  # never called: the compiled classes implement it

    def copy(self) -> Controller:
        """An independent copy (same parameters and state).

        Returns
        -------
        fuzzyarm.control.Controller
            A new controller of the same compiled class; updating one does not change the other.
        """
        raise NotImplementedError  # never called: the compiled classes implement it


def _arm_dependent_fields(base: str) -> frozenset:
    """The fields whose default differs between the C++ ``Params{}`` and ``Params.for_arm``."""
    out = set()
    for dof, arm in ((2, _core.pelican()), (6, _core.puma560())):
        P = getattr(_cc, f"{base}{dof}").Params
        plain, for_arm = P().to_dict(), P.for_arm(arm).to_dict()
        out |= {k for k in plain if plain[k] != for_arm[k]}
    return frozenset(out)


def _default_of(value: Any) -> Any:
    """A per-joint list as one number when every joint has it (a number sets every joint)."""
    if isinstance(value, list):
        return value[0] if value and all(v == value[0] for v in value) else None
    return value


def _type_of(field: str, value: Any, choices: dict) -> str:
    if field in choices:
        return "str"
    if isinstance(value, list):
        return "float or list of float"
    return type(value).__name__


_ABS = re.compile(r"\|([^|]+)\|")


def _describe(cls: Any, summary: str, extra: Sequence[str] = ()) -> None:
    """Sets ``cls``'s signature (``arm``, then every parameter keyword-only with its default) and
    its numpy-style docstring, both read from the bound ``Params`` classes (the C++ field table)."""
    P2, P6 = getattr(_cc, f"{cls._base}2").Params, getattr(_cc, f"{cls._base}6").Params
    d2, d6, choices = P2().to_dict(), P6().to_dict(), P2.choices
    arm_fields = _arm_dependent_fields(cls._base)
    pelican = P2.for_arm(_core.pelican()).to_dict()
    sig = [inspect.Parameter("arm", inspect.Parameter.POSITIONAL_OR_KEYWORD)]
    lines = [
        "arm : fuzzyarm.models.Arm",
        "    The controller's own arm model (it may differ from the simulated plant); 1 to 12 joints (fixed-size code for 2, 6 and 7).",
        *extra,
    ]
    if extra:
        sig.append(inspect.Parameter("fuzzy_system", inspect.Parameter.POSITIONAL_OR_KEYWORD, default=None))
    for field in P2.fields:
        default = _default_of(d2[field])
        if field in arm_fields:
            default = None
            where = f"``None``, the arm's documented default, ``Params.for_arm(arm)`` (the Pelican's: ``{pelican[field]}``)"
        elif default is None or default != _default_of(d6[field]):
            default = None
            where = f"``None``, ``{d2[field]}`` for two joints, ``{_default_of(d6[field])}`` on each of six"
        else:
            where = f"``{default!r}``"
        doc = P2.docs[field]
        if keyword.iskeyword(field):  # lambda: no Python parameter can be called that
            doc += f" (a Python keyword: pass it as ``**{{{field!r}: value}}``)"
        else:
            sig.append(inspect.Parameter(field, inspect.Parameter.KEYWORD_ONLY, default=default))
        if field in choices:
            doc += "; one of " + ", ".join(f"``{c!r}``" for c in choices[field])
        text = _ABS.sub(r"``|\1|``", doc) + f". Default: {where}."  # |q| would be an RST substitution
        lines += [f"{field} : {_type_of(field, d2[field], choices)}"]
        lines += textwrap.wrap(text, 96, initial_indent="    ", subsequent_indent="    ")
    keywords = [f for f in P2.fields if keyword.iskeyword(f)]
    if keywords:
        sig.append(inspect.Parameter("params", inspect.Parameter.VAR_KEYWORD))
        named = ", ".join(f"``{f}``" for f in keywords)
        lines += [
            "**params : dict",
            f"    Carries the parameters whose name is a Python keyword ({named}), which no named",
            f'    argument can take, e.g. ``{cls.__name__}(arm, **{{"{keywords[0]}": 2.0}})``.',
        ]
    cls.__signature__ = inspect.Signature(sig)
    cls._arm_defaults = frozenset(p.name for p in sig if p.default is None and p.name != "fuzzy_system")
    per_joint = (
        "A per-joint parameter takes one number (every joint) or one per joint. The parameters\n"
        "are checked by the C++ constructor: a bad one is a ValueError naming it."
    )
    cls.__doc__ = "\n".join(
        [
            summary,
            "",
            per_joint,
            "",
            "Parameters",
            "----------",
            *lines,
            "",
            "Returns",
            "-------",
            f"fuzzyarm.control.{cls.__name__}",
            f"    The compiled ``{cls._base}2`` (two joints) or ``{cls._base}6`` (six), a virtual subclass.",
        ]
    )


class PID(Controller):
    _base = "PID"


class PDGravity(Controller):
    _base = "PDGravity"


class ComputedTorque(Controller):
    _base = "ComputedTorque"


class ModifiedPDGravity(Controller):
    _base = "ModifiedPDGravity"


class FuzzyPDGravity(Controller):
    _base = "FuzzyPDGravity"

    def __new__(cls: type[_C], arm: Arm, fuzzy_system: Any = None, **params: Any) -> _C:
        from . import estimate  # estimate imports this module's peers, not this module

        if isinstance(fuzzy_system, estimate.BasisFit):
            fuzzy_system = fuzzy_system.term()
        if isinstance(fuzzy_system, estimate.BasisTerm):
            expansion, sources, law = fuzzy_system.controller_arguments(_checks.dof_of(arm))
            return cls._build(arm, params, expansion, sources, law)
        return cls._build(arm, params, fuzzy_system)


_describe(
    PID,
    """Independent-joint PID of eq. 12, derivative through the boundary filter of eq. 24.

Defaults: Kp = 30 N m/rad, Ki = 20 N m/(rad s), Kv = 5 N m s/rad on every joint (our choice,
stable on the Pelican); conditional-integration anti-windup.""",
)
_describe(
    PDGravity,
    """PD + gravity (Takegaki and Arimoto): tau = Kp e + Kv (qd_d - qd) + G^(q).

Defaults for the Pelican: Kp = diag(30, 30), Kv = diag(7, 3) (Kelly, Santibanez and Loria's
example).""",
)
_describe(
    ComputedTorque,
    """Computed torque, eq. 13: tau = M^(q)(qdd_d + Kv de + Kp e) + N^(q, qd).

Gains in acceleration units; defaults Kp = 100, Kv = 20 (critically damped at 10 rad/s).""",
)
_describe(
    ModifiedPDGravity,
    """The paper's modified PD + gravity (eqs. 24-25): tau = Kp e + Kv de_f + G^(q).

de_f = Kf s / (100 s + A) e, A = Kf = 20000 by default (Tustin).""",
)
_describe(
    FuzzyPDGravity,
    """The paper's proposed controller (eq. 26) with online tuning (eq. 30).

tau = theta F(.) + M^(q)(qdd_d + alpha Kp e + alpha Kv de_f) + G^(q).
``rule_base="7"`` (default, the abstract's 7 rules on s = de_f + lambda e) or ``"49"`` (the
49-rule PD table on (e/E, de_f/dE)); any 1- or 2-input fuzzy system can be given as
``fuzzy_system``. ``tuning_mode``: ``bounded`` (default, alpha = min(alpha_max,
1 + gamma ``|s|``)), ``literal`` (alpha = s exactly as eq. 30 prints it; it vanishes at the
target and flips sign with e, so it is not the default), or ``off``. theta defaults to 5 % of
each joint's torque limit.""",
    [
        "fuzzy_system : fuzzyarm.fuzzy.System, fuzzyarm.estimate.BasisTerm, fuzzyarm.estimate.BasisFit or None",
        "    A 1- or 2-input, 1-output fuzzy system (built, or read by :func:`fuzzyarm.fuzzy.load_fis`)",
        "    in place of the built-in rule base; or a basis-function estimate of B + C",
        "    (:mod:`fuzzyarm.estimate`, eqs. 27-29) in place of the whole Mamdani term.",
    ],
)

for _c in (PID, PDGravity, ComputedTorque, ModifiedPDGravity, FuzzyPDGravity):
    _c.name = getattr(_cc, f"{_c._base}2").name
    for _dof in (*_checks.BOUND_DOFS, "Any"):
        _c.register(getattr(_cc, f"{_c._base}{_dof}"))
del _c, _dof

CONTROLLERS: dict[str, Callable[..., Any]] = {
    c.name: c for c in (PID, PDGravity, ComputedTorque, ModifiedPDGravity, FuzzyPDGravity)
}


def make(name: str, arm, **params):
    """A controller by its command-line name.

    Parameters
    ----------
    name : str
        ``pid``, ``pd-gravity``, ``computed-torque``, ``modified-pd-gravity`` or
        ``fuzzy-pd-gravity`` (the keys of :data:`CONTROLLERS`).
    arm : fuzzyarm.models.Arm
        The controller's own arm model.
    **params : dict
        The controller's parameters by keyword (``fuzzy_system`` too, for ``fuzzy-pd-gravity``),
        as its class takes them: :class:`PID`, :class:`PDGravity`, :class:`ComputedTorque`,
        :class:`ModifiedPDGravity` or :class:`FuzzyPDGravity`.

    Returns
    -------
    fuzzyarm.control.Controller
        The compiled controller for the arm's joint count.

    Raises
    ------
    ValueError
        An unknown controller name, or a parameter the controller rejects.
    """
    try:
        factory = CONTROLLERS[name]
    except KeyError:
        raise ValueError(f"unknown controller {name!r}; choose one of {', '.join(CONTROLLERS)}") from None
    return factory(arm, **params)


def to_spec(controller) -> dict:
    """The spec of a built controller as a dict (:class:`ControllerSpec`'s JSON form).

    Parameters
    ----------
    controller : fuzzyarm.control.Controller
        A built controller.

    Returns
    -------
    dict
        ``{"controller": name, "params": {...}}`` with every parameter; JSON-serializable.

    Raises
    ------
    TypeError
        ``controller`` is not a fuzzyarm controller.
    """
    return ControllerSpec.of(controller).to_dict()


def from_spec(spec: dict, arm):
    """Inverse of :func:`to_spec` for the given arm model.

    Parameters
    ----------
    spec : dict
        ``{"controller": name, "params": {...}}``; ``params`` may hold any subset of the
        parameters (the others take the arm's defaults).
    arm : fuzzyarm.models.Arm
        The controller's own arm model.

    Returns
    -------
    fuzzyarm.control.Controller
        The controller the spec names, built for ``arm``.

    Raises
    ------
    TypeError
        A spec that is not a dict, or has ``params`` that are not a dict of named values.
    ValueError
        A spec that lacks ``controller``, names an unknown controller or holds a parameter the
        controller rejects (never a KeyError).
    """
    return ControllerSpec.from_dict(spec).build(arm)


def boundary_derivative_coefficients(Kf: float, A: float, Ts: float, method: str = "tustin"):
    """((b0, b1), (1, a1)) of the discretized eq. 24, H(s) = Kf s / (100 s + A).

    Parameters
    ----------
    Kf : float
        The gain K of eq. 24.
    A : float
        A of eq. 24 (pole at A/100 rad/s).
    Ts : float
        The sample time [s], positive.
    method : str, optional
        The discretization, one of :data:`DISCRETIZATIONS`. Default: ``"tustin"``.

    Returns
    -------
    tuple of tuple of float
        ``((b0, b1), (1, a1))``: the numerator and denominator of H(z) in powers of z^-1.

    Raises
    ------
    TypeError
        A value that is not a number, or ``method`` that is not a string.
    ValueError
        An unknown ``method`` or a bad value (e.g. ``Ts`` not positive).
    """
    n = _checks.number
    return _cc.boundary_derivative_coefficients(n(Kf, "Kf"), n(A, "A"), n(Ts, "Ts"), _name(method, "method"))


def boundary_derivative_response(e, Kf: float, A: float, Ts: float, method: str = "tustin") -> np.ndarray:
    """The discretized eq. 24 applied to the samples ``e``, from a zero initial state.

    Parameters
    ----------
    e : array_like
        The input samples, shape ``(n,)`` (may be empty).
    Kf : float
        The gain K of eq. 24.
    A : float
        A of eq. 24 (pole at A/100 rad/s).
    Ts : float
        The sample time [s], positive.
    method : str, optional
        The discretization, one of :data:`DISCRETIZATIONS`. Default: ``"tustin"``.

    Returns
    -------
    numpy.ndarray
        The filter's output, shape ``(n,)``.

    Raises
    ------
    TypeError
        ``e`` that is not a sequence of numbers, a value that is not a number, or ``method`` that
        is not a string.
    ValueError
        ``e`` that is not one-dimensional, an unknown ``method`` or a bad value.
    """
    n = _checks.number
    samples = _checks.vector(e, "e", empty=True)
    return np.asarray(
        _cc.boundary_derivative_response(
            samples, n(Kf, "Kf"), n(A, "A"), n(Ts, "Ts"), _name(method, "method")
        )
    )


def _name(value: Any, label: str) -> str:
    if not isinstance(value, str):
        raise TypeError(f"{label} must be a name ({', '.join(DISCRETIZATIONS)}), got {value!r}")
    return value
