"""Episodes for flying bodies: start and goal in 3-D free space, a voxel-grid oracle."""

from __future__ import annotations

import math

import numpy as np

from lab.planning.voxel import VoxelGrid
from lab.planning.voxel_oracle import VoxelGoalOracle
from lab.tasks.base import BodySpec, TaskSetupError
from lab.types import Pose

MIN_ALTITUDE = 0.5  # [m] lowest voxel a UAV plans through (ground effect, people, furniture tops)


def voxel_grid(scene, body: BodySpec) -> VoxelGrid:
    """The scene's free space for ``body``: 0.2 m voxels indoors (5 cm occupancy), 1 m outdoors (0.5 m).

    The margin kept from obstacles is one voxel outdoors: a path through 1 m voxels, splined through waypoints
    1 m apart and tracked with decimetre errors at speed, cuts corners by about that much. Indoors 0.2 m keeps
    1 m doorways open to a 0.25 m body.
    """
    res = scene.occupancy.resolution
    factor = max(1, round(0.2 / res)) if res < 0.2 else max(1, round(1.0 / res))
    cell = factor * res
    margin = 0.2 if cell < 0.5 else cell
    return VoxelGrid.from_scene(
        scene, cell=cell, z_step=cell, radius=body.radius, margin=margin, min_altitude=MIN_ALTITUDE
    )


def sample_aerial_episode(
    cfg, scene, body: BodySpec, rng: np.random.Generator, tries: int = 60
) -> tuple[VoxelGoalOracle, Pose, np.ndarray]:
    """A goal point and a start pose in free space within the altitude band, ``min..max_distance`` apart
    along free space; returns ``(oracle, start, goal)``."""
    grid = voxel_grid(scene, body)
    lo, hi = cfg.altitude or (1.0, min(scene.ceiling - 0.6, 10.0))
    band = (grid.z_centres >= lo) & (grid.z_centres <= hi)
    free = np.argwhere(grid.free & band[:, None, None])
    if len(free) == 0:
        raise TaskSetupError(f"no free space at {lo:.1f}-{hi:.1f} m in scene {scene.seed}")
    for _ in range(tries):
        goal = grid.to_world(free[int(rng.integers(len(free)))])
        oracle = VoxelGoalOracle(grid, goal, cfg.success_radius)
        if not oracle.reachable:
            continue
        for _ in range(20):
            start = grid.to_world(free[int(rng.integers(len(free)))])
            d = oracle.distance(start)
            if math.isfinite(d) and cfg.min_distance <= d <= cfg.max_distance and not oracle.in_goal(start):
                yaw = float(rng.uniform(-math.pi, math.pi))
                return oracle, Pose(float(start[0]), float(start[1]), float(start[2]), yaw), goal
    raise TaskSetupError(f"no aerial point goal {cfg.min_distance}-{cfg.max_distance} m apart in scene {scene.seed}")
