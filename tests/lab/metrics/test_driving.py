"""Driving metrics on hand-made trajectories: every PDMS sub-score against its hand-computed value."""

from __future__ import annotations

import math

import numpy as np
import pytest

from lab.metrics.driving import (
    COMFORT_LIMITS,
    box_corners,
    boxes_overlap,
    comfort,
    comfort_signals,
    drivable_area_compliance,
    ego_progress,
    no_collision,
    open_loop,
    path_errors,
    pdms,
    time_to_collision,
)

DT = 0.1  # [s]
T = np.arange(0.0, 6.0 + 1e-9, DT)


def _drive(x0: float = 0.0, speed: float = 10.0, accel: float = 0.0, y: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    """Boxes ``(T, 5)`` and speeds of a 5 x 2 m car along +x from ``x0``, constant ``accel`` (stops at rest)."""
    v = np.maximum(speed + accel * T, 0.0)
    x = x0 + np.concatenate([[0.0], np.cumsum(0.5 * (v[1:] + v[:-1]) * DT)])
    boxes = np.column_stack([x, np.full_like(x, y), np.zeros_like(x), np.full_like(x, 5.0), np.full_like(x, 2.0)])
    return boxes, v


def _agents(*tracks: tuple[np.ndarray, np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
    return np.stack([b for b, _ in tracks], axis=1), np.stack([v for _, v in tracks], axis=1)


def test_boxes_overlap_and_corners():
    a = np.array([0.0, 0.0, 0.0, 5.0, 2.0])
    assert boxes_overlap(a, np.array([4.9, 0.0, 0.0, 5.0, 2.0]))  # 0.1 m of overlap
    assert not boxes_overlap(a, np.array([5.1, 0.0, 0.0, 5.0, 2.0]))
    assert not boxes_overlap(a, np.array([0.0, 2.1, 0.0, 5.0, 2.0]))
    assert boxes_overlap(a, np.array([3.5, 1.5, math.pi / 4, 5.0, 2.0]))  # a rotated box across a corner
    assert not boxes_overlap(a, np.array([np.nan, 0.0, 0.0, 5.0, 2.0]))  # an absent track
    np.testing.assert_allclose(
        box_corners(np.array([1.0, 2.0, math.pi / 2, 4.0, 2.0])), [[2, 0], [2, 4], [0, 4], [0, 0]], atol=1e-12
    )


def test_no_collision_counts_only_at_fault_hits():
    ego, ev = _drive(speed=10.0)
    stopped_car = _drive(x0=30.0, speed=0.0)  # the ego runs into it after ~2.5 s: at fault
    assert no_collision(ego, ev, *_agents(stopped_car)[:1], np.array([False]))[0] == 0.0
    assert no_collision(ego, ev, *_agents(stopped_car)[:1], np.array([True]))[0] == 0.5  # a static object
    follower = _drive(x0=-20.0, speed=20.0)  # catches the ego from behind: not the ego's fault
    assert no_collision(ego, ev, *_agents(follower)[:1], np.array([False]))[0] == 1.0
    parked_ego, pv = _drive(speed=0.0)
    assert no_collision(parked_ego, pv, *_agents(_drive(x0=20.0, speed=-10.0))[:1], np.array([False]))[0] == 1.0
    far = _drive(x0=100.0, speed=10.0)
    assert no_collision(ego, ev, *_agents(far)[:1], np.array([False])) == (1.0, "no collision")


def test_drivable_area_compliance_needs_every_corner_on_the_road():
    def road(p: np.ndarray) -> np.ndarray:
        return np.abs(p[..., 1]) <= 2.0  # a 4 m wide road along x

    ego, _ = _drive()
    assert drivable_area_compliance(ego, road) == 1.0
    drifting = ego.copy()
    drifting[:, 1] = np.linspace(0.0, 1.5, len(T))  # ends with its left corners at y = 2.5
    assert drivable_area_compliance(drifting, road) == 0.0


def test_time_to_collision_looks_0_9_s_ahead_at_constant_velocity():
    ego, ev = _drive(speed=10.0)
    # A car stopped 11 m ahead of the ego's front at t = 0: the gap closes at 10 m/s; the ego's box projected
    # 0.9 s ahead first reaches it once the gap is under 9 m, 0.2 s in (before any contact).
    ahead = _drive(x0=16.0, speed=0.0)
    agents, av = _agents(ahead)
    assert time_to_collision(ego[:3], ev[:3], agents[:3], av[:3]) == 0.0  # t <= 0.2 s: within the horizon
    assert time_to_collision(ego[:2], ev[:2], agents[:2], av[:2]) == 1.0  # t <= 0.1 s: 9.9 m gap, 9 m reach
    behind = _drive(x0=-8.0, speed=12.0)  # closing from behind: not ahead, not counted
    agents, av = _agents(behind)
    assert time_to_collision(ego[:20], ev[:20], agents[:20], av[:20]) == 1.0


def test_comfort_is_lost_to_harsh_braking():
    t = T
    c, ratios = comfort(t, np.zeros_like(t), np.full_like(t, 20.0))
    assert c == 1.0 and max(ratios.values()) < 1e-9
    _, gentle = _drive(speed=20.0, accel=-2.0)
    c, ratios = comfort(t, np.zeros_like(t), gentle)
    assert c == 1.0 and ratios["lon_acceleration"] == pytest.approx(2.0 / 4.05, rel=0.05)
    _, harsh = _drive(speed=20.0, accel=-6.0)  # 6 m/s^2 for 3.3 s, past nuPlan's -4.05
    c, ratios = comfort(t, np.zeros_like(t), harsh)
    assert c == 0.0 and ratios["lon_acceleration"] == pytest.approx(6.0 / 4.05, rel=0.05)
    turning = comfort(t, 1.2 * t, np.full_like(t, 10.0))  # 1.2 rad/s > 0.95 and 12 m/s^2 lateral > 4.89
    assert turning[0] == 0.0 and turning[1]["yaw_rate"] == pytest.approx(1.2 / 0.95, rel=1e-6)
    assert turning[1]["lat_acceleration"] == pytest.approx(12.0 / 4.89, rel=1e-6)


def test_ego_progress_and_the_combined_score():
    assert ego_progress(np.array([50.0, 20.0]), np.array([100.0, 10.0])) == pytest.approx(0.75)  # 0.5, 1 (capped)
    assert ego_progress(np.array([0.0]), np.array([4.0])) == 1.0  # the expert planned under 5 m
    assert ego_progress(np.array([]), np.array([])) == 1.0
    assert pdms(1.0, 1.0, 1.0, 1.0, 1.0) == 1.0
    assert pdms(1.0, 1.0, 0.0, 0.5, 1.0) == pytest.approx((0 + 2.5 + 2) / 12)
    assert pdms(0.5, 1.0, 1.0, 1.0, 0.0) == pytest.approx(0.5 * 10 / 12)
    assert pdms(1.0, 0.0, 1.0, 1.0, 1.0) == 0.0


def test_ego_progress_is_weighted_by_nc_and_dac_before_it_is_normalised():
    """NAVSIM v1.1: the ego's raw progress times NC * DAC, over the best weighted progress."""
    ep = ego_progress(np.array([8.0]), np.array([10.0]), nc=0.5)  # NC 0.5, 8 of 10 m
    assert ep == pytest.approx(0.4)
    assert pdms(0.5, 1.0, 1.0, ep, 1.0) == pytest.approx(0.375)  # (5 + 2 + 2) / 12 / 2
    assert ego_progress(np.array([8.0]), np.array([10.0])) == pytest.approx(0.8)  # unweighted: PDMS 0.458 before
    assert pdms(0.5, 1.0, 1.0, 0.8, 1.0) == pytest.approx(0.4583, abs=1e-4)
    assert ego_progress(np.array([15.0]), np.array([10.0]), nc=0.5) == pytest.approx(0.75)  # 7.5 of 10, not 0.5 * 1
    assert ego_progress(np.array([8.0]), np.array([10.0]), nc=1.0, dac=0.0) == 0.0
    assert ego_progress(np.array([3.0]), np.array([4.0]), nc=0.5) == 1.0  # at most 5 m either way
    assert ego_progress(np.array([3.0]), np.array([4.0]), dac=0.0) == 0.0
    assert ego_progress(np.array([4.0]), np.array([5.0])) == 1.0  # the best progress must exceed 5 m
    assert ego_progress(np.array([-3.0]), np.array([10.0])) == 0.0  # backwards counts as no progress
    assert ego_progress(np.array([]), np.array([]), dac=0.0) == 0.0
    # the module's window example: episode-wide NC over windows 8 / 10 and 10 / 10 m
    assert ego_progress(np.array([8.0, 10.0]), np.array([10.0, 10.0]), nc=0.5) == pytest.approx(0.45)


def _rotating_acceleration(amplitude: float, omega: float, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Heading and speed whose body-frame acceleration ``(A cos wt, A sin wt)`` turns at constant magnitude A."""
    speed = 15.0 + amplitude / omega * np.sin(omega * t)
    yaw_rate = amplitude * np.sin(omega * t) / speed
    heading = np.concatenate([[0.0], np.cumsum(0.5 * (yaw_rate[1:] + yaw_rate[:-1]) * np.diff(t))])
    return heading, speed


def test_jerk_is_the_derivative_of_the_acceleration_magnitude():
    t = np.arange(0.0, 8.0 + 1e-9, DT)
    # steady cornering, 10 m/s at 0.3 rad/s: the world-frame jerk vector has size v w^2 = 0.9 m/s^3 throughout,
    # the acceleration's magnitude (3 m/s^2) does not change
    heading, speed = 0.3 * t, np.full_like(t, 10.0)
    velocity = np.column_stack([speed * np.cos(heading), speed * np.sin(heading)])
    jerk_vector = np.gradient(np.gradient(velocity, DT, axis=0), DT, axis=0)
    np.testing.assert_allclose(np.linalg.norm(jerk_vector, axis=1)[2:-2], 0.9, rtol=1e-3)
    signals = comfort_signals(t, heading, speed)
    np.testing.assert_allclose(signals["lat_acceleration"], 3.0, atol=1e-8)
    assert np.max(np.abs(signals["jerk"])) < 1e-8
    # a 3 m/s^2 acceleration turning from braking to cornering at 1 rad/s: its components change at 3 m/s^3,
    # its magnitude does not
    heading, speed = _rotating_acceleration(3.0, 1.0, t)
    signals = comfort_signals(t, heading, speed)
    components = np.hypot(np.gradient(signals["lon_acceleration"], DT), np.gradient(signals["lat_acceleration"], DT))
    np.testing.assert_allclose(components[10:-10], 3.0, rtol=0.02)
    assert np.max(np.abs(signals["jerk"])) < 0.1
    assert comfort(t, heading, speed)[1]["jerk"] < 0.1 / COMFORT_LIMITS["jerk"][1]
    # the module's curve entry: 10 m/s, yaw rate 0 -> 0.3 rad/s over 1 s (lateral 0 -> 3 m/s^2)
    t = np.arange(0.0, 6.0 + 1e-9, DT)
    yaw_rate = np.clip(t - 2.0, 0.0, 1.0) * 0.3
    heading = np.concatenate([[0.0], np.cumsum(0.5 * (yaw_rate[1:] + yaw_rate[:-1]) * DT)])
    assert np.max(comfort_signals(t, heading, np.full_like(t, 10.0))["jerk"]) == pytest.approx(2.477, abs=1e-3)


def test_a_value_at_a_comfort_bound_is_not_comfortable():
    t = T
    still = np.zeros_like(t)
    c, ratios = comfort(t, still, 10.0 + 2.40 * t)  # longitudinal acceleration exactly at the upper bound
    assert c == 0.0 and ratios["lon_acceleration"] == 1.0
    assert comfort(t, still, 10.0 + 2.3999 * t)[0] == 1.0
    c, ratios = comfort(t, still, 30.0 - 4.05 * t)  # exactly at the lower bound
    assert c == 0.0 and ratios["lon_acceleration"] == 1.0
    c, ratios = comfort(t, 0.95 * t, np.full_like(t, 5.0))  # yaw rate exactly at its bound (lateral 4.75 m/s^2)
    assert c == 0.0 and ratios["yaw_rate"] == 1.0 and ratios["lat_acceleration"] < 1.0
    assert comfort(t, 0.9499 * t, np.full_like(t, 5.0))[0] == 1.0


def test_comfort_over_the_module_brake_example():
    """A 1 s brake at -4.5 m/s^2 in 4 s at 15 m/s: the smoothed deceleration peaks at 4.61 m/s^2, past 4.05."""
    t = np.arange(0.0, 4.0 + 1e-9, DT)
    accel = np.where((t >= 1.5) & (t < 2.5), -4.5, 0.0)
    speed = 15.0 + np.concatenate([[0.0], np.cumsum(0.5 * (accel[1:] + accel[:-1]) * DT)])
    c, ratios = comfort(t, np.zeros_like(t), speed)
    assert c == 0.0 and ratios["lon_acceleration"] == pytest.approx(4.605 / 4.05, abs=1e-3)


def test_open_loop_l2_and_plan_collisions():
    k = np.arange(1, 9)
    expert = np.column_stack([10.0 * 0.5 * k, np.zeros(8), np.zeros(8), np.zeros(8)])
    shifted = expert.copy()
    shifted[:, 1] += 1.0
    traffic_t = np.arange(0.0, 10.0 + 1e-9, 0.1)
    parked = np.tile([[15.5, 0.0, 0.0, 5.0, 2.0]], (len(traffic_t), 1))[:, None, :]  # where waypoint 2 (1.5 s) is
    out = open_loop([expert, shifted], [expert, expert], [0.0, 0.0], 0.5, (5.0, 2.0), traffic_t, parked)
    assert out["ol_l2_1s"] == pytest.approx(0.5) and out["ol_l2_avg"] == pytest.approx(0.5)  # 0 and 1 m
    assert out["ol_col_1s"] == 0.0 and out["ol_col_2s"] == 1.0 and out["ol_col_3s"] == 1.0
    late = open_loop([expert], [None], [9.0], 0.5, (5.0, 2.0), traffic_t, parked)  # past the episode's end
    assert math.isnan(late["ol_l2_1s"]) and late["ol_col_1s"] == 0.0 and math.isnan(late["ol_col_2s"])


def test_path_errors_ignore_along_track_lag():
    ref = np.column_stack([np.linspace(0, 100, 201), np.zeros(201), np.zeros(201), np.zeros(201)])
    ex = np.column_stack([np.linspace(0, 50, 11), np.full(11, 0.3), np.zeros(11), np.full(11, 0.1)])
    lat, head = path_errors(ex, ref)
    np.testing.assert_allclose(lat, 0.3, atol=1e-12)
    np.testing.assert_allclose(head, 0.1, atol=1e-12)
