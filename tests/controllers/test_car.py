"""Car trackers on highway-env's bicycle: nuPlan's LQR holds a lane and changes lanes at 25 m/s, and tracks
closer than pure pursuit; the one-step LQR is the closed form nuPlan's tracker solves."""

from __future__ import annotations

import numpy as np
import pytest

import controllers
import robots
import scenes
from controllers.car.config import LQRCarControllerConfig
from controllers.car.lqr import LQRCarController, one_step_lqr
from controllers.car.pure_pursuit import PurePursuitController
from lab.bench.track_car import lane_change, lane_keep, track_errors
from lab.metrics.driving import path_errors
from lab.testing import track
from lab.types import Pose, ReferenceSample, RobotState
from robots.car.config import CarRobotConfig
from scenes.driving.config import DrivingSceneConfig


@pytest.fixture
def highway():
    scene = scenes.make(DrivingSceneConfig(scenario="highway", vehicles=0, lanes=4, mirror=False), 0)
    yield scene
    scene.close()


def _start(scene) -> Pose:
    e = scene.ego
    return Pose(float(e.position[0]), float(e.position[1]), 0.0, float(e.heading))


def _offset(scene) -> float:
    return 4.0 if scene.ego.lane_index[2] < 3 else -4.0  # into a lane that exists


def test_one_step_lqr_is_the_scalar_closed_form():
    # speed 20 m/s, target 25 m/s one second (10 steps of 0.1 s) ahead: a = q B (v_ref - v) / (q B^2 + r)
    a = one_step_lqr(
        np.array([20.0]), np.array([25.0]), np.diag([10.0]), np.diag([1.0]), np.eye(1), np.array([[1.0]]), np.zeros(1)
    )
    assert a[0] == pytest.approx(10.0 * 5.0 / 11.0)


def test_lqr_holds_a_lane_at_25_m_s_from_a_lateral_offset(highway):
    car = robots.make(CarRobotConfig(), highway)
    start = _start(highway)
    ref = lane_keep(start, 25.0, 10.0)
    shifted = Pose(start.x, start.y + 0.5, 0.0, start.yaw)  # starts half a metre left of its lane
    report = track(car, LQRCarController(), ref, duration=10.0)
    assert track_errors(report, ref)["lat_rmse_cm"] < 0.1  # on the lane, it stays there: measured 0.00 cm
    car.reset(shifted)
    ctrl = LQRCarController()
    ctrl.reset()
    ctrl.set_reference(ref)
    ctrl.bind(car)
    lat = []
    for _ in range(100):
        s = car.state()
        car.apply(ctrl.command(s, ref.sample(s.t)))
        car.advance(0.1)
        lat.append(path_errors(np.array([car.state().pose.as_array()]), ref.q)[0][0])
    lat = np.asarray(lat)
    assert abs(lat[-1]) < 0.01 and lat.max() <= 0.5 + 1e-9  # back on the lane, never farther than it started
    assert lat.min() > -0.05  # overshoots by 3 cm at most (measured)
    assert float(np.sqrt(np.mean(lat**2))) < 0.15  # measured 0.13 m over the 10 s (within 5 cm after 1.5 s)


def test_lqr_tracks_a_lane_change_at_25_m_s_closer_than_pure_pursuit(highway):
    ref = lane_change(_start(highway), _offset(highway))
    errors = {}
    for name, ctrl in (("lqr", LQRCarController()), ("pure_pursuit", PurePursuitController())):
        report = track(robots.make(CarRobotConfig(), highway), ctrl, ref)
        errors[name] = track_errors(report, ref)
        end = report.executed[-1]
        assert abs(end[1] - ref.q[-1, 1]) < 0.05  # ends in the target lane
    assert errors["lqr"]["lat_rmse_cm"] < 6.0  # measured 4.6 cm (pure pursuit 6.2 cm)
    assert errors["lqr"]["lat_max_cm"] < 12.0  # measured 9.9 cm
    assert errors["lqr"]["lat_rmse_cm"] < errors["pure_pursuit"]["lat_rmse_cm"]


def test_stopping_controller_brings_a_slow_car_to_rest():
    ctrl = LQRCarController(LQRCarControllerConfig())
    state = RobotState(0.0, Pose(), (0.15, 0.0, 0.0))
    at_rest = ReferenceSample(0.0, (0.0, 0.0, 0.0), (0.0, 0.0, 0.0), (0.0, 0.0, 0.0), 0.0, 0.0)
    cmd = ctrl.command(state, at_rest)
    assert cmd.acceleration == pytest.approx(-0.5 * 0.15) and cmd.steering == 0.0  # P stop, no steering


def test_both_trackers_are_registered_with_their_sections():
    for key, cls in (("lqr", LQRCarController), ("pure_pursuit", PurePursuitController)):
        ctrl = controllers.make(controllers.default_config(key))
        assert isinstance(ctrl, cls) and ctrl.rate_hz == 10.0


def test_lqr_tracks_the_roundabout_closer_than_pure_pursuit():
    scene = scenes.make(DrivingSceneConfig(scenario="roundabout", vehicles=0, mirror=False), 0)
    try:
        from lab.bench.track_car import along_route

        ref = along_route(scene.route_line, scene.start_speed)
        lqr = track_errors(track(robots.make(CarRobotConfig(), scene), LQRCarController(), ref), ref)
        pp = track_errors(track(robots.make(CarRobotConfig(), scene), PurePursuitController(), ref), ref)
    finally:
        scene.close()
    assert lqr["lat_rmse_cm"] < 15.0 and lqr["lat_rmse_cm"] < pp["lat_rmse_cm"]  # measured 11.9 and 15.5 cm
