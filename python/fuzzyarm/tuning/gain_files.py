"""Gains files: what :func:`fuzzyarm.tuning.tune` writes, read back and checked."""

from __future__ import annotations

import json
from importlib import resources
from pathlib import Path

from ..spec import ControllerSpec
from .optimizers import OptimizeResult
from .problem import TuningProblem, bounds_hit

GAINS_FILE = "gains/fuzzy-pd-gravity-7_w0.json"  # the shipped proposed controller
# Format 2 holds each gain once (format 1, of fuzzyarm 0.1, also wrote the tuned ones under
# "tuned"); `python -m fuzzyarm.tuning.upgrade_gains` converts a format-1 file.
GAINS_FORMAT = 2


def save_gains(path, problem: TuningProblem, result: OptimizeResult, command: str, budget: dict) -> Path:
    """Writes the tuned gains JSON: a ``fuzzyarm.control.from_spec`` spec plus the cost,
    the budget, the problem and the exact command line.

    Parameters
    ----------
    path : path-like
        The file to write (overwritten).
    problem : fuzzyarm.tuning.TuningProblem
        The problem that was tuned.
    result : fuzzyarm.tuning.OptimizeResult
        Its result, from a :class:`BatchCost` search (``result.params`` set, as :func:`tune`
        returns it).
    command : str
        The command line that made it.
    budget : dict
        The search budget (``method``, ``seed``, ``swarm``, ``iterations``...); written with
        ``evaluations``, ``simulations`` and ``wall_time_s`` added.

    Returns
    -------
    pathlib.Path
        ``path``. The file holds ``format`` (:data:`GAINS_FORMAT`), ``controller``, ``params``
        (every parameter, each gain once), then ``free`` (the labels of the tuned ones),
        ``bounds_hit``, ``cost``, ``budget``, ``history``, ``problem``, ``command`` and
        ``fuzzyarm_version``.

    Raises
    ------
    ValueError
        If ``result.params`` is ``None``.
    """
    from .. import __version__

    extra = {
        "free": list(problem.labels),  # which of params were tuned; each value is in params, once
        "bounds_hit": bounds_hit(problem.free, result.x),
        "cost": float(result.cost),
        "budget": dict(
            budget,
            evaluations=int(result.evaluations),
            simulations=int(result.simulations),
            wall_time_s=round(float(result.wall_time), 3),
        ),
        "history": [float(h) for h in result.history],
        "problem": problem.to_dict(),
        "command": command,
        "fuzzyarm_version": __version__,
    }
    if result.params is None:
        raise ValueError("save_gains needs the result of a BatchCost search: result.params is None")
    extra = {"format": GAINS_FORMAT, **extra}  # after params: a spec's to_dict writes its extra there
    doc = ControllerSpec(problem.controller, result.params, extra=extra).to_dict()
    path = Path(path)
    path.write_text(json.dumps(doc, indent=2) + "\n")
    return path


def load_gains(path=None) -> dict:
    """The tuned gains as a spec dict (``controller``, ``params``, plus ``cost``, ``budget``,
    ``command``, ...); ``path=None`` loads the proposed controller's gains shipped in the
    package (:mod:`fuzzyarm.experiments.gains` has every controller's).

    Parameters
    ----------
    path : path-like or None, optional
        A gains file (:func:`save_gains`); ``None``: the shipped :data:`GAINS_FILE`.
        Default: ``None``.

    Returns
    -------
    dict
        The gains document, checked by :func:`parse_gains`.

    Raises
    ------
    OSError
        If the file cannot be read (FileNotFoundError if it does not exist).
    ValueError
        If it is not a gains file.
    """
    if path is None:
        text = resources.files("fuzzyarm").joinpath("data", GAINS_FILE).read_text()
        where = f"fuzzyarm/data/{GAINS_FILE}"
    else:
        text = Path(path).read_text()
        where = str(path)
    return parse_gains(text, where)


def parse_gains(text: str, where: str) -> dict:
    """A gains document from its JSON text; ``where`` names it in errors.

    Parameters
    ----------
    text : str
        The JSON text.
    where : str
        Where it comes from (a path), for the error messages.

    Returns
    -------
    dict
        The document: a JSON object with a ``controller`` entry and a nonempty ``params``
        object (a hand-written spec, or a tuning output of format :data:`GAINS_FORMAT`).

    Raises
    ------
    ValueError
        If ``text`` is not JSON, or not such an object, or a gains file of another format (the
        message names the command that converts it).
    """
    try:
        doc = json.loads(text)
    except json.JSONDecodeError as exc:
        raise ValueError(f"{where} is not JSON: {exc}") from None
    if not isinstance(doc, dict):
        raise ValueError(f"{where} holds a {type(doc).__name__}, not a gains object; not a gains file")
    for key in ("controller", "params"):
        if key not in doc:
            raise ValueError(f"{where} has no {key!r} entry; not a gains file")
    if not isinstance(doc["params"], dict) or not doc["params"]:
        raise ValueError(f"{where} has no gains in 'params'; not a gains file")
    if "tuned" in doc or doc.get("format", GAINS_FORMAT) != GAINS_FORMAT:
        raise ValueError(
            f"{where} is a gains file of format {doc.get('format', 1)} (fuzzyarm 0.1 wrote each tuned gain "
            f"twice); this fuzzyarm reads format {GAINS_FORMAT}: convert it once with "
            f"`python -m fuzzyarm.tuning.upgrade_gains {where}`"
        )
    return doc


def tuned_values(doc: dict) -> dict:
    """The tuned values of a gains document, by label (``Kp``, ``theta[1]``...), read from its
    ``params`` (the online law's ``adaptation_gain`` from its ``basis``): each is stored once.

    Parameters
    ----------
    doc : dict
        A gains document of format :data:`GAINS_FORMAT` (``free`` lists the tuned labels; a
        document without ``free``, such as a hand-written spec, has none).

    Returns
    -------
    dict
        ``{label: value}`` in the order of ``free``; a tied per-joint gain reads its first joint.

    Raises
    ------
    ValueError
        If a label of ``free`` names no parameter of the document.
    """
    out = {}
    for label in doc.get("free", []):
        name, _, joint = label.partition("[")
        try:
            if name == "adaptation_gain" and "basis" in doc:
                value = doc["basis"]["adaptation_gain"]
            else:
                value = doc["params"][name]
                value = (
                    value[int(joint.rstrip("]"))]
                    if joint
                    else (value[0] if isinstance(value, list) else value)
                )
        except (KeyError, IndexError, ValueError, TypeError):
            raise ValueError(f"free parameter {label!r} names no parameter of the gains document") from None
        out[label] = float(value)
    return out
