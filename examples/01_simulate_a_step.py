"""01. Simulate a step.

The paper's controller (a Mamdani fuzzy term beside a modified PD and gravity compensation) on
the Pelican two-link arm: a step from rest to (pi/10, pi/30) rad, 3 s, with the paper's 40 %
band-limited white noise added to the torque. The loop runs in C++; Python sets it up and reads
the result.

    python examples/01_simulate_a_step.py

Next: 02_tune_a_controller.py. The same run from C++: 01_simulate_a_step.cpp.
"""

from __future__ import annotations

import numpy as np
from fuzzyarm import control, metrics, models, sim

arm = models.pelican()
controller = control.FuzzyPDGravity(arm)  # the documented defaults; 02 tunes them
q_d = [np.pi / 10, np.pi / 30]
noise = sim.paper_disturbance(arm, q_d, "torque")  # 40 % of each joint's step torque
result = sim.simulate(
    arm, controller, sim.step(q_d), 3.0, injection="torque", disturbance_sigma=noise, seed=1
)

overall = metrics.step_metrics(result.t, result.q, result.q_ref, result.torque)["overall"]
print(f"{result.t.size} samples at Ts = {controller.params['Ts']} s")
print(
    f"ITAE {overall['itae']:.4g}, rise {overall['rise_time']:.3g} s, overshoot {overall['overshoot_pct']:.3g} %"
)
print(f"final error {np.abs(result.final_error).max():.2e} rad, peak torque {overall['peak_torque']:.3g} N m")
