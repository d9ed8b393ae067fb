"""URDF out (issue 13 point 3, the export half): models.to_urdf, read back by Pinocchio's own URDF
parser, gives the same M, N, G, inverse dynamics, tool pose and Jacobian at 200 random states,
and the same torque limits and friction."""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET

import numpy as np
import pinocchio as pin
import pytest
from fuzzyarm import models

N_STATES = 200
TOL = 1e-9


def _prismatic_arm():
    # A 2-joint arm whose second joint slides, with twisted DH frames and offset inertias.
    dh = [(0.3, 0.1, 0.4, math.pi / 2), (0.0, 0.2, 0.1, -math.pi / 3, "prismatic")]
    links = [
        {
            "mass": 2.0,
            "com": [0.1, 0.02, -0.03],
            "inertia": [[0.02, 0.001, 0.0], [0.001, 0.03, 0.002], [0.0, 0.002, 0.025]],
        },
        {"mass": 1.0, "com": [0.0, 0.05, 0.1], "inertia": np.diag([0.01, 0.012, 0.004])},
    ]
    return models.serial_chain(dh, links, [-9.81, 0.0, 0.0], [50, 80])  # gravity across joint 1's axis


ARMS = {
    "pelican": models.pelican,
    "pelican_chain": models.pelican_chain,
    "puma560": models.puma560,
    "prismatic": _prismatic_arm,
}


def _pinocchio(arm):
    """The three lines of the docstring."""
    model = pin.buildModelFromXML(models.to_urdf(arm))
    model.gravity.linear = arm.gravity_vector
    return model, model.createData()


def _rel(a, b) -> float:
    return float(np.linalg.norm(np.asarray(a) - np.asarray(b)) / max(np.linalg.norm(b), 1e-12))


@pytest.mark.parametrize("name", sorted(ARMS))
def test_pinocchio_reads_our_urdf_and_agrees(name):
    arm = ARMS[name]()
    model, data = _pinocchio(arm)
    n = arm.dof
    assert model.nq == model.nv == n
    tool = model.getFrameId("tool")
    rng = np.random.default_rng(3)
    worst = dict.fromkeys(("M", "N", "G", "tau", "pose", "J"), 0.0)
    for _ in range(N_STATES):
        q, qd, qdd = rng.uniform(-math.pi, math.pi, n), rng.uniform(-4, 4, n), rng.uniform(-15, 15, n)
        m = pin.crba(model, data, q)
        m = np.triu(m) + np.triu(m, 1).T
        worst["M"] = max(worst["M"], _rel(arm.mass_matrix(q), m))
        worst["N"] = max(
            worst["N"],
            _rel(arm.nonlinear_effects(q, qd) - arm.friction(qd), pin.nonLinearEffects(model, data, q, qd)),
        )
        worst["G"] = max(worst["G"], _rel(arm.gravity(q), pin.computeGeneralizedGravity(model, data, q)))
        tau = pin.rnea(model, data, q, qd, qdd)
        worst["tau"] = max(worst["tau"], _rel(arm.inverse_dynamics(q, qd, qdd) - arm.friction(qd), tau))
        pin.forwardKinematics(model, data, q)
        pin.updateFramePlacements(model, data)
        worst["pose"] = max(worst["pose"], _rel(arm.end_effector_pose(q), data.oMf[tool].homogeneous))
        pin.computeJointJacobians(model, data, q)
        J = pin.getFrameJacobian(model, data, tool, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED)
        worst["J"] = max(worst["J"], _rel(arm.jacobian(q), J))
    assert all(v < TOL for v in worst.values()), worst
    assert (
        max(np.abs(arm.gravity(rng.uniform(-math.pi, math.pi, n))).max() for _ in range(5)) > 0.1
    )  # not vacuous


def test_limits_and_friction_are_written():
    arm = models.puma560().with_friction([{"viscous": 0.5 + k, "coulomb": 0.1 * k} for k in range(6)])
    model, _ = _pinocchio(arm)
    np.testing.assert_array_equal(model.effortLimit, arm.torque_limits)
    np.testing.assert_array_equal(model.damping, [0.5 + k for k in range(6)])
    np.testing.assert_allclose(model.friction, [0.1 * k for k in range(6)], rtol=0, atol=1e-15)
    np.testing.assert_array_equal(model.upperPositionLimit, [2 * math.pi] * 6)
    # without friction no <dynamics> element is written
    assert "<dynamics" not in models.to_urdf(models.puma560())


def test_the_urdf_is_well_formed_and_the_name_is_escaped():
    text = models.to_urdf(models.pelican(), name='arm "one" <&>')
    root = ET.fromstring(text.split("\n", 1)[1])
    assert root.tag == "robot" and root.get("name") == 'arm "one" <&>'
    assert [j.get("name") for j in root.iter("joint")] == ["joint1", "joint2", "tool_joint"]
    assert "-0.0" not in text
    with pytest.raises(TypeError, match="arm must be an arm model"):
        models.to_urdf("pelican.urdf")
    with pytest.raises(TypeError, match="name must be a string"):
        models.to_urdf(models.pelican(), name=3)
