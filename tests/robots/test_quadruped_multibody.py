"""The multibody A1 (Drake MultibodyPlant + trot controller): stand, walk, turn, fall, mirror, determinism."""

from __future__ import annotations

import math

import numpy as np
import pybullet as p
import pytest

from controllers.legged import TwistTracker
from lab.bench.track_quadruped import random_plans
from lab.protocols import Embodiment
from lab.testing import line, make_robot, track, turn
from lab.timing import parameterize
from lab.types import Family, Outcome, Pose, RobotState, TwistCommand
from robots.quadruped.leg_kinematics import standing_joint_angles
from robots.quadruped.multibody import MultibodyQuadruped

DT = 0.02  # [s] 50 Hz commands, as the twist tracker sends them


@pytest.fixture(scope="module")
def robot():
    body = make_robot("quadruped", fidelity="multibody")
    yield body
    body.scene.close()


def drive(robot, command: TwistCommand, seconds: float) -> list:
    """Hold ``command`` for ``seconds``; the states after each 50 Hz period."""
    robot.apply(command)
    out = []
    for _ in range(round(seconds / DT)):
        robot.advance(DT)
        out.append(robot.state())
    return out


def test_builds_the_a1_and_conforms(robot):
    assert isinstance(robot, MultibodyQuadruped) and isinstance(robot, Embodiment)
    assert robot.family is Family.INDOOR and robot.fidelity == "multibody"
    assert robot.default_controller == "twist_tracker" and robot.physics_dt == pytest.approx(0.002)
    assert robot.radius == pytest.approx(0.40) and len(robot.rig) == 1
    assert robot.limits.v_max == pytest.approx((0.9, 0.45, 0.05))
    plant = robot.plant
    assert (plant.num_positions(), plant.num_velocities(), plant.num_actuators()) == (19, 18, 12)
    assert robot.a1.total_mass == pytest.approx(12.458, abs=1e-3)


def test_mass_scale_scales_the_plant_not_the_controller():
    body = make_robot("quadruped", fidelity="multibody", multibody={"mass_scale": 1.2})
    try:
        assert body.plant.CalcTotalMass(body.a1.context) == pytest.approx(1.2 * 12.458, abs=1e-3)
        assert body.controller.weight == pytest.approx(12.458 * 9.81)
        s = drive(body, TwistCommand(0.0), 1.0)[-1]
        assert body.failure() is None and abs(body.base_height() - 0.28) < 0.01
        assert math.hypot(s.pose.x, s.pose.y) < 0.01
    finally:
        body.scene.close()


def test_reset_is_a_quiet_stand_at_the_pose(robot):
    robot.reset(Pose(1.0, -2.0, 0.0, 0.5))
    s = robot.state()
    assert s.t == 0.0 and (s.pose.x, s.pose.y, s.pose.yaw) == pytest.approx((1.0, -2.0, 0.5), abs=1e-12)
    assert (
        s.speed == 0.0 and s.pose.roll == pytest.approx(0.0, abs=1e-3) and s.pose.pitch == pytest.approx(0.0, abs=2e-3)
    )
    assert robot.base_height() == pytest.approx(0.28, abs=0.002)  # the contact compresses ~0.3 mm
    assert s.pose.z == pytest.approx(0.0, abs=0.002)
    assert np.abs(robot.joint_positions() - standing_joint_angles(0.28).ravel()).max() < 0.02


def test_stands_still_for_five_seconds(robot):
    robot.reset(Pose(0.5, 0.5, 0.0, 1.0))
    states = drive(robot, TwistCommand(0.0), 5.0)
    xy = np.array([(s.pose.x, s.pose.y) for s in states])
    drift = np.hypot(xy[:, 0] - 0.5, xy[:, 1] - 0.5).max()
    assert drift < 0.02 and robot.failure() is None  # measured: < 1 mm
    assert abs(states[-1].pose.yaw - 1.0) < 0.01 and not robot.controller.schedule.walking
    assert max(abs(s.pose.roll) + abs(s.pose.pitch) for s in states) < math.radians(1)


def test_walks_forward_at_the_commanded_speed(robot):
    robot.reset(Pose())
    states = drive(robot, TwistCommand(0.5), 2.0)
    # The command ramps at cmd_accel = 2 m/s^2: 0.25 s to 0.5 m/s, 0.0625 m short of 1 m.
    want = 0.5 * 2.0 - 0.5 * 0.5 * 0.25
    assert states[-1].pose.x == pytest.approx(want, rel=0.10)  # measured: 0.96 m
    assert abs(states[-1].pose.y) < 0.05 and robot.failure() is None
    assert max(abs(s.pose.z) for s in states) < 0.02  # the trunk holds its height while trotting


def test_tracks_one_metre_with_the_twist_tracker(robot):
    report = track(robot, TwistTracker(), line(length=1.0, speed=0.5))
    print(report)
    final = report.executed[-1]
    assert final[0] == pytest.approx(1.0, rel=0.10) and abs(final[1]) < 0.03  # measured: 1.00 m, 1 mm
    assert report.metrics.rmse_pos < 0.03 and robot.failure() is None  # measured: 0.005 m
    assert report.real_time_factor > 0.0  # its speed is a benchmark (`navlab bench track --robot quadruped`)


def test_walks_sideways(robot):
    robot.reset(Pose())
    s = drive(robot, TwistCommand(0.0, 0.3, 0.0), 2.0)[-1]
    want = 0.3 * 2.0 - 0.5 * 0.3 * 0.2  # ramp at 1.5 m/s^2: 0.2 s
    assert s.pose.y == pytest.approx(want, rel=0.15) and abs(s.pose.x) < 0.05  # measured: 0.59 m, -0.01 m
    assert robot.failure() is None


def test_turns_ninety_degrees_in_place(robot):
    report = track(robot, TwistTracker(), turn(math.pi / 2, 1.0))
    final = report.executed[-1]
    assert math.degrees(abs(final[3] - math.pi / 2)) < 10  # measured: 0.1 deg
    assert np.hypot(report.executed[:, 0], report.executed[:, 1]).max() < 0.05  # measured: 7 mm
    assert robot.failure() is None


def test_shove_beyond_recovery_is_a_fall_sticky_until_reset(robot):
    robot.reset(Pose())
    drive(robot, TwistCommand(0.0), 0.2)
    robot.shove((0.0, 3.0, 0.0))
    states = drive(robot, TwistCommand(0.0), 1.5)
    fall = robot.failure()
    assert fall is not None and fall[0] is Outcome.FELL and "deg" in fall[1]
    drive(robot, TwistCommand(0.0), 0.2)
    assert robot.failure() == fall
    assert any(abs(s.pose.roll) > math.radians(45) for s in states)
    robot.reset(Pose())
    assert robot.failure() is None


def test_small_shove_is_caught(robot):
    robot.reset(Pose())
    drive(robot, TwistCommand(0.0), 0.2)
    robot.shove((1.0, 0.0, 0.0))  # 1 m/s forward: the Raibert term steps under it
    s = drive(robot, TwistCommand(0.0), 2.0)[-1]
    assert robot.failure() is None and abs(robot.base_height() - 0.28) < 0.01 and s.speed < 0.1


def test_sideways_shove_is_caught(robot):
    robot.reset(Pose())
    drive(robot, TwistCommand(0.0), 0.2)
    robot.shove((0.0, 1.0, 0.0))  # 1 m/s sideways: the capture-point step and the attitude feedback catch it
    s = drive(robot, TwistCommand(0.0), 2.0)[-1]
    assert robot.failure() is None and s.speed < 0.1  # (the trunk-frame trot without them rolled over)


def max_tilt(states) -> float:
    """Largest |roll| or |pitch| [deg] over ``states``."""
    return math.degrees(max(max(abs(s.pose.roll), abs(s.pose.pitch)) for s in states))


def test_tracks_a_zig_zag_with_lateral_and_yaw_demands(robot, monkeypatch):
    # Random plan 6 of the tracking bench: 8 indoor waypoints whose timed reference swings the body left and
    # right at up to 0.45 m/s while yawing at up to 1.35 rad/s. The trunk-frame trot rolled about its diagonal
    # support line a little more every step here and fell over at t = 2 s (98 cm RMSE).
    ref = parameterize(random_plans(20)[6], RobotState(0.0, Pose(), (0.0, 0.0, 0.0), 0.0), robot.limits)
    states = []
    advance = robot.advance

    def advance_and_record(dt: float) -> None:
        advance(dt)
        states.append(robot.state())

    monkeypatch.setattr(robot, "advance", advance_and_record)
    report = track(robot, TwistTracker(), ref)
    print(report, f"max tilt {max_tilt(states):.1f} deg")
    assert robot.failure() is None
    assert report.metrics.rmse_pos < 0.05 and max_tilt(states) < 20  # measured: 1.4 cm, 7 deg


# The twists the 50 Hz tracker sent in episode 1 of experiments/quadruped_multibody.yaml (the multibody A1 on
# object-goal navigation), held 0.1 s each: a turn on the spot, a walk at up to 0.95 m/s with the command
# jumping at every 2 Hz replan, then a slow-down near the goal while the plan turns (yaw rate to 2 rad/s).
# The trunk-frame trot fell there at t = 6.1 s in closed loop; replayed open loop it tilts to 34 deg.
EPISODE_TWISTS = (
    (0, 0, 0), (0, 0, -0.26), (0, 0, -0.66), (0, 0, -1.01), (0, 0, -1.36), (0.01, 0, -1.35), (0, 0, -1.36),
    (0.02, 0, -1.41), (0, 0.01, -1.27), (-0.01, 0, -1.31), (0, 0, -1.39), (0.09, -0.01, -0.62),
    (0.22, 0.01, -0.41), (0.37, 0.03, -0.46), (0.5, 0.02, -0.79), (0.48, 0.04, -0.94), (0.59, 0, -1.11),
    (0.55, -0.01, -0.78), (0.66, -0.02, -0.39), (0.79, -0.02, -0.09), (0.92, 0.01, 0.05), (0.75, -0.04, -0.01),
    (0.86, -0.04, -0.02), (0.91, 0.02, 0.04), (0.93, 0.01, 0.03), (0.91, -0.01, 0), (0.68, -0.05, -0.15),
    (0.85, -0.04, -0.1), (0.93, 0.08, 0.24), (0.95, 0.02, -0.07), (0.94, 0.03, -0.07), (0.4, 0.09, 0.15),
    (0.47, 0.12, 0.46), (0.4, -0.01, 0.01), (0.58, -0.07, -0.33), (0.74, 0, -0.02), (0.43, -0.02, 0.11),
    (0.53, 0.14, 0.42), (0.65, 0.17, 0.43), (0.86, 0.14, 0.29), (0.98, 0.08, 0.1), (0.48, 0.07, 0.11),
    (0.57, 0.08, -0.24), (0.61, -0.07, -0.29), (0.82, -0.18, -0.34), (0.86, -0.08, -0.03), (0.33, -0.05, -0.74),
    (0.3, -0.14, -0.45), (0.19, -0.15, -0.14), (0.16, -0.12, 0.26), (0.25, -0.05, 0.9), (-0.01, -0.17, 0.12),
    (0.05, -0.04, 0.67), (0.13, 0.09, 1.38), (0.19, 0.18, 1.74), (0.26, 0.24, 2.04), (0.2, 0.05, 0.91),
    (0.16, 0.05, 1.43), (0.07, 0.05, 1.68), (0.02, 0.06, 1.85), (0.01, 0.09, 2.05), (0.16, 0.09, 0.39),
)  # fmt: skip


def test_rides_out_the_twists_of_an_object_goal_episode(robot):
    robot.reset(Pose())
    states = []
    for twist in EPISODE_TWISTS:
        states += drive(robot, TwistCommand(*twist), 0.1)
    print(f"max tilt {max_tilt(states):.1f} deg")
    assert robot.failure() is None and max_tilt(states) < 20  # measured: 12 deg


def test_mirror_follows_the_plant(robot):
    robot.reset(Pose(0.3, 0.2, 0.0, 0.4))
    drive(robot, TwistCommand(0.4, 0.1, 0.3), 0.7)
    trunk = robot.a1.trunk.EvalPoseInWorld(robot.a1.context)
    assert np.allclose(robot.mirror.trunk_origin(), trunk.translation(), atol=1e-9)
    _, quat = p.getBasePositionAndOrientation(robot.body_id, physicsClientId=robot.client)
    rot = np.asarray(p.getMatrixFromQuaternion(quat)).reshape(3, 3)
    assert np.allclose(rot, trunk.rotation().matrix(), atol=1e-9)
    angles = [s[0] for s in p.getJointStates(robot.body_id, robot.mirror.joints, physicsClientId=robot.client)]
    assert np.allclose(angles, robot.joint_positions(), atol=1e-12)
    assert not robot.scene.in_collision(robot.body_id)


def test_floor_height_shifts_everything(robot):
    robot.reset(Pose(0.0, 0.0, 0.5, 0.0))
    s = drive(robot, TwistCommand(0.0), 0.2)[-1]
    assert s.pose.z == pytest.approx(0.5, abs=0.002) and robot.base_height() == pytest.approx(0.78, abs=0.002)
    assert robot.mirror.trunk_origin()[2] == pytest.approx(0.78, abs=0.002)
    robot.reset(Pose())


def test_clock_and_commands(robot):
    robot.reset(Pose())
    robot.advance(0.003)  # 1.5 steps: rounds to 2 (4 ms)
    robot.advance(0.003)  # 6 ms in all: 3 steps, the clock never drifts
    assert robot.state().t == pytest.approx(0.006)
    robot.advance(0.0)
    assert robot.state().t == pytest.approx(0.006)
    with pytest.raises(TypeError):
        robot.apply((0.5, 0.0, 0.0))
    with pytest.raises(ValueError):
        robot.apply(TwistCommand(float("nan")))
    with pytest.raises(ValueError):
        robot.advance(-0.1)


def test_deterministic(robot):
    runs = []
    for _ in range(2):
        robot.reset(Pose(0.1, 0.0, 0.0, 0.2))
        s = drive(robot, TwistCommand(0.5, 0.1, 0.4), 1.0)[-1]
        runs.append((s.pose.as_array(), s.velocity, robot.joint_positions()))
    assert np.array_equal(runs[0][0], runs[1][0]) and runs[0][1] == runs[1][1]
    assert np.array_equal(runs[0][2], runs[1][2])
