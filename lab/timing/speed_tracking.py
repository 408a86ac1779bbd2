"""Following a timed plan's path at the speeds it asks, changing speed no faster than the limits allow.

A driving plan says where to be at fixed instants. When the body cannot keep them (a plan asking 21 m/s over
its first 0.5 s of a car doing 25 m/s needs about 16 m/s^2 of braking), slowing the whole plan down uniformly
also divides the start speed: the reference starts slower than the car, the car brakes hard at every replan
and never speeds up again, even when the next plan asks for more speed. Here the plan's path is kept and only
its timing is replaced: the speed along the path moves from the current speed toward the plan's own segment
speeds at a bounded tangential acceleration, braking early enough for a slower stretch ahead.

Known limit: a path shorter than the braking distance to the plan's speed (a plan that stops 10 m ahead of a car
at 25 m/s) ends faster than the plan asks, and the reference then holds its last pose
(:class:`lab.timing.reference.TimedReference`) until the next replan. How often evaluated plans do so is not
measured.

Budget (:func:`lab.timing.fallback.split_budget`, shared with the trapezoid fallback): half of each acceleration
limit goes to the tangential term (one constant ``|sdd|`` bound) and half to the curvature term (a speed cap
per grid point), so the limits hold at the grid points; :func:`lab.timing.limits_check.fit_to_limits` checks
the sampled result.
"""

from __future__ import annotations

import numpy as np

from lab.timing.fallback import split_budget
from lab.timing.limits_check import SpeedProfile
from lab.timing.path import MIN_STEP, GeometricPath, combined_length


def distinct_points(points: np.ndarray, times: np.ndarray, yaw_length: float) -> tuple[np.ndarray, np.ndarray]:
    """``points`` ``(n, 4)`` and their ``times`` [s] without rows within :data:`MIN_STEP` of the previous kept
    one (a plan that pauses: its instants survive in the next kept row's time); the first row is always kept."""
    keep = [0]
    for i in range(1, len(points)):  # at most 9 rows
        if combined_length(points[i] - points[keep[-1]], yaw_length) >= MIN_STEP:
            keep.append(i)
    return points[keep], times[keep]


def segment_speeds(knots: np.ndarray, times: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The plan's mean speed on each segment [m/s of s] and the path position of its midpoint [m].

    ``knots`` are the path positions of the points, ``times`` [s] their instants (both increasing, the current
    pose first at time 0).
    """
    return 0.5 * (knots[1:] + knots[:-1]), np.diff(knots) / np.diff(times)


def tracking_profile(
    path: GeometricPath,
    sd_start: float,
    target_s: np.ndarray,
    target_sd: np.ndarray,
    v_lim: np.ndarray,
    a_lim: np.ndarray,
    dims: np.ndarray,
    n: int,
) -> tuple[SpeedProfile | None, float]:
    """Speed along ``path`` on ``n`` grid points that starts at ``sd_start`` [m/s] and follows the target.

    The target (``target_sd`` [m/s] at path positions ``target_s`` [m], linear in between, constant beyond) is
    a wish: it is cut by the limits' speed caps and lowered ahead of every slower stretch by what braking at
    the tangential bound needs; the profile then moves toward it from the start speed at that bound. The
    limits' own caps are hard: the profile can always brake for them, and a start speed above what they admit
    is cut. Returns the profile (None when its times are not finite) and the start speed kept [m/s].
    """
    s, cap, u = split_budget(path, v_lim, a_lim, dims, n)
    # in x = sd^2, accelerating at |sdd| <= u changes x by at most 2 u ds: braking for every later cap
    back = np.minimum.accumulate((cap + 2 * u * s)[::-1])[::-1] - 2 * u * s
    wish = np.minimum(np.interp(s, target_s, target_sd) ** 2, back)
    wish = np.minimum.accumulate((wish + 2 * u * s)[::-1])[::-1] - 2 * u * s
    x = np.empty_like(s)
    x[0] = min(sd_start**2, back[0])
    step = 2 * u * np.diff(s)
    for i in range(len(s) - 1):  # a clip toward the wish each stage; n is a few hundred
        x[i + 1] = min(np.clip(wish[i + 1], x[i] - step[i], x[i] + step[i]), back[i + 1])
    sd = np.sqrt(np.maximum(x, 0.0))
    return SpeedProfile.from_grid(s, sd), float(sd[0])
