"""Timed plans (cars): the reference passes each waypoint at its instant and starts at the robot's velocity."""

from __future__ import annotations

import numpy as np
import pytest

from lab.config.schema import TimingConfig
from lab.timing import parameterize
from lab.types import VALID_DIMS, WAYPOINT_DT, Family, Limits, Pose, RobotState, Waypoints

CAR = VALID_DIMS[Family.CAR]
LIMITS = Limits((40.0, 17.9, 1.0), (5.0, 5.0, 1.0), 0.95, 2.0)


def _plan(speed: float, lateral: float = 0.0, origin: Pose | None = None, t_obs: float = 0.0) -> Waypoints:
    """8 poses 0.5 s apart at ``speed`` [m/s], drifting ``lateral`` [m] to the left by the last one."""
    k = np.arange(1, 9)
    pts = np.zeros((8, 4))
    pts[:, 0] = speed * WAYPOINT_DT[Family.CAR] * k
    pts[:, 1] = lateral * (k / 8) ** 2
    return Waypoints(pts, CAR, origin or Pose(), t_obs)


def test_car_plans_pass_their_waypoints_at_their_instants():
    origin = Pose(10.0, -3.0, 0.0, 0.4)
    state = RobotState(2.0, origin, (20.0 * np.cos(0.4), 20.0 * np.sin(0.4), 0.0))
    plan = _plan(20.0, lateral=1.0, origin=origin, t_obs=2.0)
    ref = parameterize(plan, state, LIMITS, waypoint_dt=0.5)
    assert ref.status == "timed" and ref.time_scale == 1.0 and ref.t0 == 2.0
    for k, wp in enumerate(plan.world()):
        s = ref.sample(2.0 + 0.5 * (k + 1) - 1e-9)
        assert np.hypot(s.position[0] - wp[0], s.position[1] - wp[1]) < 0.05  # [m] sampled at 0.01 s
    start = ref.sample(2.0)
    np.testing.assert_allclose(start.velocity[:2], state.velocity[:2], atol=1e-9)  # no jump at a replan


def test_a_plan_too_fast_for_the_limits_is_slowed_uniformly_when_asked():
    state = RobotState(0.0, Pose(), (0.0, 0.0, 0.0))
    cfg = TimingConfig(timed_overrun="slow_down")
    ref = parameterize(_plan(60.0), state, LIMITS, cfg, waypoint_dt=0.5)  # 60 m/s against a 40 m/s limit
    assert ref.time_scale > 1.5 and "limits_exceeded" not in ref.flags and "retimed" not in ref.flags
    v, a = ref.heading_frame_rates()
    assert np.abs(v[:, 0]).max() <= 40.0 * (1 + 1e-6) and np.abs(a[:, :2]).max() <= 5.0 * (1 + 1e-6)


def test_a_plan_too_fast_for_the_limits_is_retimed_along_its_path_by_default():
    state = RobotState(0.0, Pose(), (0.0, 0.0, 0.0))
    ref = parameterize(_plan(60.0), state, LIMITS, waypoint_dt=0.5)
    assert ref.status == "timed" and "retimed" in ref.flags and ref.time_scale == 1.0
    v, a = ref.heading_frame_rates()
    assert np.abs(v[:, 0]).max() <= 40.0 * (1 + 1e-6) and np.abs(a[:, :2]).max() <= 5.0 * (1 + 1e-6)
    # from rest at the tangential half of the 5 m/s^2 budget: 2.5 m/s after 1 s
    assert ref.sample(1.0).velocity[0] == pytest.approx(2.5, abs=0.05)


def test_a_car_faster_than_its_plan_keeps_its_speed_at_the_replan_and_brakes_within_the_limits():
    state = RobotState(0.0, Pose(), (25.0, 0.0, 0.0))
    plan = _plan(21.0, lateral=3.0)  # 21 m/s from a car at 25: about 16 m/s^2 to keep the first instant
    slowed = parameterize(plan, state, LIMITS, TimingConfig(timed_overrun="slow_down"), waypoint_dt=0.5)
    assert "start_velocity_clipped" in slowed.flags and slowed.sample(0.0).velocity[0] < 12.0  # the old cut
    ref = parameterize(plan, state, LIMITS, waypoint_dt=0.5)
    assert "retimed" in ref.flags and "start_velocity_clipped" not in ref.flags
    assert ref.sample(0.0).velocity[0] == pytest.approx(25.0, abs=1e-6)  # no jump at the replan
    speed = np.hypot(ref.qd[:, 0], ref.qd[:, 1])
    # down to the plan's speed; the path's yaw share of its length lets the planar speed wobble by < 1 mm/s a step
    assert np.all(np.diff(speed) <= 1e-3) and speed[-1] == pytest.approx(21.0, abs=0.3)
    _v, a = ref.heading_frame_rates()
    assert np.abs(a[:, :2]).max() <= 5.0 * (1 + 1e-6)
    # the path is the plan's: every waypoint lies on the sampled reference (0.01 s apart, <= 0.25 m)
    for wp in plan.world():
        assert np.hypot(*(ref.q[:, :2] - wp[:2]).T).min() < 0.15


def test_a_car_slower_than_its_plan_speeds_up_toward_it():
    state = RobotState(0.0, Pose(), (15.0, 0.0, 0.0))
    ref = parameterize(_plan(20.0), state, LIMITS, waypoint_dt=0.5)  # 20 m/s at once: 20 m/s^2
    speed = ref.qd[:, 0]
    assert "retimed" in ref.flags and speed[0] == pytest.approx(15.0)
    assert np.all(np.diff(speed) >= -1e-6) and speed[-1] == pytest.approx(20.0, abs=0.1)


def test_a_slower_stretch_ahead_is_braked_for_in_time():
    state = RobotState(0.0, Pose(), (20.0, 0.0, 0.0))
    pts = np.zeros((8, 4))
    pts[:, 0] = np.cumsum([10.0, 10.0, 10.0, 10.0, 7.5, 7.5, 7.5, 7.5])  # 20 m/s, then 15 m/s from 40 m on
    ref = parameterize(Waypoints(pts, CAR, Pose(), 0.0), state, LIMITS, waypoint_dt=0.5)
    assert "retimed" in ref.flags
    speed_at = lambda x: float(np.interp(x, ref.q[:, 0], ref.qd[:, 0]))  # noqa: E731
    # 20 -> 15 m/s at 2.5 m/s^2 takes 35 m: braking starts 35 m before the slow segment's middle (43.75 m)
    assert speed_at(5.0) == pytest.approx(20.0, abs=0.01)
    assert speed_at(43.75) == pytest.approx(15.0, abs=0.2)


def test_a_plan_to_stay_put_brakes_the_car_to_rest():
    state = RobotState(0.0, Pose(), (25.0, 0.0, 0.0))
    pts = np.zeros((8, 4))
    pts[:, 3] = 2e-3  # [rad] not the stop plan (Waypoints.is_stop), but no path left: 0.6 mm of combined length
    ref = parameterize(Waypoints(pts, CAR, Pose(), 0.0), state, LIMITS, waypoint_dt=0.5)
    assert ref.status == "stop" and ref.flags == ("retimed", "too_short")
    assert ref.qd[-1, 0] == pytest.approx(0.0, abs=1e-9) and ref.duration == pytest.approx(25.0 / 5.0, abs=0.02)
    _v, a = ref.heading_frame_rates()
    assert np.abs(a[:, :2]).max() <= 5.0 * (1 + 1e-6)


def test_stale_waypoints_are_dropped_and_the_stop_plan_brakes():
    state = RobotState(1.2, Pose(), (10.0, 0.0, 0.0))
    ref = parameterize(_plan(10.0, t_obs=0.0), state, LIMITS, waypoint_dt=0.5)  # waypoints 0, 1 already due
    assert "stale" in ref.flags and ref.sample(1.2).position[0] == pytest.approx(0.0)
    stop = parameterize(Waypoints.stop(CAR, Pose(), 1.2), state, LIMITS, waypoint_dt=0.5)
    assert stop.status == "stop" and stop.duration == pytest.approx(10.0 / 5.0, abs=0.02)  # 10 m/s at 5 m/s^2
