"""Band-limited white noise and the PCG64 source, checked against numpy / scipy and the definition."""

from __future__ import annotations

import numpy as np
import pytest
from fuzzyarm import _core, sim
from scipy import signal

N = 100_000


@pytest.mark.parametrize(
    "seed,stream,substream", [(0, 0, 0), (42, 3, 1), (2**64 - 1, 2**62, 2**63 + 5), (7, 0, 9)]
)
def test_pcg64_matches_numpy(seed, stream, substream):
    """Our PCG64 (XSL-RR 128/64) equals numpy's PCG64 loaded with the same (state, inc)."""
    state, inc = _core.sim.pcg64_state(seed, stream, substream)
    assert inc % 2 == 1 and inc >> 1 == (stream << 64) | substream
    bg = np.random.PCG64()
    bg.state = {
        "bit_generator": "PCG64",
        "state": {"state": state, "inc": inc},
        "has_uint32": 0,
        "uinteger": 0,
    }
    np.testing.assert_array_equal(_core.sim.pcg64_raw(seed, stream, substream, 1000), bg.random_raw(1000))


def test_standard_normal_distribution():
    z = _core.sim.standard_normal(5, 0, 0, N)
    assert abs(z.mean()) < 4 / np.sqrt(N)
    assert abs(z.var(ddof=1) - 1) < 4 * np.sqrt(2 / N)
    # Kolmogorov-Smirnov against the normal CDF (scipy as oracle), alpha = 1e-4.
    from scipy import stats

    assert stats.kstest(z, "norm").pvalue > 1e-4
    np.testing.assert_array_equal(z, _core.sim.standard_normal(5, 0, 0, N))


@pytest.mark.parametrize("tn,power", [(0.01, [0.5, 2e-3]), (1e-3, [1e-4, 1.0])])
def test_variance_is_power_over_tn(tn, power):
    x = _core.sim.noise_samples(N, tn, power=np.array(power), seed=3)
    var = np.array(power) / tn
    assert x.shape == (N, 2)
    assert np.all(np.abs(x.mean(axis=0)) < 4 * np.sqrt(var / N))
    assert np.all(np.abs(x.var(axis=0, ddof=1) - var) < 4 * var * np.sqrt(2 / N))
    assert abs(np.corrcoef(x[:, 0], x[:, 1])[0, 1]) < 4 / np.sqrt(N)


def test_flat_spectrum_up_to_nyquist_and_level_is_power():
    """Welch PSD of the held sequence sampled at Tn: flat on (0, 1/(2 Tn)), one-sided level 2 P."""
    tn, power = 0.005, 0.02
    x = _core.sim.noise_samples(N, tn, power=np.array([power]), seed=11)[:, 0]
    f, pxx = signal.welch(x, fs=1 / tn, nperseg=256)
    band = pxx[1:-1]  # drop DC and Nyquist bins (half weight in one-sided PSD)
    lower, upper = band[: len(band) // 2], band[len(band) // 2 :]
    # ~780 averaged half-overlapping segments: the half-band means have ~1 % relative error.
    assert lower.mean() / upper.mean() == pytest.approx(1.0, abs=0.05)
    assert band.mean() == pytest.approx(2 * power, rel=0.05)
    assert f[-1] == pytest.approx(1 / (2 * tn))


def test_held_constant_within_tn_and_changes_at_boundaries():
    tn, dt = 0.1, 1e-3
    t = np.arange(0, 5.0, dt)
    x = sim.band_limited_noise(t, tn, sigma=[0.4 * 2.0, 0.4 * 0.5], seed=9, stream=2)
    k = np.floor(t / tn + 1e-9).astype(int)
    for i in range(2):
        for interval in range(50):
            vals = x[k == interval, i]
            assert len(vals) == 100 and np.all(vals == vals[0])
        jumps = np.flatnonzero(np.diff(x[:, i]) != 0) + 1
        np.testing.assert_array_equal(jumps, np.arange(100, len(t), 100))
    # Held values equal the interval samples.
    held = _core.sim.noise_samples(50, tn, sigma=np.array([0.8, 0.2]), seed=9, stream=2)
    np.testing.assert_array_equal(x[::100], held)


def test_streams_and_seeds():
    a = _core.sim.noise_samples(N, 0.01, sigma=np.array([1.0]), seed=1, stream=0)[:, 0]
    b = _core.sim.noise_samples(N, 0.01, sigma=np.array([1.0]), seed=1, stream=1)[:, 0]
    c = _core.sim.noise_samples(N, 0.01, sigma=np.array([1.0]), seed=2, stream=0)[:, 0]
    assert abs(np.corrcoef(a, b)[0, 1]) < 4 / np.sqrt(N)
    assert abs(np.corrcoef(a, c)[0, 1]) < 4 / np.sqrt(N)
    assert abs(np.corrcoef(a[:-1], a[1:])[0, 1]) < 4 / np.sqrt(N)  # white: lag-1 uncorrelated
    np.testing.assert_array_equal(a, _core.sim.noise_samples(N, 0.01, sigma=np.array([1.0]), seed=1)[:, 0])
    # Channel i of a multi-channel noise is independent of the number of channels.
    multi = _core.sim.noise_samples(100, 0.01, sigma=np.array([5.0, 1.0]), seed=1)
    single_ch0 = _core.sim.noise_samples(100, 0.01, sigma=np.array([1.0]), seed=1)
    np.testing.assert_array_equal(multi[:, 0], 5.0 * single_ch0[:, 0])


def test_noise_errors_name_values():
    with pytest.raises(ValueError, match="noise sample time Tn is 0; it must be finite and > 0"):
        sim.band_limited_noise([0.0], 0.0, sigma=[1.0])
    with pytest.raises(ValueError, match="noise sigma of channel 1 is -1"):
        sim.band_limited_noise([0.0], 0.1, sigma=[1.0, -1.0])
    with pytest.raises(ValueError, match="noise power of channel 0 is nan"):
        sim.band_limited_noise([0.0], 0.1, power=[np.nan])
    with pytest.raises(ValueError, match="exactly one of sigma and power"):
        sim.band_limited_noise([0.0], 0.1, sigma=[1.0], power=[1.0])
