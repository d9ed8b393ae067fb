"""Fast tracking: the experiment where B + C matters (the ``tracking`` group of ``reproduce``).

The paper's steps barely excite the Coriolis/centrifugal torques B + C (under 0.006 N m), so
they cannot tell whether a fuzzy term that estimates B + C (eqs. 27-29) is worth having. This
group asks it on fast sinusoids and quintic point-to-point moves of the Pelican, where B + C is
a real share of the torque (``tracking.md`` prints the share on each motion and plant).

What is compared, every controller tuned alike on the same tracking cases (:func:`tune_all`:
same cost, cases, budget and bounds as the step tuning of :mod:`fuzzyarm.experiments.gains`):

* ``PD+G`` and ``CTC`` (computed torque, which has the whole model and so the exact B + C);
* ``Fuzzy MPD+G (7)``: the proposed law (eq. 26) with its Mamdani term theta F(.);
* ``Fuzzy MPD+G (7), theta = 0``: the same law with no fuzzy term (what any term must beat);
* ``Basis MPD+G, offline``: eq. 26 with the fuzzy basis-function term Theta zeta(q2, qd1, qd2)
  (:mod:`fuzzyarm.estimate`) fitted from a log of the plant itself: the tuned step gains of
  PD+G (:mod:`fuzzyarm.experiments.gains`, a controller without any B + C model) drive the plant along the
  training and excitation motions, and Theta is fitted to ``tau - M^(q) qdd - G^(q)`` (B + C, friction and
  whatever of the plant's mismatch the inputs can explain);
* ``Basis MPD+G, online``: the same grid with Theta = 0 at the start, adapted online
  (``theta_i,r += Ts gamma zeta_r s_i``, projected onto ``|theta| <= ONLINE_BOUND``); gamma is
  tuned with the rest;
* ``Basis MPD+G, offline gains, no term`` (an ablation, not tuned): the offline controller's
  tuned gains with its term removed, so what the learned term earns at those gains shows apart
  from what the gains earn.

The learned term is the only part that gets data from the plant it is tested on (its own log,
the held-out payload plant's too): that is what an estimator is for, and the claims say so.

The tuner sees :data:`TRAIN_MOTIONS` on the certain plant, the uncertain plant and the certain
plant under the 40 % torque disturbance (seeds 1, 2), 2 s each, as the step tuning does. The
experiment runs :data:`HELD_OUT_MOTIONS` (motions neither the tuner nor the fit saw) for 3 s on
the certain and the uncertain plant and with 3 kg at the tip (a plant the tuner never saw),
undisturbed and under the torque disturbance over the seeds of ``reproduce``. Each plant's
basis term is fitted from that plant's own log (on MuJoCo: from MuJoCo's log).

Intervals: the unit is the motion. Under noise, each (motion, plant) first gets the geometric
mean of its paired ratios over the noise draws; the 95 % interval is then over the motions (and
plants, when pooled), so it says how far a ratio carries to other fast motions, not only how
well 20 draws pin down these six.

Choices where the issue is silent: sinusoids start on the trajectory (q, qd = q_d(0),
qd_d(0)) so the error measures tracking, not a start-up transient; a quintic starts at rest.
The torque disturbance's sigma is 40 % of the RMS of G(q_d(t)) along the motion (the step
experiment's ``|G(q_target)|`` has no single target here). The ITAE of joint j is divided by
the motion's amplitude on that joint (:meth:`Motion.scale`).
"""

from __future__ import annotations

import dataclasses
import functools
import json
import math
import os
import shlex
from collections.abc import Sequence
from importlib import resources
from pathlib import Path
from typing import Any, Callable

import numpy as np

from .. import control, estimate, sim, stats, tuning
from ..spec import ControllerSpec
from . import gains, registry
from .report import fmt, fmt_interval
from .steps import Run, mean_of_runs, paired_ratio, select_rows
from .verdicts import AS_WELL, BETTER, Claim, Evidence, make_claim

__all__ = [
    "Motion",
    "TRAIN_MOTIONS",
    "HELD_OUT_MOTIONS",
    "CONTROLLERS",
    "GRID",
    "ONLINE_BOUND",
    "fit_for",
    "build_controller",
    "tuning_cost",
    "tune",
    "tune_all",
    "load_table",
    "build_cases",
    "simulate_cases",
    "claims",
    "readme_excerpt",
    "markdown",
    "default_table",
    "free_params",
    "file_name",
    "run_row",
    "EXCITATION_MOTIONS",
    "summary_table",
    "PLANTS",
    "INPUTS",
    "SETS",
    "FIT_DURATION",
    "TUNE_DURATION",
    "DURATION",
    "TUNE_PLANTS",
    "TUNE_SEEDS",
    "ADAPTATION_GAIN",
    "DEFAULT_ADAPTATION_GAIN",
    "motion_ratio",
    "ABLATIONS",
    "LABELS",
    "NO_TERM_AT_OFFLINE_GAINS",
    "INTEGRATORS",
]


@dataclasses.dataclass(frozen=True)
class Motion:
    """A reference motion of the Pelican: a sinusoid per joint or a quintic point-to-point move.

    Parameters
    ----------
    kind : str
        ``"sinusoid"`` or ``"quintic"``.
    params : tuple of tuple
        The keywords of :func:`fuzzyarm.sim.sample_reference` for the kind, as ``(name, value)``
        pairs (``offset, amplitude, frequency, phase`` or ``q0, q_f, duration``).
    """

    kind: str
    params: tuple

    def __post_init__(self):
        need = {
            "sinusoid": {"offset", "amplitude", "frequency", "phase"},
            "quintic": {"q0", "q_f", "duration"},
        }
        if self.kind not in need:
            raise ValueError(f"motion kind is {self.kind!r}; choose sinusoid or quintic")
        names = {k for k, _ in self.params}
        if names != need[self.kind]:
            raise ValueError(f"a {self.kind} motion takes {sorted(need[self.kind])}; got {sorted(names)}")

    @property
    def keywords(self) -> dict:
        """The parameters as the keywords of :func:`fuzzyarm.sim.sample_reference`."""
        return dict(self.params)

    def reference(self):
        """The reference object the simulator follows.

        Returns
        -------
        ``fuzzyarm._core.simulator.Reference2``
            From :func:`fuzzyarm.sim.sinusoid` or :func:`fuzzyarm.sim.quintic`.
        """
        p = self.keywords
        if self.kind == "sinusoid":
            return sim.sinusoid(p["offset"], p["amplitude"], p["frequency"], p["phase"])
        return sim.quintic(p["q0"], p["q_f"], p["duration"])

    def sample(self, t: Any) -> tuple:
        """``(q_d, qd_d, qdd_d)`` at the times ``t`` [s], each of shape ``(len(t), 2)``.

        Parameters
        ----------
        t : array_like
            Sample times [s].

        Returns
        -------
        tuple of numpy.ndarray
            Positions [rad], velocities [rad/s] and accelerations [rad/s^2].
        """
        return sim.sample_reference(self.kind, t, **self.keywords)

    def initial_state(self) -> tuple:
        """``(q0, qd0)``: the arm starts on the reference (a quintic: at rest at its start).

        Returns
        -------
        tuple of numpy.ndarray
            Joint positions [rad] and velocities [rad/s] at t = 0.
        """
        q, qd, _ = self.sample([0.0])
        return q[0], qd[0]

    def scale(self) -> np.ndarray:
        """Per joint, the amplitude the ITAE is divided by [rad]: a sinusoid's amplitude, a
        quintic's ``|q_f - q0|``.

        Returns
        -------
        numpy.ndarray
            Shape ``(2,)``.
        """
        p = self.keywords
        if self.kind == "sinusoid":
            return np.abs(np.asarray(p["amplitude"], dtype=float))
        return np.abs(np.asarray(p["q_f"], dtype=float) - np.asarray(p["q0"], dtype=float))

    def disturbance_sigma(self, plant, duration: float, fraction: float = 0.40) -> np.ndarray:
        """sigma of the torque disturbance: ``fraction`` of the RMS of the plant's G(q_d(t)).

        Parameters
        ----------
        plant : fuzzyarm.models.Arm2
            The simulated arm.
        duration : float
            The run's duration [s] (the RMS is over it, at 1 ms).
        fraction : float, optional
            The paper's share. Default: ``0.40``.

        Returns
        -------
        numpy.ndarray
            sigma per joint [N m], shape ``(2,)``.
        """
        q, qd, qdd = self.sample(np.arange(0.0, duration, 1e-3))
        g = plant.dynamics_terms_batch(q, np.zeros_like(qd), np.zeros_like(qdd))["gravity"]
        return fraction * np.sqrt(np.mean(g * g, axis=0))


def _sine(offset, amplitude, frequency, phase) -> Motion:
    return Motion(
        "sinusoid", (("offset", offset), ("amplitude", amplitude), ("frequency", frequency), ("phase", phase))
    )


def _quintic(q_f, duration) -> Motion:
    return Motion("quintic", (("q0", (0.0, 0.0)), ("q_f", q_f), ("duration", duration)))


# What the tuner and the offline fit see.
TRAIN_MOTIONS = {
    "sine a": _sine((0.0, 0.0), (1.0, 1.4), (1.0, 1.2), (0.0, 0.0)),
    "sine b": _sine((0.3, -0.3), (0.8, 1.2), (0.8, 1.4), (1.0, 2.0)),
    "quintic a": _quintic((1.5, 2.0), 0.5),
}
# What neither saw: the experiment's motions.
HELD_OUT_MOTIONS = {
    "sine h1": _sine((-0.2, 0.2), (1.2, 1.3), (0.9, 1.1), (0.5, 1.5)),
    "sine h2": _sine((0.1, 0.4), (0.9, 1.5), (1.2, 0.8), (2.5, 0.3)),
    "quintic h": _quintic((-1.4, 2.2), 0.55),
    "sine h3": _sine((0.2, -0.2), (1.1, 1.2), (1.1, 1.0), (1.2, 2.8)),
    "sine h4": _sine((-0.1, 0.0), (0.7, 1.4), (1.3, 1.2), (0.0, 1.0)),
    "quintic h2": _quintic((1.2, -1.9), 0.5),
}
# The offline fit's log: the training motions and six more sinusoids drawn once (seed 12), so
# that Theta sees more of its grid than three motions cover. None of the held-out motions.
_rng = np.random.default_rng(12)
EXCITATION_MOTIONS = {
    f"excitation {k + 1}": _sine(
        tuple(np.round(_rng.uniform(-0.5, 0.5, 2), 3)),
        tuple(np.round(_rng.uniform(0.6, 1.4, 2), 3)),
        tuple(np.round(_rng.uniform(0.5, 1.3, 2), 3)),
        tuple(np.round(_rng.uniform(0.0, 2 * math.pi, 2), 3)),
    )
    for k in range(6)
}
del _rng
TUNE_DURATION = 2.0  # [s], as the step tuning
DURATION = 3.0  # [s], as the step experiment
FIT_DURATION = 4.0  # [s] of log per training motion
TUNE_PLANTS = ("certain", "uncertain", "disturbed")  # "disturbed": certain + 40 % torque noise
TUNE_SEEDS = (1, 2)
PLANTS = ("certain", "uncertain", "payload 3 kg")
# The basis term's inputs and grid: 7 triangular sets on each, spanning every motion above.
INPUTS = ("q2", "qd1", "qd2")
GRID = ((-2.5, 2.5), (-10.0, 10.0), (-12.0, 12.0))
SETS = 7
ONLINE_BOUND = 5.0  # [N m]: |theta| of the online law (a third of joint 2's torque limit)
DEFAULT_ADAPTATION_GAIN = registry.DEFAULT_ADAPTATION_GAIN

PROPOSED = registry.PROPOSED
NO_TERM = registry.RETUNED  # the proposed law without a term, tuned on its own
OFFLINE = "Basis MPD+G, offline"
ONLINE = "Basis MPD+G, online"
# label -> (controller, fixed parameters, basis term: None, "offline" or "online"): the
# registry's entries of this experiment
CONTROLLERS: dict[str, tuple[str, dict[str, Any], str | None]] = {
    label: (e.controller, dict(e.fixed), e.basis)
    for label, e in ((label, registry.entry(label)) for label in registry.labels("tracking"))
}
DATA_DIR = "gains/tracking"  # inside the package's data folder
ADAPTATION_GAIN = registry.ADAPTATION_GAIN
# Ablations, not tuned: label -> (the tuned label whose gains they take, parameters changed).
NO_TERM_AT_OFFLINE_GAINS = "Basis MPD+G, offline gains, no term"
ABLATIONS: dict[str, tuple[str, dict[str, Any]]] = {NO_TERM_AT_OFFLINE_GAINS: (OFFLINE, {"theta": 0})}
LABELS = (*CONTROLLERS, *ABLATIONS)  # the rows of the group


INTEGRATORS = ("ours", "mujoco")


def _plant_pair(plant: str):
    """(controller model, plant) of a plant label; ``disturbed`` is the certain plant."""
    from .steps import plants

    arms = plants()
    key = _model_plant(plant)
    if key not in arms:
        raise ValueError(f"unknown plant {plant!r}; choose one of {', '.join([*arms, 'disturbed'])}")
    return arms[key]


def _model_plant(plant: str) -> str:
    """The plant a label stands for: ``disturbed`` is the certain plant (with noise added)."""
    return "certain" if plant == "disturbed" else plant


def _check_integrator(integrator: str) -> None:
    if integrator not in INTEGRATORS:
        raise ValueError(f"unknown integrator {integrator!r}; choose one of {', '.join(INTEGRATORS)}")


# --------------------------------------------------------------------------- the basis term


@functools.cache
def fit_for(plant: str, integrator: str = "ours") -> estimate.BasisFit:
    """The offline basis term of a plant: Theta fitted from the plant's own log.

    The tuned step gains of PD + gravity (``fuzzyarm.experiments.gains``, effort weight 0) drive the plant
    along each of :data:`TRAIN_MOTIONS` and :data:`EXCITATION_MOTIONS` for :data:`FIT_DURATION` s,
    undisturbed; the logs are
    differenced (:func:`fuzzyarm.estimate.samples_from_result`) and Theta is fitted on
    :data:`INPUTS` over :data:`GRID` with :data:`SETS` sets per input
    (:func:`fuzzyarm.estimate.fit`, against the controller's model M^, G^). Cached.

    Parameters
    ----------
    plant : str
        ``"certain"``, ``"uncertain"``, ``"payload 3 kg"`` (or ``"disturbed"``: the certain
        plant's fit).
    integrator : str, optional
        ``"ours"`` (the C++ simulator) or ``"mujoco"`` (MuJoCo's log). Default: ``"ours"``.

    Returns
    -------
    fuzzyarm.estimate.BasisFit
        The fitted term.
    """
    _check_integrator(integrator)
    model, arm = _plant_pair(plant)
    collector = gains.load_spec("PD+G").build(model)
    jobs = []
    for motion in (*TRAIN_MOTIONS.values(), *EXCITATION_MOTIONS.values()):
        q0, qd0 = motion.initial_state()
        jobs.append(sim.Job(arm, collector, motion.reference(), FIT_DURATION, q0=q0, qd0=qd0))
    from .steps import _simulate

    results = _simulate(jobs, integrator)
    logs = [estimate.samples_from_result(r) for r in results]
    samples = {k: np.concatenate([s[k] for s in logs]) for k in logs[0]}
    return estimate.fit(model, samples, inputs=list(INPUTS), terms=SETS, ranges=list(GRID))


def _term(mode: str, plant: str, integrator: str, adaptation_gain: float) -> estimate.BasisTerm:
    if mode == "offline":
        return fit_for(_model_plant(plant), integrator).term()  # one cached fit per plant model
    from ..fuzzy import BasisExpansion

    # the same grid with Theta = 0: the online law starts knowing nothing of B + C
    expansion = BasisExpansion([(lo, hi, SETS) for lo, hi in GRID], 2)
    return estimate.BasisTerm(expansion, list(INPUTS), gamma=adaptation_gain, bound=ONLINE_BOUND)


def build_controller(label: str, spec: ControllerSpec, plant: str, integrator: str = "ours"):
    """The controller of a tracking label for one plant, from its gains.

    Parameters
    ----------
    label : str
        A key of :data:`CONTROLLERS` or :data:`ABLATIONS`.
    spec : fuzzyarm.spec.ControllerSpec
        Its gains, as :func:`load_table` gives them (a basis term's ``basis`` in the ``extra``);
        an ablation takes the spec of the label it ablates.
    plant : str
        The plant label (the basis term is that plant's, :func:`fit_for`).
    integrator : str, optional
        ``"ours"`` or ``"mujoco"``: whose log the basis term is fitted from. Default: ``"ours"``.

    Returns
    -------
    fuzzyarm.control.Controller
        The controller on the plant's controller model.
    """
    if label in ABLATIONS:
        _, changes = ABLATIONS[label]
        spec, mode = spec.with_params(**changes), None
    else:
        mode = CONTROLLERS[label][2]
    model, _ = _plant_pair(plant)
    if mode is None:
        return spec.build(model)
    gain = float(spec.extra.get("basis", {}).get("adaptation_gain", 0.0))
    return spec.build(model, fuzzy_system=_term(mode, plant, integrator, gain))


# --------------------------------------------------------------------------- tuning alike


def free_params(label: str) -> list:
    """The free set of a label: :meth:`fuzzyarm.experiments.registry.ControllerEntry.free_params`
    on the Pelican (the step tuning's bounds, less what has no effect, plus the online law's gain).

    Parameters
    ----------
    label : str
        A key of :data:`CONTROLLERS`.

    Returns
    -------
    list of fuzzyarm.tuning.Param
        The free parameters; an ``adaptation_gain`` is last when there is one.
    """
    limits = _plant_pair("certain")[0].torque_limits
    return registry.entry(label).free_params(limits, registry.EXPERIMENTS["tracking"].order)


def _decode(label: str, free: Sequence[tuning.Param], x: np.ndarray) -> dict:
    """The gains document of a search point: the controller's defaults with the free values set
    (:func:`fuzzyarm.tuning.apply_free`, as :meth:`fuzzyarm.tuning.TuningProblem.decode`)."""
    name, _, mode = CONTROLLERS[label]
    params = tuning.apply_free(_defaults(label), free, x)
    basis: dict = {}
    if "adaptation_gain" in params:  # the online law's gain: of the basis term, not the controller
        basis["adaptation_gain"] = params.pop("adaptation_gain")
    return {"controller": name, "params": params, **({"basis": {"mode": mode, **basis}} if mode else {})}


def _defaults(label: str) -> dict:
    """The controller's default parameters with the label's fixed ones; the online law's gain too."""
    name, fixed, mode = CONTROLLERS[label]
    params = control.default_params(name, _plant_pair("certain")[0], validate=False, **fixed)
    if mode == "online":
        params["adaptation_gain"] = DEFAULT_ADAPTATION_GAIN
    return params


def default_table() -> dict:
    """{label: gains document} on the documented defaults (``reproduce --default-gains``): the
    controllers' default parameters, the online law's gain :data:`DEFAULT_ADAPTATION_GAIN`.

    Returns
    -------
    dict
        Every label of :data:`CONTROLLERS` to its untuned spec.
    """
    return {label: ControllerSpec.from_dict(_decode(label, [], np.zeros(0)), label) for label in CONTROLLERS}


def _tuning_cases() -> list:
    """(motion name, plant label, seeds) of the tuning cases, motion by motion."""
    return [
        (m, p, TUNE_SEEDS if p == "disturbed" else TUNE_SEEDS[:1]) for m in TRAIN_MOTIONS for p in TUNE_PLANTS
    ]


@dataclasses.dataclass(frozen=True)
class _CaseSetup:
    """What one tuning case runs, the same for every candidate: computed once per cost call."""

    model_plant: str  # the plant label the controller's model is built for
    arm: Any  # the simulated plant (a fuzzyarm.models arm)
    reference: Any  # the simulator's reference object
    q0: np.ndarray
    qd0: np.ndarray
    disturbed: bool
    sigma: np.ndarray | float  # torque-noise sigma per joint (0.0 undisturbed)
    seeds: tuple[int, ...]


def tuning_cost(label: str, specs: Sequence[ControllerSpec], threads: int = 0) -> list:
    """The tuning cost of each gains document of a label on the tracking tuning cases.

    The step tuning's cost (:func:`fuzzyarm.tuning.run_cost`: ITAE per unit amplitude
    + 10 x saturated fraction, effort weight 0), averaged over each case's seeds, then over the
    cases (:data:`TRAIN_MOTIONS` x :data:`TUNE_PLANTS`, :data:`TUNE_DURATION` s); one
    :func:`fuzzyarm.sim.simulate_batch` for all.

    Parameters
    ----------
    label : str
        A key of :data:`CONTROLLERS`.
    specs : collections.abc.Sequence of fuzzyarm.spec.ControllerSpec
        The candidates' gains (a basis term's ``basis`` in the ``extra``).
    threads : int, optional
        Simulator threads (0: all cores). Default: ``0``.

    Returns
    -------
    list of float
        One cost per spec.
    """
    cases = _tuning_cases()
    # what a case runs does not depend on the candidate: the reference, start and noise once
    setups = []
    for motion_name, plant, seeds in cases:
        motion = TRAIN_MOTIONS[motion_name]
        _, arm = _plant_pair(plant)
        disturbed = plant == "disturbed"
        q0, qd0 = motion.initial_state()
        setups.append(
            _CaseSetup(
                model_plant=_model_plant(plant),
                arm=arm,
                reference=motion.reference(),
                q0=q0,
                qd0=qd0,
                disturbed=disturbed,
                sigma=motion.disturbance_sigma(arm, TUNE_DURATION) if disturbed else 0.0,
                seeds=tuple(seeds),
            )
        )
    jobs = []
    for spec in specs:
        built: dict = {}  # one controller per plant model of this candidate (the jobs copy it)
        for setup in setups:
            if setup.model_plant not in built:
                built[setup.model_plant] = build_controller(label, spec, setup.model_plant)
            for seed in setup.seeds:
                jobs.append(
                    sim.Job(
                        setup.arm,
                        built[setup.model_plant],
                        setup.reference,
                        TUNE_DURATION,
                        injection="torque" if setup.disturbed else "none",
                        disturbance_sigma=setup.sigma,
                        seed=seed,
                        record=False,
                        q0=setup.q0,
                        qd0=setup.qd0,
                    )
                )
    results = sim.simulate_batch(jobs, threads=threads)
    tau_max = np.asarray(_plant_pair("certain")[0].torque_limits, dtype=float)
    expected = int(round(TUNE_DURATION / 1e-3))
    costs, i = [], 0
    for _ in specs:
        means = []
        for motion_name, _, seeds in cases:
            scale = TRAIN_MOTIONS[motion_name].scale()
            vals = [tuning.run_cost(r, scale, tau_max, expected) for r in results[i : i + len(seeds)]]
            means.append(math.fsum(vals) / len(vals))
            i += len(seeds)
        costs.append(math.fsum(means) / len(means))
    return costs


def tune(
    label: str, budget: dict | None = None, threads: int = 0, progress: Callable[[str], None] = lambda m: None
) -> dict:
    """Tunes one label on the tracking cases with the step tuning's swarm and budget.

    :func:`fuzzyarm.experiments.gains.tune_alike` with the experiment's budget (one particle at the
    controller's defaults) minimizing :func:`tuning_cost` over :func:`free_params`.

    Parameters
    ----------
    label : str
        A key of :data:`CONTROLLERS`.
    budget : dict or None, optional
        ``{"seed", "swarm", "iterations"}`` of the swarm. Default: ``None``,
        the registry's ``EXPERIMENTS["tracking"].budget``.
    threads : int, optional
        Simulator threads (0: all cores). Default: ``0``.
    progress : callable, optional
        Called with a line of text after each generation. Default: does nothing.

    Returns
    -------
    dict
        The gains document (format 2): ``controller``, ``params`` (full), ``format``, ``basis`` (for a basis term:
        ``mode`` and the online ``adaptation_gain``), ``free`` (the labels of the tuned values),
        ``bounds_hit``, ``cost`` and ``budget`` (with ``evaluations``, ``simulations``,
        ``wall_time_s``); :func:`tune_all` adds the ``command`` that wrote it.

    Raises
    ------
    ValueError
        An unknown label.
    """
    if label not in CONTROLLERS:
        raise ValueError(f"unknown tracking controller {label!r}; known: {', '.join(CONTROLLERS)}")
    free = free_params(label)
    return gains.tune_alike(
        "tracking",
        label,
        free,
        _defaults(label),
        lambda x: _decode(label, free, x),
        lambda docs: tuning_cost(label, [ControllerSpec.from_dict(d) for d in docs], threads),
        sum(len(s) for _, _, s in _tuning_cases()),
        budget,
        progress,
    )


def file_name(label: str) -> str:
    """The gains file of a tracking label: ``<key>.json`` (in ``tracking/`` of a gains folder).

    Parameters
    ----------
    label : str
        A key of :data:`CONTROLLERS`.

    Returns
    -------
    str
        The file name.
    """
    return f"{registry.entry(label).key}.json"


def tune_all(
    out_dir: str | os.PathLike,
    only: Sequence[str] | None = None,
    progress: Callable[[str], None] = lambda m: None,
) -> list:
    """Tunes every tracking label (or those in ``only``) and writes ``out_dir/tracking/<key>.json``.

    Parameters
    ----------
    out_dir : str or os.PathLike
        A gains folder (``fuzzyarm tune-all --out``); the files go into its ``tracking/``.
    only : collections.abc.Sequence of str or None, optional
        The labels to tune; ``None``: all. Default: ``None``.
    progress : callable, optional
        Called with a line of text as each label starts. Default: does nothing.

    Returns
    -------
    list of pathlib.Path
        The files written.
    """
    from .. import outputs

    unknown = [label for label in (only or ()) if label not in CONTROLLERS]
    if unknown:
        raise ValueError(f"unknown tracking controller(s) {unknown}; known: {', '.join(CONTROLLERS)}")
    folder = Path(out_dir).expanduser() / "tracking"
    folder.mkdir(parents=True, exist_ok=True)
    files = []
    for label in CONTROLLERS:
        if only is not None and label not in only:
            continue
        progress(f"tracking: {label} -> {folder / file_name(label)}")
        doc = tune(label)
        doc["command"] = (
            f"fuzzyarm tune-all --tracking --only {shlex.quote(label)} --out {shlex.quote(str(out_dir))}"
        )
        files.append(outputs.write_atomic(folder / file_name(label), json.dumps(doc, indent=2) + "\n"))
    return files


def load_table(sources: Sequence[str | os.PathLike] = ()) -> dict:
    """{label: gains document} of the tracking labels: shipped, replaced by ``sources``' own.

    Parameters
    ----------
    sources : collections.abc.Sequence of str or os.PathLike, optional
        ``fuzzyarm tune-all`` folders (``reproduce --gains``); a folder's ``tracking/`` files
        replace the shipped ones. Default: ``()``.

    Returns
    -------
    dict
        Every label of :data:`CONTROLLERS` to its :class:`~fuzzyarm.spec.ControllerSpec`.

    Raises
    ------
    ValueError
        A file that is not a tracking gains document of its label.
    FileNotFoundError
        A label with no file.
    """
    table = {}
    places = [(resources.files("fuzzyarm").joinpath("data", DATA_DIR), f"fuzzyarm/data/{DATA_DIR}")]
    places += [(Path(s) / "tracking", str(Path(s) / "tracking")) for s in sources if Path(s).is_dir()]
    for folder, where in places:
        for label in CONTROLLERS:
            path = folder.joinpath(file_name(label))
            if not path.is_file():
                continue
            spec = gains.read(path, f"{where}/{file_name(label)}", label)
            name, _, mode = CONTROLLERS[label]
            if spec.controller != name:
                raise ValueError(
                    f"{where}/{file_name(label)} is not the tracking gains of {label!r} ({name})"
                )
            if (spec.extra.get("basis") or {}).get("mode") != mode:
                raise ValueError(f"{where}/{file_name(label)}: basis mode must be {mode!r} for {label!r}")
            table[label] = spec
    missing = [label for label in CONTROLLERS if label not in table]
    if missing:
        raise FileNotFoundError(
            f"no tracking gains for {', '.join(missing)}; make them with `fuzzyarm tune-all --tracking`"
        )
    return table


# --------------------------------------------------------------------------- the experiment


def build_cases(seeds: int, controllers: Sequence[str] = LABELS) -> list:
    """The ``tracking`` cases: each held-out motion on each plant of :data:`PLANTS`,
    undisturbed and under the torque disturbance for each seed (``SEED_BASE``, ...).

    Parameters
    ----------
    seeds : int
        Noise draws per disturbed case.
    controllers : collections.abc.Sequence of str, optional
        Labels of :data:`CONTROLLERS` and :data:`ABLATIONS`. Default: all (:data:`LABELS`).

    Returns
    -------
    list of fuzzyarm.experiments.steps.Run
        Cases of group ``"tracking"`` whose ``step`` names a motion of :data:`HELD_OUT_MOTIONS`.
    """
    from .steps import DEFAULT_TN, SEED_BASE

    if isinstance(seeds, bool) or int(seeds) != seeds or seeds < 0:
        raise ValueError(f"seeds must be an integer >= 0, got {seeds!r}")
    unknown = [c for c in controllers if c not in LABELS]
    if unknown:
        raise ValueError(f"unknown tracking controller(s) {unknown}; known: {', '.join(LABELS)}")
    cases = []
    for c in controllers:
        for motion in HELD_OUT_MOTIONS:
            for plant in PLANTS:
                cases.append(Run("tracking", motion, plant, "none", "-", DEFAULT_TN, None, c))
                cases += [
                    Run("tracking", motion, plant, "torque", "amplitude", DEFAULT_TN, SEED_BASE + k, c)
                    for k in range(int(seeds))
                ]
    return cases


def _controller_name(label: str) -> str:
    return CONTROLLERS[ABLATIONS[label][0] if label in ABLATIONS else label][0]


def run_row(case: Run, result, plant) -> dict:
    """The metrics of one tracking run.

    Parameters
    ----------
    case : fuzzyarm.experiments.steps.Run
        The case.
    result : fuzzyarm._core.simulator.SimulationResult2 or ``fuzzyarm.sim.mujoco.MujocoResult``
        Its recorded result.
    plant : fuzzyarm.models.Arm2
        The simulated arm (its true B + C and friction along the run).

    Returns
    -------
    dict
        The fields of ``case``, then ``itae`` (sum over joints), ``itae_per_unit`` (sum_j
        ITAE_j / amplitude_j, the tuning cost's measure), ``rms_error`` [rad] (root-sum-square
        over joints of the RMS error), ``effort`` (sum_j RMS tau_j / tau_max_j),
        ``saturated_pct`` [%], ``torque_variation`` [1/s] (sum_j sum_k ``|tau_j,k+1 - tau_j,k|`` /
        tau_max_j per second: how much the torque chatters), ``diverged``, per joint j
        ``bc_share_j`` (RMS of the plant's B + C / RMS tau_j) and, for a ``fuzzy-pd-gravity``
        controller, ``estimate_error_j`` (RMS(tau_fuzzy - (B + C + friction)) / RMS(B + C +
        friction), the plant's true terms; 1 for the law without a term, NaN for the other
        controllers or where the result has no ``fuzzy_torque``) with its two parts
        ``estimate_rms_diff_j`` and ``estimate_rms_truth_j`` [N m].
    """
    t, q, qd, q_ref, tau = (
        np.asarray(getattr(result, k), dtype=float) for k in ("t", "q", "qd", "q_ref", "torque")
    )
    itae = np.asarray(result.itae, dtype=float)
    tau_max = np.asarray(plant.torque_limits, dtype=float)
    terms = plant.dynamics_terms_batch(q, qd, np.zeros_like(qd))
    bc = terms["coriolis_centrifugal"]
    truth = bc + terms["friction"]
    rms = lambda x: np.sqrt(np.mean(x * x, axis=0))  # noqa: E731
    row = dataclasses.asdict(case)
    row["itae"] = float(np.sum(itae))
    amp = HELD_OUT_MOTIONS[case.step].scale()
    row["itae_per_unit"] = float(np.sum(itae / np.where(amp > 0, amp, 1.0)))  # as tuning.run_cost
    row["rms_error"] = float(np.sqrt(np.sum(rms(q_ref - q) ** 2)))
    row["effort"] = float(np.sum(rms(tau) / tau_max))
    row["saturated_pct"] = 100.0 * result.saturated_samples / max(1, result.samples)
    duration = max(float(t[-1] - t[0]), 1e-3) if len(t) > 1 else 1e-3
    row["torque_variation"] = float(np.sum(np.sum(np.abs(np.diff(tau, axis=0)), axis=0) / tau_max) / duration)
    row["diverged"] = bool(result.diverged)
    tf = getattr(result, "fuzzy_torque", None)
    tf = None if tf is None or _controller_name(case.controller) != "fuzzy-pd-gravity" else np.asarray(tf)
    for j in range(q.shape[1]):
        row[f"bc_share_{j + 1}"] = float(rms(bc[:, j]) / rms(tau[:, j])) if rms(tau[:, j]) > 0 else 0.0
        diff = float(rms(tf[:, j] - truth[:, j])) if tf is not None else float("nan")
        size = float(rms(truth[:, j])) if tf is not None else float("nan")
        row[f"estimate_rms_diff_{j + 1}"], row[f"estimate_rms_truth_{j + 1}"] = diff, size
        row[f"estimate_error_{j + 1}"] = diff / size if size > 0 else float("nan")
    return row


def simulate_cases(
    cases: Sequence[Run],
    table: dict,
    integrator: str = "ours",
    progress: Callable[[str], None] = lambda m: None,
) -> list:
    """Runs the tracking cases; one row (:func:`run_row`) per case.

    Parameters
    ----------
    cases : collections.abc.Sequence of fuzzyarm.experiments.steps.Run
        From :func:`build_cases`.
    table : dict
        The gains, as :func:`load_table` returns.
    integrator : str, optional
        ``"ours"`` (one C++ batch) or ``"mujoco"``. Default: ``"ours"``.
    progress : callable, optional
        Called with a message when the runs start. Default: does nothing.

    Returns
    -------
    list of dict
        The rows, in the order of ``cases``.
    """
    from .steps import _simulate

    _check_integrator(integrator)
    built: dict = {}
    sigmas: dict = {}
    jobs = []
    for case in cases:
        motion = HELD_OUT_MOTIONS[case.step]
        _, arm = _plant_pair(case.plant)
        key = (case.controller, case.plant)
        if key not in built:
            source = ABLATIONS[case.controller][0] if case.controller in ABLATIONS else case.controller
            built[key] = build_controller(case.controller, table[source], case.plant, integrator)
        q0, qd0 = motion.initial_state()
        if case.disturbance == "none":
            sigma = 0.0
        else:  # the same for every controller and seed of a motion and plant
            if (case.step, case.plant) not in sigmas:
                sigmas[(case.step, case.plant)] = motion.disturbance_sigma(arm, DURATION)
            sigma = sigmas[(case.step, case.plant)]
        jobs.append(
            sim.Job(
                arm,
                built[key],
                motion.reference(),
                DURATION,
                injection=case.disturbance,
                disturbance_sigma=sigma,
                seed=0 if case.seed is None else case.seed,
                q0=q0,
                qd0=qd0,
            )
        )
    progress(f"tracking: {len(jobs)} runs of fast motions ({DURATION:g} s each)")
    rows = []
    chunk = 256
    for start in range(0, len(jobs), chunk):
        part = cases[start : start + chunk]
        for case, result in zip(part, _simulate(jobs[start : start + chunk], integrator)):
            rows.append(run_row(case, result, _plant_pair(case.plant)[1]))
    return rows


ROW_COLUMNS = (
    "step",
    "plant",
    "disturbance",
    "seed",
    "controller",
    "itae",
    "itae_per_unit",
    "rms_error",
    "effort",
    "saturated_pct",
    "torque_variation",
    "diverged",
    "bc_share_1",
    "bc_share_2",
    "estimate_error_1",
    "estimate_error_2",
    "estimate_rms_diff_1",
    "estimate_rms_diff_2",
    "estimate_rms_truth_1",
    "estimate_rms_truth_2",
)


def summary_table(rows: Sequence[dict]) -> list:
    """Markdown lines: per controller and plant, the ITAE per unit amplitude under the torque
    noise (each motion's mean over its draws, then their geometric mean with its 95 % interval
    over the motions, :func:`motion_ratio`'s unit) and undisturbed (the geometric mean over the
    motions), then effort, saturation and torque variation over every run.

    Parameters
    ----------
    rows : collections.abc.Sequence of dict
        Rows of :func:`run_row`.

    Returns
    -------
    list of str
        The table's lines, a blank line last.
    """
    header = ["controller"]
    for plant in PLANTS:
        header += [f"{plant}: ITAE/unit, torque noise", f"{plant}: undisturbed"]
    header += ["effort", "saturated %", "torque variation [1/s]", "diverged"]
    body = []
    for c in LABELS:
        mine = select_rows(rows, controller=c)
        if not mine:
            continue
        cells = [c]
        for plant in PLANTS:
            per_motion = [
                mean_of_runs(
                    [r["itae_per_unit"] for r in select_rows(mine, step=m, plant=plant, disturbance="torque")]
                )
                for m in HELD_OUT_MOTIONS
            ]
            per_motion = [v for v in per_motion if not math.isnan(v)]
            calm = [r["itae_per_unit"] for r in select_rows(mine, plant=plant, disturbance="none")]
            # geometric: the motions' values span decades, and an ITAE interval must stay positive
            cells += [
                fmt_interval(stats.ratio_interval(per_motion, [1.0] * len(per_motion)))
                if len(per_motion) > 1
                else fmt(mean_of_runs(per_motion)),
                fmt(stats.ratio_interval(calm, [1.0] * len(calm)).value) if calm else "-",
            ]
        cells += [
            fmt(mean_of_runs([r[k] for r in mine])) for k in ("effort", "saturated_pct", "torque_variation")
        ]
        cells.append(str(sum(bool(r["diverged"]) for r in mine)))
        body.append(cells)
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    return lines + ["| " + " | ".join(row) + " |" for row in body] + [""]


def motion_ratio(
    rows: Sequence[dict],
    a: str,
    b: str,
    metric: str = "itae_per_unit",
    plants: Sequence[str] = PLANTS,
    disturbance: str = "torque",
) -> stats.Interval:
    """a / b with the motion as the unit: per (motion, plant), the geometric mean of the paired
    ratios over its noise draws (one run undisturbed); then their geometric mean with the 95 %
    Student-t interval over the motions and plants.

    Parameters
    ----------
    rows : collections.abc.Sequence of dict
        Rows of :func:`run_row`.
    a, b : str
        The two labels.
    metric : str, optional
        The row field compared (positive). Default: ``"itae_per_unit"``.
    plants : collections.abc.Sequence of str, optional
        The plants pooled. Default: :data:`PLANTS`.
    disturbance : str, optional
        ``"torque"`` or ``"none"``. Default: ``"torque"``.

    Returns
    -------
    fuzzyarm.stats.Interval
        The ratio, its interval and ``n`` = motions x plants.

    Raises
    ------
    ValueError
        A motion and plant with no shared runs of ``a`` and ``b``.
    """
    per = [
        paired_ratio(rows, a, b, metric, group="tracking", step=m, plant=p, disturbance=disturbance).value
        for m in HELD_OUT_MOTIONS
        for p in plants
    ]
    return stats.ratio_interval(per, [1.0] * len(per))


MISMATCHED = ("uncertain", "payload 3 kg")  # plants whose model (computed torque's too) is wrong


def _pooled_estimate_error(rows: Sequence[dict], controller: str, joint: int) -> float:
    """RMS(tau_fuzzy - truth) / RMS(truth) over all samples of the undisturbed certain-plant runs."""
    rs = select_rows(rows, controller=controller, plant="certain", disturbance="none")
    diff = [r[f"estimate_rms_diff_{joint}"] for r in rs]
    truth = [r[f"estimate_rms_truth_{joint}"] for r in rs]
    if not rs or any(math.isnan(v) for v in diff + truth):
        return float("nan")
    return math.sqrt(math.fsum(d * d for d in diff) / math.fsum(t * t for t in truth))


def _gap_text(start: stats.Interval, learned: stats.Interval, name: str) -> str:
    """The share of the log-gap start / computed torque that the learned term removes."""
    if start.value <= 1.0:
        return (
            f"{name} is not behind computed torque here ({fmt_interval(start)}), so there is no gap to close"
        )
    share = 100 * math.log(start.value / learned.value) / math.log(start.value)
    words = (
        f"goes past computed torque ({fmt(share)} % of the log-gap)"
        if share > 100
        else f"widens the gap ({fmt(share)} %)"
        if share < 0
        else f"closes {fmt(share)} % of the log-gap"
    )
    return f"{name} / computed torque {fmt_interval(start)}: the learned term {words}"


def claims(rows: Sequence[dict]) -> list[Claim]:
    """The verdicts of the tracking group (the same form as :func:`fuzzyarm.experiments.claims.claims`).

    Every ratio is :func:`motion_ratio` of the ITAE per unit amplitude: the motion is the unit,
    the interval is over the held-out motions. "Does as well as" holds where the interval stays
    at or below 1.1 (:func:`fuzzyarm.stats.verdict_within`, the rule of the "partly model-free"
    claim); a claim tested in several conditions holds only where it holds in each
    (:func:`fuzzyarm.stats.combined_verdict`, "mixed" otherwise).

    Parameters
    ----------
    rows : collections.abc.Sequence of dict
        Rows of :func:`run_row`, for every label of :data:`LABELS` on every plant of
        :data:`PLANTS`, undisturbed and under the torque noise.

    Returns
    -------
    list of fuzzyarm.experiments.verdicts.Claim
        The claims, their verdicts and evidence rows.

    Raises
    ------
    ValueError
        ``rows`` lacks a label or a plant the claims compare.
    """
    missing = [c for c in LABELS if not select_rows(rows, controller=c)]
    missing += [p for p in PLANTS if not select_rows(rows, plant=p)]
    if missing:
        raise ValueError(f"the tracking claims need runs of every label and plant; missing: {missing}")
    out: list[Claim] = []
    n = len(HELD_OUT_MOTIONS)
    calm = select_rows(rows, controller="CTC", plant="certain", disturbance="none")
    share = {j: [r[f"bc_share_{j}"] for r in calm] for j in (1, 2)}
    share_text = (
        "Under computed torque on the certain plant, B + C is "
        + " and ".join(f"{fmt(min(v))} to {fmt(max(v))} of joint {j}'s RMS torque" for j, v in share.items())
        + f" on the {n} held-out motions (tracking.md has every plant)."
    )
    conditions = (("none", "undisturbed"), ("torque", "torque noise"))
    per_motion = (
        f"ITAE per unit amplitude; n is the {n} held-out motions (under noise each motion is first averaged "
        "over its 20 paired draws)."
    )

    def chatter(c: str, **match) -> str:
        rs = select_rows(rows, controller=c, **match)
        return (
            f"saturated {fmt(mean_of_runs([r['saturated_pct'] for r in rs]))} % of the samples, torque "
            f"variation {fmt(mean_of_runs([r['torque_variation'] for r in rs]))}/s"
        )

    # 1. the gap to computed torque on the plant where computed torque's B + C is exact
    evidence: list[Evidence] = []
    notes = [share_text, per_motion]
    for dist, words in conditions:
        off_ct = motion_ratio(rows, OFFLINE, "CTC", plants=("certain",), disturbance=dist)
        no_term = motion_ratio(rows, NO_TERM, "CTC", plants=("certain",), disturbance=dist)
        pd = motion_ratio(rows, "PD+G", "CTC", plants=("certain",), disturbance=dist)
        where = f"certain, {words}"
        evidence += [
            Evidence("learned / computed torque", where, off_ct, AS_WELL),
            Evidence("the law without a term / computed torque", where, no_term),
            Evidence("PD + gravity / computed torque", where, pd),
        ]
        notes += [
            f"{words.capitalize()}: {_gap_text(no_term, off_ct, 'the law without a term')} (that gap is B + C); "
            f"{_gap_text(pd, off_ct, 'PD + gravity')} (that gap is also the inertial feedforward M^ qdd_d).",
            f"{words.capitalize()}: learned {chatter(OFFLINE, plant='certain', disturbance=dist)}; computed "
            f"torque {chatter('CTC', plant='certain', disturbance=dist)}.",
        ]
    evidence += [
        Evidence(
            "learned / computed torque", f"{p}, torque noise", motion_ratio(rows, OFFLINE, "CTC", plants=(p,))
        )
        for p in MISMATCHED
    ]
    notes += [
        "Holds where the learned term's interval stays at or below 1.1 on the certain plant. The last rows are "
        "where computed torque's model is wrong too.",
        "The learned term is the only part given data from the plant it is tested on (its own log, the held-out "
        "3 kg plant's too).",
    ]
    out.append(
        make_claim(
            "(Fast tracking) On fast motions, the learned fuzzy term (offline) closes the gap to computed torque, "
            "which knows B + C exactly.",
            evidence,
            notes,
        )
    )

    def per_plant(a: str, b: str, measure: str, rule: str) -> list[Evidence]:
        """a / b under the noise on each plant, one deciding row each."""
        return [Evidence(measure, p, motion_ratio(rows, a, b, plants=(p,)), rule) for p in PLANTS]

    # 2. the learned term against the Mamdani term, plant by plant; and what it earns at its gains
    evidence = per_plant(OFFLINE, PROPOSED, "learned / Mamdani", BETTER)
    for p in PLANTS:
        evidence += [
            Evidence(
                "learned / the law without a term", p, motion_ratio(rows, OFFLINE, NO_TERM, plants=(p,))
            ),
            Evidence(
                "Mamdani / the law without a term", p, motion_ratio(rows, PROPOSED, NO_TERM, plants=(p,))
            ),
        ]
    evidence += [
        Evidence(
            "learned / its own gains, term removed",
            p,
            motion_ratio(rows, OFFLINE, NO_TERM_AT_OFFLINE_GAINS, plants=(p,)),
        )
        for p in PLANTS
    ]
    out.append(
        make_claim(
            "(Fast tracking) The learned term tracks better than the Mamdani term of the proposed controller.",
            evidence,
            [
                "Under the torque noise. " + per_motion,
                "The law without a term is theta = 0, tuned on its own; the last rows are what the learned term "
                "itself earns at its tuned gains.",
                "On the payload plants the fit's target tau - M^ qdd - G^ also holds the model's inertia and "
                "gravity errors, which depend on q1 and qdd, neither among the term's inputs (q2, qd1, qd2).",
            ],
        )
    )
    # 3. online against offline
    evidence = per_plant(ONLINE, OFFLINE, "online / offline", AS_WELL)
    evidence.append(
        Evidence("online / the law without a term", "every plant", motion_ratio(rows, ONLINE, NO_TERM))
    )
    errors = {c: [_pooled_estimate_error(rows, c, j) for j in (1, 2)] for c in (OFFLINE, ONLINE, PROPOSED)}
    if all(not math.isnan(v) for vs in errors.values() for v in vs):
        est_text = (
            "RMS(tau_fuzzy - (B + C + friction)) / RMS(B + C + friction), the plant's true terms, over the "
            "undisturbed certain-plant runs (joint 1, joint 2): "
            + "; ".join(
                f"{k} {fmt(errors[c][0])}, {fmt(errors[c][1])}"
                for k, c in (("offline", OFFLINE), ("online", ONLINE), ("Mamdani", PROPOSED))
            )
            + "."
        )
    else:
        est_text = "This plant does not record tau_fuzzy, so the estimate itself is not measured here."
    out.append(
        make_claim(
            "(Fast tracking) Adapted online from Theta = 0 within one 3 s run, the term does as well as the offline fit.",
            evidence,
            [
                "Under the torque noise; holds where the interval stays at or below 1.1. " + per_motion,
                est_text,
            ],
        )
    )
    # 4. effort and chatter beside accuracy
    evidence = [
        Evidence(f"effort, {c} / computed torque", p, motion_ratio(rows, c, "CTC", "effort", plants=(p,)))
        for c in ("PD+G", PROPOSED, OFFLINE, ONLINE)
        for p in ("certain", "uncertain")
    ]
    diverged = sum(bool(r["diverged"]) for r in rows)
    out.append(
        make_claim(
            "(Fast tracking) The price: torque beside accuracy.",
            evidence,
            [
                "Under the torque noise. Effort: the sum over joints of RMS torque / torque limit.",
                "Over all its runs, computed torque: "
                + chatter("CTC")
                + "; "
                + "; ".join(f"{c}: {chatter(c)}" for c in ("PD+G", PROPOSED, OFFLINE, ONLINE))
                + ".",
                f"Runs that diverged: {diverged} of {len(rows)}.",
            ],
        )
    )
    return out


def _motion_text(motion: Motion) -> str:
    p = motion.keywords
    v = lambda x: "(" + ", ".join(f"{float(a):g}" for a in x) + ")"  # noqa: E731
    if motion.kind == "sinusoid":
        return (
            f"sinusoid: offset {v(p['offset'])} rad, amplitude {v(p['amplitude'])} rad, "
            f"frequency {v(p['frequency'])} Hz, phase {v(p['phase'])} rad"
        )
    return f"quintic from {v(p['q0'])} to {v(p['q_f'])} rad in {float(p['duration']):g} s"


def readme_excerpt(rows: Sequence[dict]) -> str:
    """The two tables docs/results.md quotes: the share of B + C on each held-out motion and the
    results (:func:`summary_table`), each under a ``###`` heading.

    Parameters
    ----------
    rows : collections.abc.Sequence of dict
        Rows of :func:`run_row`.

    Returns
    -------
    str
        Markdown, ending with a newline.
    """
    lines = [
        "### Share of B + C in the torque",
        "",
        "RMS of the plant's B + C / RMS torque, under computed torque, undisturbed, on each held-out motion:",
        "",
        "| motion | " + " | ".join(f"{p}: joint 1, joint 2" for p in PLANTS) + " |",
        "|---|" + "---|" * len(PLANTS),
    ]
    for m in HELD_OUT_MOTIONS:
        cells = []
        for p in PLANTS:
            r = select_rows(rows, controller="CTC", step=m, plant=p, disturbance="none")
            cells.append(f"{fmt(r[0]['bc_share_1'])}, {fmt(r[0]['bc_share_2'])}" if r else "-")
        lines.append(f"| {m} | " + " | ".join(cells) + " |")
    lines += [
        "",
        "### Tracking error and effort on the held-out motions",
        "",
        "ITAE per unit amplitude (sum_j ITAE_j / amplitude_j), geometric mean over the "
        f"{len(HELD_OUT_MOTIONS)} held-out motions: under the torque noise with its 95 % interval over the motions "
        "(each motion first averaged over its draws), and undisturbed. Over every run of the controller: effort "
        "(sum over joints of RMS torque / torque limit), saturated share of samples, torque variation (sum over "
        "joints of the total variation of tau / torque limit, per second) and diverged runs.",
        "",
    ]
    lines += summary_table(rows)
    return "\n".join(lines)


def markdown(rows: Sequence[dict], table: dict, plant: str, seeds: int) -> str:
    """The text of ``tracking.md``: the motions, the share of B + C, the results and the tuning.

    Parameters
    ----------
    rows : collections.abc.Sequence of dict
        Rows of :func:`run_row`.
    table : dict
        The gains, as :func:`load_table` returns.
    plant : str
        The integrator (``"ours"`` or ``"mujoco"``), for the title.
    seeds : int
        Noise draws per disturbed case.

    Returns
    -------
    str
        Markdown, ending with a newline.
    """
    from .steps import SEED_BASE

    lines = [
        "<!-- generated by `fuzzyarm reproduce` -->",
        "",
        "# Fast tracking: where B + C matters (fuzzyarm.experiments.tracking)",
        "",
        f"Pelican, {DURATION:g} s at 1 kHz, plant integrator: {plant}; {seeds} torque-noise draws (seeds "
        f"{SEED_BASE}-{SEED_BASE + seeds - 1}, sigma = 40 % of the RMS of G(q_d(t))) per disturbed case. Every "
        f"controller tuned alike on the training motions ({', '.join(TRAIN_MOTIONS)}: certain, uncertain and "
        "disturbed plant, 2 s, the step tuning's cost and budget); the runs below are on motions neither the "
        "tuner nor the fit saw.",
        "",
        "## Motions",
        "",
    ]
    for group, motions in (("training (tuner and fit)", TRAIN_MOTIONS), ("held out", HELD_OUT_MOTIONS)):
        lines += [f"- {name} ({group}): {_motion_text(m)}" for name, m in motions.items()]
    lines += [
        f"- the fit's log also has {len(EXCITATION_MOTIONS)} excitation sinusoids (seeded, "
        "`tracking.EXCITATION_MOTIONS`)",
        "",
    ]
    lines += readme_excerpt(rows).splitlines() + [""]
    lines += [
        "## Tuning (`fuzzyarm tune-all --tracking`; the command of each is in its file)",
        "",
        "| controller | cost | tuned | bounds hit |",
        "|---|---|---|---|",
    ]
    for label in CONTROLLERS:
        spec = table[label]
        info = spec.extra  # what the tuner recorded beside the gains
        tuned = ", ".join(f"{k} = {fmt(v)}" for k, v in tuning.tuned_values(spec.to_dict()).items())
        lines.append(
            f"| {label} | {fmt(info['cost']) if 'cost' in info else '-'} | {tuned or 'documented defaults'} | "
            f"{', '.join(info.get('bounds_hit', [])) or 'none'} |"
        )
    return "\n".join(lines) + "\n"
