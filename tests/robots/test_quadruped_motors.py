"""The A1 profile: its joint motors' torque-speed envelope, the profile's keys, and the envelope acting in Drake."""

from __future__ import annotations

import numpy as np
import pytest

from lab.testing import make_robot
from lab.types import Outcome, Pose, TwistCommand
from robots.quadruped.config import QuadrupedRobotConfig
from robots.quadruped.motors import limit_feedforward, torque_bounds

A1_EFFORT = np.array([20.0, 55.0, 55.0])  # the URDF's hip, thigh, calf effort limits [N m]


def test_envelope_is_the_dc_motor_line_capped_by_the_effort_limit() -> None:
    lo, hi = torque_bounds(np.array([0.0, 10.5, 21.0, 30.0]), 33.5, 21.0, np.array(55.0))
    np.testing.assert_allclose(hi, [33.5, 16.75, 0.0, -33.5 * 9 / 21])  # driving: falls to 0 at 21 rad/s
    np.testing.assert_allclose(lo, [-33.5, -50.25, -55.0, -55.0])  # braking: more, up to the effort limit
    lo, hi = torque_bounds(np.zeros(3), 33.5, 21.0, A1_EFFORT)
    np.testing.assert_allclose(hi, [20.0, 33.5, 33.5])  # the hip's URDF limit is below the motor's stall


def test_limit_feedforward_moves_only_the_saturated_joints() -> None:
    pd = np.array([10.0, 40.0, -5.0])
    ff = np.array([1.0, 2.0, -1.0])
    out, saturated = limit_feedforward(pd, ff, np.array([0.0, 10.5, 0.0]), 33.5, 21.0, A1_EFFORT)
    np.testing.assert_allclose(pd + out, [11.0, 16.75, -6.0])
    assert saturated.tolist() == [False, True, False]


def test_a1_profile_fills_multibody_and_the_file_wins_one_level_deep() -> None:
    cfg = QuadrupedRobotConfig.model_validate({"profile": "a1", "multibody": {"kp": 40.0}})
    assert cfg.fidelity == "multibody"
    assert (cfg.multibody.motor_stall_torque, cfg.multibody.motor_no_load_speed) == (33.5, 21.0)
    assert cfg.multibody.kp == 40.0
    assert QuadrupedRobotConfig().multibody.motor_stall_torque is None  # ideal: the URDF limits alone
    with pytest.raises(ValueError, match="go together"):
        QuadrupedRobotConfig.model_validate({"multibody": {"motor_stall_torque": 10.0}})


def walk(body, seconds: float, vx: float = 1.0) -> float:
    """Walk at ``vx`` [m/s] for ``seconds``; the mean forward speed over the second half [m/s]."""
    body.reset(Pose())
    body.apply(TwistCommand(vx, 0.0, 0.0))
    xs = []
    for _ in range(round(seconds / 0.1)):
        body.advance(0.1)
        xs.append(body.state().pose.x)
    half = len(xs) // 2
    return (xs[-1] - xs[half - 1]) / (seconds - half * 0.1)


def test_a1_motors_walk_like_ideal_ones_at_1_m_s_and_saturate_when_heavy() -> None:
    ideal = make_robot("quadruped", fidelity="multibody")
    a1 = make_robot("quadruped", profile="a1")
    heavy = make_robot("quadruped", profile="a1", multibody={"mass_scale": 2.0})
    try:
        v_ideal, v_a1 = walk(ideal, 3.0), walk(a1, 3.0)
        # Measured: joints peak at 15.5 rad/s walking at 1 m/s, where the envelope still covers the PD's torque
        assert v_a1 == pytest.approx(v_ideal, abs=0.01) and v_a1 > 0.95
        assert a1.actuator_metrics()["motor_saturation"] < 0.01 and ideal.actuator_metrics() == {}
        walk(heavy, 3.0)
        assert heavy.actuator_metrics()["motor_saturation"] > 0.0 and heavy.failure() is None
    finally:
        for body in (ideal, a1, heavy):
            body.scene.close()


def test_motors_too_weak_to_stand_are_a_fall() -> None:
    weak = make_robot("quadruped", profile="a1", multibody={"motor_stall_torque": 2.0, "motor_no_load_speed": 21.0})
    try:
        weak.reset(Pose())
        weak.apply(TwistCommand(0.0))
        weak.advance(2.0)
        assert weak.failure() is not None and weak.failure()[0] == Outcome.FELL
        assert weak.actuator_metrics()["motor_saturation"] > 0.5
    finally:
        weak.scene.close()
