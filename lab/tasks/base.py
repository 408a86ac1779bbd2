"""What point-goal and object-goal tasks share: start sampling, the oracle, and per-step bookkeeping."""

from __future__ import annotations

import math

import numpy as np

from lab.planning import GoalOracle
from lab.types import Pose, RobotState


class TaskSetupError(RuntimeError):
    """The scene offers no valid episode for this task (e.g. no such object); recorded as an outcome."""


class GoalTask:
    """A task whose goal is a region around a target; subclasses choose the target and the instruction.

    Attributes:
        instruction: the text given to the policy.
        start: the body's start pose.
        success_radius: [m] geodesic distance to the target that counts as reached.
        require_stop: success needs the policy's stop plan inside the radius (Habitat's STOP action).
    """

    instruction: str
    start: Pose

    def __init__(self, success_radius: float, require_stop: bool) -> None:
        self.success_radius = success_radius
        self.require_stop = require_stop
        self._oracle: GoalOracle | None = None
        self.min_distance_seen = math.inf

    def oracle(self) -> GoalOracle:
        """The shortest-path oracle of this task's goal."""
        assert self._oracle is not None, "task not set up"
        return self._oracle

    def distance_to_goal(self, xy: np.ndarray) -> float:
        """Geodesic distance [m] to the target."""
        return self.oracle().distance(xy)

    def in_goal(self, xy: np.ndarray) -> bool:
        return self.oracle().in_goal(xy)

    def update(self, state: RobotState) -> None:
        """Per control step: remember the closest approach (oracle success)."""
        self.min_distance_seen = min(self.min_distance_seen, self.distance_to_goal(state.pose.xy))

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
