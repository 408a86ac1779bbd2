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
from lab.tasks.config import PointGoalTaskConfig
from lab.types import Command, Family, Frame, Observation, Outcome, Pose, RobotState, Waypoints
from scenes.empty.config import EmptySceneConfig
from scenes.indoor.config import IndoorSceneConfig

# Smaller worlds than the defaults where building one is slow; every other scene runs its defaults.
SMALL = {
    "indoor": {"rooms": 3},
    "empty": {"size": 10.0},
    "outdoor": {"size": 60.0, "blocks": 2, "trees": 5, "landmarks": 1, "ceiling": 60.0},
}


def _scene_config(key: str):
    return scenes.SCENES.config(key)(**SMALL.get(key, {}))


def test_every_config_declares_what_it_runs_with():
    """Controllers name the bodies they drive, tasks the scenes and bodies they run with: all registered."""
    for key in controllers.CONTROLLERS.keys():  # noqa: SIM118 (a Registry)
        assert set(controllers.CONTROLLERS.config(key).bodies) <= set(robots.ROBOTS.keys()), key
    for key in tasks.TASKS.keys():  # noqa: SIM118
        cfg = tasks.TASKS.config(key)
        assert cfg.scenes and set(cfg.scenes) <= set(scenes.SCENES.keys()), key
        assert cfg.bodies and set(cfg.bodies) <= set(robots.ROBOTS.keys()), key


@pytest.mark.parametrize("key", scenes.SCENES.keys())
def test_scene_conforms(key):
    scene = scenes.make(_scene_config(key), 0)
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


@pytest.mark.episodes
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


def _drive(robot, controller, seconds: float, heading: float) -> np.ndarray:
    """Track a straight line along ``heading`` for ``seconds``; the body's xy displacement [m]."""
    from lab.testing import line

    s0 = robot.state()
    controller.bind(robot)
    ref = line(1.0, 0.3, start=s0.pose)
    controller.set_reference(ref)
    for _ in range(round(seconds * controller.rate_hz)):
        state = robot.state()
        cmd = controller.command(state, ref.sample(state.t))
        assert isinstance(cmd, Command)
        robot.apply(cmd)
        robot.advance(1.0 / controller.rate_hz)
    return robot.state().pose.as_array()[:2] - s0.pose.as_array()[:2]


@pytest.mark.episodes
@pytest.mark.parametrize("key", controllers.CONTROLLERS.keys())
def test_controller_conforms(key):
    """Every controller (``tvlqr`` and ``pure_pursuit`` too) drives the first body it declares along a line."""
    cfg = controllers.default_config(key)
    scene = scenes.make(EmptySceneConfig(size=10.0), 0)
    try:
        robot = robots.make(ExperimentConfig.model_validate({"robot": {"type": cfg.bodies[0]}}).robot, scene)
        z0 = 1.0 if robot.family is Family.UAV else 0.0
        robot.reset(Pose(1.0, -1.0, z0, 0.3))
        controller = controllers.make(cfg)
        assert isinstance(controller, Controller) and controller.rate_hz > 0
        controller.reset()
        moved = _drive(robot, controller, 1.0, 0.3)
        assert moved @ np.array([math.cos(0.3), math.sin(0.3)]) > 0.02  # it moved along the reference
        assert robot.failure() is None
    finally:
        scene.close()


@pytest.mark.episodes
@pytest.mark.parametrize("key", tasks.TASKS.keys())
def test_task_conforms(key):
    """Every task, in the first scene and with the first body it declares, runs one short expert episode to a
    recorded outcome, with its protocol's answers in range."""
    from lab.runner.episode import run_episode

    cfg = tasks.TASKS.config(key)
    scene_section = {"type": cfg.scenes[0], **SMALL.get(cfg.scenes[0], {})}
    exp = ExperimentConfig.model_validate(
        {
            "scene": scene_section,
            "robot": {"type": cfg.bodies[0]},
            "task": {"type": key},
            "runner": {"max_time_s": 4.0},
            "output": {"plot": False},
        }
    )
    rec = run_episode(exp, 0)
    assert rec.outcome is not Outcome.SETUP_FAILED, rec.reason
    assert rec.instruction and np.isfinite(rec.metrics["path_length"]) and rec.metrics["sim_time"] > 0
    assert 0.0 <= rec.metrics["spl"] <= 1.0 and rec.metrics["plans"] >= 1


def test_every_study_has_a_shipped_file_that_validates():
    from pathlib import Path

    import yaml

    from lab.studies import STUDIES
    from lab.studies.common import load_study

    files = sorted((Path(__file__).resolve().parents[1] / "experiments" / "studies").glob("*.yaml"))
    kinds = {yaml.safe_load(f.read_text())["study"]: f for f in files}
    for key in STUDIES.keys():  # noqa: SIM118
        assert key in kinds, f"no experiments/studies file for study {key!r}"
        assert callable(STUDIES.get(key))
        study = load_study(kinds[key], quick=True)
        assert study["study"] == key
