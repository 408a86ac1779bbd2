"""Embodiments: a body's dynamics backend, limits and cameras. Importing this package imports no simulator."""

from __future__ import annotations

from typing import Any

from lab.protocols import Embodiment, Scene
from lab.registry import Registry

ROBOTS: Registry[Any] = Registry("robot")
ROBOTS.register_lazy("wheeled", "robots.wheeled:WheeledRobot")
ROBOTS.register_lazy("uav", "robots.uav:UavRobot")
ROBOTS.register_lazy("quadruped", "robots.quadruped:make_quadruped")
ROBOTS.register_lazy("car", "robots.car:CarRobot")


def make(cfg: Any, scene: Scene) -> Embodiment:
    """Build the body of config section ``cfg`` inside ``scene``'s world."""
    return ROBOTS.get(cfg.type)(cfg, scene)
