"""References that need no solver: a trapezoidal speed profile along a path, and the stop (brake and hold).

Both are checked like toppra's result (:func:`lab.timing.limits_check.fit_to_limits`).
"""

from __future__ import annotations

import math

import numpy as np

from lab.timing.limits_check import MAX_ITER, SpeedProfile, limit_ratio, time_grid
from lab.timing.path import X_CAP, GeometricPath, heading_derivatives
from lab.timing.reference import TimedReference
from lab.types import Limits

REST = 1e-3  # velocity ratio to the limits under which the robot counts as at rest


def split_budget(
    path: GeometricPath, v_lim: np.ndarray, a_lim: np.ndarray, dims: np.ndarray, n: int
) -> tuple[np.ndarray, np.ndarray, float]:
    """Grid ``s`` [m] of ``n`` points on ``path``, the cap on ``sd^2`` [(m/s)^2] at each and the bound ``u`` on
    ``|sdd|`` [m/s^2]: half of each acceleration limit for the curvature term, half for the tangential one, and
    the velocity limits, in the dims ``dims`` of the heading frame."""
    s = np.linspace(0.0, path.length, max(n, 2))
    hd1, hd2 = heading_derivatives(path, s)
    hd1, hd2, v_lim, a_lim = np.abs(hd1[:, dims]), np.abs(hd2[:, dims]), v_lim[dims], a_lim[dims]
    with np.errstate(divide="ignore", over="ignore"):
        cap = np.minimum((v_lim / hd1) ** 2, 0.5 * a_lim / hd2).min(axis=1)
        u = min(0.5 * float(np.min(a_lim / hd1)), 1e6)
    return s, np.minimum(cap, X_CAP), u


def trapezoid_profile(
    path: GeometricPath, sd_start: float, v_lim: np.ndarray, a_lim: np.ndarray, dims: np.ndarray, n: int
) -> SpeedProfile | None:
    """Accelerate, cruise under the speed cap, decelerate to rest, on ``n`` grid points of ``path``.

    Half of each acceleration limit goes to the tangential term ``R q' sdd`` (one constant ``|sdd|`` bound for
    the whole path) and half to the curvature term ``R q'' sd^2`` (a speed cap per grid point), so each limit
    holds at the grid points; the speed cap also honours the velocity limits. The two passes of the classic
    profile are cumulative minima (vectorised). ``sd_start`` [m/s] is clipped to what the profile admits.
    """
    s, cap, u = split_budget(path, v_lim, a_lim, dims, n)
    cap[-1] = 0.0
    # backward pass: x[i] <= x[j] + 2 u (s_j - s_i) for all j >= i, i.e. able to brake for every later cap
    back = np.minimum.accumulate((cap + 2 * u * s)[::-1])[::-1] - 2 * u * s
    back[0] = min(back[0], sd_start**2)
    # forward pass: x[i] <= x[j] + 2 u (s_i - s_j) for all j <= i, i.e. reached by accelerating at u at most
    x = np.minimum.accumulate(back - 2 * u * s) + 2 * u * s
    return SpeedProfile.from_grid(s, np.sqrt(np.maximum(x, 0.0)))


def _brake_time(vb: np.ndarray, lim_a: np.ndarray) -> float:
    """Shortest braking time [s] of heading-frame velocity ``vb`` (forward, lateral, up, yaw) under ``lim_a``.

    Braking scales ``vb`` by ``sigma = 1 - t/T``; the heading-frame acceleration is
    ``-vb/T + omega(t) J vb sigma``: per dim ``alpha / T + beta sigma^2``, convex in ``sigma^2``, so checking
    ``sigma in {0, 1}`` suffices: ``|alpha| / T <= A`` and ``|alpha / T + beta| <= A``.
    """
    alpha = -vb
    beta = np.array([-vb[3] * vb[1], vb[3] * vb[0], 0.0, 0.0])
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        y = np.minimum(lim_a / np.abs(alpha), (lim_a - np.sign(alpha) * beta) / np.abs(alpha))
    y = y[np.isfinite(y) & (y > 0)]
    return 1.0 / float(y.min()) if len(y) else 1.0


def _braking(pose: np.ndarray, vb: np.ndarray, T: float, dt: float) -> tuple[np.ndarray, ...]:
    """Sampled ``(dt, q, qd, qdd)`` of braking from heading-frame ``vb`` to rest in ``T`` [s]."""
    t, dt = time_grid(T, dt)
    sigma = 1.0 - t / T
    omega = vb[3] * sigma
    yaw = pose[3] + vb[3] * (t - t**2 / (2 * T))
    c, s = np.cos(yaw), np.sin(yaw)
    v_h = vb[None, :] * sigma[:, None]
    a_h = -vb[None, :] / T + np.stack([-omega * v_h[:, 1], omega * v_h[:, 0], 0 * t, 0 * t], axis=1)

    def to_world(h: np.ndarray) -> np.ndarray:
        return np.stack([c * h[:, 0] - s * h[:, 1], s * h[:, 0] + c * h[:, 1], h[:, 2], h[:, 3]], axis=1)

    qd, qdd = to_world(v_h), to_world(a_h)
    # planar position has no closed form while turning: trapezoidal integration on a 10x finer grid
    tf = np.linspace(0.0, T, 10 * len(t) + 1)
    yf = pose[3] + vb[3] * (tf - tf**2 / (2 * T))
    sf = 1.0 - tf / T
    vx = (np.cos(yf) * vb[0] - np.sin(yf) * vb[1]) * sf
    vy = (np.sin(yf) * vb[0] + np.cos(yf) * vb[1]) * sf
    q = np.empty((len(t), 4))
    for j, v in ((0, vx), (1, vy)):
        cum = np.concatenate([[0.0], np.cumsum(0.5 * (v[1:] + v[:-1]) * np.diff(tf))])
        q[:, j] = pose[j] + np.interp(t, tf, cum)
    q[:, 2] = pose[2] + vb[2] * (t - t**2 / (2 * T))
    q[:, 3] = yaw
    return dt, q, qd, qdd


def stop_reference(
    pose: np.ndarray,
    velocity: np.ndarray,
    limits: Limits,
    t0: float,
    dt: float,
    flags: tuple[str, ...] = (),
) -> TimedReference:
    """Brake from ``velocity`` (world ``(vx, vy, vz, yaw_rate)``) to rest, then hold; or hold ``pose`` at rest.

    The heading-frame velocity keeps its direction and shrinks linearly to zero (a straight line when the yaw
    rate is zero, the current arc otherwise), in the shortest time the acceleration limits allow. A current
    velocity beyond the limits (velocity or its centripetal acceleration) is scaled down first and flagged
    ``"start_velocity_clipped"``. Status ``"stop"``.
    """
    c, s = math.cos(pose[3]), math.sin(pose[3])
    vb = np.array([c * velocity[0] + s * velocity[1], -s * velocity[0] + c * velocity[1], velocity[2], velocity[3]])
    lim_v, lim_a = limits.velocity_vector(), limits.acceleration_vector()
    ratio_v = float(np.max(np.abs(vb) / lim_v))
    if ratio_v < REST:
        z = np.zeros((1, 4))
        return TimedReference(t0, dt, pose[None, :].copy(), z, z.copy(), status="stop", flags=flags)
    centripetal = abs(vb[3]) * np.abs(vb[[1, 0]]) / lim_a[:2]  # scales with the square of the velocity
    scale = min(1.0, 1.0 / ratio_v, *(math.sqrt(0.999 / r) for r in centripetal if r > 0.999))
    if scale < 1.0:
        vb = vb * scale
        flags = (*flags, "start_velocity_clipped")
    T = _brake_time(vb, lim_a)
    for _ in range(MAX_ITER):  # the analytic time is exact; this only absorbs rounding
        dt_used, q, qd, qdd = _braking(pose, vb, T, dt)
        ref = TimedReference(t0, dt_used, q, qd, qdd, status="stop", flags=flags)
        r = limit_ratio(ref, limits)
        if r.within or not math.isfinite(r.acceleration):
            break
        T *= r.acceleration * (1.0 + 1e-6)
    ref.meta["ratios"] = tuple(r)
    return ref
