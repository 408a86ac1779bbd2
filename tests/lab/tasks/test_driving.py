"""The driving task in the closed loop: the expert on the LQR drives highway-env's merge, scored open-loop and
PDM-style; failures (leaving the road) are outcomes; runs are deterministic per seed."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import scenes
from lab import tasks
from lab.config import validate
from lab.runner.episode import run_episode
from lab.tasks.base import BodySpec, TaskSetupError
from lab.tasks.config import DrivingTaskConfig
from lab.types import Family, Outcome
from scenes.empty.config import EmptySceneConfig

pytestmark = pytest.mark.episodes  # runs whole episodes, sweeps or studies

MERGE = {
    "name": "merge",
    "seed": 1,
    "scene": {"type": "driving", "scenario": "merge", "duration": 5.0, "mirror": False},
    "robot": {"type": "car", "image_size": [32, 18]},
    "controller": {"type": "lqr"},
    "policy": {"type": "expert"},
    "task": {"type": "driving"},
    "runner": {"policy_hz": 2, "max_time_s": 10},
    "output": {"plot": False},
}


def _cfg(**changes):
    raw = {k: (dict(v) if isinstance(v, dict) else v) for k, v in MERGE.items()}
    for key, value in changes.items():
        raw[key] = {**raw[key], **value} if isinstance(value, dict) else value
    return validate(raw)


def test_expert_drives_the_merge_for_its_duration():
    rec = run_episode(_cfg(), 0)
    m = rec.metrics
    assert rec.outcome == Outcome.SUCCESS and m["sim_time"] == pytest.approx(5.0)
    assert m["nc"] == 1.0 and m["dac"] == 1.0 and m["ttc"] == 1.0 and m["comfort"] == 1.0
    assert m["ep"] > 0.95 and m["pdms"] > 0.95  # the expert keeps to its own plans
    assert m["ol_l2_1s"] < 1e-9 and m["ol_l2_3s"] < 1e-9 and m["ol_col_avg"] == 0.0  # the expert against itself
    assert m["plans"] == 10 and m["track_rmse_pos"] < 0.1  # LQR on the timed plans: within 10 cm
    assert m["mean_speed"] > 20.0  # [m/s] merging at highway speed


def test_driving_episodes_are_deterministic_per_seed():
    a, b = run_episode(_cfg(), 3), run_episode(_cfg(), 3)
    assert np.array_equal(a.arrays["executed"], b.arrays["executed"])
    same = {k: v for k, v in a.metrics.items() if "time" not in k and "ms" not in k and "factor" not in k}
    assert same == {k: b.metrics[k] for k in same}


def test_leaving_the_road_is_an_outcome_not_a_crash():
    rec = run_episode(_cfg(policy={"type": "random"}), 0)  # random plans reach 15 m sideways within 4 s
    assert rec.outcome in (Outcome.OFF_ROAD, Outcome.COLLISION), rec.reason
    assert rec.metrics["success"] == 0.0 and rec.metrics["pdms"] < 0.5
    if rec.outcome == Outcome.OFF_ROAD:
        assert rec.metrics["dac"] == 0.0 and "road" in rec.reason


def test_the_task_needs_a_driving_scene():
    scene = scenes.make(EmptySceneConfig(size=10.0), 0)
    try:
        with pytest.raises(TaskSetupError, match="driving scene"):
            tasks.make(DrivingTaskConfig(), scene, BodySpec(2.7, Family.CAR), np.random.default_rng(0))
    finally:
        scene.close()


@pytest.mark.slow
def test_expert_on_lqr_drives_the_highway_without_collisions():
    """Three 30 s episodes of the shipped highway experiment (30 vehicles): no collision, high PDMS."""
    from lab.config import load_experiment

    path = Path(__file__).resolve().parents[3] / "experiments" / "driving_highway.yaml"
    cfg = load_experiment(path, ["scene.mirror=false", "output.plot=false"])
    for index in range(3):
        rec = run_episode(cfg, index)
        assert rec.outcome == Outcome.SUCCESS, rec.reason
        assert rec.metrics["nc"] == 1.0 and rec.metrics["dac"] == 1.0 and rec.metrics["pdms"] > 0.9
