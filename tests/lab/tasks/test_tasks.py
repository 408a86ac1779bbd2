"""Point-goal and object-goal tasks on a generated apartment: goals, starts, instructions, oracles."""

from __future__ import annotations

import math

import numpy as np
import pytest

import scenes
from lab import tasks
from lab.config.schema import IndoorSceneConfig, ObjectGoalTaskConfig, PointGoalTaskConfig
from lab.tasks.base import BodySpec, TaskSetupError

RADIUS = BodySpec(0.25)  # a wheeled-robot-sized disc


@pytest.fixture(scope="module")
def scene():
    s = scenes.make(IndoorSceneConfig(seed=5), 0)
    yield s
    s.close()


def test_object_goal_named_target(scene):
    label = scene.objects[0].label
    task = tasks.make(ObjectGoalTaskConfig(target=label, min_distance=2.0), scene, RADIUS, np.random.default_rng(0))
    assert task.instruction == f"go to the {label}"
    assert all(o.label == label for o in task.targets)
    d0 = task.distance_to_goal(task.start.xy)
    assert math.isfinite(d0) and d0 >= 2.0
    # the expert's path ends inside the success region, and the oracle's shortest length is d0 - radius
    end = task.oracle().path(task.start.xy)[-1]
    assert task.in_goal(end)
    assert task.oracle().shortest_path_length(task.start.xy) == pytest.approx(d0 - 1.0)
    # a point on the footprint's edge is within the radius; the start is not
    assert not task.in_goal(task.start.xy)


def test_object_goal_random_target_is_seeded(scene):
    a = tasks.make(ObjectGoalTaskConfig(), scene, RADIUS, np.random.default_rng(3))
    b = tasks.make(ObjectGoalTaskConfig(), scene, RADIUS, np.random.default_rng(3))
    assert a.instruction == b.instruction and a.start == b.start


def test_unknown_object_raises_setup_error(scene):
    with pytest.raises(TaskSetupError, match="no 'golden unicorn'"):
        tasks.make(ObjectGoalTaskConfig(target="golden unicorn"), scene, RADIUS, np.random.default_rng(0))


def test_point_goal_distance_band_and_instruction(scene):
    cfg = PointGoalTaskConfig(min_distance=3.0, max_distance=8.0)
    task = tasks.make(cfg, scene, RADIUS, np.random.default_rng(1))
    d = task.distance_to_goal(task.start.xy)
    assert 3.0 <= d <= 8.0
    assert task.distance_to_goal(task.goal) == pytest.approx(0.0, abs=0.06)
    assert task.instruction.startswith("go to the point")
    # the instruction states the goal in the start frame
    fwd, left = (float(v) for v in task.instruction.split()[4:9:4])
    c, s = math.cos(task.start.yaw), math.sin(task.start.yaw)
    gx = task.start.x + c * fwd - s * left
    gy = task.start.y + s * fwd + c * left
    assert math.hypot(gx - task.goal[0], gy - task.goal[1]) < 0.1
