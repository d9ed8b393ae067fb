"""The tuned gains of every controller, tuned alike (``fuzzyarm tune-all``).

Each controller of the comparison is tuned by the same tuner (the constricted particle swarm
of :mod:`fuzzyarm.tuning`), with the same cost, the same cases, the same budget and bounds of
the same width (:func:`fuzzyarm.tuning.default_free_params` with the Pelican's torque limits;
every controller and the budget are :mod:`fuzzyarm.experiments.registry`'s):

* cases: steps from home to (pi/10, pi/30) and (pi/2, pi/4), each on the certain plant, the
  uncertain plant and the certain plant with the 40 % torque disturbance (seeds 1 and 2), 2 s;
* cost: mean ITAE per unit step + 10 x saturated fraction + ``w`` x sum_j rms(tau_j)/tau_max_j;
* budget: :data:`BUDGET` (PSO, one particle starting at the controller's defaults).

Each controller is tuned once per effort weight ``w`` of :data:`EFFORT_WEIGHTS` (``w = 0``:
accuracy only, the paper's setting; larger ``w``: the same accuracy-against-torque trade-off
for everyone, the points of the Pareto plot). The retuned ablation "proposed with theta = 0"
is tuned at ``w = 0`` only. Every file holds the exact ``fuzzyarm tune`` command that reproduces it bit for bit on the
same build (``command``); :func:`tune_all` runs the same tuner as a function
(:func:`fuzzyarm.tuning.tune`), not through the command line.
"""

from __future__ import annotations

import math
import os
import time
from collections.abc import Iterable
from concurrent.futures import Executor
from importlib import resources
from pathlib import Path
from typing import Callable

import numpy as np

from .. import outputs, tuning
from ..spec import ControllerSpec
from . import registry

__all__ = [
    "TUNED",
    "ABLATION_RETUNED",
    "EFFORT_WEIGHTS",
    "BUDGET",
    "TARGETS",
    "SCENARIOS",
    "TUNE_SEEDS",
    "TUNE_DURATION",
    "FRACTION",
    "SATURATION_WEIGHT",
    "file_name",
    "tune_command",
    "command_text",
    "tuning_problem",
    "load",
    "load_all",
    "load_spec",
    "read",
    "tune_all",
    "tune_alike",
    "DATA_DIR",
]


def _fixed(label: str) -> tuple:
    e = registry.entry(label)
    return e.controller, dict(e.fixed)


# label -> (controller name, fixed parameters), the registry's step entries: tuned at every
# effort weight, and the retuned ablation, tuned at w = 0 only.
TUNED = {label: _fixed(label) for label in registry.labels("steps") if label != registry.RETUNED}
ABLATION_RETUNED = {registry.RETUNED: _fixed(registry.RETUNED)}
EFFORT_WEIGHTS = (0.0, 0.03, 0.1, 0.3, 1.0)
BUDGET = registry.EXPERIMENTS["steps"].budget.as_dict()
DATA_DIR = "gains"  # inside the package's data folder
# The tuning cases: each target on each scenario, 2 s, the noisy ones with seeds 1 and 2.
TARGETS = ((math.pi / 10, math.pi / 30), (math.pi / 2, math.pi / 4))
SCENARIOS = ("certain", "uncertain", "disturbed")
TUNE_SEEDS = (1, 2)
TUNE_DURATION = 2.0  # [s]
FRACTION = 0.40  # the disturbance's standard deviation, of the input signal
SATURATION_WEIGHT = 10.0


def _entry(label: str) -> tuple:
    if label in TUNED:
        return TUNED[label]
    if label in ABLATION_RETUNED:
        return ABLATION_RETUNED[label]
    raise ValueError(f"unknown controller label {label!r}; known: {', '.join([*TUNED, *ABLATION_RETUNED])}")


def file_name(label: str, effort_weight: float = 0.0) -> str:
    """The name of one shipped gains file: ``<controller>_w<weight>.json``.

    Parameters
    ----------
    label : str
        A controller label, a key of :data:`TUNED` or :data:`ABLATION_RETUNED` (``"PD+G"``...).
    effort_weight : float, optional
        The effort weight ``w`` of the tuning cost, written with ``%g``. Default: ``0.0``.

    Returns
    -------
    str
        The file name, e.g. ``pd-gravity_w0.1.json`` for ``("PD+G", 0.1)``, ``pd-gravity_w0.json``
        for ``("PD+G", 0.0)``.

    Raises
    ------
    ValueError
        If ``label`` is not a known controller label.
    """
    _entry(label)
    return f"{registry.entry(label).key}_w{effort_weight:g}.json"


def _budget(budget: dict | None) -> dict:
    unknown = set(budget or {}) - {"seed", "swarm", "iterations"}
    if unknown:
        raise ValueError(f"a budget has seed, swarm and iterations, not {sorted(unknown)}")
    return {**BUDGET, **(budget or {})}


def tune_command(label: str, effort_weight: float, out: str | Path, budget: dict | None = None) -> list:
    """The ``fuzzyarm tune`` arguments (without ``fuzzyarm``) that make one shipped file.

    The controller and its fixed parameters (``--rule-base``, ``--fix name=value``), the cases
    (scenarios ``certain``, ``uncertain``, ``disturbed``; targets (pi/10, pi/30) and
    (pi/2, pi/4); seeds 1, 2; 2 s), the effort weight and the budget :data:`BUDGET`.

    Parameters
    ----------
    label : str
        A controller label, a key of :data:`TUNED` or :data:`ABLATION_RETUNED`.
    effort_weight : float
        The effort weight ``w`` of the tuning cost (``--effort-weight``, written with ``%g``).
    out : str or pathlib.Path
        The gains file to write (``--out``).
    budget : dict or None, optional
        ``{"seed", "swarm", "iterations"}`` over :data:`BUDGET`. Default: ``None``.

    Returns
    -------
    list of str
        The command-line arguments, starting with ``"tune"`` (no ``--quiet``).

    Raises
    ------
    ValueError
        If ``label`` is not a known controller label.
    """
    controller, fixed = _entry(label)
    b = _budget(budget)
    argv = ["tune", "--controller", controller]
    if "rule_base" in fixed:
        argv += ["--rule-base", fixed["rule_base"]]
    for name, value in fixed.items():
        if name != "rule_base":
            argv += ["--fix", f"{name}={value:g}" if isinstance(value, float) else f"{name}={value}"]
    for scenario in ("certain", "uncertain", "disturbed"):
        argv += ["--scenario", scenario]
    for target in ((math.pi / 10, math.pi / 30), (math.pi / 2, math.pi / 4)):
        argv += ["--target", ",".join(repr(v) for v in target)]
    argv += [
        "--seeds",
        "1,2",
        "--duration",
        "2",
        "--effort-weight",
        f"{effort_weight:g}",
        "--method",
        b["method"],
        "--seed",
        str(b["seed"]),
        "--swarm",
        str(b["swarm"]),
        "--iterations",
        str(b["iterations"]),
        "--out",
        str(out),
    ]
    return argv


def _path(label: str, effort_weight: float, folder: Path | None):
    name = file_name(label, effort_weight)
    if folder is None:
        return resources.files("fuzzyarm").joinpath(
            "data", DATA_DIR, name
        ), f"fuzzyarm/data/{DATA_DIR}/{name}"
    path = Path(folder) / name
    return path, str(path)


def read(source, where: str | None = None, label: str | None = None) -> ControllerSpec:
    """A gains file as a typed spec: the one conversion from a file (the other, to the bound C++
    ``Params``, is :meth:`fuzzyarm.spec.ControllerSpec.build`). Every experiment reads through it.

    Parameters
    ----------
    source : str or os.PathLike or importlib.resources.abc.Traversable
        The file.
    where : str or None, optional
        Its name in error messages. Default: ``None`` (``str(source)``).
    label : str or None, optional
        The spec's label when the file has none. Default: ``None``.

    Returns
    -------
    fuzzyarm.spec.ControllerSpec
        The controller and its parameters; the rest of the file (``cost``, ``budget``, ``free``,
        ``basis``, ``command``...) in its ``extra``.

    Raises
    ------
    FileNotFoundError
        If there is no such file.
    ValueError
        If it is not a gains file of this format (:func:`fuzzyarm.tuning.parse_gains`).
    """
    where = str(source) if where is None else where
    try:
        text = Path(source).read_text() if isinstance(source, (str, os.PathLike)) else source.read_text()
    except UnicodeDecodeError as exc:
        raise ValueError(f"cannot read {where}: {exc}") from None
    return ControllerSpec.from_dict(tuning.parse_gains(text, where), label)


def load(label: str, effort_weight: float = 0.0, folder: str | Path | None = None) -> dict:
    """The gains spec of one controller: shipped in the package, or from ``folder``.

    Parameters
    ----------
    label : str
        A controller label, a key of :data:`TUNED` or :data:`ABLATION_RETUNED`.
    effort_weight : float, optional
        The effort weight ``w`` it was tuned at, one of :data:`EFFORT_WEIGHTS` for the shipped
        files (the retuned ablation: 0 only). Default: ``0.0``.
    folder : str or pathlib.Path or None, optional
        A ``fuzzyarm tune-all --out`` folder; ``None`` reads the package's data folder
        :data:`DATA_DIR`. Default: ``None``.

    Returns
    -------
    dict
        The gains document (``{"controller", "params", "cost", "budget", "command", ...}``, see
        :func:`fuzzyarm.tuning.save_gains`), checked by :func:`fuzzyarm.tuning.parse_gains`.

    Raises
    ------
    FileNotFoundError
        If there is no such gains file.
    ValueError
        If ``label`` is unknown, or the file is not a gains file.
    """
    path, where = _path(label, effort_weight, None if folder is None else Path(folder))
    try:
        text = path.read_text()
    except FileNotFoundError:
        raise FileNotFoundError(f"no gains file {where}; make it with `fuzzyarm tune-all`") from None
    return tuning.parse_gains(text, where)


def load_spec(label: str, effort_weight: float = 0.0, folder: str | Path | None = None) -> ControllerSpec:
    """:func:`load` as a :class:`~fuzzyarm.spec.ControllerSpec` labelled ``label``.

    Parameters
    ----------
    label : str
        A controller label, a key of :data:`TUNED` or :data:`ABLATION_RETUNED`.
    effort_weight : float, optional
        The effort weight ``w`` it was tuned at. Default: ``0.0``.
    folder : str or pathlib.Path or None, optional
        A ``fuzzyarm tune-all --out`` folder; ``None`` reads the shipped files. Default: ``None``.

    Returns
    -------
    fuzzyarm.spec.ControllerSpec
        The controller and its gains, the rest of the file in its ``extra``; labelled ``label``
        unless the file holds a ``label`` of its own.

    Raises
    ------
    FileNotFoundError
        If there is no such gains file.
    ValueError
        If ``label`` is unknown, or the file is not a gains file.
    """
    path, where = _path(label, effort_weight, None if folder is None else Path(folder))
    if not path.is_file():
        raise FileNotFoundError(f"no gains file {where}; make it with `fuzzyarm tune-all`")
    return read(path, where, label)


def entries(weights: Iterable[float] = EFFORT_WEIGHTS) -> list:
    """(label, effort weight) of every shipped file.

    Parameters
    ----------
    weights : collections.abc.Iterable of float, optional
        The effort weights of the controllers of :data:`TUNED`. Default: :data:`EFFORT_WEIGHTS`.

    Returns
    -------
    list of tuple
        ``(label, weight)`` pairs: every label of :data:`TUNED` at each weight (weight by weight),
        then every label of :data:`ABLATION_RETUNED` at weight ``0.0`` only, whatever ``weights``.
    """
    out = [(label, w) for w in weights for label in TUNED]
    return out + [(label, 0.0) for label in ABLATION_RETUNED]


def load_all(folder: str | Path | None = None) -> dict:
    """The gains specs of every shipped entry (``entries()`` at :data:`EFFORT_WEIGHTS`).

    Parameters
    ----------
    folder : str or pathlib.Path or None, optional
        A ``fuzzyarm tune-all --out`` folder; ``None`` reads the shipped files. Default: ``None``.

    Returns
    -------
    dict
        ``{(label, effort_weight): spec}``, each spec the dict :func:`load` returns.

    Raises
    ------
    FileNotFoundError
        If a gains file is missing.
    ValueError
        If a file is not a gains file.
    """
    return {(label, w): load(label, w, folder) for label, w in entries()}


def command_text(label: str, effort_weight: float, out: str | Path, budget: dict | None = None) -> str:
    """The ``fuzzyarm tune`` command line that reproduces one shipped file, every option spelled
    out (as that command writes it into the file's ``command``).

    Parameters
    ----------
    label : str
        A controller label, a key of :data:`TUNED` or :data:`ABLATION_RETUNED`.
    effort_weight : float
        The effort weight ``w`` of the tuning cost.
    out : str or pathlib.Path
        The gains file (``--out``).
    budget : dict or None, optional
        ``{"seed", "swarm", "iterations"}`` over :data:`BUDGET`. Default: ``None``.

    Returns
    -------
    str
        The command, quoted for a POSIX shell.

    Raises
    ------
    ValueError
        If ``label`` is not a known controller label.
    """
    from .. import cli
    from ..commands import tune as tune_command_line

    # The command line's own canonical form of tune_command's arguments: one list of options,
    # written out as `fuzzyarm tune` writes it (parsed only to be spelled out, never run).
    args = cli.build_parser().parse_args(tune_command(label, effort_weight, out, budget))
    return tune_command_line.canonical_command(args)


def tuning_problem(label: str, effort_weight: float = 0.0) -> tuning.TuningProblem:
    """The tuning problem of one shipped file: the cases above, the label's controller and bounds.

    Parameters
    ----------
    label : str
        A controller label, a key of :data:`TUNED` or :data:`ABLATION_RETUNED`.
    effort_weight : float, optional
        The effort weight ``w`` of the tuning cost. Default: ``0.0``.

    Returns
    -------
    fuzzyarm.tuning.TuningProblem
        What ``fuzzyarm tune`` builds from :func:`command_text`.

    Raises
    ------
    ValueError
        If ``label`` is not a known controller label.
    """
    from .. import sim

    controller, fixed = _entry(label)
    limits = sim.scenario("certain")[0].torque_limits  # the Pelican's
    free = registry.entry(label).free_params(limits, registry.EXPERIMENTS["steps"].order)
    cases = [tuning.Case.parse(s, t, TUNE_SEEDS, FRACTION) for t in TARGETS for s in SCENARIOS]
    return tuning.TuningProblem(
        controller,
        free,
        cases,
        fixed,
        duration=TUNE_DURATION,
        effort_weight=float(effort_weight),
        saturation_weight=SATURATION_WEIGHT,
    )


def tune_all(
    out_dir: str | Path,
    only: Iterable[str] | None = None,
    weights: Iterable[float] = EFFORT_WEIGHTS,
    progress: Callable[[str], None] = lambda msg: None,
    executor: Executor | None = None,
    budget: dict | None = None,
) -> list:
    """Tunes every entry (or the labels in ``only``) alike; returns the files written.

    Each is :func:`fuzzyarm.tuning.tune` on :func:`tuning_problem` with :data:`BUDGET` (one
    particle at the controller's defaults), saved by :func:`fuzzyarm.tuning.save_gains` with
    the :func:`command_text` that reproduces it, as :func:`file_name` in ``out_dir``.

    Parameters
    ----------
    out_dir : str or pathlib.Path
        The folder to write the gains files into; created (with its parents) if missing.
    only : collections.abc.Iterable of str or None, optional
        The labels to tune (keys of :data:`TUNED` or :data:`ABLATION_RETUNED`; read once, so a
        generator will do); ``None`` tunes them all. Default: ``None``.
    weights : collections.abc.Iterable of float, optional
        The effort weights of the controllers of :data:`TUNED`; the retuned ablation is tuned at
        ``w = 0`` only, whatever ``weights``. Default: :data:`EFFORT_WEIGHTS`.
    progress : callable, optional
        ``progress(message)``, called with one line of text before each run. Default: does
        nothing.
    executor : concurrent.futures.Executor or None, optional
        Where the swarm's batches run (a Dask ``client.get_executor()``...); the files are the
        same bit for bit. Default: ``None`` (this process).
    budget : dict or None, optional
        ``{"seed", "swarm", "iterations"}`` over :data:`BUDGET` (a smaller one for a quick
        look; the shipped files use :data:`BUDGET`). Default: ``None``.

    Returns
    -------
    list of pathlib.Path
        The files written, in the order they were tuned.

    Raises
    ------
    TypeError
        If ``only`` is a single string rather than an iterable of labels.
    ValueError
        If a label in ``only`` is not a known controller label (checked before any run).
    """
    b = _budget(budget)
    if only is not None:
        if isinstance(only, str):
            raise TypeError(f"only must be an iterable of labels, not the string {only!r}")
        labels = tuple(only)  # read once: a generator is used up by its first pass
        for label in labels:
            _entry(label)  # ValueError naming an unknown label
        only = frozenset(labels)
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    files = []
    for label, w in entries(tuple(weights)):
        if only is not None and label not in only:
            continue
        if label in ABLATION_RETUNED and w != 0.0:
            continue
        path = out_dir / file_name(label, w)
        progress(f"{label}, effort weight {w:g} -> {path}")
        problem = tuning_problem(label, w)
        result = tuning.tune(
            problem,
            method=b["method"],
            seed=b["seed"],
            swarm=b["swarm"],
            iterations=b["iterations"],
            executor=executor,
        )
        command = command_text(label, w, path, budget)
        recorded = dict(
            b,
            polish=0,
            simulations_per_candidate=problem.simulations_per_candidate,
            dask=None,
            command_canonical=command,
        )
        with outputs.atomic_path(path) as tmp:  # an interrupted save never leaves a truncated file
            tuning.save_gains(tmp, problem, result, command, recorded)
        files.append(path)
    return files


def tune_alike(
    experiment: str,
    label: str,
    free: list,
    defaults: dict,
    decode: Callable[[np.ndarray], dict],
    cost: Callable[[list], list],
    runs_per_candidate: int,
    budget: dict | None = None,
    progress: Callable[[str], None] = lambda m: None,
) -> dict:
    """Tunes one controller of an experiment with the experiment's swarm and budget.

    :func:`fuzzyarm.tuning.pso` from one particle at ``defaults`` (the call
    :func:`fuzzyarm.tuning.tune` makes for a :class:`~fuzzyarm.tuning.TuningProblem`), over
    ``free``, minimizing ``cost`` of the decoded candidates. The fast-tracking group and the
    industrial arms tune through this; the steps through :func:`tune_all`.

    Parameters
    ----------
    experiment : str
        A key of :data:`fuzzyarm.experiments.registry.EXPERIMENTS`: its budget.
    label : str
        The controller's label (for the progress lines).
    free : list of fuzzyarm.tuning.Param
        The free parameters.
    defaults : dict
        The parameters the first particle starts at, by name (the free ones at least).
    decode : callable
        ``decode(x) -> dict``: the gains document (``{"controller", "params", ...}``) of a
        search point.
    cost : callable
        ``cost(docs) -> list of float``: the tuning cost of each document.
    runs_per_candidate : int
        Simulations per candidate (the budget records ``evaluations x`` this).
    budget : dict or None, optional
        ``{"seed", "swarm", "iterations"}`` over the experiment's. Default: ``None``.
    progress : callable, optional
        Called with a line of text after each generation. Default: does nothing.

    Returns
    -------
    dict
        ``decode`` of the best point (``controller``, ``params``, then ``format``,
        :data:`fuzzyarm.tuning.GAINS_FORMAT`, and the rest of ``decode``'s entries), with ``free``
        (the labels of the tuned values), ``bounds_hit``, ``cost`` and ``budget`` (``method``,
        ``seed``, ``swarm``, ``iterations``, ``evaluations``, ``simulations``, ``wall_time_s``).
    """
    plan = registry.EXPERIMENTS[experiment].budget.as_dict()
    budget = {k: v for k, v in {**plan, **(budget or {})}.items() if k in ("seed", "swarm", "iterations")}
    lo = np.array([p.search_bounds[0] for p in free])
    hi = np.array([p.search_bounds[1] for p in free])
    x0 = tuning.encode_params(free, defaults)
    t0 = time.perf_counter()
    res = tuning.pso(
        lambda X: cost([decode(x) for x in X]),
        (lo, hi),
        swarm=int(budget["swarm"]),
        iterations=int(budget["iterations"]),
        seed=int(budget["seed"]),
        init=x0[None, :],
        callback=lambda it, best, evals: progress(f"{label}: generation {it}, best cost {best:.6g}"),
    )
    decoded = decode(res.x)
    doc = {
        "controller": decoded.pop("controller"),
        "params": decoded.pop("params"),
        "format": tuning.GAINS_FORMAT,
    }
    doc.update(decoded)
    doc["free"] = [p.label for p in free]  # which were tuned; each value is in the document once
    doc["bounds_hit"] = tuning.bounds_hit(free, res.x)
    doc["cost"] = float(res.cost)
    doc["budget"] = {
        "method": "pso",
        **budget,
        "evaluations": res.evaluations,
        "simulations": res.evaluations * runs_per_candidate,
        "wall_time_s": round(time.perf_counter() - t0, 3),
    }
    return doc
