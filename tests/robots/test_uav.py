"""The quadrotor body: Drake dynamics and rotor layout, limits, saturation, crashes, wind, mirror, determinism.

Numbers in the comments were measured with the defaults (Drake's frame: 0.775 kg, L 0.15 m, T/W 2.5, 500 Hz).
"""

from __future__ import annotations

import math

import numpy as np
import pybullet as p
import pytest

import robots
import scenes
from lab.protocols import Embodiment
from lab.types import Family, Outcome, Pose, RotorCommand, TwistCommand
from robots.config import LimitsConfig
from robots.uav import UavRobot
from robots.uav.config import UavRobotConfig
from robots.uav.model import GEAR_HEIGHT, GRAVITY
from scenes.empty.config import EmptySceneConfig


@pytest.fixture(scope="module")
def scene():
    world = scenes.make(EmptySceneConfig(size=10.0), 0)
    yield world
    world.close()


@pytest.fixture(scope="module")
def robot(scene):
    return robots.make(UavRobotConfig(), scene)


def fly(robot: UavRobot, thrusts, seconds: float, dt: float = 0.01) -> None:
    """Hold ``thrusts`` [N] for ``seconds``."""
    robot.apply(RotorCommand(tuple(thrusts)))
    for _ in range(round(seconds / dt)):
        robot.advance(dt)


def test_registered_with_its_protocol_and_defaults(robot):
    assert robots.ROBOTS.get("uav") is UavRobot and isinstance(robot, Embodiment)
    assert robot.family == Family.UAV and robot.default_controller == "se3"
    assert robot.physics_dt == pytest.approx(1 / 500) and robot.radius == pytest.approx(0.15 + 0.06)
    assert robot.thrust_max == pytest.approx(2.5 * 0.775 * GRAVITY / 4)
    assert robot.hover_thrust == pytest.approx(0.775 * GRAVITY / 4)
    assert [round(math.degrees(a)) for a in robot.rig.azimuths] == [0, 90, 180, 270]
    cam = robot.rig.cameras[0]
    assert (cam.width, cam.height_px, cam.height) == (128, 128, 0.0)
    assert math.degrees(cam.pitch) == pytest.approx(-15) and math.degrees(cam.hfov) == pytest.approx(90)


def test_limits_are_derived_from_thrust_and_tilt_with_margin(scene):
    lim = robots.make(UavRobotConfig(), scene).limits
    a_h = 0.75 * GRAVITY * math.tan(math.radians(35)) / math.sqrt(2)  # 3.64 m/s^2 per axis
    assert lim.a_max == pytest.approx((a_h, a_h, 0.75 * GRAVITY / 2))
    assert lim.v_max == (3.0, 3.0, 1.5) and lim.yaw_rate_max == 1.5 and lim.yaw_acc_max == 3.0
    # the box corner (both horizontal axes and up at once) needs 59 % of full thrust, a 35 deg tilt at most
    corner = math.hypot(math.sqrt(2) * a_h, GRAVITY + lim.a_max[2])
    assert corner < 0.75 * 2.5 * GRAVITY
    # a weak frame: T/W 1.3 can tilt only acos(1/1.3) = 39.7 deg and hold altitude; up 0.3 g
    weak = robots.make(UavRobotConfig(thrust_to_weight=1.3, max_tilt_deg=60), scene).limits
    assert weak.a_max[0] == pytest.approx(0.75 * GRAVITY * math.tan(math.acos(1 / 1.3)) / math.sqrt(2))
    assert weak.a_max[2] == pytest.approx(0.75 * 0.3 * GRAVITY)
    given = LimitsConfig(v_max=(1, 1, 1), a_max=(2, 2, 2), yaw_rate_max=1, yaw_acc_max=1)
    assert robots.make(UavRobotConfig(limits=given), scene).limits.a_max == (2, 2, 2)


def test_hover_thrust_holds_still_and_reset_places_the_body(robot):
    robot.reset(Pose(1.0, -2.0, 1.5, 0.7))
    fly(robot, [robot.hover_thrust] * 4, 10.0)
    s = robot.state()
    assert s.t == pytest.approx(10.0)
    assert (s.pose.x, s.pose.y, s.pose.z, s.pose.yaw) == pytest.approx((1.0, -2.0, 1.5, 0.7), abs=1e-9)
    assert robot.failure() is None and robot.saturation_fraction == 0.0


def test_rotor_layout_is_drakes_plus_frame(robot):
    """Rotor 0 front, 1 left, 2 rear, 3 right; rotors 0 and 2 make positive yaw moment."""
    h, d = robot.hover_thrust, 0.02
    for thrusts, axis in (((h, h + d, h, h - d), 0), ((h - d, h, h + d, h), 1), ((h + d, h - d, h + d, h - d), 2)):
        robot.reset(Pose(z=1.0))
        fly(robot, thrusts, 0.05)
        w = np.array(robot.state().angular_velocity)
        assert w[axis] > 0 and np.abs(np.delete(w, axis)).max() < 1e-9 * abs(w[axis]) + 1e-12
    # left rotor harder -> positive roll -> the thrust leans to -y: the body drifts right
    robot.reset(Pose(z=1.0))
    fly(robot, (h, h + d, h, h - d), 0.3)
    assert robot.state().pose.roll > 0 and robot.state().velocity[1] < 0


def test_thrusts_are_clipped_and_saturation_is_measured(robot):
    robot.reset(Pose(z=2.0))
    fly(robot, [robot.hover_thrust] * 4, 0.5)
    fly(robot, [10.0, 10.0, 10.0, 10.0], 0.5)  # above thrust_max: clipped to full thrust
    assert robot.saturated and np.all(robot.thrusts == robot.thrust_max)
    assert robot.saturation_fraction == pytest.approx(0.5)
    acc = 4 * robot.thrust_max / 0.775 - GRAVITY  # 14.7 m/s^2 up
    assert robot.state().velocity[2] == pytest.approx(0.5 * acc, rel=1e-6)
    robot.apply(RotorCommand((-1.0, 2.0, 2.0, 2.0)))
    assert robot.saturated and robot.thrusts[0] == 0.0
    with pytest.raises(TypeError):
        robot.apply(TwistCommand(1.0))
    with pytest.raises(ValueError):
        robot.apply(RotorCommand((1.0, math.nan, 1.0, 1.0)))
    with pytest.raises(ValueError):
        robot.apply(RotorCommand((1.0, 1.0, 1.0)))


def test_state_reports_world_rates(robot):
    robot.reset(Pose(z=1.0, yaw=2.0))
    h, d = robot.hover_thrust, 0.05
    fly(robot, (h + d, h - d, h + d, h - d), 0.5)  # pure yaw moment: spins up about world z
    s = robot.state()
    assert s.yaw_rate == pytest.approx(s.angular_velocity[2]) and s.yaw_rate > 0
    assert -math.pi <= s.pose.yaw < math.pi
    assert s.angular_velocity[2] == pytest.approx(4 * 0.0245 * d / 0.0035 * 0.5, rel=1e-6)


def test_advance_keeps_the_clock_for_uneven_steps(robot):
    robot.reset(Pose(z=1.0))
    for _ in range(300):
        robot.advance(1 / 300)  # 1.667 physics steps each
    assert robot.state().t == pytest.approx(1.0, abs=robot.physics_dt / 2)


def test_tilt_beyond_the_limit_is_a_crash(robot):
    robot.reset(Pose(z=3.0))
    h = robot.hover_thrust
    fly(robot, (h, h + 1.0, h, h - 1.0), 0.05)
    assert robot.failure() is None
    fly(robot, (h, h + 1.0, h, h - 1.0), 0.5)  # rolls past 80 deg in ~0.11 s
    outcome, reason = robot.failure()
    assert outcome == Outcome.CRASHED and "tilt" in reason
    fly(robot, [h] * 4, 0.2)
    assert robot.failure()[1] == reason  # sticky until reset
    robot.reset(Pose(z=3.0))
    assert robot.failure() is None


def test_ground_strike_is_a_crash_and_a_soft_touchdown_is_not(robot):
    robot.reset(Pose(z=1.0))
    fly(robot, [0.0] * 4, 1.0)  # free fall from 1 m: 4.4 m/s at the floor
    outcome, reason = robot.failure()
    assert outcome == Outcome.CRASHED and "ground strike" in reason
    assert robot.state().pose.z == pytest.approx(GEAR_HEIGHT)
    robot.reset(Pose(z=0.2))
    fly(robot, [0.95 * robot.hover_thrust] * 4, 2.0)  # settles at 0.2 m/s^2 down: 0.27 m/s at touchdown
    assert robot.failure() is None and robot.state().pose.z == pytest.approx(GEAR_HEIGHT)
    robot.reset(Pose(z=0.0))  # on the gear, not yet flying: resting on the floor is fine
    fly(robot, [0.0] * 4, 0.5)
    assert robot.failure() is None and not robot.took_off and robot.state().pose.z == GEAR_HEIGHT


def test_obstacle_tops_from_the_scene_are_crashes(robot, monkeypatch):
    # a 0.98 m high table beyond x = 0.5 m; open floor (0) elsewhere
    monkeypatch.setattr(robot.scene, "obstacle_height", lambda xy, radius: 0.98 if xy[0] > 0.5 else 0.0)
    robot.reset(Pose(z=1.0))
    assert robot.failure() is None
    robot.reset(Pose(x=1.0, z=1.1))  # 5 cm margin below the centre: clear of the top
    assert robot.failure() is None
    fly(robot, [0.9 * robot.hover_thrust] * 4, 0.5)  # sinks 12 cm onto the table
    outcome, reason = robot.failure()
    assert outcome == Outcome.CRASHED and "obstacle" in reason


def test_mirror_follows_the_state_and_reports_contacts():
    scene = scenes.make(EmptySceneConfig(size=10.0), 0)  # a world of its own: no other test's mirrors in it
    robot = robots.make(UavRobotConfig(), scene)
    robot.reset(Pose(0.5, 0.5, 1.0, 0.4))
    h, d = robot.hover_thrust, 0.01
    fly(robot, (h, h + d, h, h - d), 0.3)
    s = robot.state()
    pos, quat = p.getBasePositionAndOrientation(robot.body_id, physicsClientId=scene.client)
    assert pos == pytest.approx((s.pose.x, s.pose.y, s.pose.z), abs=1e-9)
    assert p.getEulerFromQuaternion(quat) == pytest.approx((s.pose.roll, s.pose.pitch, s.pose.yaw), abs=1e-6)
    col = p.createCollisionShape(p.GEOM_BOX, halfExtents=[0.2, 0.2, 0.2], physicsClientId=scene.client)
    p.createMultiBody(0, col, basePosition=[3.0, 0.0, 1.0], physicsClientId=scene.client)
    try:
        robot.reset(Pose(x=0.0, z=1.0))
        assert not scene.in_collision(robot.body_id)
        robot.reset(Pose(x=2.9, z=1.0))
        assert scene.in_collision(robot.body_id)
    finally:
        scene.close()


def test_wind_pushes_through_drag_only(scene):
    def drift(**wind) -> np.ndarray:
        body = robots.make(UavRobotConfig(wind=wind), scene)
        body.reset(Pose(z=2.0))
        fly(body, [body.hover_thrust] * 4, 2.0)
        return np.array(body.state().velocity)

    assert np.abs(drift(velocity=(3.0, 0.0, 0.0))).max() == 0.0  # no drag: wind has nothing to push on
    v = drift(velocity=(3.0, 0.0, 0.0), drag=0.2)
    # v_x = w (1 - exp(-c t / m)) = 3 (1 - exp(-0.516)) = 1.21 m/s
    assert v[0] == pytest.approx(3.0 * (1 - math.exp(-0.2 * 2.0 / 0.775)), rel=1e-3)
    assert abs(v[1]) < 1e-12 and abs(v[2]) < 1e-9
    gusty = drift(velocity=(0.0, 0.0, 0.0), drag=0.2, gust_std=1.0)
    assert np.abs(gusty).max() > 0.05 and np.array_equal(gusty, drift(velocity=(0, 0, 0), drag=0.2, gust_std=1.0))


def test_gusts_are_seeded_by_the_scene():
    def run(seed: int) -> np.ndarray:
        world = scenes.make(EmptySceneConfig(size=10.0), seed)
        try:
            body = robots.make(UavRobotConfig(wind={"drag": 0.2, "gust_std": 1.0}), world)
            body.reset(Pose(z=2.0))
            fly(body, [body.hover_thrust] * 4, 1.0)
            return np.array(body.state().velocity)
        finally:
            world.close()

    assert np.array_equal(run(3), run(3)) and not np.array_equal(run(3), run(4))
