"""02. Tune a controller, and a baseline alike.

A comparison is fair only when every controller gets the same tuning: the same cost (ITAE over
the same cases), the same tuner and the same budget. Here PD + gravity and the fuzzy controller
are tuned by particle swarm on one step to the certain and the uncertain plant, then compared on
a step neither saw. `fuzzyarm tune` and `fuzzyarm tune-all` do this at scale.

    python examples/02_tune_a_controller.py

Next: 03_load_and_plot_a_fis.py.
"""

from __future__ import annotations

import numpy as np
from fuzzyarm import control, metrics, sim, tuning

step = (np.pi / 10, np.pi / 30)
budget = {"swarm": 8, "iterations": 5, "seed": 0}  # small, for a quick example
tuned = {}
for name in ("pd-gravity", "fuzzy-pd-gravity"):
    limits = sim.scenario("certain")[0].torque_limits  # the bounds scale with the arm's limits
    problem = tuning.TuningProblem(
        name,
        free=tuning.default_free_params(name, torque_limits=limits),
        cases=[tuning.Case("certain", step, seeds=(1,)), tuning.Case("uncertain", step, seeds=(1,))],
        duration=1.5,
    )
    result = tuning.tune(problem, **budget)
    print(f"{name}: cost {tuning.evaluate_spec(problem, {}):.4g} (defaults) -> {result.cost:.4g} (tuned)")
    tuned[name] = result.params

# A step the tuner did not see, on the uncertain plant (the model the controller holds is wrong).
model, plant = sim.scenario("uncertain")
held_out = (np.pi / 4, np.pi / 8)
for name, params in tuned.items():
    ctrl = (
        control.PDGravity(model, **params)
        if name == "pd-gravity"
        else control.FuzzyPDGravity(model, **params)
    )
    r = sim.simulate(plant, ctrl, sim.step(held_out), 1.5)
    itae = metrics.step_metrics(r.t, r.q, r.q_ref, r.torque)["overall"]["itae"]
    print(f"{name} on the held-out step: ITAE {itae:.4g}")
