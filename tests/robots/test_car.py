"""The car: highway-env's kinematic bicycle behind the Embodiment protocol, its limits, rig and failures."""

from __future__ import annotations

import math

import numpy as np
import pytest

import robots
import scenes
from lab.testing import make_robot
from lab.types import CarCommand, Family, Outcome, Pose, TwistCommand
from robots.car.config import CarRobotConfig
from robots.car.model import NUSCENES_AZIMUTHS, declared_limits
from scenes.driving.config import DrivingSceneConfig


@pytest.fixture
def highway():
    scene = scenes.make(DrivingSceneConfig(scenario="highway", vehicles=0, mirror=False), 0)
    yield scene
    scene.close()


def test_declared_limits_follow_the_bicycle():
    cfg = CarRobotConfig()
    lim = declared_limits(cfg)
    beta = math.atan(math.tan(math.radians(45.0)) / 2)  # highway-env's slip at full steering
    assert lim.v_max[0] == 40.0 and lim.a_max[0] == 5.0 and lim.a_max[1] == cfg.lateral_acc_max
    assert lim.v_max[1] == pytest.approx(40.0 * math.sin(beta))
    # the highest yaw rate within the lateral acceleration: v * omega = a_lat with omega = v sin(beta) / 2.5
    v = math.sqrt(cfg.lateral_acc_max * 2.5 / math.sin(beta))
    assert lim.yaw_rate_max == pytest.approx(cfg.lateral_acc_max / v)


def test_default_rig_is_six_nuscenes_cameras_outside_the_body():
    robot = make_robot("car")
    try:
        assert robot.family is Family.CAR and robot.default_controller == "lqr"
        assert [round(math.degrees(c.phi)) for c in robot.rig.cameras] == list(NUSCENES_AZIMUTHS)
        for cam in robot.rig.cameras:  # each mounted just outside the 5 x 2 m box, along its azimuth
            x, y = cam.forward_offset * math.cos(cam.phi), cam.forward_offset * math.sin(cam.phi)
            assert abs(x) >= 2.5 - 1e-9 or abs(y) >= 1.0 - 1e-9
        eight = robots.make(CarRobotConfig(rig="eight"), robot.scene)
        assert len(eight.rig) == 8
    finally:
        robot.scene.close()


def test_advance_steps_highway_env_and_starts_in_traffic_at_speed(highway):
    car = robots.make(CarRobotConfig(), highway)
    start = car.state()
    assert start.t == 0.0 and start.speed == pytest.approx(25.0)  # highway-env starts the ego at 25 m/s
    car.apply(CarCommand(1.0, 0.0))
    car.advance(1.0)
    s = car.state()
    assert s.t == pytest.approx(1.0) and highway.time == pytest.approx(1.0)
    assert s.speed == pytest.approx(26.0) and s.pose.x - start.pose.x == pytest.approx(25.5, abs=0.06)
    car.advance(0.05)  # half a control step: carried, nothing stepped yet
    assert car.state().t == pytest.approx(1.0)
    car.advance(0.05)
    assert car.state().t == pytest.approx(1.1)


def test_constant_steering_turns_at_the_bicycle_rate(highway):
    car = robots.make(CarRobotConfig(), highway)
    delta = 0.05
    car.apply(CarCommand(0.0, delta))
    car.advance(0.1)
    s = car.state()
    beta = math.atan(math.tan(delta) / 2)
    assert s.yaw_rate == pytest.approx(25.0 * math.sin(beta) / 2.5)
    assert s.body_velocity()[1] == pytest.approx(25.0 * math.sin(beta))  # the centre slips sideways by beta
    car.apply(CarCommand(20.0, 2.0))  # beyond both limits: clipped to 5 m/s^2 and 45 deg
    assert car.steering == pytest.approx(math.radians(45.0)) and car._command.acceleration == 5.0
    with pytest.raises(TypeError):
        car.apply(TwistCommand(1.0))


def test_failure_reports_crashes_and_leaving_the_road(highway):
    car = robots.make(CarRobotConfig(), highway)
    assert car.failure() is None
    ego = highway.ego
    car.reset(Pose(float(ego.position[0]), float(ego.position[1]) + 30.0, 0.0, 0.0))  # 30 m off the road
    assert car.failure()[0] == Outcome.OFF_ROAD
    car.reset(Pose(100.0, 4.0, 0.0, 0.0))
    assert car.failure() is None
    from highway_env.vehicle.kinematics import Vehicle

    blocker = Vehicle(highway.road, [104.0, 4.0], 0.0, 0.0)  # 4 m ahead: the boxes overlap at once
    highway.road.vehicles.append(blocker)
    car.advance(0.1)
    outcome, reason = car.failure()
    assert outcome == Outcome.COLLISION and "crash" in reason
    assert highway.in_collision(car.body_id)


def test_standalone_car_on_an_empty_floor_starts_at_rest():
    robot = make_robot("car", scene_size=50.0)
    try:
        robot.reset(Pose(1.0, -1.0, 0.0, 0.3))
        s = robot.state()
        assert s.speed == 0.0 and (s.pose.x, s.pose.y, s.pose.yaw) == pytest.approx((1.0, -1.0, 0.3))
        robot.apply(CarCommand(2.0, 0.0))
        robot.advance(1.0)
        moved = robot.state().pose.xy - np.array([1.0, -1.0])
        assert moved @ np.array([math.cos(0.3), math.sin(0.3)]) == pytest.approx(1.0, abs=0.06)  # a t^2 / 2
        assert robot.failure() is None  # an empty floor has no road to leave
    finally:
        robot.scene.close()
