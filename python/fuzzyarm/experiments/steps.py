"""The experiment of ``fuzzyarm reproduce``: what is compared, the cases, the runs.

* what is compared: every controller of the paper tuned alike (:mod:`fuzzyarm.experiments.gains`) and the
  ablations of the proposed controller (its tuned gains with one part changed);
* the cases: four groups (``paper``, ``held-out``, ``readings``, ``pareto``, see
  :mod:`fuzzyarm.experiments.reproduce`), each disturbed case over paired noise draws;
* the runs: one C++ batch per chunk of cases, reduced to one row of metrics per run;
* summaries over seeds and the paired ratios the claims are made of (:mod:`fuzzyarm.stats`).
"""

from __future__ import annotations

import dataclasses
import json
import math
import os
from collections.abc import Iterable, Sequence
from pathlib import Path
from typing import Any, Callable

import numpy as np

from .. import metrics, sim, stats, tuning
from ..spec import ControllerSpec
from . import gains

# --------------------------------------------------------------------------- what is compared

TUNED = tuple(gains.TUNED)
PROPOSED = "Fuzzy MPD+G (7)"
BASELINE = "PD+G"
RETUNED = next(iter(gains.ABLATION_RETUNED))
UNTUNED = "Fuzzy MPD+G (7), untuned defaults"
# Ablations: the proposed controller's tuned gains with one part changed.
ABLATIONS: dict[str, dict[str, Any]] = {
    "Fuzzy MPD+G (7), theta = 0": {"theta": 0.0},
    "Fuzzy MPD+G (7), alpha off": {"tuning_mode": "off"},
    "Fuzzy MPD+G (7), alpha literal eq. 30": {"tuning_mode": "literal"},
    "Fuzzy MPD+G (7), derivative kick": {"derivative_kick": True},
    "Fuzzy MPD+G (7), M^ = I": {"inertia": "identity"},
}
CONTROLLERS = TUNED + (RETUNED,) + tuple(ABLATIONS) + (UNTUNED,)

# --------------------------------------------------------------------------- the cases

STEPS = {"small": (math.pi / 10, math.pi / 30), "large": (math.pi / 2, math.pi / 4)}
HELD_OUT_STEPS = {
    "h1": (math.pi / 4, math.pi / 6),
    "h2": (-math.pi / 6, math.pi / 3),
    "h3": (math.pi / 3, -math.pi / 4),
}
PAPER_PLANTS = ("certain", "uncertain")
HELD_OUT_PLANTS = ("certain", "payload 1 kg", "payload 3 kg")
DURATION = 3.0
SEEDS = 20
SEED_BASE = 1000  # the tuner used seeds 1 and 2
DISTURBANCE_FRACTION = 0.40
DEFAULT_TN = 1e-3
READING_TNS = (1e-3, 1e-2, 1e-1)
PARETO_SEEDS = 5
TAIL_WINDOW = 1.0  # [s]: the fluctuation index is the error's standard deviation over the last second


def tuning_problem(
    targets: Sequence[Sequence[float]] = ((math.pi / 10, math.pi / 30), (math.pi / 2, math.pi / 4)),
    scenarios: Sequence[str] = ("certain", "uncertain", "disturbed"),
    seeds: Sequence[int] = (1, 2),
    controller: str = "fuzzy-pd-gravity",
    fixed: dict | None = None,
    free: list | None = None,
    **options,
) -> tuning.TuningProblem:
    """The shipped tuning problem: steps to each target on each scenario (``disturbed`` =
    certain plant with the paper's 40 % torque disturbance), ``seeds`` for the noisy ones.

    Parameters
    ----------
    targets : collections.abc.Sequence of collections.abc.Sequence of float, optional
        Step targets from home [rad]. Default: ``((pi/10, pi/30), (pi/2, pi/4))``.
    scenarios : collections.abc.Sequence of str, optional
        Scenario names (:meth:`fuzzyarm.tuning.Case.parse`). Default: ``("certain", "uncertain", "disturbed")``.
    seeds : collections.abc.Sequence of int, optional
        Noise seeds of every case (only the first runs on a case without noise).
        Default: ``(1, 2)``.
    controller : str, optional
        The controller's name. Default: ``"fuzzy-pd-gravity"``.
    fixed : dict or None, optional
        Fixed controller parameters (its ``rule_base`` also picks the default free set).
        Default: ``None``.
    free : list of fuzzyarm.tuning.Param or None, optional
        The free parameters. Default: ``None`` (:func:`fuzzyarm.tuning.default_free_params` with the Pelican's torque limits).
    **options
        Further :class:`fuzzyarm.tuning.TuningProblem` fields (``duration``, ``Ts``, ``effort_weight``...).

    Returns
    -------
    fuzzyarm.tuning.TuningProblem
        The problem, one case per target and scenario (target by target).

    Raises
    ------
    ValueError
        If a scenario, the controller or a parameter is invalid.
    """
    fixed = dict(fixed or {})
    if free is None:
        limits = sim.scenario("certain")[0].torque_limits  # the Pelican's, as every scenario's model
        free = tuning.default_free_params(
            controller, fixed.get("rule_base", "7"), fixed, torque_limits=limits
        )
    cases = [tuning.Case.parse(s, t, seeds) for t in targets for s in scenarios]
    return tuning.TuningProblem(controller, free, cases, fixed, **options)


@dataclasses.dataclass(frozen=True)
class Run:
    """One closed-loop run: which group, step, plant, disturbance (injection, reading, Tn),
    noise seed (None without disturbance), controller and effort weight of its gains.

    Parameters
    ----------
    group : str
        ``"paper"``, ``"held-out"``, ``"readings"``, ``"pareto"`` or ``"tracking"`` (see
        :mod:`fuzzyarm.experiments.reproduce`).
    step : str
        A key of :data:`STEPS` or :data:`HELD_OUT_STEPS` (the target: :func:`q_target`); in the
        ``tracking`` group, a motion of :data:`fuzzyarm.experiments.tracking.HELD_OUT_MOTIONS`.
    plant : str
        A key of :func:`plants`.
    disturbance : str
        The injection: ``"none"``, ``"torque"`` or ``"reference"``.
    reading : str
        The reading of "40 %" (:func:`disturbance_sigma`): ``"amplitude"`` or ``"power"``;
        ``"-"`` without disturbance.
    Tn : float
        Hold time of the disturbance samples [s].
    seed : int or None
        Seed of the noise draw; None without disturbance.
    controller : str
        A label of :data:`CONTROLLERS`.
    effort_weight : float, optional
        The effort weight the controller's gains were tuned under. Default: ``0.0``.
    """

    group: str
    step: str
    plant: str
    disturbance: str  # none | torque | reference
    reading: str  # amplitude | power ("-" without disturbance)
    Tn: float
    seed: int | None
    controller: str
    effort_weight: float = 0.0

    @property
    def condition(self) -> tuple:
        """Everything but the seed: the runs a mean over seeds is taken over."""
        return (
            self.group,
            self.step,
            self.plant,
            self.disturbance,
            self.reading,
            self.Tn,
            self.controller,
            self.effort_weight,
        )


def q_target(step: str) -> tuple:
    """The target joint positions of a named step (the steps start at home, zeros).

    Parameters
    ----------
    step : str
        A key of :data:`STEPS` or :data:`HELD_OUT_STEPS`.

    Returns
    -------
    tuple of float
        The two joints' targets [rad].

    Raises
    ------
    KeyError
        ``step`` is in neither table.
    """
    return STEPS.get(step) or HELD_OUT_STEPS[step]


def _seeds(n: int) -> list:
    return [SEED_BASE + k for k in range(n)]


def _disturbed(group, step, plant, controller, seeds, injection, reading="amplitude", Tn=DEFAULT_TN, w=0.0):
    return [Run(group, step, plant, injection, reading, Tn, s, controller, w) for s in seeds]


def build_cases(
    seeds: int = SEEDS,
    groups: Sequence[str] = ("paper", "held-out", "readings", "pareto"),
    controllers: Sequence[str] = CONTROLLERS,
) -> list:
    """The cases of the experiment, controller by controller.

    For each controller of ``controllers`` and each group of ``groups``:

    - ``paper``: each step of :data:`STEPS` on each plant of :data:`PAPER_PLANTS`, undisturbed,
      and under the torque and the reference disturbance (``amplitude`` reading, Tn =
      :data:`DEFAULT_TN`) for each seed;
    - ``held-out``: each step of :data:`HELD_OUT_STEPS` on each plant of
      :data:`HELD_OUT_PLANTS`, undisturbed and (except for the ablations and the untuned row)
      under the torque disturbance for each seed;
    - ``readings`` (controllers of :data:`TUNED` only): the small step on the certain plant under
      each injection, reading and Tn of :data:`READING_TNS`, for each seed;
    - ``pareto`` (controllers of :data:`TUNED` only): for each effort weight of
      :data:`fuzzyarm.experiments.gains.EFFORT_WEIGHTS`, the held-out steps on the held-out plants undisturbed,
      and on the certain plant under the torque disturbance for at most :data:`PARETO_SEEDS` seeds.

    Parameters
    ----------
    seeds : int, optional
        Noise draws per disturbed case: the seeds ``SEED_BASE, SEED_BASE + 1, ...``. Default:
        ``SEEDS`` (20).
    groups : collections.abc.Sequence of str, optional
        The groups to build. Default: all four.
    controllers : collections.abc.Sequence of str, optional
        Labels of :data:`CONTROLLERS`. Default: ``CONTROLLERS``.

    Returns
    -------
    list of fuzzyarm.experiments.steps.Run
        The cases, in the order above.
    """
    cases = []
    ss = _seeds(seeds)
    for c in controllers:
        if "paper" in groups:
            for step in STEPS:
                for plant in PAPER_PLANTS:
                    cases.append(Run("paper", step, plant, "none", "-", DEFAULT_TN, None, c))
                    for inj in ("torque", "reference"):
                        cases += _disturbed("paper", step, plant, c, ss, inj)
        if "held-out" in groups:
            for step in HELD_OUT_STEPS:
                for plant in HELD_OUT_PLANTS:
                    cases.append(Run("held-out", step, plant, "none", "-", DEFAULT_TN, None, c))
                    if c not in ABLATIONS and c != UNTUNED:  # ablations: undisturbed held-out cases only
                        cases += _disturbed("held-out", step, plant, c, ss, "torque")
        if "readings" in groups and c in TUNED:
            for inj in ("torque", "reference"):
                for reading in ("amplitude", "power"):
                    for Tn in READING_TNS:
                        cases += _disturbed("readings", "small", "certain", c, ss, inj, reading, Tn)
        if "pareto" in groups and c in TUNED:
            for w in gains.EFFORT_WEIGHTS:
                for step in HELD_OUT_STEPS:
                    for plant in HELD_OUT_PLANTS:
                        cases.append(Run("pareto", step, plant, "none", "-", DEFAULT_TN, None, c, w))
                    cases += _disturbed(
                        "pareto", step, "certain", c, _seeds(min(seeds, PARETO_SEEDS)), "torque", w=w
                    )
    return cases


def plants() -> dict:
    """Plant label -> (controller model, plant).

    The controller model is always the nominal Pelican with the scenario friction;
    ``uncertain`` adds 2 kg and 20 % friction (tuned on), ``payload 1 kg`` / ``payload 3 kg``
    only the mass (held out).

    Returns
    -------
    dict
        ``{"certain", "uncertain", "payload 1 kg", "payload 3 kg"}`` to ``(model, plant)``, two
        :class:`fuzzyarm.models.Arm2` (see :func:`fuzzyarm.sim.scenario`).
    """
    model, certain = sim.scenario("certain")
    _, uncertain = sim.scenario("uncertain")
    return {
        "certain": (model, certain),
        "uncertain": (model, uncertain),
        "payload 1 kg": (model, model.with_tip_payload(1.0)),
        "payload 3 kg": (model, model.with_tip_payload(3.0)),
    }


def disturbance_sigma(
    plant, q_target, injection: str, reading: str, Tn: float, fraction: float = DISTURBANCE_FRACTION
) -> np.ndarray:
    """sigma of the band-limited white noise for one reading of the paper's "40 %".

    ``amplitude``: sigma = fraction U; ``power``: Simulink noise power P = fraction U^2, whose
    samples have variance P / Tn, so sigma = U sqrt(fraction / Tn). U as in
    :func:`fuzzyarm.sim.paper_disturbance` (``|G(q_d)|`` at the torque, the step at the reference).

    Parameters
    ----------
    plant : fuzzyarm.models.Arm
        The simulated arm.
    q_target : array_like
        The step's target [rad], shape ``(dof,)`` (the step starts at zeros).
    injection : str
        ``"torque"`` or ``"reference"`` (``"none"`` gives zeros).
    reading : str
        ``"amplitude"`` or ``"power"``.
    Tn : float
        Hold time of the noise samples [s] (used by the ``power`` reading).
    fraction : float, optional
        The paper's share. Default: ``DISTURBANCE_FRACTION`` (0.40).

    Returns
    -------
    numpy.ndarray
        sigma per joint, shape ``(dof,)``: [N m] at the torque, [rad] at the reference.

    Raises
    ------
    ValueError
        ``reading`` is neither ``amplitude`` nor ``power``, or ``injection`` is unknown.
    """
    U = sim.paper_disturbance(plant, q_target, injection, 1.0)
    if reading == "amplitude":
        return fraction * U
    if reading == "power":
        return U * math.sqrt(fraction / Tn)
    raise ValueError(f"unknown reading {reading!r}; choose amplitude or power")


# --------------------------------------------------------------------------- gains


def load_gains(sources: Sequence[str | os.PathLike] = ()) -> dict:
    """{(label, effort weight): spec}: the shipped gains, replaced by those in ``sources``.

    Each source is a ``fuzzyarm tune`` file, a ``fuzzyarm tune-all`` folder, or a JSON object
    ``{"controllers": {label: spec}}``; later sources replace earlier ones. A file whose
    controller matches no label is an error.

    Parameters
    ----------
    sources : collections.abc.Sequence of str or os.PathLike, optional
        The ``--gains`` arguments of ``fuzzyarm reproduce``. Default: ``()``, the shipped gains.

    Returns
    -------
    dict
        ``(label, effort weight)`` to its :class:`~fuzzyarm.spec.ControllerSpec` (the rest of
        the file in its ``extra``, as :func:`fuzzyarm.experiments.gains.read` gives it), for every shipped entry
        (``fuzzyarm.experiments.gains.entries()``) and any other a source adds.

    Raises
    ------
    ValueError
        A folder with no gains file, an unreadable or invalid file, or an unknown controller or
        label.
    FileNotFoundError
        Some shipped entry has gains neither shipped nor in ``sources``.
    """
    table = {}
    for label, w in gains.entries():
        try:
            table[(label, w)] = gains.load_spec(label, w)
        except FileNotFoundError:
            pass  # may come from a source; checked below
    for src in sources:
        path = Path(src)
        if path.is_dir():
            found = 0
            for label, w in gains.entries():
                if (path / gains.file_name(label, w)).exists():
                    table[(label, w)] = gains.load_spec(label, w, path)
                    found += 1
            if not found:
                raise ValueError(f"--gains {path}: no gains files of `fuzzyarm tune-all` in this folder")
            continue
        try:
            doc = json.loads(path.read_text())
        except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
            raise ValueError(f"cannot read --gains {path}: {exc}") from None
        if isinstance(doc, dict) and isinstance(doc.get("controllers"), dict):
            for label, spec in doc["controllers"].items():
                if label not in CONTROLLERS or label in ABLATIONS or label == UNTUNED:
                    raise ValueError(
                        f"--gains {path}: unknown controller label {label!r}; "
                        f"known: {', '.join([*TUNED, RETUNED])}"
                    )
                checked = gains.tuning.parse_gains(json.dumps(spec), f"{path}: {label}")
                table[(label, _effort_weight_of(checked))] = ControllerSpec.from_dict(checked, label)
            continue
        spec = ControllerSpec.from_dict(gains.tuning.parse_gains(json.dumps(doc), str(path)))
        label = _label_of(spec, path)
        table[(label, _effort_weight_of(doc))] = spec.with_label(label)
    missing = [gains.file_name(label, w) for label, w in gains.entries() if (label, w) not in table]
    if missing:
        raise FileNotFoundError(
            f"no gains for {len(missing)} controllers ({', '.join(missing[:3])}, ...); "
            "make them with `fuzzyarm tune-all` and pass the folder with --gains"
        )
    return table


def _effort_weight_of(doc: dict) -> float:
    """The effort weight a gains document was tuned at (0 where it names none)."""
    return float(doc.get("problem", {}).get("effort_weight", 0.0))


def _label_of(spec: ControllerSpec, path) -> str:
    """The label a gains file's controller stands for; the proposed controller's rule base and
    theta are read from its full parameters (the file's over the documented defaults)."""
    name = spec.controller
    if name == "fuzzy-pd-gravity":
        try:
            full = spec.parameters(plants()["certain"][0])
        except (TypeError, ValueError) as exc:
            raise ValueError(f"--gains {path}: {exc}") from None
        if full.rule_base == "7" and not np.any(full.theta):
            return RETUNED
        return f"Fuzzy MPD+G ({full.rule_base})"
    for label, (controller, _) in gains.TUNED.items():
        if controller == name:
            return label
    raise ValueError(f"--gains {path}: unknown controller {name!r}")


# The untuned row: the proposed controller on its documented defaults (the label is only a label).
UNTUNED_SPEC = ControllerSpec("fuzzy-pd-gravity", {"rule_base": "7"}, UNTUNED)


def controller_spec(
    label: str, table: dict, effort_weight: float = 0.0, defaults: bool = False
) -> ControllerSpec:
    """The spec (controller, parameters, ``label``) of a label of :data:`CONTROLLERS`.

    Its tuned gains from ``table`` (or, with ``defaults``, only its fixed parameters over the
    documented defaults); an ablation is the proposed controller's spec with one part changed
    (:data:`ABLATIONS`); the untuned row is always the documented defaults.

    Parameters
    ----------
    label : str
        A label of :data:`CONTROLLERS`.
    table : dict
        The gains, as :func:`load_gains` returns.
    effort_weight : float, optional
        The effort weight of the gains. Default: ``0.0``.
    defaults : bool, optional
        Ignore ``table``: the fixed parameters over the documented defaults. Default: ``False``.

    Returns
    -------
    fuzzyarm.spec.ControllerSpec
        The spec, labelled ``label``.

    Raises
    ------
    KeyError
        ``label`` is unknown, or ``table`` has no gains for it at ``effort_weight``.
    """
    if label == UNTUNED:
        return UNTUNED_SPEC
    if label in ABLATIONS:
        proposed = controller_spec(PROPOSED, table, effort_weight, defaults)
        return proposed.with_params(**ABLATIONS[label]).with_label(label)
    name, fixed = gains.TUNED.get(label) or gains.ABLATION_RETUNED[label]
    if defaults:
        return ControllerSpec(name, fixed, label)
    return table[(label, effort_weight)].with_label(label)


def controller_params(label: str, table: dict, effort_weight: float = 0.0, defaults: bool = False) -> tuple:
    """(controller name, parameters) of a label of :data:`CONTROLLERS` (see :func:`controller_spec`).

    Parameters
    ----------
    label : str
        A label of :data:`CONTROLLERS`.
    table : dict
        The gains, as :func:`load_gains` returns.
    effort_weight : float, optional
        The effort weight of the gains. Default: ``0.0``.
    defaults : bool, optional
        Ignore ``table``: the fixed parameters over the documented defaults. Default: ``False``.

    Returns
    -------
    tuple
        ``(name, params)``: the controller name (``"pd-gravity"``...) and a dict of its parameters.
    """
    spec = controller_spec(label, table, effort_weight, defaults)
    return spec.controller, dict(spec.params)


# --------------------------------------------------------------------------- running


def _jobs(cases: Sequence[Run], table: dict, defaults: bool) -> list:
    arms = plants()
    built: dict = {}
    jobs = []
    for case in cases:
        model, plant = arms[case.plant]
        key = (case.controller, case.effort_weight)
        if key not in built:
            built[key] = controller_spec(case.controller, table, case.effort_weight, defaults).build(model)
        q_d = q_target(case.step)
        sigma = (
            0.0
            if case.disturbance == "none"
            else disturbance_sigma(plant, q_d, case.disturbance, case.reading, case.Tn)
        )
        jobs.append(
            sim.Job(
                plant,
                built[key],
                sim.step(q_d),
                DURATION,
                injection=case.disturbance,
                disturbance_sigma=sigma,
                disturbance_Tn=case.Tn,
                seed=0 if case.seed is None else case.seed,
            )
        )
    return jobs


def _effort(result, tau_max: np.ndarray) -> float:
    return float(np.sum(np.asarray(result.rms_torque, dtype=float) / tau_max))


def run_row(case: Run, result, tau_max: np.ndarray) -> dict:
    """The overall metrics of one run (see :mod:`fuzzyarm.metrics`), plus the fluctuation index.

    The fluctuation index is the standard deviation of the error over the last
    :data:`TAIL_WINDOW` s, root-sum-square over joints: what oscillates, without the steady
    offset. Also the effort (sum_j rms tau_j / tau_max_j), the ITAE per unit step
    (sum_j ITAE_j / ``|q_target_j|``), the saturated share and divergence.

    Parameters
    ----------
    case : fuzzyarm.experiments.steps.Run
        The case that was run.
    result : fuzzyarm._core.simulator.SimulationResult2 or ``fuzzyarm.sim.mujoco.MujocoResult``
        Its recorded result.
    tau_max : numpy.ndarray
        The torque limits [N m], shape ``(dof,)``.

    Returns
    -------
    dict
        The fields of ``case``, then ``rise_time, overshoot_pct, settling_time,
        steady_state_error, itae, peak_torque, rms_torque, torque_total_variation`` (the
        ``overall`` metrics of :func:`fuzzyarm.metrics.step_metrics`), ``fluctuation`` [rad],
        ``itae_per_unit``, ``effort``, ``saturated_pct`` [%] (floats) and ``diverged`` (bool).
    """
    t, q, q_ref, tau = (np.asarray(getattr(result, k)) for k in ("t", "q", "q_ref", "torque"))
    m = metrics.step_metrics(t, q, q_ref, tau)["overall"]
    tail = t >= t[-1] - TAIL_WINDOW + 1e-12
    e = (q_ref - q)[tail]
    amp = np.abs(np.asarray(q_target(case.step)))
    itae_j = np.asarray(result.itae, dtype=float)
    row = dataclasses.asdict(case)
    row.update(
        {
            k: float(m[k])
            for k in (
                "rise_time",
                "overshoot_pct",
                "settling_time",
                "steady_state_error",
                "itae",
                "peak_torque",
                "rms_torque",
                "torque_total_variation",
            )
        }
    )
    row["fluctuation"] = float(np.sqrt(np.sum(np.var(e, axis=0))))
    row["itae_per_unit"] = float(np.sum(itae_j / amp))
    row["effort"] = _effort(result, tau_max)
    row["saturated_pct"] = 100.0 * result.saturated_samples / max(1, result.samples)
    row["diverged"] = bool(result.diverged)
    return row


def fuzzy_diagnostics(case: Run, result) -> dict | None:
    """eq. 29 along one run: how the fuzzy torque compares with the plant's true B + C.

    Per joint, RMS of tau_fuzzy and of the plant's true B + C, the RMS of their difference, the
    relative error (difference / RMS(B + C)), their correlation, and the share of B + C in the
    applied torque (RMS(B + C) / RMS(tau)).

    Parameters
    ----------
    case : fuzzyarm.experiments.steps.Run
        The case that was run.
    result : fuzzyarm._core.simulator.SimulationResult2
        Its recorded result.

    Returns
    -------
    dict or None
        The fields of ``case``, then for each joint j (from 1) ``rms_fuzzy_j, rms_bc_j,
        rms_diff_j`` [N m], ``relative_error_j`` (inf when RMS(B + C) is 0), ``correlation_j``
        (NaN when either signal is constant) and ``bc_share_j`` (0 when RMS(tau) is 0). None
        when the result has no ``fuzzy_torque`` or ``coriolis_centrifugal``.
    """
    tf = getattr(result, "fuzzy_torque", None)
    bc = getattr(result, "coriolis_centrifugal", None)
    if tf is None or bc is None:
        return None
    tf, bc, tau = np.asarray(tf), np.asarray(bc), np.asarray(result.torque)
    out = dataclasses.asdict(case)
    rms = lambda x: float(np.sqrt(np.mean(x * x)))  # noqa: E731
    for j in range(tf.shape[1]):
        a, b = tf[:, j], bc[:, j]
        corr = float(np.corrcoef(a, b)[0, 1]) if a.std() > 0 and b.std() > 0 else float("nan")
        out.update(
            {
                f"rms_fuzzy_{j + 1}": rms(a),
                f"rms_bc_{j + 1}": rms(b),
                f"rms_diff_{j + 1}": rms(a - b),
                f"relative_error_{j + 1}": rms(a - b) / rms(b) if rms(b) > 0 else float("inf"),
                f"correlation_{j + 1}": corr,
                f"bc_share_{j + 1}": rms(b) / rms(tau[:, j]) if rms(tau[:, j]) else 0.0,
            }
        )
    return out


_PLANTS = ("ours", "mujoco")  # the integrators of the plant (fuzzyarm.experiments.reproduce.PLANTS)


def _check_plant(plant: str) -> None:
    if plant not in _PLANTS:
        raise ValueError(f"unknown plant {plant!r}; choose one of {', '.join(_PLANTS)}")


def _simulate(jobs: Sequence, plant: str) -> list:
    _check_plant(plant)
    if plant == "ours":
        return sim.simulate_batch(jobs)
    from ..sim import mujoco as fmj

    return [
        fmj.simulate_mujoco(
            j.plant,
            j.controller,
            j.reference,
            j.duration,
            Ts=j.Ts,
            substeps=j.substeps,
            injection=j.injection,
            disturbance_sigma=j.disturbance_sigma,
            disturbance_Tn=j.disturbance_Tn,
            seed=j.seed,
            q0=j.q0,
            qd0=j.qd0,
        )
        for j in jobs
    ]


FIGURE_CONTROLLERS = TUNED + (UNTUNED,)


def _keep_for_figures(case: Run) -> bool:
    return (
        case.group == "paper"
        and case.controller in FIGURE_CONTROLLERS
        and case.seed in (None, SEED_BASE)
        and case.reading in ("-", "amplitude")
    )


def simulate_cases(
    cases: Sequence[Run],
    table: dict,
    defaults: bool = False,
    plant: str = "ours",
    chunk: int = 512,
    progress: Callable[[str], None] = lambda m: None,
) -> tuple:
    """Runs ``cases`` in chunks (so memory stays bounded).

    Parameters
    ----------
    cases : collections.abc.Sequence of fuzzyarm.experiments.steps.Run
        The runs, e.g. from :func:`build_cases`.
    table : dict
        The gains, as :func:`load_gains` returns.
    defaults : bool, optional
        Run the controllers on their documented defaults (see :func:`controller_spec`).
        Default: ``False``.
    plant : str, optional
        ``"ours"``: the C++ simulator (:func:`fuzzyarm.sim.simulate_batch`); ``"mujoco"``:
        MuJoCo (``fuzzyarm.sim.mujoco.simulate_mujoco``, one run at a time). Default: ``"ours"``.
    chunk : int, optional
        Cases per batch, >= 1. Default: ``512``.
    progress : callable, optional
        Called after each chunk with a message ``"done/total runs"``. Default: does nothing.

    Returns
    -------
    tuple
        ``(rows, diagnostics, kept)``: a list with the :func:`run_row` of each case; a list with
        the :func:`fuzzy_diagnostics` of the undisturbed ``paper`` cases of the fuzzy controllers;
        a dict from :class:`Run` to the result of the runs the figures use (``paper`` group,
        the tuned and untuned controllers, seed None or :data:`SEED_BASE`, amplitude reading).

    Raises
    ------
    ValueError
        ``plant`` is neither ``"ours"`` nor ``"mujoco"`` (checked before any run).
    """
    _check_plant(plant)
    tau_max = np.asarray(plants()["certain"][0].torque_limits, dtype=float)
    rows, diags, kept = [], [], {}
    for start in range(0, len(cases), chunk):
        part = cases[start : start + chunk]
        results = _simulate(_jobs(part, table, defaults), plant)
        for case, result in zip(part, results):
            rows.append(run_row(case, result, tau_max))
            if case.group == "paper" and case.disturbance == "none" and case.controller.startswith("Fuzzy"):
                d = fuzzy_diagnostics(case, result)
                if d is not None:
                    diags.append(d)
            if _keep_for_figures(case):
                kept[case] = result
        progress(f"{min(start + chunk, len(cases))}/{len(cases)} runs")
    return rows, diags, kept


# --------------------------------------------------------------------------- summaries

SUMMARY_METRICS = (
    "itae",
    "itae_per_unit",
    "fluctuation",
    "rise_time",
    "settling_time",
    "overshoot_pct",
    "steady_state_error",
    "peak_torque",
    "rms_torque",
    "torque_total_variation",
    "effort",
    "saturated_pct",
)


def mean_of_runs(values: Sequence[float]) -> float:
    """Mean over runs; inf (never rose / settled) if a run is inf (by sign), NaN if all are NaN.

    NaN values (not defined) are left out of the mean. Infinite values decide the mean by
    their sign: ``+inf`` if they are all ``+inf``, ``-inf`` if they are all ``-inf``, NaN if
    both occur.

    Parameters
    ----------
    values : collections.abc.Sequence of float
        One value per run.

    Returns
    -------
    float
        The mean of the values that are not NaN; if any of them is infinite, ``+inf`` or
        ``-inf`` when all the infinite ones have that sign, NaN when both signs occur; NaN if
        none is left.
    """
    vals = [v for v in values if not math.isnan(v)]
    if not vals:
        return float("nan")
    infinite = {v for v in vals if math.isinf(v)}  # a subset of {inf, -inf}
    if infinite:
        return float(infinite.pop()) if len(infinite) == 1 else float("nan")
    return math.fsum(vals) / len(vals)


def summarize(rows: Sequence[dict]) -> list:
    """One row per condition (every case field but the seed): means over seeds.

    With the 95 % interval of the ITAE (:func:`fuzzyarm.stats.mean_interval`), and the count of
    diverged runs.

    Parameters
    ----------
    rows : collections.abc.Sequence of dict
        Rows of :func:`run_row`.

    Returns
    -------
    list of dict
        One dict per condition, in order of first appearance: the ``CONDITION_KEYS``, ``runs``,
        the :func:`mean_of_runs` of each of ``SUMMARY_METRICS``, ``itae_low``, ``itae_high`` and
        ``diverged_runs``.
    """
    groups: dict = {}
    for r in rows:
        groups.setdefault(tuple(r[k] for k in CONDITION_KEYS), []).append(r)
    out = []
    for key, rs in groups.items():
        s = dict(zip(CONDITION_KEYS, key))
        s["runs"] = len(rs)
        for m in SUMMARY_METRICS:
            s[m] = mean_of_runs([r[m] for r in rs])
        ci = stats.mean_interval([r["itae"] for r in rs])
        s["itae_low"], s["itae_high"] = ci.low, ci.high
        s["diverged_runs"] = sum(bool(r["diverged"]) for r in rs)
        out.append(s)
    return out


CONDITION_KEYS = ("group", "step", "plant", "disturbance", "reading", "Tn", "controller", "effort_weight")


def select_rows(rows: Iterable[dict], **match) -> list:
    """The rows whose fields equal every value of ``match``.

    Parameters
    ----------
    rows : collections.abc.Iterable of dict
        Rows of :func:`run_row` or :func:`summarize`.
    **match : dict
        Field names and the values to keep, e.g. ``controller="PD+G"``.

    Returns
    -------
    list of dict
        The matching rows, in their order.
    """
    return [r for r in rows if all(r[k] == v for k, v in match.items())]


def paired_ratio(rows: Sequence[dict], a: str, b: str, metric: str, **match) -> stats.Interval:
    """Geometric-mean ratio a/b of ``metric`` over the runs both share (same case and seed).

    Parameters
    ----------
    rows : collections.abc.Sequence of dict
        Rows of :func:`run_row`.
    a, b : str
        The two controller labels.
    metric : str
        The row field compared, e.g. ``"itae"``; its values must be positive and finite.
    **match : dict
        Other fields the runs must have (see :func:`select_rows`), e.g. ``group="held-out"``.

    Returns
    -------
    fuzzyarm.stats.Interval
        The ratio and its 95 % interval (:func:`fuzzyarm.stats.ratio_interval`).

    Raises
    ------
    ValueError
        ``a`` and ``b`` share no run, or a value is not positive and finite.
    """
    key = lambda r: (
        r["group"],
        r["step"],
        r["plant"],
        r["disturbance"],
        r["reading"],
        r["Tn"],
        r["seed"],  # noqa: E731
        r["effort_weight"],
    )
    ra = {key(r): r[metric] for r in select_rows(rows, controller=a, **match)}
    rb = {key(r): r[metric] for r in select_rows(rows, controller=b, **match)}
    common = sorted(set(ra) & set(rb), key=str)
    if not common:
        raise ValueError(f"no shared runs of {a!r} and {b!r} for {match}")
    return stats.ratio_interval([ra[k] for k in common], [rb[k] for k in common])


def pareto_points(rows: Sequence[dict]) -> dict:
    """{controller: [(effort weight, mean effort, mean ITAE per unit step), ...]}.

    Parameters
    ----------
    rows : collections.abc.Sequence of dict
        Rows of :func:`run_row`; those of the ``pareto`` group are used.

    Returns
    -------
    dict
        Label of :data:`TUNED` to its points, in the order of
        :data:`fuzzyarm.experiments.gains.EFFORT_WEIGHTS`, the means over runs (:func:`mean_of_runs`); a
        controller or weight without rows is left out.
    """
    out: dict = {}
    for c in TUNED:
        for w in gains.EFFORT_WEIGHTS:
            rs = select_rows(rows, group="pareto", controller=c, effort_weight=w)
            if rs:
                out.setdefault(c, []).append(
                    (
                        w,
                        mean_of_runs([r["effort"] for r in rs]),
                        mean_of_runs([r["itae_per_unit"] for r in rs]),
                    )
                )
    return out


def __getattr__(name: str):
    # Run was called Case, as the tuner's tuning.Case: two classes of one name.
    if name == "Case":
        from .._deprecated import warn_moved

        warn_moved("fuzzyarm.experiments.steps.Case", "fuzzyarm.experiments.steps.Run")
        return Run
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
