"""fuzzyarm.stats against SciPy (an independent implementation of the t distribution)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from fuzzyarm import stats
from scipy import stats as sps


@pytest.mark.parametrize("df", [1, 2, 3, 5, 9, 19, 30, 179, 1000])
@pytest.mark.parametrize("p", [0.5, 0.6, 0.9, 0.975, 0.995, 0.025, 1e-4])
def test_t_quantile_matches_scipy(p, df):
    assert stats.t_quantile(p, df) == pytest.approx(sps.t.ppf(p, df), rel=1e-9, abs=1e-12)


def test_mean_interval_matches_scipy():
    rng = np.random.default_rng(3)
    x = rng.normal(2.0, 0.5, 20)
    ci = stats.mean_interval(x)
    low, high = sps.t.interval(0.95, len(x) - 1, loc=x.mean(), scale=sps.sem(x))
    assert (ci.value, ci.low, ci.high, ci.n) == (
        pytest.approx(x.mean()),
        pytest.approx(low),
        pytest.approx(high),
        20,
    )


def test_ratio_interval_is_the_geometric_mean_of_paired_ratios():
    rng = np.random.default_rng(4)
    b = rng.uniform(1.0, 2.0, 20)
    a = b * np.exp(rng.normal(-0.3, 0.1, 20))
    ci = stats.ratio_interval(a, b)
    logs = np.log(a / b)
    low, high = sps.t.interval(0.95, 19, loc=logs.mean(), scale=sps.sem(logs))
    assert ci.value == pytest.approx(math.exp(logs.mean()))
    assert (ci.low, ci.high) == (pytest.approx(math.exp(low)), pytest.approx(math.exp(high)))
    assert stats.verdict(ci) == "holds" and stats.verdict(ci, lower_is_claimed=False) == "fails"
    assert stats.verdict(stats.Interval(1.0, 0.9, 1.1, 5)) == "inconclusive"


def test_bad_inputs_name_the_value():
    with pytest.raises(ValueError, match="p must be in"):
        stats.t_quantile(1.5, 3)
    with pytest.raises(ValueError, match="df must be"):
        stats.t_quantile(0.9, 0)
    with pytest.raises(ValueError, match=r"pair 1 is \(1.0, 0.0\)"):
        stats.ratio_interval([1.0, 1.0], [1.0, 0.0])
    with pytest.raises(ValueError, match="equal, nonzero length"):
        stats.ratio_interval([1.0], [1.0, 2.0])
    for level in (0.0, 1.0, -0.5, float("nan")):
        with pytest.raises(ValueError, match="a confidence level must be in"):
            stats.mean_interval([1.0], level)  # a single value too
        with pytest.raises(ValueError, match="a confidence level must be in"):
            stats.ratio_interval([1.0, 2.0], [1.0, 1.0], level)


def test_verdict_within_and_combined_verdict():
    from fuzzyarm.stats import Interval, combined_verdict, verdict_within

    assert verdict_within(Interval(1.0, 0.9, 1.1, 5)) == "holds"
    assert verdict_within(Interval(1.2, 1.11, 1.3, 5)) == "fails"
    assert verdict_within(Interval(1.1, 1.0, 1.2, 5)) == "inconclusive"
    assert verdict_within(Interval(1.4, 1.3, 1.5, 5), limit=1.5) == "holds"
    assert combined_verdict(["holds", "holds"]) == "holds"
    assert combined_verdict(["holds", "fails"]) == "mixed"
    with pytest.raises(ValueError, match="at least one verdict"):
        combined_verdict([])
