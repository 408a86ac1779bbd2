"""Embodiments: a body's dynamics backend, limits and cameras. Importing this package imports no simulator.

A body is one folder (``robots/<name>/``: ``config.py`` with its section, the body's modules) plus one
``ROBOTS.add`` line below.
"""

from __future__ import annotations

from typing import Any

from lab.protocols import Embodiment, Scene
from lab.registry import Registry

ROBOTS: Registry[Any] = Registry("robot", default="wheeled")
ROBOTS.add("wheeled", config="robots.wheeled.config:WheeledRobotConfig", factory="robots.wheeled.robot:WheeledRobot")
ROBOTS.add("uav", config="robots.uav.config:UavRobotConfig", factory="robots.uav.robot:UavRobot")
ROBOTS.add(
    "quadruped", config="robots.quadruped.config:QuadrupedRobotConfig", factory="robots.quadruped.body:make_quadruped"
)
ROBOTS.add("car", config="robots.car.config:CarRobotConfig", factory="robots.car.robot:CarRobot")


def make(cfg: Any, scene: Scene) -> Embodiment:
    """Build the body of config section ``cfg`` inside ``scene``'s world."""
    return ROBOTS.get(cfg.type)(cfg, scene)
