"""The unicycle tracking law on synthetic states: feedforward at zero error, the sign of each correction."""

from __future__ import annotations

import math

import pytest
from hypothesis import given
from hypothesis import strategies as st

from controllers import CONTROLLERS
from controllers.unicycle import UnicycleController
from controllers.unicycle.config import UnicycleControllerConfig
from lab.protocols import Controller
from lab.types import Pose, ReferenceSample, RobotState, TwistCommand

CFG = UnicycleControllerConfig()


def ref(x=0.0, y=0.0, yaw=0.0, v=0.0, w=0.0, a=0.0, yaw_acc=0.0) -> ReferenceSample:
    """A reference at (x, y, yaw) moving forward at ``v`` along its heading, turning at ``w``."""
    c, s = math.cos(yaw), math.sin(yaw)
    return ReferenceSample(0.0, (x, y, 0.0), (v * c, v * s, 0.0), (a * c, a * s, 0.0), yaw, w, yaw_acc)


def at(x=0.0, y=0.0, yaw=0.0) -> RobotState:
    return RobotState(0.0, Pose(x, y, 0.0, yaw))


def test_registered_and_conforms():
    ctrl = CONTROLLERS.get("unicycle")(UnicycleControllerConfig(rate_hz=25.0))
    assert isinstance(ctrl, UnicycleController) and isinstance(ctrl, Controller)
    assert ctrl.rate_hz == 25.0 and ctrl.lookahead == pytest.approx(0.02)
    assert UnicycleController().cfg == CFG


@given(
    x=st.floats(-50, 50),
    y=st.floats(-50, 50),
    yaw=st.floats(-10, 10),
    v=st.floats(-1, 1),
    w=st.floats(-2, 2),
)
def test_zero_error_gives_the_feedforward(x, y, yaw, v, w):
    cmd = UnicycleController(lookahead=0.0).command(at(x, y, yaw), ref(x, y, yaw, v, w, a=0.7, yaw_acc=-1.0))
    assert isinstance(cmd, TwistCommand)
    assert (cmd.vx, cmd.vy, cmd.wz) == pytest.approx((v, 0.0, w), abs=1e-9)


def test_acceleration_feedforward_looks_half_a_period_ahead():
    cmd = UnicycleController(CFG).command(at(), ref(v=0.5, w=0.2, a=1.0, yaw_acc=2.0))
    tau = 0.5 / CFG.rate_hz
    assert (cmd.vx, cmd.wz) == pytest.approx((0.5 + tau * 1.0, 0.2 + tau * 2.0))


def test_reference_ahead_speeds_up_and_behind_slows_down():
    ctrl = UnicycleController(lookahead=0.0)
    assert ctrl.command(at(), ref(x=0.1, v=0.5)).vx == pytest.approx(0.5 + CFG.k_x * 0.1)
    assert ctrl.command(at(), ref(x=-0.1, v=0.5)).vx == pytest.approx(0.5 - CFG.k_x * 0.1)
    assert ctrl.command(at(), ref(x=0.1, v=0.5)).wz == pytest.approx(0.0)


def test_reference_to_the_left_turns_left_and_reversing_flips_it():
    ctrl = UnicycleController(lookahead=0.0)
    fwd = ctrl.command(at(), ref(y=0.1, v=0.5))
    assert fwd.wz == pytest.approx(0.5 * CFG.k_y * 0.1) and fwd.wz > 0
    assert ctrl.command(at(), ref(y=0.1, v=-0.5)).wz < 0  # backing up, the nose swings the other way
    assert ctrl.command(at(), ref(y=0.1, v=0.0)).wz == 0.0  # no sideways correction without motion


def test_heading_error_turns_even_at_zero_speed():
    ctrl = UnicycleController(lookahead=0.0)
    cmd = ctrl.command(at(), ref(yaw=0.5))
    assert cmd.wz == pytest.approx(CFG.k_theta * math.sin(0.5)) and cmd.vx == 0.0
    assert ctrl.command(at(), ref(yaw=-0.5)).wz < 0


def test_errors_are_in_the_robot_frame_and_heading_error_is_wrapped():
    e_x, e_y, e_theta = UnicycleController.errors(at(yaw=math.pi / 2), ref(x=0.0, y=1.0, yaw=math.pi / 2))
    assert (e_x, e_y, e_theta) == pytest.approx((1.0, 0.0, 0.0), abs=1e-12)
    e_x, e_y, _ = UnicycleController.errors(at(yaw=math.pi / 2), ref(x=-1.0, y=0.0))
    assert (e_x, e_y) == pytest.approx((0.0, 1.0), abs=1e-12)
    _, _, e_theta = UnicycleController.errors(at(yaw=3.1), ref(yaw=-3.1))
    assert e_theta == pytest.approx(2 * math.pi - 6.2)  # +0.083 rad: the short way round
    assert UnicycleController(lookahead=0.0).command(at(yaw=3.1), ref(yaw=-3.1)).wz > 0


def test_reference_speed_is_the_projection_on_the_reference_heading():
    sideways = ReferenceSample(0.0, (0.0, 0.0, 0.0), (0.0, 0.5, 0.0), (0.0, 0.0, 0.0), 0.0, 0.0)
    assert UnicycleController(lookahead=0.0).command(at(), sideways).vx == pytest.approx(0.0)


@given(angle=st.floats(-math.pi, math.pi), dx=st.floats(-1, 1), dy=st.floats(-1, 1), dyaw=st.floats(-3, 3))
def test_law_is_invariant_to_rotating_the_world(angle, dx, dy, dyaw):
    ctrl = UnicycleController()
    base = ctrl.command(at(), ref(dx, dy, dyaw, v=0.4, w=0.3, a=0.2))
    c, s = math.cos(angle), math.sin(angle)
    turned = ctrl.command(at(yaw=angle), ref(c * dx - s * dy, s * dx + c * dy, dyaw + angle, v=0.4, w=0.3, a=0.2))
    assert (turned.vx, turned.wz) == pytest.approx((base.vx, base.wz), abs=1e-9)


def test_reset_clears_state():
    ctrl = UnicycleController()
    ctrl.command(at(), ref(x=1.0))
    assert ctrl.last_errors != (0.0, 0.0, 0.0)
    ctrl.reset()
    assert ctrl.last_errors == (0.0, 0.0, 0.0)
