"""A body whose state goes non-finite ends its episode as an outcome, never as a traceback."""

from __future__ import annotations

import math

import pytest

from lab.config import validate
from lab.runner.episode import run_episode
from lab.types import Outcome
from robots.uav.config import WindConfig

pytestmark = pytest.mark.episodes  # runs whole episodes, sweeps or studies

UAV = {
    "seed": 1,
    "scene": {"type": "indoor", "rooms": 1, "size": [6.0, 5.0], "furniture_per_room": 1, "seed": 3},
    "robot": {"type": "uav"},
    "task": {"type": "point_goal", "min_distance": 1.5, "max_distance": 4.0},
    "runner": {"max_time_s": 4},
}


def test_a_nan_wind_past_validation_ends_as_crashed_with_finite_metrics():
    cfg = validate(UAV)
    # The schema refuses a NaN wind; code that builds configs without validation can still make one.
    wind = WindConfig.model_construct(velocity=(math.nan, 0.0, 0.0), gust_std=0.0, gust_tau=2.0, drag=0.1)
    cfg = cfg.model_copy(update={"robot": cfg.robot.model_copy(update={"wind": wind})})
    rec = run_episode(cfg, 0)
    assert rec.outcome == Outcome.CRASHED
    assert "non-finite" in rec.reason
    assert math.isfinite(rec.metrics["navigation_error"]) and math.isfinite(rec.metrics["path_length"])
    assert rec.metrics["sim_time"] < 0.1  # the first control step already diverged
