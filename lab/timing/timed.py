"""Plans whose waypoints are poses at fixed instants (driving): a reference that passes them at those instants.

A car's plan says where to be every 0.5 s (nuScenes / NAVSIM), so its speed is part of the plan; timing it
time-optimally (toppra) would throw that away and drive every plan at the speed limit. Here the current pose
and the waypoints are interpolated by a cubic spline in time, clamped to the current velocity at the start
(no jump at a replan) and free (zero second derivative) at the end, like NAVSIM's resampling of its 8 poses to
0.1 s. What comes out is checked against the limits like every other producer's result
(:func:`lab.timing.limits_check.fit_to_limits`). A plan whose instants the body cannot keep is, by default
(``timing.timed_overrun: retime``), followed along its own path with the speed moving from the current one
toward the plan's segment speeds within the limits (:mod:`lab.timing.speed_tracking`, flag ``"retimed"``);
with ``slow_down`` it is slowed down uniformly, which also cuts the start speed.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
from scipy.interpolate import CubicSpline

from lab.config.schema import TimingConfig
from lab.timing.fallback import stop_reference
from lab.timing.limits_check import START_KEPT, fit_to_limits, sample_profile, time_grid
from lab.timing.path import build_path, heading_dims, is_short, path_speed, start_vector
from lab.timing.reference import TimedReference
from lab.timing.speed_tracking import distinct_points, segment_speeds, tracking_profile
from lab.types import Limits, RobotState, Waypoints, wrap_angle

MIN_LEAD = 1e-3  # [s] a waypoint due sooner than this (a late plan) is dropped: the spline starts at the robot


def timed_reference(
    waypoints: Waypoints,
    state: RobotState,
    limits: Limits,
    cfg: TimingConfig,
    waypoint_dt: float,
    max_reach: float,
) -> TimedReference:
    """A reference through waypoint ``k`` (0-based) at time ``t_obs + (k + 1) * waypoint_dt`` [s].

    Args:
        waypoints: the plan, body frame of ``waypoints.origin``; ``waypoints.t_obs`` dates it.
        state: the robot now; the reference starts at ``state.pose`` with ``state.velocity`` at ``state.t``.
        limits: heading-frame limits checked on the sampled result.
        cfg: ``sample_dt`` [s] of the result.
        waypoint_dt: [s] between consecutive waypoints.
        max_reach: [m] waypoints farther from the robot are pulled in along the ray from it.

    Returns:
        Status ``"timed"``; flags as :func:`lab.timing.parameterize` (``nonfinite``, ``clipped``, ``stale``
        for waypoints already due, ``retimed`` when the instants were given up for the plan's speeds along its
        path, ``start_velocity_clipped`` and ``limits_exceeded`` from the limit fit). When no waypoint is usable,
        the stop reference.
    """
    valid = np.asarray(waypoints.valid, dtype=bool)
    pose, vel, repaired = start_vector(state, valid)
    flags: list[str] = ["nonfinite_state"] if repaired else []
    t0 = state.t if math.isfinite(state.t) else 0.0
    times = waypoints.t_obs + waypoint_dt * np.arange(1, len(waypoints.points) + 1) - t0
    with np.errstate(all="ignore"):
        world = waypoints.world() if np.isfinite(waypoints.origin.as_array()).all() else waypoints.points * np.nan
    world[:, ~valid] = pose[~valid]
    finite = np.isfinite(world).all(axis=1)
    if not finite.all():
        flags.append("nonfinite")
    due = times > MIN_LEAD
    if not due.all():
        flags.append("stale")
    keep = finite & due
    world, times = world[keep], times[keep]
    if len(world) == 0:
        return stop_reference(pose, vel, limits, t0, cfg.sample_dt, (*flags, "too_short"))
    offset = world[:, :3] - pose[:3]
    with np.errstate(over="ignore", invalid="ignore"):  # 1e300 m plans: an inf distance, clipped to the reach below
        dist = np.linalg.norm(offset, axis=1)
    far = dist > max_reach
    if far.any():
        flags.append("clipped")
        world[far, :3] = pose[:3] + offset[far] * (max_reach / dist[far])[:, None]
    pts = np.vstack([pose, world])
    pts[1:, 3] = pose[3] + np.cumsum(wrap_angle(np.diff(pts[:, 3])))  # yaw continuous from the current heading
    knots = np.concatenate([[0.0], times])
    spline = CubicSpline(knots, pts, bc_type=((1, vel), (2, np.zeros(4))))
    duration = float(knots[-1])

    def build(k: float) -> TimedReference:
        t, dt = time_grid(duration * k, cfg.sample_dt)
        u = t / k
        return TimedReference(
            t0,
            dt,
            spline(u),
            spline(u, 1) / k,
            spline(u, 2) / k**2,
            status="timed",
            flags=tuple(flags),
            time_scale=k,
            qddd=spline(u, 3) / k**3,
        )

    ref = fit_to_limits(build, limits)
    if ref is None:  # non-finite samples: cannot happen after the repairs above, kept as a last guard
        return stop_reference(pose, vel, limits, t0, cfg.sample_dt, (*flags, "unsolvable"))
    if ref.time_scale > 1.0 and cfg.timed_overrun == "retime":
        return _retimed(pts, knots, pose, vel, waypoints.valid, limits, cfg, t0, tuple(flags), waypoint_dt)
    if ref.time_scale > 1.0 and float(np.linalg.norm(vel[:3])) > 1e-3:
        ref = replace(ref, flags=(*ref.flags, "start_velocity_clipped"))
    ref.meta.update(
        waypoint_dt=waypoint_dt, path_length=float(np.linalg.norm(np.diff(pts[:, :3], axis=0), axis=1).sum())
    )
    return ref


def _retimed(
    pts: np.ndarray,
    knots: np.ndarray,
    pose: np.ndarray,
    vel: np.ndarray,
    valid: tuple[bool, bool, bool, bool],
    limits: Limits,
    cfg: TimingConfig,
    t0: float,
    flags: tuple[str, ...],
    waypoint_dt: float,
) -> TimedReference:
    """The plan's path from the current pose, timed by :func:`lab.timing.speed_tracking.tracking_profile`.

    ``pts`` ``(n, 4)`` start with the current pose, ``knots`` [s] are their instants from now. A plan that
    stays where the robot is (no length left) brakes to rest.
    """
    flags = (*flags, "retimed")
    points, times = distinct_points(pts, knots, cfg.yaw_length)
    if is_short(points, cfg.yaw_length):
        return stop_reference(pose, vel, limits, t0, cfg.sample_dt, (*flags, "too_short"))
    mask = np.asarray(valid, dtype=bool)
    path = build_path(points, vel, mask, cfg.yaw_length)
    target_s, target_sd = segment_speeds(path.knots, times)
    sd_start = path_speed(path, vel, cfg.yaw_length)
    dims = heading_dims(mask)
    v_lim, a_lim = limits.velocity_vector(), limits.acceleration_vector()
    profile, kept = tracking_profile(path, sd_start, target_s, target_sd, v_lim, a_lim, dims, 4 * cfg.grid_points)
    if profile is None:  # a stage at zero speed (a target of zero): cannot happen for distinct points
        return stop_reference(pose, vel, limits, t0, cfg.sample_dt, (*flags, "unsolvable"))
    ref = fit_to_limits(lambda k: sample_profile(path, profile, t0, cfg.sample_dt, k, "timed", flags), limits)
    if ref is None:
        return stop_reference(pose, vel, limits, t0, cfg.sample_dt, (*flags, "unsolvable"))
    kept /= ref.time_scale  # the limit fit's own slow-down, normally none, also scales the start
    if kept < START_KEPT * sd_start - 1e-9:
        ref = replace(ref, flags=(*ref.flags, "start_velocity_clipped"))
    ref.meta.update(waypoint_dt=waypoint_dt, path_length=path.length, sd_start=kept, sd_requested=sd_start)
    return ref
