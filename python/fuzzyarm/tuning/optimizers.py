"""Box-bounded minimizers of a batched cost: the particle swarm (eqs. 19-23, corrected) and
projected gradient descent (the package documentation of :mod:`fuzzyarm.tuning` has both)."""

from __future__ import annotations

import dataclasses
import math
import time
from typing import Any, Callable

import numpy as np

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
    params = f.decode(x) if callable(getattr(f, "decode", None)) else None  # a problem's BatchCost decodes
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
