"""Closed-loop simulation (the loop runs in C++; Python never steps it).

The controller runs at ``Ts`` (1 ms) with a zero-order-held torque; the plant is integrated
by RK4 with ``substeps`` (10) steps per control period. The plant may differ from the
controller's model (see :func:`scenario`).

Disturbance (Simulink "Band-Limited White Noise" semantics): zero-mean Gaussian samples held
for ``disturbance_Tn``, variance = noise power / Tn, seeded. The paper's "40 % of the input
signal" is sigma_i = 0.40 U_i, with two injection points (:func:`paper_disturbance`):
``torque`` (added to the plant's input torque, U_i = ``|G_i(q_d)|`` of the plant, Tn = 1 ms) and
``reference`` (added to the step reference the controller sees, U_i = step amplitude).
Measurement noise on q and qd is separate (``measurement_sigma_q``, ``measurement_sigma_qd``,
held for one control period). Random streams: PCG64 seeded by ``seed`` with independent
streams for the disturbance and each measurement, so results are reproducible bit for bit.

Options have one path: :class:`Job`'s keywords become one C++ ``SimulationOptions<N>``
(bound as ``_core.simulator.SimulationOptions2`` / ``6``: typed fields, C++ defaults,
``to_dict``) in :attr:`Job.options`, converted once by the bindings' field table; the
simulation takes that object as it is. :data:`INJECTIONS` are the C++ names.
"""

from __future__ import annotations

import dataclasses
import os
from collections.abc import Callable, Iterable, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from .. import _checks, _core

_cs = _core.simulator

__all__ = [
    "step",
    "quintic",
    "sinusoid",
    "simulate",
    "simulate_batch",
    "scenario",
    "SCENARIOS",
    "paper_disturbance",
    "NOMINAL_VISCOUS_FRICTION",
    "write_csv",
    "Job",
    "INJECTIONS",
    "options_class",
    "sample_reference",
    "band_limited_noise",
]

INJECTIONS: tuple = tuple(_cs.INJECTIONS)  # where a disturbance enters, as C++ names them

# Viscous friction [N m s/rad] that the experiments' Pelican model and its certain plant
# assume. Kelly et al.'s Pelican model has none; these are our assumption, small against
# the joints' damping, so that "20 % more friction" in the uncertain plant means something.
NOMINAL_VISCOUS_FRICTION = (0.2, 0.05)
UNCERTAIN_PAYLOAD_KG = 2.0
UNCERTAIN_FRICTION_FACTOR = 1.2
SCENARIOS = ("certain", "uncertain")


def _dof(arm, name: str = "plant") -> int:
    return _checks.dof_of(arm, name)


def _vec(x, n: int, name: str) -> np.ndarray:
    return _checks.vector(x, name, n, scalar=True)


def _target(q_target: Any, name: str = "q_target") -> np.ndarray:
    """A joint-space target of 1 to MAX_JOINTS joints."""
    qf = _checks.vector(q_target, name)
    _checks.suffix(qf.shape[0], name)
    return qf


_integer = _checks.integer


def step(q_target: Sequence[float], q0: Sequence[float] | None = None):
    """Step from ``q0`` (default home, zeros) to ``q_target`` at t = 0 (the paper's test).

    Parameters
    ----------
    q_target : array_like
        Target joint positions [rad], shape ``(dof,)`` of 1 to 12 joints.
    q0 : array_like or None, optional
        Joint positions before the step [rad], shape ``(dof,)`` or one number for every joint.
        Default: ``None``, home (zeros).

    Returns
    -------
    ``fuzzyarm._core.simulator.Reference2`` or ``Reference6``
        The reference object the simulator follows (q_d jumps to ``q_target`` at t = 0; zero
        velocity and acceleration).

    Raises
    ------
    ValueError
        ``q_target`` does not have 1 to 12 joints, or ``q0`` does not have as many.
    TypeError
        An argument is not numbers.
    """
    qf = _target(q_target)
    n = qf.shape[0]
    return getattr(_cs, f"Reference{_checks.suffix(n)}").step(
        np.zeros(n) if q0 is None else _vec(q0, n, "q0"), qf
    )


def quintic(q0: Sequence[float], q_target: Sequence[float], duration: float):
    """Quintic point-to-point move with zero velocity and acceleration at both ends.

    Parameters
    ----------
    q0 : array_like
        Start joint positions [rad], shape ``(dof,)`` or one number for every joint.
    q_target : array_like
        End joint positions [rad], shape ``(dof,)`` of 1 to 12 joints.
    duration : float
        Time of the move [s], from t = 0; the reference holds ``q_target`` after it.

    Returns
    -------
    ``fuzzyarm._core.simulator.Reference2`` or ``Reference6``
        The reference object the simulator follows.

    Raises
    ------
    ValueError
        ``q_target`` does not have 1 to 12 joints, or ``q0`` does not have as many.
    TypeError
        An argument is not numbers.
    """
    qf = _target(q_target)
    return getattr(_cs, f"Reference{_checks.suffix(qf.shape[0])}").quintic(
        _vec(q0, qf.shape[0], "q0"), qf, _checks.number(duration, "duration")
    )


def sinusoid(offset, amplitude, frequency, phase=0.0):
    """offset + amplitude sin(2 pi frequency t + phase), per joint.

    Parameters
    ----------
    offset : array_like
        Centre of the motion [rad], shape ``(dof,)`` of 1 to 12 joints.
    amplitude : float or array_like
        Amplitude [rad], shape ``(dof,)`` or one number for every joint.
    frequency : float or array_like
        Frequency [Hz], shape ``(dof,)`` or one number for every joint.
    phase : float or array_like, optional
        Phase at t = 0 [rad], shape ``(dof,)`` or one number for every joint. Default: ``0.0``.

    Returns
    -------
    ``fuzzyarm._core.simulator.Reference2`` or ``Reference6``
        The reference object the simulator follows (with exact velocity and acceleration).

    Raises
    ------
    ValueError
        ``offset`` does not have 1 to 12 joints, or another argument does not have as many.
    TypeError
        An argument is not numbers.
    """
    off = _target(offset, "offset")
    n = off.shape[0]
    return getattr(_cs, f"Reference{_checks.suffix(n)}").sinusoid(
        off, _vec(amplitude, n, "amplitude"), _vec(frequency, n, "frequency"), _vec(phase, n, "phase")
    )


def band_limited_noise(
    t: Any,
    sample_time: float,
    sigma: Any | None = None,
    power: Any | None = None,
    seed: int = 0,
    stream: int = 0,
) -> np.ndarray:
    """Band-limited white noise at times ``t`` (C++ ``BandLimitedWhiteNoise``).

    Give ``sigma`` (dof,) (the project's 40 % rule: ``sigma = 0.40 * U``) or Simulink's noise
    ``power`` (dof,), ``sigma = sqrt(power / sample_time)``. Each value is held over
    ``[k sample_time, (k + 1) sample_time)``; channel ``i`` draws from the stream
    ``(seed, stream, i)``, the streams of the simulator (0: disturbance, 1 and 2: position and
    velocity measurement noise).

    Parameters
    ----------
    t : array_like
        Sample times [s], shape ``(n,)`` (may be empty).
    sample_time : float
        Hold time ``Tn`` of each noise value [s].
    sigma : float or array_like or None, optional
        Standard deviation per channel, shape ``(dof,)`` (one number: one channel); finite, >= 0.
        Default: ``None`` (give ``power``).
    power : float or array_like or None, optional
        Simulink's noise power per channel, shape ``(dof,)``; give it instead of ``sigma``. Default: ``None``.
    seed : int, optional
        Seed of the random streams, >= 0. Default: ``0``.
    stream : int, optional
        Stream number, >= 0. Default: ``0``.

    Returns
    -------
    numpy.ndarray
        The noise, shape ``(n, dof)``.

    Raises
    ------
    ValueError
        Neither or both of ``sigma`` and ``power`` are given, a ``sigma`` is negative or not finite,
        or ``seed`` or ``stream`` is negative.
    TypeError
        An argument is not numbers (``seed`` and ``stream``: not an integer).
    """
    t_arr = _checks.vector(t, "t", empty=True)
    sig = (
        None
        if sigma is None
        else np.atleast_1d(_checks.vector(np.atleast_1d(_checks.floats(sigma, "sigma")), "sigma"))
    )
    pw = (
        None
        if power is None
        else np.atleast_1d(_checks.vector(np.atleast_1d(_checks.floats(power, "power")), "power"))
    )
    return _core.sim.band_limited_noise(
        t_arr,
        _checks.number(sample_time, "sample_time"),
        sig,
        pw,
        _integer(seed, "seed", 0),
        _integer(stream, "stream", 0),
    )


def sample_reference(kind: str, t: Any, **params: Any) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A reference trajectory sampled at the times ``t``, from its formula.

    The same formulas (``sim/reference.hpp``) as the reference objects :func:`step`,
    :func:`quintic` and :func:`sinusoid` that the simulator follows.

    Parameters
    ----------
    kind : str
        ``"step"``, ``"quintic"`` or ``"sinusoid"``.
    t : array_like
        Sample times [s], shape ``(n,)``.
    **params : dict
        The keywords of the kind: ``q0, q_f, t0`` (step at ``t0``, default 0), ``q0, q_f,
        duration, t0`` (quintic over ``[t0, t0 + duration]``, held outside) or ``offset,
        amplitude, frequency, phase`` (sinusoid; ``phase`` default 0); positions [rad], shape
        ``(dof,)``, times [s], frequency [Hz].

    Returns
    -------
    tuple of numpy.ndarray
        ``(q_d, qd_d, qdd_d)``, each of shape ``(n, dof)``.

    Raises
    ------
    ValueError
        ``kind`` is none of the three.
    TypeError
        ``params`` are not the keywords of ``kind`` (the message names the unknown and missing
        ones), or a value is not numbers.
    """
    t_arr = np.ascontiguousarray(t, dtype=np.float64)
    funcs: dict[str, Callable[..., Any]] = {
        "step": _core.sim.step_reference,
        "quintic": _core.sim.quintic_reference,
        "sinusoid": _core.sim.sinusoid_reference,
    }
    if kind not in funcs:
        raise ValueError(f"reference kind is {kind!r}; expected one of {sorted(funcs)}")
    # The keywords are checked here, so a wrong one is named (not pybind11's list of overloads).
    required, optional = _REFERENCE_KEYWORDS[kind]
    unknown = sorted(set(params) - set(required) - set(optional))
    missing = [k for k in required if k not in params]
    if unknown or missing:
        raise TypeError(
            f"sample_reference({kind!r}): "
            + "; ".join(
                ([f"unknown keyword(s) {unknown}"] if unknown else [])
                + ([f"missing keyword(s) {missing}"] if missing else [])
            )
            + f"; it takes {list(required) + list(optional)}"
        )
    values: dict[str, Any] = {}
    # A sinusoid's amplitude, frequency and phase take one number for every joint, as sinusoid().
    n = _target(params["offset"], "offset").shape[0] if kind == "sinusoid" else 0
    for key, value in params.items():
        if key in ("t0", "duration"):
            values[key] = _checks.number(value, key)
        elif kind == "sinusoid" and key != "offset":
            values[key] = _vec(value, n, key)
        else:
            values[key] = np.ascontiguousarray(_checks.floats(value, key))
    return funcs[kind](t_arr, **values)


# sample_reference's keywords per kind: (required, optional).
_REFERENCE_KEYWORDS = {
    "step": (("q0", "q_f"), ("t0",)),
    "quintic": (("q0", "q_f", "duration"), ("t0",)),
    "sinusoid": (("offset", "amplitude", "frequency"), ("phase",)),
}


def scenario(name: str, model=None):
    """(controller model, plant) for a named scenario on the Pelican (or on ``model``).

    - ``certain``: plant = model = Pelican with the nominal viscous friction
      :data:`NOMINAL_VISCOUS_FRICTION`.
    - ``uncertain``: the same model for the controller; the plant carries a 2 kg point
      payload at the tip of the last link and 20 % more friction (viscous and Coulomb) than the
      model.

    Parameters
    ----------
    name : str
        One of :data:`SCENARIOS`: ``"certain"`` or ``"uncertain"``.
    model : fuzzyarm.models.Arm or None, optional
        The controller's model. Default: ``None``, the Pelican with
        :data:`NOMINAL_VISCOUS_FRICTION`.

    Returns
    -------
    tuple of fuzzyarm.models.Arm
        ``(model, plant)``: the controller's model and the simulated plant (the same object for
        ``certain``).

    Raises
    ------
    ValueError
        ``name`` is not a scenario.
    """
    from .. import models

    if model is None:
        model = models.pelican().with_friction(
            [models.JointFriction(viscous=b) for b in NOMINAL_VISCOUS_FRICTION]
        )
    if name == "certain":
        return model, model
    if name == "uncertain":
        plant = model.with_tip_payload(UNCERTAIN_PAYLOAD_KG)
        plant = plant.with_friction(
            [
                models.JointFriction(
                    viscous=UNCERTAIN_FRICTION_FACTOR * f.viscous,
                    coulomb=UNCERTAIN_FRICTION_FACTOR * f.coulomb,
                    velocity_scale=f.velocity_scale,
                )
                for f in model.joint_friction
            ]
        )
        return model, plant
    raise ValueError(f"unknown scenario {name!r}; choose one of {', '.join(SCENARIOS)}")


def paper_disturbance(
    plant, q_target, injection: str = "torque", fraction: float = 0.40, q_home=None
) -> np.ndarray:
    """sigma_i = fraction * U_i: the paper's "40 % of the input signal" (see module doc).

    U_i is ``|G_i(q_target)|`` of the plant for a ``torque`` injection, ``|q_target_i -
    q_home_i|`` for a ``reference`` injection, 0 for ``none``.

    Parameters
    ----------
    plant : fuzzyarm.models.Arm
        The simulated arm (its gravity gives U for a torque injection).
    q_target : array_like
        The step's target [rad], shape ``(dof,)``.
    injection : str, optional
        Where the disturbance enters, one of :data:`INJECTIONS`. Default: ``"torque"``.
    fraction : float, optional
        The share of U, finite and >= 0. Default: ``0.40``.
    q_home : array_like or None, optional
        The step's start [rad], shape ``(dof,)``. Default: ``None``, zeros.

    Returns
    -------
    numpy.ndarray
        sigma per joint, shape ``(dof,)``: [N m] for a torque injection, [rad] for a reference one.

    Raises
    ------
    ValueError
        ``fraction`` is negative or not finite, a vector has the wrong length, or ``injection`` is
        not one of :data:`INJECTIONS`.
    TypeError
        ``plant`` is not an arm model, ``injection`` is not a string, or a vector is not numbers.
    """
    fraction = _checks.number(fraction, "fraction")
    if not (np.isfinite(fraction) and fraction >= 0):
        raise ValueError(f"fraction must be finite and >= 0, got {fraction}")
    n = _dof(plant)
    qf = _checks.vector(q_target, "q_target", n)
    home = np.zeros_like(qf) if q_home is None else _checks.vector(q_home, "q_home", n)
    if not isinstance(injection, str):
        raise TypeError(f"injection must be one of {', '.join(INJECTIONS)}, got {injection!r}")
    scale = getattr(_cs, f"disturbance_scale{_checks.suffix_of(plant, 'plant')}")(plant, home, qf, injection)
    return fraction * np.asarray(scale)


def options_class(dof: int):
    """The bound SimulationOptions class for ``dof`` joints (1 to 12).

    Parameters
    ----------
    dof : int
        The number of joints, 1 to 12.

    Returns
    -------
    type
        :class:`fuzzyarm._core.simulator.SimulationOptions2` or ``SimulationOptions6``.

    Raises
    ------
    ValueError
        ``dof`` is not 1 to 12.
    """
    return getattr(_cs, f"SimulationOptions{_checks.suffix(dof, 'the plant')}")


@dataclasses.dataclass
class Job:
    """One simulation of a batch (see :func:`simulate_batch`).

    Its fields are the arguments of :func:`simulate`; the option fields are checked when
    :attr:`options` converts them (as :func:`simulate` and :func:`simulate_batch` do).

    Parameters
    ----------
    plant : fuzzyarm.models.Arm
        The simulated arm.
    controller : fuzzyarm.control.Controller
        The controller (copied by the simulation: this instance is not stepped).
    reference : ``fuzzyarm._core.simulator.Reference2`` or ``Reference6``
        From :func:`step`, :func:`quintic` or :func:`sinusoid`.
    duration : float, optional
        Simulated time [s]. Default: ``3.0``.
    Ts : float, optional
        Control period [s]; must equal the controller's. Default: ``0.001``.
    substeps : int, optional
        RK4 steps per control period, in [1, 10000]. Default: ``10``.
    injection : str, optional
        Where the disturbance enters, one of :data:`INJECTIONS`. Default: ``"none"``.
    disturbance_sigma : float or array_like, optional
        Disturbance standard deviation per joint ([N m] or [rad]), e.g. from
        :func:`paper_disturbance`. Default: ``0.0``.
    disturbance_Tn : float, optional
        Hold time of the disturbance samples [s]. Default: ``0.001``.
    measurement_sigma_q : float or array_like, optional
        Position measurement noise per joint [rad]. Default: ``0.0``.
    measurement_sigma_qd : float or array_like, optional
        Velocity measurement noise per joint [rad/s]. Default: ``0.0``.
    seed : int, optional
        Seed of the noise streams, >= 0. Default: ``0``.
    divergence_limit : float, optional
        ``|q|`` or ``|qd|`` beyond it ends the run (``diverged``). Default: ``1000.0``.
    record : bool, optional
        False: summary only (for tuning), nothing per sample is stored. Default: ``True``.
    q0, qd0 : array_like or None, optional
        Initial joint positions [rad] and velocities [rad/s], shape ``(dof,)``. Default:
        ``None``, zeros.
    """

    plant: Any
    controller: Any
    reference: Any
    duration: float = 3.0
    Ts: float = 1e-3
    substeps: int = 10
    injection: str = "none"
    disturbance_sigma: Any = 0.0
    disturbance_Tn: float = 1e-3
    measurement_sigma_q: Any = 0.0
    measurement_sigma_qd: Any = 0.0
    seed: int = 0
    divergence_limit: float = 1e3
    record: bool = True
    q0: Any = None
    qd0: Any = None

    @property
    def options(self):
        """The C++ SimulationOptions of this job: every option field converted and checked once
        (ValueError/TypeError naming it). ``record`` is taken by truth value, as it always was.
        """
        fields = {name: getattr(self, name) for name in _OPTION_FIELDS}
        fields["record"] = bool(self.record)
        return getattr(_cs, f"SimulationOptions{_checks.suffix_of(self.plant, 'plant')}")(**fields)


# Job's option fields: the C++ SimulationOptions' fields (the same names, in the same order).
_OPTION_FIELDS = options_class(2).fields


def simulate(plant, controller, reference, duration: float = 3.0, **options):
    """One closed-loop run.

    Options (keywords of :class:`Job`): ``Ts, substeps, injection ("none" | "torque" |
    "reference"), disturbance_sigma, disturbance_Tn, measurement_sigma_q,
    measurement_sigma_qd, seed, divergence_limit, record, q0, qd0``. The controller is
    copied: the caller's instance is not stepped.

    Parameters
    ----------
    plant : fuzzyarm.models.Arm
        The simulated arm, 1 to 12 joints.
    controller : fuzzyarm.control.Controller
        The controller, for as many joints; its sample time must equal ``Ts``.
    reference : ``fuzzyarm._core.simulator.Reference2`` or ``Reference6``
        From :func:`step`, :func:`quintic` or :func:`sinusoid`, for as many joints.
    duration : float, optional
        Simulated time [s]. Default: ``3.0``.
    **options : dict
        The option fields of :class:`Job` (defaults there).

    Returns
    -------
    fuzzyarm._core.simulator.SimulationResult2 or ``SimulationResult6``
        Arrays of shape ``(samples, dof)``: ``q, qd, q_ref, qd_ref, qdd_ref, torque,
        disturbance``; of shape ``(samples,)``: ``t`` and the per-sample ``saturated_mask,
        fault, fuzzy_no_rule``; per joint ``(dof,)``: ``iae, ise, itae, peak_torque,
        rms_torque, torque_total_variation, final_q, final_qd, final_error``; and ``samples,
        saturated_samples, fault_samples, diverged, cancelled``.

    Raises
    ------
    ValueError
        A value breaks a contract (the message names the argument): the controller's ``Ts``
        equals the simulation's; ``duration`` covers at least one sample and at most 10^9
        samples; ``substeps`` is in [1, 10000], ``seed`` >= 0, ``injection`` one of
        :data:`INJECTIONS`.
    TypeError
        An argument of the wrong kind (``substeps`` and ``seed`` are integers), a ``controller``
        or ``reference`` for another number of joints than ``plant``, or an unknown option.
    MemoryError
        A recorded run that cannot fit in memory, before it starts.
    KeyboardInterrupt
        Ctrl-C, within a second.
    """
    job = Job(plant, controller, reference, duration, **options)
    n = _dof(plant)
    suffix = _checks.suffix_of(plant, "plant")
    _check_reference(reference, n, suffix)
    return getattr(_cs, f"simulate{suffix}")(plant, controller, reference, job.options, job.q0, job.qd0)


def _check_reference(reference: Any, n: int, suffix: str, name: str = "reference") -> None:
    cls = getattr(_cs, f"Reference{suffix}")
    if not isinstance(reference, cls):
        raise TypeError(
            f"{name} must be a {cls.__name__} (sim.step, sim.quintic or sim.sinusoid for {n} joints), "
            f"got {type(reference).__name__}"
        )
    if cls.__name__.endswith("Any") and len(reference.at(0.0)[0]) != n:
        raise ValueError(f"{name} has {len(reference.at(0.0)[0])} joints; the plant has {n}")


def simulate_batch(jobs: Iterable[Job], threads: int = 0) -> list:
    """Runs many jobs on the C++ thread pool (``threads=0``: all cores).

    Results equal running the jobs one by one, bit for bit. All jobs must have the same number
    of joints.

    Parameters
    ----------
    jobs : collections.abc.Iterable of fuzzyarm.sim.Job
        The simulations.
    threads : int, optional
        Worker threads, >= 0. Default: ``0``, all cores.

    Returns
    -------
    list of fuzzyarm._core.simulator.SimulationResult2 or ``SimulationResult6``
        One result per job, in the order of ``jobs`` (as :func:`simulate` returns); empty for no
        job.

    Raises
    ------
    TypeError
        An item is not a :class:`Job`, or a job's reference or plant is of the wrong kind.
    ValueError
        The jobs do not all have the same number of joints, or an option breaks a contract of
        :func:`simulate`.
    """
    jobs = list(jobs)
    if not jobs:
        return []
    for i, job in enumerate(jobs):
        if not isinstance(job, Job):
            raise TypeError(f"jobs[{i}] must be a sim.Job, got {type(job).__name__}")
    n = _dof(jobs[0].plant, "jobs[0].plant")
    suffix = _checks.suffix_of(jobs[0].plant, "jobs[0].plant")
    if any(
        _dof(j.plant, f"jobs[{i}].plant") != n or _checks.suffix_of(j.plant) != suffix
        for i, j in enumerate(jobs)
    ):
        raise ValueError("all jobs of a batch must have the same number of joints (and arm class)")
    for i, job in enumerate(jobs):
        _check_reference(job.reference, n, suffix, f"jobs[{i}].reference")
    return list(getattr(_cs, f"simulate_batch{suffix}")(jobs, _integer(threads, "threads", 0)))


def write_csv(result, path: str | os.PathLike) -> Path:
    """Writes one result as CSV: t, q_i, qd_i, q_ref_i, torque_i, disturbance_i, status.

    One header line (``t,q1,q2,...,saturated_mask,fault,fuzzy_no_rule``), then one line per
    sample, numbers with 10 significant digits. The status columns are the controller's
    ``saturated_mask``, ``fault`` and ``fuzzy_no_rule``.

    Parameters
    ----------
    result : fuzzyarm._core.simulator.SimulationResult2
        A recorded result of :func:`simulate` (1 to 12 joints).
    path : str or os.PathLike
        The file to (over)write.

    Returns
    -------
    pathlib.Path
        ``path`` as a :class:`pathlib.Path`.
    """
    path = Path(path)
    q = np.asarray(result.q)
    n = q.shape[1]
    cols = [
        np.asarray(result.t)[:, None],
        q,
        np.asarray(result.qd),
        np.asarray(result.q_ref),
        np.asarray(result.torque),
        np.asarray(result.disturbance),
        np.asarray(result.saturated_mask)[:, None],
        np.asarray(result.fault)[:, None],
        np.asarray(result.fuzzy_no_rule)[:, None],
    ]
    header = (
        ["t"]
        + [f"{name}{i + 1}" for name in ("q", "qd", "q_ref", "torque", "disturbance") for i in range(n)]
        + ["saturated_mask", "fault", "fuzzy_no_rule"]
    )
    np.savetxt(path, np.hstack(cols), delimiter=",", header=",".join(header), comments="", fmt="%.10g")
    return path
