"""Every controller of the comparisons and every experiment's tuning budget, defined once.

A :class:`ControllerEntry` names a tuned controller: its label in the tables, the controller
(a key of :data:`fuzzyarm.control.CONTROLLERS`), its fixed parameters, the stem of its gains
files and, for the fast-tracking group's learned term, the basis mode. Its tuning bounds are
:func:`fuzzyarm.tuning.default_free_params` on the arm it is tuned on (the same spans for
every controller, scaled by the arm's torque limits), less what has no effect.

An :class:`Experiment` names the entries it tunes alike, its budget and the order of the
per-joint gains in the search vector. Adding a controller to every experiment is one entry in
:data:`ENTRIES` with the three experiments in its ``experiments``: each experiment's tables
list :func:`labels` of it (tests/test_registry.py shows it).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping, Sequence
from types import MappingProxyType
from typing import Any

import numpy as np

from .. import tuning

__all__ = [
    "Budget",
    "ControllerEntry",
    "Experiment",
    "ENTRIES",
    "EXPERIMENTS",
    "ADAPTATION_GAIN",
    "DEFAULT_ADAPTATION_GAIN",
    "PROPOSED",
    "RETUNED",
    "entry",
    "labels",
    "register",
]

PROPOSED = "Fuzzy MPD+G (7)"
# The proposed controller without its fuzzy term, tuned on its own.
RETUNED = "Fuzzy MPD+G (7), theta = 0, retuned"
# The learned term's online law: the gain of eq. 28's adaptation, searched on a log scale.
ADAPTATION_GAIN = tuning.Param("adaptation_gain", 0.1, 1e6, log=True)
DEFAULT_ADAPTATION_GAIN = 20.0  # the online law's gain on the documented defaults (untuned)


@dataclasses.dataclass(frozen=True)
class Budget:
    """A particle swarm's budget: ``swarm * (iterations + 1)`` evaluations from ``seed``.

    Parameters
    ----------
    swarm : int
        Particles, >= 2.
    iterations : int
        Generations after the first, >= 1.
    seed : int, optional
        The swarm's seed. Default: ``0``.
    method : str, optional
        ``"pso"``, the only method the experiments use. Default: ``"pso"``.
    """

    swarm: int
    iterations: int
    seed: int = 0
    method: str = "pso"

    def __post_init__(self):
        if self.swarm < 2 or self.iterations < 1:
            raise ValueError(
                f"a budget needs swarm >= 2 and iterations >= 1, got {self.swarm} x {self.iterations}"
            )
        if self.method != "pso":
            raise ValueError(f"the experiments tune with pso, not {self.method!r}")

    def as_dict(self) -> dict:
        """The budget as the gains files record it.

        Returns
        -------
        dict
            ``{"method", "seed", "swarm", "iterations"}``.
        """
        return {"method": self.method, "seed": self.seed, "swarm": self.swarm, "iterations": self.iterations}


@dataclasses.dataclass(frozen=True)
class ControllerEntry:
    """One tuned controller of the comparisons.

    Parameters
    ----------
    label : str
        Its row in the tables (``"PD+G"``, ``"Fuzzy MPD+G (7)"``...).
    controller : str
        A key of :data:`fuzzyarm.control.CONTROLLERS`.
    key : str
        The stem of its gains files (``pd-gravity`` -> ``pd-gravity_w0.json``).
    fixed : collections.abc.Mapping, optional
        Parameters fixed over the controller's defaults (``rule_base``, ``theta``...).
        Default: none.
    experiments : tuple of str, optional
        The experiments of :data:`EXPERIMENTS` that tune and compare it. Default: all three.
    basis : str or None, optional
        The learned term of the fast-tracking group (``"offline"`` or ``"online"``), in place of
        the Mamdani term; ``None`` for the others. Default: ``None``.
    """

    label: str
    controller: str
    key: str
    fixed: Mapping[str, Any] = dataclasses.field(default_factory=dict)
    experiments: tuple = ("steps", "tracking", "industrial")
    basis: str | None = None

    def __post_init__(self):
        from .. import control

        if self.controller not in control.CONTROLLERS:
            raise ValueError(
                f"{self.label}: unknown controller {self.controller!r}; choose one of {', '.join(control.CONTROLLERS)}"
            )
        unknown = [e for e in self.experiments if e not in EXPERIMENTS]
        if unknown:
            raise ValueError(
                f"{self.label}: unknown experiments {unknown}; choose from {', '.join(EXPERIMENTS)}"
            )
        if self.basis not in (None, "offline", "online"):
            raise ValueError(f"{self.label}: basis is {self.basis!r}; choose None, 'offline' or 'online'")
        object.__setattr__(self, "fixed", MappingProxyType(dict(self.fixed)))

    @property
    def rule_base(self) -> str:
        """The fuzzy rule base (``"7"`` unless fixed otherwise)."""
        return str(self.fixed.get("rule_base", "7"))

    def free_params(self, torque_limits: Sequence[float], order: str = "joint") -> list:
        """The free set and bounds on an arm with these torque limits.

        :func:`fuzzyarm.tuning.default_free_params`; with a learned basis term theta and
        S_scale (the Mamdani term's) have no effect and are not free, lambda only enters the
        online law's ``s = de_f + lambda e`` (free for the online term only), and the online
        law's gain :data:`ADAPTATION_GAIN` is last.

        Parameters
        ----------
        torque_limits : collections.abc.Sequence of float
            The arm's torque limit per joint [N m].
        order : str, optional
            The order of the per-joint gains (:func:`fuzzyarm.tuning.default_free_params`).
            Default: ``"joint"``.

        Returns
        -------
        list of fuzzyarm.tuning.Param
            The free parameters.
        """
        free = tuning.default_free_params(
            self.controller, self.rule_base, dict(self.fixed), torque_limits=torque_limits, order=order
        )
        if self.basis is not None:
            drop = {"theta", "S_scale"} | ({"lambda"} if self.basis == "offline" else set())
            free = [p for p in free if p.name not in drop]
        if self.basis == "online":
            free.append(ADAPTATION_GAIN)
        return free

    def theta_off(self) -> bool:
        """Whether theta is fixed to zero (the fuzzy term off).

        Returns
        -------
        bool
            ``True`` when ``fixed`` holds a theta that is zero on every joint.
        """
        theta = self.fixed.get("theta")
        return theta is not None and not np.any(np.asarray(theta, dtype=float))


@dataclasses.dataclass(frozen=True)
class Experiment:
    """One experiment's tuning: its budget and the order of its search vector.

    Parameters
    ----------
    name : str
        ``"steps"``, ``"tracking"`` or ``"industrial"``.
    budget : Budget
        The swarm's budget, the same for every controller of the experiment.
    order : str
        The order of the per-joint gains (:func:`fuzzyarm.tuning.default_free_params`).
    description : str
        One line: what is tuned on what.
    """

    name: str
    budget: Budget
    order: str
    description: str


EXPERIMENTS: Mapping[str, Experiment] = MappingProxyType(
    {
        "steps": Experiment(
            "steps",
            Budget(swarm=20, iterations=30),
            "joint",
            "the Pelican's steps (pi/10, pi/30) and (pi/2, pi/4), certain, uncertain and disturbed, 2 s",
        ),
        "tracking": Experiment(
            "tracking",
            Budget(swarm=20, iterations=30),
            "joint",
            "the Pelican's fast training motions, certain, uncertain and disturbed, 2 s",
        ),
        "industrial": Experiment(
            "industrial",
            Budget(swarm=12, iterations=15),
            "parameter",
            "a 10 % step of each joint's range on the arm, certain, uncertain and disturbed, 2 s",
        ),
    }
)

_ENTRIES: dict[str, ControllerEntry] = {}
# The entries by label, in the order of the tables (a read-only view: add with register()).
ENTRIES: Mapping[str, ControllerEntry] = MappingProxyType(_ENTRIES)


def register(new: ControllerEntry) -> ControllerEntry:
    """Adds an entry (its label and file key unused so far); returns it.

    Parameters
    ----------
    new : ControllerEntry
        The entry.

    Returns
    -------
    ControllerEntry
        ``new``.

    Raises
    ------
    ValueError
        If its label or its key is taken.
    """
    if new.label in _ENTRIES:
        raise ValueError(f"a controller labelled {new.label!r} is registered already")
    if any(e.key == new.key for e in _ENTRIES.values()):
        raise ValueError(f"the gains file key {new.key!r} is taken")
    _ENTRIES[new.label] = new
    return new


def unregister(label: str) -> None:
    """Removes the entry ``label`` (what a test registered); ``KeyError`` if there is none."""
    del _ENTRIES[label]


for _e in (
    ControllerEntry("PID", "pid", "pid", experiments=("steps", "industrial")),
    ControllerEntry("PD+G", "pd-gravity", "pd-gravity"),
    ControllerEntry("CTC", "computed-torque", "computed-torque"),
    ControllerEntry(
        "MPD+G", "modified-pd-gravity", "modified-pd-gravity", experiments=("steps", "industrial")
    ),
    ControllerEntry(PROPOSED, "fuzzy-pd-gravity", "fuzzy-pd-gravity-7", {"rule_base": "7"}),
    ControllerEntry(
        "Fuzzy MPD+G (49)", "fuzzy-pd-gravity", "fuzzy-pd-gravity-49", {"rule_base": "49"}, ("steps",)
    ),
    ControllerEntry(
        RETUNED,
        "fuzzy-pd-gravity",
        "fuzzy-pd-gravity-7-theta0",
        {"rule_base": "7", "theta": 0.0},
        ("steps", "tracking"),
    ),
    ControllerEntry(
        "Basis MPD+G, offline",
        "fuzzy-pd-gravity",
        "basis-offline",
        {"rule_base": "7"},
        ("tracking",),
        basis="offline",
    ),
    ControllerEntry(
        "Basis MPD+G, online",
        "fuzzy-pd-gravity",
        "basis-online",
        {"rule_base": "7"},
        ("tracking",),
        basis="online",
    ),
):
    register(_e)


def entry(label: str) -> ControllerEntry:
    """The entry of a label.

    Parameters
    ----------
    label : str
        A key of :data:`ENTRIES`.

    Returns
    -------
    ControllerEntry
        Its entry.

    Raises
    ------
    ValueError
        If no entry has that label (the message lists them).
    """
    try:
        return _ENTRIES[label]
    except KeyError:
        raise ValueError(f"unknown controller label {label!r}; known: {', '.join(_ENTRIES)}") from None


def labels(experiment: str) -> tuple:
    """The labels an experiment tunes and compares, in the order of :data:`ENTRIES`.

    Parameters
    ----------
    experiment : str
        A key of :data:`EXPERIMENTS`.

    Returns
    -------
    tuple of str
        The labels.

    Raises
    ------
    ValueError
        If the experiment is unknown.
    """
    if experiment not in EXPERIMENTS:
        raise ValueError(f"unknown experiment {experiment!r}; choose from {', '.join(EXPERIMENTS)}")
    return tuple(e.label for e in _ENTRIES.values() if experiment in e.experiments)
