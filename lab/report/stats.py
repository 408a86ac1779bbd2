"""Confidence intervals of per-cell metrics: Student-t for means, Wilson score for rates.

Rates (success, oracle success, collision rate, ...) are means of 0/1 outcomes; a t interval on them collapses
to zero width at 0 % or 100 % and leaves [0, 1], so they get the Wilson score interval instead. Every other
metric gets the t interval of its mean, ``mean +- t_{n-1, 0.975} s / sqrt(n)`` (``s`` the sample standard
deviation), which needs no distributional assumption beyond a roughly normal mean at these sample sizes.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass

import numpy as np

# Metrics that are per-episode 0/1 indicators: their mean is a rate.
RATE_METRICS = frozenset({"success", "oracle_success", "collided", "stopped"})


@dataclass(frozen=True)
class Interval:
    """A mean and its confidence interval (``lo``/``hi`` are NaN with fewer than 2 samples)."""

    mean: float
    lo: float
    hi: float
    n: int
    method: str  # "t" or "wilson"

    @property
    def half_width(self) -> float:
        return 0.5 * (self.hi - self.lo)


def t_interval(values: Iterable[float], level: float = 0.95) -> Interval:
    """Student-t confidence interval of the mean of ``values`` (NaNs dropped)."""
    from scipy import stats

    x = np.asarray([v for v in values if v is not None], dtype=float)
    x = x[np.isfinite(x)]
    n = len(x)
    if n == 0:
        return Interval(math.nan, math.nan, math.nan, 0, "t")
    mean = float(x.mean())
    if n < 2:
        return Interval(mean, math.nan, math.nan, n, "t")
    half = float(stats.t.ppf(0.5 + level / 2, n - 1) * x.std(ddof=1) / math.sqrt(n))
    return Interval(mean, mean - half, mean + half, n, "t")


def wilson_interval(values: Iterable[float], level: float = 0.95) -> Interval:
    """Wilson score interval of a rate from 0/1 ``values`` (Wilson 1927)."""
    from scipy import stats

    x = np.asarray([v for v in values if v is not None], dtype=float)
    x = x[np.isfinite(x)]
    n = len(x)
    if n == 0:
        return Interval(math.nan, math.nan, math.nan, 0, "wilson")
    p = float(x.mean())
    z = float(stats.norm.ppf(0.5 + level / 2))
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return Interval(p, max(0.0, centre - half), min(1.0, centre + half), n, "wilson")


def interval(metric: str, values: Iterable[float], level: float = 0.95) -> Interval:
    """The interval a report uses for ``metric``: Wilson for rates, t otherwise."""
    return wilson_interval(values, level) if metric in RATE_METRICS else t_interval(values, level)


def format_interval(ci: Interval, scale: float = 1.0, digits: int = 3) -> str:
    """``"0.812 [0.701, 0.923]"``: the scaled mean and its CI; the mean alone below 2 samples; ``-`` for none."""
    if ci.n == 0:
        return "-"
    m = f"{ci.mean * scale:.{digits}f}"
    if not (math.isfinite(ci.lo) and math.isfinite(ci.hi)):
        return m
    return f"{m} [{ci.lo * scale:.{digits}f}, {ci.hi * scale:.{digits}f}]"
