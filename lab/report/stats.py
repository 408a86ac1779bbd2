"""Confidence intervals of per-cell metrics that respect each metric's range.

What :func:`interval` uses, by metric:

* **Rates** (:data:`RATE_METRICS`: success, oracle success, collided, ... every per-episode 0/1 indicator the
  lab records): the Wilson score interval. A t interval on a rate collapses to zero width at 0 % or 100 % and
  leaves [0, 1]; Wilson keeps a width there and stays inside.
* **Bounded continuous metrics** (a finite end in :data:`METRIC_RANGES`: SPL, nDTW, PDMS and its sub-scores in
  [0, 1]; errors, lengths, times, counts in [0, inf)): a percentile bootstrap interval of the mean,
  :data:`BOOTSTRAP_RESAMPLES` resamples from a fixed seed (the same values give the same interval on every
  call). Every resampled mean lies between the smallest and the largest value, so the interval stays inside
  the metric's range by construction; it is clipped to the declared range as well (rounding). Such metrics
  are skewed and pile up at a bound (SPL at 0 or near 1, an RMSE near 0), where ``mean +- t s / sqrt(n)``
  reports impossible values (SPL 1.76, negative RMSE). At 3 to 5 episodes the percentile bootstrap is
  narrower than the true 95 % interval: read it as a range of the data's plausible means, not a guarantee.
* **Unbounded metrics** (anything not in the table, e.g. a study's own score): the Student-t interval of the
  mean, ``mean +- t_{n-1, 0.975} s / sqrt(n)`` (``s`` the sample standard deviation).

Below :data:`MIN_EPISODES_FOR_INTERVAL` episodes no interval is given (the mean alone): two values say next
to nothing about the spread of a mean. A metric's range is declared in :data:`METRIC_RANGES` (exact names,
or ``fnmatch`` patterns such as ``ol_l2_*``); a caller with its own metric may also pass ``bounds``.
"""

from __future__ import annotations

import fnmatch
import math
from collections.abc import Iterable
from dataclasses import dataclass

import numpy as np

MIN_EPISODES_FOR_INTERVAL = 3
BOOTSTRAP_RESAMPLES = 2000
BOOTSTRAP_SEED = 0
_BOOTSTRAP_CHUNK = 2_000_000  # resampled values held at once (memory bound for large pooled cells)

UNIT = (0.0, 1.0)
NON_NEGATIVE = (0.0, math.inf)
UNBOUNDED = (-math.inf, math.inf)

# Metrics that are per-episode 0/1 indicators: their mean is a rate (lab.runner.episode, lab.tasks.*,
# lab.metrics.driving: DAC, TTC and C are 0 or 1 per episode; NC can be 0.5, so it is a bounded score instead;
# at_fault_collision: NC == 0, as lab.training.evaluate reads it).
RATE_METRICS = frozenset(
    {
        "success",
        "oracle_success",
        "collided",
        "stopped",
        "following_end",
        "goal_seen",
        "dac",
        "ttc",
        "comfort",
        "at_fault_collision",
    }
)

# Declared [lo, hi] of each known metric (SI units, names as in lab.runner.episode); unknown metrics are
# unbounded. Exact names first, then the patterns (keys with ``*``) in order.
METRIC_RANGES: dict[str, tuple[float, float]] = {
    **dict.fromkeys(RATE_METRICS, UNIT),
    # scores and fractions in [0, 1]
    **dict.fromkeys(
        (
            "spl",
            "soft_spl",
            "ndtw",
            "sdtw",
            "tracking_rate",
            "target_visible",
            "explored_fraction",
            "pdms",
            "nc",
            "ep",
            "pred_collision_rate",
            "ol_col_*",
        ),
        UNIT,
    ),
    # errors, lengths, times, counts, latencies: [0, inf)
    **dict.fromkeys(
        (
            "navigation_error",
            "path_length",
            "shortest_path",
            "collisions",
            "collision_steps",
            "track_rmse_pos",
            "track_max_pos",
            "track_rmse_yaw",
            "timing_fallbacks",
            "timing_start_clipped",
            "plans",
            "plan_ms_median",
            "sim_time",
            "wall_time",
            "real_time_factor",
            "render_ms_per_plan",
            "driven_time",
            "target_distance_mean",
            "target_walked",
            "odometry_error_final",
            "odometry_error_max",
            "requests",
            "requests_lost",
            "requests_skipped",
            "policy_latency_ms_*",
            "remote_inference_ms_*",
            "remote_retries",
            "remote_sessions_recreated",
            "pred_collision_plans",
            "pred_checked_plans",
            "pred_min_clearance",
            "comfort_*",  # worst ratio of a comfort quantity to its bound
            "ol_l2_*",
        ),
        NON_NEGATIVE,
    ),
}


def metric_range(metric: str) -> tuple[float, float]:
    """The declared ``(lo, hi)`` of ``metric`` (:data:`METRIC_RANGES`); ``(-inf, inf)`` when unknown."""
    if metric in METRIC_RANGES:
        return METRIC_RANGES[metric]
    for pattern, bounds in METRIC_RANGES.items():
        if "*" in pattern and fnmatch.fnmatchcase(metric, pattern):
            return bounds
    return UNBOUNDED


@dataclass(frozen=True)
class Interval:
    """A mean and its confidence interval (``lo``/``hi`` are NaN when there is none: too few samples)."""

    mean: float
    lo: float
    hi: float
    n: int
    method: str  # "t", "wilson" or "bootstrap"

    @property
    def half_width(self) -> float:
        return 0.5 * (self.hi - self.lo)


def _finite(values: Iterable[float]) -> np.ndarray:
    x = np.asarray([v for v in values if v is not None], dtype=float)
    return x[np.isfinite(x)]


def t_interval(values: Iterable[float], level: float = 0.95) -> Interval:
    """Student-t confidence interval of the mean of ``values`` (NaNs dropped)."""
    from scipy import stats

    x = _finite(values)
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

    x = _finite(values)
    n = len(x)
    if n == 0:
        return Interval(math.nan, math.nan, math.nan, 0, "wilson")
    p = float(x.mean())
    z = float(stats.norm.ppf(0.5 + level / 2))
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return Interval(p, max(0.0, centre - half), min(1.0, centre + half), n, "wilson")


def bootstrap_interval(
    values: Iterable[float],
    level: float = 0.95,
    bounds: tuple[float, float] = UNBOUNDED,
    resamples: int = BOOTSTRAP_RESAMPLES,
    seed: int = BOOTSTRAP_SEED,
) -> Interval:
    """Percentile bootstrap interval of the mean of ``values`` (NaNs dropped), clipped to ``bounds``.

    ``resamples`` means of ``n`` values drawn with replacement (``numpy.random.default_rng(seed)``: the same
    values give the same interval); the interval is their ``(1 - level) / 2`` and ``(1 + level) / 2``
    quantiles, so it lies between the smallest and the largest value.
    """
    x = _finite(values)
    n = len(x)
    if n == 0:
        return Interval(math.nan, math.nan, math.nan, 0, "bootstrap")
    mean = float(x.mean())
    if n < 2:
        return Interval(mean, math.nan, math.nan, n, "bootstrap")
    rng = np.random.default_rng(seed)
    means = np.empty(resamples)
    chunk = max(1, _BOOTSTRAP_CHUNK // n)
    for start in range(0, resamples, chunk):
        k = min(chunk, resamples - start)
        means[start : start + k] = x[rng.integers(0, n, size=(k, n))].mean(axis=1)
    lo, hi = np.quantile(means, [(1 - level) / 2, (1 + level) / 2])
    lo_b, hi_b = bounds
    return Interval(mean, float(np.clip(lo, lo_b, hi_b)), float(np.clip(hi, lo_b, hi_b)), n, "bootstrap")


def interval(
    metric: str, values: Iterable[float], level: float = 0.95, bounds: tuple[float, float] | None = None
) -> Interval:
    """The interval a report uses for ``metric`` (module docstring): Wilson for rates, a bootstrap clipped to
    the range for bounded metrics, Student-t otherwise; the mean alone below
    :data:`MIN_EPISODES_FOR_INTERVAL` values. ``bounds`` overrides the declared :func:`metric_range`."""
    x = _finite(values)
    lo, hi = bounds if bounds is not None else metric_range(metric)
    if metric in RATE_METRICS:
        ci = wilson_interval(x, level)
    elif math.isfinite(lo) or math.isfinite(hi):
        ci = bootstrap_interval(x, level, (lo, hi))
    else:
        ci = t_interval(x, level)
    if ci.n < MIN_EPISODES_FOR_INTERVAL:
        return Interval(ci.mean, math.nan, math.nan, ci.n, ci.method)
    return ci


def format_interval(ci: Interval, scale: float = 1.0, digits: int = 3) -> str:
    """``"0.812 [0.701, 0.923]"``: the scaled mean and its CI; the mean alone without a CI; ``-`` for none."""
    if ci.n == 0:
        return "-"
    m = f"{ci.mean * scale:.{digits}f}"
    if not (math.isfinite(ci.lo) and math.isfinite(ci.hi)):
        return m
    return f"{m} [{ci.lo * scale:.{digits}f}, {ci.hi * scale:.{digits}f}]"
