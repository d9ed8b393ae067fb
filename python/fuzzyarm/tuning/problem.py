"""A controller tuning problem as plain data: free parameters, cases, the batched simulation cost,
and :func:`tune`, which minimizes it (the package documentation of :mod:`fuzzyarm.tuning`)."""

from __future__ import annotations

import dataclasses
import math
import os
import time
from collections.abc import Iterable, Sequence
from concurrent.futures import Executor

import numpy as np

from ..spec import ControllerSpec
from .optimizers import OptimizeResult, gradient_descent, pso


@dataclasses.dataclass(frozen=True)
class Param:
    """A free controller parameter, its bounds and its search scale.

    Parameters
    ----------
    name : str
        A key of the controller's parameter dict (``"Kp"``, ``"theta"``...).
    lower, upper : float
        Bounds, in the parameter's units; finite, ``lower < upper`` (``lower > 0`` with ``log``).
    log : bool, optional
        Search on log10 (for gains spanning decades). Default: ``False``.
    joint : int or None, optional
        ``None`` ties one value to every joint; ``i`` (>= 0) frees element i of a per-joint
        vector. Default: ``None``.

    Raises
    ------
    ValueError
        If the bounds are not finite with ``lower < upper``, ``log`` has ``lower <= 0``, or
        ``joint`` is negative.
    """

    name: str
    lower: float
    upper: float
    log: bool = False
    joint: int | None = None

    def __post_init__(self):
        if not (math.isfinite(self.lower) and math.isfinite(self.upper) and self.lower < self.upper):
            raise ValueError(
                f"bounds of {self.label} must be finite with lower < upper, got [{self.lower}, {self.upper}]"
            )
        if self.log and self.lower <= 0:
            raise ValueError(
                f"{self.label} is searched on a log scale: its lower bound must be > 0, got {self.lower}"
            )
        if self.joint is not None and self.joint < 0:
            raise ValueError(f"joint of {self.name} must be >= 0 or None, got {self.joint}")

    @property
    def label(self) -> str:
        """The name, with the joint for a per-joint parameter: ``Kp`` or ``theta[1]``."""
        return self.name if self.joint is None else f"{self.name}[{self.joint}]"

    def to_search(self, value: float) -> float:
        """The search coordinate of a parameter value.

        Parameters
        ----------
        value : float
            A value in the parameter's units (> 0 for a ``log`` parameter).

        Returns
        -------
        float
            ``log10(value)`` for a ``log`` parameter, else ``value``.
        """
        return math.log10(value) if self.log else float(value)

    def from_search(self, x: float) -> float:
        """The parameter value of a search coordinate (the inverse of :meth:`to_search`).

        Parameters
        ----------
        x : float
            A search coordinate.

        Returns
        -------
        float
            ``10**x`` for a ``log`` parameter, else ``x``.
        """
        return 10.0**x if self.log else float(x)

    @property
    def search_bounds(self) -> tuple[float, float]:
        """The bounds in search coordinates: ``(to_search(lower), to_search(upper))``."""
        return self.to_search(self.lower), self.to_search(self.upper)


@dataclasses.dataclass(frozen=True)
class Case:
    """One tuning scenario: a plant, a step target, a disturbance injection and noise seeds.

    Parameters
    ----------
    plant : str
        ``"certain"`` or ``"uncertain"`` (:func:`fuzzyarm.sim.scenario`).
    q_target : tuple of float
        The step target from home [rad], one value per joint; finite (stored as floats).
    injection : str, optional
        Where the disturbance enters, one of :data:`fuzzyarm.sim.INJECTIONS` (``"none"``,
        ``"torque"``, ``"reference"``). Default: ``"none"``.
    fraction : float, optional
        The disturbance's standard deviation as a fraction of the input signal
        (:func:`fuzzyarm.sim.paper_disturbance`). Default: ``0.40``.
    seeds : tuple of int, optional
        Noise seeds, at least one; a case without injection (no noise) runs once, with the
        first, whatever the others. Default: ``(0,)``.

    Raises
    ------
    ValueError
        If the plant or the injection is unknown, ``q_target`` is not finite, or ``seeds`` is
        empty.
    """

    plant: str
    q_target: tuple
    injection: str = "none"
    fraction: float = 0.40
    seeds: tuple = (0,)

    def __post_init__(self):
        from .. import sim

        if self.plant not in sim.SCENARIOS:
            raise ValueError(f"unknown scenario {self.plant!r}; choose one of {', '.join(sim.SCENARIOS)}")
        if self.injection not in sim.INJECTIONS:
            raise ValueError(f"injection is {self.injection!r}; choose {', '.join(sim.INJECTIONS)}")
        if not all(math.isfinite(float(q)) for q in self.q_target):
            raise ValueError(f"q_target must be finite, got {self.q_target}")
        object.__setattr__(self, "q_target", tuple(float(q) for q in self.q_target))
        object.__setattr__(self, "seeds", tuple(int(s) for s in self.seeds))
        if not self.seeds:
            raise ValueError("a case needs at least one seed")

    @property
    def run_seeds(self) -> tuple:
        """The seeds actually run: all of them with an injection, else only the first."""
        return self.seeds if self.injection != "none" else self.seeds[:1]

    @staticmethod
    def parse(name: str, q_target, seeds=(0,), fraction: float = 0.40) -> Case:
        """A case from a scenario name, as the command line's ``--scenario`` takes it.

        Parameters
        ----------
        name : str
            ``certain``, ``uncertain``, ``disturbed`` (= ``certain+torque``), or
            ``<plant>+<injection>`` such as ``uncertain+torque``, ``certain+reference``.
        q_target : array_like
            The step target from home [rad], one value per joint.
        seeds : array_like, optional
            Noise seeds (integers). Default: ``(0,)``.
        fraction : float, optional
            The disturbance as a fraction of the input signal. Default: ``0.40``.

        Returns
        -------
        fuzzyarm.tuning.Case
            The case (injection ``"none"`` without a ``+<injection>``).

        Raises
        ------
        ValueError
            If ``name`` is not such a scenario name, or the case is invalid.
        """
        from .. import sim

        aliases = {"disturbed": "certain+torque"}
        plant, _, inj = aliases.get(name, name).partition("+")
        if plant not in sim.SCENARIOS or inj not in ("", *sim.INJECTIONS):
            raise ValueError(
                f"unknown scenario {name!r}; choose certain, uncertain, disturbed (= certain+torque) "
                "or <certain|uncertain>+<torque|reference>"
            )
        return Case(plant, tuple(q_target), inj or "none", fraction, tuple(seeds))


def default_free_params(
    controller: str,
    rule_base: str = "7",
    fixed: dict | None = None,
    *,
    torque_limits: Sequence[float],
    order: str = "joint",
) -> list:
    """The default free set and bounds of each controller on an arm, wide enough not to bind.

    Every gain is searched on a log scale over four to five decades around its textbook
    value, the same spans for every controller (so no controller is held back by its box):
    Kp in [1, 1e5] and Kv in [0.1, 1e4] for gains in acceleration units (computed torque and
    the proposed controller, which act through M^), tied over the joints; per joint in N m
    units otherwise: Kp in [1, 1e4] and Kv in [0.1, 1e3] for joint 1, every other joint's spans
    scaled by its torque limit over joint 1's; PID's Ki in [1e-2, 1e4] scaled alike; the filter
    pole A of eq. 24 in [200, 2e5]. The proposed controller also frees K in [0, 100] and gamma
    in [0, 5] (eq. 30; 0 turns the term off), theta per joint up to the joint's torque limit
    (F is in [-1, 1], so a larger theta only saturates), and the fuzzy input scales on a log
    scale: lambda in [0.1, 1000] and S_scale in [0.01, 100] (7 rules), E in [0.005, 5] and dE
    in [0.05, 500] (49 rules). Parameters named in ``fixed`` are not free; with theta fixed to
    zero the fuzzy input scales have no effect and are not free either. :func:`bounds_hit`
    says which bound an optimum reached. The arm enters only through ``torque_limits``: the
    tuner holds no robot's constants.

    Parameters
    ----------
    controller : str
        ``"pid"``, ``"pd-gravity"``, ``"computed-torque"``, ``"modified-pd-gravity"`` or
        ``"fuzzy-pd-gravity"``.
    rule_base : str, optional
        The fuzzy rule base of ``fuzzy-pd-gravity``: ``"7"`` (scales lambda, S_scale), any
        other value the 49-rule scales E, dE; ignored for the other controllers.
        Default: ``"7"``.
    fixed : dict or None, optional
        Fixed parameters, by name: those are left out of the free set. Default: ``None``.
    torque_limits : collections.abc.Sequence of float
        The arm's torque limit per joint [N m], each finite and > 0 (keyword only).
    order : str, optional
        The order of the per-joint gains in the search vector: ``"joint"`` (Kp[0], Kv[0],
        Kp[1], Kv[1]...) or ``"parameter"`` (Kp[0], Kp[1]..., Kv[0], Kv[1]...). The bounds are
        the same; a swarm draws its numbers per coordinate, so the order is part of what makes
        a tuning run reproducible (the Pelican's files were tuned joint by joint, the
        industrial arms' parameter by parameter). Default: ``"joint"``.

    Returns
    -------
    list of fuzzyarm.tuning.Param
        The free parameters, with their bounds and search scales.

    Raises
    ------
    ValueError
        If ``controller`` has no default free set, a torque limit is not finite and > 0, or
        ``order`` is unknown.
    """
    fixed = dict(fixed or {})
    limits = [float(v) for v in torque_limits]
    if not limits or not all(math.isfinite(v) and v > 0 for v in limits):
        raise ValueError(f"torque_limits must be finite and > 0, one per joint, got {list(torque_limits)}")
    if order not in ("joint", "parameter"):
        raise ValueError(f"order is {order!r}; choose 'joint' or 'parameter'")
    scales = [v / limits[0] for v in limits]  # joint j's N m spans: joint 1's times this
    if controller == "fuzzy-pd-gravity":
        input_scales = (
            [Param("lambda", 0.1, 1000.0, log=True), Param("S_scale", 0.01, 100.0, log=True)]
            if str(rule_base) == "7"
            else [Param("E", 0.005, 5.0, log=True), Param("dE", 0.05, 500.0, log=True)]
        )
        theta = fixed.get("theta")
        no_fuzzy = theta is not None and not np.any(np.asarray(theta, dtype=float))
        out = [
            Param("Kp", 1.0, 1e5, log=True),
            Param("Kv", 0.1, 1e4, log=True),
            Param("K", 0.0, 100.0),
            Param("gamma", 0.0, 5.0),
            *(Param("theta", 0.0, limit, joint=j) for j, limit in enumerate(limits)),
            *([] if no_fuzzy else input_scales),
            Param("A", 200.0, 2e5, log=True),
        ]
    elif controller == "computed-torque":
        out = [Param("Kp", 1.0, 1e5, log=True), Param("Kv", 0.1, 1e4, log=True)]
    elif controller in ("pd-gravity", "modified-pd-gravity", "pid"):
        spans = {"Kp": (1.0, 1e4), "Kv": (0.1, 1e3)}

        def gain(name: str, j: int) -> Param:
            lower, upper = spans[name]
            return Param(name, lower * scales[j], upper * scales[j], log=True, joint=j)

        if order == "joint":
            out = [gain(name, j) for j in range(len(limits)) for name in spans]
        else:
            out = [gain(name, j) for name in spans for j in range(len(limits))]
        if controller == "pid":
            out += [Param("Ki", 1e-2 * s, 1e4 * s, log=True, joint=j) for j, s in enumerate(scales)]
        if controller == "modified-pd-gravity":
            out.append(Param("A", 200.0, 2e5, log=True))
    else:
        raise ValueError(f"no default free parameters for controller {controller!r}")
    return [p for p in out if p.name not in fixed]


def bounds_hit(free: Sequence[Param], x: Iterable[float], tolerance: float = 0.005) -> list:
    """The parameters whose search coordinate lies at a bound: an optimum the box may have cut short.

    Parameters
    ----------
    free : collections.abc.Sequence of fuzzyarm.tuning.Param
        The free parameters.
    x : collections.abc.Iterable of float
        Their search coordinates, in the same order.
    tolerance : float, optional
        Distance from a bound, as a fraction of the parameter's search span, within which it
        counts as at the bound. Default: ``0.005``.

    Returns
    -------
    list of str
        One ``"<label> lower (<bound>)"`` or ``"<label> upper (<bound>)"`` per parameter at a
        bound, e.g. ``"theta[1] upper (15)"``, in the order of ``free``.
    """
    out = []
    for p, xi in zip(free, x):
        lo, hi = p.search_bounds
        u = (float(xi) - lo) / (hi - lo)
        if u <= tolerance:
            out.append(f"{p.label} lower ({p.lower:g})")
        elif u >= 1.0 - tolerance:
            out.append(f"{p.label} upper ({p.upper:g})")
    return out


def apply_free(params: dict, free: Sequence[Param], x) -> dict:
    """A parameter dict with the free parameters set from a search-coordinate vector.

    Parameters
    ----------
    params : dict
        The full parameter dict to start from (not changed).
    free : collections.abc.Sequence of fuzzyarm.tuning.Param
        The free parameters.
    x : array_like
        Their search coordinates, shape ``(len(free),)``.

    Returns
    -------
    dict
        A copy of ``params``: a tied parameter's value on every joint (or the scalar), a
        per-joint one in its element.

    Raises
    ------
    ValueError
        If ``x`` does not have shape ``(len(free),)``.
    """
    x = np.asarray(x, dtype=float)
    if x.shape != (len(free),):
        raise ValueError(f"x has shape {x.shape}; expected ({len(free)},) for {[p.label for p in free]}")
    params = dict(params)
    for p, xi in zip(free, x):
        val = p.from_search(float(xi))
        if p.joint is None:
            params[p.name] = [val] * len(params[p.name]) if isinstance(params[p.name], list) else val
        else:
            params[p.name] = list(params[p.name])
            params[p.name][p.joint] = val
    return params


def encode_params(free: Sequence[Param], params: dict) -> np.ndarray:
    """Search coordinates of a parameter dict, clipped to the free parameters' bounds.

    Parameters
    ----------
    free : collections.abc.Sequence of fuzzyarm.tuning.Param
        The free parameters.
    params : dict
        Parameters by name, at least the free ones' (a tied parameter: the first joint's value).

    Returns
    -------
    numpy.ndarray
        Shape ``(len(free),)``; a ``log`` parameter's value <= 0 maps to its lower bound.
    """
    x = []
    for p in free:
        v = params[p.name]
        v = v[0 if p.joint is None else p.joint] if isinstance(v, list) else float(v)
        x.append(p.to_search(v) if not (p.log and v <= 0) else p.search_bounds[0])
    bounds = np.array([p.search_bounds for p in free], dtype=float).reshape(len(free), 2)
    return np.clip(np.array(x, dtype=float), bounds[:, 0], bounds[:, 1])


@dataclasses.dataclass
class TuningProblem:
    """A controller tuning problem: plain data (picklable, JSON-able via :meth:`to_dict`).

    The cost it defines is described in the module documentation.

    Parameters
    ----------
    controller : str
        The controller's name, a key of :data:`fuzzyarm.control.CONTROLLERS`.
    free : list of fuzzyarm.tuning.Param
        The free parameters, at least one, each label once (dicts of :class:`Param` fields are
        converted); a parameter is either tied (``joint=None``) or free per joint, not both.
    cases : list of fuzzyarm.tuning.Case
        The cases, at least one (dicts of :class:`Case` fields are converted).
    fixed : dict, optional
        Controller parameters fixed over the defaults, by name. Default: ``{}``.
    duration : float, optional
        Duration of each run [s], > 0. Default: ``2.0``.
    Ts : float, optional
        Sample period [s], > 0. Default: ``1e-3``.
    substeps : int, optional
        Integration substeps per sample period. Default: ``10``.
    divergence_limit : float, optional
        A run whose ``|state|`` exceeds it has diverged and ends; > 0. Default: ``1e3``.
    effort_weight : float, optional
        Weight of ``sum_j rms_torque_j / tau_max_j`` in the cost, >= 0. Default: ``0.0``.
    saturation_weight : float, optional
        Weight of the saturated fraction of the samples in the cost, >= 0. Default: ``10.0``.
    divergence_penalty : float, optional
        Cost scale of a diverged run, >= 0. Default: ``1e3``.

    Raises
    ------
    ValueError
        If the controller is unknown, a free parameter is not one of its parameters (or has no
        such joint) or is listed twice, ``free`` or ``cases`` is empty, a number is out of its
        range, or ``fixed`` is invalid for the controller.
    """

    controller: str
    free: list
    cases: list
    fixed: dict = dataclasses.field(default_factory=dict)
    duration: float = 2.0
    Ts: float = 1e-3
    substeps: int = 10
    divergence_limit: float = 1e3
    effort_weight: float = 0.0
    saturation_weight: float = 10.0
    divergence_penalty: float = 1e3

    def __post_init__(self):
        from .. import control

        if self.controller not in control.CONTROLLERS:
            raise ValueError(
                f"unknown controller {self.controller!r}; choose one of {', '.join(control.CONTROLLERS)}"
            )
        self.free = [p if isinstance(p, Param) else Param(**p) for p in self.free]
        self.cases = [c if isinstance(c, Case) else Case(**c) for c in self.cases]
        if not self.free:
            raise ValueError("a tuning problem needs at least one free parameter")
        if not self.cases:
            raise ValueError("a tuning problem needs at least one case")
        labels = [p.label for p in self.free]
        dup = {l for l in labels if labels.count(l) > 1}
        if dup:
            raise ValueError(f"free parameters listed twice: {sorted(dup)}")
        for name, val in (
            ("duration", self.duration),
            ("Ts", self.Ts),
            ("divergence_limit", self.divergence_limit),
        ):
            if not (math.isfinite(val) and val > 0):
                raise ValueError(f"{name} must be finite and > 0, got {val}")
        for name, val in (
            ("effort_weight", self.effort_weight),
            ("saturation_weight", self.saturation_weight),
            ("divergence_penalty", self.divergence_penalty),
        ):
            if not (math.isfinite(val) and val >= 0):
                raise ValueError(f"{name} must be finite and >= 0, got {val}")
        arm, _ = _arms(self.cases[0].plant)
        known = _defaults(self.controller, arm, self.fixed, validate=True)
        for p in self.free:
            if p.name not in known:
                raise ValueError(
                    f"free parameter {p.name!r} is not a parameter of {self.controller}; "
                    f"known: {', '.join(known)}"
                )
            vec = isinstance(known[p.name], list)
            if p.joint is not None and (not vec or p.joint >= len(known[p.name])):
                raise ValueError(f"{p.label}: {p.name} of {self.controller} has no joint {p.joint}")
        ties = {p.name for p in self.free if p.joint is None}
        clash = {p.name for p in self.free if p.joint is not None} & ties
        if clash:
            raise ValueError(f"{sorted(clash)} are both tied and free per joint")

    # --- plain data
    def to_dict(self) -> dict:
        """The problem as plain JSON-able data (:meth:`from_dict` rebuilds it).

        Returns
        -------
        dict
            The fields by name; ``free`` and ``cases`` as lists of dicts of their fields (the
            cases' ``q_target`` and ``seeds`` as lists).
        """
        d = dataclasses.asdict(self)
        d["cases"] = [dict(c, q_target=list(c["q_target"]), seeds=list(c["seeds"])) for c in d["cases"]]
        return d

    @staticmethod
    def from_dict(d: dict) -> TuningProblem:
        """The problem from its :meth:`to_dict` form.

        Parameters
        ----------
        d : dict
            The fields by name, as :meth:`to_dict` writes them.

        Returns
        -------
        fuzzyarm.tuning.TuningProblem
            The problem, checked as by the constructor.
        """
        return TuningProblem(**d)

    # --- parameter vector
    @property
    def labels(self) -> list:
        """The free parameters' labels (:attr:`Param.label`), in the order of the search vector."""
        return [p.label for p in self.free]

    @property
    def bounds(self) -> tuple[np.ndarray, np.ndarray]:
        """(lower, upper) in search coordinates (log10 for ``log`` parameters)."""
        b = np.array([p.search_bounds for p in self.free], dtype=float)
        return b[:, 0].copy(), b[:, 1].copy()

    def base_params(self) -> dict:
        """The controller's full parameter dict with ``fixed`` applied (before the free ones).

        The defaults are those for the model of the first case's plant.

        Returns
        -------
        dict
            Every parameter of the controller, by name (per-joint ones as lists).
        """
        arm, _ = _arms(self.cases[0].plant)
        return _defaults(self.controller, arm, self.fixed)

    def decode(self, x) -> dict:
        """The full parameter dict for a search-coordinate vector.

        Parameters
        ----------
        x : array_like
            Search coordinates, shape ``(d,)``, one per free parameter.

        Returns
        -------
        dict
            :meth:`base_params` with the free parameters set: a tied parameter's value on every
            joint, a per-joint one in its element.

        Raises
        ------
        ValueError
            If ``x`` does not have shape ``(d,)``.
        """
        return apply_free(self.base_params(), self.free, x)

    def encode(self, params: dict) -> np.ndarray:
        """Search coordinates of a parameter dict, clipped to the bounds.

        Parameters
        ----------
        params : dict
            Parameters by name, at least the free ones' (tied parameters: the first joint's
            value is taken).

        Returns
        -------
        numpy.ndarray
            The search coordinates, shape ``(d,)``, clipped to :attr:`bounds`; a ``log``
            parameter's value <= 0 maps to its lower bound.
        """
        return encode_params(self.free, params)

    @property
    def simulations_per_candidate(self) -> int:
        """Simulations per evaluated candidate: the cases' :attr:`Case.run_seeds`, summed."""
        return sum(len(c.run_seeds) for c in self.cases)

    def cost_function(
        self, executor: Executor | None = None, chunks: int | None = None, threads: int = 0
    ) -> BatchCost:
        """The batched cost function of this problem, for :func:`pso` / :func:`gradient_descent`.

        Parameters
        ----------
        executor : concurrent.futures.Executor or None, optional
            Where to run the chunks of each call; ``None``: serially, in this process.
            Default: ``None``.
        chunks : int or None, optional
            Tasks per call with an ``executor``. Default: ``None`` (``2 x os.cpu_count()``).
        threads : int, optional
            Threads of each simulate_batch (``0``: all cores). Default: ``0``.

        Returns
        -------
        fuzzyarm.tuning.BatchCost
            ``BatchCost(self, executor=executor, chunks=chunks, threads=threads)``.
        """
        return BatchCost(self, executor=executor, chunks=chunks, threads=threads)

    def evaluate_params(self, params_list: Sequence[dict], threads: int = 0) -> list:
        """Costs of full parameter dicts: ONE simulate_batch over all candidates x cases x seeds.

        Parameters
        ----------
        params_list : collections.abc.Sequence of dict
            Full parameter dicts of the controller (e.g. from :meth:`decode`).
        threads : int, optional
            Threads of the simulate_batch (``0``: all cores). Default: ``0``.

        Returns
        -------
        list of float
            The cost of each dict, in order (module documentation).
        """
        return _costs_of(self, list(params_list), threads)


_ARMS: dict = {}


def _arms(plant: str):
    if plant not in _ARMS:
        from .. import sim

        _ARMS[plant] = sim.scenario(plant)
    return _ARMS[plant]


def _defaults(controller: str, arm, fixed: dict, validate: bool = False) -> dict:
    """The full parameter dict: the controller's Params defaults for ``arm`` with ``fixed`` over
    them (names and types checked; values too with ``validate``, once per problem)."""
    from .. import control

    return control.default_params(controller, arm, validate=validate, **fixed)


def _jobs_for(problem: TuningProblem, params: dict) -> list:
    from .. import sim

    jobs = []
    spec = ControllerSpec(problem.controller, params)
    for case in problem.cases:
        model, plant = _arms(case.plant)
        ctl = spec.build(model)
        ref = sim.step(case.q_target)
        sigma = (
            sim.paper_disturbance(
                plant, case.q_target, "torque" if case.injection == "none" else case.injection, case.fraction
            )
            if case.injection != "none"
            else 0.0
        )
        for seed in case.run_seeds:
            jobs.append(
                sim.Job(
                    plant,
                    ctl,
                    ref,
                    problem.duration,
                    Ts=problem.Ts,
                    substeps=problem.substeps,
                    injection=case.injection,
                    disturbance_sigma=sigma,
                    seed=seed,
                    record=False,
                    divergence_limit=problem.divergence_limit,
                )
            )
    return jobs


def run_cost(
    result,
    scale: np.ndarray,
    tau_max: np.ndarray,
    expected_samples: int,
    effort_weight: float = 0.0,
    saturation_weight: float = 10.0,
    divergence_penalty: float = 1e3,
) -> float:
    """The cost of one run (module documentation): ITAE per unit of ``scale``, effort,
    saturation, or the divergence penalty.

    Parameters
    ----------
    result : fuzzyarm._core.simulator.SimulationResult2
        The run (``itae``, ``rms_torque``, ``diverged``, ``samples``, ``saturated_samples``).
    scale : numpy.ndarray
        Per joint, what the ITAE is divided by: the step's ``|q_target_j|`` or a motion's
        amplitude [rad], shape ``(dof,)``; a joint with 0 uses the raw ITAE.
    tau_max : numpy.ndarray
        The torque limits [N m], shape ``(dof,)``.
    expected_samples : int
        Samples of a run that does not end early (duration / Ts).
    effort_weight : float, optional
        Weight of ``sum_j rms_torque_j / tau_max_j``. Default: ``0.0``.
    saturation_weight : float, optional
        Weight of the saturated fraction of the samples. Default: ``10.0``.
    divergence_penalty : float, optional
        Cost scale of a diverged run. Default: ``1e3``.

    Returns
    -------
    float
        The cost of the run.
    """
    itae = np.asarray(result.itae, dtype=float)
    rms = np.asarray(result.rms_torque, dtype=float)
    amp = np.abs(np.asarray(scale, dtype=float))
    if result.diverged or not (np.all(np.isfinite(itae)) and np.all(np.isfinite(rms))):
        done = min(1.0, result.samples / expected_samples) if expected_samples > 0 else 0.0
        return divergence_penalty * (2.0 - done)
    w = np.where(amp > 0, 1.0 / np.where(amp > 0, amp, 1.0), 1.0)
    cost = math.fsum((w * itae).tolist())
    if effort_weight:
        cost += effort_weight * math.fsum((rms / tau_max).tolist())
    if saturation_weight:
        cost += saturation_weight * result.saturated_samples / max(1, result.samples)
    return cost


def _job_cost(problem: TuningProblem, case: Case, r, tau_max: np.ndarray) -> float:
    return run_cost(
        r,
        np.asarray(case.q_target, dtype=float),
        tau_max,
        int(round(problem.duration / problem.Ts)),
        problem.effort_weight,
        problem.saturation_weight,
        problem.divergence_penalty,
    )


def _costs_of(problem: TuningProblem, params_list: list, threads: int) -> list:
    from .. import sim

    jobs, owners = [], []
    for params in params_list:
        js = _jobs_for(problem, params)
        jobs += js
        owners.append(len(js))
    results = sim.simulate_batch(jobs, threads=threads)
    per_case = [c for c in problem.cases for _ in c.run_seeds]
    tau_max = {c.plant: np.asarray(_arms(c.plant)[0].torque_limits, dtype=float) for c in problem.cases}
    costs, i = [], 0
    for n in owners:
        vals = [
            _job_cost(problem, case, r, tau_max[case.plant]) for case, r in zip(per_case, results[i : i + n])
        ]
        means, j = [], 0
        for case in problem.cases:  # each case weighs the same, whatever its number of seeds
            k = len(case.run_seeds)
            means.append(math.fsum(vals[j : j + k]) / k)
            j += k
        costs.append(math.fsum(means) / len(means))
        i += n
    return costs


def _evaluate_chunk(problem_dict: dict, X: np.ndarray, threads: int = 0) -> list:
    """Worker side of :class:`BatchCost` with an executor: plain data in, plain floats out."""
    problem = TuningProblem.from_dict(problem_dict)
    return _costs_of(problem, [problem.decode(x) for x in np.asarray(X, dtype=float)], threads)


class BatchCost:
    """The batched cost ``f(X) -> costs`` of a :class:`TuningProblem` (X: (n, d) search
    coordinates). Serial: one simulate_batch per call. With ``executor``: ``chunks`` tasks of
    plain data per call (default: 2 x os.cpu_count(), at most n), results in order.
    Counts ``evaluations`` (candidates evaluated, attribute) and :attr:`simulations`.

    Parameters
    ----------
    problem : fuzzyarm.tuning.TuningProblem
        The problem.
    executor : concurrent.futures.Executor or None, optional
        Where to run the chunks (e.g. a Dask ``client.get_executor()``); ``None``: serially, in
        this process. Default: ``None``.
    chunks : int or None, optional
        Tasks per call with an ``executor``, >= 1. Default: ``None`` (``2 x os.cpu_count()``).
    threads : int, optional
        Threads of each simulate_batch (``0``: all cores). Default: ``0``.

    Raises
    ------
    ValueError
        If ``chunks`` is < 1.
    """

    def __init__(
        self,
        problem: TuningProblem,
        executor: Executor | None = None,
        chunks: int | None = None,
        threads: int = 0,
    ):
        if chunks is not None and int(chunks) < 1:
            raise ValueError(f"chunks must be >= 1, got {chunks}")
        self.problem = problem
        self.executor = executor
        self.chunks = chunks
        self.threads = int(threads)
        self.simulations_per_candidate = problem.simulations_per_candidate
        self.evaluations = 0
        self._dict = problem.to_dict()

    @property
    def simulations(self) -> int:
        """Simulations run so far: ``evaluations * simulations_per_candidate``."""
        return self.evaluations * self.simulations_per_candidate

    def decode(self, x) -> dict:
        """The full parameter dict of a search-coordinate vector (:meth:`TuningProblem.decode`).

        Parameters
        ----------
        x : array_like
            Search coordinates, shape ``(d,)``.

        Returns
        -------
        dict
            The controller's full parameter dict.
        """
        return self.problem.decode(x)

    def __call__(self, X) -> np.ndarray:
        """The costs of the candidates ``X``.

        Parameters
        ----------
        X : array_like
            Search coordinates, shape ``(n, d)`` (or ``(d,)`` for one candidate).

        Returns
        -------
        numpy.ndarray
            The ``n`` costs, shape ``(n,)``, in the order of ``X``.
        """
        X = np.atleast_2d(np.asarray(X, dtype=float))
        if X.shape[1] != len(self.problem.free):
            raise ValueError(
                f"X has shape {X.shape}; expected (n, {len(self.problem.free)}) for {self.problem.labels}"
            )
        self.evaluations += X.shape[0]
        if self.executor is None:
            return np.array(_costs_of(self.problem, [self.problem.decode(x) for x in X], self.threads))
        n = X.shape[0]
        k = min(n, int(self.chunks or 2 * (os.cpu_count() or 1)))
        parts = np.array_split(np.arange(n), k)
        futures = [
            self.executor.submit(_evaluate_chunk, self._dict, X[idx], self.threads)
            for idx in parts
            if idx.size
        ]
        out = []
        for fut in futures:
            out += list(fut.result())
        return np.array(out, dtype=float)


def tune(
    problem: TuningProblem,
    method: str = "pso",
    seed: int | None = None,
    swarm: int | None = None,
    iterations: int = 20,
    polish: int = 0,
    include_defaults: bool = True,
    executor: Executor | None = None,
    chunks: int | None = None,
    threads: int = 0,
    callback=None,
    **options,
) -> OptimizeResult:
    """Tunes ``problem``: ``method`` ``pso`` (alias ``gdo``: the paper's name) or ``gradient``.

    PSO starts one particle at the current (default + fixed) parameters when
    ``include_defaults``; ``polish`` > 0 runs that many gradient iterations from the PSO best.
    The gradient method starts from the current parameters; it and the polish run with
    ``fd_step=1e-3`` and ``initial_step=0.05``.

    Parameters
    ----------
    problem : fuzzyarm.tuning.TuningProblem
        The problem.
    method : str, optional
        ``"pso"`` (aliases ``"gdo"``, ``"gdoa"``) or ``"gradient"``. Default: ``"pso"``.
    seed : int or None, optional
        Seed of the swarm (``pso`` only). Default: ``None``, the PSO default ``0``.
    swarm : int or None, optional
        Number of particles (``pso`` only). Default: ``None``, the PSO default ``16``.
    iterations : int, optional
        PSO generations after the initial one, or the gradient method's ``max_iterations``.
        Default: ``20``.
    polish : int, optional
        Gradient iterations run from the PSO best (``pso`` only; ``0``: none); their best
        replaces the PSO's if lower. Default: ``0``.
    include_defaults : bool, optional
        Start one particle at the current parameters (``pso`` only). Default: ``True``.
    executor : concurrent.futures.Executor or None, optional
        Where to run the cost's chunks (:class:`BatchCost`). Default: ``None`` (serially).
    chunks : int or None, optional
        Tasks per cost call with an ``executor``. Default: ``None`` (``2 x os.cpu_count()``).
    threads : int, optional
        Threads of each simulate_batch (``0``: all cores). Default: ``0``.
    callback : callable or None, optional
        ``callback(step, best_cost, evaluations)``, passed to :func:`pso` or
        :func:`gradient_descent`; the polish reports on it too, its iteration ``k`` as step
        ``iterations + k`` and its evaluations added to the PSO's. Default: ``None``.
    **options
        Further keyword arguments of :func:`pso` or :func:`gradient_descent` (for the latter,
        not ``fd_step`` or ``initial_step``, which it already sets).

    Returns
    -------
    fuzzyarm.tuning.OptimizeResult
        The best point; ``params``: its full parameter dict; ``evaluations``, ``simulations``,
        ``wall_time`` and ``history`` over both stages; ``method`` ``"pso"``, ``"gradient"`` or
        ``"pso+gradient"``.

    Raises
    ------
    ValueError
        If ``method`` is unknown, ``seed`` or ``swarm`` is given with ``method="gradient"``, or
        an optimizer's argument is invalid.
    """
    method = {"gdo": "pso", "gdoa": "pso"}.get(method, method)
    if method not in ("pso", "gradient"):
        raise ValueError(f"method is {method!r}; choose pso (alias gdo) or gradient")
    if method == "gradient":
        given = {k: v for k, v in (("seed", seed), ("swarm", swarm)) if v is not None}
        if given:
            raise ValueError(
                "seed and swarm are PSO options; method='gradient' does not take them, got "
                + ", ".join(f"{k}={v!r}" for k, v in given.items())
            )
    f = problem.cost_function(executor=executor, chunks=chunks, threads=threads)
    t0 = time.perf_counter()
    x_def = problem.encode(problem.base_params())
    if method == "pso":
        res = pso(
            f,
            problem.bounds,
            swarm=16 if swarm is None else swarm,
            iterations=iterations,
            seed=0 if seed is None else seed,
            init=x_def[None, :] if include_defaults else None,
            callback=callback,
            **options,
        )
    else:
        # fd_step and initial_step have defaults here; options may override them.
        gradient_options = {"fd_step": 1e-3, "initial_step": 0.05, **options}
        res = gradient_descent(
            f,
            problem.bounds,
            x0=x_def,
            max_iterations=iterations,
            callback=callback,
            **gradient_options,
        )
    if polish and method == "pso":
        pso_res = res

        def polish_progress(k: int, cost: float, evaluations: int) -> None:
            if callback is not None:
                callback(iterations + k, min(cost, pso_res.cost), pso_res.evaluations + evaluations)

        g = gradient_descent(
            f,
            problem.bounds,
            x0=res.x,
            max_iterations=polish,
            fd_step=1e-3,
            initial_step=0.05,
            callback=polish_progress,
        )
        hist = res.history + g.history[1:]
        if g.cost < res.cost:
            res = dataclasses.replace(res, x=g.x, cost=g.cost)
        res = dataclasses.replace(res, history=hist, method="pso+gradient")
    res = dataclasses.replace(
        res,
        evaluations=f.evaluations,
        simulations=f.simulations,
        wall_time=time.perf_counter() - t0,
        params=problem.decode(res.x),
    )
    return res


def evaluate_spec(problem: TuningProblem, spec_or_params: dict, threads: int = 0) -> float:
    """The cost of one parameter dict (or ``{"controller", "params"}`` spec) on ``problem``.

    Parameters
    ----------
    problem : fuzzyarm.tuning.TuningProblem
        The problem.
    spec_or_params : dict
        Parameters by name, or a spec dict (it has a ``controller`` entry) whose ``params`` are
        taken; its ``controller`` must be ``problem.controller``. The parameters override
        :meth:`TuningProblem.base_params`, so a partial dict is completed with the defaults and
        ``fixed``.
    threads : int, optional
        Threads of the simulate_batch (``0``: all cores). Default: ``0``.

    Returns
    -------
    float
        The cost (module documentation).

    Raises
    ------
    ValueError
        If ``spec_or_params`` is a spec dict of another controller than ``problem.controller``.
    """
    if "controller" in spec_or_params and spec_or_params["controller"] != problem.controller:
        raise ValueError(
            f"the spec is for controller {spec_or_params['controller']!r}, the problem tunes "
            f"{problem.controller!r}"
        )
    params = (
        spec_or_params.get("params", spec_or_params) if "controller" in spec_or_params else spec_or_params
    )
    full = problem.base_params()
    full.update(params)
    return problem.evaluate_params([full], threads)[0]


# --------------------------------------------------------------------------- gains files
