"""What point-goal and object-goal tasks share: start sampling, the oracle, and per-step bookkeeping."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from lab.planning import GoalOracle
from lab.protocols import Task
from lab.types import VALID_DIMS, Family, Pose, Rig, RobotState


@dataclass(frozen=True)
class BodySpec:
    """What a task needs to know of the body: its clearance radius [m], its family (a UAV's goals and
    distances are 3-D) and its camera rig (what it can see, for tasks that judge visibility: object search,
    target tracking; None: a single default front camera)."""

    radius: float
    family: Family = Family.INDOOR
    rig: Rig | None = None

    @classmethod
    def of(cls, robot) -> BodySpec:
        return cls(float(robot.radius), robot.family, getattr(robot, "rig", None))

    @property
    def dims(self) -> int:
        """2 for ground bodies (x, y), 3 for bodies that fly (x, y, z)."""
        return 3 if VALID_DIMS[self.family][2] else 2


class TaskSetupError(RuntimeError):
    """The scene offers no valid episode for this task (e.g. no such object); recorded as an outcome."""


class GoalTask(Task):
    """A task whose goal is a region around a target; subclasses choose the target and the instruction.

    Attributes:
        instruction: the text given to the policy.
        start: the body's start pose.
        success_radius: [m] geodesic distance to the target that counts as reached.
        require_stop: success needs the policy's stop plan inside the radius (Habitat's STOP action).
    """

    instruction: str
    start: Pose

    def __init__(self, success_radius: float, require_stop: bool, dims: int = 2) -> None:
        self.success_radius = success_radius
        self.dims = dims
        self.require_stop = require_stop
        self._oracle: GoalOracle | None = None
        self.min_distance_seen = math.inf

    def oracle(self) -> GoalOracle:
        """The shortest-path oracle of this task's goal."""
        assert self._oracle is not None, "task not set up"
        return self._oracle

    def where(self, pose: Pose) -> np.ndarray:
        """The part of a pose the task measures: ``(x, y)``, or ``(x, y, z)`` for a flying body."""
        return pose.as_array()[: self.dims]

    def distance_to_goal(self, point: np.ndarray) -> float:
        """Geodesic distance [m] from ``point`` (see :meth:`where`) to the target."""
        return self.oracle().distance(point)

    def in_goal(self, point: np.ndarray) -> bool:
        return self.oracle().in_goal(point)

    def update(self, state: RobotState) -> None:
        """Per control step: remember the closest approach (oracle success)."""
        self.min_distance_seen = min(self.min_distance_seen, self.distance_to_goal(self.where(state.pose)))

    def _sample_start(
        self, scene, robot_radius: float, rng: np.random.Generator, min_d: float, max_d: float, tries: int = 300
    ) -> Pose:
        """A free start pose whose geodesic distance to the target lies in ``[min_d, max_d]`` [m]."""
        oracle = self.oracle()
        for _ in range(tries):
            xy = scene.sample_free_point(rng, robot_radius + 0.1)
            d = oracle.distance(xy)
            if math.isfinite(d) and min_d <= d <= max_d and not oracle.in_goal(xy):
                return Pose(float(xy[0]), float(xy[1]), 0.0, float(rng.uniform(-math.pi, math.pi)))
        raise TaskSetupError(f"no start pose {min_d:.1f}-{max_d:.1f} m from the goal in scene {scene.seed}")
