"""Timed plans (cars): the reference passes each waypoint at its instant and starts at the robot's velocity."""

from __future__ import annotations

import numpy as np
import pytest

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


def test_a_plan_too_fast_for_the_limits_is_slowed_uniformly():
    state = RobotState(0.0, Pose(), (0.0, 0.0, 0.0))
    ref = parameterize(_plan(60.0), state, LIMITS, waypoint_dt=0.5)  # 60 m/s against a 40 m/s limit
    assert ref.time_scale > 1.5 and "limits_exceeded" not in ref.flags
    v, a = ref.heading_frame_rates()
    assert np.abs(v[:, 0]).max() <= 40.0 * (1 + 1e-6) and np.abs(a[:, :2]).max() <= 5.0 * (1 + 1e-6)


def test_stale_waypoints_are_dropped_and_the_stop_plan_brakes():
    state = RobotState(1.2, Pose(), (10.0, 0.0, 0.0))
    ref = parameterize(_plan(10.0, t_obs=0.0), state, LIMITS, waypoint_dt=0.5)  # waypoints 0, 1 already due
    assert "stale" in ref.flags and ref.sample(1.2).position[0] == pytest.approx(0.0)
    stop = parameterize(Waypoints.stop(CAR, Pose(), 1.2), state, LIMITS, waypoint_dt=0.5)
    assert stop.status == "stop" and stop.duration == pytest.approx(10.0 / 5.0, abs=0.02)  # 10 m/s at 5 m/s^2
