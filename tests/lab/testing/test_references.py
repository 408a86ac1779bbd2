"""The standard references: exact and mutually consistent derivatives, smooth start and stop, placement."""

from __future__ import annotations

import math

import numpy as np
import pytest

from lab.testing import references as refs
from lab.types import Pose
from robots.wheeled.config import WheeledRobotConfig
from robots.wheeled.model import declared_limits

ALL = {
    "line": refs.line(),
    "circle": refs.circle(),
    "circle_cw": refs.circle(0.8, 0.4, clockwise=True),
    "figure_eight": refs.figure_eight(),
    "helix": refs.helix(),
    "turn": refs.turn(-math.pi, 1.0),
}


def _integrate(rate: np.ndarray, dt: float) -> np.ndarray:
    """Trapezoidal running integral, 0 at the first row."""
    return np.vstack([np.zeros((1, rate.shape[1])), np.cumsum((rate[1:] + rate[:-1]) * dt / 2, axis=0)])


@pytest.mark.parametrize("name", ALL)
def test_each_derivative_integrates_to_the_level_above(name):
    ref = ALL[name]
    for level, rate in ((ref.q, ref.qd), (ref.qd, ref.qdd), (ref.qdd, ref.qddd)):
        rebuilt = level[0] + _integrate(rate, ref.dt)
        np.testing.assert_allclose(rebuilt, level, atol=2e-4)


@pytest.mark.parametrize("name", ALL)
def test_starts_at_the_origin_at_rest_heading_along_x_and_ends_at_rest(name):
    ref = ALL[name]
    np.testing.assert_allclose(ref.q[0], 0.0, atol=1e-12)
    for rates in (ref.qd, ref.qdd):
        np.testing.assert_allclose(rates[0], 0.0, atol=1e-12)
        np.testing.assert_allclose(rates[-1], 0.0, atol=1e-9)
    assert ref.status == "analytic" and ref.meta["name"] in name


@pytest.mark.parametrize("name", ["line", "circle", "circle_cw", "figure_eight", "helix"])
def test_yaw_follows_the_direction_of_motion(name):
    ref = ALL[name]
    moving = np.hypot(ref.qd[:, 0], ref.qd[:, 1]) > 0.05
    heading = np.arctan2(ref.qd[moving, 1], ref.qd[moving, 0])
    np.testing.assert_allclose(np.angle(np.exp(1j * (heading - ref.q[moving, 3]))), 0.0, atol=1e-9)


def test_defaults_are_within_the_wheeled_base_limits():
    limits = declared_limits(WheeledRobotConfig())
    for name in ("line", "circle", "figure_eight", "turn"):
        v, a = ALL[name].heading_frame_rates()
        assert np.abs(v[:, 0]).max() <= limits.v_max[0] and np.abs(v[:, 3]).max() <= limits.yaw_rate_max
        assert np.abs(a[:, 0]).max() <= limits.a_max[0] and np.abs(a[:, 1]).max() <= limits.a_max[1]
        assert np.abs(a[:, 3]).max() <= limits.yaw_acc_max


def test_line_goes_its_length_at_its_speed():
    ref = refs.line(2.0, 0.4, ramp=1.0)
    assert ref.q[-1, 0] == pytest.approx(2.0) and np.abs(ref.q[:, 1]).max() == 0.0
    assert ref.qd[:, 0].max() == pytest.approx(0.4) and ref.duration == pytest.approx(2.0 / 0.4 + 1.0)
    assert refs.line(0.2, 0.5).q[-1, 0] == pytest.approx(0.2)  # too short to cruise: the ramps shrink


def test_circle_keeps_its_radius_and_turns_the_right_way():
    for clockwise, centre_y in ((False, 1.2), (True, -1.2)):
        ref = refs.circle(1.2, 0.5, clockwise=clockwise)
        np.testing.assert_allclose(np.hypot(ref.q[:, 0], ref.q[:, 1] - centre_y), 1.2, atol=1e-9)
        assert math.copysign(1, ref.q[-1, 3]) == (-1 if clockwise else 1)
    lap = refs.circle(1.0, 0.5)
    assert lap.q[-1, 3] == pytest.approx(2 * math.pi) and lap.q[-1, :2] == pytest.approx((0, 0), abs=1e-9)


def test_figure_eight_closes_and_peaks_at_the_crossing():
    ref = refs.figure_eight(2.0, 16.0)
    assert ref.q[-1, :2] == pytest.approx((0.0, 0.0), abs=1e-9)
    speed = np.hypot(ref.qd[:, 0], ref.qd[:, 1]).max()
    assert speed == pytest.approx(math.pi * math.sqrt(2) * 2.0 / 16.0, rel=1e-4)
    assert ref.q[-1, 3] == pytest.approx(0.0, abs=1e-9)  # the eight turns both ways: net heading change 0


def test_helix_climbs_at_its_rate():
    ref = refs.helix(1.0, 0.5, climb_rate=0.3, duration=10.0)
    cruise = np.isclose(np.hypot(ref.qd[:, 0], ref.qd[:, 1]), 0.5, rtol=1e-12)
    np.testing.assert_allclose(ref.qd[cruise, 2], 0.3, rtol=1e-6)
    assert np.all(np.diff(ref.q[:, 2]) >= 0)


def test_turn_on_the_spot_only_turns():
    ref = refs.turn(math.pi / 2, 0.8)
    assert ref.q[-1, 3] == pytest.approx(math.pi / 2) and np.abs(ref.q[:, :3]).max() == 0.0
    assert ref.qd[:, 3].max() == pytest.approx(0.8)


def test_step_jumps_ahead_and_holds():
    ref = refs.step(0.5, t_step=1.0, duration=3.0, start=Pose(1.0, 1.0, 0.0, math.pi / 2))
    assert ref.sample(0.5).position == pytest.approx((1.0, 1.0, 0.0))
    assert ref.sample(2.0).position == pytest.approx((1.0, 1.5, 0.0))
    assert np.abs(ref.qd).max() == 0.0 and ref.sample(2.0).yaw == pytest.approx(math.pi / 2)


def test_start_places_the_reference_in_the_world():
    start = Pose(2.0, -1.0, 0.5, 0.8)
    here, there = refs.circle(), refs.circle(start=start)
    np.testing.assert_allclose(there.q, start.to_world(here.q), atol=1e-12)
    c, s = math.cos(0.8), math.sin(0.8)
    np.testing.assert_allclose(there.qd[:, 0], c * here.qd[:, 0] - s * here.qd[:, 1], atol=1e-12)
    np.testing.assert_allclose(there.qdd[:, 3], here.qdd[:, 3], atol=1e-12)
