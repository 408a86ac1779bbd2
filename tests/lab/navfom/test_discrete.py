"""Discrete Habitat actions to atomic operations and to body-frame waypoints, against hand-computed poses."""

from __future__ import annotations

import math

import numpy as np
import pytest

from lab.navfom.discrete import actions_to_waypoints, atomic_steps, to_waypoints
from lab.types import VALID_DIMS, Family, Pose

D15 = math.radians(15)


def test_atomic_expansion_of_r2r_and_rxr_sizes():
    assert atomic_steps(["MOVE_FORWARD"]) == ["MOVE_FORWARD"] * 2  # default 0.25 m
    assert atomic_steps([("MOVE_FORWARD", 0.125)]) == ["MOVE_FORWARD"]
    assert atomic_steps([("TURN_LEFT", 30), ("turn_right", 15)]) == ["TURN_LEFT", "TURN_LEFT", "TURN_RIGHT"]
    assert atomic_steps(["TURN_RIGHT"]) == ["TURN_RIGHT"]  # default 15 degrees
    assert atomic_steps([("MOVE_FORWARD", 0.375), ("TURN_LEFT", 45.0)]) == ["MOVE_FORWARD"] * 3 + ["TURN_LEFT"] * 3


def test_stop_ends_the_accumulation():
    assert atomic_steps(["MOVE_FORWARD", "STOP", "MOVE_FORWARD"]) == ["MOVE_FORWARD"] * 2
    assert atomic_steps([("STOP", 0)]) == []
    with pytest.raises(ValueError, match="not a positive multiple"):
        atomic_steps(["STOP", ("TURN_LEFT", 20)])  # validated even after STOP


@pytest.mark.parametrize(
    ("action", "match"),
    [
        (("MOVE_FORWARD", 0.3), r"MOVE_FORWARD amount 0.3 m is not a positive multiple of the atomic 0.125 m"),
        (("TURN_LEFT", 20), r"TURN_LEFT amount 20.0 deg is not a positive multiple of the atomic 15.0 deg"),
        (("TURN_RIGHT", 0), "not a positive multiple"),
        (("MOVE_FORWARD", -0.25), "not a positive multiple"),
        (("MOVE_FORWARD", float("nan")), "not a positive multiple"),
        (("STOP", 1.0), "STOP takes no amount"),
        ("JUMP", "unknown action 'JUMP'"),
        (("MOVE_FORWARD",), "name or a"),
        (3, "name or a"),
    ],
)
def test_bad_actions_raise(action, match):
    with pytest.raises(ValueError, match=match):
        atomic_steps([action])


def test_forward_forward_left():
    wp = actions_to_waypoints([("MOVE_FORWARD", 0.25), ("TURN_LEFT", 15)])
    expected = np.array([[0.125, 0, 0, 0], [0.25, 0, 0, 0]] + [[0.25, 0, 0, D15]] * 6)
    np.testing.assert_allclose(wp, expected, atol=1e-12)
    assert wp[2, 3] == pytest.approx(0.2618, abs=1e-4)


def test_turn_then_forward_moves_along_the_new_heading():
    wp = actions_to_waypoints([("TURN_LEFT", 90), ("MOVE_FORWARD", 0.25), ("TURN_RIGHT", 30)])
    h = math.pi / 2
    expected = [
        [0, 0, 0, D15],
        [0, 0, 0, 2 * D15],
        [0, 0, 0, 3 * D15],
        [0, 0, 0, 4 * D15],
        [0, 0, 0, 5 * D15],
        [0, 0, 0, h],
        [0, 0.125, 0, h],
        [0, 0.25, 0, h],  # the 8th atomic op; the right turn falls after the horizon
    ]
    np.testing.assert_allclose(wp, expected, atol=1e-12)


def test_right_turn_is_negative_yaw_and_diagonal_moves():
    wp = actions_to_waypoints([("TURN_RIGHT", 45), ("MOVE_FORWARD", 0.125)])
    c, s = 0.125 * math.cos(math.radians(45)), 0.125 * math.sin(math.radians(45))
    np.testing.assert_allclose(wp[2], [0, 0, 0, -math.radians(45)], atol=1e-12)
    np.testing.assert_allclose(wp[3], [c, -s, 0, -math.radians(45)], atol=1e-12)
    np.testing.assert_allclose(wp[7], wp[3])  # padded with the last pose


def test_stop_and_empty_give_the_zero_plan():
    np.testing.assert_array_equal(actions_to_waypoints([]), np.zeros((8, 4)))
    np.testing.assert_array_equal(actions_to_waypoints(["STOP", "MOVE_FORWARD"]), np.zeros((8, 4)))
    wp = actions_to_waypoints([("MOVE_FORWARD", 0.125), "STOP", ("MOVE_FORWARD", 1.0)])
    np.testing.assert_allclose(wp, [[0.125, 0, 0, 0]] * 8)


def test_long_forward_and_other_horizons():
    wp = actions_to_waypoints([("MOVE_FORWARD", 2.0)])  # 16 atomic moves, first 8 kept
    np.testing.assert_allclose(wp[:, 0], 0.125 * np.arange(1, 9))
    assert actions_to_waypoints(["MOVE_FORWARD"], num_waypoints=3).shape == (3, 4)
    with pytest.raises(ValueError, match="num_waypoints"):
        actions_to_waypoints([], num_waypoints=0)
    # a full circle of 24 atomic turns keeps the yaw cumulative (unwrapped)
    assert actions_to_waypoints([("TURN_LEFT", 360)], num_waypoints=24)[-1, 3] == pytest.approx(2 * math.pi)


def test_to_waypoints_is_an_indoor_plan():
    origin = Pose(1.0, 2.0, 0.0, math.pi / 2)
    plan = to_waypoints([("MOVE_FORWARD", 0.25)], origin, t_obs=3.5)
    assert plan.valid == VALID_DIMS[Family.INDOOR] and plan.origin == origin and plan.t_obs == 3.5
    np.testing.assert_allclose(plan.world()[1], [1.0, 2.25, 0.0, math.pi / 2], atol=1e-12)
    assert to_waypoints(["STOP"]).is_stop()
