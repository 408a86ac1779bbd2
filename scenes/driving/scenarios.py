"""The highway-env scenarios a driving scene wraps, and how each is configured, built and routed.

Each scenario is one of highway-env's environment classes (its road and traffic), configured with continuous
ego actions at our control rate. Rewards, observations and the ``info`` dict are of no use here (and
``RoundaboutEnv._rewards`` fails on continuous actions), so the environment is subclassed with trivial ones;
the road, the traffic and their stepping are highway-env's own.

World frame: highway-env's coordinates read with z up. highway-env draws them with y pointing down, so what it
shows as right-hand traffic is left-hand traffic here (roundabouts run clockwise); turns named ``left`` and
``right`` below are in this frame.
"""

from __future__ import annotations

import importlib
import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

# IntersectionEnv sets these IDMVehicle class attributes on every reset (a 7 m jam distance, +6 / -3 m/s^2);
# they would then leak into every later scene of the process. The originals are restored before other builds.
_IDM_CLASS_KEYS = ("DISTANCE_WANTED", "COMFORT_ACC_MAX", "COMFORT_ACC_MIN")
_IDM_DEFAULTS: dict[str, float] = {}


@dataclass(frozen=True)
class Scenario:
    """One highway-env scenario and the lab's defaults for it.

    ``vehicles_key`` / ``lanes_key`` name the highway-env config entries our ``vehicles`` / ``lanes`` set;
    ``exits`` are the destination nodes a roundabout or intersection ego may be routed to.
    """

    env_class: str  # "module:Class"
    duration: float  # [s] driving time an episode asks for
    ego_speed: float  # [m/s] expert cruise speed (IDM target)
    vehicles_key: str | None = None
    vehicles: int | None = None  # default count (None: highway-env's)
    lanes_key: str | None = None
    exits: tuple[str, ...] = ()
    default_exit: str = "straight"
    priority_nodes: tuple[str, ...] = ()  # roads between these nodes have the right of way (a ring)
    extra: dict[str, Any] = field(default_factory=dict)


SCENARIOS: dict[str, Scenario] = {
    # highway-v0 with 30 instead of 50 vehicles: half the cost per step, still dense traffic on 4 lanes.
    "highway": Scenario(
        "highway_env.envs.highway_env:HighwayEnv", 30.0, 25.0, "vehicles_count", 30, "lanes_count", extra={}
    ),
    "merge": Scenario("highway_env.envs.merge_env:MergeGenericEnv", 12.0, 28.0, "vehicles_count", None, "lanes_count"),
    "roundabout": Scenario(
        "highway_env.envs.roundabout_env:RoundaboutGenericEnv",
        15.0,
        8.0,
        "vehicles_count",
        None,
        "roundabout_lanes",
        exits=("exr", "nxr", "wxr"),
        priority_nodes=("se", "ex", "ee", "nx", "ne", "wx", "we", "sx"),
    ),
    "intersection": Scenario(
        "highway_env.envs.intersection_env:IntersectionEnv",
        13.0,
        9.0,
        "initial_vehicle_count",
        None,
        None,
        exits=("o1", "o2", "o3"),
        default_exit="right",  # highway-env's default destination o1 (its left turn, drawn with y down)
    ),
}


def _quiet(cls: type) -> type:
    """``cls`` with no-op rewards and info: the lab never reads them, and some fail on continuous actions."""

    def info(self, obs, action=None) -> dict:
        return {}

    def reward(self, action) -> float:
        return 0.0

    return type(f"Lab{cls.__name__}", (cls,), {"_info": info, "_reward": reward, "_rewards": lambda s, a: {}})


def _env_class(path: str) -> type:
    module, _, name = path.partition(":")
    return _quiet(getattr(importlib.import_module(module), name))


def _restore_idm_defaults() -> None:
    from highway_env.vehicle.behavior import IDMVehicle

    if not _IDM_DEFAULTS:
        _IDM_DEFAULTS.update({k: getattr(IDMVehicle, k) for k in _IDM_CLASS_KEYS})
    for k, v in _IDM_DEFAULTS.items():
        setattr(IDMVehicle, k, v)


def make_env(cfg, seed: int) -> Any:
    """The highway-env environment of scene config ``cfg``, reset with ``seed`` (deterministic per seed).

    Continuous actions (``ContinuousAction``: acceleration and steering), ``policy_frequency = control_hz``
    and ``simulation_frequency = simulation_hz``; ``vehicles``, ``lanes`` and ``density`` map onto the
    scenario's own config entries.
    """
    scenario = SCENARIOS[cfg.scenario]
    _restore_idm_defaults()
    config: dict[str, Any] = {
        "action": {"type": "ContinuousAction"},
        "observation": {"type": "Kinematics"},
        "simulation_frequency": cfg.simulation_hz,
        "policy_frequency": cfg.control_hz,
        "duration": 1e9,  # the lab ends episodes, not highway-env
        **scenario.extra,
    }
    vehicles = cfg.vehicles if cfg.vehicles is not None else scenario.vehicles
    if vehicles is not None and scenario.vehicles_key:
        config[scenario.vehicles_key] = vehicles
    if cfg.lanes is not None and scenario.lanes_key:
        config[scenario.lanes_key] = cfg.lanes
    if cfg.scenario == "highway":
        config["vehicles_density"] = cfg.density
    elif cfg.scenario == "intersection":
        config["spawn_probability"] = min(1.0, 0.6 * cfg.density)
    env = _env_class(scenario.env_class)(config=config)
    env.reset(seed=seed)
    return env


def ego_route(env, scenario_name: str, exit_name: str | None) -> list[tuple[str, str, int | None]]:
    """The lanes the ego is meant to drive: its road onwards to the end of the network, or to the exit.

    A lane index of None lets the driver pick any lane of that road. Exits are classified by the turn they
    make in this frame (the heading change from the ego's start to the route's end).
    """
    network, ego = env.road.network, env.vehicle
    start = ego.lane_index
    scenario = SCENARIOS[scenario_name]
    if scenario.exits:
        wanted = exit_name or scenario.default_exit
        routes = {_classify(network, start, ego.heading, d): _route(network, start, d) for d in scenario.exits}
        if wanted not in routes:
            raise ValueError(f"no {wanted} exit in the {scenario_name} scenario (have {sorted(routes)})")
        return routes[wanted]
    route = [start]
    seen = {start[:2]}
    while True:  # follow the network straight on (the first next road) to its end
        nxt = network.graph.get(route[-1][1], {})
        if not nxt:
            return route
        to = next(iter(nxt))
        if (route[-1][1], to) in seen:
            return route
        seen.add((route[-1][1], to))
        route.append((route[-1][1], to, None))


def _route(network, start: tuple, destination: str) -> list[tuple[str, str, int | None]]:
    path = network.shortest_path(start[1], destination)
    return [start] + [(path[i], path[i + 1], None) for i in range(len(path) - 1)]


def _classify(network, start: tuple, heading: float, destination: str) -> str:
    """``"left"``, ``"straight"``, ``"right"`` or ``"back"`` for the turn of the route to ``destination``."""
    last = _route(network, start, destination)[-1]
    lane = network.get_lane((last[0], last[1], 0))
    turn = (lane.heading_at(lane.length) - heading + math.pi) % (2 * math.pi) - math.pi
    if abs(turn) < math.pi / 4:
        return "straight"
    if abs(turn) > 3 * math.pi / 4:
        return "back"
    return "left" if turn > 0 else "right"


def vehicle_rgb(vehicle, ego) -> tuple[float, float, float]:
    """highway-env's display colour of a vehicle (``VehicleGraphics.get_color``), RGB in [0, 1]; the ego is
    highway-env's ego green whatever its class."""
    from highway_env.vehicle.graphics import VehicleGraphics

    if vehicle is ego:
        rgb = VehicleGraphics.RED if vehicle.crashed else VehicleGraphics.EGO_COLOR
    else:
        rgb = VehicleGraphics.get_color(vehicle)
    return tuple(float(c) / 255.0 for c in rgb[:3])


def colour_name(rgb: tuple[float, float, float]) -> str:
    """A word for a vehicle colour, for instructions and object queries."""
    names = {
        "green": (0.2, 0.78, 0.0),
        "blue": (0.39, 0.78, 1.0),
        "yellow": (0.78, 0.78, 0.0),
        "red": (1.0, 0.39, 0.39),
    }
    return min(names, key=lambda n: float(np.sum((np.asarray(names[n]) - rgb) ** 2)))
