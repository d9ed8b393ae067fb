"""The paper's experiment on an industrial arm: ``fuzzyarm reproduce --arm``.

The same question as on the Pelican (is the proposed fuzzy MPD + gravity better than PID, PD +
gravity and computed torque on step responses, with and without the 40 % torque noise?), asked of
a 6- or 7-joint arm read from a URDF (:func:`fuzzyarm.models.from_urdf`) or the PUMA 560:

* **The arm** (:func:`setup`): ``ur5``, ``panda`` (the shipped URDFs), ``puma560``, or a URDF
  path. Torque limits are the file's efforts; viscous friction the file's ``damping`` where it
  is positive, else :data:`DEFAULT_VISCOUS_PER_TORQUE` times the joint's torque limit (per
  rad/s). Of the shipped URDFs only the Panda's gives a damping, 0.003 N m s/rad, which is kept:
  the Panda runs with far less friction than the UR5 (1.5 N m s/rad on its large joints).
* **The step** (one per arm): from a home pose (:data:`HOMES`; for another URDF the middle of each
  joint's limits, 0 where unlimited) by ``delta_j`` on every joint at once, ``delta_j`` =
  :data:`STEP_FRACTION` of the joint's range, at most :data:`STEP_MAX` (the paper's largest step
  on the Pelican, pi/10), the sign alternating from joint to joint and flipped where the target
  would leave the limits.
* **The plants**: ``certain`` (the plant is the model) and ``uncertain`` (the plant carries a
  point payload at the tool of :data:`UNCERTAIN_PAYLOAD_SHARE` of the arm's link mass, and 20 %
  more friction, as the Pelican's uncertain plant does with its 2 kg).
* **Tuned alike** (:func:`tune`): every controller of :data:`CONTROLLERS` by the same particle
  swarm (:data:`BUDGET`, one particle at the documented defaults), the same cost
  (:func:`fuzzyarm.tuning.run_cost`: ITAE per unit step + 10 x saturated share), the same cases
  (the step on the certain plant, the uncertain plant and the certain plant under the 40 %
  torque noise with seeds 1 and 2, :data:`TUNE_DURATION` s) and bounds of the same width as the
  Pelican's (:func:`free_params`: the Pelican's spans; the per-joint ones in N m scaled by each
  joint's torque limit relative to joint 1's, as the Pelican's joint 2 is a tenth of its joint 1,
  so joint 1 keeps the Pelican's joint-1 span whatever its own limit). The budget is smaller than the Pelican's (a 6-joint simulation costs
  about 20 times a Pelican one); it is the same for every controller.
* **The runs**: :data:`DURATION` s on both plants, undisturbed and over ``seeds`` draws of the
  noise (seeds 1001...: none of them the tuner's). Ratios are paired (same plant, same draw) and
  their intervals are over the draws (:func:`fuzzyarm.stats.ratio_interval`). A run that
  diverges ends early, so its ITAE would be small: it counts as :data:`DIVERGED_ITAE` x (2 - the
  share of the run done), as in the tuning cost (:func:`fuzzyarm.tuning.run_cost`).
"""

from __future__ import annotations

import dataclasses
import json
import math
import os
from collections.abc import Sequence
from importlib import resources
from pathlib import Path
from typing import Any, Callable

import numpy as np

from .. import control, models, sim, stats, tuning
from ..spec import ControllerSpec
from . import gains, registry
from .verdicts import BETTER, Claim, Evidence, make_claim

__all__ = [
    "ARMS",
    "HOMES",
    "STEP_FRACTION",
    "STEP_MAX",
    "DEFAULT_VISCOUS_PER_TORQUE",
    "UNCERTAIN_PAYLOAD_SHARE",
    "UNCERTAIN_FRICTION_FACTOR",
    "CONTROLLERS",
    "ABLATION",
    "BUDGET",
    "TUNE_DURATION",
    "TUNE_SEEDS",
    "TUNE_PLANTS",
    "DURATION",
    "DIVERGED_ITAE",
    "PLANTS",
    "ArmSetup",
    "setup",
    "free_params",
    "tuning_cost",
    "tune",
    "tune_all",
    "gains_dir",
    "load_table",
    "run",
    "claims",
    "markdown",
    "readme_excerpt",
]

ARMS = ("ur5", "panda", "puma560")
# Home poses: the UR5 upright (its zero pose is stretched out horizontally), the Panda's "ready"
# pose of franka_ros, the PUMA 560's "ready" pose of Corke's Robotics Toolbox (qr: arm upright).
HOMES: dict[str, tuple[float, ...]] = {
    "ur5": (0.0, -math.pi / 2, 0.0, -math.pi / 2, 0.0, 0.0),
    "panda": (0.0, -math.pi / 4, 0.0, -3 * math.pi / 4, 0.0, math.pi / 2, math.pi / 4),
    "puma560": (0.0, math.pi / 2, -math.pi / 2, 0.0, 0.0, 0.0),
}
STEP_FRACTION = 0.1  # of each joint's range
STEP_MAX = math.pi / 10  # [rad or m]
PUMA_RANGE = 2 * math.pi  # [rad]: the PUMA 560 model carries no limits; +- pi is assumed
DEFAULT_VISCOUS_PER_TORQUE = 0.01  # [s/rad]: viscous friction = this x the torque limit, where none
UNCERTAIN_PAYLOAD_SHARE = 0.2  # of the arm's link mass, at the tool
UNCERTAIN_FRICTION_FACTOR = 1.2
PLANTS = ("certain", "uncertain")
TUNE_PLANTS = ("certain", "uncertain", "disturbed")  # disturbed: certain + 40 % torque noise
TUNE_SEEDS = (1, 2)
TUNE_DURATION = 2.0  # [s]
DURATION = 3.0  # [s]
FRACTION = 0.40
DIVERGED_ITAE = 1e3  # ITAE per unit of a diverged run, times (2 - share done): worse than any bounded run
EXPERIMENT_SEED0 = 1001  # noise draws of the runs: 1001, 1002, ... (the tuner saw 1 and 2)
BUDGET: dict[str, Any] = registry.EXPERIMENTS["industrial"].budget.as_dict()

PROPOSED = registry.PROPOSED
# label -> (controller name, fixed parameters): the registry's entries of this experiment
CONTROLLERS: dict[str, tuple[str, dict]] = {
    label: (registry.entry(label).controller, dict(registry.entry(label).fixed))
    for label in registry.labels("industrial")
}
# The proposed controller's tuned gains with its fuzzy term off (theta = 0), not retuned: what
# the term earns at those gains.
ABLATION = "Fuzzy MPD+G (7), theta = 0"


@dataclasses.dataclass(frozen=True)
class ArmSetup:
    """One arm of the experiment: its model, limits, home pose and step (see the module doc).

    Parameters
    ----------
    name : str
        ``ur5``, ``panda``, ``puma560`` or the URDF's file name without its suffix.
    source : str
        The arm's name or the URDF path it was read from.
    model : fuzzyarm.models.Arm
        The controller's model, with the friction of the module doc.
    lower, upper : numpy.ndarray
        Position limits per joint [rad or m].
    home : numpy.ndarray
        The step's start.
    target : numpy.ndarray
        The step's target.
    """

    name: str
    source: str
    model: Any
    lower: np.ndarray
    upper: np.ndarray
    home: np.ndarray
    target: np.ndarray

    @property
    def step(self) -> np.ndarray:
        """``target - home`` per joint."""
        return self.target - self.home

    def plants(self) -> dict:
        """``{plant name: (controller model, simulated plant)}`` for :data:`TUNE_PLANTS`.

        Returns
        -------
        dict
            ``certain`` and ``disturbed`` run the model itself; ``uncertain`` the heavier,
            stiffer-friction plant.
        """
        model = self.model
        mass = sum(link.mass for link in model.joint_inertias)
        heavy = model.with_tip_payload(UNCERTAIN_PAYLOAD_SHARE * mass)
        heavy = heavy.with_friction(
            [
                models.JointFriction(
                    viscous=UNCERTAIN_FRICTION_FACTOR * f.viscous,
                    coulomb=UNCERTAIN_FRICTION_FACTOR * f.coulomb,
                    velocity_scale=f.velocity_scale,
                )
                for f in model.joint_friction
            ]
        )
        return {"certain": (model, model), "uncertain": (model, heavy), "disturbed": (model, model)}


_SETUPS: dict = {}


def _with_default_friction(arm):
    limits = np.asarray(arm.torque_limits, dtype=float)
    return arm.with_friction(
        [
            models.JointFriction(
                viscous=f.viscous if f.viscous > 0 else DEFAULT_VISCOUS_PER_TORQUE * float(limits[i]),
                coulomb=f.coulomb,
                velocity_scale=f.velocity_scale,
            )
            for i, f in enumerate(arm.joint_friction)
        ]
    )


def setup(arm: str | os.PathLike, tip: str | None = None) -> ArmSetup:
    """The experiment's arm: ``ur5``, ``panda``, ``puma560`` or a URDF file (cached per argument).

    Parameters
    ----------
    arm : str or os.PathLike
        A name of :data:`ARMS` or the path of a URDF file.
    tip : str or None, optional
        For a URDF file: the chain's tip link (:func:`fuzzyarm.models.from_urdf`). Default:
        ``None``, from_urdf's default.

    Returns
    -------
    ArmSetup
        The arm, its limits, home and step.

    Raises
    ------
    ValueError
        An unknown name, a path that is not a file, or what :func:`fuzzyarm.models.read_urdf`
        raises.
    """
    key = (os.fspath(arm), tip)
    if key in _SETUPS:
        return _SETUPS[key]
    name = os.fspath(arm)
    if name in ARMS and tip is not None:
        raise ValueError(f"--tip goes with --arm PATH.urdf; {name} has its own tip")
    if name == "puma560":
        model = models.puma560()
        lower = np.full(model.dof, -PUMA_RANGE / 2)
        upper = np.full(model.dof, PUMA_RANGE / 2)
        source = name
    else:
        if name in models.ROBOT_URDFS:
            path, tip, source = models.ROBOT_URDFS[name], models.ROBOT_TIPS[name], name
        elif name in ARMS:
            raise ValueError(f"unknown arm {name!r}")  # pragma: no cover - every name is handled
        elif os.path.isfile(name):
            path, source = Path(name), name
            name = Path(name).stem
        else:
            raise ValueError(f"--arm {name!r} is neither {', '.join(ARMS)} nor a URDF file")
        chain = models.read_urdf(path, tip=tip)
        model, lower, upper = chain.arm, chain.lower, chain.upper
    model = _with_default_friction(model)
    finite = np.isfinite(lower) & np.isfinite(upper)
    if source in HOMES:  # a shipped arm (a file named ur5.urdf is not the UR5)
        home = np.array(HOMES[source])
    else:
        home = np.where(finite, 0.5 * (np.where(finite, lower, 0) + np.where(finite, upper, 0)), 0.0)
    span = np.where(finite, upper - lower, 2 * math.pi)
    delta = np.minimum(STEP_FRACTION * span, STEP_MAX) * np.array(
        [1.0 if j % 2 == 0 else -1.0 for j in range(len(home))]
    )
    target = home + delta
    flip = (target > upper) | (target < lower)
    target = np.where(flip, home - delta, target)
    out = ArmSetup(name, source, model, np.asarray(lower, float), np.asarray(upper, float), home, target)
    _SETUPS[key] = out
    return out


def free_params(label: str, arm_setup: ArmSetup) -> list:
    """The free set and bounds of a controller on this arm:
    :meth:`fuzzyarm.experiments.registry.ControllerEntry.free_params` with the arm's torque limits.

    Gains in acceleration units (computed torque, the proposed controller) are tied over the
    joints, as on the Pelican. Gains in N m are free per joint, joint 1's spans scaled by the
    joint's torque limit over joint 1's (on the Pelican that is its joint-2 tenth), parameter
    by parameter in the search vector; theta per joint in [0, its torque limit].

    Parameters
    ----------
    label : str
        A key of :data:`CONTROLLERS`.
    arm_setup : ArmSetup
        The arm.

    Returns
    -------
    list of fuzzyarm.tuning.Param
        The free parameters.
    """
    limits = arm_setup.model.torque_limits
    return registry.entry(label).free_params(limits, registry.EXPERIMENTS["industrial"].order)


def _decode(label: str, arm_setup: ArmSetup, free: Sequence[tuning.Param], x) -> dict:
    name, fixed = CONTROLLERS[label]
    params = control.default_params(name, arm_setup.model, validate=False, **fixed)
    return {"controller": name, "params": tuning.apply_free(params, free, x)}


def _jobs(
    arm_setup: ArmSetup, spec: ControllerSpec, plant: str, duration: float, seeds: Sequence[int]
) -> list:
    model, simulated = arm_setup.plants()["certain" if plant == "disturbed" else plant]
    ctl = spec.build(model)
    ref = sim.step(arm_setup.target.tolist(), q0=arm_setup.home.tolist())
    noisy = plant == "disturbed" or bool(seeds)
    sigma = sim.paper_disturbance(simulated, arm_setup.target, "torque", FRACTION, q_home=arm_setup.home)
    return [
        sim.Job(
            simulated,
            ctl,
            ref,
            duration,
            injection="torque" if noisy else "none",
            disturbance_sigma=sigma if noisy else 0.0,
            seed=seed,
            record=False,
            q0=arm_setup.home,
        )
        for seed in (seeds or [0])
    ]


def tuning_cost(label: str, arm_setup: ArmSetup, specs: Sequence[ControllerSpec], threads: int = 0) -> list:
    """The tuning cost of each gains document on the arm's tuning cases (module doc).

    Parameters
    ----------
    label : str
        A key of :data:`CONTROLLERS`.
    arm_setup : ArmSetup
        The arm.
    specs : collections.abc.Sequence of fuzzyarm.spec.ControllerSpec
        The candidates' gains.
    threads : int, optional
        Simulator threads (0: all cores). Default: ``0``.

    Returns
    -------
    list of float
        One cost per spec: the run costs averaged over each case's seeds, then the cases.
    """
    cases = [(plant, TUNE_SEEDS if plant == "disturbed" else ()) for plant in TUNE_PLANTS]
    jobs = []
    for spec in specs:
        for plant, seeds in cases:
            jobs += _jobs(arm_setup, spec, plant, TUNE_DURATION, seeds)
    results = sim.simulate_batch(jobs, threads=threads)
    tau_max = np.asarray(arm_setup.model.torque_limits, dtype=float)
    expected = int(round(TUNE_DURATION / 1e-3))
    costs, i = [], 0
    for _ in specs:
        means = []
        for _, seeds in cases:
            k = max(1, len(seeds))
            vals = [tuning.run_cost(r, arm_setup.step, tau_max, expected) for r in results[i : i + k]]
            means.append(math.fsum(vals) / k)
            i += k
        costs.append(math.fsum(means) / len(means))
    return costs


def tune(
    label: str,
    arm_setup: ArmSetup,
    budget: dict | None = None,
    threads: int = 0,
    progress: Callable[[str], None] = lambda m: None,
) -> dict:
    """Tunes one controller on the arm: :func:`fuzzyarm.tuning.pso` over :func:`free_params`.

    Parameters
    ----------
    label : str
        A key of :data:`CONTROLLERS`.
    arm_setup : ArmSetup
        The arm.
    budget : dict or None, optional
        ``{"seed", "swarm", "iterations"}``. Default: ``None``, :data:`BUDGET`.
    threads : int, optional
        Simulator threads (0: all cores). Default: ``0``.
    progress : callable, optional
        Called with a line of text after each generation. Default: does nothing.

    Returns
    -------
    dict
        The gains document (format 2): ``controller``, ``params``, ``format``, ``free`` (the
        labels of the tuned values), ``bounds_hit``, ``cost``, ``budget`` (with ``evaluations``,
        ``simulations``, ``wall_time_s``) and ``arm``.

    Raises
    ------
    ValueError
        An unknown label.
    """
    if label not in CONTROLLERS:
        raise ValueError(f"unknown controller {label!r}; known: {', '.join(CONTROLLERS)}")
    free = free_params(label, arm_setup)
    doc = gains.tune_alike(
        "industrial",
        f"{arm_setup.name} {label}",
        free,
        _decode(label, arm_setup, [], [])["params"],
        lambda x: _decode(label, arm_setup, free, x),
        lambda docs: tuning_cost(label, arm_setup, [ControllerSpec.from_dict(d) for d in docs], threads),
        len(TUNE_PLANTS) - 1 + len(TUNE_SEEDS),
        budget,
        progress,
    )
    doc["arm"] = arm_setup.source
    return doc


def gains_dir(arm_name: str) -> Path | None:
    """The shipped gains folder of an arm (``data/gains/arms/<name>``), or None if none ships.

    Parameters
    ----------
    arm_name : str
        A name of :data:`ARMS`.

    Returns
    -------
    pathlib.Path or None
        The folder.
    """
    folder = Path(str(resources.files("fuzzyarm") / "data" / "gains" / "arms" / arm_name))
    return folder if folder.is_dir() else None


def tune_all(
    arm_setup: ArmSetup,
    out_dir: str | os.PathLike,
    budget: dict | None = None,
    command: str = "",
    progress: Callable[[str], None] = lambda m: None,
) -> dict:
    """Tunes every controller on the arm and writes ``out_dir/<key>.json``.

    Parameters
    ----------
    arm_setup : ArmSetup
        The arm.
    out_dir : str or os.PathLike
        The folder of the files (created).
    budget : dict or None, optional
        As for :func:`tune`. Default: ``None``, :data:`BUDGET`.
    command : str, optional
        The command that wrote the files, stored in each. Default: ``""``.
    progress : callable, optional
        Called with a line of text during the tuning. Default: does nothing.

    Returns
    -------
    dict
        ``{label: fuzzyarm.spec.ControllerSpec}``, as :func:`load_table` reads the files back.
    """
    from .. import outputs

    folder = Path(out_dir).expanduser()
    folder.mkdir(parents=True, exist_ok=True)
    table = {}
    for label in CONTROLLERS:
        progress(f"{arm_setup.name}: tuning {label}")
        doc = tune(label, arm_setup, budget, progress=progress)
        if command:
            doc["command"] = command
        outputs.write_atomic(folder / f"{registry.entry(label).key}.json", json.dumps(doc, indent=2) + "\n")
        table[label] = ControllerSpec.from_dict(doc, label)
    return table


def load_table(folder: str | os.PathLike) -> dict:
    """``{label: gains document}`` from a folder :func:`tune_all` wrote.

    Parameters
    ----------
    folder : str or os.PathLike
        The folder.

    Returns
    -------
    dict
        One :class:`~fuzzyarm.spec.ControllerSpec` per label of :data:`CONTROLLERS`.

    Raises
    ------
    ValueError
        A file is missing or is not JSON.
    """
    table = {}
    for label in CONTROLLERS:
        path = Path(folder) / f"{registry.entry(label).key}.json"
        try:
            table[label] = gains.read(path, str(path), label)
        except OSError as err:
            raise ValueError(f"gains of {label!r} on this arm: cannot read {path}: {err}") from None
    return table


def _itae_per_unit(r, step: np.ndarray) -> float:
    itae = np.asarray(r.itae, dtype=float)
    amp = np.abs(step)
    return float(np.sum(np.where(amp > 0, itae / np.where(amp > 0, amp, 1.0), itae)))


def run(arm_setup: ArmSetup, table: dict, seeds: int = 20, threads: int = 0) -> list:
    """Runs every controller (and the ablation) on both plants, undisturbed and over ``seeds`` draws.

    Parameters
    ----------
    arm_setup : ArmSetup
        The arm.
    table : dict
        ``{label: gains document}`` (:func:`load_table`, :func:`tune_all`).
    seeds : int, optional
        Noise draws per plant, >= 2. Default: ``20``.
    threads : int, optional
        Simulator threads (0: all cores). Default: ``0``.

    Returns
    -------
    list of dict
        One row per run: ``controller``, ``plant``, ``seed`` (None undisturbed), ``itae_per_unit``,
        ``rms_torque_share`` (mean over joints of RMS torque / limit), ``saturation`` (share of
        samples), ``final_error`` (max over joints [rad]), ``diverged``.

    Raises
    ------
    ValueError
        ``seeds`` below 2 or a label missing from ``table``.
    """
    if int(seeds) < 2:
        raise ValueError(f"seeds must be at least 2 (an interval needs two draws), got {seeds}")
    missing = [label for label in CONTROLLERS if label not in table]
    if missing:
        raise ValueError(f"no gains for {missing}")
    docs = {label: table[label] for label in CONTROLLERS}
    docs[ABLATION] = docs[PROPOSED].with_params(theta=[0.0] * arm_setup.model.dof).with_label(ABLATION)
    draws = [EXPERIMENT_SEED0 + k for k in range(int(seeds))]
    jobs, keys = [], []
    for label, doc in docs.items():
        for plant in PLANTS:
            for seed in [None, *draws]:
                jobs += _jobs(arm_setup, doc, plant, DURATION, [] if seed is None else [seed])
                keys.append((label, plant, seed))
    results = sim.simulate_batch(jobs, threads=threads)
    limits = np.asarray(arm_setup.model.torque_limits, dtype=float)
    rows = []
    expected = int(round(DURATION / 1e-3))
    for (label, plant, seed), r in zip(keys, results):
        itae = _itae_per_unit(r, arm_setup.step)
        if r.diverged or not math.isfinite(itae):
            itae = DIVERGED_ITAE * (2.0 - min(1.0, r.samples / expected))
        rows.append(
            {
                "controller": label,
                "plant": plant,
                "seed": seed,
                "itae_per_unit": itae,
                "rms_torque_share": float(np.mean(np.asarray(r.rms_torque) / limits)),
                "saturation": r.saturated_samples / max(1, r.samples),
                "final_error": float(np.abs(np.asarray(r.final_error)).max()),
                "diverged": bool(r.diverged),
            }
        )
    return rows


def _paired(rows: Sequence[dict], a: str, b: str, plant: str, key: str = "itae_per_unit") -> stats.Interval:
    pick = {
        (r["controller"], r["seed"]): r[key] for r in rows if r["plant"] == plant and r["seed"] is not None
    }
    seeds = sorted({s for c, s in pick if c == a})
    return stats.ratio_interval([pick[(a, s)] for s in seeds], [pick[(b, s)] for s in seeds])


def claims(rows: Sequence[dict]) -> list[Claim]:
    """The paper's claims on this arm: the proposed controller against each other one, and what
    its fuzzy term earns, under the noise, per plant.

    Parameters
    ----------
    rows : collections.abc.Sequence of dict
        :func:`run`'s rows.

    Returns
    -------
    list of fuzzyarm.experiments.verdicts.Claim
        One per comparison, with one deciding row per plant of :data:`PLANTS` (in that order): the
        ratio of ITAE per unit step under the noise, proposed / other, over the paired draws; below
        1 favours the proposed controller. The verdict over the plants is
        :func:`fuzzyarm.experiments.verdicts.verdict_of` ("mixed" where the plants differ).
    """
    out = []
    for other, claim in (
        ("PID", "better than PID"),
        ("PD+G", "better than PD + gravity"),
        ("MPD+G", "better than the modified PD + gravity (its own law without the fuzzy term, retuned)"),
        ("CTC", "better than computed torque"),
        (ABLATION, "better than its own tuned gains with theta = 0 (what its fuzzy term earns)"),
    ):
        evidence = [
            Evidence(
                f"ITAE per unit step, proposed / {other}",
                f"{plant} plant",
                _paired(rows, PROPOSED, other, plant),
                BETTER,
            )
            for plant in PLANTS
        ]
        out.append(make_claim(f"{PROPOSED} is {claim}", evidence, ["Under the 40 % torque noise."]))
    return out


def _fmt(x: float) -> str:
    return f"{x:.3g}"


def _summary(rows: Sequence[dict], labels: Sequence[str]) -> list:
    lines = [
        "| controller | plant | ITAE per unit, undisturbed | ITAE per unit under noise, geometric mean | RMS torque / limit | saturated | final error [rad] |",
        "|---|---|---|---|---|---|---|",
    ]
    for label in labels:
        for plant in PLANTS:
            mine = [r for r in rows if r["controller"] == label and r["plant"] == plant]
            clean = next(r for r in mine if r["seed"] is None)
            noisy = [r["itae_per_unit"] for r in mine if r["seed"] is not None]
            geo = math.exp(math.fsum(math.log(v) for v in noisy) / len(noisy))
            sat = max(r["saturation"] for r in mine)
            lines.append(
                f"| {label} | {plant} | {_fmt(clean['itae_per_unit'])} | {_fmt(geo)} | "
                f"{_fmt(clean['rms_torque_share'])} | {sat:.1%} | {_fmt(clean['final_error'])} |"
            )
    return lines


def readme_excerpt(arm_setup: ArmSetup, rows: Sequence[dict]) -> str:
    """The verdicts and the summary table, as docs/results.md quotes them.

    Parameters
    ----------
    arm_setup : ArmSetup
        The arm.
    rows : collections.abc.Sequence of dict
        :func:`run`'s rows.

    Returns
    -------
    str
        Markdown.
    """
    seeds = len({r["seed"] for r in rows if r["seed"] is not None})
    lines = [
        f"On the {arm_setup.name} ({arm_setup.model.dof} joints), a step of "
        + ", ".join(f"{d:+.3f}" for d in arm_setup.step)
        + f" rad from home, {seeds} noise draws per plant; ratio of ITAE per unit step under the "
        "40 % torque noise, proposed / other, geometric mean [95 % interval]:",
        "",
        "| claim | certain plant | uncertain plant | verdict |",
        "|---|---|---|---|",
    ]
    for c in claims(rows):
        cells = [
            f"{_fmt(e.ratio.value)} [{_fmt(e.ratio.low)}, {_fmt(e.ratio.high)}] {e.verdict}"
            for e in c.evidence
        ]
        lines.append(f"| {c.claim} | {cells[0]} | {cells[1]} | **{c.verdict}** |")
    lines += ["", *_summary(rows, [*CONTROLLERS, ABLATION])]
    diverged = sum(r["diverged"] for r in rows)
    lines += ["", f"Runs: {len(rows)}; diverged: {diverged}."]
    return "\n".join(lines) + "\n"


def markdown(arm_setup: ArmSetup, rows: Sequence[dict], table: dict) -> str:
    """The whole report of the arm: setup, tuning, verdicts, table.

    Parameters
    ----------
    arm_setup : ArmSetup
        The arm.
    rows : collections.abc.Sequence of dict
        :func:`run`'s rows.
    table : dict
        The gains used (``{label: gains document}``).

    Returns
    -------
    str
        Markdown.
    """
    m = arm_setup.model
    lines = [
        f"# The paper's experiment on the {arm_setup.name}",
        "",
        f"- Arm: `{arm_setup.source}`, {m.dof} joints; torque limits "
        + ", ".join(f"{v:g}" for v in m.torque_limits)
        + " N m; viscous friction "
        + ", ".join(f"{f.viscous:g}" for f in m.joint_friction)
        + " N m s/rad.",
        "- Home "
        + ", ".join(f"{v:.4f}" for v in arm_setup.home)
        + "; target "
        + ", ".join(f"{v:.4f}" for v in arm_setup.target)
        + ".",
        f"- Uncertain plant: {UNCERTAIN_PAYLOAD_SHARE:.0%} of the link mass at the tool, "
        f"{UNCERTAIN_FRICTION_FACTOR - 1:.0%} more friction.",
        "- Tuning (every controller alike): "
        + "; ".join(
            f"{label} cost {table[label].extra.get('cost', float('nan')):.4g} "
            f"({table[label].extra.get('budget', {}).get('evaluations', '?')} evaluations"
            + (
                f", bounds hit: {', '.join(table[label].extra['bounds_hit'])}"
                if table[label].extra.get("bounds_hit")
                else ""
            )
            + ")"
            for label in CONTROLLERS
        )
        + ".",
        "",
        "## Verdicts",
        "",
        readme_excerpt(arm_setup, rows),
    ]
    return "\n".join(lines)
