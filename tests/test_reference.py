"""References (step, quintic, sinusoid) against independent numpy constructions."""

from __future__ import annotations

import numpy as np
import pytest
from fuzzyarm import _core, sim


def quintic_oracle(q0: float, qf: float, T: float) -> np.poly1d:
    """Solve the 6 boundary conditions q(0)=q0, q(T)=qf, q'=q''=0 at both ends for the coefficients."""
    rows, rhs = [], []
    for tb, val in ((0.0, q0), (T, qf)):
        rows.append([tb**p for p in range(6)])
        rhs.append(val)
        rows.append([p * tb ** (p - 1) if p >= 1 else 0.0 for p in range(6)])
        rhs.append(0.0)
        rows.append([p * (p - 1) * tb ** (p - 2) if p >= 2 else 0.0 for p in range(6)])
        rhs.append(0.0)
    c = np.linalg.solve(np.array(rows), np.array(rhs))
    return np.poly1d(c[::-1])


def test_quintic_matches_boundary_value_solution():
    q0, qf, T, t0 = np.array([0.2, -1.0, 0.0]), np.array([1.4, 0.5, 0.0]), 1.5, 0.25
    t = np.linspace(-0.5, 3.0, 3501)
    q, qd, qdd = sim.sample_reference("quintic", t, q0=q0, q_f=qf, duration=T, t0=t0)
    assert q.shape == qd.shape == qdd.shape == (len(t), 3)
    for j in range(3):
        p = quintic_oracle(q0[j], qf[j], T)
        tau = np.clip(t - t0, 0.0, T)
        inside = (t >= t0) & (t <= t0 + T)
        np.testing.assert_allclose(q[:, j], p(tau), atol=1e-12)
        np.testing.assert_allclose(qd[inside, j], p.deriv(1)(tau[inside]), atol=1e-11)
        np.testing.assert_allclose(qdd[inside, j], p.deriv(2)(tau[inside]), atol=1e-10)
        assert np.all(qd[~inside, j] == 0) and np.all(qdd[~inside, j] == 0)
    np.testing.assert_allclose(q[t <= t0], np.broadcast_to(q0, q[t <= t0].shape), atol=1e-15)
    np.testing.assert_allclose(q[t >= t0 + T], np.broadcast_to(qf, q[t >= t0 + T].shape), atol=1e-15)
    # Derivative consistency by finite differences (second-order accurate).
    h = t[1] - t[0]
    np.testing.assert_allclose(np.gradient(q, h, axis=0)[1:-1], qd[1:-1], atol=5e-3)
    np.testing.assert_allclose(np.gradient(qd, h, axis=0)[1:-1], qdd[1:-1], atol=2e-1)


def test_sinusoid_values_and_derivatives():
    t = np.linspace(0, 3, 3001)
    off, amp, f, ph = np.array([0.5, -0.1]), np.array([0.3, 1.0]), np.array([0.5, 2.0]), np.array([0.0, 1.0])
    q, qd, qdd = _core.sim.sinusoid_reference(t, off, amp, f, ph)
    w = 2 * np.pi * f
    arg = np.outer(t, w) + ph
    np.testing.assert_allclose(q, off + amp * np.sin(arg), atol=1e-14)
    np.testing.assert_allclose(qd, amp * w * np.cos(arg), atol=1e-12)
    np.testing.assert_allclose(qdd, -amp * w**2 * np.sin(arg), atol=1e-11)


def test_step_reference():
    t = np.array([-0.1, 0.0, 0.5])
    q, qd, qdd = _core.sim.step_reference(t, np.array([0.0, 1.0]), np.array([1.0, -1.0]))
    np.testing.assert_array_equal(q, [[0, 1], [1, -1], [1, -1]])
    assert not qd.any() and not qdd.any()
    q, _, _ = _core.sim.step_reference(t, 0.0, np.array([2.0, 3.0]), 0.2)  # scalar q0 broadcast
    np.testing.assert_array_equal(q, [[0, 0], [0, 0], [2, 3]])


def test_reference_errors_name_values():
    with pytest.raises(ValueError, match="quintic duration T is -1; it must be finite and > 0"):
        _core.sim.quintic_reference(np.zeros(3), np.zeros(2), np.ones(2), -1.0)
    with pytest.raises(ValueError, match="step target q_f of joint 1 is inf"):
        _core.sim.step_reference(np.zeros(3), np.zeros(2), np.array([1.0, np.inf]))
    with pytest.raises(ValueError, match=r"q0 has shape \(3,\); expected \(2,\)"):
        _core.sim.step_reference(np.zeros(3), np.zeros(3), np.ones(2))
    with pytest.raises(ValueError, match="sinusoid frequency of joint 0 is -1 Hz"):
        _core.sim.sinusoid_reference(np.zeros(3), 0.0, np.ones(1), np.array([-1.0]))
    with pytest.raises(ValueError, match="reference kind is 'ramp'"):
        sim.sample_reference("ramp", [0.0])
