"""Altitude hold: plans keep their x, y and yaw and fly at the set altitude; stops and planar plans pass."""

from __future__ import annotations

import numpy as np
import pytest

from lab.policies.altitude_hold import AltitudeHold
from lab.types import NUM_WAYPOINTS, Observation, Pose, Rig, Waypoints

FLYING = (True, True, True, True)


class _Fixed:
    """A policy answering every observation with ``plan``."""

    concurrent = False

    def __init__(self, plan: Waypoints) -> None:
        self.plan = plan

    def reset(self, *args, **kwargs) -> None:
        pass

    def act(self, observation: Observation) -> Waypoints:
        return self.plan

    def episode_stats(self) -> dict[str, float]:
        return {"own": 1.0}


def _obs() -> Observation:
    return Observation(0.0, (), "fly to the red chair", Rig(()), Pose(0.0, 0.0, 1.0, 0.0))


def test_heights_become_the_altitude_from_the_plans_origin():
    k = np.arange(1, NUM_WAYPOINTS + 1, dtype=float)
    points = np.stack([0.4 * k, 0.1 * k, -0.05 * k, 0.02 * k], axis=1)  # drifting down 5 cm a waypoint
    origin = Pose(2.0, 1.0, 1.05, 0.3)  # 15 cm below the 1.2 m altitude
    hold = AltitudeHold(_Fixed(Waypoints(points, FLYING, origin)), altitude=1.2)
    plan = hold.act(_obs())
    assert plan.points[:, [0, 1, 3]] == pytest.approx(points[:, [0, 1, 3]])  # the policy's own x, y, yaw
    assert plan.world()[:, 2] == pytest.approx(np.full(NUM_WAYPOINTS, 1.2))
    assert plan.origin == origin
    stats = hold.episode_stats()
    assert stats["own"] == 1.0 and stats["altitude_hold_max_dz"] == pytest.approx(0.15 + 0.4)  # last waypoint
    hold.reset("again", Rig(()))
    assert hold.episode_stats()["altitude_hold_max_dz"] == 0.0


def test_stops_and_planar_plans_pass_unchanged():
    stop = Waypoints.stop(FLYING, Pose(0.0, 0.0, 0.7, 0.0))
    assert AltitudeHold(_Fixed(stop), 1.2).act(_obs()) is stop
    planar = Waypoints(np.ones((NUM_WAYPOINTS, 4)), (True, True, False, True))
    assert AltitudeHold(_Fixed(planar), 1.2).act(_obs()) is planar
