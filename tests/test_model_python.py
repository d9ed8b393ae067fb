"""Python surface of the arm model: construction, rebuild data, variations, ValueErrors."""

from __future__ import annotations

import numpy as np
import pytest
from fuzzyarm import models


def test_pelican_parameters_and_rebuild_data():
    arm = models.pelican()
    assert arm.is_closed_form and arm.dof == 2
    p = arm.two_link_parameters
    assert (p.m1, p.m2, p.l1, p.l2, p.lc1, p.lc2, p.I1, p.I2, p.g) == (
        6.5225,
        2.0458,
        0.26,
        0.26,
        0.0983,
        0.0229,
        0.1213,
        0.01616,
        9.81,
    )
    np.testing.assert_array_equal(arm.torque_limits, [150.0, 15.0])
    np.testing.assert_array_equal(arm.gravity_vector, [9.81, 0.0, 0.0])
    assert [r.a for r in arm.dh_rows] == [0.26, 0.26]
    # Rebuilding from the exposed rows gives the same dynamics.
    again = models.serial_chain(
        arm.dh_rows, arm.links, arm.gravity_vector, arm.torque_limits, arm.joint_friction
    )
    assert not again.is_closed_form and again.two_link_parameters is None
    q, qd = np.array([0.3, -1.1]), np.array([0.7, 0.2])
    np.testing.assert_allclose(again.nonlinear_effects(q, qd), arm.nonlinear_effects(q, qd), rtol=1e-12)


def test_two_link_matches_pelican_and_hand_gravity():
    arm = models.two_link(6.5225, 2.0458, 0.26, 0.26, 0.0983, 0.0229, 0.1213, 0.01616)
    q = np.array([0.4, 0.5])
    np.testing.assert_allclose(arm.mass_matrix(q), models.pelican().mass_matrix(q), rtol=1e-15)
    g1 = (6.5225 * 0.0983 + 2.0458 * 0.26) * 9.81 * np.sin(0.4) + 2.0458 * 0.0229 * 9.81 * np.sin(0.9)
    assert arm.gravity(q)[0] == pytest.approx(g1, rel=1e-14)


def test_puma560_table():
    arm = models.puma560()
    assert arm.dof == 6 and not arm.is_closed_form
    assert [r.a for r in arm.dh_rows] == [0, 0.4318, 0.0203, 0, 0, 0]
    assert [r.d for r in arm.dh_rows] == [0, 0, 0.15005, 0.4318, 0, 0]
    assert [link.mass for link in arm.links] == [0, 17.4, 4.8, 0.82, 0.34, 0.09]
    np.testing.assert_array_equal(arm.links[2].com, [-0.0203, -0.0141, 0.070])
    np.testing.assert_array_equal(np.diag(arm.links[1].inertia), [0.13, 0.524, 0.539])
    np.testing.assert_array_equal(arm.torque_limits, [97.6, 186.4, 89.4, 24.2, 20.1, 21.3])


def test_shapes_and_rk4():
    arm = models.puma560()
    q = np.zeros(6)
    assert arm.mass_matrix(q).shape == (6, 6)
    assert arm.coriolis_matrix(q).shape == (6, 15)
    assert arm.link_poses(q).shape == (6, 4, 4)
    assert arm.jacobian(q).shape == (6, 6)
    q1, qd1 = arm.rk4_step(q, q, np.zeros(6), 1e-3)
    assert q1.shape == (6,) and np.all(np.isfinite(qd1))
    # Free fall from rest: the shoulder starts moving, in the direction of -G.
    assert np.sign(qd1[1]) == -np.sign(arm.gravity(q)[1])


def test_variations():
    arm = models.pelican()
    heavy = arm.with_tip_payload(1.0)
    assert heavy.is_closed_form
    assert heavy.two_link_parameters.m2 == pytest.approx(3.0458)
    assert models.pelican_chain().with_tip_payload(1.0).links[1].mass == pytest.approx(3.0458)
    scaled = arm.with_scaled_inertia(2.0)
    np.testing.assert_allclose(scaled.mass_matrix([0.2, 0.3]), 2 * arm.mass_matrix([0.2, 0.3]), rtol=1e-14)
    rough = arm.with_friction([models.JointFriction(viscous=0.5), models.JointFriction(coulomb=0.1)])
    np.testing.assert_allclose(rough.friction([2.0, -1.0]), [1.0, -0.1 * np.tanh(100.0)])


@pytest.mark.parametrize(
    "call, field",
    [
        (lambda: models.pelican().mass_matrix([0.0, 0.0, 0.0]), "q must have shape (2,)"),
        (lambda: models.pelican().gravity([0.0, np.nan]), "q[1] is nan"),
        (lambda: models.pelican().forward_dynamics([0, 0], [0, 0], [1.0]), "tau must have shape (2,)"),
        (lambda: models.pelican().rk4_step([0, 0], [0, 0], [0, 0], -1e-3), "dt is"),
        (lambda: models.two_link(-1, 2, 0.26, 0.26, 0.1, 0.02, 0.1, 0.01), "m1 is -1"),
        (
            lambda: models.two_link(6, 2, 0.26, 0.26, 0.1, 0.02, 0.1, 0.01, torque_limits=(150, 0)),
            "torque limit of joint 2 is 0",
        ),
        (
            lambda: models.two_link(6, 2, 0.26, 0.26, 0.1, 0.02, 0.1, 0.01, torque_limits=(1, 2, 3)),
            "torque_limits must have shape (2,)",
        ),
        (lambda: models.pelican().with_tip_payload(-0.5), "payload mass is -0.5"),
        (
            lambda: models.pelican().with_friction(
                [models.JointFriction(coulomb=-1), models.JointFriction()]
            ),
            "coulomb is -1",
        ),
        (lambda: models.pelican().with_friction([models.JointFriction()]), "friction has 1 entries"),
        (
            lambda: models.serial_chain([(0, 0, 1, 0)] * 13, [{}] * 13, [0, 0, -9.81], [1] * 13),
            "dh_rows has 13 joints; an arm has 1 to 12 joints",
        ),
        (
            lambda: models.serial_chain([(0, 0, 1, 0)] * 2, [{}] * 3, [0, 0, -9.81], [1, 1]),
            "links has 3 entries",
        ),
        (
            lambda: models.serial_chain(
                [(0, 0, 1, 0)] * 2,
                [{"mass": 1, "com": [0, 0], "inertia": np.eye(3)}] * 2,
                [0, 0, -9.81],
                [1, 1],
            ),
            "com must have shape (3,)",
        ),
        (
            lambda: models.serial_chain(
                [(0, 0, 1, 0)] * 2,
                [{"mass": -1, "com": [0, 0, 0], "inertia": np.eye(3)}] * 2,
                [0, 0, -9.81],
                [1, 1],
            ),
            "link 1 mass is -1",
        ),
        (
            lambda: models.serial_chain(
                [(0, 0, 1, 0)] * 2,
                [{"mass": 1, "com": [0, 0, 0], "inertia": [[1, 0.5, 0], [0, 1, 0], [0, 0, 1]]}] * 2,
                [0, 0, -9.81],
                [1, 1],
            ),
            "link 1 inertia is not symmetric",
        ),
        (
            lambda: models.serial_chain(
                [(0, 0, 1, 0)] * 2,
                [{"mass": 1, "com": [0, 0, 0], "inertia": np.diag([1, 1, -1])}] * 2,
                [0, 0, -9.81],
                [1, 1],
            ),
            "not positive semidefinite",
        ),
        (
            lambda: models.serial_chain([(0, 0, 1, 0, "screw")] * 2, [{}] * 2, [0, 0, -9.81], [1, 1]),
            "dh_rows[0].type",
        ),
        (
            lambda: models.serial_chain(
                [(0, 0, np.nan, 0)] * 2,
                [{"mass": 1, "com": [0, 0, 0], "inertia": np.eye(3)}] * 2,
                [0, 0, -9.81],
                [1, 1],
            ),
            "dh_rows[0]: a is nan",
        ),
        (
            lambda: models.serial_chain(
                [(0, 0, 1, 0)] * 2,
                [{"mass": 1, "com": [0, 0, 0], "inertia": np.eye(3)}] * 2,
                [0, 0, np.nan],
                [1, 1],
            ),
            "gravity[2] is nan",
        ),
        (
            lambda: models.serial_chain(
                [(0, 0, 1, 0)] * 2,
                [{"mass": 1e300, "com": [0, 0, 0], "inertia": np.eye(3)}] * 2,
                [0, 0, -9.81],
                [1, 1],
            ),
            "the mass of link 1 is 1e300; its magnitude must be at most 1e100",
        ),
    ],
)
def test_value_errors_name_the_field(call, field):
    with pytest.raises(ValueError) as err:
        call()
    assert field in str(err.value)


def test_cli_demo_prints_pelican_m_n_g(capsys):
    from fuzzyarm import cli
    from fuzzyarm.commands import demo

    assert cli.main(["demo"]) == 0
    out = capsys.readouterr().out
    arm = models.pelican()
    q = np.array(demo.DEMO_Q)
    assert "M(q)" in out and "N(q, qd)" in out and "G(q)" in out
    assert f"{arm.mass_matrix(q)[0, 0]:.6f}" in out
    assert f"{arm.gravity(q)[1]:.6f}" in out
