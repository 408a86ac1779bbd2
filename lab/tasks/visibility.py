"""What a body's cameras can see: field-of-view tests, PyBullet line-of-sight rays, and 2.5-D view fans.

Tasks that judge visibility (object search: "the object in view"; tracking: "the target in view") and the
experts that explore use these, with the body's own rig, so "seen" means what the body's camera frames show:
inside a camera's frustum, within a range at which the thing still spans a few pixels, and not hidden behind
something (a PyBullet ray from the camera reaches it first).

QA pairs and the probes grade every named object in one image (:func:`look`), in two grades:

* *clear*: the object's box centre lies inside the central ``CENTRE_FOV`` share of the pinhole frustum
  (:func:`in_frustum`), within ``max_range`` [m] of the camera with a free line of sight, at least
  ``CLEAR_HITS`` of the rays cast through a 4 x 4 x 4 grid of probe points in its box first hit the object
  itself, and about ``MIN_PIXELS`` of the image show it.
* *glimpsed*: any probe point lies in the frustum (out to the far plane) with nothing in front of it.

:func:`in_fov` (an azimuth / elevation box, what the tasks use) and :func:`in_frustum` (the exact pinhole
image, corners of a pitched camera included, what a "no" answer needs) are kept apart on purpose.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import pybullet as p

from lab.types import Camera, OccupancyGrid, Pose, Rig, SceneObject
from scenes.rendering import camera_eye_and_target

DEFAULT_RIG = Rig((Camera(height=0.6, pitch=math.radians(-10.0)),))  # the lab's default front camera
CENTRE_FOV = 0.85  # share of the FoV the centre of a clear object must lie in (not cut by the image edge)
MIN_PIXELS = 60.0  # [px] of the image a clear object covers, about (8 x 8 px of a 128 x 128 frame)
CLEAR_HITS = 12  # of the 64 probe rays at an object (through its box) whose first hit is the object itself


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


# -- what one camera image shows of each object (QA, the probes) ------------------------------------------


@dataclass(frozen=True)
class Seen:
    """How one object shows in one camera image: ``clear`` (askable) or merely ``glimpsed`` (any of it)."""

    obj: SceneObject
    clear: bool
    glimpsed: bool


# Probe grid over an object's bounding box, as fractions of its half extents: 4 x 4 x 4 points, the outer
# ones near the faces, so a sliver of the object showing past an occluder still catches some rays.
_FRACTIONS = np.array([-0.95, -0.32, 0.32, 0.95])
_GRID = np.stack(np.meshgrid(_FRACTIONS, _FRACTIONS, _FRACTIONS, indexing="ij"), axis=-1).reshape(-1, 3)
_CORNERS = np.array([[x, y, z] for x in (-1.0, 1.0) for y in (-1.0, 1.0) for z in (-1.0, 1.0)])


def _box_world(obj: SceneObject, fractions: np.ndarray) -> np.ndarray:
    """World points ``(N, 3)`` [m] at ``fractions`` ``(N, 3)`` of the object's half extents, in its box frame."""
    c, s = math.cos(obj.yaw), math.sin(obj.yaw)
    local = fractions * np.asarray(obj.half_extents)
    return np.column_stack(
        [
            obj.position[0] + c * local[:, 0] - s * local[:, 1],
            obj.position[1] + s * local[:, 0] + c * local[:, 1],
            obj.position[2] + local[:, 2],
        ]
    )


def _probe_points(obj: SceneObject) -> np.ndarray:
    """``(65, 3)`` world points [m]: the box centre, then the 64 points of the probe grid."""
    return _box_world(obj, np.vstack([[0.0, 0.0, 0.0], _GRID]))


def _box_blocks(eye: np.ndarray, pts: np.ndarray, obj: SceneObject) -> np.ndarray:
    """True for segments ``eye -> pts`` ``(N, 3)`` that pass through ``obj``'s bounding box (slab test)."""
    c, s = math.cos(obj.yaw), math.sin(obj.yaw)
    rot = np.array([[c, s, 0.0], [-s, c, 0.0], [0.0, 0.0, 1.0]])  # world -> object frame
    o = rot @ (eye - np.asarray(obj.position))
    d = (pts - eye) @ rot.T
    d = np.where(np.abs(d) < 1e-12, 1e-12, d)  # a segment parallel to a face: a huge slab parameter, not NaN
    half = np.asarray(obj.half_extents)
    t1, t2 = (-half - o) / d, (half - o) / d
    lo, hi = np.minimum(t1, t2).max(axis=1), np.maximum(t1, t2).min(axis=1)
    return (lo <= hi) & (hi > 0.0) & (lo < 1.0 - 1e-6)


def _has_collision(client: int, body_id: int) -> bool:
    """Whether ``body_id`` has a collision shape, i.e. whether PyBullet rays can hit it at all.

    Not cached: PyBullet reuses client and body ids from one episode's world to the next in a process, so a
    cache keyed by them would answer from whatever world a pool worker built before (results would depend on
    the executor's job order)."""
    return bool(p.getCollisionShapeData(body_id, -1, physicsClientId=client))


def _rays(client: int, eye: np.ndarray, pts: np.ndarray, obj: SceneObject, others: Sequence[SceneObject]):
    """Cast rays from ``eye`` through ``pts`` ``(N, 3)`` of ``obj`` and on past the far side of its box.

    Returns:
        ``(sight, surface)``: whether nothing else stands between the eye and each point, and whether the ray's
        first hit is ``obj`` itself (the object's own surface shows at that point of the image). A body without
        a collision shape (the driving mirror's cars) cannot be hit; then the other objects' bounding boxes
        are the occluders and ``surface`` equals ``sight``.
    """
    d = pts - eye
    dist = np.linalg.norm(d, axis=1)
    reach = dist + 2.0 * float(np.linalg.norm(obj.half_extents)) + 0.1  # [m] beyond the box's far side
    ends = eye + d / np.maximum(dist, 1e-9)[:, None] * reach[:, None]
    hits = p.rayTestBatch([list(eye)] * len(pts), ends.tolist(), physicsClientId=client)
    body = np.array([h[0] for h in hits])
    frac = np.array([h[2] if h[0] >= 0 else 1.0 for h in hits])
    surface = body == obj.body_id
    sight = surface | (frac >= dist / reach - 1e-6)  # the first hit, if any, lies beyond the point
    if not _has_collision(client, obj.body_id):
        for other in others:
            if other is not obj and sight.any():
                sight &= ~_box_blocks(eye, pts, other)
        surface = sight
    return sight, surface


def _camera_coords(cam: Camera, pose: Pose, pts: np.ndarray) -> np.ndarray:
    """World points ``(N, 3)`` [m] in the camera's optical frame ``(right, up, forward)`` [m], as the renderer
    builds it (``computeViewMatrix`` towards the pitched heading, world z up)."""
    h, pitch = pose.yaw + cam.phi, cam.pitch
    fwd = np.array([math.cos(h) * math.cos(pitch), math.sin(h) * math.cos(pitch), math.sin(pitch)])
    right = np.array([math.sin(h), -math.cos(h), 0.0])
    up = np.cross(right, fwd)
    return (np.atleast_2d(pts) - camera_eye(cam, pose)) @ np.stack([right, up, fwd]).T


def in_frustum(
    cam: Camera, pose: Pose, pts: np.ndarray, scale: float = 1.0, max_depth: float | None = None
) -> np.ndarray:
    """True for world points ``(N, 3)`` [m] the pinhole camera images: depth between the near plane and
    ``max_depth`` (default the far plane) [m], inside the image shrunk about its centre by ``scale``.

    Exact for the rendered image, unlike ``lab.tasks.visibility.in_fov``, whose azimuth / elevation box misses
    the image corners of a pitched camera: a "no" answer must not overlook a piece showing in a corner.
    """
    c = _camera_coords(cam, pose, pts)
    tx, ty = math.tan(cam.hfov / 2) * scale, math.tan(cam.vfov / 2) * scale
    far = cam.far if max_depth is None else min(max_depth, cam.far)
    z = c[:, 2]
    return (z >= cam.near) & (z <= far) & (np.abs(c[:, 0]) <= z * tx) & (np.abs(c[:, 1]) <= z * ty)


def _image_box_area(cam: Camera, pose: Pose, obj: SceneObject) -> float:
    """Area [px] of the image rectangle around the object's projected bounding-box corners, clipped to the
    image (the whole image when a corner lies behind the near plane: the object fills the view)."""
    c = _camera_coords(cam, pose, _box_world(obj, _CORNERS))
    if np.any(c[:, 2] <= cam.near):
        return float(cam.width * cam.height_px)
    u = (c[:, 0] / (c[:, 2] * math.tan(cam.hfov / 2)) + 1.0) / 2.0 * cam.width
    v = (c[:, 1] / (c[:, 2] * math.tan(cam.vfov / 2)) + 1.0) / 2.0 * cam.height_px
    w = np.clip(u.max(), 0, cam.width) - np.clip(u.min(), 0, cam.width)
    h = np.clip(v.max(), 0, cam.height_px) - np.clip(v.min(), 0, cam.height_px)
    return float(w * h)


def look(scene, cam: Camera, pose: Pose, max_range: float) -> list[Seen]:
    """Every named object of ``scene`` as ``cam`` on a body at ``pose`` sees it.

    Clear (askable): the box centre in the central ``CENTRE_FOV`` of the image, within ``max_range`` [m] with
    a free line of sight, at least ``CLEAR_HITS`` probe rays landing on the object's own surface, and about
    ``MIN_PIXELS`` of the image showing it (the share of probe rays that hit it times the area of its box's
    image). Glimpsed: some probe point in the frustum (out to the far plane) with nothing in front of it.
    """
    objects = [o for o in scene.objects if o.body_id >= 0]
    eye = camera_eye(cam, pose)
    out = []
    for obj in objects:
        pts = _probe_points(obj)
        inside = in_frustum(cam, pose, pts)
        if not inside.any():
            out.append(Seen(obj, False, False))
            continue
        sight, surface = _rays(scene.client, eye, pts[inside], obj, objects)
        clear = (
            bool(in_frustum(cam, pose, pts[:1], CENTRE_FOV)[0])
            and float(np.linalg.norm(pts[0] - eye)) <= max_range
            and bool(line_of_sight(scene.client, eye, pts[:1], obj.body_id)[0])
            and int(surface.sum()) >= CLEAR_HITS
            and surface.mean() * _image_box_area(cam, pose, obj) >= MIN_PIXELS
        )
        out.append(Seen(obj, clear, bool(sight.any())))
    return out
