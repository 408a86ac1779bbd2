"""The twist tracker: the law on synthetic states, and closed loop on the quadruped template."""

from __future__ import annotations

import math

import pytest

from controllers import CONTROLLERS
from controllers.legged import TwistTracker
from controllers.legged.config import TwistTrackerConfig
from lab.protocols import Controller
from lab.testing import assert_tracks, circle, line, make_robot, track
from lab.types import Pose, ReferenceSample, RobotState, TwistCommand

CFG = TwistTrackerConfig()


def ref(x=0.0, y=0.0, yaw=0.0, vx=0.0, vy=0.0, ax=0.0, ay=0.0, w=0.0, yaw_acc=0.0) -> ReferenceSample:
    return ReferenceSample(0.0, (x, y, 0.0), (vx, vy, 0.0), (ax, ay, 0.0), yaw, w, yaw_acc)


def at(x=0.0, y=0.0, yaw=0.0) -> RobotState:
    return RobotState(0.0, Pose(x, y, 0.0, yaw))


def test_registered_and_conforms():
    ctrl = CONTROLLERS.get("twist_tracker")(TwistTrackerConfig(rate_hz=25.0))
    assert isinstance(ctrl, TwistTracker) and isinstance(ctrl, Controller)
    assert ctrl.rate_hz == 25.0 and ctrl.lookahead == pytest.approx(0.02)
    assert TwistTracker().cfg == CFG


def test_feedforward_rotated_into_body_frame():
    ctrl = TwistTracker(lookahead=0.0)
    # World velocity along +y seen by a body heading +y: straight ahead; by one heading +x: to the left.
    cmd = ctrl.command(at(yaw=math.pi / 2), ref(yaw=math.pi / 2, vy=0.5, w=0.3))
    assert (cmd.vx, cmd.vy, cmd.wz) == pytest.approx((0.5, 0.0, 0.3))
    cmd = ctrl.command(at(yaw=0.0), ref(yaw=0.0, vy=0.5))
    assert (cmd.vx, cmd.vy) == pytest.approx((0.0, 0.5))


def test_lookahead_uses_reference_acceleration():
    ctrl = TwistTracker()  # 50 Hz: 10 ms ahead
    cmd = ctrl.command(at(), ref(vx=0.5, ax=2.0, w=0.1, yaw_acc=3.0))
    assert cmd.vx == pytest.approx(0.5 + 0.01 * 2.0) and cmd.wz == pytest.approx(0.1 + 0.01 * 3.0)


def test_position_and_yaw_feedback():
    ctrl = TwistTracker()
    cmd = ctrl.command(at(yaw=math.pi / 2), ref(x=0.1, y=0.2, yaw=math.pi / 2))
    # The reference 0.2 m ahead (world +y) and 0.1 m to the right (world +x) of a body heading +y.
    assert (cmd.vx, cmd.vy, cmd.wz) == pytest.approx((CFG.k_pos * 0.2, -CFG.k_pos * 0.1, 0.0))
    # A yaw error across the +-pi seam is wrapped: turn the short way (left, by 0.2 rad).
    cmd = ctrl.command(at(yaw=math.pi - 0.1), ref(yaw=-math.pi + 0.1))
    assert cmd.wz == pytest.approx(CFG.k_yaw * 0.2)


def test_memoryless():
    ctrl = TwistTracker()
    args = (at(0.3, -0.2, 0.4), ref(1.0, 0.5, 0.2, 0.3, 0.1, 0.5, 0.0, 0.2))
    first = ctrl.command(*args)
    ctrl.command(at(5.0, 5.0, 2.0), ref())
    ctrl.reset()
    assert ctrl.command(*args) == first and isinstance(first, TwistCommand)


@pytest.fixture(scope="module")
def quadruped():
    robot = make_robot("quadruped")
    yield robot
    robot.scene.close()


def test_tracks_a_straight_line(quadruped):
    report = track(quadruped, TwistTracker(), line(length=4.0, speed=0.5))  # 10 s: 2 s ramp, 8 s cruise
    print(report)
    assert report.t[-1] == pytest.approx(10.0)
    # Measured: rmse 0.023 m, max 0.052 m (the trot's 1 cm sway and the lag while speeding up).
    assert_tracks(report, rmse_pos=0.03, max_pos=0.08, rmse_yaw=0.01)
    assert quadruped.failure() is None


def test_tracks_a_circle(quadruped):
    report = track(quadruped, TwistTracker(), circle(radius=2.0, speed=0.5))
    print(report)
    # Measured: rmse 0.015 m, max 0.052 m; yaw rmse 0.004 rad, max 0.015 rad.
    assert_tracks(report, rmse_pos=0.025, max_pos=0.08, rmse_yaw=0.006, max_yaw=0.025)
    assert quadruped.failure() is None
    assert abs(report.commands[:, 1]).max() < 0.2  # on a circle the body mostly walks forward
