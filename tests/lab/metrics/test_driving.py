"""Driving metrics on hand-made trajectories: every PDMS sub-score against its hand-computed value."""

from __future__ import annotations

import math

import numpy as np
import pytest

from lab.metrics.driving import (
    box_corners,
    boxes_overlap,
    comfort,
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
