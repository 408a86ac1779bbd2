"""Degenerate inputs: every one returns a usable reference with the expected status and flags."""

from __future__ import annotations

import math

import numpy as np
import pytest

from lab.timing import limit_ratio, parameterize
from lab.timing.path import default_reach, reach_for
from lab.types import Family, Limits, Pose, RobotState, Waypoints
from tests.lab.timing.helpers import GROUND, LIMITS, UAV, moving, straight


def usable(ref, limits: Limits = LIMITS) -> None:
    """Finite arrays, within the limits, at rest at the end."""
    assert np.isfinite(ref.q).all() and np.isfinite(ref.qd).all() and np.isfinite(ref.qdd).all()
    assert max(limit_ratio(ref, limits)) <= 1.0 + 1e-6
    np.testing.assert_allclose(ref.qd[-1], 0.0, atol=1e-9)


def with_rows(rows: dict[int, tuple[float, float, float, float]], base: Waypoints | None = None) -> Waypoints:
    pts = np.array((base or straight(1.6)).points)
    for i, row in rows.items():
        pts[i] = row
    return Waypoints(pts, GROUND)


def test_nan_rows_are_dropped() -> None:
    plan = with_rows({2: (math.nan, 0, 0, 0), 5: (0.5, math.nan, 0, 0)})
    ref = parameterize(plan, moving(Pose(), forward=0.3), LIMITS)
    assert ref.status == "toppra" and "nonfinite" in ref.flags
    usable(ref)
    assert ref.q[-1, 0] == pytest.approx(1.6, abs=0.01)


def test_inf_rows_are_dropped() -> None:
    plan = with_rows({0: (math.inf, 0, 0, 0), 7: (1.0, 0, 0, -math.inf)})
    ref = parameterize(plan, moving(Pose()), LIMITS)
    assert "nonfinite" in ref.flags
    usable(ref)
    assert ref.q[-1, 0] == pytest.approx(1.4, abs=0.01)  # the last finite waypoint


def test_all_nan_gives_a_stop_reference() -> None:
    plan = Waypoints(np.full((8, 4), math.nan), GROUND)
    ref = parameterize(plan, moving(Pose(), forward=0.5), LIMITS)
    assert ref.status == "stop" and "nonfinite" in ref.flags
    usable(ref)


def test_duplicate_and_current_pose_waypoints_are_removed() -> None:
    pts = np.array(straight(1.6).points)
    pts[0] = 0.0  # the current pose itself
    pts[3] = pts[2]  # an exact repeat
    pts[5] = pts[4] + 1e-4  # a near repeat (0.1 mm)
    ref = parameterize(Waypoints(pts), moving(Pose()), LIMITS)
    assert ref.status == "toppra" and "duplicates" in ref.flags
    usable(ref)
    assert ref.q[-1, 0] == pytest.approx(1.6, abs=0.01)


def test_a_near_duplicate_goal_replaces_the_waypoint_before_it() -> None:
    pts = np.array(straight(1.6).points)
    pts[7] = pts[6] + (5e-4, 0.0, 0.0, 1e-3)  # 0.5 mm and 1 mrad past the 7th: the goal is kept, not the 7th
    ref = parameterize(Waypoints(pts), moving(Pose()), LIMITS)
    assert "duplicates" in ref.flags
    np.testing.assert_allclose(ref.q[-1], pts[7], atol=1e-12)


def test_all_waypoints_at_the_current_pose_hold_it() -> None:
    pose = Pose(1.0, 2.0, 0.0, 0.3)
    plan = Waypoints(np.full((8, 4), 2e-3), GROUND, pose)  # not a stop plan (> 1e-3) but within 1 cm
    ref = parameterize(plan, moving(pose), LIMITS)
    assert ref.status == "stop" and {"duplicates", "too_short"} <= set(ref.flags)
    assert len(ref.q) == 1
    np.testing.assert_array_equal(ref.q[0], pose.as_array())


def test_single_remaining_waypoint_is_a_straight_move() -> None:
    pts = np.full((8, 4), math.nan)
    pts[4] = (0.8, 0.0, 0.0, 0.0)
    ref = parameterize(Waypoints(pts, GROUND), moving(Pose()), LIMITS)
    assert ref.status == "toppra" and "nonfinite" in ref.flags
    usable(ref)
    np.testing.assert_allclose(ref.q[-1], [0.8, 0.0, 0.0, 0.0], atol=1e-9)
    np.testing.assert_allclose(ref.q[:, 1], 0.0, atol=1e-12)  # a straight line


def test_stop_plan_at_rest_holds_the_current_pose() -> None:
    pose = Pose(3.0, -1.0, 0.0, 2.0)
    ref = parameterize(Waypoints.stop(GROUND, Pose()), RobotState(5.0, pose), LIMITS)
    assert ref.status == "stop" and ref.flags == ()
    assert len(ref.q) == 1 and ref.t0 == 5.0
    np.testing.assert_array_equal(ref.q[0], pose.as_array())
    s = ref.sample(9.0)
    assert s.position == (3.0, -1.0, 0.0) and s.velocity == (0.0, 0.0, 0.0)


@pytest.mark.parametrize("speed", [0.2, 0.7])
def test_stop_plan_brakes_straight_along_the_motion(speed: float) -> None:
    pose = Pose(1.0, 1.0, 0.0, 0.6)
    state = moving(pose, forward=speed)
    ref = parameterize(Waypoints.stop(GROUND, pose), state, LIMITS)
    assert ref.status == "stop"
    usable(ref)
    np.testing.assert_allclose(ref.qd[0, :3], state.velocity, atol=1e-12)  # starts at the current velocity
    assert ref.duration == pytest.approx(speed / 1.0, abs=0.011)  # full braking at a_max
    travelled = ref.q[-1, :2] - ref.q[0, :2]
    assert np.linalg.norm(travelled) == pytest.approx(speed**2 / 2.0, rel=1e-3)
    heading = np.array([math.cos(0.6), math.sin(0.6)])
    assert abs(np.cross(heading, travelled)) < 1e-6  # on the line of motion
    assert np.all(np.diff(np.linalg.norm(ref.qd[:, :2], axis=1)) <= 1e-12)  # speed never rises


def test_stop_plan_while_turning_brakes_along_the_arc_within_limits() -> None:
    pose = Pose(0.0, 0.0, 0.0, 0.0)
    state = moving(pose, forward=0.6, yaw_rate=1.2)
    ref = parameterize(Waypoints.stop(GROUND, pose), state, LIMITS)
    assert ref.status == "stop"
    usable(ref)
    np.testing.assert_allclose(ref.qd[0], [0.6, 0.0, 0.0, 1.2], atol=1e-12)
    v, _ = ref.heading_frame_rates()
    np.testing.assert_allclose(v[:, 1], 0.0, atol=1e-12)  # no sideways slip: it stays on its arc


def test_stop_plan_faster_than_the_limits_is_clipped() -> None:
    state = moving(Pose(), forward=1.4, yaw_rate=2.0)
    ref = parameterize(Waypoints.stop(GROUND, Pose()), state, LIMITS)
    assert ref.status == "stop" and "start_velocity_clipped" in ref.flags
    usable(ref)
    assert ref.qd[0, 0] == pytest.approx(0.7)


def test_far_waypoints_are_pulled_in_along_their_ray() -> None:
    pts = np.array(straight(1.6).points)
    pts[6] = (1e6, 1e6, 0, 0)
    pts[7] = (5e5, 0.0, 0, 0)
    ref = parameterize(Waypoints(pts), moving(Pose()), LIMITS, max_reach=4.0)
    assert "clipped" in ref.flags
    usable(ref)
    np.testing.assert_allclose(ref.q[-1, :2], [4.0, 0.0], atol=1e-9)  # on the ray, at the reach
    d6 = np.hypot(ref.q[:, 0] - 4 / math.sqrt(2), ref.q[:, 1] - 4 / math.sqrt(2)).min()
    assert d6 < 0.02


def test_default_reach_never_clips_a_legitimate_plan() -> None:
    assert default_reach(GROUND) == reach_for(Family.CAR) == pytest.approx(203.2)
    assert default_reach(UAV) == reach_for(Family.UAV)
    pts = np.array(straight(1.6).points)
    pts[7] = (1e4, 0, 0, 0)
    ref = parameterize(Waypoints(pts), moving(Pose()), LIMITS)
    assert "clipped" in ref.flags and ref.q[-1, 0] == pytest.approx(203.2)


def test_huge_yaw_values_are_unwrapped() -> None:
    pts = np.array(straight(1.6).points)
    pts[:, 3] = 1e9 * 2 * math.pi + 0.1  # 0.1 rad modulo full turns
    ref = parameterize(Waypoints(pts), moving(Pose()), LIMITS)
    usable(ref)
    assert ref.q[-1, 3] == pytest.approx(0.1, abs=1e-3)  # no billion turns


def test_nonfinite_state_is_repaired() -> None:
    state = RobotState(math.nan, Pose(0, 0, 0, 0), (math.nan, 0.0, 0.0), math.inf)
    ref = parameterize(straight(1.0), state, LIMITS)
    assert "nonfinite_state" in ref.flags and ref.t0 == 0.0
    usable(ref)


@pytest.mark.parametrize("scale", [1e-4, 1e4])
def test_extreme_limits(scale: float) -> None:
    lim = Limits(tuple(np.array(LIMITS.v_max) * scale), tuple(np.array(LIMITS.a_max) * scale), 1.5 * scale, 3 * scale)
    ref = parameterize(straight(1.6), moving(Pose(), forward=0.3), lim)
    usable(ref, lim)
    assert len(ref.q) <= 20_000  # tiny limits: a coarser step rather than millions of samples


def test_unknown_reach_for_uav_plan_beyond_it() -> None:
    pts = np.zeros((8, 4))
    pts[:, 2] = np.linspace(10, 80, 8)  # straight up, past 4 x 7.93 m
    ref = parameterize(Waypoints(pts, UAV), RobotState(0.0, Pose()), Limits((2, 2, 1), (2, 2, 1), 1, 1))
    assert "clipped" in ref.flags
    assert ref.q[-1, 2] == pytest.approx(4 * 7.93)


def test_jagged_3d_plan_does_not_crawl():
    """A jagged UAV plan on which toppra's grid pins the speed near zero (hours for 40 m) falls back to the
    trapezoid along the same path, within the limits."""
    pts = [
        [0.97, 0.5, -4.8, 0.05], [1.89, -0.45, -0.18, 0.99], [2.66, 2.92, 6.68, 0.52], [2.92, -2.02, 5.97, 0.65],
        [3.4, -2.12, -1.64, 0.85], [4.37, -1.22, -3.61, 0.76], [5.72, -1.61, -5.63, 0.35], [6.05, 0.07, -2.44, 1.03],
    ]  # fmt: skip
    limits = Limits((3.0, 3.0, 1.5), (3.64, 3.64, 3.68), 1.5, 3.0)
    pose = Pose(0.0, 0.0, 15.0, 0.0)
    ref = parameterize(Waypoints(np.array(pts), (True, True, True, True), pose), RobotState(0.0, pose), limits)
    assert ref.duration < 120.0, (ref.duration, ref.status)
    assert max(limit_ratio(ref, limits)) <= 1.01
    assert np.linalg.norm(ref.q[-1, :3] - pose.to_world(np.array(pts))[-1, :3]) < 0.01
