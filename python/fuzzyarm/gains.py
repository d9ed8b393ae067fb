"""The tuned gains of every controller, tuned alike (``fuzzyarm tune-all``).

Each controller of the comparison is tuned by the same tuner (the constricted particle swarm
of :mod:`fuzzyarm.tuning`), with the same cost, the same cases, the same budget and bounds of
the same width (:func:`fuzzyarm.tuning.default_free_params`):

* cases: steps from home to (pi/10, pi/30) and (pi/2, pi/4), each on the certain plant, the
  uncertain plant and the certain plant with the 40 % torque disturbance (seeds 1 and 2), 2 s;
* cost: mean ITAE per unit step + 10 x saturated fraction + ``w`` x sum_j rms(tau_j)/tau_max_j;
* budget: :data:`BUDGET` (PSO, one particle starting at the controller's defaults).

Each controller is tuned once per effort weight ``w`` of :data:`EFFORT_WEIGHTS` (``w = 0``:
accuracy only, the paper's setting; larger ``w``: the same accuracy-against-torque trade-off
for everyone, the points of the Pareto plot). The retuned ablation "proposed with theta = 0"
is tuned at ``w = 0`` only. Every file is a ``fuzzyarm tune`` output and holds the exact
command that wrote it (``command``), which reproduces it bit for bit on the same build.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from importlib import resources
from pathlib import Path
from typing import Callable

from . import tuning
from .spec import ControllerSpec

__all__ = [
    "TUNED",
    "ABLATION_RETUNED",
    "EFFORT_WEIGHTS",
    "BUDGET",
    "file_name",
    "tune_command",
    "load",
    "load_all",
    "load_spec",
    "tune_all",
    "DATA_DIR",
]

# label -> (controller name, fixed parameters)
TUNED = {
    "PID": ("pid", {}),
    "PD+G": ("pd-gravity", {}),
    "CTC": ("computed-torque", {}),
    "MPD+G": ("modified-pd-gravity", {}),
    "Fuzzy MPD+G (7)": ("fuzzy-pd-gravity", {"rule_base": "7"}),
    "Fuzzy MPD+G (49)": ("fuzzy-pd-gravity", {"rule_base": "49"}),
}
# The proposed controller without its fuzzy term, tuned on its own (at w = 0).
ABLATION_RETUNED = {
    "Fuzzy MPD+G (7), theta = 0, retuned": ("fuzzy-pd-gravity", {"rule_base": "7", "theta": 0})
}
EFFORT_WEIGHTS = (0.0, 0.03, 0.1, 0.3, 1.0)
BUDGET = {"method": "pso", "seed": 0, "swarm": 20, "iterations": 30}
DATA_DIR = "gains"  # inside the package's data folder

_KEYS = {
    "PID": "pid",
    "PD+G": "pd-gravity",
    "CTC": "computed-torque",
    "MPD+G": "modified-pd-gravity",
    "Fuzzy MPD+G (7)": "fuzzy-pd-gravity-7",
    "Fuzzy MPD+G (49)": "fuzzy-pd-gravity-49",
    "Fuzzy MPD+G (7), theta = 0, retuned": "fuzzy-pd-gravity-7-theta0",
}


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
    return f"{_KEYS[label]}_w{effort_weight:g}.json"


def tune_command(label: str, effort_weight: float, out: str | Path) -> list:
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
    argv = ["tune", "--controller", controller]
    if "rule_base" in fixed:
        argv += ["--rule-base", fixed["rule_base"]]
    for name, value in fixed.items():
        if name != "rule_base":
            argv += ["--fix", f"{name}={value}"]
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
        BUDGET["method"],
        "--seed",
        str(BUDGET["seed"]),
        "--swarm",
        str(BUDGET["swarm"]),
        "--iterations",
        str(BUDGET["iterations"]),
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
    return ControllerSpec.from_dict(load(label, effort_weight, folder), label)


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


def tune_all(
    out_dir: str | Path,
    only: Iterable[str] | None = None,
    weights: Iterable[float] = EFFORT_WEIGHTS,
    progress: Callable[[str], None] = lambda msg: None,
) -> list:
    """Runs ``fuzzyarm tune`` for every entry (or the labels in ``only``); returns the files.

    Each run is :func:`tune_command` with ``--quiet``, run in this process
    (``fuzzyarm.cli.main``), writing :func:`file_name` into ``out_dir``.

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
    RuntimeError
        If a ``fuzzyarm tune`` run exits with a nonzero status (the files written so far are
        kept).
    """
    from . import cli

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
        argv = tune_command(label, w, path) + ["--quiet"]
        progress(f"{label}, effort weight {w:g} -> {path}")
        if cli.main(argv) != 0:
            raise RuntimeError(f"fuzzyarm {' '.join(argv)} failed")
        files.append(path)
    return files
