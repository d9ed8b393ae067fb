"""04. Your robot from its URDF, checked against Pinocchio.

`models.read_urdf` builds the serial chain between two links of a URDF file (fixed joints and
branches off the chain merged, the tip as the tool frame) with its joint names and limits.
Before trusting a controller on it, compare its dynamics with an independent library: here the
mass matrix, gravity and inverse dynamics (friction aside) at random states against Pinocchio reading the same
file (`pip install pin`). Without a path, the UR5 shipped with fuzzyarm.

    python examples/04_your_urdf_against_pinocchio.py [robot.urdf [base tip]]

Next: 05_firmware_header.py.
"""

from __future__ import annotations

import sys

import numpy as np
from fuzzyarm import models

path = sys.argv[1] if len(sys.argv) > 1 else str(models.ROBOT_URDFS["ur5"])
base, tip = (sys.argv[2], sys.argv[3]) if len(sys.argv) > 3 else (None, None)
chain = models.read_urdf(path, base=base, tip=tip)
arm = chain.arm
print(f"{path}: {arm.dof} joints {', '.join(chain.joint_names)}, base {chain.base}, tip {chain.tip}")

try:
    import pinocchio as pin
except ImportError:
    sys.exit("Pinocchio is not installed (pip install pin): nothing to compare with")

model = pin.buildModelFromUrdf(path)
if tuple(model.names[1:]) != chain.joint_names:  # a branch off the chain: lock its joints at 0
    locked = [model.getJointId(n) for n in model.names[1:] if n not in chain.joint_names]
    model = pin.buildReducedModel(model, locked, pin.neutral(model))
if any(j.nq != 1 for j in model.joints[1:]):
    sys.exit(
        "continuous joints: Pinocchio's configuration is (cos q, sin q); see tests/test_model_from_urdf.py"
    )
data = model.createData()

rng = np.random.default_rng(0)
worst = {"M": 0.0, "G": 0.0, "tau": 0.0}
for _ in range(20):
    q, qd, qdd = rng.uniform(-np.pi, np.pi, (3, arm.dof))
    pin_m = pin.crba(model, data, q)
    pin_m = np.triu(pin_m) + np.triu(pin_m, 1).T  # crba fills the upper triangle
    pairs = {
        "M": (arm.mass_matrix(q), pin_m),
        "G": (arm.gravity(q), pin.computeGeneralizedGravity(model, data, q)),
        # the URDF's joint damping is friction to fuzzyarm and nothing to Pinocchio's rnea
        "tau": (arm.inverse_dynamics(q, qd, qdd) - arm.friction(qd), pin.rnea(model, data, q, qd, qdd)),
    }
    for key, (ours, theirs) in pairs.items():
        worst[key] = max(worst[key], np.abs(ours - theirs).max() / max(np.abs(theirs).max(), 1.0))
print("largest relative difference over 20 random states:", {k: f"{v:.1e}" for k, v in worst.items()})
if max(worst.values()) > 1e-9:
    sys.exit("the two models disagree: check the file's inertias and joint axes")
