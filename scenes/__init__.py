"""Worlds: PyBullet scenes built from a seed. Importing this package imports no simulator.

A scene is one folder (``scenes/<name>/``: ``config.py`` with its section, the scene's modules) plus one
``SCENES.add`` line below.
"""

from __future__ import annotations

from typing import Any

from lab.protocols import Scene
from lab.registry import Registry

SCENES: Registry[Any] = Registry("scene", default="indoor")
SCENES.add("indoor", config="scenes.indoor.config:IndoorSceneConfig", factory="scenes.indoor.scene:IndoorScene")
SCENES.add("empty", config="scenes.empty.config:EmptySceneConfig", factory="scenes.empty.scene:EmptyScene")
SCENES.add("outdoor", config="scenes.outdoor.config:OutdoorSceneConfig", factory="scenes.outdoor.scene:OutdoorScene")
SCENES.add("driving", config="scenes.driving.config:DrivingSceneConfig", factory="scenes.driving.scene:DrivingScene")
SCENES.add(
    "protocol", config="scenes.protocol.config:ProtocolSceneConfig", factory="scenes.protocol.scene:ProtocolScene"
)


def make(cfg: Any, seed: int, episode: int = 0) -> Scene:
    """Build the scene of config section ``cfg`` (its ``type`` picks the class) from ``seed`` for episode
    ``episode`` (scenes of fixed cases pick theirs by it; generated scenes ignore it)."""
    return SCENES.get(cfg.type)(cfg, seed, episode)
