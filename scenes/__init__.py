"""Worlds: PyBullet scenes built from a seed. Importing this package imports no simulator."""

from __future__ import annotations

from typing import Any

from lab.protocols import Scene
from lab.registry import Registry

SCENES: Registry[Any] = Registry("scene")
SCENES.register_lazy("empty", "scenes.empty:EmptyScene")
SCENES.register_lazy("indoor", "scenes.indoor:IndoorScene")
SCENES.register_lazy("outdoor", "scenes.outdoor:OutdoorScene")
SCENES.register_lazy("driving", "scenes.driving:DrivingScene")


def make(cfg: Any, seed: int) -> Scene:
    """Build the scene of config section ``cfg`` (its ``type`` picks the class) from ``seed``."""
    return SCENES.get(cfg.type)(cfg, seed)
