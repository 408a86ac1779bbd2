"""Measures of how a body executed its references, from an episode's arrays: limit saturation, path gaps,
tracking error over time, and the feasibility of each plan."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np

from lab.types import Limits, Pose, wrap_angle


def load_episode(path: Path) -> dict[str, np.ndarray]:
    """Every array of an episode's npz (``lab.results.artifacts.save_trajectories``)."""
    with np.load(path) as z:
        return {k: z[k] for k in z.files}


def _smooth(x: np.ndarray, n: int) -> np.ndarray:
    """Centred moving average over ``n`` samples along axis 0, edges padded with the end values."""
    if n <= 1 or len(x) < n:
        return x
    pad = n // 2
    xp = np.pad(x, ((pad, n - 1 - pad),) + ((0, 0),) * (x.ndim - 1), mode="edge")
    c = np.cumsum(xp, axis=0)
    c = np.concatenate([np.zeros((1, *x.shape[1:])), c])
    return (c[n:] - c[:-n]) / n


def saturation(
    t: np.ndarray,
    executed: np.ndarray,
    limits: Limits,
    fraction: float = 0.95,
    window_s: float = 0.1,
    flying: bool = False,
) -> dict[str, float]:
    """Share of the executed time spent at ``fraction`` or more of a limit.

    Velocities and accelerations are finite differences of the executed poses (heading frame: forward, lateral,
    and vertical for flying bodies), smoothed over ``window_s`` [s] so the trot's bob and sway at a few Hz do not
    count as saturating; lateral acceleration includes the centripetal part, as ``Limits`` defines it.

    Returns:
        ``sat_v``, ``sat_a``, ``sat_yaw_rate``: fractions in ``[0, 1]`` of the samples at a velocity,
        acceleration or yaw-rate limit; ``peak_v``, ``peak_a``, ``peak_yaw_rate``: the largest ratio to a limit.
    """
    t = np.asarray(t, dtype=float)
    if len(t) < 5:
        return {k: math.nan for k in ("sat_v", "sat_a", "sat_yaw_rate", "peak_v", "peak_a", "peak_yaw_rate")}
    n = max(round(window_s / float(np.median(np.diff(t)))), 1)
    pos = _smooth(np.asarray(executed[:, :3], dtype=float), n)
    yaw = _smooth(np.unwrap(executed[:, 3]), n)
    v = np.gradient(pos, t, axis=0)
    a = _smooth(np.gradient(v, t, axis=0), n)
    w = np.gradient(yaw, t)
    c, s = np.cos(yaw), np.sin(yaw)
    dims = 3 if flying else 2

    def heading(vec: np.ndarray) -> np.ndarray:
        return np.column_stack([c * vec[:, 0] + s * vec[:, 1], -s * vec[:, 0] + c * vec[:, 1], vec[:, 2]])[:, :dims]

    rv = np.abs(heading(v)) / np.asarray(limits.v_max[:dims])
    ra = np.abs(heading(a)) / np.asarray(limits.a_max[:dims])
    rw = np.abs(w) / limits.yaw_rate_max
    return {
        "sat_v": float(np.mean(rv.max(axis=1) >= fraction)),
        "sat_a": float(np.mean(ra.max(axis=1) >= fraction)),
        "sat_yaw_rate": float(np.mean(rw >= fraction)),
        "peak_v": float(rv.max()),
        "peak_a": float(ra.max()),
        "peak_yaw_rate": float(rw.max()),
    }


def in_start_frame(executed: np.ndarray) -> np.ndarray:
    """Poses ``(K, 4)`` in the body frame of the first one: every body's path starts at the origin facing +x."""
    x, y, z, yaw = executed[0]
    out = Pose(float(x), float(y), float(z), float(yaw)).to_body(executed)
    out[:, 3] = np.unwrap(out[:, 3])
    return out


def path_gap(path: np.ndarray, source: np.ndarray, dims: int = 2) -> tuple[float, float, float]:
    """Mean and max distance [m] of each ``path`` point to the ``source`` polyline's points, and the endpoint
    distance [m]; both ``(K, >=dims)`` in one frame."""
    p, q = np.asarray(path)[:, :dims], np.asarray(source)[:, :dims]
    d = np.min(np.linalg.norm(p[:, None, :] - q[None, ::2, :], axis=2), axis=1)  # every 2nd source point: enough
    return float(d.mean()), float(d.max()), float(np.linalg.norm(p[-1] - q[-1]))


def tracking_error(arrays: dict[str, np.ndarray], flying: bool) -> tuple[np.ndarray, np.ndarray]:
    """Time [s] and position error [m] of executed against reference (3-D when flying)."""
    dims = 3 if flying else 2
    err = np.linalg.norm(arrays["executed"][:, :dims] - arrays["reference"][:, :dims], axis=1)
    return arrays["t"], err


# the body could not do what the plan asked (retimed: a driving plan whose instants it could not keep)
INFEASIBLE_FLAGS = ("start_velocity_clipped", "limits_exceeded", "retimed")


def plan_feasibility(arrays: dict[str, np.ndarray]) -> list[str]:
    """Per timed plan, in order: ``ok``, or what the timing reported (status ``fallback:...`` / ``stop`` and
    flags such as ``start_velocity_clipped``, ``limits_exceeded``, ``duplicates``), ``;``-joined."""
    status = arrays.get("plan_status", np.zeros(0, dtype=str))
    flags = arrays.get("plan_flags", np.zeros(0, dtype=str))
    out = []
    for s, f in zip(status, flags, strict=True):
        issues = [] if str(s) in ("toppra", "timed") else [str(s)]
        issues += [x for x in str(f).split(",") if x]
        out.append(";".join(issues) or "ok")
    return out


def is_infeasible(verdict: str) -> bool:
    """A fallback (toppra found no timing) or a flag saying the body could not start or stay within its limits;
    repairs of the geometry alone (``duplicates``, ``clipped`` to the reach) are not."""
    parts = verdict.split(";")
    return any(p.startswith("fallback") or p in INFEASIBLE_FLAGS for p in parts)


def yaw_error_rms(arrays: dict[str, Any]) -> float:
    """RMS yaw error [rad] of executed against reference."""
    e = wrap_angle(arrays["executed"][:, 3] - arrays["reference"][:, 3])
    return float(np.sqrt(np.mean(np.square(e))))
