"""Shared limits and plan / state builders for the timing tests."""

from __future__ import annotations

import math

import numpy as np

from lab.types import VALID_DIMS, Family, Limits, Pose, RobotState, Waypoints

GROUND = VALID_DIMS[Family.INDOOR]
UAV = VALID_DIMS[Family.UAV]


LIMITS = Limits(v_max=(0.7, 0.7, 0.5), a_max=(1.0, 1.0, 1.0), yaw_rate_max=1.5, yaw_acc_max=3.0)  # wheeled-like


def moving(pose: Pose, forward: float = 0.0, lateral: float = 0.0, yaw_rate: float = 0.0, t: float = 0.0) -> RobotState:
    """A state at ``pose`` with a heading-frame velocity [m/s] and yaw rate [rad/s]."""
    c, s = math.cos(pose.yaw), math.sin(pose.yaw)
    return RobotState(t, pose, (c * forward - s * lateral, s * forward + c * lateral, 0.0), yaw_rate)


def straight(length: float = 1.6, lateral: float = 0.0, valid=GROUND, origin: Pose | None = None) -> Waypoints:
    """8 waypoints evenly along the body x axis, optionally drifting sideways by ``lateral`` [m] in total."""
    pts = np.zeros((8, 4))
    pts[:, 0] = np.linspace(length / 8, length, 8)
    pts[:, 1] = np.linspace(lateral / 8, lateral, 8)
    return Waypoints(pts, valid, origin or Pose())
