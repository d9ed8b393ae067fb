"""Our constricted PSO (fuzzyarm.tuning.pso) against pyswarms' GlobalBestPSO on the same
controller-tuning cost with the same evaluation budget.

Fairness: pyswarms evaluates its objective once per iteration on the whole swarm (an
(n_particles, dims) array); it gets the very same batched cost (:class:`fuzzyarm.tuning.BatchCost`:
one C++ ``simulate_batch`` per generation), the same bounds, the same swarm and the same number
of swarm evaluations, and Clerc's constriction in its inertia form (w = chi, c1 = c2 = 2.05 chi),
which is the same update as ours. Differences left: bounds handling (ours: reflect + velocity
clamp; pyswarms: its defaults, periodic positions, no velocity clamp) and the random streams.
Wall times are the median of ``repeats`` runs; a second, simulation-free measurement (Rastrigin)
shows the optimizers' own overhead.

    python bench/compare_tuning.py [--swarm 10] [--generations 8] [--seeds 5] [--repeats 1]

``run(...)`` returns the figures as a dict (imported by bench/compare.py).
"""

from __future__ import annotations

import argparse
import logging
import statistics
import time

import numpy as np
from fuzzyarm import tuning
from fuzzyarm.experiments import steps


def _pyswarms_best(f, lo, hi, swarm, generations, seed):
    import pyswarms as ps

    chi = tuning.constriction()
    np.random.seed(seed)  # pyswarms draws from numpy's global generator
    opt = ps.single.GlobalBestPSO(
        n_particles=swarm,
        dimensions=len(lo),
        options={"c1": 2.05 * chi, "c2": 2.05 * chi, "w": chi},
        bounds=(lo, hi),
    )
    cost, _ = opt.optimize(f, iters=generations, verbose=False)
    return float(cost)


# The box of this comparison, fixed so that its figures compare optimizers, not boxes: the
# proposed controller's free set with the narrower bounds of fuzzyarm 0.1 (the tuner's defaults
# are now wider, see tuning.default_free_params).
OPTIMIZER_BENCH_FREE = [
    tuning.Param("Kp", 10.0, 400.0, log=True),
    tuning.Param("Kv", 2.0, 60.0, log=True),
    tuning.Param("K", 0.0, 20.0),
    tuning.Param("gamma", 0.0, 1.0),
    tuning.Param("theta", 0.0, 30.0, joint=0),
    tuning.Param("theta", 0.0, 3.0, joint=1),
    tuning.Param("lambda", 1.0, 40.0, log=True),
    tuning.Param("S_scale", 0.5, 20.0, log=True),
    tuning.Param("A", 2000.0, 40000.0, log=True),
]


def _timed(fn):
    t = time.perf_counter()
    out = fn()
    return out, time.perf_counter() - t


def run(
    swarm: int = 10,
    generations: int = 8,
    seeds: int = 5,
    repeats: int = 1,
    duration: float = 1.5,
    overhead_generations: int = 300,
    verbose: bool = True,
) -> dict:
    """Median best cost over ``seeds`` seeds and median wall time (per optimization, over
    seeds x repeats) for both optimizers, on the Pelican tuning cost (both steps, certain +
    uncertain + disturbed with one seed) and on 10-D Rastrigin (optimizer overhead only)."""
    logging.getLogger("pyswarms").setLevel(logging.WARNING)
    problem = steps.tuning_problem(seeds=(1,), duration=duration, free=OPTIMIZER_BENCH_FREE)
    lo, hi = problem.bounds
    ours_cost, ps_cost, ours_t, ps_t = [], [], [], []
    for seed in range(seeds):
        for rep in range(repeats):
            f = problem.cost_function()
            r, dt = _timed(
                lambda: tuning.pso(f, (lo, hi), swarm=swarm, iterations=generations - 1, seed=seed)
            )
            ours_t.append(dt)
            g = problem.cost_function()
            c, dt2 = _timed(lambda: _pyswarms_best(g, lo, hi, swarm, generations, seed))
            ps_t.append(dt2)
            assert f.evaluations == g.evaluations == swarm * generations
            if rep == 0:
                ours_cost.append(r.cost)
                ps_cost.append(c)

    def rastrigin(X):
        return 10.0 * X.shape[1] + np.sum(X**2 - 10.0 * np.cos(2.0 * np.pi * X), axis=1)

    rlo, rhi = np.full(10, -5.12), np.full(10, 5.12)
    o_t, p_t, o_c, p_c = [], [], [], []
    for seed in range(seeds):
        r, dt = _timed(
            lambda: tuning.pso(
                rastrigin, (rlo, rhi), swarm=40, iterations=overhead_generations - 1, seed=seed
            )
        )
        o_t.append(dt)
        o_c.append(r.cost)
        c, dt = _timed(lambda: _pyswarms_best(rastrigin, rlo, rhi, 40, overhead_generations, seed))
        p_t.append(dt)
        p_c.append(c)
    sims = swarm * generations * problem.simulations_per_candidate
    out = {
        "budget": {
            "swarm": swarm,
            "generations": generations,
            "simulations_per_run": sims,
            "seeds": seeds,
            "repeats": repeats,
            "duration_s": duration,
        },
        "ours_median_best_cost": statistics.median(ours_cost),
        "pyswarms_median_best_cost": statistics.median(ps_cost),
        "ours_best_costs": ours_cost,
        "pyswarms_best_costs": ps_cost,
        "ours_median_wall_s": statistics.median(ours_t),
        "pyswarms_median_wall_s": statistics.median(ps_t),
        "rastrigin10_ours_median_cost": statistics.median(o_c),
        "rastrigin10_pyswarms_median_cost": statistics.median(p_c),
        "rastrigin10_ours_median_wall_s": statistics.median(o_t),
        "rastrigin10_pyswarms_median_wall_s": statistics.median(p_t),
    }
    if verbose:
        print(
            f"Pelican fuzzy-pd-gravity tuning cost, {swarm} particles x {generations} generations "
            f"({sims} simulations per run), {seeds} seeds"
        )
        print(
            f"  median best cost   ours {out['ours_median_best_cost']:.6g}   "
            f"pyswarms {out['pyswarms_median_best_cost']:.6g}"
        )
        print(
            f"  median wall time   ours {out['ours_median_wall_s']:.3f} s   "
            f"pyswarms {out['pyswarms_median_wall_s']:.3f} s"
        )
        print(f"10-D Rastrigin, 40 particles x {overhead_generations} generations (optimizer overhead)")
        print(
            f"  median best cost   ours {out['rastrigin10_ours_median_cost']:.6g}   "
            f"pyswarms {out['rastrigin10_pyswarms_median_cost']:.6g}"
        )
        print(
            f"  median wall time   ours {out['rastrigin10_ours_median_wall_s'] * 1e3:.1f} ms   "
            f"pyswarms {out['rastrigin10_pyswarms_median_wall_s'] * 1e3:.1f} ms"
        )
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--swarm", type=int, default=10)
    ap.add_argument("--generations", type=int, default=8)
    ap.add_argument("--seeds", type=int, default=5)
    ap.add_argument("--repeats", type=int, default=1)
    ap.add_argument("--duration", type=float, default=1.5)
    args = ap.parse_args(argv)
    run(args.swarm, args.generations, args.seeds, args.repeats, args.duration)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
