"""Confidence intervals for the experiment's comparisons (no SciPy needed at run time).

* :func:`t_quantile`: the Student-t quantile, by bisection on the t distribution function
  written with the regularized incomplete beta function (continued fraction, modified Lentz).
  Checked against ``scipy.stats.t.ppf`` in the tests.
* :func:`mean_interval`: the mean of a sample with its two-sided Student-t interval.
* :func:`ratio_interval`: paired comparison of two positive metrics on the same cases
  (the same noise draw for both controllers): the geometric mean of the ratios a_k / b_k
  with the interval exp(mean(log r) +- t s / sqrt(n)). A ratio below 1 means ``a`` is lower.
* :func:`verdict`: "holds" when the whole interval is on the claimed side of 1, "fails"
  when it is wholly on the other side, else "inconclusive".
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence

__all__ = [
    "t_quantile",
    "Interval",
    "mean_interval",
    "ratio_interval",
    "verdict",
    "verdict_within",
    "combined_verdict",
]


def _betacf(a: float, b: float, x: float) -> float:
    """Continued fraction of the incomplete beta function (modified Lentz)."""
    tiny, eps = 1e-300, 1e-15
    qab, qap, qam = a + b, a + 1.0, a - 1.0
    c, d = 1.0, 1.0 - qab * x / qap
    d = 1.0 / (d if abs(d) > tiny else tiny)
    h = d
    for m in range(1, 500):
        m2 = 2 * m
        for num in (
            m * (b - m) * x / ((qam + m2) * (a + m2)),
            -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2)),
        ):
            d = 1.0 + num * d
            d = 1.0 / (d if abs(d) > tiny else tiny)
            c = 1.0 + num / c
            c = c if abs(c) > tiny else tiny
            h *= d * c
        if abs(d * c - 1.0) < eps:
            break
    return h


def _betainc(a: float, b: float, x: float) -> float:
    """Regularized incomplete beta I_x(a, b)."""
    if x <= 0.0:
        return 0.0
    if x >= 1.0:
        return 1.0
    ln = math.lgamma(a + b) - math.lgamma(a) - math.lgamma(b) + a * math.log(x) + b * math.log1p(-x)
    if x < (a + 1.0) / (a + b + 2.0):
        return math.exp(ln) * _betacf(a, b, x) / a
    return 1.0 - math.exp(ln) * _betacf(b, a, 1.0 - x) / b


def _t_cdf(t: float, df: float) -> float:
    tail = 0.5 * _betainc(0.5 * df, 0.5, df / (df + t * t))
    return 1.0 - tail if t >= 0 else tail


def t_quantile(p: float, df: float) -> float:
    """The p-quantile of Student's t with ``df`` degrees of freedom.

    Bisection on the distribution function (the regularized incomplete beta function, see
    the module documentation), to a relative width of 1e-13.

    Parameters
    ----------
    p : float
        Probability, in (0, 1).
    df : float
        Degrees of freedom, finite and > 0 (need not be an integer).

    Returns
    -------
    float
        The t such that P(T <= t) = p; exactly ``0.0`` for ``p == 0.5``.

    Raises
    ------
    ValueError
        If ``p`` is not in (0, 1) or ``df`` is not finite and > 0.
    """
    if not (0.0 < p < 1.0):
        raise ValueError(f"p must be in (0, 1), got {p}")
    if not (df > 0 and math.isfinite(df)):
        raise ValueError(f"df must be positive and finite, got {df}")
    if p == 0.5:
        return 0.0
    lo, hi = -1.0, 1.0
    while _t_cdf(lo, df) > p:
        lo *= 2.0
    while _t_cdf(hi, df) < p:
        hi *= 2.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if _t_cdf(mid, df) < p:
            lo = mid
        else:
            hi = mid
        if hi - lo <= 1e-13 * max(1.0, abs(mid)):
            break
    return 0.5 * (lo + hi)


@dataclasses.dataclass(frozen=True)
class Interval:
    """An estimate with its two-sided interval (``low == high == value`` for n = 1).

    Parameters
    ----------
    value : float
        The estimate (a mean, or a geometric mean of ratios).
    low, high : float
        The interval's lower and upper ends.
    n : int
        Sample size.
    level : float, optional
        Confidence level of the interval. Default: ``0.95``.
    """

    value: float
    low: float
    high: float
    n: int
    level: float = 0.95

    def to_dict(self) -> dict:
        """The interval as a plain dict.

        Returns
        -------
        dict
            ``{"value", "low", "high", "n", "level"}``.
        """
        return dataclasses.asdict(self)


def _check_level(level: float) -> None:
    if not (isinstance(level, (int, float)) and 0.0 < level < 1.0):
        raise ValueError(f"level is {level!r}; a confidence level must be in (0, 1)")


def mean_interval(x: Sequence[float], level: float = 0.95) -> Interval:
    """Mean of ``x`` with its two-sided Student-t interval (n - 1 degrees of freedom).

    The half-width is ``t_(0.5 + level/2, n-1) s / sqrt(n)``, ``s`` the sample standard
    deviation (``n - 1`` in its denominator). The sums are exact (``math.fsum``).

    Parameters
    ----------
    x : array_like
        The sample: a 1-D sequence of at least one number.
    level : float, optional
        Confidence level, in (0, 1). Default: ``0.95``.

    Returns
    -------
    fuzzyarm.stats.Interval
        The mean with its interval; for a single value ``low == high == value`` and ``n = 1``.

    Raises
    ------
    ValueError
        If ``x`` is empty, or ``level`` is not in (0, 1).
    """
    xs = [float(v) for v in x]
    n = len(xs)
    _check_level(level)
    if n == 0:
        raise ValueError("mean_interval needs at least one value")
    mean = math.fsum(xs) / n
    if n == 1:
        return Interval(mean, mean, mean, 1, level)
    sd = math.sqrt(math.fsum((v - mean) ** 2 for v in xs) / (n - 1))
    half = t_quantile(0.5 + level / 2.0, n - 1) * sd / math.sqrt(n)
    return Interval(mean, mean - half, mean + half, n, level)


def ratio_interval(a: Sequence[float], b: Sequence[float], level: float = 0.95) -> Interval:
    """Geometric mean of the paired ratios a_k / b_k with its interval.

    The Student-t interval of the mean of log(a_k / b_k) (:func:`mean_interval`), mapped back
    by exp: ``exp(mean(log r) +- t s / sqrt(n))`` (see the module documentation). A ratio
    below 1 means ``a`` is lower.

    Parameters
    ----------
    a, b : array_like
        The paired samples, 1-D sequences of equal, nonzero length (``a[k]`` and ``b[k]`` on the
        same case) of positive finite numbers.
    level : float, optional
        Confidence level, in (0, 1). Default: ``0.95``.

    Returns
    -------
    fuzzyarm.stats.Interval
        The geometric mean of the ratios with its interval, ``n`` the number of pairs.

    Raises
    ------
    ValueError
        If the samples differ in length or are empty, a value is not positive and finite
        (the message names the pair), or ``level`` is not in (0, 1).
    """
    _check_level(level)
    if len(a) != len(b) or not len(a):
        raise ValueError(
            f"ratio_interval needs two samples of equal, nonzero length, got {len(a)} and {len(b)}"
        )
    logs = []
    for k, (x, y) in enumerate(zip(a, b)):
        if not (x > 0 and y > 0 and math.isfinite(x) and math.isfinite(y)):
            raise ValueError(f"ratio_interval needs positive finite values; pair {k} is ({x}, {y})")
        logs.append(math.log(x / y))
    m = mean_interval(logs, level)
    return Interval(math.exp(m.value), math.exp(m.low), math.exp(m.high), m.n, level)


def verdict(ratio: Interval, lower_is_claimed: bool = True) -> str:
    """The verdict on a claim that a ratio is below 1 (or above 1).

    Parameters
    ----------
    ratio : fuzzyarm.stats.Interval
        A ratio with its interval, e.g. from :func:`ratio_interval`.
    lower_is_claimed : bool, optional
        ``True``: the claim is that the ratio is below 1; ``False``: above 1. Default: ``True``.

    Returns
    -------
    str
        ``"holds"`` when the whole interval is strictly on the claimed side of 1, ``"fails"``
        when it is strictly on the other side, else ``"inconclusive"``.
    """
    below, above = ratio.high < 1.0, ratio.low > 1.0
    if lower_is_claimed:
        return "holds" if below else "fails" if above else "inconclusive"
    return "holds" if above else "fails" if below else "inconclusive"


def verdict_within(ratio: Interval, limit: float = 1.1) -> str:
    """The verdict on a claim that ``a`` does as well as ``b`` (within ``limit`` of it, or better).

    Parameters
    ----------
    ratio : fuzzyarm.stats.Interval
        The ratio a / b with its interval (lower is better).
    limit : float, optional
        How far above 1 still counts as "as well". Default: ``1.1`` (within 10 %).

    Returns
    -------
    str
        ``"holds"`` when the whole interval is at or below ``limit``, ``"fails"`` when it is
        wholly above it, else ``"inconclusive"``.
    """
    return "holds" if ratio.high <= limit else "fails" if ratio.low > limit else "inconclusive"


def combined_verdict(verdicts: Sequence[str]) -> str:
    """One verdict for a claim tested in several conditions: theirs when they agree, else ``"mixed"``.

    Parameters
    ----------
    verdicts : collections.abc.Sequence of str
        The verdict in each condition, at least one.

    Returns
    -------
    str
        The common verdict, or ``"mixed"``.

    Raises
    ------
    ValueError
        If ``verdicts`` is empty.
    """
    if not verdicts:
        raise ValueError("combined_verdict needs at least one verdict")
    return verdicts[0] if len(set(verdicts)) == 1 else "mixed"
