"""Confidence intervals against hand-computed values."""

from __future__ import annotations

import math

import pytest

from lab.report.stats import format_interval, interval, t_interval, wilson_interval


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
    assert interval("success", [1.0, 0.0]).method == "wilson" and interval("spl", [1.0, 0.0]).method == "t"
    assert format_interval(ci, 100.0, 0) == "80 [49, 94]"
