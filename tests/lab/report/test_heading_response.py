"""The heading response of driving plans: the slope of the plan's lateral offset on the car's heading."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from lab.report.heading_response import heading_response, plan_offsets

ROOT = Path(__file__).resolve().parents[3]


def _episode(headings: np.ndarray, gain: float, ahead: float = 80.0) -> dict[str, np.ndarray]:
    """Plans taken at t = 0, 1, ...: the car at (10 t, 2) with the given yaw; the last waypoint ``ahead`` m along
    the car's heading and ``gain * heading`` m to its left."""
    n = len(headings)
    t = np.arange(n, dtype=float)
    executed = np.stack([10 * t, np.full(n, 2.0), np.zeros(n), headings], axis=1)
    plans = np.zeros((n, 8, 4))
    for i, h in enumerate(headings):
        fwd, left = np.array([np.cos(h), np.sin(h)]), np.array([-np.sin(h), np.cos(h)])
        plans[i, -1, :2] = executed[i, :2] + ahead * fwd + gain * h * left
    return {"plans": plans, "executed": executed, "t": t, "request_t_obs": t}


def test_a_plan_that_steers_back_has_the_gain_as_its_slope():
    rng = np.random.default_rng(0)
    episodes = [_episode(rng.uniform(-0.1, 0.1, 20), gain=-30.0) for _ in range(3)]
    r = heading_response(episodes)
    assert r.plans == 60
    assert r.slope == pytest.approx(-30.0, abs=1e-6)
    assert r.correlation == pytest.approx(-1.0, abs=1e-9)


def test_plans_straight_ahead_have_slope_zero_and_the_offsets_are_in_the_car_frame():
    e = _episode(np.array([0.3, -0.2, 0.0, 0.1]), gain=0.0)
    heading, lateral = plan_offsets(e)
    np.testing.assert_allclose(heading, [0.3, -0.2, 0.0, 0.1])
    np.testing.assert_allclose(lateral, 0.0, atol=1e-9)  # 80 m ahead along a rotated heading: no lateral offset
    assert heading_response([e]).slope == pytest.approx(0.0, abs=1e-9)


def test_headings_wrap_and_too_few_plans_give_nan():
    heading, _ = plan_offsets(_episode(np.array([2 * np.pi + 0.05]), gain=0.0))
    assert heading[0] == pytest.approx(0.05)
    assert np.isnan(heading_response([_episode(np.array([0.1, 0.2]), gain=-5.0)]).slope)
    assert np.isnan(heading_response([_episode(np.zeros(5), gain=-5.0)]).slope)  # a heading that never varies
    e = _episode(np.array([0.1, 0.2, 0.3, 0.4]), gain=-5.0)
    e["plans"][1, -1, 0] = np.nan  # a non-finite plan is left out
    assert heading_response([e]).plans == 3


def test_the_script_refuses_a_directory_without_results_in_one_line(tmp_path):
    out = subprocess.run(
        [sys.executable, str(ROOT / "scripts" / "heading_response.py"), str(tmp_path / "none")],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert out.returncode == 2 and out.stdout == ""
    assert out.stderr.strip().count("\n") == 0 and "no results.db" in out.stderr
    assert not (tmp_path / "none").exists()  # nothing is created
