"""Controllers from Python: filter against python-control, fault policy, params as dicts,
and no non-finite torque for any input (hypothesis)."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from fuzzyarm import control, models
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

control_lib = pytest.importorskip("control")

TS = 1e-3


@pytest.mark.parametrize("method", ["tustin", "backward_euler", "zoh"])
@pytest.mark.parametrize("Kf,A", [(20000.0, 20000.0), (500.0, 3000.0)])
def test_boundary_derivative_matches_python_control(method, Kf, A):
    """eq. 24, H(s) = Kf s / (100 s + A), discretized by python-control's sample_system."""
    pc_method = {"tustin": "tustin", "backward_euler": "backward_diff", "zoh": "zoh"}[method]
    H = control_lib.sample_system(control_lib.tf([Kf, 0.0], [100.0, A]), TS, pc_method)
    num = np.asarray(H.num[0][0], dtype=float)
    den = np.asarray(H.den[0][0], dtype=float)
    num, den = num / den[0], den / den[0]
    if num.size == 1:  # python-control may drop a leading zero
        num = np.concatenate([[0.0], num])
    (b0, b1), (a0, a1) = control.boundary_derivative_coefficients(Kf, A, TS, method)
    assert abs(a0 - 1.0) == 0.0
    np.testing.assert_allclose([b0, b1], num, rtol=0, atol=1e-12 * max(1.0, abs(num).max()))
    np.testing.assert_allclose([a1], den[1:], rtol=0, atol=1e-12)

    t = np.arange(0, 0.2, TS)
    for signal in (np.ones_like(t), np.sin(2 * np.pi * 5.0 * t)):
        _, y_ref = control_lib.forced_response(H, T=t, U=signal)
        y = control.boundary_derivative_response(signal, Kf, A, TS, method)
        np.testing.assert_allclose(y, np.ravel(y_ref), rtol=0, atol=1e-12 * max(1.0, np.abs(y_ref).max()))


def _all_controllers(arm):
    return [control.make(name, arm) for name in control.CONTROLLERS] + [
        control.FuzzyPDGravity(arm, rule_base="49")
    ]


@pytest.mark.parametrize("arm_factory", [models.pelican, models.puma560])
def test_params_round_trip_through_json(arm_factory):
    arm = arm_factory()
    for c in _all_controllers(arm):
        spec = json.loads(json.dumps(control.to_spec(c)))
        again = control.from_spec(spec, arm)
        assert again.params == c.params
        q = np.full(arm.dof, 0.1)
        np.testing.assert_array_equal(c.update(q, q * 0, q * 2), again.update(q, q * 0, q * 2))


def test_bad_parameters_name_the_field():
    arm = models.pelican()
    with pytest.raises(ValueError, match=r"Kp\[1\]"):
        control.PDGravity(arm, Kp=[30, -1])
    with pytest.raises(ValueError, match=r"A\[0\]"):
        control.ModifiedPDGravity(arm, A=0)
    with pytest.raises(ValueError, match="unknown parameter 'Kd'"):
        control.PID(arm, Kd=3)
    with pytest.raises(ValueError, match="'Kp' needs 2 values"):
        control.ComputedTorque(arm, Kp=[1, 2, 3])
    with pytest.raises(ValueError, match="tuning_mode"):
        control.FuzzyPDGravity(arm, tuning_mode="paper")
    with pytest.raises(ValueError, match="Ts"):
        control.FuzzyPDGravity(arm, Ts=-1e-3)


def test_fault_policy_holds_then_latches_then_recovers_on_reset():
    arm = models.pelican()
    for c in _all_controllers(arm):
        q, qd, q_d = np.zeros(2), np.zeros(2), np.array([0.3, 0.1])
        good = c.update(q, qd, q_d)
        assert np.all(np.isfinite(good)) and c.status["fault"] is False
        for _k in range(1, 10):
            held = c.update(np.array([np.nan, 0.0]), qd, q_d)
            np.testing.assert_array_equal(held, good)
            assert c.status["fault"] and not c.status["fault_latched"]
        assert np.all(c.update(q, np.array([np.inf, 0]), q_d) == 0)  # 10th bad sample
        assert c.status["fault_latched"]
        assert np.all(c.update(q, qd, q_d) == 0)  # latched until reset
        c.reset(q, qd)
        np.testing.assert_array_equal(c.update(q, qd, q_d), good)  # bad samples left no trace


def test_reset_with_a_state_checks_the_first_step_against_it_and_without_forgets_the_arm():
    arm = models.pelican()
    far, q_d = np.array([2.5, -1.5]), np.array([2.5, -1.4])
    for c in _all_controllers(arm):
        c.reset()  # no state: an arm far from zero is accepted (nothing to compare it with)
        c.update(far, np.zeros(2), q_d)
        assert not c.status["fault"], type(c).__name__
        c.reset(q=np.zeros(2))  # at zero: the same sample is a 2.5 rad jump in one period
        c.update(far, np.zeros(2), q_d)
        assert c.status["fault"] and "position_step" in c.status["implausible"], type(c).__name__
        with pytest.raises(ValueError, match="qd was given without q"):
            c.reset(qd=np.zeros(2))


def test_one_bad_sample_leaves_no_trace_in_the_state():
    arm = models.pelican()
    for name in ("pid", "modified-pd-gravity", "fuzzy-pd-gravity"):
        a, b = control.make(name, arm), control.make(name, arm)
        q_d = np.array([0.4, -0.2])
        for k in range(50):
            q = np.array([0.001 * k, -0.0005 * k])
            qd = np.array([0.1, -0.05])
            if k == 20:
                b.update(q, qd, np.array([np.nan, 0.0]))  # rejected, then the same sample again
            np.testing.assert_array_equal(a.update(q, qd, q_d), b.update(q, qd, q_d))


finite_or_not = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True, width=64),
    st.sampled_from([0.0, -0.0, 5e-324, -5e-324, 1e-310, 1e308, -1e308, math.inf, -math.inf, math.nan]),
)
sample = st.lists(finite_or_not, min_size=10, max_size=10)


@pytest.mark.slow  # 1000 examples: about 11 s a controller, 66 s in all; CI runs it
@pytest.mark.parametrize("name", [*control.CONTROLLERS, "fuzzy-pd-gravity-49"])
@settings(max_examples=1000, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(samples=st.lists(sample, min_size=10, max_size=10))
def test_no_controller_returns_a_non_finite_torque(name, samples):
    """1000 examples x 10 updates = 10^4 adversarial updates per controller."""
    arm = models.pelican()
    c = control.FuzzyPDGravity(arm, rule_base="49") if name.endswith("-49") else control.make(name, arm)
    limits = np.asarray(c.torque_limits)
    latched_zero = False
    for s in samples:
        v = np.asarray(s, dtype=float)
        tau = c.update(v[0:2], v[2:4], v[4:6], v[6:8], v[8:10])
        assert tau.shape == (2,)
        assert np.all(np.isfinite(tau)), (s, tau)
        assert np.all(np.abs(tau) <= limits)
        if latched_zero:
            assert np.all(tau == 0)
        latched_zero = c.status["fault_latched"]
