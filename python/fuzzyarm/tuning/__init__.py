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

from .gain_files import GAINS_FILE, GAINS_FORMAT, load_gains, parse_gains, save_gains, tuned_values
from .optimizers import OptimizeResult, constriction, gradient_descent, paper_constriction, pso
from .problem import (
    BatchCost,
    Case,
    Param,
    TuningProblem,
    apply_free,
    bounds_hit,
    default_free_params,
    encode_params,
    evaluate_spec,
    run_cost,
    tune,
)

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
    "apply_free",
    "encode_params",
    "tune",
    "load_gains",
    "parse_gains",
    "save_gains",
    "GAINS_FILE",
    "GAINS_FORMAT",
    "tuned_values",
    "evaluate_spec",
    "run_cost",
]


def pelican_problem(
    targets=((0.3141592653589793, 0.10471975511965977), (1.5707963267948966, 0.7853981633974483)),
    scenarios=("certain", "uncertain", "disturbed"),
    seeds=(1, 2),
    controller: str = "fuzzy-pd-gravity",
    fixed: dict | None = None,
    free: list | None = None,
    **options,
) -> TuningProblem:
    """Deprecated (removed in 0.3): :func:`fuzzyarm.experiments.steps.tuning_problem`.

    The step experiment's tuning problem on the Pelican, kept here for one release. It builds
    the same :class:`TuningProblem` (the free set: :func:`default_free_params` with the
    Pelican's torque limits).
    """
    from .. import sim
    from .._deprecated import warn_moved

    warn_moved("fuzzyarm.tuning.pelican_problem", "fuzzyarm.experiments.steps.tuning_problem", stacklevel=3)
    fixed = dict(fixed or {})
    if free is None:
        limits = sim.scenario("certain")[0].torque_limits
        free = default_free_params(controller, fixed.get("rule_base", "7"), fixed, torque_limits=limits)
    cases = [Case.parse(s, t, seeds) for t in targets for s in scenarios]
    return TuningProblem(controller, free, cases, fixed, **options)
