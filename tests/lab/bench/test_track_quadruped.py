"""The quadruped tracking benchmark's pieces: its random plans and the cruise-speed measure."""

from __future__ import annotations

import numpy as np
import pytest

from lab.bench.track_quadruped import cruise_speed, random_plans
from lab.testing import line, make_robot, track
from lab.types import ALPHA_TASK, Family


def test_random_plans_are_forward_sorted_and_indoor_scaled():
    plans = random_plans(5, seed=3)
    assert len(plans) == 5
    for p in plans:
        assert np.all(np.diff(p.points[:, 0]) >= 0) and np.all(p.points[:, 0] >= 0)
        assert np.all(np.abs(p.points) <= np.asarray(ALPHA_TASK[Family.INDOOR]) + 1e-12)
    assert np.array_equal(random_plans(5, seed=3)[2].points, plans[2].points)  # seeded


def test_cruise_speed_of_a_tracked_line():
    import controllers
    from controllers.legged.config import TwistTrackerConfig

    robot = make_robot("quadruped")
    try:
        report = track(robot, controllers.make(TwistTrackerConfig()), line(2.0, 0.4))
    finally:
        robot.scene.close()
    ideal = type(report)(report.metrics, report.t, report.reference, report.reference, report.commands, 1.0)
    assert cruise_speed(ideal) == pytest.approx(0.4, abs=1e-3)  # the reference cruises at exactly 0.4 m/s
    assert cruise_speed(report) == pytest.approx(0.4, rel=0.05)  # the body, with its lag and sway
