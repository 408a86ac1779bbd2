"""Point goals for flying bodies: 3-D starts and goals in the altitude band, a voxel oracle, the expert's plans."""

from __future__ import annotations

import numpy as np
import pytest

import scenes
from lab import policies, tasks
from lab.policies.config import ExpertPolicyConfig
from lab.tasks.base import BodySpec
from lab.tasks.config import PointGoalTaskConfig
from lab.types import Camera, Family, Observation, Rig
from scenes.indoor.config import IndoorSceneConfig
from scenes.outdoor.config import OutdoorSceneConfig

UAV = BodySpec(0.25, Family.UAV)


@pytest.fixture(scope="module", params=["indoor", "outdoor"])
def scene(request):
    cfg = IndoorSceneConfig(seed=2) if request.param == "indoor" else OutdoorSceneConfig(seed=2, trees=10)
    s = scenes.make(cfg, 0)
    yield s
    s.close()


def test_start_and_goal_in_the_band_and_free(scene):
    band = (1.0, 1.7) if scene.ceiling < 5 else (2.0, 12.0)
    cfg = PointGoalTaskConfig(success_radius=1.0, min_distance=3.0, max_distance=60.0, altitude=band)
    task = tasks.make(cfg, scene, UAV, np.random.default_rng(0))
    assert task.dims == 3
    start = task.where(task.start)
    assert start.shape == (3,) and band[0] - 0.3 <= start[2] <= band[1] + 0.3
    assert band[0] - 0.3 <= task.goal[2] <= band[1] + 0.3
    for p in (start, task.goal):  # above every obstacle within the body's radius
        assert p[2] > scene.obstacle_height(p[:2], UAV.radius) + UAV.radius
    d = task.distance_to_goal(start)
    assert 3.0 <= d <= 60.0
    assert d >= np.linalg.norm(start - task.goal) - 1e-6  # geodesic never shorter than the straight line
    assert task.instruction.startswith("fly to the point")


def test_expert_plans_climb_clear_of_obstacles(scene):
    band = (1.0, 1.7) if scene.ceiling < 5 else (2.0, 12.0)
    cfg = PointGoalTaskConfig(success_radius=1.0, min_distance=3.0, max_distance=60.0, altitude=band)
    task = tasks.make(cfg, scene, UAV, np.random.default_rng(1))
    pol = policies.make(ExpertPolicyConfig(spacing=0.5), Family.UAV, 0)
    rig = Rig((Camera(),))
    pol.reset(task.instruction, rig, oracle=task.oracle())
    wp = pol.act(Observation(0.0, (), task.instruction, rig, task.start, Family.UAV))
    assert wp.valid == (True, True, True, True)
    world = wp.world()
    steps = np.linalg.norm(np.diff(np.vstack([task.where(task.start), world[:, :3]]), axis=0), axis=1)
    assert np.all(steps <= 0.5 + 1e-6)
    assert np.linalg.norm(world[0, :3] - task.where(task.start)) > 0.2  # the first waypoint moves forward
    for p in world:  # every waypoint clears the obstacles below it
        assert p[2] > scene.obstacle_height(p[:2], UAV.radius)
    # the plan makes progress towards the goal
    assert task.distance_to_goal(world[-1, :3]) < task.distance_to_goal(task.where(task.start)) - 1.0
