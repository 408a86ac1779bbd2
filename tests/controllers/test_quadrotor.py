"""SE(3) and TVLQR quadrotor control on the Drake quadrotor: allocation, flatness, closed-loop bounds.

Bounds are about 1.5x what was measured with the schema's default gains at 100 Hz on 500 Hz physics (values
in the comments); errors are 3-D.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import controllers
from controllers.quadrotor import SE3Controller, TVLQRController
from controllers.quadrotor.config import SE3ControllerConfig
from controllers.quadrotor.flatness import attitude_from_force, rotation_from_rpy, rpy_from_rotation
from controllers.quadrotor.params import QuadrotorParams, allocate, mix
from lab.testing import assert_tracks, circle, line, make_robot, step, track
from lab.types import Pose, ReferenceSample, RobotState, RotorCommand
from robots.uav.config import UavRobotConfig

UP = Pose(z=1.0)
PARAMS = QuadrotorParams.from_config(UavRobotConfig())


@pytest.fixture(scope="module")
def robot():
    body = make_robot("uav")
    yield body
    body.scene.close()


def hold(position=(0.0, 0.0, 1.0), yaw: float = 0.0) -> ReferenceSample:
    return ReferenceSample(0.0, position, (0.0, 0.0, 0.0), (0.0, 0.0, 0.0), yaw, 0.0)


def test_registered():
    assert controllers.CONTROLLERS.get("se3") is SE3Controller
    assert controllers.CONTROLLERS.get("tvlqr") is TVLQRController


def test_allocation_hover_and_moment_signs():
    hover = PARAMS.mass * PARAMS.gravity
    thrusts, gave_way = allocate(hover, np.zeros(3), PARAMS)
    assert thrusts == pytest.approx([hover / 4] * 4) and not gave_way
    roll, _ = allocate(hover, np.array([0.01, 0.0, 0.0]), PARAMS)  # positive roll: left rotor (1) harder
    assert roll[1] > roll[3] and roll[0] == roll[2] == pytest.approx(hover / 4)
    pitch, _ = allocate(hover, np.array([0.0, 0.01, 0.0]), PARAMS)  # positive pitch (nose down): rear (2) harder
    assert pitch[2] > pitch[0] and pitch[1] == pitch[3]
    yaw, _ = allocate(hover, np.array([0.0, 0.0, 0.01]), PARAMS)  # positive yaw: rotors 0 and 2
    assert yaw[0] == yaw[2] > yaw[1] == yaw[3]
    # the forward map of Drake's plant recovers what was asked
    for t in (roll, pitch, yaw):
        L, c = PARAMS.arm, PARAMS.k_m / PARAMS.k_f
        got = (t.sum(), L * (t[1] - t[3]), L * (t[2] - t[0]), c * (t[0] - t[1] + t[2] - t[3]))
        assert got[0] == pytest.approx(hover) and np.count_nonzero(np.abs(got[1:]) > 1e-12) == 1


def test_allocation_gives_up_yaw_first_then_thrust():
    t_max = PARAMS.thrust_max
    hover = PARAMS.mass * PARAMS.gravity
    want = np.array([0.05, 0.0, 0.5])  # a roll the rotors can make, a yaw they cannot
    thrusts, gave_way = allocate(hover, want, PARAMS)
    assert gave_way and np.all((thrusts >= 0) & (thrusts <= t_max))
    assert PARAMS.arm * (thrusts[1] - thrusts[3]) == pytest.approx(0.05)  # roll kept exactly
    assert thrusts.sum() == pytest.approx(hover)  # thrust kept
    yaw = PARAMS.k_m / PARAMS.k_f * (thrusts[0] - thrusts[1] + thrusts[2] - thrusts[3])
    assert 0 < yaw < 0.5
    # more roll and pitch than a pair can make: scaled together (direction kept), thrust moves to mid range
    big, _ = allocate(4 * t_max, np.array([2.0, 1.0, 0.0]), PARAMS)
    assert np.all((big >= -1e-12) & (big <= t_max + 1e-12))
    assert (big[1] - big[3]) / (big[2] - big[0]) == pytest.approx(2.0)
    assert mix(hover, want, PARAMS)[0] > t_max  # the exact inverse would exceed the bound


def test_flatness_rates_match_finite_differences():
    ref = circle(0.5, 0.94, 10.0, start=UP)
    m, g = PARAMS.mass, PARAMS.gravity
    snap = np.gradient(ref.qddd, ref.dt, axis=0)

    def at(k: int):
        force, d_force, dd_force = m * (ref.qdd[k, :3] + np.array([0, 0, g])), m * ref.qddd[k, :3], m * snap[k, :3]
        return attitude_from_force(force, d_force, dd_force, ref.q[k, 3], ref.qd[k, 3], ref.qdd[k, 3])

    k, dt = 500, ref.dt
    R0, w0, _ = at(k - 1)
    R1, w1, dw1 = at(k)
    R2, w2, _ = at(k + 1)
    w_fd = R1.T @ (R2 - R0) / (2 * dt)  # hat(Omega)
    assert np.array([w_fd[2, 1], w_fd[0, 2], w_fd[1, 0]]) == pytest.approx(w1, abs=2e-3)
    assert (w2 - w0) / (2 * dt) == pytest.approx(dw1, abs=2e-3)
    assert rotation_from_rpy(*rpy_from_rotation(R1)) == pytest.approx(R1, abs=1e-12)
    R_h, w_h, dw_h = attitude_from_force(np.array([0, 0, m * g]), np.zeros(3), np.zeros(3), 0.7, 0.0, 0.0)
    assert R_h == pytest.approx(rotation_from_rpy(0, 0, 0.7)) and np.abs(w_h).max() == np.abs(dw_h).max() == 0


def test_se3_hover_holds_within_a_centimetre(robot):
    report = track(robot, SE3Controller(), step(0.0, duration=10.0, start=UP))
    assert_tracks(report, max_pos=0.01)  # measured 0
    gusty = make_robot("uav", wind={"velocity": (1.0, 0.0, 0.0), "drag": 0.1, "gust_std": 0.5, "gust_tau": 1.0})
    try:
        report = track(gusty, SE3Controller(), step(0.0, duration=10.0, start=UP))
        assert_tracks(report, max_pos=0.03)  # measured 1.96 cm (0.1 N s/m drag in 1 +- 0.5 m/s wind)
    finally:
        gusty.scene.close()


def test_se3_step_settles_without_overshoot(robot):
    report = track(robot, SE3Controller(), step(1.0, t_step=0.5, duration=6.0, start=UP))
    err = np.linalg.norm(report.executed[:, :3] - report.reference[:, :3], axis=1)
    # measured: within 1 cm 2.67 s after the jump, no overshoot (final 6e-5 m), altitude dips 1.5 cm
    assert report.t[np.nonzero(err > 0.01)[0][-1]] - 0.5 < 3.5
    assert err[-1] < 1e-3 and report.executed[:, 0].max() < 1.0 + 0.005
    assert np.abs(report.executed[:, 2] - 1.0).max() < 0.025


@pytest.mark.parametrize(
    ("speed", "bounds"),
    [
        (0.31, dict(rmse_pos=1.5e-4, max_pos=3.5e-4, rmse_yaw=2e-4)),  # 1.0e-4 / 2.2e-4 m, 1.0e-4 rad
        (0.94, dict(rmse_pos=1.8e-3, max_pos=3e-3, rmse_yaw=4e-3)),  # 1.2e-3 / 2.0e-3 m, 2.6e-3 rad
    ],
)
def test_se3_tracks_the_benchmark_circle(robot, speed, bounds):
    report = track(robot, SE3Controller(), circle(0.5, speed, 10.0, start=UP))
    assert_tracks(report, **bounds)
    assert robot.saturation_fraction == 0.0 and robot.failure() is None


def test_se3_saturates_on_an_infeasible_reference_and_stays_finite(robot):
    """8 m/s around 0.5 m asks for 128 m/s^2: the rotors saturate, the frame lags but stays upright."""
    ctrl, ref = SE3Controller(), circle(0.5, 8.0, 6.0, start=Pose(z=2.0))
    robot.reset(Pose(z=2.0))
    ctrl.bind(robot)
    flags, controller_flags = [], []
    for _ in range(600):
        state = robot.state()
        cmd = ctrl.command(state, ref.sample(state.t))
        assert np.isfinite(cmd.thrusts).all() and np.isfinite(state.pose.as_array()).all()
        robot.apply(cmd)
        flags.append(robot.saturated)
        controller_flags.append(ctrl.saturated)
        robot.advance(0.01)
    assert robot.saturation_fraction == pytest.approx(np.mean(flags)) and robot.saturation_fraction > 0.05  # 0.18
    assert any(controller_flags) and robot.failure() is None
    assert robot.tilt() < math.radians(80)


def test_se3_holds_position_against_a_steady_wind():
    windy = make_robot("uav", wind={"velocity": (3.0, 0.0, 0.0), "drag": 0.2})
    try:
        windy.reset(Pose(z=1.0))
        h = windy.hover_thrust
        for _ in range(200):  # without control the wind carries it off: 1.31 m in 2 s
            windy.apply(RotorCommand((h,) * 4))
            windy.advance(0.01)
        assert windy.state().pose.x > 1.0
        report = track(windy, SE3Controller(), step(0.0, duration=10.0, start=UP))
        # no integral action: the offset is the wind force over the position gain, 0.6 N / (m k_x) = 7.7 cm
        offset = 0.2 * 3.0 / (0.775 * SE3ControllerConfig().k_x[0])
        assert report.executed[-1, 0] == pytest.approx(offset, rel=0.02)
        assert_tracks(report, max_pos=1.5 * offset)  # measured max 7.7 cm
    finally:
        windy.scene.close()


def test_se3_is_deterministic_under_gusts():
    def run() -> np.ndarray:
        body = make_robot("uav", seed=5, wind={"drag": 0.1, "gust_std": 0.5})
        try:
            return track(body, SE3Controller(), circle(0.5, 0.94, 4.0, start=UP)).executed
        finally:
            body.scene.close()

    assert np.array_equal(run(), run())


def test_unbound_controllers_assume_the_default_frame(robot):
    state = RobotState(0.0, UP)
    for ctrl in (SE3Controller(), TVLQRController()):
        cmd = ctrl.command(state, hold())
        assert cmd.thrusts == pytest.approx([PARAMS.hover_thrust] * 4)
    heavy = SE3Controller()
    heavy.bind(UavRobotConfig(mass=1.5))
    assert sum(heavy.command(state, hold()).thrusts) == pytest.approx(1.5 * 9.81)
    with pytest.raises(TypeError):
        heavy.bind(object())


def test_tvlqr_tracks_a_short_circle_and_holds_its_end(robot):
    ctrl, ref = TVLQRController(), circle(0.5, 0.5, 5.0, start=UP)
    report = track(robot, ctrl, ref, settle=1.0)
    assert_tracks(report, rmse_pos=2e-4, max_pos=3e-4)  # measured 7e-5 / 1.3e-4 m
    assert np.linalg.norm(report.executed[-1, :3] - report.reference[-1, :3]) < 1e-4  # 2e-6 m after the end
    assert ctrl.build_seconds > 0.0 and ctrl.solve_error == ""  # about 1 s for this 5 s reference
    assert robot.saturation_fraction == 0.0
    built = ctrl.build_seconds
    ctrl.set_reference(ref)  # the same reference again: nothing to solve
    assert ctrl.build_seconds == built


def test_tvlqr_without_a_reference_holds_the_sample(robot):
    ctrl = TVLQRController()
    ctrl.bind(robot)
    robot.reset(Pose(0.1, 0.0, 1.0, 0.3))
    for _ in range(500):
        state = robot.state()
        robot.apply(ctrl.command(state, hold(yaw=0.0)))
        robot.advance(0.01)
    s = robot.state()
    assert math.dist((s.pose.x, s.pose.y, s.pose.z), (0.0, 0.0, 1.0)) < 1e-3 and abs(s.pose.yaw) < 1e-3


def test_tvlqr_is_deterministic(robot):
    runs = [track(robot, TVLQRController(), line(1.0, 0.5, start=UP)).executed for _ in range(2)]
    assert np.array_equal(*runs)
