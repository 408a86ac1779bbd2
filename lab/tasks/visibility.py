"""What a body's cameras can see: field-of-view tests, PyBullet line-of-sight rays, and 2.5-D view fans.

Tasks that judge visibility (object search: "the object in view"; tracking: "the target in view") and the
experts that explore use these, with the body's own rig, so "seen" means what the body's camera frames show:
inside a camera's frustum, within a range at which the thing still spans a few pixels, and not hidden behind
something (a PyBullet ray from the camera reaches it first).
"""

from __future__ import annotations

import math

import numpy as np
import pybullet as p

from lab.types import Camera, OccupancyGrid, Pose, Rig
from scenes.rendering import camera_eye_and_target

DEFAULT_RIG = Rig((Camera(height=0.6, pitch=math.radians(-10.0)),))  # the lab's default front camera


def camera_eye(cam: Camera, pose: Pose) -> np.ndarray:
    """World position ``(3,)`` [m] of ``cam`` on a body at ``pose``."""
    return np.asarray(camera_eye_and_target(cam, pose)[0], dtype=float)


def in_fov(cam: Camera, pose: Pose, points: np.ndarray, max_range: float) -> np.ndarray:
    """True for world points ``(N, 3)`` [m] inside the camera's frustum and within ``max_range`` [m] of it.

    The frustum is the camera's horizontal and vertical FoV around its heading ``yaw + phi`` and pitch (the
    body's own roll and pitch are ignored, as the renderer does).
    """
    pts = np.atleast_2d(np.asarray(points, dtype=float))
    eye = camera_eye(cam, pose)
    d = pts - eye
    heading = pose.yaw + cam.phi
    fwd = d[:, 0] * math.cos(heading) + d[:, 1] * math.sin(heading)
    left = -d[:, 0] * math.sin(heading) + d[:, 1] * math.cos(heading)
    horizontal = np.hypot(fwd, left)
    azimuth = np.arctan2(left, fwd)
    elevation = np.arctan2(d[:, 2], horizontal) - cam.pitch
    rng = np.linalg.norm(d, axis=1)
    return (
        (np.abs(azimuth) <= cam.hfov / 2)
        & (np.abs(elevation) <= cam.vfov / 2)
        & (rng >= cam.near)
        & (rng <= min(max_range, cam.far))
    )


def line_of_sight(client: int, eye: np.ndarray, points: np.ndarray, body_id: int) -> np.ndarray:
    """True for points ``(N, 3)`` [m] the ray from ``eye`` reaches on body ``body_id`` (its first hit is that
    body) or reaches unobstructed (no hit before the point)."""
    pts = np.atleast_2d(np.asarray(points, dtype=float))
    if len(pts) == 0:
        return np.zeros(0, dtype=bool)
    hits = p.rayTestBatch([list(eye)] * len(pts), pts.tolist(), physicsClientId=client)
    return np.array([h[0] == body_id or h[0] < 0 or h[2] >= 1.0 - 1e-6 for h in hits], dtype=bool)


def visible(client: int, rig: Rig | None, pose: Pose, points: np.ndarray, body_id: int, max_range: float) -> bool:
    """True when some camera of ``rig`` sees some of ``points`` ``(N, 3)`` [m] of body ``body_id``: inside its
    frustum within ``max_range`` [m], with a clear line of sight."""
    rig = rig or DEFAULT_RIG
    pts = np.atleast_2d(np.asarray(points, dtype=float))
    for cam in rig.cameras:
        inside = in_fov(cam, pose, pts, max_range)
        if inside.any() and line_of_sight(client, camera_eye(cam, pose), pts[inside], body_id).any():
            return True
    return False


def box_points(position: tuple[float, float, float], yaw: float, half: tuple[float, float, float]) -> np.ndarray:
    """Points ``(9, 3)`` [m] an object is looked at through: its box centre, and the centres of its top face
    and of its four side faces pulled in to 60 % (rays to the very edges graze neighbouring geometry)."""
    c, s = math.cos(yaw), math.sin(yaw)
    hx, hy, hz = (0.6 * h for h in half)
    local = np.array([[0, 0, 0], [0, 0, hz], [hx, 0, 0], [-hx, 0, 0], [0, hy, 0], [0, -hy, 0]], dtype=float)
    local = np.vstack([local, [[hx, 0, hz], [-hx, 0, hz], [0, hy, hz]]])
    out = np.empty_like(local)
    out[:, 0] = position[0] + c * local[:, 0] - s * local[:, 1]
    out[:, 1] = position[1] + s * local[:, 0] + c * local[:, 1]
    out[:, 2] = position[2] + local[:, 2]
    return out


def view_fan(grid: OccupancyGrid, height_map: np.ndarray, rig: Rig | None, pose: Pose, max_range: float) -> np.ndarray:
    """Cells of ``grid`` the cameras of ``rig`` see from ``pose``, within ``max_range`` [m].

    2.5-D ray casting: rays fan across each camera's horizontal FoV, one per cell of arc at the far end; a ray
    stops at the first cell whose top (``height_map`` [m]) rises above the camera (walls, wardrobes, sofas),
    which is itself seen. Lower things (a table under a camera on a mast) are seen over. Cells off the grid
    block.

    Returns:
        A boolean mask of the grid's shape.
    """
    rig = rig or DEFAULT_RIG
    res = grid.resolution
    h, w = grid.shape
    seen = np.zeros((h, w), dtype=bool)
    steps = np.arange(0.0, max_range + 1e-9, 0.7 * res)  # finer than a cell: no cell skipped along a ray
    for cam in rig.cameras:
        eye = camera_eye(cam, pose)
        n = max(8, math.ceil(cam.hfov * max_range / res))
        heading = pose.yaw + cam.phi + np.linspace(-cam.hfov / 2, cam.hfov / 2, n)
        xs = eye[0] + np.cos(heading)[:, None] * steps[None, :]
        ys = eye[1] + np.sin(heading)[:, None] * steps[None, :]
        ix = np.floor((xs - grid.origin[0]) / res).astype(int)
        iy = np.floor((ys - grid.origin[1]) / res).astype(int)
        off = (ix < 0) | (ix >= w) | (iy < 0) | (iy >= h)
        ixc, iyc = np.clip(ix, 0, w - 1), np.clip(iy, 0, h - 1)
        blocked = off | (height_map[iyc, ixc] > eye[2])
        first = np.where(blocked.any(axis=1), blocked.argmax(axis=1), len(steps))
        keep = (np.arange(len(steps))[None, :] <= first[:, None]) & ~off
        seen[iyc[keep], ixc[keep]] = True
    return seen
