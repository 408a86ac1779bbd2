"""Conformance of every registered component with its protocol (Gymnasium's ``check_env`` idea).

A new scene, robot, controller, policy or task registered under a key is picked up here automatically.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import controllers
import robots
import scenes
from lab import policies, tasks
from lab.config.schema import ExperimentConfig
from lab.protocols import Controller, Embodiment, Policy, Scene
from lab.tasks.base import BodySpec
from lab.tasks.config import (
    DrivingTaskConfig,
    ObjectGoalTaskConfig,
    ObjectSearchTaskConfig,
    PointGoalTaskConfig,
    TrackingTaskConfig,
    UavVlnTaskConfig,
    VLNTaskConfig,
)
from lab.types import Command, Family, Frame, Observation, Pose, RobotState, Waypoints
from scenes.driving.config import DrivingSceneConfig
from scenes.empty.config import EmptySceneConfig
from scenes.indoor.config import IndoorSceneConfig
from scenes.outdoor.config import OutdoorSceneConfig

SCENE_CONFIGS = {
    "indoor": IndoorSceneConfig(rooms=3),
    "empty": EmptySceneConfig(size=10.0),
    "outdoor": OutdoorSceneConfig(size=60.0, blocks=2, trees=5, landmarks=1),
    "driving": DrivingSceneConfig(scenario="merge"),
}
TASK_CONFIGS = {
    "point_goal": PointGoalTaskConfig(),
    "object_goal": ObjectGoalTaskConfig(),
    "driving": DrivingTaskConfig(),
    "vln": VLNTaskConfig(),
    "object_search": ObjectSearchTaskConfig(),
    "tracking": TrackingTaskConfig(),
    "uav_vln": UavVlnTaskConfig(),
}


def _section(union_field: str, key: str):
    """The default config section of component ``key`` of an ExperimentConfig field."""
    return ExperimentConfig.model_validate({union_field: {"type": key}}).model_dump()[union_field]


def test_every_scene_key_has_a_conformance_config():
    assert set(scenes.SCENES.keys()) == set(SCENE_CONFIGS)
    assert set(tasks.TASKS.keys()) == set(TASK_CONFIGS)


@pytest.mark.parametrize("key", scenes.SCENES.keys())
def test_scene_conforms(key):
    scene = scenes.make(SCENE_CONFIGS[key], 0)
    try:
        assert isinstance(scene, Scene)
        grid = scene.occupancy
        assert grid.occupied.dtype == bool and grid.resolution > 0
        free = scene.sample_free_point(np.random.default_rng(0), 0.3)
        assert scene.is_free(free, 0.3) and scene.clearance(free) > 0.3
        from lab.types import Camera, Rig

        frames = scene.render(Rig((Camera(width=32, height_px=24),)), Pose(*free))
        assert len(frames) == 1 and isinstance(frames[0], Frame)
        assert frames[0].rgb.shape == (24, 32, 3) and frames[0].rgb.dtype == np.uint8
    finally:
        scene.close()


@pytest.mark.parametrize("key", robots.ROBOTS.keys())
def test_robot_conforms(key):
    scene = scenes.make(EmptySceneConfig(size=10.0), 0)
    try:
        robot = robots.make(ExperimentConfig.model_validate({"robot": {"type": key}}).robot, scene)
        assert isinstance(robot, Embodiment)
        assert isinstance(robot.family, Family) and robot.radius > 0 and len(robot.rig) >= 1
        assert robot.default_controller in controllers.CONTROLLERS
        z0 = 1.0 if robot.family is Family.UAV else 0.0  # flying bodies start in the air
        robot.reset(Pose(1.0, -1.0, z0, 0.3))
        s0 = robot.state()
        assert isinstance(s0, RobotState)
        assert math.hypot(s0.pose.x - 1.0, s0.pose.y + 1.0) < 0.01 and abs(s0.pose.yaw - 0.3) < 0.01
        assert abs(s0.pose.z - z0) < 0.01
        controller = controllers.make(controllers.default_config(robot.default_controller))
        assert isinstance(controller, Controller)
        controller.bind(robot)
        from lab.testing import line

        ref = line(1.0, 0.3, start=s0.pose)
        controller.set_reference(ref)
        for _ in range(round(1.0 * controller.rate_hz)):  # one second of closed loop
            state = robot.state()
            cmd = controller.command(state, ref.sample(state.t))
            assert isinstance(cmd, Command)
            robot.apply(cmd)
            robot.advance(1.0 / controller.rate_hz)
        assert robot.state().t == pytest.approx(1.0, abs=robot.physics_dt)
        moved = robot.state().pose.as_array()[:2] - s0.pose.as_array()[:2]
        assert moved @ np.array([math.cos(0.3), math.sin(0.3)]) > 0.02  # it moved along the reference
        assert robot.failure() is None
    finally:
        scene.close()


def replay_file(tmp_path):
    """A recorded replay of 3 straight plans (the replay policy's required file)."""
    from lab.policies.replay import Recording, write_replay

    plans = np.zeros((3, 8, 4))
    plans[:, :, 0] = np.linspace(0.1, 0.8, 8)
    return write_replay(
        tmp_path / "plans.npz", Recording(plans, np.arange(3) * 0.5, (True, True, False, True), Family.INDOOR)
    )


def _policy_section(key: str, tmp_path) -> dict:
    """The smallest valid section of a policy type (replay needs a recorded file)."""
    return {"type": key, "file": str(replay_file(tmp_path))} if key == "replay" else {"type": key}


@pytest.mark.parametrize("key", policies.POLICIES.keys())
def test_policy_conforms(key, tmp_path):
    scene = scenes.make(IndoorSceneConfig(rooms=2, seed=4), 0)
    try:
        task = tasks.make(PointGoalTaskConfig(), scene, BodySpec(0.25), np.random.default_rng(0))
        section = _policy_section(key, tmp_path)
        pol = policies.make(ExperimentConfig.model_validate({"policy": section}).policy, Family.INDOOR, 0)
        assert isinstance(pol, Policy)
        from lab.types import Camera, Rig

        rig = Rig((Camera(width=32, height_px=32),))
        pol.reset(task.instruction, rig, oracle=task.oracle())
        obs = Observation(0.0, scene.render(rig, task.start), task.instruction, rig, task.start, Family.INDOOR)
        wp = pol.act(obs)
        assert isinstance(wp, Waypoints)
        assert wp.points.shape == (8, 4) and np.isfinite(wp.points).all()
        assert wp.origin == task.start and wp.valid == (True, True, False, True)
    finally:
        scene.close()
