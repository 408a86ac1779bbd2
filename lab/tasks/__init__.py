"""Navigation tasks: start, goal, instruction and success rule. Registry keyed by the config's ``type``."""

from __future__ import annotations

from typing import Any

import numpy as np

from lab.registry import Registry

TASKS: Registry[Any] = Registry("task")
TASKS.register_lazy("point_goal", "lab.tasks.point_goal:PointGoalTask")
TASKS.register_lazy("object_goal", "lab.tasks.object_goal:ObjectGoalTask")
TASKS.register_lazy("driving", "lab.tasks.driving:DrivingTask")
TASKS.register_lazy("vln", "lab.tasks.vln:VLNTask")
TASKS.register_lazy("object_search", "lab.tasks.object_search:ObjectSearchTask")
TASKS.register_lazy("tracking", "lab.tasks.tracking:TrackingTask")
TASKS.register_lazy("uav_vln", "lab.tasks.uav_vln:UavVlnTask")


def make(cfg: Any, scene: Any, body: Any, rng: np.random.Generator) -> Any:
    """Build the task of config section ``cfg`` in ``scene`` for ``body`` (a :class:`lab.tasks.base.BodySpec`)."""
    return TASKS.get(cfg.type)(cfg, scene, body, rng)
