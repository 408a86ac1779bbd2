"""Driving scenes: highway-env scenarios, their road queries, determinism, and the PyBullet mirror's fidelity."""

from __future__ import annotations

import math

import numpy as np
import pytest

import scenes
from lab.config import ConfigError, validate
from lab.types import Pose, Rig
from robots.car.config import CarRobotConfig
from robots.car.model import default_rig
from scenes.driving.config import DrivingSceneConfig

SCENARIOS = ("highway", "merge", "roundabout", "intersection")


@pytest.mark.parametrize("scenario", SCENARIOS)
def test_scenarios_build_with_a_route_on_the_road(scenario):
    scene = scenes.make(DrivingSceneConfig(scenario=scenario, mirror=False), 3)
    try:
        ego = scene.ego
        assert scene.on_road(ego.position) and scene.is_free(ego.position, 1.0)  # the ego is no obstacle to itself
        assert scene.route[0] == ego.lane_index and len(scene.route_line) >= 2
        assert scene.route_progress(scene.route_line[-1]) > 50.0  # [m] at least 50 m of route ahead
        assert scene.duration > 0 and 5.0 <= scene.ego_speed <= 30.0
        grid = scene.occupancy
        drivable = ~grid.occupied
        assert 0.01 < drivable.mean() < 1.0  # lanes and off-road both present
        assert scene.rooms == () and all(o.category in ("car", "obstacle") for o in scene.objects)
        for obj in scene.objects:  # every other vehicle is an obstacle to the road queries
            assert not scene.is_free(np.array(obj.position[:2]), 0.5)
            assert scene.clearance(np.array(obj.position[:2])) == 0.0
        side = 60.0 * np.array([-math.sin(ego.heading), math.cos(ego.heading)])
        assert not scene.on_road(ego.position + side)  # 60 m to its left: off every lane
    finally:
        scene.close()


def test_roundabout_exits_are_routed_by_their_turn():
    cfg = DrivingSceneConfig(scenario="roundabout", mirror=False)
    ends = {}
    for exit_name in ("left", "straight", "right"):
        scene = scenes.make(cfg.model_copy(update={"exit": exit_name}), 0)
        try:
            ends[exit_name] = scene.route[-1][1]
        finally:
            scene.close()
    assert ends == {"left": "exr", "straight": "nxr", "right": "wxr"}


def _traffic(scene) -> np.ndarray:
    return np.array([[*v.position, v.heading, v.speed] for v in scene.road.vehicles])


def test_traffic_is_deterministic_per_seed():
    cfg = DrivingSceneConfig(scenario="highway", vehicles=12, mirror=False)
    runs = []
    for seed in (5, 5, 6):
        scene = scenes.make(cfg, seed)
        try:
            for _ in range(20):
                scene.drive(np.array([0.1, 0.0]))
            runs.append(_traffic(scene))
        finally:
            scene.close()
    assert np.array_equal(runs[0], runs[1])
    assert runs[0].shape != runs[2].shape or not np.allclose(runs[0], runs[2])


def test_drive_steps_highway_env_at_the_control_rate():
    scene = scenes.make(DrivingSceneConfig(scenario="highway", vehicles=0, mirror=False), 1)
    try:
        x0, v0 = scene.ego.position[0], scene.ego.speed
        for _ in range(10):  # 1 s at 10 Hz, +1 m/s^2 (the action is normalised by highway-env's +-5 m/s^2)
            scene.drive(np.array([0.2, 0.0]))
        assert scene.time == pytest.approx(1.0) and scene.env.time == pytest.approx(1.0)
        assert scene.ego.speed == pytest.approx(v0 + 1.0)
        assert scene.ego.position[0] - x0 == pytest.approx(v0 + 0.5, abs=0.06)  # Euler at 20 Hz
        log = scene.traffic_log()
        assert log["boxes"].shape == (11, 1, 5) and np.all(np.diff(log["t"]) == pytest.approx(0.1))
    finally:
        scene.close()


def _blue_columns(rgb: np.ndarray) -> np.ndarray:
    """Columns of the pixels showing highway-env's blue IDM vehicles (100, 200, 255), shaded."""
    r, g, b = (rgb[..., i].astype(int) for i in range(3))
    return np.nonzero((b > 120) & (b > r + 50) & (g > r + 20))[1]


def test_mirror_puts_a_vehicle_where_highway_env_has_it():
    """A vehicle 20 m ahead in the ego's lane, then in the next lane: the front camera sees its box between the
    image columns the pinhole model gives for highway-env's position (rear face, and the side face in view)."""
    scene = scenes.make(DrivingSceneConfig(scenario="highway", vehicles=1, lanes=3), 2)
    try:
        ego, other = scene.ego, scene.road.vehicles[1]
        cam = default_rig(CarRobotConfig()).cameras[0]  # front, 70 deg, 160 x 90
        pose = Pose(float(ego.position[0]), float(ego.position[1]), 0.0, float(ego.heading))
        f = cam.width / 2 / math.tan(cam.hfov / 2)

        def column(y: float, depth: float) -> float:  # pixel index of a point y [m] left at depth [m]
            return cam.width / 2 - 0.5 - f * y / depth

        rear = 20.0 - 2.5 - cam.forward_offset  # [m] from the camera to the box's rear face
        for lateral in (0.0, 4.0 if ego.lane_index[2] < 2 else -4.0):
            other.position[:] = ego.position + np.array([20.0, lateral])
            other.heading = 0.0
            scene.step_world(scene.time)  # the mirror follows highway-env
            cols = _blue_columns(scene.render(Rig((cam,)), pose)[0].rgb)
            assert len(cols) > 40  # the box is in view
            near_side = lateral - math.copysign(1.0, lateral) if lateral else 1.0
            far_side = lateral + math.copysign(1.0, lateral) if lateral else -1.0
            inner = column(near_side, rear + 5.0 if lateral else rear)  # the side face reaches back 5 m
            outer = column(far_side, rear)
            lo, hi = sorted((inner, outer))
            assert abs(cols.min() - lo) < 1.5 and abs(cols.max() - hi) < 1.5  # [px]
    finally:
        scene.close()


def test_bad_driving_config_is_one_line():
    with pytest.raises(ConfigError) as err:
        validate({"scene": {"type": "driving", "simulation_hz": 15, "control_hz": 10}})
    assert "scene" in str(err.value) and "multiple" in str(err.value) and "\n" not in str(err.value)
    with pytest.raises(ConfigError, match="scenario"):
        validate({"scene": {"type": "driving", "scenario": "parking"}})
