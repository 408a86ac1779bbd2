"""Property-based: for any plan, state and limits, parameterize returns a finite reference within the limits."""

from __future__ import annotations

import math

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from lab.timing import limit_ratio, parameterize
from lab.types import Limits, Pose, RobotState, Waypoints
from tests.lab.timing.helpers import GROUND, UAV

EXTREMES = [math.nan, math.inf, -math.inf, 1e6, -1e6, 1e-9, 0.0, 1e300]
coord = st.one_of(st.floats(-3.0, 3.0), st.sampled_from(EXTREMES))
plans = arrays(np.float64, (8, 4), elements=coord)
smooth_plans = arrays(np.float64, (8, 4), elements=st.floats(-3.0, 3.0))
positive = st.floats(0.05, 5.0)
limits = st.builds(
    Limits,
    v_max=st.tuples(positive, positive, positive),
    a_max=st.tuples(positive, positive, positive),
    yaw_rate_max=positive,
    yaw_acc_max=positive,
)
states = st.builds(
    RobotState,
    t=st.floats(0.0, 100.0),
    pose=st.builds(Pose, st.floats(-10, 10), st.floats(-10, 10), st.floats(-2, 2), st.floats(-10, 10)),
    velocity=st.tuples(st.floats(-2, 2), st.floats(-2, 2), st.floats(-1, 1)),
    yaw_rate=st.floats(-3, 3),
)
masks = st.sampled_from([GROUND, UAV])
STATUSES = ("toppra", "stop")


def check(ref, lim: Limits, state: RobotState) -> None:
    assert ref.status in STATUSES or ref.status.startswith("fallback:")
    assert np.isfinite(ref.q).all() and np.isfinite(ref.qd).all() and np.isfinite(ref.qdd).all()
    r = limit_ratio(ref, lim)
    assert r.velocity <= 1.01 and r.acceleration <= 1.01, (r, ref.status, ref.flags)
    np.testing.assert_allclose(ref.q[0], state.pose.as_array(), atol=1e-9)  # starts where the robot is
    np.testing.assert_allclose(ref.qd[-1], 0.0, atol=1e-9)  # ends at rest


@settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(plans, masks, states, limits)
def test_any_input_gives_a_reference_within_limits(pts, valid, state, lim) -> None:
    waypoints = Waypoints(pts, valid, state.pose)
    check(parameterize(waypoints, state, lim), lim, state)


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(smooth_plans, masks, states, limits, st.floats(-1.0, 1.0), st.floats(-1.0, 1.0))
def test_finite_plans_end_at_their_last_waypoint(pts, valid, state, lim, dx, dyaw) -> None:
    origin = Pose(state.pose.x + dx, state.pose.y, state.pose.z, state.pose.yaw + dyaw)  # latency offset
    waypoints = Waypoints(pts, valid, origin)
    ref = parameterize(waypoints, state, lim, max_reach=100.0)
    check(ref, lim, state)
    if ref.status != "stop":  # stop: every waypoint within 1 cm of the robot, nothing to reach
        goal = waypoints.world()[-1]
        dims = np.asarray(valid[:3])
        # The goal is kept exactly unless it is a near-duplicate (1 mm, or 1 cm of the start, combined length at
        # 0.3 m/rad) of a point it cannot replace; then it ends there, within those bounds.
        assert np.linalg.norm((ref.q[-1, :3] - goal[:3])[dims]) < 0.01
        if valid[3]:
            assert abs(math.remainder(ref.q[-1, 3] - goal[3], 2 * math.pi)) < 0.01 / 0.3


@settings(max_examples=100, deadline=None)
@given(states, limits)
def test_stop_plans_brake_within_limits_and_end_at_rest(state, lim) -> None:
    ref = parameterize(Waypoints.stop(GROUND, state.pose), state, lim)
    assert ref.status == "stop"
    check(ref, lim, state)


car_states = st.builds(
    RobotState,
    t=st.floats(0.0, 100.0),
    pose=st.builds(Pose, st.floats(-100, 100), st.floats(-10, 10), st.just(0.0), st.floats(-4, 4)),
    velocity=st.tuples(st.floats(-40, 40), st.floats(-40, 40), st.just(0.0)),
    yaw_rate=st.floats(-1, 1),
)
car_coord = st.one_of(st.floats(-120.0, 120.0), st.sampled_from(EXTREMES))


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(arrays(np.float64, (8, 4), elements=car_coord), car_states, st.floats(-1.0, 0.0))
def test_any_timed_car_plan_gives_a_reference_within_limits_that_starts_at_the_cars_velocity(pts, state, age):
    car = Limits((40.0, 17.9, 1.0), (5.0, 5.0, 1.0), 0.95, 2.0)
    waypoints = Waypoints(pts, (True, True, False, True), state.pose, state.t + age)  # a plan up to 1 s old
    ref = parameterize(waypoints, state, car, waypoint_dt=0.5)
    assert ref.status in ("timed", "stop")
    assert np.isfinite(ref.q).all() and np.isfinite(ref.qd).all() and np.isfinite(ref.qdd).all()
    r = limit_ratio(ref, car)
    assert r.velocity <= 1.01 and r.acceleration <= 1.01, (r, ref.status, ref.flags)
    np.testing.assert_allclose(ref.q[0, :2], [state.pose.x, state.pose.y], atol=1e-9)
    speed = float(np.hypot(*state.velocity[:2]))
    if "start_velocity_clipped" not in ref.flags and ref.status == "timed":  # no jump at a replan (START_KEPT: 1 %)
        # below 1 mm/s the path's start tangent is free (lab.timing.path.MOVING): only the speed is kept
        np.testing.assert_allclose(ref.qd[0, :2], state.velocity[:2], atol=0.01 * speed + 2e-3)
