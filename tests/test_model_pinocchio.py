"""The arm model against Pinocchio, an independent rigid-body dynamics library.

Pinocchio's model is built only from what our Python object exposes (DH rows, link inertias,
gravity): joint i sits at DH frame i-1 and turns about its z axis; the body inertia given in DH
frame i is moved into the joint frame. M, N, G, inverse dynamics and the end-effector pose are
then compared at 200 random states.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest
from fuzzyarm import models

N_STATES = 200
TOL = 1e-9


def dh_motion(row) -> pin.SE3:
    """Rz(theta_offset) Tz(d) Tx(a) Rx(alpha): DH frame i from the moving joint frame of joint i."""

    def rz(t):
        c, s = np.cos(t), np.sin(t)
        return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])

    def rx(t):
        c, s = np.cos(t), np.sin(t)
        return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])

    rot = rz(row.theta_offset) @ rx(row.alpha)
    trans = rz(row.theta_offset) @ np.array([row.a, 0.0, row.d])
    return pin.SE3(rot, trans)


def pinocchio_model(arm) -> tuple[pin.Model, pin.SE3]:
    model = pin.Model()
    model.gravity.linear = np.asarray(arm.gravity_vector)
    parent, placement = 0, pin.SE3.Identity()
    for row, link in zip(arm.dh_rows, arm.links):
        joint = pin.JointModelRZ() if row.type == models.JointType.Revolute else pin.JointModelPZ()
        jid = model.addJoint(parent, joint, placement, f"joint{parent + 1}")
        to_dh = dh_motion(row)
        body = pin.Inertia(link.mass, np.asarray(link.com), np.asarray(link.inertia))
        model.appendBodyToJoint(jid, to_dh.act(body), pin.SE3.Identity())
        parent, placement = jid, to_dh
    model.addFrame(pin.Frame("tip", parent, 0, placement, pin.FrameType.OP_FRAME))
    return model, placement


def rel(a, b) -> float:
    a, b = np.asarray(a), np.asarray(b)
    return float(np.linalg.norm(a - b) / max(np.linalg.norm(b), 1e-12))


ARMS = {"pelican": models.pelican, "pelican_chain": models.pelican_chain, "puma560": models.puma560}


@pytest.fixture(params=sorted(ARMS))
def pair(request):
    arm = ARMS[request.param]()
    model, tip = pinocchio_model(arm)
    return arm, model, model.createData(), tip


def states(n: int, seed: int):
    rng = np.random.default_rng(seed)
    for _ in range(N_STATES):
        yield rng.uniform(-np.pi, np.pi, n), rng.uniform(-4, 4, n), rng.uniform(-15, 15, n)


def test_mass_matrix(pair):
    arm, model, data, _ = pair
    worst = 0.0
    for q, _, _ in states(model.nq, 1):
        m = pin.crba(model, data, q)
        m = np.triu(m) + np.triu(m, 1).T
        worst = max(worst, rel(arm.mass_matrix(q), m))
    assert worst < TOL


def test_nonlinear_effects_and_gravity(pair):
    arm, model, data, _ = pair
    worst_n = worst_g = 0.0
    for q, qd, _ in states(model.nq, 2):
        worst_n = max(worst_n, rel(arm.nonlinear_effects(q, qd), pin.nonLinearEffects(model, data, q, qd)))
        worst_g = max(worst_g, rel(arm.gravity(q), pin.computeGeneralizedGravity(model, data, q)))
    assert worst_n < TOL and worst_g < TOL


def test_inverse_and_forward_dynamics(pair):
    arm, model, data, _ = pair
    worst = worst_fd = 0.0
    for q, qd, qdd in states(model.nq, 3):
        tau = pin.rnea(model, data, q, qd, qdd)
        worst = max(worst, rel(arm.inverse_dynamics(q, qd, qdd), tau))
        worst_fd = max(worst_fd, rel(arm.forward_dynamics(q, qd, tau), pin.aba(model, data, q, qd, tau)))
    assert worst < TOL
    assert worst_fd < 1e-8  # through a solve: conditioning of M enters


def test_end_effector_pose_and_jacobian(pair):
    arm, model, data, tip = pair
    worst = worst_j = 0.0
    for q, _, _ in states(model.nq, 4):
        pin.forwardKinematics(model, data, q)
        pose = (data.oMi[model.njoints - 1] * tip).homogeneous
        worst = max(worst, rel(arm.end_effector_pose(q), pose))
        # Pinocchio's world-aligned Jacobian of the tip frame, linear rows on top.
        j = pin.computeFrameJacobian(
            model, data, q, model.getFrameId("tip"), pin.ReferenceFrame.LOCAL_WORLD_ALIGNED
        )
        worst_j = max(worst_j, rel(arm.jacobian(q), j))
    assert worst < TOL and worst_j < TOL


def test_prismatic_chain_against_pinocchio():
    """An RP arm (revolute then prismatic joint) through the general path."""
    arm = models.serial_chain(
        [
            (0.2, 0.1, 0.3, np.pi / 2),
            {"theta_offset": 0.4, "d": 0.2, "a": 0.1, "alpha": -0.3, "type": "prismatic"},
        ],
        [
            {"mass": 2.0, "com": [0.05, -0.02, 0.1], "inertia": np.diag([0.02, 0.03, 0.04])},
            {
                "mass": 1.5,
                "com": [-0.01, 0.03, -0.1],
                "inertia": [[0.01, 0.001, 0], [0.001, 0.02, 0.002], [0, 0.002, 0.015]],
            },
        ],
        gravity=[0.0, -3.0, -9.81],
        torque_limits=[50, 100],
    )
    model, tip = pinocchio_model(arm)
    data = model.createData()
    for q, qd, qdd in states(2, 5):
        assert rel(arm.inverse_dynamics(q, qd, qdd), pin.rnea(model, data, q, qd, qdd)) < TOL
        m = pin.crba(model, data, q)
        assert rel(arm.mass_matrix(q), np.triu(m) + np.triu(m, 1).T) < TOL
        pin.forwardKinematics(model, data, q)
        assert rel(arm.end_effector_pose(q), (data.oMi[2] * tip).homogeneous) < TOL
