"""Offline gain tuning: particle swarm with constriction (the paper's eqs. 19-23, corrected),
projected gradient descent with Armijo backtracking, and a batched simulation cost.

Optimizers (generic, minimization, box bounds)
----------------------------------------------
Both take a *batched* cost ``f(X) -> costs`` with ``X`` of shape ``(n, d)`` and return a
:class:`OptimizeResult` (best point, best cost, history, evaluations, simulations).

* :func:`pso`: global-best particle swarm with Clerc and Kennedy's constriction
  (the update the paper prints as eqs. 19-22)::

      v <- chi (v + c1 r1 (p - x) + c2 r2 (g - x)),   x <- x + v
      chi = 2 / |2 - phi - sqrt(phi^2 - 4 phi)|,       phi = c1 + c2 > 4

  with r1, r2 ~ U(0, 1) drawn per particle and per dimension. c1 = c2 = 2.05 gives
  chi = 0.72984. The paper's eq. 21 omits the absolute value: for phi > 4 its
  denominator 2 - phi - sqrt(phi^2 - 4 phi) is negative, so the printed chi is -0.7298,
  which would reverse every velocity; we use the absolute value (:func:`constriction`,
  :func:`paper_constriction` keeps the printed formula for the record). Eq. 23 compares a
  cost with a position; we read it as the usual rule for a minimization: a particle's
  personal best p is replaced only when its new position is *strictly* better,
  f(x) < f(p). The global best g is the best personal best (ties: lowest particle index).
  Velocities are clamped to ``+-v_max = velocity_fraction * (upper - lower)`` per dimension.
  Bounds: ``bounds_mode="reflect"`` (default) mirrors a coordinate that leaves the box back
  into it and flips that velocity component; ``"clamp"`` puts it on the bound and zeroes that
  velocity component (particles can then stall on a bound in the other coordinates too:
  reflect is the default for that reason). Non-finite costs count as +inf (never a best).
  One call of ``f`` per generation on the whole swarm; ``iterations`` generations after the
  initial one, so the budget is ``swarm * (iterations + 1)`` evaluations. Seeded by ``seed``
  (numpy PCG64).
  The paper calls this algorithm "gradient descent optimization" (GDO/GDOA); it is a
  particle swarm and uses no gradient. The CLI accepts ``--method gdo`` as an alias of
  ``pso``.
* :func:`gradient_descent`: a real gradient method. Works in coordinates normalized to the
  unit box; the gradient by central finite differences (one-sided at a bound) and the step
  x(t) = P(x - t g), P the projection on the box. Projected Armijo rule (Bertsekas):
  accept t if f(x(t)) <= f(x) + c g.(x(t) - x). The trial steps t0, t0 b, ..., t0 b^(m-1)
  are evaluated in ONE batch together and the largest accepted one is taken: the point
  sequential backtracking would pick, at the price of m evaluations. t0 is the
  Barzilai-Borwein step s.s / s.y when it is positive, else twice the last accepted step
  (the first one: ``initial_step``; after an iteration that accepted no step, the next
  trials continue below its smallest one), kept in [``min_step``, 1e6].
  Stops at ``max_iterations``, when the projected-gradient norm is below ``gtol``, or when no
  trial step down to ``min_step`` decreases the cost. Usable to polish a PSO result (``x0``).

Controller tuning (:class:`TuningProblem`)
-------------------------------------------
A problem names the controller, its fixed parameters, the free parameters (:class:`Param`:
name, bounds, ``log`` search scale, ``joint``), the cases (:class:`Case`: scenario
``certain``/``uncertain``, a step target, disturbance injection, seeds) and the cost
weights. Per-joint parameters: ``joint=None`` ties one value to all joints (Kp, Kv, K,
gamma, lambda, S_scale, E, dE, A: the first three are in acceleration units or per unit of
error, so one value is meaningful for both joints); ``joint=i`` frees element i only (theta is
in N m and the Pelican's torque limits differ 10:1, so theta is free per joint).

Cost of one candidate = the mean over the cases of the mean over the case's seeds of::

    sum_j ITAE_j / |q_target_j|                    (ITAE per unit step; joints with a zero
                                                    step use the raw ITAE)
    + effort_weight * sum_j rms_torque_j / tau_max_j
    + saturation_weight * saturated_samples / samples
    or, if the run diverged (non-finite or |state| > divergence_limit, which ends it early)
    or produced a non-finite metric: divergence_penalty * (2 - samples / expected_samples).

Evaluation: a generation is ONE :func:`fuzzyarm.sim.simulate_batch` call over all
particles x cases x seeds (the C++ thread pool). With ``executor=`` (any
:class:`concurrent.futures.Executor`, e.g. a Dask ``client.get_executor()``) the
particles are split into chunks of plain data (problem dict + parameter rows); each worker
rebuilds the arms and controllers and runs its chunk with one simulate_batch. Each
simulation depends only on its own job and each candidate's cost is reduced in a fixed
order (``math.fsum``), so the costs, and hence the optimization, are bit for bit the same
whatever the chunking or the executor.
"""

from __future__ import annotations

import dataclasses
import json
import math
import os
import time
from collections.abc import Iterable, Sequence
from concurrent.futures import Executor
from importlib import resources
from pathlib import Path
from typing import Any, Callable

import numpy as np

from .spec import ControllerSpec

__all__ = [
    "constriction",
    "paper_constriction",
    "OptimizeResult",
    "pso",
    "gradient_descent",
    "Param",
    "Case",
    "TuningProblem",
    "BatchCost",
    "default_free_params",
    "bounds_hit",
    "pelican_problem",
    "tune",
    "load_gains",
    "parse_gains",
    "save_gains",
    "GAINS_FILE",
    "evaluate_spec",
    "run_cost",
]

GAINS_FILE = "gains/fuzzy-pd-gravity-7_w0.json"  # see fuzzyarm.gains


# --------------------------------------------------------------------------- optimizers


def constriction(c1: float = 2.05, c2: float = 2.05) -> float:
    """Clerc and Kennedy's constriction coefficient (eq. 21 with the absolute value it omits).

    ``chi = 2 / |2 - phi - sqrt(phi^2 - 4 phi)|`` with ``phi = c1 + c2 > 4`` (eq. 22).

    Parameters
    ----------
    c1, c2 : float, optional
        Acceleration coefficients of the personal-best (``c1``) and global-best (``c2``) terms
        of the velocity update (eq. 19). Default: ``2.05`` each (chi = 0.72984).

    Returns
    -------
    float
        The constriction coefficient chi, in (0, 1).

    Raises
    ------
    ValueError
        If ``phi = c1 + c2`` is not finite or not > 4.
    """
    phi = float(c1) + float(c2)
    if not (math.isfinite(phi) and phi > 4):
        raise ValueError(f"constriction needs phi = c1 + c2 > 4, got c1 = {c1}, c2 = {c2} (phi = {phi})")
    return 2.0 / abs(2.0 - phi - math.sqrt(phi * phi - 4.0 * phi))


def paper_constriction(c1: float = 2.05, c2: float = 2.05) -> float:
    """Eq. 21 exactly as printed, W = 2 / (2 - phi - sqrt(phi^2 - 4 phi)): negative for phi > 4.

    Kept for the record; :func:`constriction` is the coefficient the swarm uses.

    Parameters
    ----------
    c1, c2 : float, optional
        Acceleration coefficients, ``phi = c1 + c2 > 4`` (eq. 22). Default: ``2.05`` each.

    Returns
    -------
    float
        The printed coefficient, in (-1, 0): ``-constriction(c1, c2)`` (-0.7298 by default).

    Raises
    ------
    ValueError
        If ``phi = c1 + c2`` is not finite or not > 4.
    """
    phi = float(c1) + float(c2)
    if not (math.isfinite(phi) and phi > 4):
        raise ValueError(f"eq. 21 needs phi = c1 + c2 > 4, got c1 = {c1}, c2 = {c2} (phi = {phi})")
    return 2.0 / (2.0 - phi - math.sqrt(phi * phi - 4.0 * phi))


@dataclasses.dataclass
class OptimizeResult:
    """Result of :func:`pso` / :func:`gradient_descent` (and :func:`tune`).

    Parameters
    ----------
    x : numpy.ndarray
        Best point, shape ``(d,)``, in search coordinates (log10 for the ``log`` parameters of a
        :class:`TuningProblem`).
    cost : float
        Its cost.
    history : list of float
        Best cost after each generation / iteration (``history[0]`` is the initial one).
    evaluations : int
        Cost evaluations (candidate points).
    simulations : int
        Simulations run: ``evaluations * simulations_per_candidate`` of the cost (=
        ``evaluations`` for a plain function).
    method : str
        ``"pso"``, ``"gradient"``, or ``"pso+gradient"`` for a :func:`tune` with ``polish``.
    wall_time : float, optional
        Wall-clock time of the run [s]. Default: ``0.0``.
    params : dict or None, optional
        The decoded full parameter dict when the cost is a :class:`BatchCost`, else ``None``.
        Default: ``None``.
    """

    x: np.ndarray
    cost: float
    history: list
    evaluations: int
    simulations: int
    method: str
    wall_time: float = 0.0
    params: dict | None = None

    def to_dict(self) -> dict:
        """The result as plain JSON-able data.

        Returns
        -------
        dict
            ``x`` and ``history`` (lists of float), ``cost``, ``evaluations``, ``simulations``,
            ``method``, ``wall_time_s`` (the field ``wall_time``, [s]) and ``params``.
        """
        return {
            "x": [float(v) for v in self.x],
            "cost": float(self.cost),
            "history": [float(h) for h in self.history],
            "evaluations": int(self.evaluations),
            "simulations": int(self.simulations),
            "method": self.method,
            "wall_time_s": float(self.wall_time),
            "params": self.params,
        }


def _check_bounds(bounds) -> tuple[np.ndarray, np.ndarray]:
    lo, hi = (np.asarray(b, dtype=float) for b in bounds)
    if lo.ndim != 1 or lo.shape != hi.shape or lo.size == 0:
        raise ValueError(
            f"bounds must be (lower, upper) of equal shape (d,), got shapes {lo.shape} and {hi.shape}"
        )
    for i, (a, b) in enumerate(zip(lo, hi)):
        if not (math.isfinite(a) and math.isfinite(b) and a < b):
            raise ValueError(f"bounds of dimension {i} must be finite with lower < upper, got [{a}, {b}]")
    return lo, hi


def _evaluate(f, X: np.ndarray) -> np.ndarray:
    c = np.asarray(f(X), dtype=float).reshape(-1)
    if c.shape[0] != X.shape[0]:
        raise ValueError(f"the cost returned {c.shape[0]} values for {X.shape[0]} points")
    return np.where(np.isfinite(c), c, np.inf)


def _reflect(x: np.ndarray, v: np.ndarray, lo: np.ndarray, hi: np.ndarray):
    """Mirror coordinates outside [lo, hi] back in (any distance), flipping the velocity of
    the coordinates reflected an odd number of times."""
    span = hi - lo
    u = (x - lo) / span
    k = np.floor(u)
    frac = u - k
    odd = np.mod(k, 2.0) != 0  # crossed a bound an odd number of times: now moving the other way
    u_new = np.where(odd, 1.0 - frac, frac)
    v = np.where(odd, -v, v)
    return lo + np.clip(u_new, 0.0, 1.0) * span, v


def pso(
    f: Callable[[np.ndarray], Any],
    bounds,
    swarm: int = 20,
    iterations: int = 50,
    seed: int = 0,
    c1: float = 2.05,
    c2: float = 2.05,
    velocity_fraction: float = 0.5,
    bounds_mode: str = "reflect",
    init: np.ndarray | None = None,
    callback: Callable[[int, float, int], None] | None = None,
) -> OptimizeResult:
    """Constricted global-best particle swarm (module doc), minimizing the batched ``f``.

    Eqs. 19-23 with the absolute value of eq. 21 (:func:`constriction`); the update, the
    bounds handling and the budget are described in the module documentation.

    Parameters
    ----------
    f : callable
        The batched cost: ``f(X)``, ``X`` a ``numpy.ndarray`` of shape ``(n, d)``, returns ``n``
        costs (array_like); non-finite costs count as +inf. Called once per generation on the
        whole swarm.
    bounds : tuple of array_like
        ``(lower, upper)``, each of shape ``(d,)``, finite, with ``lower < upper``.
    swarm : int, optional
        Number of particles, >= 1. Default: ``20``.
    iterations : int, optional
        Generations after the initial one, >= 0: ``swarm * (iterations + 1)`` evaluations.
        Default: ``50``.
    seed : int, optional
        Seed of the random generator (``numpy.random.default_rng``, PCG64). Default: ``0``.
    c1, c2 : float, optional
        Acceleration coefficients of the personal-best and global-best terms, ``c1 + c2 > 4``.
        Default: ``2.05`` each.
    velocity_fraction : float, optional
        Velocities are clamped to ``+-velocity_fraction * (upper - lower)`` per dimension;
        finite and > 0. Default: ``0.5``.
    bounds_mode : str, optional
        ``"reflect"`` (mirror back into the box, flip the velocity component) or ``"clamp"``
        (put on the bound, zero the velocity component). Default: ``"reflect"``.
    init : array_like or None, optional
        Positions of the first ``k <= swarm`` particles, shape ``(k, d)`` (or ``(d,)`` for one),
        inside the bounds (e.g. the current gains); the rest are uniform in the box.
        Default: ``None`` (all uniform).
    callback : callable or None, optional
        ``callback(generation, best_cost, evaluations)``, called after each generation (0: the
        initial one). Default: ``None``.

    Returns
    -------
    fuzzyarm.tuning.OptimizeResult
        The global best (``x``, ``cost``), the best cost after each generation (``history``,
        ``iterations + 1`` values), ``method="pso"``; ``params`` when ``f`` is a
        :class:`BatchCost`.

    Raises
    ------
    ValueError
        If the bounds, ``swarm``, ``iterations``, ``velocity_fraction``, ``bounds_mode``,
        ``c1 + c2`` or ``init`` are invalid, or ``f`` returns a number of costs other than ``n``.
    """
    lo, hi = _check_bounds(bounds)
    d = lo.size
    if int(swarm) < 1 or int(swarm) != swarm:
        raise ValueError(f"swarm must be a positive integer, got {swarm}")
    if int(iterations) < 0 or int(iterations) != iterations:
        raise ValueError(f"iterations must be an integer >= 0, got {iterations}")
    if not (math.isfinite(velocity_fraction) and velocity_fraction > 0):
        raise ValueError(f"velocity_fraction must be finite and > 0, got {velocity_fraction}")
    if bounds_mode not in ("reflect", "clamp"):
        raise ValueError(f"bounds_mode is {bounds_mode!r}; choose 'reflect' or 'clamp'")
    chi = constriction(c1, c2)
    swarm, iterations = int(swarm), int(iterations)
    t_start = time.perf_counter()
    rng = np.random.default_rng(seed)
    span = hi - lo
    vmax = velocity_fraction * span
    x = lo + rng.random((swarm, d)) * span
    v = (2.0 * rng.random((swarm, d)) - 1.0) * vmax
    if init is not None:
        x0 = np.atleast_2d(np.asarray(init, dtype=float))
        if x0.shape[1] != d or x0.shape[0] > swarm:
            raise ValueError(f"init has shape {x0.shape}; expected (k <= {swarm}, {d})")
        if np.any(x0 < lo) or np.any(x0 > hi) or not np.all(np.isfinite(x0)):
            raise ValueError(f"init positions must lie inside the bounds, got {x0.tolist()}")
        x[: x0.shape[0]] = x0
    cost = _evaluate(f, x)
    evaluations = swarm
    p, p_cost = x.copy(), cost.copy()
    g_idx = int(np.argmin(p_cost))
    history = [float(p_cost[g_idx])]
    if callback is not None:
        callback(0, history[-1], evaluations)
    for it in range(1, iterations + 1):
        g = p[g_idx]
        r1 = rng.random((swarm, d))
        r2 = rng.random((swarm, d))
        v = chi * (v + c1 * r1 * (p - x) + c2 * r2 * (g - x))  # eq. 19 with |chi| (eq. 21)
        v = np.clip(v, -vmax, vmax)
        x = x + v  # eq. 20
        if bounds_mode == "reflect":
            x, v = _reflect(x, v, lo, hi)
        else:
            out = (x < lo) | (x > hi)
            x = np.clip(x, lo, hi)
            v = np.where(out, 0.0, v)
        cost = _evaluate(f, x)
        evaluations += swarm
        better = cost < p_cost  # eq. 23: keep the memory unless strictly better
        p[better] = x[better]
        p_cost[better] = cost[better]
        g_idx = int(np.argmin(p_cost))
        history.append(float(p_cost[g_idx]))
        if callback is not None:
            callback(it, history[-1], evaluations)
    return _result(f, p[g_idx].copy(), float(p_cost[g_idx]), history, evaluations, "pso", t_start)


def _result(f, x, cost, history, evaluations, method, t_start) -> OptimizeResult:
    per = int(getattr(f, "simulations_per_candidate", 1))
    params = f.decode(x) if isinstance(f, BatchCost) else None
    return OptimizeResult(
        x=np.asarray(x, dtype=float),
        cost=cost,
        history=history,
        evaluations=evaluations,
        simulations=evaluations * per,
        method=method,
        wall_time=time.perf_counter() - t_start,
        params=params,
    )


def gradient_descent(
    f: Callable[[np.ndarray], Any],
    bounds,
    x0=None,
    max_iterations: int = 100,
    fd_step: float = 1e-6,
    initial_step: float = 0.1,
    backtrack: float = 0.5,
    trial_steps: int = 8,
    armijo: float = 1e-4,
    gtol: float = 1e-10,
    min_step: float = 1e-12,
    max_evaluations: int | None = None,
    callback: Callable[[int, float, int], None] | None = None,
) -> OptimizeResult:
    """Projected gradient descent with central differences and batched Armijo backtracking.

    The method is described in the module documentation. Coordinates are normalized to the
    unit box, so ``fd_step``, ``initial_step``, ``min_step`` and ``gtol`` are in fractions of
    each dimension's range. One iteration costs ``2 d + trial_steps`` evaluations (the start
    point one more).

    Parameters
    ----------
    f : callable
        The batched cost: ``f(X)``, ``X`` a ``numpy.ndarray`` of shape ``(n, d)``, returns ``n``
        costs (array_like); non-finite costs count as +inf.
    bounds : tuple of array_like
        ``(lower, upper)``, each of shape ``(d,)``, finite, with ``lower < upper``.
    x0 : array_like or None, optional
        Start point, shape ``(d,)``, in the coordinates of ``bounds`` (clipped to the box); its
        cost must be finite. Default: ``None`` (the box centre).
    max_iterations : int, optional
        Maximum number of iterations. Default: ``100``.
    fd_step : float, optional
        Finite-difference step, > 0 (one-sided where a bound is nearer). Default: ``1e-6``.
    initial_step : float, optional
        First trial step t0, > 0. Default: ``0.1``.
    backtrack : float, optional
        Ratio b of successive trial steps, in (0, 1). Default: ``0.5``.
    trial_steps : int, optional
        Number m of trial steps evaluated per iteration, >= 1. Default: ``8``.
    armijo : float, optional
        Sufficient-decrease constant c of the Armijo rule, in (0, 1). Default: ``1e-4``.
    gtol : float, optional
        Stop when the projected-gradient norm is below it. Default: ``1e-10``.
    min_step : float, optional
        Stop when the trial steps would go below it without an accepted one; also the smallest
        t0. Default: ``1e-12``.
    max_evaluations : int or None, optional
        Budget cap: the run stops before an iteration that would exceed it. Default: ``None``
        (no cap).
    callback : callable or None, optional
        ``callback(iteration, cost, evaluations)``, called at the start point (iteration 0)
        and after each iteration that does not stop the run. Default: ``None``.

    Returns
    -------
    fuzzyarm.tuning.OptimizeResult
        The last (and best) point and its cost, the cost after each iteration (``history``),
        ``method="gradient"``; ``params`` when ``f`` is a :class:`BatchCost`.

    Raises
    ------
    ValueError
        If the bounds, a step, ``backtrack``, ``armijo``, ``trial_steps`` or ``x0`` are invalid,
        the cost at the start point is not finite, or ``f`` returns a number of costs other
        than ``n``.
    """
    lo, hi = _check_bounds(bounds)
    d = lo.size
    for name, val in (("fd_step", fd_step), ("initial_step", initial_step), ("min_step", min_step)):
        if not (math.isfinite(val) and val > 0):
            raise ValueError(f"{name} must be finite and > 0, got {val}")
    if not (0 < backtrack < 1):
        raise ValueError(f"backtrack must be in (0, 1), got {backtrack}")
    if not (0 < armijo < 1):
        raise ValueError(f"armijo must be in (0, 1), got {armijo}")
    if int(trial_steps) < 1:
        raise ValueError(f"trial_steps must be >= 1, got {trial_steps}")
    t_start = time.perf_counter()
    span = hi - lo

    def fu(U):
        return _evaluate(f, lo + np.asarray(U) * span)

    u = np.full(d, 0.5) if x0 is None else (np.asarray(x0, dtype=float) - lo) / span
    if u.shape != (d,) or not np.all(np.isfinite(u)):
        raise ValueError(f"x0 must be {d} finite values, got {x0}")
    u = np.clip(u, 0.0, 1.0)
    fx = float(fu(u[None, :])[0])
    evaluations = 1
    if not math.isfinite(fx):
        raise ValueError(f"the cost at the start point {(lo + u * span).tolist()} is not finite")
    history = [fx]
    if callback is not None:
        callback(0, fx, evaluations)
    h = float(fd_step)
    step = float(initial_step)
    u_prev = g_prev = None
    per_iter = 2 * d + int(trial_steps)
    for it in range(1, int(max_iterations) + 1):
        if max_evaluations is not None and evaluations + per_iter > max_evaluations:
            break
        # central differences, one-sided where a bound is within h
        plus = np.minimum(u + h, 1.0)
        minus = np.maximum(u - h, 0.0)
        P = np.repeat(u[None, :], 2 * d, axis=0)
        idx = np.arange(d)
        P[idx, idx] = plus
        P[d + idx, idx] = minus
        fp = fu(P)
        evaluations += 2 * d
        denom = plus - minus
        g = (fp[:d] - fp[d:]) / denom
        if not np.all(np.isfinite(g)):
            # a side diverged: fall back to the finite one-sided difference
            fwd = (fp[:d] - fx) / np.where(plus > u, plus - u, np.inf)
            bwd = (fx - fp[d:]) / np.where(minus < u, u - minus, np.inf)
            g = np.where(
                np.isfinite(fp[:d]) & np.isfinite(fp[d:]), g, np.where(np.isfinite(fp[:d]), fwd, bwd)
            )
            g = np.where(np.isfinite(g), g, 0.0)
        pg = u - np.clip(u - g, 0.0, 1.0)  # projected gradient (unit step)
        if float(np.linalg.norm(pg)) < gtol:
            history.append(fx)
            break
        if u_prev is not None:
            s, y = u - u_prev, g - g_prev
            sy = float(s @ y)
            if sy > 0:
                step = float(s @ s) / sy
        step = min(max(step, min_step), 1e6)
        ts = step * backtrack ** np.arange(int(trial_steps))
        U = np.clip(u[None, :] - ts[:, None] * g[None, :], 0.0, 1.0)
        fU = fu(U)
        evaluations += U.shape[0]
        ok = fU <= fx + armijo * ((U - u[None, :]) @ g)
        ok &= np.any(U != u[None, :], axis=1)
        if np.any(ok):
            k = int(np.argmax(ok))  # largest accepted step
            u_prev, g_prev = u, g
            u, fx = U[k], float(fU[k])
            step = 2.0 * ts[k]
        else:
            step = ts[-1] * backtrack
            u_prev = g_prev = None
            if step < min_step:
                history.append(fx)
                break
        history.append(fx)
        if callback is not None:
            callback(it, fx, evaluations)
    return _result(f, lo + u * span, fx, history, evaluations, "gradient", t_start)


# --------------------------------------------------------------------------- tuning problem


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
        from . import sim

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
        from . import sim

        aliases = {"disturbed": "certain+torque"}
        plant, _, inj = aliases.get(name, name).partition("+")
        if plant not in sim.SCENARIOS or inj not in ("", *sim.INJECTIONS):
            raise ValueError(
                f"unknown scenario {name!r}; choose certain, uncertain, disturbed (= certain+torque) "
                "or <certain|uncertain>+<torque|reference>"
            )
        return Case(plant, tuple(q_target), inj or "none", fraction, tuple(seeds))


def default_free_params(controller: str, rule_base: str = "7", fixed: dict | None = None) -> list:
    """The default free set and bounds of each controller, wide enough not to bind.

    Every gain is searched on a log scale over four to five decades around its textbook
    value, the same spans for every controller (so no controller is held back by its box):
    Kp in [1, 1e5] and Kv in [0.1, 1e4] for gains in acceleration units (computed torque and
    the proposed controller, which act through M^), per joint in N m units otherwise (Kp in
    [1, 1e4] and Kv in [0.1, 1e3] for joint 1, joint 2 a tenth of joint 1, as the Pelican's
    torque limits); PID's Ki in [1e-2, 1e4] (joint 2 a tenth); the filter pole A of eq. 24 in
    [200, 2e5]. The proposed controller also frees K in [0, 100] and gamma in [0, 5] (eq. 30;
    0 turns the term off), theta per joint up to the joint's torque limit, [0, 150] and
    [0, 15] N m (F is in [-1, 1], so a larger theta only saturates), and the fuzzy input
    scales on a log scale: lambda in [0.1, 1000] and S_scale in [0.01, 100] (7 rules), E in
    [0.005, 5] and dE in [0.05, 500] (49 rules). Parameters named in ``fixed`` are not free;
    with theta fixed to zero the fuzzy input scales have no effect and are not free either.
    :func:`bounds_hit` says which bound an optimum reached.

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

    Returns
    -------
    list of fuzzyarm.tuning.Param
        The free parameters, with their bounds and search scales.

    Raises
    ------
    ValueError
        If ``controller`` has no default free set.
    """
    fixed = dict(fixed or {})
    if controller == "fuzzy-pd-gravity":
        scales = (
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
            Param("theta", 0.0, 150.0, joint=0),
            Param("theta", 0.0, 15.0, joint=1),
            *([] if no_fuzzy else scales),
            Param("A", 200.0, 2e5, log=True),
        ]
    elif controller == "computed-torque":
        out = [Param("Kp", 1.0, 1e5, log=True), Param("Kv", 0.1, 1e4, log=True)]
    elif controller in ("pd-gravity", "modified-pd-gravity", "pid"):
        out = []
        for j, scale in enumerate((1.0, 0.1)):
            out += [
                Param("Kp", 1.0 * scale, 1e4 * scale, log=True, joint=j),
                Param("Kv", 0.1 * scale, 1e3 * scale, log=True, joint=j),
            ]
        if controller == "pid":
            out += [Param("Ki", 1e-2, 1e4, log=True, joint=0), Param("Ki", 1e-3, 1e3, log=True, joint=1)]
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
        from . import control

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
        x = np.asarray(x, dtype=float)
        if x.shape != (len(self.free),):
            raise ValueError(f"x has shape {x.shape}; expected ({len(self.free)},) for {self.labels}")
        params = self.base_params()
        for p, xi in zip(self.free, x):
            val = p.from_search(float(xi))
            if p.joint is None:
                params[p.name] = [val] * len(params[p.name]) if isinstance(params[p.name], list) else val
            else:
                params[p.name] = list(params[p.name])
                params[p.name][p.joint] = val
        return params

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
        lo, hi = self.bounds
        x = []
        for p in self.free:
            v = params[p.name]
            v = v[0 if p.joint is None else p.joint] if isinstance(v, list) else v
            x.append(p.to_search(v) if not (p.log and v <= 0) else p.search_bounds[0])
        return np.clip(np.array(x, dtype=float), lo, hi)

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
        from . import sim

        _ARMS[plant] = sim.scenario(plant)
    return _ARMS[plant]


def _defaults(controller: str, arm, fixed: dict, validate: bool = False) -> dict:
    """The full parameter dict: the controller's Params defaults for ``arm`` with ``fixed`` over
    them (names and types checked; values too with ``validate``, once per problem)."""
    from . import control

    return control.default_params(controller, arm, validate=validate, **fixed)


def _jobs_for(problem: TuningProblem, params: dict) -> list:
    from . import sim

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
    from . import sim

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


def pelican_problem(
    targets: Sequence[Sequence[float]] = ((math.pi / 10, math.pi / 30), (math.pi / 2, math.pi / 4)),
    scenarios: Sequence[str] = ("certain", "uncertain", "disturbed"),
    seeds: Sequence[int] = (1, 2),
    controller: str = "fuzzy-pd-gravity",
    fixed: dict | None = None,
    free: list | None = None,
    **options,
) -> TuningProblem:
    """The shipped tuning problem: steps to each target on each scenario (``disturbed`` =
    certain plant with the paper's 40 % torque disturbance), ``seeds`` for the noisy ones.

    Parameters
    ----------
    targets : collections.abc.Sequence of collections.abc.Sequence of float, optional
        Step targets from home [rad]. Default: ``((pi/10, pi/30), (pi/2, pi/4))``.
    scenarios : collections.abc.Sequence of str, optional
        Scenario names (:meth:`Case.parse`). Default: ``("certain", "uncertain", "disturbed")``.
    seeds : collections.abc.Sequence of int, optional
        Noise seeds of every case (only the first runs on a case without noise).
        Default: ``(1, 2)``.
    controller : str, optional
        The controller's name. Default: ``"fuzzy-pd-gravity"``.
    fixed : dict or None, optional
        Fixed controller parameters (its ``rule_base`` also picks the default free set).
        Default: ``None``.
    free : list of fuzzyarm.tuning.Param or None, optional
        The free parameters. Default: ``None`` (:func:`default_free_params`).
    **options
        Further :class:`TuningProblem` fields (``duration``, ``Ts``, ``effort_weight``...).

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
        free = default_free_params(controller, fixed.get("rule_base", "7"), fixed)
    cases = [Case.parse(s, t, seeds) for t in targets for s in scenarios]
    return TuningProblem(controller, free, cases, fixed, **options)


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
        ``path``. The file holds ``controller``, ``params``, then ``tuned`` (the free values, by
        label), ``bounds_hit``, ``cost``, ``budget``, ``history``, ``problem``, ``command`` and
        ``fuzzyarm_version``.

    Raises
    ------
    ValueError
        If ``result.params`` is ``None``.
    """
    from . import __version__

    extra = {
        "tuned": {lab: float(p.from_search(x)) for lab, p, x in zip(problem.labels, problem.free, result.x)},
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
    doc = ControllerSpec(problem.controller, result.params, extra=extra).to_dict()
    path = Path(path)
    path.write_text(json.dumps(doc, indent=2) + "\n")
    return path


def load_gains(path=None) -> dict:
    """The tuned gains as a spec dict (``controller``, ``params``, plus ``cost``, ``budget``,
    ``command``, ...); ``path=None`` loads the proposed controller's gains shipped in the
    package (:mod:`fuzzyarm.gains` has every controller's).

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
        object.

    Raises
    ------
    ValueError
        If ``text`` is not JSON, or not such an object.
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
    return doc
