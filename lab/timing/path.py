"""The geometric path of a plan: repaired world-frame points, a cubic spline over combined arc length, and its
derivatives in the heading frame the limits are written in.

The path parameter ``s`` [m] is the cumulative combined arc length of the points,
``ds = sqrt(|dp|^2 + (yaw_length * dyaw)^2)``, so a turn on the spot has positive length. Nothing here imports
toppra; :mod:`lab.timing.constraints` and the fallbacks share :func:`heading_derivatives`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.interpolate import CubicSpline

from lab.types import ALPHA_TASK, VALID_DIMS, Family, RobotState, Waypoints, wrap_angle

MIN_STEP = 1e-3  # [m] combined length under which a waypoint repeats the previous one (and a path is too short)
# [m] combined distance under which a waypoint counts as the current pose. A waypoint a few mm ahead (latency)
# would bend the spline out of the clamped start tangent within those mm: a hook toppra can only take slowly.
START_RADIUS = 1e-2
MOVING = 1e-3  # [m/s] combined speed under which the start tangent is left free (the robot is at rest)
X_CAP = 1e12  # [(m/s)^2] cap on sd^2 where no limit binds (a vanishing path derivative)
V_CAP = 1e6  # [m/s, rad/s] a measured velocity beyond this is treated as this (no overflow downstream)


def reach_for(family: Family) -> float:
    """The reach [m] a family's plans can legitimately have: 4x its forward waypoint scale ``alpha_x``."""
    return 4.0 * ALPHA_TASK[family][0]


def default_reach(valid: tuple[bool, bool, bool, bool]) -> float:
    """Reach [m] when neither the caller nor the config gives one.

    The valid mask does not tell indoor robots from cars (both ``(x, y, yaw)``), so this takes the loosest family
    that matches it: a legitimate plan is never clipped, only absurd ones (1e6 m). Callers that know the family
    (the runner) pass :func:`reach_for` of it.
    """
    matching = [reach_for(f) for f, mask in VALID_DIMS.items() if tuple(mask) == tuple(valid)]
    return max(matching) if matching else max(reach_for(f) for f in Family)


def start_vector(state: RobotState, valid: np.ndarray) -> tuple[np.ndarray, np.ndarray, bool]:
    """Current ``(x, y, z, yaw)`` [m, rad] and ``(vx, vy, vz, yaw_rate)`` [m/s, rad/s] of the robot, world frame.

    Velocity in invalid dims is dropped (those dims stay constant). Returns ``(pose, velocity, repaired)``;
    non-finite entries are replaced by zeros and ``repaired`` is True.
    """
    pose = state.pose.as_array()
    vel = np.array([*state.velocity, state.yaw_rate], dtype=float)
    repaired = not (np.isfinite(pose).all() and np.isfinite(vel).all())
    pose = np.where(np.isfinite(pose), pose, 0.0)
    vel = np.clip(np.where(np.isfinite(vel) & valid, vel, 0.0), -V_CAP, V_CAP)
    return pose, vel, repaired


def prepare_points(
    waypoints: Waypoints, start: np.ndarray, max_reach: float, yaw_length: float
) -> tuple[np.ndarray, tuple[str, ...]]:
    """World-frame path points ``(n, 4)``, the current pose first, and the repairs made on the way.

    Drops non-finite rows (``"nonfinite"``), pulls waypoints farther than ``max_reach`` [m] from the robot in
    along the ray from it (``"clipped"``), unwraps yaw so consecutive yaws differ by at most pi, and removes
    waypoints within :data:`MIN_STEP` of the previous kept point or within :data:`START_RADIUS` of the current
    pose (``"duplicates"``). Invalid dims are held at the current value.
    """
    valid = np.asarray(waypoints.valid, dtype=bool)
    flags: list[str] = []
    if np.isfinite(waypoints.origin.as_array()).all():
        with np.errstate(all="ignore"):  # 1e308 rotated overflows to inf: dropped below as non-finite
            world = waypoints.world()
    else:  # a plan relative to an unknown pose says nothing
        world = np.full_like(waypoints.points, np.nan)
    world[:, ~valid] = start[~valid]
    finite = np.isfinite(world).all(axis=1)
    if not finite.all():
        flags.append("nonfinite")
        world = world[finite]
    with np.errstate(over="ignore", invalid="ignore"):  # 1e308 - (-1e308): inf, pulled in to the robot
        d = world[:, :3] - start[:3]
        dist = np.hypot(np.hypot(d[:, 0], d[:, 1]), d[:, 2])  # hypot: no overflow for 1e200 m
    ok = np.isfinite(dist)  # false for finite points so far away their offset overflows (1e308 m)
    if not ok.all():
        if "nonfinite" not in flags:
            flags.append("nonfinite")
        world, d, dist = world[ok], d[ok], dist[ok]
    far = dist > max_reach
    if far.any():
        flags.append("clipped")
        world[far, :3] = start[:3] + d[far] * (max_reach / dist[far])[:, None]
    pts = np.vstack([start, world])
    if valid[3]:
        pts[1:, 3] = start[3] + np.cumsum(wrap_angle(np.diff(pts[:, 3])))
    keep = [0]
    for i in range(1, len(pts)):  # at most 8 rows: a loop is clearer than a vectorised running reference
        if combined_length(pts[i] - pts[keep[-1]], yaw_length) >= (START_RADIUS if len(keep) == 1 else MIN_STEP):
            keep.append(i)
    last = len(pts) - 1
    if len(keep) > 1 and keep[-1] != last:
        # the last waypoint is the plan's goal: keep it exact and drop its near-duplicate before it instead
        tol = START_RADIUS if len(keep) == 2 else MIN_STEP
        if combined_length(pts[last] - pts[keep[-2]], yaw_length) >= tol:
            keep[-1] = last
    if len(keep) < len(pts):
        flags.append("duplicates")
    return pts[keep], tuple(flags)


def combined_length(dq: np.ndarray, yaw_length: float) -> np.ndarray:
    """Combined length [m] of ``(..., 4)`` increments: position and ``yaw_length`` metres per radian."""
    return np.sqrt(np.sum(dq[..., :3] ** 2, axis=-1) + (yaw_length * dq[..., 3]) ** 2)


@dataclass(frozen=True)
class GeometricPath:
    """A C2 path ``q(s) = (x, y, z, yaw)`` [m, rad] over ``s`` in ``[0, length]`` [m], world frame.

    Duck-types toppra's ``AbstractGeometricPath`` (``dof``, ``path_interval``, ``__call__(s, order)``), so
    this module needs no toppra import.
    """

    knots: np.ndarray  # [m] s of each point
    points: np.ndarray  # (n, 4) world-frame points the spline passes through
    spline: CubicSpline
    d1: object  # PPoly of dq/ds
    d2: object  # PPoly of d2q/ds2
    valid: np.ndarray  # (4,) bool: dims of the plan
    clamped: bool  # True when the start tangent is the current direction of motion

    @property
    def length(self) -> float:
        return float(self.knots[-1])

    @property
    def dof(self) -> int:
        return 4

    @property
    def path_interval(self) -> np.ndarray:
        return np.array([0.0, self.length])

    def __call__(self, s: np.ndarray | float, order: int = 0) -> np.ndarray:
        return (self.spline, self.d1, self.d2)[order](s)


def build_path(points: np.ndarray, velocity: np.ndarray, valid: np.ndarray, yaw_length: float) -> GeometricPath:
    """Spline through ``points`` ``(n >= 2, 4)`` over combined arc length.

    When the robot moves (combined speed above :data:`MOVING`), the start derivative is clamped to the unit
    direction of ``velocity`` [m/s, rad/s] in s-units, so the plan leaves tangent to the current motion and the
    current speed maps onto the path exactly. Otherwise (and always at the end) the condition is toppra's
    default, not-a-knot, or zero curvature for two points (a straight line when neither end is clamped).
    """
    knots = np.concatenate([[0.0], np.cumsum(combined_length(np.diff(points, axis=0), yaw_length))])
    speed = float(combined_length(velocity, yaw_length))
    clamped = speed > MOVING
    end = (2, np.zeros(4)) if len(points) == 2 else "not-a-knot"
    start = (1, velocity / speed) if clamped else ((2, np.zeros(4)) if len(points) == 2 else "not-a-knot")
    spline = CubicSpline(knots, points, bc_type=(start, end))
    d1 = spline.derivative()
    return GeometricPath(knots, points, spline, d1, d1.derivative(), valid, clamped)


def path_speed(path: GeometricPath, velocity: np.ndarray, yaw_length: float) -> float:
    """Current speed along the path ``sd`` [m/s of s]: ``velocity`` projected on the start tangent (>= 0)."""
    tangent = path(0.0, 1)
    w = np.array([1.0, 1.0, 1.0, yaw_length**2])
    den = float(np.sum(w * tangent**2))
    return max(float(np.sum(w * tangent * velocity)) / den, 0.0) if den > 0 else 0.0


def heading_dims(valid: np.ndarray) -> np.ndarray:
    """Indices into ``(forward, lateral, up, yaw)`` the limits apply to: planar pair when x or y is used."""
    dims = [0, 1] if valid[0] or valid[1] else []
    dims += [2] if valid[2] else []
    dims += [3] if valid[3] else []
    return np.asarray(dims, dtype=int)


def heading_derivatives(path: GeometricPath, s: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``q'(s)`` and ``q''(s)`` rotated into the heading frame of the path's own yaw, each ``s.shape + (4,)``.

    Columns ``(forward, lateral, up, yaw)``. The heading-frame acceleration of a timing ``(sd, sdd)`` is
    ``d1 * sdd + d2 * sd**2`` (centripetal term included), its velocity ``d1 * sd``.
    """
    flat = np.ravel(s)
    yaw = path(flat)[:, 3]
    c, sn = np.cos(yaw), np.sin(yaw)

    def rotate(d: np.ndarray) -> np.ndarray:
        out = np.stack([c * d[:, 0] + sn * d[:, 1], -sn * d[:, 0] + c * d[:, 1], d[:, 2], d[:, 3]], axis=-1)
        return out.reshape((*np.shape(s), 4))

    return rotate(path(flat, 1)), rotate(path(flat, 2))


def is_short(points: np.ndarray, yaw_length: float) -> bool:
    """True when fewer than two points remain or the combined length is under :data:`MIN_STEP` [m]."""
    return len(points) < 2 or float(np.sum(combined_length(np.diff(points, axis=0), yaw_length))) < MIN_STEP
