"""Batched dynamics (issue 13 point 4): a stack of states (k, N) gives k results, looped in C++
without the GIL, equal to the single calls row by row; bad stacks are named."""

from __future__ import annotations

import math

import numpy as np
import pytest
from fuzzyarm import models, sim
from test_reliability import _singular_away_from_zero

ARMS = {
    "pelican with friction": sim.scenario("certain")[1],
    "puma560": models.puma560(),
}


def _states(n, k=200, seed=0):
    rng = np.random.default_rng(seed)
    return rng.uniform(-math.pi, math.pi, (k, n)), rng.normal(0, 2, (k, n)), rng.normal(0, 5, (k, n))


@pytest.mark.parametrize("name", ARMS)
def test_every_batched_call_equals_the_single_calls(name):
    arm = ARMS[name]
    n = arm.dof
    Q, QD, QDD = _states(n)
    tau = arm.inverse_dynamics(Q, QD, QDD)
    calls = {
        "mass_matrix": ((Q,), (n, n)),
        "gravity": ((Q,), (n,)),
        "friction": ((QD,), (n,)),
        "coriolis_centrifugal": ((Q, QD), (n,)),
        "nonlinear_effects": ((Q, QD), (n,)),
        "inverse_dynamics": ((Q, QD, QDD), (n,)),
        "forward_dynamics": ((Q, QD, tau), (n,)),
        "end_effector_pose": ((Q,), (4, 4)),
        "jacobian": ((Q,), (6, n)),
    }
    for method, (args, shape) in calls.items():
        stacked = getattr(arm, method)(*args)
        assert stacked.shape == (len(Q), *shape), method
        for i in (0, 1, 57, 199):
            single = getattr(arm, method)(*(a[i] for a in args))
            assert np.array_equal(stacked[i], single), (method, i)
    # forward dynamics inverts inverse dynamics over the stack
    np.testing.assert_allclose(arm.forward_dynamics(Q, QD, tau), QDD, atol=1e-9 * np.abs(QDD).max())


def test_stacks_take_lists_and_empty_stacks():
    arm = models.pelican()
    assert arm.gravity([[0.0, 0.0], [0.1, 0.2]]).shape == (2, 2)
    assert arm.mass_matrix(np.zeros((0, 2))).shape == (0, 2, 2)
    # a single state keeps its shape
    assert arm.mass_matrix([0.1, 0.2]).shape == (2, 2) and arm.gravity(np.zeros(2)).shape == (2,)


def test_bad_stacks_are_named():
    arm = models.pelican()
    with pytest.raises(ValueError, match=r"q has shape \(3,3\); expected \(k, 2\)"):
        arm.mass_matrix(np.zeros((3, 3)))
    with pytest.raises(ValueError, match=r"qd has shape \(4,2\); expected \(3, 2\), like q"):
        arm.inverse_dynamics(np.zeros((3, 2)), np.zeros((4, 2)), np.zeros((3, 2)))
    with pytest.raises(ValueError, match=r"qd has shape \(3,\); expected \(3, 2\)"):
        arm.nonlinear_effects(np.zeros((3, 2)), np.zeros(3))
    # a stack in any argument makes it a stacked call, and the single one is named
    with pytest.raises(ValueError, match=r"q has shape \(2,\); expected \(k, 2\)"):
        arm.nonlinear_effects(np.zeros(2), np.zeros((3, 2)))
    with pytest.raises(ValueError, match="q must be an array of numbers"):
        arm.gravity([["a", "b"]])
    q = np.zeros((3, 2))
    q[1, 1] = np.nan
    with pytest.raises(ValueError, match=r"q\[1, 1\] is nan"):
        arm.gravity(q)
    tau = np.zeros((2, 2))
    tau[0, 0] = np.inf
    with pytest.raises(ValueError, match=r"tau\[0, 0\] is inf"):
        arm.forward_dynamics(np.zeros((2, 2)), np.zeros((2, 2)), tau)


def test_a_singular_row_of_a_forward_dynamics_stack_is_named():
    arm = _singular_away_from_zero()
    q = np.array([[0.0, 0.0], [0.0, 0.3], [0.0, -math.pi / 2], [0.0, 0.1]])
    ok = arm.forward_dynamics(q[:2], np.zeros((2, 2)), np.ones((2, 2)))
    assert np.isfinite(ok).all()
    with pytest.raises(ValueError, match=r"forward_dynamics: row 2: the mass matrix M\(q\) is singular"):
        arm.forward_dynamics(q, np.zeros((4, 2)), np.ones((4, 2)))
    with pytest.raises(ValueError, match="forward_dynamics: row 0: the acceleration is not finite"):
        models.pelican().forward_dynamics(np.zeros((1, 2)), np.full((1, 2), 1e200), np.full((1, 2), 1e308))


def test_dynamics_terms_batch_names_a_non_finite_value():
    arm = models.pelican()
    qd = np.zeros((4, 2))
    qd[2, 0] = np.nan
    with pytest.raises(ValueError, match=r"qd\[2, 0\] is nan"):
        arm.dynamics_terms_batch(np.zeros((4, 2)), qd, np.zeros((4, 2)))
    terms = arm.dynamics_terms_batch(np.zeros((4, 2)), np.zeros((4, 2)), np.ones((4, 2)))
    np.testing.assert_array_equal(terms["inertial"], arm.mass_matrix(np.zeros((4, 2))) @ np.ones(2))
