"""Confidence intervals against hand-computed values, and the ranges they must respect."""

from __future__ import annotations

import math

import pytest

from lab.report.stats import (
    METRIC_RANGES,
    RATE_METRICS,
    bootstrap_interval,
    format_interval,
    interval,
    metric_range,
    t_interval,
    wilson_interval,
)


def test_t_interval_matches_the_textbook_formula():
    ci = t_interval([1.0, 2.0, 3.0, 4.0])
    # mean 2.5, s = 1.2910, t(0.975, 3) = 3.1824: half width 3.1824 * 1.2910 / 2 = 2.0542
    assert ci.mean == 2.5 and ci.n == 4 and ci.method == "t"
    assert ci.half_width == pytest.approx(2.05426, abs=1e-4)
    one = t_interval([0.7])
    assert one.mean == 0.7 and math.isnan(one.lo) and format_interval(one) == "0.700"
    assert format_interval(t_interval([])) == "-"


def test_wilson_interval_for_rates():
    ci = wilson_interval([1.0] * 8 + [0.0] * 2)
    # p = 0.8, n = 10, z = 1.96: Wilson (0.4902, 0.9433)
    assert ci.mean == pytest.approx(0.8) and ci.lo == pytest.approx(0.4902, abs=1e-4)
    assert ci.hi == pytest.approx(0.9433, abs=1e-4)
    full = wilson_interval([1.0, 1.0])  # stays inside [0, 1] and keeps a width at 100 %
    assert full.hi == 1.0 and full.lo == pytest.approx(0.3424, abs=1e-4)
    assert format_interval(ci, 100.0, 0) == "80 [49, 94]"


def test_wilson_at_zero_successes_keeps_a_width():
    # p = 0, n = 10: centre = hi / 2 = (z^2 / 20) / (1 + z^2 / 10) = 0.1388, so hi = 0.2775 (a t interval: [0, 0])
    ci = interval("success", [0.0] * 10)
    assert ci.method == "wilson" and ci.mean == 0.0 and ci.lo == 0.0
    assert ci.hi == pytest.approx(0.2775, abs=1e-3)
    assert format_interval(ci, 100.0, 0) == "0 [0, 28]"


def test_every_0_1_metric_the_lab_records_is_a_rate():
    # lab.runner.episode (success, oracle_success, collided, stopped), lab.tasks.tracking (following_end),
    # lab.tasks.object_search (goal_seen), lab.metrics.driving (DAC, TTC, C are 0 or 1; NC can be 0.5)
    assert {"success", "oracle_success", "collided", "stopped", "following_end", "goal_seen"} <= RATE_METRICS
    assert {"dac", "ttc", "comfort"} <= RATE_METRICS and "nc" not in RATE_METRICS
    for metric in ("success", "collided", "goal_seen"):
        assert interval(metric, [1.0, 0.0, 1.0]).method == "wilson"


def test_declared_ranges():
    assert metric_range("spl") == (0.0, 1.0) and metric_range("pdms") == (0.0, 1.0) and metric_range("nc") == (0, 1)
    assert metric_range("track_rmse_pos") == (0.0, math.inf) and metric_range("sim_time") == (0.0, math.inf)
    assert metric_range("ol_l2_2s") == (0.0, math.inf) and metric_range("ol_col_avg") == (0.0, 1.0)  # patterns
    assert metric_range("comfort_jerk") == (0.0, math.inf) and metric_range("comfort") == (0.0, 1.0)
    assert metric_range("policy_latency_ms_p99") == (0.0, math.inf)
    assert metric_range("a_study_score") == (-math.inf, math.inf)  # unknown: unbounded, Student-t
    assert interval("a_study_score", [1.0, 2.0, 3.0]).method == "t"
    assert all(lo < hi for lo, hi in METRIC_RANGES.values())


def test_fewer_than_three_episodes_give_the_mean_alone():
    ci = interval("spl", [0.9, 1.0])  # Student-t gave 0.950 [0.315, 1.585]
    assert ci.n == 2 and ci.mean == pytest.approx(0.95) and math.isnan(ci.lo) and math.isnan(ci.hi)
    assert format_interval(ci) == "0.950"
    assert format_interval(interval("success", [1.0, 1.0]), 100.0, 0) == "100"
    assert format_interval(interval("track_rmse_pos", [0.004, 0.002]), 100.0, 1) == "0.3"
    assert format_interval(interval("a_study_score", [1.0, 2.0])) == "1.500"
    assert math.isfinite(interval("spl", [0.9, 1.0, 0.8]).lo)


def test_bounded_metric_interval_stays_inside_0_1():
    x = [0.0, 0.0, 1.0, 1.0, 0.98]
    t = t_interval(x)
    assert t.lo == pytest.approx(-0.0796, abs=1e-4) and t.hi == pytest.approx(1.2716, abs=1e-4)  # leaves [0, 1]
    ci = interval("spl", x)
    assert ci.method == "bootstrap" and ci.n == 5 and ci.mean == pytest.approx(0.596)
    assert 0.0 <= ci.lo < ci.mean < ci.hi <= 1.0
    # percentiles of 2000 resampled means: about [0.196, 0.996] (exact numbers depend on numpy's generator)
    assert ci.lo == pytest.approx(0.196, abs=0.05) and ci.hi == pytest.approx(0.996, abs=0.01)
    for metric in ("ndtw", "pdms", "tracking_rate"):
        other = interval(metric, x)
        assert other.lo >= 0.0 and other.hi <= 1.0
    all_one = interval("spl", [1.0, 1.0, 1.0, 1.0])
    assert (all_one.lo, all_one.hi) == (1.0, 1.0)


def test_non_negative_metric_interval_never_below_zero():
    rmse = [0.002, 0.003, 0.004, 0.05, 0.003]  # [m]: one bad episode
    assert t_interval(rmse).lo == pytest.approx(-0.0137, abs=1e-4)
    ci = interval("track_rmse_pos", rmse)
    assert ci.method == "bootstrap" and ci.lo >= 0.0 and ci.lo >= min(rmse) and ci.hi <= max(rmse)
    assert ci.lo == pytest.approx(0.0026, abs=5e-4) and ci.hi == pytest.approx(0.0312, abs=5e-3)
    for metric in ("sim_time", "navigation_error", "collisions", "path_length"):
        assert interval(metric, [0.0, 0.0, 0.0, 40.0]).lo >= 0.0


def test_bootstrap_is_deterministic():
    x = [0.31, 0.92, 0.0, 0.77, 0.64, 0.05]
    a, b = interval("spl", x), interval("spl", list(x))
    assert a == b and (a.lo, a.hi) == (b.lo, b.hi)
    assert bootstrap_interval(x, bounds=(0.0, 1.0)) == bootstrap_interval(x, bounds=(0.0, 1.0))
    assert bootstrap_interval(x, seed=1) != bootstrap_interval(x, seed=2)  # the seed is what fixes it
    # a large pooled cell is resampled in chunks, still deterministically
    big = [i % 7 / 7 for i in range(5000)]
    assert interval("spl", big) == interval("spl", big)
