"""``navlab bench track --robot car``: nuPlan's LQR against pure pursuit on highway-env's kinematic bicycle.

References, each a timed reference of the car's centre, tracked at 10 Hz by both controllers:

- lane keep: 10 s at 25 m/s along a lane of highway-env's empty highway (the car starts at speed, as there);
- lane change: 25 m/s, one lane (4 m) over 4 s with a quintic lateral profile, 1 s of lane before and 3 s after;
- roundabout: the ego's route through highway-env's roundabout (in, across, out), its junction kinks rounded by
  a Gaussian of 3 m, at highway-env's 8 m/s entry speed;
- ``n`` random car plans: normalised points uniform in ``[-1, 1]``, forward, sorted by x, times
  ``ALPHA_TASK[CAR]``, timed through their 0.5 s instants by :func:`lab.timing.parameterize` from rest on an
  empty floor (medians over plans; the worst for the maximum).

Errors are against the reference path (:func:`lab.metrics.driving.path_errors`: lateral distance, and heading
against the path's direction less the bicycle's slip, at the nearest reference point), so the along-track lag
of speed-tracking controllers, which replanning removes in the closed loop, does not count. The real-time factor
is simulated over wall time of the tracking loop.

Cost of the loop with traffic: the lane change on the highway with highway-env's 30 vehicles, LQR at 10 Hz,
without the PyBullet mirror, and with it (kept in sync every step, the 6-camera rig rendered at 2 Hz).
"""

from __future__ import annotations

import math
import time

import numpy as np

from lab.bench.plans import random_plans as plans_for
from lab.metrics.driving import path_errors
from lab.timing.reference import TimedReference
from lab.types import WAYPOINT_DT, Family, Pose, RobotState, Waypoints

CONTROLLERS = ("lqr", "pure_pursuit")
DT = 0.01  # [s] reference sample step
LANE = 4.0  # [m] highway-env's lane width
HIGHWAY_SPEED = 25.0  # [m/s]
ROUND_SIGMA = 3.0  # [m] Gaussian smoothing that rounds the roundabout's junction kinks
RENDER_HZ = 2.0  # [Hz] camera rate of the mirrored loop (the policy rate of the driving experiments)


def _reference(q: np.ndarray, name: str, **meta) -> TimedReference:
    """A timed reference of sampled poses ``q`` ``(K, 4)`` every ``DT``, derivatives by finite differences."""
    q = q.copy()
    q[:, 3] = np.unwrap(q[:, 3])
    qd = np.gradient(q, DT, axis=0)
    qdd = np.gradient(qd, DT, axis=0)
    return TimedReference(0.0, DT, q, qd, qdd, status="analytic", meta={"name": name, **meta})


def lane_keep(start: Pose, speed: float = HIGHWAY_SPEED, duration: float = 10.0) -> TimedReference:
    """Straight along the heading of ``start`` at constant ``speed`` [m/s] for ``duration`` [s]."""
    t = np.arange(0.0, duration + DT / 2, DT)
    c, s = math.cos(start.yaw), math.sin(start.yaw)
    q = np.column_stack(
        [start.x + c * speed * t, start.y + s * speed * t, np.zeros_like(t), np.full_like(t, start.yaw)]
    )
    return _reference(q, "lane keep", speed=speed)


def lane_change(
    start: Pose,
    offset: float = LANE,
    speed: float = HIGHWAY_SPEED,
    before: float = 1.0,
    change: float = 4.0,
    after: float = 3.0,
) -> TimedReference:
    """``offset`` [m] to the left (negative: right) over ``change`` [s], quintic, at ``speed`` [m/s]."""
    t = np.arange(0.0, before + change + after + DT / 2, DT)
    tau = np.clip((t - before) / change, 0.0, 1.0)
    lat = offset * (10 * tau**3 - 15 * tau**4 + 6 * tau**5)
    lat_rate = offset * (30 * tau**2 - 60 * tau**3 + 30 * tau**4) / change
    c, s = math.cos(start.yaw), math.sin(start.yaw)
    along = speed * t
    yaw = start.yaw + np.arctan2(lat_rate, speed)
    q = np.column_stack([start.x + c * along - s * lat, start.y + s * along + c * lat, np.zeros_like(t), yaw])
    return _reference(q, "lane change", speed=speed, offset=offset)


def along_route(route_line: np.ndarray, speed: float, length: float | None = None) -> TimedReference:
    """The route's centre line, kinks rounded (Gaussian smoothing, ``ROUND_SIGMA``) and splined (its heading and
    curvature are smooth), at constant ``speed`` [m/s]."""
    from scipy.interpolate import CubicSpline
    from scipy.ndimage import gaussian_filter1d

    seg = np.linalg.norm(np.diff(route_line, axis=0), axis=1)
    s = np.concatenate([[0.0], np.cumsum(seg)])
    grid = np.arange(0.0, s[-1], 0.5)
    pts = np.column_stack([np.interp(grid, s, route_line[:, 0]), np.interp(grid, s, route_line[:, 1])])
    smooth = gaussian_filter1d(pts, sigma=ROUND_SIGMA / 0.5, axis=0, mode="nearest")
    smooth[0] = pts[0]
    ss = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(smooth, axis=0), axis=1))])
    keep = np.concatenate([[True], np.diff(ss) > 1e-6])
    spline = CubicSpline(ss[keep], smooth[keep])
    total = min(ss[-1] - 1.0, length if length is not None else ss[-1])
    t = np.arange(0.0, total / speed, DT)
    xy, d1 = spline(speed * t), spline(speed * t, 1)
    yaw = np.arctan2(d1[:, 1], d1[:, 0])
    return _reference(np.column_stack([xy, np.zeros_like(t), yaw]), "roundabout", speed=speed)


def random_plans(n: int, seed: int = 0) -> list[Waypoints]:
    """``n`` random car plans from the origin, like the random policy's (forward, sorted by x)."""
    return plans_for(n, Family.CAR, Pose(), seed)


def _controller(key: str):
    import controllers

    return controllers.make(controllers.default_config(key))


def _car(scene):
    import robots
    from robots.car.config import CarRobotConfig

    return robots.make(CarRobotConfig(), scene)


def _driving_scene(scenario: str, **overrides):
    import scenes
    from scenes.driving.config import DrivingSceneConfig

    return scenes.make(DrivingSceneConfig(scenario=scenario, **overrides), 0)


def track_errors(report, reference: TimedReference, slip_length: float = 2.5) -> dict[str, float]:
    """Lateral and heading errors of a ``lab.testing.TrackReport`` against the reference path (heading: the
    path's direction less a bicycle centre's slip, ``slip_length`` [m] the rear axle's distance)."""
    lat, head = path_errors(report.executed, reference.q, slip_length)
    return {
        "lat_rmse_cm": 100.0 * float(np.sqrt(np.mean(lat**2))),
        "lat_max_cm": 100.0 * float(np.max(np.abs(lat))),
        "heading_rmse_deg": math.degrees(float(np.sqrt(np.mean(head**2)))),
        "rtf": report.real_time_factor,
    }


def scene_references() -> dict[str, tuple[str, TimedReference]]:
    """The named references with the scenario each is driven in (``highway``, ``roundabout``)."""
    highway = _driving_scene("highway", vehicles=0, mirror=False)
    try:
        ego = highway.ego
        start = Pose(float(ego.position[0]), float(ego.position[1]), 0.0, float(ego.heading))
        lanes = len(highway.road.network.graph[ego.lane_index[0]][ego.lane_index[1]])
        offset = LANE if ego.lane_index[2] + 1 < lanes else -LANE  # into a lane that exists
    finally:
        highway.close()
    roundabout = _driving_scene("roundabout", vehicles=0, mirror=False)
    try:
        ring = along_route(roundabout.route_line, roundabout.start_speed)
    finally:
        roundabout.close()
    return {
        "lane keep 25 m/s": ("highway", lane_keep(start)),
        "lane change 25 m/s": ("highway", lane_change(start, offset)),
        "roundabout 8 m/s": ("roundabout", ring),
    }


def _row(ctrl: str, name: str, errors: list[dict[str, float]], **extra) -> dict:
    med = {k: float(np.median([e[k] for e in errors])) for k in errors[0]}
    med["lat_max_cm"] = float(np.max([e["lat_max_cm"] for e in errors]))
    return {"robot": "car", "controller": ctrl, "reference": name, "runs": len(errors), **med, **extra}


def loop_cost(mirror: bool, duration: float = 8.0) -> dict:
    """Real-time factor of the lane change in highway-env's traffic (30 vehicles), LQR at 10 Hz, with or without
    the PyBullet mirror (synced every step, 6 cameras rendered at ``RENDER_HZ``)."""
    scene = _driving_scene("highway", mirror=mirror)
    try:
        car, ctrl = _car(scene), _controller("lqr")
        ego = scene.ego
        ref = lane_change(Pose(float(ego.position[0]), float(ego.position[1]), 0.0, float(ego.heading)))
        ctrl.bind(car)
        ctrl.set_reference(ref)
        steps, every = round(duration * ctrl.rate_hz), round(ctrl.rate_hz / RENDER_HZ)
        render_s, frames = 0.0, 0
        wall = time.perf_counter()
        state = car.state()
        for k in range(steps):
            if mirror and k % every == 0:
                t0 = time.perf_counter()
                scene.render(car.rig, state.pose)
                render_s += time.perf_counter() - t0
                frames += 1
            car.apply(ctrl.command(state, ref.sample(state.t)))
            car.advance(1.0 / ctrl.rate_hz)
            scene.step_world(state.t + 1.0 / ctrl.rate_hz)
            state = car.state()
        wall = time.perf_counter() - wall
        return {
            "robot": "car",
            "controller": "lqr",
            "reference": f"highway, 30 vehicles, mirror {'on' if mirror else 'off'}",
            "runs": 1,
            "rtf": state.t / wall,
            "step_ms": 1e3 * wall / steps,
            "render_ms": 1e3 * render_s / frames if frames else math.nan,  # the 6-camera rig, per frame set
            "mirror_bodies": len(scene.road.vehicles) if mirror else 0,
        }
    finally:
        scene.close()


def run(n_random: int = 20, seed: int = 0) -> list[dict]:
    """Every row of the benchmark: the named references and ``n_random`` random plans for each controller, then
    the loop cost with and without the camera mirror."""
    from lab.testing import make_robot, track
    from lab.timing import parameterize

    rows = []
    refs = scene_references()
    for ctrl_key in CONTROLLERS:
        for name, (scenario, ref) in refs.items():
            scene = _driving_scene(scenario, vehicles=0, mirror=False)
            try:
                report = track(_car(scene), _controller(ctrl_key), ref, name=name)
            finally:
                scene.close()
            rows.append(_row(ctrl_key, name, [track_errors(report, ref)]))
        if n_random:
            robot = make_robot("car", scene_size=500.0)
            try:
                errors = []
                for plan in random_plans(n_random, seed):
                    ref = parameterize(plan, RobotState(0.0, Pose()), robot.limits, waypoint_dt=WAYPOINT_DT[Family.CAR])
                    errors.append(track_errors(track(robot, _controller(ctrl_key), ref), ref))
                rows.append(_row(ctrl_key, f"{n_random} random plans", errors))
            finally:
                robot.scene.close()
    rows += [loop_cost(False), loop_cost(True)]
    return rows


def print_table(rows: list[dict]) -> None:
    """The rows as a table, with LQR's lateral RMSE against pure pursuit's on each reference."""
    from rich.console import Console
    from rich.table import Table

    table = Table(title="closed-loop tracking, car (highway-env kinematic bicycle, 10 Hz)")
    for col in ("ctrl", "reference", "runs", "lat RMSE cm", "lat max cm", "heading deg", "RTF", "render ms"):
        table.add_column(col, justify="right")

    def fmt(r: dict, key: str, spec: str) -> str:
        v = r.get(key, math.nan)
        return "-" if v is None or (isinstance(v, float) and math.isnan(v)) else format(v, spec)

    for r in rows:
        table.add_row(
            r["controller"],
            r["reference"],
            str(r["runs"]),
            fmt(r, "lat_rmse_cm", ".2f"),
            fmt(r, "lat_max_cm", ".2f"),
            fmt(r, "heading_rmse_deg", ".3f"),
            f"{r['rtf']:.1f}x",
            fmt(r, "render_ms", ".1f"),
        )
    lqr = {r["reference"]: r for r in rows if r["controller"] == "lqr" and "lat_rmse_cm" in r}
    pp = {r["reference"]: r for r in rows if r["controller"] == "pure_pursuit" and "lat_rmse_cm" in r}
    ratios = [
        f"{k}: {lqr[k]['lat_rmse_cm'] / pp[k]['lat_rmse_cm']:.2f}" for k in lqr if k in pp and pp[k]["lat_rmse_cm"]
    ]
    table.caption = "LQR / pure pursuit lateral RMSE: " + "; ".join(ratios)
    console = Console()
    if not console.is_terminal:  # a log or a pipe: rich's 80 columns would wrap every row
        console = Console(width=130)
    console.print(table)


def main(n_random: int = 20, seed: int = 0) -> None:
    print_table(run(n_random, seed))
