"""The quadruped template on Drake: twist response, limits, gait oscillation, falls, and its A1 mirror."""

from __future__ import annotations

import math
import time

import numpy as np
import pybullet as p
import pytest

import robots
import scenes
from controllers import CONTROLLERS
from lab.protocols import Embodiment
from lab.types import Family, Outcome, Pose, TwistCommand
from robots.quadruped import QuadrupedRobot
from robots.quadruped.config import QuadrupedRobotConfig
from robots.quadruped.gait import TILT_GAIN, G
from scenes.empty.config import EmptySceneConfig

DT = 0.02  # [s] 50 Hz commands, as the default controller sends them
# The response parameters these tests were worked out for (round numbers; the schema's defaults are the fit to
# the multibody A1, `navlab bench template-fit`, and may move when that model changes).
LEGACY = {"tau_v": 0.25, "tau_w": 0.2, "accel_max": (2.0, 1.5), "yaw_acc_max": 4.0, "bob": 0.01, "sway": 0.01}
CFG = QuadrupedRobotConfig(**LEGACY)


def build(**fields) -> QuadrupedRobot:
    scene = scenes.make(EmptySceneConfig(), seed=0)
    body = robots.make(QuadrupedRobotConfig(**{**LEGACY, **fields}), scene)
    body.scene = scene
    return body


@pytest.fixture
def robot():
    body = build()
    yield body
    body.scene.close()


def drive(robot, command: TwistCommand, seconds: float, dt: float = DT) -> list:
    """Hold ``command`` for ``seconds``; the states after each period ``dt``."""
    robot.apply(command)
    states = []
    for _ in range(round(seconds / dt)):
        robot.advance(dt)
        states.append(robot.state())
    return states


def test_registered_and_conforms(robot):
    assert isinstance(robot, QuadrupedRobot)
    assert isinstance(robot, Embodiment)
    assert robot.family is Family.INDOOR and robot.fidelity == "template"
    assert robot.default_controller == "twist_tracker" and "twist_tracker" in CONTROLLERS
    assert robot.physics_dt == pytest.approx(1 / 100)
    lim = robot.limits
    assert lim.v_max == pytest.approx((0.9, 0.45, 0.05)) and lim.a_max == pytest.approx((1.8, 1.35, 0.1))
    assert lim.yaw_rate_max == pytest.approx(1.35) and lim.yaw_acc_max == pytest.approx(3.6)
    assert robot.radius == pytest.approx(0.40)
    cam = robot.rig.cameras[0]
    assert len(robot.rig) == 1 and cam.phi == 0.0 and 0.25 <= cam.height <= 0.35 and cam.width == 128


def test_footprint_covered_by_radius(robot):
    reach = 0.0
    robot.apply(TwistCommand(1.0))  # straight ahead at yaw 0: the world AABBs are the body's
    for _ in range(60):  # standing, then trotting through its whole cycle
        lo, hi = np.full(3, np.inf), np.full(3, -np.inf)
        for link in range(-1, p.getNumJoints(robot.body_id, physicsClientId=robot.client)):
            a, b = p.getAABB(robot.body_id, link, physicsClientId=robot.client)
            lo, hi = np.minimum(lo, a), np.maximum(hi, b)
        s = robot.state()
        corners = np.array([[x, y] for x in (lo[0], hi[0]) for y in (lo[1], hi[1])]) - [s.pose.x, s.pose.y]
        reach = max(reach, np.hypot(corners[:, 0], corners[:, 1]).max())
        robot.advance(DT)
    assert 0.3 < reach <= robot.radius + 0.01  # AABBs carry a few mm of margin


def test_reset_stands_at_rest(robot):
    robot.reset(Pose(1.0, -2.0, 0.0, 0.5))
    s = robot.state()
    assert (s.t, s.pose.x, s.pose.y, s.pose.z, s.pose.yaw) == (0.0, 1.0, -2.0, 0.0, 0.5)
    assert s.speed == 0.0 and s.pose.roll == 0.0 and s.pose.pitch == 0.0
    assert robot.base_height() == pytest.approx(CFG.base_height)
    # Standing still under a zero command: no drift, no gait oscillation.
    s = drive(robot, TwistCommand(0.0), 1.0)[-1]
    assert (s.pose.x, s.pose.y, s.pose.z, s.pose.roll) == (1.0, -2.0, 0.0, 0.0)


def test_forward_step_response_is_first_order_with_tau_v(robot):
    # 0.4 m/s: the first-order rate 0.4 / 0.25 = 1.6 m/s^2 stays under accel_max, so no clipping.
    states = drive(robot, TwistCommand(0.4), 2.0, dt=0.01)
    t = np.array([s.t for s in states])
    v = np.array([s.body_velocity()[0] for s in states])
    t63 = t[np.argmax(v >= 0.632 * 0.4)]
    assert t63 == pytest.approx(CFG.tau_v, abs=0.01)
    assert v[-1] == pytest.approx(0.4, abs=1e-3)


def test_acceleration_limit_respected(robot):
    states = drive(robot, TwistCommand(1.0), 1.5, dt=0.01)
    v = np.array([0.0] + [s.body_velocity()[0] for s in states])
    acc = np.diff(v) / 0.01
    assert acc.max() <= CFG.accel_max[0] * (1 + 1e-6)
    assert acc.max() >= 0.99 * CFG.accel_max[0]  # 1.0 / 0.25 = 4 m/s^2 wanted: it is the limit that acts


def test_speed_and_yaw_rate_are_clipped(robot):
    s = drive(robot, TwistCommand(5.0, 0.0, 10.0), 4.0)[-1]
    assert s.speed == pytest.approx(CFG.speed_max[0], abs=1e-6)
    assert s.yaw_rate == pytest.approx(CFG.yaw_rate_max, abs=1e-6)


def test_lateral_and_turning_commands(robot):
    s = drive(robot, TwistCommand(0.0, 0.3, 0.0), 2.0)[-1]
    assert s.pose.y == pytest.approx(0.3 * (2.0 - CFG.tau_v), abs=0.02)  # first-order lag tau_v
    assert abs(s.pose.x) < 1e-6 and s.body_velocity()[1] == pytest.approx(0.3, abs=0.01)
    robot.reset(Pose())
    s = drive(robot, TwistCommand(0.0, 0.0, 1.0), 2.0)[-1]
    assert s.pose.yaw == pytest.approx(1.0 * (2.0 - CFG.tau_w), abs=0.02)
    assert math.hypot(s.pose.x, s.pose.y) < 0.01  # turning on the spot


def test_gait_oscillation_and_acceleration_tilt(robot):
    states = drive(robot, TwistCommand(0.2), 1.0, dt=0.01)
    # Speeding up: the nose lifts (negative pitch) by about atan(TILT_GAIN a / g) at a = 0.2 / tau_v.
    expected = math.atan(TILT_GAIN * 0.2 / CFG.tau_v / G)
    assert -states[0].pose.pitch == pytest.approx(expected, abs=0.02)
    states = drive(robot, TwistCommand(0.5), 4.0, dt=0.01)[-100:]  # the last second, at steady speed
    z = np.array([s.pose.z for s in states])
    assert np.ptp(z) == pytest.approx(2 * CFG.bob, rel=0.1)
    lateral = np.array([-math.sin(s.pose.yaw) * s.pose.x + math.cos(s.pose.yaw) * s.pose.y for s in states])
    assert np.ptp(lateral) == pytest.approx(2 * CFG.sway, rel=0.1)
    roll = np.array([s.pose.roll for s in states])
    assert 0.005 < np.abs(roll).max() < 0.05
    assert robot.failure() is None


def test_deterministic():
    runs = []
    for _ in range(2):
        body = build()
        states = drive(body, TwistCommand(0.6, 0.1, 0.4), 1.0) + drive(body, TwistCommand(-0.2, 0.0, -1.0), 1.0)
        runs.append([(s.pose.as_array(), s.velocity) for s in states])
        body.scene.close()
    for (pa, va), (pb, vb) in zip(*runs, strict=True):
        assert np.array_equal(pa, pb) and va == vb


def test_failure_on_absurd_acceleration_and_low_base():
    # the schema's largest acceleration with a low fall tilt (absurder values are refused by the schema)
    body = build(tau_v=0.005, accel_max=(20.0, 20.0), fall_tilt_deg=20.0)
    try:
        assert body.failure() is None
        drive(body, TwistCommand(1.0), 0.1)  # 20 m/s^2 for 50 ms: tilt atan(0.3 * 20 / 9.81) = 31 deg > 20
        outcome, reason = body.failure()
        assert outcome is Outcome.FELL and "tilt" in reason
        body.reset(Pose())
        assert body.failure() is None  # reset clears it
    finally:
        body.scene.close()
    # a base below the fall height is refused by the schema; unvalidated (model_copy), the body still judges it
    scene = scenes.make(EmptySceneConfig(), seed=0)
    body = robots.make(CFG.model_copy(update={"base_height": 0.12}), scene)
    body.scene = scene
    try:
        outcome, reason = body.failure()
        assert outcome is Outcome.FELL and "height" in reason
    finally:
        body.scene.close()


def test_mirror_follows_state(robot):
    com = np.asarray(p.getDynamicsInfo(robot.body_id, -1, physicsClientId=robot.client)[3])
    robot.reset(Pose(0.5, 0.5, 0.0, 1.0))
    robot.apply(TwistCommand(0.5, 0.1, 0.5))
    for _ in range(30):
        robot.advance(0.1)
        s = robot.state()
        pos, quat = p.getBasePositionAndOrientation(robot.body_id, physicsClientId=robot.client)
        rot = np.asarray(p.getMatrixFromQuaternion(quat)).reshape(3, 3)
        origin = np.asarray(pos) - rot @ com  # PyBullet reports the inertial frame; back to the trunk origin
        want = np.array([s.pose.x, s.pose.y, s.pose.z + CFG.base_height])
        assert np.abs(origin - want).max() < 1e-3
        roll, pitch, yaw = p.getEulerFromQuaternion(quat)
        assert abs(yaw - s.pose.yaw) < 1e-3 and abs(roll - s.pose.roll) < 1e-3 and abs(pitch - s.pose.pitch) < 1e-3


def test_walking_into_a_box_is_a_collision():
    scene = scenes.make(EmptySceneConfig(), 0)
    try:
        col = p.createCollisionShape(p.GEOM_BOX, halfExtents=[0.1, 0.5, 0.3], physicsClientId=scene.client)
        box = p.createMultiBody(0, col, basePosition=[1.6, 0.0, 0.3], physicsClientId=scene.client)
        robot = robots.make(QuadrupedRobotConfig(), scene)
        robot.reset(Pose())
        assert not scene.in_collision(robot.body_id)  # standing on the floor is no collision
        robot.apply(TwistCommand(0.5))
        hit_at = None
        for _ in range(250):
            robot.advance(DT)
            if scene.in_collision(robot.body_id):
                hit_at = robot.state().pose.x
                break
        assert hit_at is not None
        # The box's face is at 1.5 m; the A1 reaches 0.2 to 0.33 m ahead of its origin (hips, swinging feet).
        assert 1.5 - robot.radius - 0.02 <= hit_at <= 1.5 - 0.15
        contacts = p.getContactPoints(bodyA=robot.body_id, bodyB=box, physicsClientId=scene.client)
        assert len(contacts) > 0
    finally:
        scene.close()


def test_real_time_factor_printed(robot):
    robot.apply(TwistCommand(0.5, 0.0, 0.3))
    wall = time.perf_counter()
    for _ in range(500):  # 10 s at 50 Hz
        robot.advance(DT)
        robot.state()
    rtf = 10.0 / (time.perf_counter() - wall)
    print(f"quadruped template: {rtf:.0f}x real time (advance + state at 50 Hz, 200 Hz RK3)")
    assert robot.state().t == pytest.approx(10.0)
