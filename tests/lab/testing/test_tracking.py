"""Closed-loop tracking on the real wheeled base through lab.testing, with bounds from measurements.

Bounds are about 1.5x what was measured with the schema's default gains (k_x 3, k_y 12, k_theta 4) at
50 Hz on 240 Hz physics; the measured values are in the comments. The last test is the docs/testing.md example of
how a user tests their own controller.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from controllers.unicycle import UnicycleController
from lab.protocols import Controller
from lab.testing import assert_tracks, circle, figure_eight, line, make_robot, step, track, turn
from lab.types import Pose, TwistCommand


@pytest.fixture(scope="module")
def robot():
    body = make_robot("wheeled")
    yield body
    body.scene.close()


# name: (reference, bounds); measured rmse_pos / max_pos [m], rmse_yaw / max_yaw [rad] in the comments
CASES = {
    # 3 m at 0.5 m/s: 5.3e-5 / 1.3e-4, 6.4e-6 / 1.0e-5
    "line": (lambda: line(3.0, 0.5), dict(rmse_pos=8e-5, max_pos=2e-4, rmse_yaw=1e-5, max_yaw=1.5e-5)),
    # radius 1 m at 0.5 m/s, one lap: 3.0e-4 / 3.5e-4, 8.8e-4 / 1.05e-3
    "circle": (lambda: circle(1.0, 0.5), dict(rmse_pos=4.5e-4, max_pos=5.3e-4, rmse_yaw=1.3e-3, max_yaw=1.6e-3)),
    # 2 m long, 16 s per lap, peaks 0.56 m/s and 1.25 rad/s: 4.6e-4 / 7.2e-4, 9.2e-4 / 1.6e-3
    "figure_eight": (
        lambda: figure_eight(2.0, 16.0),
        dict(rmse_pos=7e-4, max_pos=1.1e-3, rmse_yaw=1.4e-3, max_yaw=2.4e-3),
    ),
    # half a turn on the spot at 1 rad/s: 2.6e-5 / 3.5e-5, 2.3e-5 / 6.5e-5
    "turn": (lambda: turn(math.pi, 1.0), dict(rmse_pos=4e-5, max_pos=5.5e-5, rmse_yaw=3.5e-5, max_yaw=1e-4)),
}


@pytest.mark.parametrize("name", CASES)
def test_unicycle_controller_tracks(robot, name):
    make_reference, bounds = CASES[name]
    report = track(robot, UnicycleController(), make_reference())
    assert_tracks(report, **bounds)


def test_tracking_placed_anywhere_in_the_world(robot):
    here = track(robot, UnicycleController(), circle(1.0, 0.5))
    there = track(robot, UnicycleController(), circle(1.0, 0.5, start=Pose(3.0, -2.0, 0.0, 2.5)))
    assert there.executed[0, :2] == pytest.approx((3.0, -2.0))
    assert there.metrics.rmse_pos == pytest.approx(here.metrics.rmse_pos, rel=0.2)


def test_step_is_reached_without_overshoot(robot):
    report = track(robot, UnicycleController(), step(0.5, t_step=0.5), settle=1.0)
    err = np.hypot(*(report.executed[:, :2] - report.reference[:, :2]).T)
    # measured: within 1 cm 1.36 s after the jump, final error 3.5e-5 m, no overshoot
    assert report.t[np.nonzero(err > 0.01)[0][-1]] - 0.5 < 2.0
    assert err[-1] < 1e-3
    assert report.executed[:, 0].max() < 0.5 + 1e-3


def test_report_pairs_samples_on_the_body_clock(robot):
    ref = circle(1.0, 0.5)
    report = track(robot, UnicycleController(), ref, settle=0.5)
    k = len(report.t)
    assert report.executed.shape == report.reference.shape == (k, 4) and report.commands.shape == (k - 1, 3)
    assert report.t[0] == 0.0 and report.t[-1] == pytest.approx(ref.duration + 0.5, abs=0.01)
    assert np.all(np.diff(report.t) > 0) and report.metrics.n_samples == k
    assert report.reference[-1] == pytest.approx(ref.q[-1])  # held at its end during the settle
    assert report.real_time_factor > 0 and "circle" in str(report)


def test_an_infeasible_reference_fails_with_the_numbers(robot):
    """1.5 m/s asks for more than the wheels can turn (1.0 m/s rim speed): the base falls behind."""
    report = track(robot, UnicycleController(), circle(1.0, 1.5))
    assert report.metrics.rmse_pos > 0.3  # measured 0.69 m
    with pytest.raises(AssertionError, match=r"circle not tracked: rmse_pos 0\.\d+ m > bound 0\.0500 m"):
        assert_tracks(report, rmse_pos=0.05)


# --- docs/testing.md example: how a user tests their own controller ------------------------------------------


class PointFollower(Controller):
    """A user's simple controller: feed the reference speed forward, steer onto the reference point."""

    rate_hz = 20.0

    def reset(self) -> None:
        pass

    def command(self, state, ref):
        e_x, e_y, _, e_yaw = state.pose.to_body(np.array([*ref.position, ref.yaw]))
        v_ref = math.hypot(ref.velocity[0], ref.velocity[1])
        return TwistCommand(v_ref * math.cos(e_yaw) + 1.5 * e_x, wz=ref.yaw_rate + 3.0 * math.sin(e_yaw) + 4.0 * e_y)


def test_my_controller_tracks_a_circle():
    robot = make_robot("wheeled")
    report = track(robot, PointFollower(), circle(radius=1.0, speed=0.5))
    assert_tracks(report, rmse_pos=0.0032, max_pos=0.0085, rmse_yaw=0.0024)  # measured 0.0021, 0.0056, 0.0016
    robot.scene.close()
