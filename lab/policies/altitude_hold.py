"""Altitude hold: a flying body flies its policy's plans at one altitude, as a drone in altitude-hold mode does.

The protocol flies the UAV "at a set altitude" (``task.altitude``). With ``task.hold_altitude`` the executor keeps
it there: every plan's heights are replaced by the altitude, measured from the plan's origin, before the plan is
timed and tracked; the plan's x, y and yaw are the policy's own. Stop plans pass unchanged (a stop is a stop at
any height). The wrapper reports how far it moved the heights, so a table says how much of the policy's own
vertical motion was not flown.

Per-episode metric: ``altitude_hold_max_dz`` [m], the largest change it made to any waypoint's height.
"""

from __future__ import annotations

import dataclasses
from typing import Any

import numpy as np

from lab.policies.wrapper import PolicyWrapper
from lab.types import Observation, Waypoints


class AltitudeHold(PolicyWrapper):
    """Wraps a flying body's policy: its plans are flown at ``altitude`` [m] (module docstring)."""

    def __init__(self, policy: Any, altitude: float) -> None:
        super().__init__(policy)
        self.altitude = float(altitude)
        self.max_dz = 0.0  # [m] this episode's largest height change

    def reset(self, *args: Any, **kwargs: Any) -> None:
        self.max_dz = 0.0
        self.policy.reset(*args, **kwargs)

    def act(self, observation: Observation) -> Waypoints:
        plan = self.policy.act(observation)
        if plan.is_stop() or not plan.valid[2]:
            return plan
        points = np.array(plan.points)
        points[:, 2] = self.altitude - plan.origin.z  # the body frame's z is the world's, offset by the origin's
        self.max_dz = max(self.max_dz, float(np.max(np.abs(points[:, 2] - plan.points[:, 2]))))
        return dataclasses.replace(plan, points=points)

    def episode_stats(self) -> dict[str, float]:
        return {**self.policy.episode_stats(), "altitude_hold_max_dz": self.max_dz}
