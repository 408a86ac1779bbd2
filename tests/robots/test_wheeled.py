"""The wheeled base on real PyBullet physics: geometry, speed and turn response, limits, rest, determinism."""

from __future__ import annotations

import math

import numpy as np
import pybullet as p
import pytest

import robots
import scenes
from controllers import CONTROLLERS
from lab.protocols import Embodiment
from lab.types import Family, Pose, TwistCommand
from robots.config import LimitsConfig
from robots.wheeled import WheeledRobot
from robots.wheeled.config import WheeledRobotConfig
from robots.wheeled.model import declared_limits
from scenes.empty.config import EmptySceneConfig

DT = 0.02  # [s] 50 Hz commands, as the default controller sends them


@pytest.fixture
def robot():
    scene = scenes.make(EmptySceneConfig(), seed=0)
    body = robots.make(WheeledRobotConfig(), scene)
    yield body
    scene.close()


def drive(robot, command: TwistCommand, seconds: float) -> list:
    """Hold ``command`` for ``seconds``; the states after each 50 Hz period."""
    robot.apply(command)
    states = []
    for _ in range(round(seconds / DT)):
        robot.advance(DT)
        states.append(robot.state())
    return states


def test_registered_and_conforms(robot):
    assert robots.ROBOTS.get("wheeled") is WheeledRobot
    assert isinstance(robot, Embodiment)
    assert robot.family is Family.INDOOR
    assert robot.default_controller in CONTROLLERS
    assert robot.physics_dt == pytest.approx(1 / 240)


def test_footprint_within_half_a_metre_and_covered_by_radius(robot):
    lo, hi = np.full(3, np.inf), np.full(3, -np.inf)
    for link in range(-1, p.getNumJoints(robot.body_id, physicsClientId=robot.client)):
        a, b = p.getAABB(robot.body_id, link, physicsClientId=robot.client)
        lo, hi = np.minimum(lo, a), np.maximum(hi, b)
    size = hi - lo
    assert size[0] <= 0.5 and size[1] <= 0.5
    corners = np.array([[x, y] for x in (lo[0], hi[0]) for y in (lo[1], hi[1])])
    # AABBs carry a few mm of collision margin; the radius covers the true footprint.
    assert np.hypot(*corners.T).max() <= robot.radius + 0.01
    assert robot.radius <= 0.26


def test_straight_at_half_a_metre_per_second_reaches_it(robot):
    states = drive(robot, TwistCommand(0.5), 3.0)
    forward = np.array([s.body_velocity()[0] for s in states[-50:]])  # the last second: steady state
    assert abs(forward.mean() - 0.5) < 0.025  # within 5 %
    assert abs(states[-1].pose.y) < 0.01 and abs(states[-1].pose.yaw) < 0.01  # and straight


def test_turns_on_the_spot(robot):
    states = drive(robot, TwistCommand(0.0, wz=1.0), 3.0)
    rates = np.array([s.yaw_rate for s in states[-50:]])
    assert abs(rates.mean() - 1.0) < 0.05
    wander = max(math.hypot(s.pose.x, s.pose.y) for s in states)
    assert wander < 0.005  # [m] it pivots about the axle midpoint


def test_declared_limits():
    cfg = WheeledRobotConfig()
    limits = declared_limits(cfg)
    assert limits.v_max[0] == pytest.approx(0.7) and limits.a_max[:2] == pytest.approx((1.0, 1.0))
    assert limits.yaw_rate_max == pytest.approx(1.5) and limits.yaw_acc_max == pytest.approx(3.0)
    # A slower motor gives a slower declared base.
    assert declared_limits(cfg.model_copy(update={"wheel_speed_max": 10.0})).v_max[0] == pytest.approx(0.35)


@pytest.mark.parametrize("axis", ["forward", "yaw"])
def test_declared_acceleration_is_achieved(robot, axis):
    lim = robot.limits
    acc, top = (lim.a_max[0], lim.v_max[0]) if axis == "forward" else (lim.yaw_acc_max, lim.yaw_rate_max)
    commanded, measured = [], []
    for k in range(round(1.5 * top / acc / DT)):
        c = min(acc * k * DT, top)
        measured += [
            s.body_velocity()[0] if axis == "forward" else s.yaw_rate for s in drive(robot, _twist(axis, c), DT)
        ]
        commanded.append(c)
    err = np.abs(np.array(measured) - np.array(commanded))
    assert err.max() < 0.02 * top  # the ramp at the declared acceleration is followed within 2 % of the top
    achieved = np.diff(measured) / DT
    ramping = np.array(commanded[1:]) < top * 0.95
    assert np.median(achieved[ramping]) == pytest.approx(acc, rel=0.05)


def test_the_limit_corner_is_achieved(robot):
    """Top speed and top yaw rate together (the wheels' worst case), and the declared centripetal limit."""
    lim = robot.limits
    for wz in (lim.yaw_rate_max, lim.a_max[1] / lim.v_max[0]):
        for k in range(100):  # 2 s ramp, well inside the acceleration limits
            drive(robot, TwistCommand(lim.v_max[0] * k / 100, wz=wz * k / 100), DT)
        s = drive(robot, TwistCommand(lim.v_max[0], wz=wz), 1.0)[-1]
        assert s.body_velocity()[0] == pytest.approx(lim.v_max[0], rel=0.02)
        assert s.yaw_rate == pytest.approx(wz, rel=0.02)
        assert max(abs(w) for w in robot.wheel_targets) < robot.cfg.wheel_speed_max  # not clipped
        robot.reset(Pose())


def test_at_rest_stays_at_rest(robot):
    start = robot.state()
    end = drive(robot, TwistCommand(0.0), 2.0)[-1]
    assert math.hypot(end.pose.x - start.pose.x, end.pose.y - start.pose.y) < 1e-3
    assert abs(end.pose.yaw - start.pose.yaw) < 1e-3
    assert end.speed < 1e-3


def test_state_matches_pybullet(robot):
    robot.reset(Pose(1.0, -2.0, 0.0, 0.7))
    drive(robot, TwistCommand(0.4, wz=0.6), 1.5)
    s = robot.state()
    # Independent of the robot's own bookkeeping: the floor point below the two wheel centres.
    # (link states are cached one physics step behind unless forward kinematics is recomputed)
    kw = {"computeForwardKinematics": 1, "physicsClientId": robot.client}
    wheels = [np.array(p.getLinkState(robot.body_id, j, **kw)[4]) for j in (0, 1)]
    axle = (wheels[0] + wheels[1]) / 2
    assert (s.pose.x, s.pose.y) == pytest.approx((axle[0], axle[1]), abs=1e-6)
    assert s.pose.z == pytest.approx(axle[2] - robot.cfg.wheel_radius, abs=2e-3)
    left_to_right = wheels[1] - wheels[0]
    assert s.pose.yaw == pytest.approx(math.atan2(left_to_right[0], -left_to_right[1]), abs=1e-6)
    _, quat = p.getBasePositionAndOrientation(robot.body_id, physicsClientId=robot.client)
    assert s.pose.yaw == pytest.approx(p.getEulerFromQuaternion(quat)[2], abs=1e-9)
    _, ang = p.getBaseVelocity(robot.body_id, physicsClientId=robot.client)
    assert s.yaw_rate == pytest.approx(ang[2]) and s.yaw_rate == pytest.approx(0.6, rel=0.02)
    assert s.speed == pytest.approx(0.4, rel=0.02)
    assert s.t == pytest.approx(1.5, abs=0.5 * robot.physics_dt)


def test_reset_places_at_rest(robot):
    drive(robot, TwistCommand(0.5, wz=0.5), 1.0)
    robot.reset(Pose(2.0, 1.0, 0.0, -1.0))
    s = robot.state()
    assert (s.t, s.pose.x, s.pose.y, s.pose.yaw) == pytest.approx((0.0, 2.0, 1.0, -1.0), abs=1e-9)
    assert s.speed == 0.0 and s.yaw_rate == 0.0 and robot.wheel_speeds() == (0.0, 0.0)
    moved = drive(robot, TwistCommand(0.0), 0.5)[-1]
    assert math.hypot(moved.pose.x - 2.0, moved.pose.y - 1.0) < 1e-3  # nothing carried over


def test_clock_follows_the_caller_at_any_rate(robot):
    for _ in range(50):
        robot.advance(0.02)  # 4.8 physics steps each
    assert robot.state().t == pytest.approx(1.0, abs=0.5 * robot.physics_dt)


def test_wheel_speed_clipping_keeps_the_curvature(robot):
    robot.apply(TwistCommand(2.0, wz=2.0))  # asks for 46 and 34 rad/s
    left, right = robot.wheel_targets
    assert max(abs(left), abs(right)) == pytest.approx(robot.cfg.wheel_speed_max)
    half = robot.cfg.track_width / 2
    assert (right - left) / (2 * half) / ((right + left) / 2) == pytest.approx(1.0)  # w / v unchanged


def test_rejects_bad_commands(robot):
    with pytest.raises(ValueError, match="non-finite"):
        robot.apply(TwistCommand(float("nan")))
    with pytest.raises(TypeError):
        robot.apply("forward")  # type: ignore[arg-type]


def test_config_limits_and_cameras_override():
    scene = scenes.make(EmptySceneConfig(), seed=0)
    try:
        cfg = WheeledRobotConfig(
            limits=LimitsConfig(v_max=(0.3, 0.3, 0.1), a_max=(0.5, 0.5, 0.1), yaw_rate_max=1.0, yaw_acc_max=2.0),
            cameras=[{"azimuth_deg": 90.0, "pitch_deg": -20.0}],
        )
        body = robots.make(cfg, scene)
        assert body.limits.v_max == (0.3, 0.3, 0.1) and body.limits.yaw_acc_max == 2.0
        assert body.rig.cameras[0].phi == pytest.approx(math.pi / 2)
        assert body.rig.cameras[0].pitch == pytest.approx(math.radians(-20.0))
    finally:
        scene.close()


def test_default_rig(robot):
    (cam,) = robot.rig.cameras
    assert (cam.phi, cam.height, cam.width, cam.height_px) == (0.0, 0.6, 128, 128)
    assert cam.hfov == pytest.approx(math.pi / 2) and cam.pitch == pytest.approx(math.radians(-10))


def test_same_commands_give_the_same_trajectory_in_two_worlds():
    def run() -> np.ndarray:
        scene = scenes.make(EmptySceneConfig(), seed=0)
        try:
            body = robots.make(WheeledRobotConfig(), scene)
            rows = []
            for k in range(150):
                body.apply(TwistCommand(0.6 * math.sin(0.05 * k), wz=1.2 * math.cos(0.07 * k)))
                body.advance(DT)
                s = body.state()
                rows.append((s.pose.x, s.pose.y, s.pose.z, s.pose.yaw, s.pose.roll, s.pose.pitch, *s.velocity))
            return np.array(rows)
        finally:
            scene.close()

    np.testing.assert_array_equal(run(), run())


def _twist(axis: str, value: float) -> TwistCommand:
    return TwistCommand(value) if axis == "forward" else TwistCommand(0.0, wz=value)
