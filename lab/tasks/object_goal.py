"""ObjectNav: "go to the red chair". Success within ``success_radius`` of the object's footprint.

The expert knows where the object is (``expert_view: map``), or only what the body's cameras have shown it
(``expert_view: cameras``: :class:`lab.tasks.exploration.SearchOracle` turns left on the spot for a full
circle, explores frontiers if that showed nothing, until the object is in view, then goes to it). A policy
that sees only its frames cannot imitate the map expert where the object is out of sight: it turns left or
right towards it, and the mean of the two is no turn at all.
"""

from __future__ import annotations

import numpy as np

from lab.tasks.base import BodySpec, GoalTask, TaskSetupError
from lab.tasks.config import ObjectGoalTaskConfig
from lab.tasks.exploration import SearchOracle
from lab.tasks.targets import object_goal_oracle
from lab.types import RobotState, SceneObject


class ObjectGoalTask(GoalTask):
    """Go to any object matching the target label; the goal region surrounds all of them."""

    def __init__(self, cfg: ObjectGoalTaskConfig, scene, body: BodySpec, rng: np.random.Generator) -> None:
        super().__init__(cfg.success_radius, cfg.require_stop)
        robot_radius = body.radius
        if cfg.target is not None:
            candidates = list(scene.find_objects(cfg.target))
            if not candidates:
                raise TaskSetupError(f"no '{cfg.target}' in scene {scene.seed}")
            label = cfg.target
        else:
            order = rng.permutation(len(scene.objects))
            candidates = [scene.objects[int(order[0])]] if len(order) else []
            if not candidates:
                raise TaskSetupError(f"scene {scene.seed} has no objects")
            label = candidates[0].label
            candidates = list(scene.find_objects(label))
        self.targets: list[SceneObject] = candidates
        self.label = label
        # Sources: free cells close to a footprint, at their distance to it along the floor (not through the wall
        # a piece stands against: the next room is not "next to" it).
        self._oracle = object_goal_oracle(scene, candidates, robot_radius, cfg.success_radius)
        if not self._oracle.reachable:
            raise TaskSetupError(f"'{label}' is not reachable in scene {scene.seed}")
        self.start = self._sample_start(scene, robot_radius, rng, cfg.min_distance, 1e9)
        self.instruction = f"go to the {label}"
        self.search: SearchOracle | None = None
        if cfg.expert_view == "cameras":
            if body.dims != 2:
                raise TaskSetupError("expert_view: cameras is for ground bodies")
            self.search = SearchOracle(
                scene,
                robot_radius,
                body.rig,
                self._oracle,
                candidates,
                cfg.view_range,
                look_around=cfg.search == "look_around",
            )
            self._oracle = self.search  # type: ignore[assignment]
            self.search.follow(self.start, 0.0)

    def update(self, state: RobotState) -> None:
        """Closest approach; with ``expert_view: cameras``, what the expert's cameras see."""
        super().update(state)
        if self.search is not None:
            self.search.follow(state.pose, state.t)

    def goal_points(self) -> np.ndarray:
        return np.array([o.position[:2] for o in self.targets], dtype=float)
