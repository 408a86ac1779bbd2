"""``type: driving``: drive a highway-env scenario for its duration, in traffic, on the road.

Start: where highway-env puts the ego (at its initial speed). Success: the scene's ``duration`` driven without
a collision or leaving the road (those end the episode as the car's own failures, ``robots.car``). The goal
point, for plots and the navigation metrics, is where cruising along the route at the expert's speed for the
duration would end.

The oracle offers the expert's plan (``expert_waypoints``, highway-env's IDM + MOBIL, from
``scenes.driving.expert``) to the expert policy, and records it every ``WAYPOINT_DT`` so that the episode's
plans, whoever made them, can be scored against it (open-loop L2) and the executed drive against its
progress (EP). ``episode_metrics`` adds the driving scores of :mod:`lab.metrics.driving` to the record;
comfort leaves out the first ``comfort_warmup`` seconds (highway-env's start state settling).
"""

from __future__ import annotations

import math

import numpy as np

from lab.metrics.driving import (
    comfort,
    drivable_area_compliance,
    ego_progress,
    no_collision,
    open_loop,
    pdms,
    time_to_collision,
)
from lab.protocols import Oracle, Task
from lab.tasks.base import BodySpec, TaskSetupError
from lab.tasks.config import DrivingTaskConfig
from lab.types import NUM_WAYPOINTS, WAYPOINT_DT, Family, Outcome, Pose, RobotState

GOAL_RADIUS = 5.0  # [m] oracle success: the drive came this close to the goal point


class DrivingOracle(Oracle):
    """Privileged knowledge of a driving episode: the route, the goal point on it, and the expert's plans."""

    def __init__(self, scene, goal_s: float, waypoint_dt: float) -> None:
        self.scene = scene
        self.goal_s = goal_s  # [m] arc length of the goal along the route
        self.waypoint_dt = waypoint_dt
        self.plans: dict[float, np.ndarray] = {}  # time [s] -> expert world poses (8, 4), every plan made

    def expert_waypoints(self, t: float) -> np.ndarray:
        """The expert's world poses ``(8, 4)`` at ``t + k * waypoint_dt``, ``k = 1..8``, from the world now
        (``t`` [s] is the episode time now; plans are computed once per instant)."""
        key = round(t, 6)
        if key not in self.plans:
            times = self.waypoint_dt * np.arange(1, NUM_WAYPOINTS + 1)
            self.plans[key] = self.scene.expert_plan(times)
        return self.plans[key]

    def distance(self, xy: np.ndarray) -> float:
        """Route distance [m] from ``xy`` to the goal point (0 past it)."""
        return max(self.goal_s - float(self.scene.route_progress(np.asarray(xy, dtype=float)[:2])), 0.0)

    def at_goal(self, xy: np.ndarray) -> bool:
        """A car never stops for the goal: the episode ends on time."""
        return False

    def path(self, xy: np.ndarray) -> np.ndarray:
        """The route's centre line ``(K, 2)`` [m] from the point nearest ``xy`` to the goal point."""
        line = self.scene.route_line
        s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(line, axis=0), axis=1))])
        s0 = float(self.scene.route_progress(np.asarray(xy, dtype=float)[:2]))
        targets = np.concatenate([[s0], s[(s > s0) & (s < self.goal_s)], [max(self.goal_s, s0)]])
        return np.stack([np.interp(targets, s, line[:, 0]), np.interp(targets, s, line[:, 1])], axis=1)

    def shortest_path(self, xy: np.ndarray) -> np.ndarray:
        return self.path(xy)

    def shortest_path_length(self, xy: np.ndarray) -> float:
        return self.distance(xy)

    def in_goal(self, xy: np.ndarray) -> bool:
        return self.distance(xy) <= GOAL_RADIUS


class DrivingTask(Task):
    """See the module docstring. Needs a driving scene (``scene.type: driving``) and a car."""

    dims = 2
    require_stop = False
    success_radius = GOAL_RADIUS

    def __init__(self, cfg: DrivingTaskConfig, scene, body: BodySpec, rng: np.random.Generator) -> None:
        if not hasattr(scene, "expert_plan"):
            raise TaskSetupError("the driving task needs a driving scene (scene.type: driving)")
        if body.family is not Family.CAR:
            raise TaskSetupError(f"the driving task needs a car (robot.type: car), got a {body.family.value} body")
        self.cfg = cfg
        self.scene = scene
        ego = scene.ego
        self.start = Pose(float(ego.position[0]), float(ego.position[1]), 0.0, float(ego.heading))
        self.duration = scene.duration
        self.instruction = scene.describe()
        s0 = float(scene.route_progress(self.start.xy))
        route_len = float(np.linalg.norm(np.diff(scene.route_line, axis=0), axis=1).sum())
        self.goal_s = min(s0 + scene.ego_speed * self.duration, route_len)
        self.waypoint_dt = WAYPOINT_DT[Family.CAR]
        self._oracle = DrivingOracle(scene, self.goal_s, self.waypoint_dt)
        self.t = 0.0
        self.min_distance_seen = math.inf

    # -- the runner's task interface
    def oracle(self) -> DrivingOracle:
        return self._oracle

    def verdict(self, state: RobotState, event: str) -> tuple[Outcome, str] | None:
        """A car's all-zero plan means "stand still" (queueing in traffic), not "arrived": the episode goes on
        (the runner brakes and holds). Running out of time is the runner's timeout."""
        return None

    def where(self, pose: Pose) -> np.ndarray:
        return pose.xy

    def distance_to_goal(self, point: np.ndarray) -> float:
        return self._oracle.distance(point)

    def in_goal(self, point: np.ndarray) -> bool:
        """Success is time, not place: True once the duration has been driven."""
        return self.t >= self.duration - 1e-9

    def goal_points(self) -> np.ndarray:
        line = self.scene.route_line
        s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(line, axis=0), axis=1))])
        return np.array([[np.interp(self.goal_s, s, line[:, 0]), np.interp(self.goal_s, s, line[:, 1])]])

    def update(self, state: RobotState) -> None:
        """Per control step: the clock, the closest approach to the goal, and the expert's plan every 0.5 s."""
        self.t = state.t
        self.min_distance_seen = min(self.min_distance_seen, self.distance_to_goal(state.pose.xy))
        k = state.t / self.waypoint_dt
        if abs(k - round(k)) < 1e-6:
            self._oracle.expert_waypoints(state.t)

    # -- driving scores
    def episode_metrics(
        self, t: np.ndarray, executed: np.ndarray, plans: list[np.ndarray], plan_t: list[float] | None = None
    ) -> dict[str, float]:
        """Open-loop (plans against the expert and the traffic's future; needs the plans' observation times
        ``plan_t`` [s]) and closed-loop (PDM-style) scores of the episode."""
        log = self.scene.traffic_log()
        ego_k = log["ego_track"]
        others = np.array([n for n in range(log["boxes"].shape[1]) if n != ego_k], dtype=int)
        ego, ego_v = log["boxes"][:, ego_k], log["speed"][:, ego_k]
        agents, agent_v, static = log["boxes"][:, others], log["speed"][:, others], log["static"][others]
        contact = np.zeros(agents.shape[:2], dtype=bool)
        first = np.nonzero(log["ego_crashed"])[0]
        if len(first) and agents.shape[1]:  # highway-env's crash, between samples: the nearest agent then
            k = int(first[0])
            d = np.hypot(agents[k, :, 0] - ego[k, 0], agents[k, :, 1] - ego[k, 1])
            contact[k, int(np.nanargmin(np.where(np.isfinite(d), d, np.inf)))] = True
        nc, _ = no_collision(ego, ego_v, agents, static, contact)
        dac = drivable_area_compliance(ego, self.scene.on_road)
        ttc = time_to_collision(ego, ego_v, agents, agent_v)
        # highway-env puts the ego in traffic at a fixed speed whatever is ahead (25 m/s on the highway, often
        # behind slower cars): the first reaction to that start belongs to the scenario, not to the driving
        settled = log["t"] >= min(self.cfg.comfort_warmup, float(log["t"][-1]) / 2)
        c, ratios = comfort(log["t"][settled], ego[settled, 2], ego_v[settled])
        ep = ego_progress(*self._progress_windows(log["t"], ego), nc=nc, dac=dac)  # NAVSIM v1.1: EP x NC x DAC
        ol: dict[str, float] = {}
        if plan_t is not None and len(plan_t) == len(plans):
            experts = [self._oracle.plans.get(round(tp, 6)) for tp in plan_t]
            size = (float(ego[0, 3]), float(ego[0, 4]))
            ol = open_loop(plans, experts, list(plan_t), self.waypoint_dt, size, log["t"], agents)
        metrics = {
            "pdms": pdms(nc, dac, ttc, ep, c),
            "nc": nc,
            "dac": dac,
            "ttc": ttc,
            "ep": ep,
            "comfort": c,
            "driven_time": float(t[-1]),
            "mean_speed": float(np.mean(ego_v)),
            **{f"comfort_{k}": v for k, v in ratios.items()},
        }
        return {**metrics, **{k: v for k, v in ol.items() if math.isfinite(v)}}

    def _progress_windows(self, t: np.ndarray, ego: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Ego and expert progress [m] along the route over each window of ``progress_window`` s that starts at
        a recorded expert plan and ends within the episode."""
        h = self.cfg.progress_window
        ego_m, ref_m = [], []
        grid = self.waypoint_dt * np.arange(1, NUM_WAYPOINTS + 1)
        for t0, plan in sorted(self._oracle.plans.items()):
            if t0 + h > t[-1] + 1e-6:
                continue
            start = np.array([np.interp(t0, t, ego[:, 0]), np.interp(t0, t, ego[:, 1])])
            end = np.array([np.interp(t0 + h, t, ego[:, 0]), np.interp(t0 + h, t, ego[:, 1])])
            planned = np.array([np.interp(h, grid, plan[:, 0]), np.interp(h, grid, plan[:, 1])])
            s = self.scene.route_progress(np.stack([start, end, planned]))
            ego_m.append(s[1] - s[0])
            ref_m.append(s[2] - s[0])
        return np.asarray(ego_m), np.asarray(ref_m)
