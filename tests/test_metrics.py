"""Step-response metrics on signals with known answers, and python-control's step_info as a peer."""

from __future__ import annotations

import math

import numpy as np
import pytest
from fuzzyarm import metrics
from hypothesis import given, settings
from hypothesis import strategies as st

TAU, T_END, DT = 0.1, 2.0, 1e-4


def first_order(n_pts: int = int(T_END / DT) + 1):
    t = np.linspace(0.0, T_END, n_pts)
    return t, 1.0 - np.exp(-t / TAU)


def second_order(zeta: float, wn: float, t: np.ndarray) -> np.ndarray:
    wd = wn * math.sqrt(1 - zeta**2)
    return 1 - np.exp(-zeta * wn * t) * (np.cos(wd * t) + zeta / math.sqrt(1 - zeta**2) * np.sin(wd * t))


def test_first_order_known_answers():
    t, q = first_order()
    m = metrics.step_metrics(t, q, 1.0)["joints"][0]
    assert m["step_amplitude"] == 1.0
    assert m["rise_time"] == pytest.approx(TAU * math.log(9), rel=1e-6)
    assert m["settling_time"] == pytest.approx(TAU * math.log(50), rel=1e-6)
    assert m["overshoot_pct"] == 0.0
    e_T = math.exp(-T_END / TAU)
    # Trapezoidal integration error is O(dt^2): relative 1e-6 at dt = 1e-4 s.
    assert m["iae"] == pytest.approx(TAU * (1 - e_T), rel=1e-6)
    assert m["ise"] == pytest.approx(TAU / 2 * (1 - e_T**2), rel=1e-6)
    assert m["itae"] == pytest.approx(TAU**2 * (1 - (1 + T_END / TAU) * e_T), rel=1e-6)
    assert m["rms_error"] == pytest.approx(math.sqrt(TAU / 2 * (1 - e_T**2) / T_END), rel=1e-6)
    # Final window [1.8, 2.0]: mean of exp(-t/tau) over the samples there.
    tw = t[t >= T_END - 0.1 * T_END]
    assert m["steady_state_error"] == pytest.approx(np.mean(np.exp(-tw / TAU)), rel=1e-9)
    # After settling (t >= tau ln 50): RMS of exp(-t/tau) over [ts, T].
    ts = TAU * math.log(50)
    exact = math.sqrt(TAU / 2 * (math.exp(-2 * ts / TAU) - e_T**2) / (T_END - ts))
    assert m["post_settle_rms_error"] == pytest.approx(exact, rel=1e-3)
    assert math.isnan(m["peak_torque"])  # no torque given


@pytest.mark.parametrize("zeta", [0.1, 0.3, 0.5, 0.7])
def test_second_order_overshoot_and_peer_step_info(zeta):
    control = pytest.importorskip("control")
    wn = 10.0
    t = np.linspace(0, 8.0, 80001)
    y = second_order(zeta, wn, t)
    m = metrics.step_metrics(t, y, 1.0)["joints"][0]
    assert m["overshoot_pct"] == pytest.approx(
        100 * math.exp(-zeta * math.pi / math.sqrt(1 - zeta**2)), rel=1e-5
    )
    info = control.step_info(y, t, yfinal=1.0, SettlingTimeThreshold=0.02, RiseTimeLimits=(0.1, 0.9))
    dt = t[1] - t[0]
    assert m["rise_time"] == pytest.approx(info["RiseTime"], abs=2 * dt)
    assert m["settling_time"] == pytest.approx(info["SettlingTime"], abs=2 * dt)
    assert m["overshoot_pct"] == pytest.approx(info["Overshoot"], rel=1e-4)


def test_constant_torque_and_overall_combination():
    t, q1 = first_order()
    q2 = 0.5 - np.exp(-t / (2 * TAU))  # from -0.5 to 0.5, time constant 2 tau
    q = np.column_stack([q1, q2])
    tau = np.column_stack([np.full_like(t, -3.0), np.full_like(t, 1.5)])
    r = metrics.step_metrics(t, q, np.array([1.0, 0.5]), tau)
    j0, j1, o = r["joints"][0], r["joints"][1], r["overall"]
    assert j0["peak_torque"] == 3.0 and j0["rms_torque"] == pytest.approx(3.0, rel=1e-14)
    assert j0["torque_total_variation"] == 0.0 and j1["torque_total_variation"] == 0.0
    assert j1["settling_time"] == pytest.approx(2 * TAU * math.log(50), rel=1e-6)
    assert o["settling_time"] == j1["settling_time"] and o["rise_time"] == j1["rise_time"]
    assert o["iae"] == pytest.approx(j0["iae"] + j1["iae"], rel=1e-14)
    assert o["rms_error"] == pytest.approx(math.sqrt((j0["ise"] + j1["ise"]) / T_END), rel=1e-12)
    assert o["rms_torque"] == pytest.approx(math.hypot(3.0, 1.5), rel=1e-12)
    assert o["peak_torque"] == 3.0
    # Full (n, dof) reference gives the same as the broadcast (dof,) row.
    full = metrics.step_metrics(t, q, np.tile([1.0, 0.5], (len(t), 1)), tau)
    assert full == r


def test_torque_total_variation_of_a_square_wave():
    t = np.linspace(0, 1, 1001)
    tau = np.where((np.arange(1001) // 100) % 2 == 0, 1.0, -1.0)  # 10 switches of size 2
    m = metrics.step_metrics(t, 1 - np.exp(-t / 0.05), 1.0, tau)["joints"][0]
    assert m["torque_total_variation"] == pytest.approx(20.0)
    assert m["peak_torque"] == 1.0 and m["rms_torque"] == pytest.approx(1.0)


def test_never_settling_sine_and_never_reaching_90_percent():
    t = np.linspace(0, 10, 10001)
    osc = 1.0 + 0.2 * np.cos(2 * np.pi * t)
    osc[0] = 0.0
    stall = 0.5 * (1 - np.exp(-t))
    r = metrics.step_metrics(t, np.column_stack([osc, stall]), np.array([1.0, 1.0]))
    a, b = r["joints"]
    assert a["settling_time"] == math.inf and math.isnan(a["post_settle_rms_error"])
    assert a["overshoot_pct"] == pytest.approx(20.0, rel=1e-9)
    # Final window: RMS of 0.2 cos over exactly one period [9, 10] -> 0.2 / sqrt(2).
    assert a["final_rms_error"] == pytest.approx(0.2 / math.sqrt(2), rel=1e-3)
    assert b["rise_time"] == math.inf and b["settling_time"] == math.inf
    assert b["overshoot_pct"] == 0.0
    assert r["overall"]["settling_time"] == math.inf and math.isnan(r["overall"]["post_settle_rms_error"])


def test_zero_amplitude_is_nan_and_left_out_of_overall():
    t, q1 = first_order(2001)
    q = np.column_stack([q1, np.zeros_like(t)])
    r = metrics.step_metrics(t, q, np.array([1.0, 0.0]))
    z = r["joints"][1]
    for key in ("rise_time", "overshoot_pct", "settling_time", "post_settle_rms_error"):
        assert math.isnan(z[key])
    assert z["iae"] == 0.0 and z["steady_state_error"] == 0.0
    assert r["overall"]["settling_time"] == r["joints"][0]["settling_time"]
    all_zero = metrics.step_metrics(t, np.zeros((len(t), 2)), np.zeros(2))["overall"]
    assert math.isnan(all_zero["settling_time"]) and all_zero["iae"] == 0.0


@settings(max_examples=30, deadline=None)
@given(st.floats(-5, 5).filter(lambda a: abs(a) > 1e-3), st.floats(-2, 2), st.floats(0.02, 0.3))
def test_amplitude_and_offset_invariance(amp, offset, tc):
    """Relative metrics do not depend on step size or offset; IAE scales with |A|."""
    t = np.linspace(0, 3, 3001)
    y = second_order(0.4, 1 / tc, t)
    base = metrics.step_metrics(t, y, 1.0)["joints"][0]
    m = metrics.step_metrics(t, offset + amp * y, offset + amp)["joints"][0]
    for key in ("rise_time", "settling_time", "overshoot_pct"):
        assert m[key] == pytest.approx(base[key], rel=1e-6, abs=1e-9)
    assert m["iae"] == pytest.approx(abs(amp) * base["iae"], rel=1e-9)


def test_bad_inputs_raise_naming_the_value():
    t = np.linspace(0, 1, 11)
    with pytest.raises(ValueError, match=r"t\[3\] = 0.2 is not greater than t\[2\] = 0.2"):
        metrics.step_metrics(np.r_[0, 0.1, 0.2, 0.2, np.linspace(0.4, 1, 7)], t, 1.0)
    with pytest.raises(ValueError, match=r"q has shape \(5, 1\); expected \(11, dof\)|q has shape \(5,\)"):
        metrics.step_metrics(t, np.zeros(5), 1.0)
    with pytest.raises(ValueError, match=r"q_ref has shape \(3,\); expected \(11, 2\) or \(2,\)"):
        metrics.step_metrics(t, np.zeros((11, 2)), np.zeros(3))
    with pytest.raises(ValueError, match=r"q\[4\]\[0\] is nan"):
        q = np.zeros(11)
        q[4] = np.nan
        metrics.step_metrics(t, q, 1.0)
    with pytest.raises(ValueError, match=r"settle_band is 0; it must be in \(0, 1\)"):
        metrics.step_metrics(t, t, 1.0, settle_band=0.0)
    with pytest.raises(ValueError, match="need at least 2 samples"):
        metrics.step_metrics(t[:1], t[:1], 1.0)
