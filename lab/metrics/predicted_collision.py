"""Predicted collisions: is a plan clear of the obstacles its own observation's depth cameras saw?

A plan is checked before it is executed, in the body frame of its observation, against a point cloud built
from that observation's depth images with the rig the policy was told (so a miscalibrated camera misplaces
the obstacles, as it would on a robot); points within the body's radius are the body itself. The path is the
polyline from the body origin through the 8 waypoints, interpolated every ``path_step`` metres; a plan whose
path comes closer than the clearance (default: the body's covering radius) to any sensed point is a predicted
collision.

Ground bodies are checked in the plane: points lower than ``floor_margin`` above the body's ground (the floor)
and higher than ``max_height`` (what the body passes under) are dropped and the rest projected to z = 0. Flying
bodies are checked in 3-D against every point, the ground included.

What the cameras do not see is free: a plan leaving the field of view (a side step of a one-camera base) is
checked only where it stays in view. Distances come from open3d's ``KDTreeFlann`` (imported here only).

Per-episode metrics, when ``metrics.predicted_collision`` is on (``lab.runner.episode`` wraps the policy in a
:class:`PredictedCollisionProbe`; the planner collects its ``episode_stats``): ``pred_collision_plans`` (plans
predicted to collide), ``pred_checked_plans`` (non-stop plans checked), ``pred_collision_rate`` (their ratio)
and ``pred_min_clearance`` [m] (closest any checked plan came, at most ``max_range``: nothing sensed nearer).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from lab.config.schema import MetricsConfig
from lab.policies.wrapper import PolicyWrapper
from lab.types import VALID_DIMS, Frame, Observation, Rig

FAR_FRACTION = 0.999  # depth at the far plane (within this) is no hit


def camera_axes(phi: float, pitch: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Forward, right and up unit vectors, body frame, of a camera at azimuth ``phi`` and ``pitch`` [rad].

    Matches ``scenes.rendering``: the view is built with world z as the up vector.
    """
    cp = math.cos(pitch)
    fwd = np.array([math.cos(phi) * cp, math.sin(phi) * cp, math.sin(pitch)])
    right = np.cross(fwd, [0.0, 0.0, 1.0])
    right /= np.linalg.norm(right)
    up = np.cross(right, fwd)
    return fwd, right, up


def depth_to_points(frames: tuple[Frame, ...], rig: Rig, max_range: float, stride: int = 1) -> np.ndarray:
    """Back-project every camera's metric depth into body-frame points ``(N, 3)`` [m].

    ``depth`` is the distance along the optical axis (``scenes.rendering.linearize_depth``); row 0 of an image is
    its top. Pixels at the far plane, or beyond ``max_range`` along the ray, are dropped.
    """
    out = []
    for frame, cam in zip(frames, rig.cameras, strict=True):
        if frame.depth is None:
            continue
        depth = np.asarray(frame.depth, dtype=float)[::stride, ::stride]
        h, w = frame.depth.shape
        u = (np.arange(0, w, stride) + 0.5) / w * 2.0 - 1.0  # -1 left edge .. 1 right edge
        v = 1.0 - (np.arange(0, h, stride) + 0.5) / h * 2.0  # 1 top .. -1 bottom
        tx, ty = math.tan(cam.hfov / 2), math.tan(cam.vfov / 2)
        fwd, right, up = camera_axes(cam.phi, cam.pitch)
        rays = fwd + (u[None, :, None] * tx) * right + (v[:, None, None] * ty) * up  # (h, w, 3), unit forward
        eye = np.array([cam.forward_offset * math.cos(cam.phi), cam.forward_offset * math.sin(cam.phi), cam.height])
        pts = eye + depth[..., None] * rays
        keep = (depth < FAR_FRACTION * cam.far) & (depth * np.linalg.norm(rays, axis=-1) <= max_range)
        out.append(pts[keep])
    return np.concatenate(out) if out else np.zeros((0, 3))


def obstacle_points(points: np.ndarray, planar: bool, floor_margin: float, max_height: float) -> np.ndarray:
    """The points that can touch the body: ground bodies keep the band above the floor, projected to z = 0."""
    if not planar:
        return points
    band = points[(points[:, 2] >= floor_margin) & (points[:, 2] <= max_height)]
    return np.column_stack([band[:, :2], np.zeros(len(band))])


def plan_path(points: np.ndarray, step: float, planar: bool) -> np.ndarray:
    """The polyline from the body origin through the waypoints ``(8, 4)``, every ``step`` [m], ``(M, 3)``."""
    pts = np.vstack([np.zeros(3), np.asarray(points, dtype=float)[:, :3]])
    if planar:
        pts[:, 2] = 0.0
    seg = np.linalg.norm(np.diff(pts, axis=0), axis=1)
    s = np.concatenate([[0.0], np.cumsum(seg)])
    n = max(math.ceil(s[-1] / step), 1) + 1
    q = np.linspace(0.0, s[-1], n)
    return np.column_stack([np.interp(q, s, pts[:, i]) for i in range(3)])


class ClearanceChecker:
    """Nearest-obstacle distances of query points against one point cloud (open3d KD-tree)."""

    def __init__(self, cloud: np.ndarray) -> None:
        import open3d as o3d

        self.n = len(cloud)
        self._tree = None
        if self.n:
            pc = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(np.asarray(cloud, dtype=float)))
            self._tree = o3d.geometry.KDTreeFlann(pc)

    def min_distance(self, queries: np.ndarray) -> float:
        """Smallest distance [m] from any of ``queries`` ``(M, 3)`` to the cloud (inf for an empty cloud)."""
        if self._tree is None:
            return math.inf
        best = math.inf
        for q in np.asarray(queries, dtype=float):
            k, _, d2 = self._tree.search_knn_vector_3d(q, 1)
            if k:
                best = min(best, d2[0])
        return math.sqrt(best)


def plan_clearance(
    points: np.ndarray, frames: tuple[Frame, ...], rig: Rig, cfg: MetricsConfig, planar: bool, self_radius: float = 0.0
) -> float:
    """Closest approach [m] of the plan ``points`` ``(8, 4)`` (body frame) to what ``frames`` sensed.

    Points within ``self_radius`` [m] of the body origin are the body itself (a camera that sees its own head
    or legs), not obstacles: an obstacle there would already be touching it.
    """
    cloud = obstacle_points(depth_to_points(frames, rig, cfg.max_range), planar, cfg.floor_margin, cfg.max_height)
    if self_radius > 0 and len(cloud):
        cloud = cloud[np.linalg.norm(cloud, axis=1) >= self_radius]
    return min(ClearanceChecker(cloud).min_distance(plan_path(points, cfg.path_step, planar)), cfg.max_range)


class PredictedCollisionProbe(PolicyWrapper):
    """Wraps a policy: every plan it returns is checked against its observation's point cloud.

    Anything else (``concurrent``, ``close``, ...) is the wrapped policy's (:class:`PolicyWrapper`).

    Args:
        policy: The policy the loop calls.
        cfg: The ``metrics`` section.
        robot: The body (its ``radius`` [m] is the default clearance, its ``family`` the check's dims).
    """

    def __init__(self, policy: Any, cfg: MetricsConfig, robot: Any) -> None:
        super().__init__(policy)
        self.cfg = cfg
        self.clearance = cfg.clearance if cfg.clearance is not None else float(robot.radius)
        self.planar = not VALID_DIMS[robot.family][2]
        self.self_radius = float(robot.radius)
        self.clearances: list[float] = []  # [m] one per checked plan

    def reset(self, *args: Any, **kwargs: Any) -> None:
        self.clearances = []
        self.policy.reset(*args, **kwargs)

    def act(self, observation: Observation) -> Any:
        plan = self.policy.act(observation)
        if not plan.is_stop():
            self.clearances.append(
                plan_clearance(
                    plan.points, observation.frames, observation.rig, self.cfg, self.planar, self.self_radius
                )
            )
        return plan

    def episode_stats(self) -> dict[str, float]:
        """The predicted-collision figures (module docstring), plus the wrapped policy's own."""
        out = dict(self.policy.episode_stats())
        c = np.asarray(self.clearances, dtype=float)
        hits = int(np.sum(c < self.clearance))
        out.update(
            pred_collision_plans=float(hits),
            pred_checked_plans=float(len(c)),
            pred_collision_rate=hits / len(c) if len(c) else 0.0,
            pred_min_clearance=float(c.min()) if len(c) else self.cfg.max_range,
        )
        return out
