"""PointNav: reach a point given in the instruction (in the start frame, as Habitat's PointGoal sensor)."""

from __future__ import annotations

import math

import numpy as np

from lab.planning import GoalOracle
from lab.tasks.base import BodySpec, GoalTask, TaskSetupError
from lab.tasks.config import PointGoalTaskConfig


class PointGoalTask(GoalTask):
    """Go to a free point; success within ``success_radius`` [m] of it, geodesically."""

    def __init__(self, cfg: PointGoalTaskConfig, scene, body: BodySpec, rng: np.random.Generator) -> None:
        super().__init__(cfg.success_radius, cfg.require_stop, body.dims)
        if body.dims == 3:
            from lab.tasks.aerial import sample_aerial_episode

            self._oracle, self.start, self.goal = sample_aerial_episode(cfg, scene, body, rng)
            fwd, left = _in_start_frame(self.start, self.goal)
            up = self.goal[2] - self.start.z
            self.instruction = f"fly to the point {fwd:.1f} m ahead, {left:.1f} m to the left and {up:.1f} m up"
            return
        robot_radius = body.radius
        grid = scene.occupancy
        for _ in range(50):
            goal = scene.sample_free_point(rng, robot_radius + 0.1)
            cells = _disc_cells(grid, goal, 2.0 * grid.resolution)
            cost = np.linalg.norm(grid.to_world(cells) - goal, axis=1)
            self._oracle = GoalOracle(grid, scene.clearance_map, robot_radius, cells, cost, cfg.success_radius)
            try:
                self.start = self._sample_start(scene, robot_radius, rng, cfg.min_distance, cfg.max_distance, 40)
                break
            except TaskSetupError:
                continue
        else:
            raise TaskSetupError(f"no point goal pair {cfg.min_distance}-{cfg.max_distance} m in scene {scene.seed}")
        self.goal = goal
        fwd, left = _in_start_frame(self.start, goal)
        self.instruction = f"go to the point {fwd:.1f} m ahead and {left:.1f} m to the left"

    def goal_points(self) -> np.ndarray:
        return np.asarray(self.goal, dtype=float)[None, :2]


def _in_start_frame(start, goal: np.ndarray) -> tuple[float, float]:
    """Forward and left offsets [m] of ``goal`` seen from the start pose."""
    dx, dy = goal[0] - start.x, goal[1] - start.y
    c, s = math.cos(start.yaw), math.sin(start.yaw)
    return c * dx + s * dy, -s * dx + c * dy


def _disc_cells(grid, centre: np.ndarray, radius: float) -> np.ndarray:
    """Grid cells ``(K, 2)`` whose centres lie within ``radius`` [m] of ``centre``."""
    xs, ys = grid.cell_centres()
    mask = (xs - centre[0]) ** 2 + (ys - centre[1]) ** 2 <= radius**2
    if not mask.any():
        return grid.to_cell(centre)[None, :]
    return np.argwhere(mask)
