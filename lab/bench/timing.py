"""``navlab bench timing``: cost and limit honesty of :func:`lab.timing.parameterize` against toppra's defaults.

Both run side by side in one process on the same plans and the same geometric path:

- ours: the whole :func:`parameterize` call (repairs, spline, toppra on a 50-point grid with sub-sampled
  heading-frame constraints, constant-acceleration sampling, measured time-scaling);
- toppra default: ``TOPPRA(constraints, path)`` with its automatic grid, the default ``ParametrizeSpline``
  output, the same heading-frame constraint classes at toppra's own discretisation (grid point and next grid
  point, ``n_sub = 1``), no margin and no time-scaling; timed from construction through sampling ``q, qd, qdd``.

Ratios are worst sampled heading-frame ``|v| / v_max`` and ``|a| / a_max`` over all plans.
"""

from __future__ import annotations

import math
import time

import numpy as np

from lab.timing import TimedReference, limit_ratio, parameterize
from lab.timing.path import build_path, heading_dims, prepare_points, reach_for, start_vector
from lab.types import ALPHA_TASK, NUM_WAYPOINTS, VALID_DIMS, Family, Limits, Pose, RobotState, Waypoints

WHEELED = Limits(v_max=(0.7, 0.7, 0.5), a_max=(1.0, 1.0, 1.0), yaw_rate_max=1.5, yaw_acc_max=3.0)
INDOOR = VALID_DIMS[Family.INDOOR]


def random_plan(rng: np.random.Generator) -> tuple[Waypoints, RobotState]:
    """A policy-like indoor plan and the robot state it is timed from.

    Forward-ish: waypoints advance along a curve of random curvature, scaled by the indoor ``alpha_task``,
    with a little noise; one plan in ten turns on the spot. The robot moves forward at a random speed with a
    small lateral slip and a yaw rate near the plan's initial curvature times its speed (it was tracking a
    similar plan), and has moved on a little since the observation (0-0.1 s of latency).
    """
    ax, ay, _, ayaw = ALPHA_TASK[Family.INDOOR]
    pts = np.zeros((NUM_WAYPOINTS, 4))
    frac = np.linspace(1, NUM_WAYPOINTS, NUM_WAYPOINTS) / NUM_WAYPOINTS
    if rng.random() < 0.1:  # turn on the spot, the robot creeping
        pts[:, 3] = frac * rng.uniform(-ayaw, ayaw)
        v_f, w = rng.uniform(0.0, 0.1), rng.uniform(-0.5, 0.5)
    else:
        reach, bend = rng.uniform(0.3, 1.0), rng.uniform(-1.0, 1.0)
        u = frac * reach
        pts[:, 0] = ax * u + rng.normal(0, 0.005, NUM_WAYPOINTS)
        pts[:, 1] = ay * bend * u**2 + rng.normal(0, 0.005, NUM_WAYPOINTS)
        pts[:, 3] = np.clip(np.arctan2(2 * ay * bend * u, ax) + rng.normal(0, 0.02, NUM_WAYPOINTS), -ayaw, ayaw)
        # the robot was tracking a similar plan: forward speed, and a yaw rate near the plan's own at its start
        v_f = rng.uniform(0.0, 0.7)
        w = v_f * 2 * ay * bend / ax**2 + rng.normal(0, 0.1)
    v_l = rng.normal(0.0, 0.02)
    origin = Pose(rng.uniform(-5, 5), rng.uniform(-5, 5), 0.0, rng.uniform(-math.pi, math.pi))
    lag = rng.uniform(0.0, 0.1)  # [s] the robot moved on while the plan was computed
    yaw = origin.yaw + w * lag
    pose = Pose(origin.x + v_f * lag * math.cos(origin.yaw), origin.y + v_f * lag * math.sin(origin.yaw), 0.0, yaw)
    c, s = math.cos(yaw), math.sin(yaw)
    state = RobotState(t=0.0, pose=pose, velocity=(c * v_f - s * v_l, s * v_f + c * v_l, 0.0), yaw_rate=w)
    return Waypoints(pts, INDOOR, origin), state


def _toppra_default(waypoints: Waypoints, state: RobotState, limits: Limits, sd_start: float) -> TimedReference | None:
    """toppra with its defaults on our path and constraints (see the module docstring); None when it fails."""
    import toppra.algorithm as algorithm

    from lab.timing.constraints import heading_constraints

    valid = np.asarray(waypoints.valid)
    pose, vel, _ = start_vector(state, valid)
    points, _ = prepare_points(waypoints, pose, reach_for(Family.INDOOR), 0.3)
    path = build_path(points, vel, valid, 0.3)
    cons = heading_constraints(path, heading_dims(valid), limits.velocity_vector(), limits.acceleration_vector(), 1)
    traj = algorithm.TOPPRA(cons, path).compute_trajectory(sd_start, 0.0)
    if traj is None:
        return None
    t = np.append(np.arange(0.0, traj.duration, 0.01), traj.duration)
    return TimedReference(0.0, 0.01, traj(t), traj(t, 1), traj(t, 2))


def run(n: int = 1000, seed: int = 0) -> dict:
    """Time ``n`` random plans both ways; medians and p90 in ms, worst ratios, fallback and failure counts."""
    rng = np.random.default_rng(seed)
    parameterize(*random_plan(np.random.default_rng(seed + 1)), WHEELED)  # import toppra outside the clock
    ours_ms, base_ms, ours_r, base_r = [], [], [], []
    fallbacks = base_fail = scaled = clipped = stops = 0
    kept: list[float] = []  # start speed kept / the robot's own, where it was cut
    for _ in range(n):
        plan, state = random_plan(rng)
        t = time.perf_counter()
        ref = parameterize(plan, state, WHEELED, max_reach=reach_for(Family.INDOOR))
        ours_ms.append(1e3 * (time.perf_counter() - t))
        ours_r.append(limit_ratio(ref, WHEELED))
        fallbacks += int(ref.is_fallback)
        scaled += int(ref.time_scale > 1.0)
        if "start_velocity_clipped" in ref.flags:
            clipped += 1
            kept.append(ref.meta["sd_start"] / ref.meta["sd_requested"] if ref.meta.get("sd_requested") else 0.0)
        stops += int(ref.status == "stop")
        if ref.status == "stop":  # nothing to time (the plan reduced to the current pose)
            continue
        t = time.perf_counter()
        base = _toppra_default(plan, state, WHEELED, float(ref.meta["sd_start"]))
        base_ms.append(1e3 * (time.perf_counter() - t))
        if base is None:
            base_fail += 1
        else:
            base_r.append(limit_ratio(base, WHEELED))

    def summary(ms: list[float], ratios: list) -> dict:
        r = np.array(ratios) if ratios else np.full((1, 2), np.nan)
        return {
            "median_ms": float(np.median(ms)),
            "p90_ms": float(np.percentile(ms, 90)),
            "worst_v_ratio": float(r[:, 0].max()),
            "worst_a_ratio": float(r[:, 1].max()),
        }

    return {
        "n": n,
        "ours": {
            **summary(ours_ms, ours_r),
            "fallbacks": fallbacks,
            "time_scaled": scaled,
            "start_clipped": clipped,
            "start_kept_median": float(np.median(kept)) if kept else 1.0,
            "stops": stops,
        },
        "toppra_default": {**summary(base_ms, base_r), "failures": base_fail},
    }


def main(n: int = 1000, seed: int = 0) -> None:
    """Print :func:`run` as a table."""
    from rich.console import Console
    from rich.table import Table

    res = run(n, seed)
    table = Table(title=f"lab.timing on {res['n']} random indoor plans (8 waypoints, wheeled limits)")
    for col in ("", "median ms", "p90 ms", "worst |v|/v_max", "worst |a|/a_max", "fallbacks / failures"):
        table.add_column(col, justify="right" if col else "left")
    for name, key, count in (("parameterize", "ours", "fallbacks"), ("toppra default", "toppra_default", "failures")):
        r = res[key]
        table.add_row(
            name,
            f"{r['median_ms']:.2f}",
            f"{r['p90_ms']:.2f}",
            f"{r['worst_v_ratio']:.3f}",
            f"{r['worst_a_ratio']:.3f}",
            str(r[count]),
        )
    Console().print(table)
    o = res["ours"]
    Console().print(
        f"parameterize: time-scaled {o['time_scaled']}, start velocity clipped {o['start_clipped']} (median "
        f"{100 * o['start_kept_median']:.0f} % kept), stop (plan within 1 cm of the robot, not compared) {o['stops']}"
    )


if __name__ == "__main__":
    main()
