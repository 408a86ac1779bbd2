"""The speed profile that follows a timed plan's own speeds along its path (lab.timing.speed_tracking)."""

from __future__ import annotations

import numpy as np
import pytest

from lab.timing.path import build_path
from lab.timing.speed_tracking import distinct_points, segment_speeds, tracking_profile

V_LIM = np.array([40.0, 17.9, 1.0, 0.95])
A_LIM = np.array([5.0, 5.0, 1.0, 2.0])
DIMS = np.array([0, 1, 3])
MASK = np.array([True, True, False, True])


def _line(length: float) -> np.ndarray:
    pts = np.zeros((5, 4))
    pts[:, 0] = np.linspace(0.0, length, 5)
    return pts


def test_repeated_points_are_dropped_and_the_pause_stays_in_the_next_points_time():
    pts = np.zeros((4, 4))
    pts[:, 0] = [0.0, 5.0, 5.0, 10.0]
    kept, times = distinct_points(pts, np.array([0.0, 0.5, 1.0, 1.5]), yaw_length=0.3)
    assert kept[:, 0].tolist() == [0.0, 5.0, 10.0] and times.tolist() == [0.0, 0.5, 1.5]
    mid, speed = segment_speeds(np.array([0.0, 5.0, 10.0]), times)
    assert mid.tolist() == [2.5, 7.5] and speed.tolist() == [10.0, 5.0]  # [m/s]: the pause halves the second


def test_the_profile_moves_from_the_start_speed_to_the_target_at_half_the_forward_limit():
    path = build_path(_line(100.0), np.array([25.0, 0.0, 0.0, 0.0]), MASK, 0.3)
    profile, kept = tracking_profile(path, 25.0, np.array([0.0]), np.array([15.0]), V_LIM, A_LIM, DIMS, 400)
    assert kept == pytest.approx(25.0) and profile.sd[0] == pytest.approx(25.0)
    # 25 -> 15 m/s at 2.5 m/s^2: (625 - 225) / 5 = 80 m, then cruise at the target
    assert np.interp(40.0, profile.s, profile.sd) == pytest.approx(np.sqrt(625 - 5 * 40.0), abs=1e-4)
    assert np.interp(90.0, profile.s, profile.sd) == pytest.approx(15.0, abs=1e-6)
    assert np.abs(profile.u).max() <= 2.5 + 1e-9  # [m/s^2] sdd on every stage


def test_a_target_beyond_the_speed_limit_is_cut_to_it():
    path = build_path(_line(500.0), np.zeros(4), MASK, 0.3)
    profile, kept = tracking_profile(path, 39.0, np.array([0.0]), np.array([60.0]), V_LIM, A_LIM, DIMS, 400)
    assert kept == pytest.approx(39.0) and profile.sd.max() == pytest.approx(40.0, abs=1e-6)


def test_a_start_faster_than_a_bend_ahead_allows_is_cut():
    # a quarter circle of radius 10 m right away: half of 5 m/s^2 lateral allows sqrt(2.5 * 10) = 5 m/s there
    a = np.linspace(0.0, np.pi / 2, 9)
    pts = np.stack([10 * np.sin(a), 10 * (1 - np.cos(a)), np.zeros(9), a], axis=1)
    path = build_path(pts, np.array([30.0, 0.0, 0.0, 3.0]), MASK, 0.3)
    profile, kept = tracking_profile(path, 30.0, np.array([0.0]), np.array([30.0]), V_LIM, A_LIM, DIMS, 200)
    assert kept < 30.0 and profile.sd[0] == kept
    planar = profile.sd * np.hypot(*path(profile.s, 1)[:, :2].T)
    assert planar[len(planar) // 2] < 5.2  # [m/s] in the bend
