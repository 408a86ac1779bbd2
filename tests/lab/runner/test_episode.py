"""The closed loop: an easy episode succeeds, runs are deterministic, failures are recorded outcomes."""

from __future__ import annotations

import numpy as np
import pytest

from lab.runner.episode import run_episode
from lab.types import Outcome
from tests.lab.runner.conftest import make_cfg

pytestmark = pytest.mark.episodes  # runs whole episodes, sweeps or studies


def test_easy_point_goal_episode_succeeds(easy_cfg):
    rec = run_episode(easy_cfg, 0)
    m = rec.metrics
    assert rec.outcome == Outcome.SUCCESS, rec.reason
    assert m["success"] == 1.0 and m["oracle_success"] == 1.0
    assert m["navigation_error"] <= 1.0
    assert 0.5 < m["spl"] <= 1.0
    assert m["collisions"] == 0
    assert m["track_rmse_pos"] < 0.10  # the robot follows its timed references to within 10 cm RMS
    assert m["timing_fallbacks"] == 0
    assert m["plans"] >= 2
    ex = rec.arrays["executed"]
    assert ex.shape[1] == 4 and len(ex) == len(rec.arrays["t"])


def test_seeded_run_twice_is_identical(easy_cfg):
    a, b = run_episode(easy_cfg, 0), run_episode(easy_cfg, 0)
    assert a.outcome == b.outcome
    assert np.array_equal(a.arrays["executed"], b.arrays["executed"])
    assert np.array_equal(a.arrays["reference"], b.arrays["reference"])
    timing_free = {k: v for k, v in a.metrics.items() if "time" not in k and "ms" not in k and "factor" not in k}
    assert timing_free == {k: b.metrics[k] for k in timing_free}


def test_blind_policy_failure_is_an_outcome():
    cfg = make_cfg(policy={"type": "constant_velocity"}, runner={"max_time_s": 25, "stuck_time_s": 4})
    rec = run_episode(cfg, 0)
    assert rec.outcome in (Outcome.STUCK, Outcome.TIMEOUT, Outcome.COLLISION)
    assert rec.metrics["success"] == 0.0 and rec.metrics["spl"] == 0.0
    assert rec.reason


def test_collision_ends_episode_when_asked():
    blind = {"type": "constant_velocity"}
    ended = run_episode(make_cfg(policy=blind, runner={"max_time_s": 30, "end_on_collision": True}), 0)
    assert ended.outcome == Outcome.COLLISION, ended.reason
    assert ended.metrics["collisions"] == 1
    # the same drive without the flag keeps pushing against the wall until the stuck test ends it
    pushed = run_episode(make_cfg(policy=blind, runner={"max_time_s": 30, "end_on_collision": False}), 0)
    assert pushed.outcome == Outcome.STUCK
    assert pushed.metrics["sim_time"] > ended.metrics["sim_time"]
    assert pushed.metrics["collision_steps"] > ended.metrics["collision_steps"]


def test_missing_object_is_a_setup_outcome():
    cfg = make_cfg(task={"type": "object_goal", "target": "golden unicorn"})
    rec = run_episode(cfg, 0)
    assert rec.outcome == Outcome.SETUP_FAILED
    assert "golden unicorn" in rec.reason


def test_uav_flies_to_an_indoor_point():
    cfg = make_cfg(
        robot={"type": "uav"},
        policy={"type": "expert", "spacing": 0.4},
        task={"type": "point_goal", "min_distance": 2.5, "max_distance": 6.0, "altitude": [1.0, 1.6]},
    )
    rec = run_episode(cfg, 0)
    assert rec.outcome == Outcome.SUCCESS, rec.reason
    assert rec.arrays["executed"].shape[1] == 4
    assert rec.metrics["navigation_error"] <= 1.0
    assert rec.metrics["track_rmse_pos"] < 0.15  # 3-D tracking error of the SE(3) controller
    assert np.all(rec.arrays["executed"][:, 2] > 0.5)  # it never came down


def test_uav_flying_blind_into_a_wall_crashes():
    cfg = make_cfg(
        robot={"type": "uav"},
        policy={"type": "constant_velocity", "spacing": 1.0},
        task={"type": "point_goal", "min_distance": 2.5, "max_distance": 6.0, "altitude": [1.0, 1.6]},
        runner={"max_time_s": 30},
    )
    rec = run_episode(cfg, 0)
    assert rec.outcome == Outcome.CRASHED, (rec.outcome, rec.reason)
    assert rec.reason
    assert rec.metrics["success"] == 0.0
