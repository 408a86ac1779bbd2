"""Navigation tasks: start, goal, instruction and success rule. Registry keyed by the config's ``type``.

A task is a module with its class, its section in ``lab/tasks/config.py`` and one ``TASKS.add`` line below.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from lab.registry import Registry

TASKS: Registry[Any] = Registry("task", default="object_goal")
TASKS.add("point_goal", config="lab.tasks.config:PointGoalTaskConfig", factory="lab.tasks.point_goal:PointGoalTask")
TASKS.add("object_goal", config="lab.tasks.config:ObjectGoalTaskConfig", factory="lab.tasks.object_goal:ObjectGoalTask")
TASKS.add("driving", config="lab.tasks.config:DrivingTaskConfig", factory="lab.tasks.driving:DrivingTask")
TASKS.add("vln", config="lab.tasks.config:VLNTaskConfig", factory="lab.tasks.vln:VLNTask")
TASKS.add(
    "object_search",
    config="lab.tasks.config:ObjectSearchTaskConfig",
    factory="lab.tasks.object_search:ObjectSearchTask",
)
TASKS.add("tracking", config="lab.tasks.config:TrackingTaskConfig", factory="lab.tasks.tracking:TrackingTask")
TASKS.add("uav_vln", config="lab.tasks.config:UavVlnTaskConfig", factory="lab.tasks.uav_vln:UavVlnTask")
TASKS.add("protocol", config="lab.tasks.config:ProtocolTaskConfig", factory="lab.tasks.protocol:protocol_task")


def make(cfg: Any, scene: Any, body: Any, rng: np.random.Generator) -> Any:
    """Build the task of config section ``cfg`` in ``scene`` for ``body`` (a :class:`lab.tasks.base.BodySpec`)."""
    return TASKS.get(cfg.type)(cfg, scene, body, rng)
