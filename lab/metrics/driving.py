"""Driving metrics: nuScenes-style open-loop L2 and collision rates, and a PDM-style closed-loop score.

Boxes are rows ``(x, y, heading, length, width)`` [m, rad] of a vehicle's centre; trajectories are sampled at
common instants. Definitions (NAVSIM v1.1's PDM scorer and nuPlan's metrics, adapted to an episode that is
actually driven):

* NC (no at-fault collision): 1 without collisions; 0 for a collision with a vehicle the ego is at fault for,
  0.5 when the ego only hit static objects. Not at fault: the ego at standstill, or hit from behind (the other
  box's centre behind the ego's rear bumper).
* DAC (drivable-area compliance): 0 when any corner of the ego box leaves the drivable area at any instant.
* TTC: 0 when, at some instant with the ego moving, the ego box and an agent ahead of it, both projected at
  constant velocity 0, 0.3, 0.6 or 0.9 s into the future, overlap.
* C (comfort): 1 when every value of every quantity of ``COMFORT_LIMITS`` lies strictly inside its bounds (a
  value at a bound is not comfortable), as nuPlan extracts them: Savitzky-Golay derivatives and smoothing,
  rounded to 1e-8; the jerk is the time derivative of the (smoothed) acceleration magnitude, not the size of a
  jerk vector (steady cornering at 10 m/s and 0.3 rad/s: jerk 0, where the world-frame jerk vector is 0.9 m/s^3).
* EP (ego progress): per window, the ego's progress along the route weighted by the multiplicative metrics,
  ``NC * DAC * progress``, over the larger of that and the expert's planned progress; 1 where both are at most
  5 m (0 if ``NC * DAC`` is 0); averaged over windows. NC 0.5 and 8 of 10 m: EP 0.4, PDMS 0.375 (TTC = C = 1);
  NAVSIM v1.1 has no other multiplier (its driving-direction compliance is a weighted metric of weight 0).
* ``PDMS = NC * DAC * (5 TTC + 5 EP + 2 C) / 12``.

Departures kept on purpose, because the lab scores a whole closed-loop episode instead of NAVSIM's 4 s open-loop
proposal simulated next to PDM-Closed's:

* EP's reference is the expert's plan (IDM + MOBIL) at the window's start, taken as compliant (multiplier 1);
  NAVSIM normalises by the best weighted progress of all proposals, PDM-Closed's weighted by its own NC * DAC.
  A clean 8 m against a 10 m reference that would itself collide (NC 0.5): NAVSIM 8 / max(5, 8) = 1, lab 0.8.
* EP averages windows of ``progress_window`` s (one NAVSIM-like proposal each) and weights every window by the
  episode's NC * DAC, so a collision lowers the progress of windows before it too: 8 and 10 m of 10 and 10 m
  with NC 0.5 from the second window give EP 0.45 (PDMS 0.385 at TTC = C = 1), against 0.65 (PDMS 0.427) were
  only that window weighted.
* Comfort runs over the episode with nuPlan's fixed windows (``DERIVATIVE_WINDOW``, ``ACCELERATION_WINDOW``,
  ``JERK_WINDOW``), where NAVSIM fits its accelerations and jerks over the whole 41-sample proposal: a 1 s brake
  at -4.5 m/s^2 in 4 s at 10 Hz peaks at -4.61 m/s^2 here (C 0) and at -2.39 m/s^2 under one 41-sample fit
  (comfortable).
* The log has no acceleration state, so the body-frame acceleration is derived from speed and heading
  (``dv/dt`` along, ``v * yaw rate`` across); NAVSIM's and nuPlan's motion models set the lateral component to
  0. Entering a curve, 10 m/s with the yaw rate ramping from 0 to 0.3 rad/s in 1 s: jerk 2.48 m/s^3 here, 0
  with the lateral acceleration left out.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

TTC_HORIZONS = (0.0, 0.3, 0.6, 0.9)  # [s]
EP_MIN_PROGRESS = 5.0  # [m] below this the reference progress is too small to compare: EP = 1
STOPPED_SPEED = 5e-2  # [m/s] an ego slower than this is at standstill
# nuPlan comfort bounds: (quantity, lower, upper) in SI units
COMFORT_LIMITS: dict[str, tuple[float, float]] = {
    "lon_acceleration": (-4.05, 2.40),  # [m/s^2]
    "lat_acceleration": (-4.89, 4.89),  # [m/s^2]
    "jerk": (-8.37, 8.37),  # [m/s^3] time derivative of the acceleration's magnitude
    "lon_jerk": (-4.13, 4.13),  # [m/s^3]
    "yaw_rate": (-0.95, 0.95),  # [rad/s]
    "yaw_acceleration": (-1.93, 1.93),  # [rad/s^2]
}
# nuPlan's Savitzky-Golay windows [samples]: derivatives of the heading (its yaw-rate extractor keeps the 5-sample
# default; order 2, 3 for yaw acceleration) and here of the speed, acceleration smoothing, jerk (order 2)
DERIVATIVE_WINDOW, ACCELERATION_WINDOW, JERK_WINDOW = 5, 8, 15
OPEN_LOOP_HORIZONS = (1.0, 2.0, 3.0)  # [s] nuScenes planning: L2 and collision at 1, 2, 3 s


# ---------------------------------------------------------------------------------------------- geometry


def box_corners(boxes: np.ndarray) -> np.ndarray:
    """Corners ``(..., 4, 2)`` [m] of boxes ``(..., 5)``, counter-clockwise from rear right."""
    boxes = np.asarray(boxes, dtype=float)
    c, s = np.cos(boxes[..., 2]), np.sin(boxes[..., 2])
    hl, hw = boxes[..., 3] / 2, boxes[..., 4] / 2
    local = np.stack(
        [np.stack([-hl, -hw], -1), np.stack([hl, -hw], -1), np.stack([hl, hw], -1), np.stack([-hl, hw], -1)], -2
    )
    x = boxes[..., None, 0] + c[..., None] * local[..., 0] - s[..., None] * local[..., 1]
    y = boxes[..., None, 1] + s[..., None] * local[..., 0] + c[..., None] * local[..., 1]
    return np.stack([x, y], axis=-1)


def boxes_overlap(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """True where boxes ``a`` and ``b`` (broadcast ``(..., 5)``) overlap (separating-axis test; NaN: False)."""
    a, b = np.broadcast_arrays(np.asarray(a, dtype=float), np.asarray(b, dtype=float))
    out = np.zeros(a.shape[:-1], dtype=bool)
    reach = (np.hypot(a[..., 3], a[..., 4]) + np.hypot(b[..., 3], b[..., 4])) / 2
    with np.errstate(invalid="ignore"):
        near = np.hypot(a[..., 0] - b[..., 0], a[..., 1] - b[..., 1]) <= reach
    if not near.any():
        return out
    ca, cb = box_corners(a[near]), box_corners(b[near])
    separated = np.zeros(len(ca), dtype=bool)
    for corners in (ca, cb):
        for edge in (0, 1):
            d = corners[:, edge + 1] - corners[:, edge]
            axis = np.stack([-d[:, 1], d[:, 0]], axis=1)
            pa, pb = np.einsum("nkd,nd->nk", ca, axis), np.einsum("nkd,nd->nk", cb, axis)
            separated |= (pa.max(1) < pb.min(1)) | (pb.max(1) < pa.min(1))
    out[near] = ~separated
    return out


def to_local(box: np.ndarray, xy: np.ndarray) -> np.ndarray:
    """Points ``(..., 2)`` in the frame of ``box`` ``(..., 5)`` (x forward, y left) [m]."""
    c, s = np.cos(box[..., 2]), np.sin(box[..., 2])
    dx, dy = xy[..., 0] - box[..., 0], xy[..., 1] - box[..., 1]
    return np.stack([c * dx + s * dy, -s * dx + c * dy], axis=-1)


# ---------------------------------------------------------------------------------------------- sub-scores


def no_collision(
    ego: np.ndarray,
    ego_speed: np.ndarray,
    agents: np.ndarray,
    static: np.ndarray,
    contact: np.ndarray | None = None,
) -> tuple[float, str]:
    """NC over an episode and why: ego boxes ``(T, 5)``, speeds ``(T,)`` [m/s], agent boxes ``(T, N, 5)`` (NaN
    where absent), ``static`` ``(N,)`` marks objects. ``contact`` ``(T, N)`` adds contacts the boxes at the
    sampled instants miss (a simulator's crash flag between samples). Each agent counts once, at its first."""
    hits = boxes_overlap(ego[:, None, :], agents)  # (T, N)
    if contact is not None:
        hits |= contact
    score, why, seen = 1.0, "no collision", set()
    for k, n in zip(*np.nonzero(hits), strict=True):
        if n in seen:
            continue
        seen.add(n)
        behind = to_local(ego[k], agents[k, n, :2])[0] < -ego[k, 3] / 2
        if ego_speed[k] < STOPPED_SPEED or (behind and not static[n]):
            continue  # not at fault
        worth = 0.5 if static[n] else 0.0
        if worth < score:
            score, why = worth, f"at-fault collision with {'an object' if static[n] else 'a vehicle'} at step {k}"
    return score, why


def drivable_area_compliance(ego: np.ndarray, on_road: Callable[[np.ndarray], np.ndarray]) -> float:
    """DAC: 1 when every corner of every ego box ``(T, 5)`` is on the road (``on_road(points (..., 2))``)."""
    return float(bool(np.all(on_road(box_corners(ego)))))


def time_to_collision(
    ego: np.ndarray,
    ego_speed: np.ndarray,
    agents: np.ndarray,
    agent_speed: np.ndarray,
    horizons: tuple[float, ...] = TTC_HORIZONS,
) -> float:
    """TTC: 0 when a constant-velocity projection of the moving ego hits an agent ahead within ``horizons`` [s]."""
    moving = ego_speed >= STOPPED_SPEED
    if not moving.any():
        return 1.0
    e, ev, a, av = ego[moving], ego_speed[moving], agents[moving], np.nan_to_num(agent_speed[moving])
    ahead = to_local(e[:, None, :], a[..., :2])[..., 0] > 0  # (T', N) agent centres in front of the ego
    for h in horizons:
        ep = e.copy()
        ep[:, 0] += h * ev * np.cos(e[:, 2])
        ep[:, 1] += h * ev * np.sin(e[:, 2])
        ap = a.copy()
        ap[..., 0] += h * av * np.cos(a[..., 2])
        ap[..., 1] += h * av * np.sin(a[..., 2])
        if np.any(boxes_overlap(ep[:, None, :], ap) & ahead):
            return 0.0
    return 1.0


def _savgol(x: np.ndarray, dt: float, window: int, order: int, deriv: int = 0) -> np.ndarray:
    """Savitzky-Golay smoothing (``deriv`` 0) or derivative of ``x`` sampled every ``dt`` [s]: a polynomial of
    ``order`` fitted over ``window`` samples, both cut to what a short series allows (scipy's default edges)."""
    from scipy.signal import savgol_filter

    x = np.asarray(x, dtype=float)
    window = min(window, len(x))
    order = min(order, window - 1)
    if order < deriv or window < 2:
        return np.zeros_like(x) if deriv else x.copy()
    return savgol_filter(x, window, order, deriv=deriv, delta=dt)


def comfort_signals(t: np.ndarray, heading: np.ndarray, speed: np.ndarray) -> dict[str, np.ndarray]:
    """The quantities of ``COMFORT_LIMITS`` over a trajectory sampled at uniform times ``t`` [s], as nuPlan
    extracts them (each rounded to 1e-8): yaw rate and yaw acceleration from the unwrapped heading, and the
    speed's rate of change, over ``DERIVATIVE_WINDOW`` samples; accelerations smoothed over
    ``ACCELERATION_WINDOW``; jerks the derivatives over ``JERK_WINDOW`` of the smoothed longitudinal
    acceleration and of the smoothed acceleration magnitude. The body-frame acceleration the ego's state would
    carry is derived from the log: ``dv/dt`` along, ``v * yaw rate`` across."""
    dt = float(np.mean(np.diff(t))) if len(t) > 1 else 1.0
    yaw = np.unwrap(heading)
    yaw_rate = _savgol(yaw, dt, DERIVATIVE_WINDOW, 2, deriv=1)
    yaw_acc = _savgol(yaw, dt, DERIVATIVE_WINDOW, 3, deriv=2)
    acc_x, acc_y = _savgol(speed, dt, DERIVATIVE_WINDOW, 2, deriv=1), speed * yaw_rate
    lon_acc = np.round(_savgol(acc_x, dt, ACCELERATION_WINDOW, 2), 8)
    lat_acc = np.round(_savgol(acc_y, dt, ACCELERATION_WINDOW, 2), 8)
    acc_mag = np.round(_savgol(np.hypot(acc_x, acc_y), dt, ACCELERATION_WINDOW, 2), 8)
    return {
        "lon_acceleration": lon_acc,
        "lat_acceleration": lat_acc,
        "jerk": np.round(_savgol(acc_mag, dt, JERK_WINDOW, 2, deriv=1), 8),
        "lon_jerk": np.round(_savgol(lon_acc, dt, JERK_WINDOW, 2, deriv=1), 8),
        "yaw_rate": np.round(yaw_rate, 8),
        "yaw_acceleration": np.round(yaw_acc, 8),
    }


def comfort(t: np.ndarray, heading: np.ndarray, speed: np.ndarray) -> tuple[float, dict[str, float]]:
    """C and, per quantity, its worst ratio to its bound. C is 1 when every value of every quantity lies strictly
    between its bounds (a value at a bound, ratio 1, is not comfortable), else 0."""
    signals = comfort_signals(np.asarray(t, float), np.asarray(heading, float), np.asarray(speed, float))
    ratios, inside = {}, True
    for name, (lo, hi) in COMFORT_LIMITS.items():
        x = signals[name]
        inside &= bool(np.all((x > lo) & (x < hi)))
        ratios[name] = float(max(0.0, np.max(x) / hi if hi > 0 else 0.0, np.min(x) / lo if lo < 0 else 0.0))
    return float(inside), ratios


def ego_progress(
    ego_progress_m: np.ndarray, reference_progress_m: np.ndarray, nc: float = 1.0, dac: float = 1.0
) -> float:
    """EP: mean over windows of the ego's progress weighted by the multiplicative metrics, ``NC * DAC * ego``,
    over the larger of that and the reference's progress (raw progress below 0 counts as 0). A window whose
    larger progress is at most ``EP_MIN_PROGRESS`` scores 1 (0 when ``NC * DAC`` is 0); so does an empty list."""
    weight = float(nc) * float(dac)
    unmeasured = 1.0 if weight > 0 else 0.0
    ego_m = weight * np.clip(np.asarray(ego_progress_m, float), 0.0, None)
    ref_m = np.clip(np.asarray(reference_progress_m, float), 0.0, None)
    if len(ego_m) == 0:
        return unmeasured
    best = np.maximum(ego_m, ref_m)
    measurable = best > EP_MIN_PROGRESS
    ratio = np.full(len(ego_m), unmeasured)
    ratio[measurable] = ego_m[measurable] / best[measurable]
    return float(np.mean(ratio))


def pdms(nc: float, dac: float, ttc: float, ep: float, c: float) -> float:
    """``NC * DAC * (5 TTC + 5 EP + 2 C) / 12``; ``ep`` as :func:`ego_progress` gives it with the same NC, DAC."""
    return nc * dac * (5.0 * ttc + 5.0 * ep + 2.0 * c) / 12.0


# ---------------------------------------------------------------------------------------------- open loop


def open_loop(
    plans: list[np.ndarray],
    experts: list[np.ndarray | None],
    plan_times: list[float],
    waypoint_dt: float,
    ego_size: tuple[float, float],
    traffic_t: np.ndarray,
    traffic: np.ndarray,
) -> dict[str, float]:
    """nuScenes-style L2 [m] to the expert's plan and collision rates of plans with the traffic's actual future.

    Args:
        plans: world waypoints ``(8, 4)`` of each plan; ``experts`` the expert's at the same instants (None: no
            expert plan at that instant, left out of L2).
        plan_times: [s] observation time of each plan; waypoint ``i`` is due ``(i + 1) * waypoint_dt`` later.
        ego_size: ego ``(length, width)`` [m].
        traffic_t: ``(T,)`` [s] instants of ``traffic`` ``(T, N, 5)``, the other agents' boxes (NaN: absent).

    Returns:
        ``ol_l2_<h>s`` and ``ol_col_<h>s`` for h in 1, 2, 3 s, and their means ``ol_l2_avg``, ``ol_col_avg``.
        A plan collides by ``h`` when any waypoint box up to ``h`` overlaps an agent where it actually was then;
        plans whose horizon runs past the episode's end are not counted at that horizon.
    """
    out: dict[str, float] = {}
    for h in OPEN_LOOP_HORIZONS:
        i = round(h / waypoint_dt) - 1
        l2 = [float(np.linalg.norm(p[i, :2] - e[i, :2])) for p, e in zip(plans, experts, strict=True) if e is not None]
        cols = []
        for plan, t0 in zip(plans, plan_times, strict=True):
            if len(traffic_t) == 0 or t0 + h > traffic_t[-1] + 1e-6:
                continue
            hit = False
            for j in range(i + 1):
                k = int(np.argmin(np.abs(traffic_t - (t0 + (j + 1) * waypoint_dt))))
                box = np.array([plan[j, 0], plan[j, 1], plan[j, 3], *ego_size])
                hit |= bool(np.any(boxes_overlap(box[None, :], traffic[k])))
            cols.append(float(hit))
        out[f"ol_l2_{h:g}s"] = float(np.mean(l2)) if l2 else math.nan
        out[f"ol_col_{h:g}s"] = float(np.mean(cols)) if cols else math.nan
    for kind in ("l2", "col"):
        vals = [out[f"ol_{kind}_{h:g}s"] for h in OPEN_LOOP_HORIZONS if math.isfinite(out[f"ol_{kind}_{h:g}s"])]
        out[f"ol_{kind}_avg"] = float(np.mean(vals)) if vals else math.nan
    return out


def path_errors(executed: np.ndarray, reference: np.ndarray, slip_length: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    """Lateral [m] and heading [rad] errors of executed poses ``(K, >=4)`` against a reference path ``(M, >=2)``:
    the signed distance to the nearest reference segment (left positive), and the executed yaw minus the
    heading a car would have there: the path's direction less the slip ``asin(slip_length * kappa)`` of a
    bicycle's centre (``slip_length`` [m] from the rear axle to the centre; 0 for a point that moves along its
    heading). Along-track lag does not count."""
    ex, ref = np.asarray(executed, float), np.asarray(reference, float)
    a, b = ref[:-1, :2], ref[1:, :2]
    ab = b - a
    seg2 = np.sum(ab**2, axis=1)
    keep = seg2 > 1e-12  # repeated points (a reference at rest) have no direction
    if not keep.any():
        raise ValueError("the reference path does not move")
    a, ab, seg2 = a[keep], ab[keep], seg2[keep]
    direction = np.unwrap(np.arctan2(ab[:, 1], ab[:, 0]))
    length = np.sqrt(seg2)
    curvature = np.gradient(direction) / length if len(direction) > 1 else np.zeros(1)
    slip = np.arcsin(np.clip(slip_length * curvature, -0.9, 0.9))
    lat, head = np.empty(len(ex)), np.empty(len(ex))
    for k, p in enumerate(ex):
        u = np.clip(np.sum((p[:2] - a) * ab, axis=1) / seg2, 0.0, 1.0)
        q = a + u[:, None] * ab
        j = int(np.argmin(np.sum((q - p[:2]) ** 2, axis=1)))
        d = p[:2] - q[j]
        c, s = ab[j] / length[j]
        lat[k] = -d[0] * s + d[1] * c
        head[k] = (p[3] - (direction[j] - slip[j]) + math.pi) % (2 * math.pi) - math.pi
    return lat, head
