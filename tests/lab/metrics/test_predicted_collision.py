"""Predicted collisions: a plan through a wall is caught, one in free space is not; the cloud is metric."""

from __future__ import annotations

import math

import numpy as np
import pytest

import robots
import scenes
from lab.config import validate
from lab.config.schema import MetricsConfig
from lab.metrics.predicted_collision import PredictedCollisionProbe, depth_to_points, plan_clearance
from lab.policies import make
from lab.types import Family, Observation, Pose


def _world_with_wall(wall_x: float = 1.5):
    """An empty floor, a wheeled base at the origin facing +x, and a 2 m wide wall whose face is at ``wall_x``."""
    import pybullet as p

    cfg = validate({"scene": {"type": "empty"}, "metrics": {"predicted_collision": True}})
    scene = scenes.make(cfg.scene, 0)
    robot = robots.make(cfg.robot, scene)
    half = [0.1, 1.0, 0.6]
    col = p.createCollisionShape(p.GEOM_BOX, halfExtents=half, physicsClientId=scene.client)
    p.createMultiBody(0, col, -1, basePosition=[wall_x + 0.1, 0.0, 0.6], physicsClientId=scene.client)
    return cfg, scene, robot


def test_depth_cloud_puts_the_wall_where_it_is():
    _cfg, scene, robot = _world_with_wall(1.5)
    try:
        frames = scene.render(robot.rig, Pose())
        pts = depth_to_points(frames, robot.rig, 8.0)
        wall = pts[pts[:, 2] > 0.1]
        assert np.median(wall[:, 0]) == pytest.approx(1.5, abs=0.01)
        assert np.max(np.abs(wall[:, 1])) <= 1.0 + 0.02  # the wall's 2 m width, not beyond
        turned = scene.render(robot.rig, Pose(yaw=math.radians(30)))  # the wall now to the body's right
        seen = depth_to_points(turned, robot.rig, 8.0)
        assert np.median(seen[seen[:, 2] > 0.1][:, 1]) < 0
    finally:
        scene.close()


def test_plan_through_the_wall_is_a_predicted_collision_and_free_space_is_not():
    _cfg, scene, robot = _world_with_wall(1.5)
    try:
        frames = scene.render(robot.rig, Pose())
        obs = Observation(0.0, frames, "", robot.rig, Pose(), Family.INDOOR)
        through = make(validate({"policy": {"type": "constant_velocity", "spacing": 0.25}}).policy, Family.INDOOR, 0)
        short = make(validate({"policy": {"type": "constant_velocity", "spacing": 0.1}}).policy, Family.INDOOR, 0)
        m = MetricsConfig(predicted_collision=True)
        # 2 m straight ahead crosses the wall at 1.5 m; 0.8 m ahead ends 0.7 m short of it
        assert plan_clearance(through.act(obs).points, frames, robot.rig, m, True) < 0.03
        assert plan_clearance(short.act(obs).points, frames, robot.rig, m, True) == pytest.approx(0.7, abs=0.03)
        probe = PredictedCollisionProbe(through, m, robot)
        probe.reset("", robot.rig)
        probe.act(obs)
        probe.act(obs)
        probe.policy = short
        probe.act(obs)
        stats = probe.episode_stats()
        assert stats["pred_collision_plans"] == 2 and stats["pred_checked_plans"] == 3
        assert stats["pred_collision_rate"] == pytest.approx(2 / 3)
    finally:
        scene.close()
