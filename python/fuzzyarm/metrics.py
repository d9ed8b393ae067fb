"""Step-response and effort metrics, computed in C++ (``fuzzyarm/sim/metrics.hpp``).

Definitions (joint j, samples k = 0..n-1, t_0 = t[0] is the step instant, D = t[-1] - t[0]):

* error ``e = q_ref - q``; step amplitude ``A = q_ref[-1] - q[0]``; ``y = (q - q[0]) / A``
* ``rise_time``: first time y reaches ``rise_high`` minus first time it reaches ``rise_low``
  (10 % / 90 %), linear interpolation between samples; ``inf`` if never reached
* ``overshoot_pct``: ``100 * max(0, max(y) - 1)``
* ``settling_time``: last time ``|e|`` leaves the band ``settle_band * |A|`` (linear
  interpolation), measured from t_0; 0 if always inside; ``inf`` if the last sample is outside
* ``steady_state_error`` / ``final_rms_error``: mean ``|e|`` / RMS of e over the samples with
  ``t >= t[-1] - final_window * D``
* ``iae``, ``ise``, ``itae``: trapezoidal integrals of ``|e|``, e^2, ``(t - t_0)|e|``
* ``rms_error``: ``sqrt(ise / D)``
* ``post_settle_rms_error`` (fluctuation index): RMS of e (trapezoidal) over the samples after
  the settling time; NaN if never settled
* ``peak_torque`` = max ``|tau|``, ``rms_torque`` = sqrt(trapz(tau^2) / D),
  ``torque_total_variation`` = sum ``|tau[k+1] - tau[k]|`` (fluctuation index); NaN without tau

A = 0 makes rise time, overshoot, settling time and post-settle RMS NaN.
Overall: max of rise/settling time, overshoot, steady-state error, peak torque; sum of IAE,
ISE, ITAE, torque total variation; root-sum-square of the RMS values; max ``|A|``. Joints with
A = 0 are left out of the amplitude-relative overall values.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from . import _core

METRIC_NAMES = (
    "step_amplitude",
    "rise_time",
    "overshoot_pct",
    "settling_time",
    "steady_state_error",
    "final_rms_error",
    "iae",
    "ise",
    "itae",
    "rms_error",
    "post_settle_rms_error",
    "peak_torque",
    "rms_torque",
    "torque_total_variation",
)


def _as_2d(name: str, a: Any, n: int) -> np.ndarray:
    arr = np.ascontiguousarray(a, dtype=np.float64)
    if arr.ndim == 1 and arr.shape[0] == n:
        arr = arr.reshape(n, 1)
    if arr.ndim != 2:
        raise ValueError(f"{name} has shape {arr.shape}; expected ({n}, dof)")
    return arr


def step_metrics(
    t: Any,
    q: Any,
    q_ref: Any,
    tau: Any | None = None,
    settle_band: float = 0.02,
    final_window: float = 0.10,
    rise_low: float = 0.10,
    rise_high: float = 0.90,
) -> dict[str, Any]:
    """Metrics of a sampled step response, per joint and overall.

    The definitions are those of :mod:`fuzzyarm.metrics`.

    Parameters
    ----------
    t : array_like
        Sample times [s], shape ``(n,)``, strictly increasing; ``t[0]`` is the step instant.
    q : array_like
        Joint positions, shape ``(n, dof)`` (or ``(n,)`` for one joint).
    q_ref : array_like
        The reference, shape ``(n, dof)``, or ``(dof,)`` for a constant target (a scalar, or
        shape ``(n,)``, for one joint).
    tau : array_like or None, optional
        Joint torques [N m], shape ``(n, dof)`` (or ``(n,)`` for one joint). Default: ``None``,
        the torque metrics are NaN.
    settle_band : float, optional
        The settling band, a fraction of the step amplitude ``|A|``. Default: ``0.02``.
    final_window : float, optional
        The final part of the run, a fraction of its duration D, over which the steady-state and
        final RMS errors are taken. Default: ``0.10``.
    rise_low, rise_high : float, optional
        The fractions of the step between which the rise time is measured. Defaults: ``0.10``
        and ``0.90``.

    Returns
    -------
    dict
        ``{"joints": [dict, ...], "overall": dict}``: one dict per joint, and the overall one,
        each with the keys of :data:`METRIC_NAMES` (floats; NaN / inf as documented in
        :mod:`fuzzyarm.metrics`).

    Raises
    ------
    ValueError
        A bad shape or value, naming it.
    """
    t_arr = np.ascontiguousarray(t, dtype=np.float64)
    if t_arr.ndim != 1:
        raise ValueError(f"t has shape {t_arr.shape}; expected (n,)")
    n = t_arr.shape[0]
    q_arr = _as_2d("q", q, n)
    ref = np.ascontiguousarray(q_ref, dtype=np.float64)
    if ref.ndim == 0:
        ref = ref.reshape(1)
    elif ref.ndim == 1 and ref.shape[0] == n and q_arr.shape[1] == 1 and n != 1:
        ref = ref.reshape(n, 1)
    tau_arr = None if tau is None else _as_2d("tau", tau, n)
    return _core.sim.step_metrics(t_arr, q_arr, ref, tau_arr, settle_band, final_window, rise_low, rise_high)


__all__ = ["METRIC_NAMES", "step_metrics"]
