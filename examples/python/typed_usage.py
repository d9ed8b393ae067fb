"""A typed use of the Python API: build a controller, step it once, run a closed loop.

``mypy examples/python`` checks it against the package's annotations and the stubs of the
compiled module (tests/test_typing.py runs that).
"""

from __future__ import annotations

import numpy as np
from fuzzyarm import control, metrics, models, sim


def main() -> None:
    arm: models.Arm = models.pelican()
    ctrl: control.FuzzyPDGravity = control.FuzzyPDGravity(arm, Kp=100.0, rule_base="7")
    assert isinstance(ctrl, control.Controller)
    q_d = [np.pi / 10, np.pi / 30]
    tau: np.ndarray = ctrl.update(q=[0.0, 0.0], qd=[0.0, 0.0], q_d=q_d)
    fault: bool = ctrl.status["fault"]
    print("first torque", tau, "fault", fault)
    res = sim.simulate(arm, ctrl, sim.step(q_d), 0.5, seed=1)
    print(metrics.step_metrics(res.t, res.q, res.q_ref, res.torque)["overall"])


if __name__ == "__main__":
    main()
