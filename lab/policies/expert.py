"""The expert: follows the oracle's clearance-aware shortest path, 8 waypoints at a time.

An oracle that offers ``expert_waypoints(t)`` (the driving task's: 8 future poses at 0.5 s from highway-env's
IDM + MOBIL models) plans by itself; the expert then only expresses its world poses in the body frame.

Like the paper's discrete-action data it turns on the spot when the path lies far off its heading
(yaw steps of 15 degrees per waypoint), and it returns the all-zero stop plan inside the goal region.
"""

from __future__ import annotations

import math

import numpy as np

from lab.policies.base import PolicyError, default_spacing
from lab.policies.config import ExpertPolicyConfig
from lab.protocols import Oracle, Policy
from lab.types import NUM_WAYPOINTS, VALID_DIMS, Family, Observation, Rig, Waypoints, wrap_angle

TURN_STEP = math.radians(15.0)  # the paper's atomic turn
LOOKAHEAD = 0.4  # [m] the heading test looks this far along the path


class ExpertPolicy(Policy):
    """Privileged expert: needs the task's oracle at ``reset``."""

    def __init__(self, cfg: ExpertPolicyConfig, family: Family, seed: int) -> None:
        self.family = family
        self.spacing = cfg.spacing or default_spacing(family)
        self.turn_threshold = math.radians(cfg.turn_in_place_deg)
        self.stop_margin = cfg.stop_margin
        self.oracle: Oracle | None = None

    def reset(self, instruction: str, rig: Rig, oracle: Oracle | None = None) -> None:
        if oracle is None:
            raise PolicyError("the expert policy needs the task's oracle")
        if self.stop_margin is not None:
            try:
                oracle.aim(self.stop_margin)  # only the expert reads at_goal / path: success is the task's radius
            except ValueError as exc:
                raise PolicyError(str(exc)) from None
        self.oracle = oracle

    def act(self, observation: Observation) -> Waypoints:
        assert self.oracle is not None, "reset() first"
        pose = observation.pose
        valid = VALID_DIMS[self.family]
        world = self.oracle.expert_waypoints(observation.t)  # an oracle that plans itself (driving: IDM + MOBIL)
        if world is not None:
            return Waypoints(pose.to_body(world), valid, pose, observation.t)
        here = pose.as_array()[:3] if valid[2] else pose.xy
        path = self.oracle.path(here)
        if len(path) <= 1 or self.oracle.at_goal(here):
            return Waypoints.stop(valid, pose, observation.t)
        if path.shape[1] == 3:  # voxel paths: averaging would cut corners the voxel margin does not cover
            return self._fly(path, observation)
        path = _smooth(path)
        s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(path, axis=0), axis=1))])
        ahead = np.interp(min(LOOKAHEAD, s[-1]), s, path[:, 0]), np.interp(min(LOOKAHEAD, s[-1]), s, path[:, 1])
        bearing = math.atan2(ahead[1] - pose.y, ahead[0] - pose.x)
        error = float(wrap_angle(bearing - pose.yaw))
        if abs(error) > self.turn_threshold:
            steps = np.minimum(np.arange(1, NUM_WAYPOINTS + 1) * TURN_STEP, abs(error)) * math.copysign(1, error)
            local = np.zeros((NUM_WAYPOINTS, 4))
            local[:, 3] = steps
            return Waypoints(local, valid, pose, observation.t)
        targets = np.minimum(np.arange(1, NUM_WAYPOINTS + 1) * self.spacing, s[-1])
        xs, ys = np.interp(targets, s, path[:, 0]), np.interp(targets, s, path[:, 1])
        # Heading along the path at each waypoint, from a short central difference.
        d = 0.5 * self.spacing
        x2, y2 = np.interp(targets + d, s, path[:, 0]), np.interp(targets + d, s, path[:, 1])
        x1, y1 = np.interp(targets - d, s, path[:, 0]), np.interp(targets - d, s, path[:, 1])
        yaw = np.arctan2(y2 - y1, x2 - x1)
        yaw = np.where(np.hypot(x2 - x1, y2 - y1) < 1e-6, bearing, yaw)
        world = np.stack([xs, ys, np.full_like(xs, pose.z), np.unwrap(np.concatenate([[pose.yaw], yaw]))[1:]], axis=1)
        return Waypoints(pose.to_body(world), valid, pose, observation.t)

    def _fly(self, path: np.ndarray, observation: Observation) -> Waypoints:
        """A flying body: waypoints along the 3-D path at the spacing, heading along the horizontal motion."""
        pose = observation.pose
        path = _cut_back_step(path)
        s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(path, axis=0), axis=1))])
        targets = np.minimum(np.arange(1, NUM_WAYPOINTS + 1) * self.spacing, s[-1])
        pts = np.stack([np.interp(targets, s, path[:, i]) for i in range(3)], axis=1)
        prev = np.vstack([pose.as_array()[None, :3], pts[:-1]])
        step = pts[:, :2] - prev[:, :2]
        yaw = np.arctan2(step[:, 1], step[:, 0])
        # Climbing or hovering in place: keep the last horizontal heading rather than a meaningless one.
        heading = pose.yaw
        for i in range(NUM_WAYPOINTS):
            heading = yaw[i] if np.hypot(*step[i]) > 0.05 * self.spacing else heading
            yaw[i] = heading
        world = np.column_stack([pts, np.unwrap(np.concatenate([[pose.yaw], yaw]))[1:]])
        return Waypoints(pose.to_body(world), VALID_DIMS[self.family], pose, observation.t)


def _cut_back_step(path: np.ndarray, lookahead: int = 4) -> np.ndarray:
    """Join the start straight to the path point (among the first few) that leaves the least to go.

    A path from a point inside a voxel first steps to that voxel's centre, which may lie behind the body;
    following it would turn the body round at every replan.
    """
    if len(path) <= 2:
        return path
    seg = np.linalg.norm(np.diff(path, axis=0), axis=1)
    remaining = np.concatenate([np.cumsum(seg[::-1])[::-1], [0.0]])  # path length from each point to the end
    k = np.arange(1, min(lookahead, len(path) - 1) + 1)
    cost = np.linalg.norm(path[k] - path[0], axis=1) + remaining[k]
    j = int(k[np.argmin(cost)])
    return np.vstack([path[:1], path[j:]])


def _smooth(path: np.ndarray, window: int = 5) -> np.ndarray:
    """Moving average over grid-path points (endpoints kept) to remove the 8-connected staircase."""
    if len(path) <= window:
        return path
    kernel = np.ones(window) / window
    pad = window // 2
    padded = np.pad(path, ((pad, pad), (0, 0)), mode="edge")
    out = np.stack([np.convolve(padded[:, i], kernel, mode="valid") for i in range(path.shape[1])], axis=1)
    out[0], out[-1] = path[0], path[-1]
    return out
