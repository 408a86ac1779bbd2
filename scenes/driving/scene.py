"""``type: driving``: a highway-env scenario as a lab Scene, with its PyBullet mirror for the cameras.

highway-env owns the road, the traffic and the ego vehicle; this scene steps them at the control rate with
the ego's continuous action (:meth:`DrivingScene.drive`), records every vehicle's box each step (for the
driving metrics), and keeps the PyBullet mirror in sync so :meth:`render` shows the cameras' view.

Scene queries read the road: ``occupancy`` marks what is off the lanes (cells of ``resolution``), obstacles
are the off-road area and the vehicles (``objects``, refreshed every step), ``rooms`` is empty. The ego itself
is no obstacle to its own queries.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from lab.types import OccupancyGrid, SceneObject
from scenes.driving.config import DrivingSceneConfig
from scenes.driving.expert import ExpertPlanner
from scenes.driving.mirror import Mirror
from scenes.driving.road import (
    in_polygons,
    junction_hulls,
    lanes_of,
    on_lanes,
    project_on_polyline,
    rasterize_drivable,
    route_polyline,
)
from scenes.driving.scenarios import SCENARIOS, colour_name, ego_route, make_env, vehicle_rgb
from scenes.world import PyBulletScene

EGO_HEIGHT = 1.5  # [m] box height of every mirrored vehicle
REACH_SPEED = 40.0  # [m/s] the ego cannot cover more than duration x this (highway-env's MAX_SPEED)


class DrivingScene(PyBulletScene):
    """A highway-env scenario (``cfg.scenario``) built from ``seed`` (``cfg.seed`` overrides it).

    Attributes:
        env: the highway-env environment; ``road`` its road, ``ego`` its controlled vehicle.
        route: lane indices the ego is meant to follow; ``route_line`` their centre line ``(K, 2)`` [m].
        duration: [s] driving time an episode asks for; ``ego_speed`` [m/s] the expert's cruise speed.
        time: [s] simulated since the build; ``control_hz`` the rate of :meth:`drive`.
        ego_body_id: the ego's box in the mirror (-1 without a mirror).
        log: per-step boxes of every vehicle, see :meth:`traffic_log`.
    """

    def __init__(self, cfg: DrivingSceneConfig, seed: int, episode: int = 0) -> None:
        seed = cfg.seed if cfg.seed is not None else seed
        super().__init__(seed, use_egl=cfg.renderer == "egl")
        try:
            self._build(cfg, seed)
        except BaseException:
            self.close()
            raise

    def _build(self, cfg: DrivingSceneConfig, seed: int) -> None:
        scenario = SCENARIOS[cfg.scenario]
        self.cfg = cfg
        self.scenario = cfg.scenario
        self.env = make_env(cfg, seed)
        self.road, self.ego = self.env.road, self.env.vehicle
        if not cfg.traffic_collisions:  # as highway-fast-v0: only pairs with the ego are checked
            for v in self.road.vehicles:
                v.check_collisions = v is self.ego
        self.control_hz = float(cfg.control_hz)
        self.simulation_hz = float(cfg.simulation_hz)
        self.duration = float(cfg.duration or scenario.duration)
        self.ego_speed = float(cfg.ego_speed or scenario.ego_speed)
        self.start_speed = float(self.ego.speed)  # [m/s] highway-env's initial ego speed
        self.route = ego_route(self.env, cfg.scenario, cfg.exit)
        self.route_line = route_polyline(self.road.network, self.route)
        self.lanes = lanes_of(self.road.network)
        self.hulls = junction_hulls(self.road.network)
        self.time = 0.0
        self.steps = 0
        self.driver = None  # the body driving the ego (robots.car), which then steps the world itself
        ring = set(scenario.priority_nodes)
        self.priority_roads = {(a, b) for a, to in self.road.network.graph.items() for b in to if {a, b} <= ring}
        self.expert = ExpertPlanner(self, self.ego_speed)
        self.box = self._extent(cfg)
        grid = rasterize_drivable(self.lanes, self.hulls, self.box, cfg.resolution)
        self.occupancy = OccupancyGrid(~grid, (self.box[0], self.box[2]), cfg.resolution)
        self.floor_id = -1
        self.mirror = Mirror(self.client, self.lanes, self.box, EGO_HEIGHT, self.hulls) if cfg.mirror else None
        self.ego_body_id = self.mirror.body_of(self.ego) if self.mirror else -1
        self._log: list[tuple[float, list[tuple], bool]] = []  # (time, per-object rows, ego crashed)
        self._ids: dict[int, int] = {}  # id(vehicle or object) -> track index in the log
        self._record()
        self._sync_mirror()

    def _extent(self, cfg: DrivingSceneConfig) -> tuple[float, float, float, float]:
        """What is mirrored and gridded: the lanes' bounding box cut to what the ego can reach and see."""
        pts = np.vstack([[lane.position(0, 0), lane.position(lane.length, 0)] for lane in self.lanes])
        lo, hi = pts.min(axis=0) - 10.0, pts.max(axis=0) + 10.0
        reach = self.duration * REACH_SPEED + cfg.mirror_margin
        e = self.ego.position
        lo, hi = np.maximum(lo, e - reach), np.minimum(hi, e + reach)
        return (float(lo[0]), float(hi[0]), float(lo[1]), float(hi[1]))

    # -- stepping
    def drive(self, action: np.ndarray) -> None:
        """One control step (``1 / control_hz`` s) of highway-env with the ego's normalised action
        ``(acceleration, steering)`` in ``[-1, 1]`` (``ContinuousAction``); traffic moves with it."""
        env = self.env
        env.time += 1.0 / env.config["policy_frequency"]
        env._simulate(np.asarray(action, dtype=float))
        if hasattr(env, "_spawn_vehicle"):  # the intersection's own step: clear leavers, spawn arrivals
            env._clear_vehicles()
            before = len(self.road.vehicles)
            env._spawn_vehicle(spawn_probability=env.config["spawn_probability"])
            if not self.cfg.traffic_collisions:
                for v in self.road.vehicles[before:]:
                    v.check_collisions = False
        self.steps += 1
        self.time = self.steps / self.control_hz
        self._record()

    def attach_driver(self, driver: Any) -> None:
        """Hand the ego to ``driver`` (:class:`lab.protocols.RoadDriver`: the car body), which then steps the
        world itself through :meth:`drive`; :meth:`step_world` only syncs the mirror."""
        self.driver = driver

    def step_world(self, t: float) -> None:
        """Bring the world to time ``t`` [s] and the mirror up to date. With no driver attached, traffic (and
        the ego, holding its last action) is stepped here; a driver has stepped it already."""
        if self.driver is None:
            while self.time < t - 1e-9:
                self.drive(self.env.action_type.last_action)
        self._sync_mirror()

    def _sync_mirror(self) -> None:
        if self.mirror is None:
            return
        things = [*self.road.vehicles, *self.road.objects]
        colours = [vehicle_rgb(v, self.ego) if hasattr(v, "action") else (0.55, 0.55, 0.55) for v in things]
        self.mirror.sync(things, colours)

    def _record(self) -> None:
        rows = []
        for obj in [*self.road.vehicles, *self.road.objects]:
            key = self._ids.setdefault(id(obj), len(self._ids))
            static = not hasattr(obj, "action")
            rows.append(
                (key, *map(float, obj.position), float(obj.heading), float(obj.speed), obj.LENGTH, obj.WIDTH, static)
            )
        self._log.append((self.time, rows, bool(self.ego.crashed)))

    # -- queries on the road
    def on_road(self, xy: np.ndarray) -> np.ndarray:
        """True for points ``(..., 2)`` [m] on the road: inside some lane's strip or a junction's paved hull
        (``road.junction_hulls``); exact, not the grid."""
        return on_lanes(self.lanes, xy) | in_polygons(self.hulls, xy)

    def route_progress(self, xy: np.ndarray) -> np.ndarray:
        """Arc length [m] along the ego's route of the nearest route point to each of ``xy`` ``(..., 2)``."""
        return project_on_polyline(self.route_line, xy)

    def expert_plan(self, times: np.ndarray) -> np.ndarray:
        """The expert's world poses ``(len(times), 4)`` ``times`` [s] from now (:class:`ExpertPlanner`)."""
        return self.expert.plan(times)

    @property
    def objects(self) -> tuple[SceneObject, ...]:
        """The other vehicles (and obstacles) now, as named objects ``vehicle_<track>``."""
        out = []
        for obj in [*self.road.vehicles, *self.road.objects]:
            if obj is self.ego:
                continue
            rgb = vehicle_rgb(obj, self.ego) if hasattr(obj, "action") else (0.55, 0.55, 0.55)
            key = self._ids.get(id(obj), -1)
            out.append(
                SceneObject(
                    name=f"vehicle_{key}",
                    category="car" if hasattr(obj, "action") else "obstacle",
                    color=colour_name(rgb),
                    room="",
                    position=(float(obj.position[0]), float(obj.position[1]), EGO_HEIGHT / 2),
                    yaw=float(obj.heading),
                    half_extents=(obj.LENGTH / 2, obj.WIDTH / 2, EGO_HEIGHT / 2),
                    body_id=self.mirror.body_of(obj) if self.mirror else -1,
                )
            )
        return tuple(out)

    @objects.setter
    def objects(self, value) -> None:  # PyBulletScene.__init__ assigns (); the vehicles are read live
        pass

    def _vehicle_distance(self, xy: np.ndarray) -> np.ndarray:
        """Distance [m] from points ``(..., 2)`` to the nearest other vehicle's footprint (inf when none)."""
        xy = np.asarray(xy, dtype=float)
        d = np.full(xy.shape[:-1], np.inf)
        for obj in self.objects:
            d = np.minimum(d, obj.footprint_distance(xy))
        return d

    def clearance(self, xy: np.ndarray) -> np.ndarray:
        """Distance [m] to the nearest obstacle: the road's edge (grid resolution) or another vehicle."""
        return np.minimum(super().clearance(xy), self._vehicle_distance(xy))

    def is_free(self, xy: np.ndarray, radius: float) -> bool:
        """True when a disc of ``radius`` [m] at ``xy`` lies on the road, clear of every other vehicle."""
        return bool(super().is_free(xy, radius) and self._vehicle_distance(np.asarray(xy, dtype=float)) > radius)

    def sample_free_point(self, rng: np.random.Generator, radius: float, tries: int = 100) -> np.ndarray:
        """A road point ``(2,)`` [m] where a disc of ``radius`` fits between the road's edges and the traffic."""
        for _ in range(tries):
            xy = super().sample_free_point(rng, radius)
            if self._vehicle_distance(xy) > radius:
                return xy
        raise ValueError(f"no free road point with clearance > {radius} m")

    def in_collision(self, body_id: int) -> bool:
        """For the ego: highway-env's crash flag (a collision with a vehicle or obstacle). Mirror bodies carry
        no collision shapes, so nothing else is ever in contact."""
        return bool(self.ego.crashed) if body_id == self.ego_body_id else False

    # -- metrics support
    def traffic_log(self) -> dict[str, np.ndarray]:
        """Every recorded step: ``t`` ``(T,)`` [s] and, per track ``n`` (a vehicle or obstacle; the ego's is
        ``ego_track``), ``boxes`` ``(T, N, 5)`` ``(x, y, heading, length, width)`` [m, rad] and ``speed``
        ``(T, N)`` [m/s], NaN where the track is absent; ``static`` ``(N,)`` marks obstacles; ``ego_crashed``
        ``(T,)`` is highway-env's crash flag of the ego."""
        n = len(self._ids)
        t = np.array([row[0] for row in self._log])
        boxes = np.full((len(t), n, 5), np.nan)
        speed = np.full((len(t), n), np.nan)
        static = np.zeros(n, dtype=bool)
        for k, (_, rows, _) in enumerate(self._log):
            for key, x, y, h, v, length, width, is_static in rows:
                boxes[k, key] = (x, y, h, length, width)
                speed[k, key] = v
                static[key] = is_static
        crashed = np.array([row[2] for row in self._log], dtype=bool)
        return {
            "t": t,
            "boxes": boxes,
            "speed": speed,
            "static": static,
            "ego_track": self._ids[id(self.ego)],
            "ego_crashed": crashed,
        }

    def describe(self) -> str:
        """One line for instructions: the scenario and the ego's way through it."""
        turns = {"roundabout": "through the roundabout", "intersection": "across the intersection"}
        where = turns.get(self.scenario, f"along the {self.scenario}")
        exit_name = self.cfg.exit or SCENARIOS[self.scenario].default_exit
        way = f" and take the {exit_name} exit" if SCENARIOS[self.scenario].exits else ""
        return f"drive {where}{way} for {self.duration:g} s without collision, keeping to the road"
