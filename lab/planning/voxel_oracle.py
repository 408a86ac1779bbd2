"""The 3-D goal oracle of flying bodies: :class:`lab.planning.GoalOracle`'s interface on a voxel field."""

from __future__ import annotations

import math

import numpy as np

from lab.planning.voxel import VoxelField, VoxelGrid, segment_free
from lab.protocols import Oracle


class VoxelGoalOracle(Oracle):
    """Privileged 3-D shortest-path knowledge of a point goal, with :class:`lab.planning.GoalOracle`'s interface.

    The field's sources are the free voxels of the 3 x 3 x 3 box around the goal, each starting at its straight
    distance to the goal; when none is free (a goal inside an obstacle's margin, or on a roof), the free voxels
    within ``success_radius`` of it. With neither, the goal is unreachable and every distance is inf.

    Args:
        grid: the voxel grid.
        goal_xyz: goal point ``(3,)`` [m].
        success_radius: [m] of geodesic distance that counts as success.
        stop_margin: [m] how far inside the success radius the expert aims.
    """

    def __init__(self, grid: VoxelGrid, goal_xyz: np.ndarray, success_radius: float, stop_margin: float = 0.3) -> None:
        self.grid = grid
        self.goal = np.asarray(goal_xyz, dtype=float).reshape(3)
        self.success_radius = float(success_radius)
        self.aim(stop_margin)
        v = grid.to_voxel(self.goal)
        cells = self._box(v, np.array([1, 1, 1]))
        cost = np.linalg.norm(grid.to_world(cells) - self.goal, axis=1)
        self._goal_seen = bool(grid.free[tuple(cells.T)].any())
        if not self._goal_seen:
            reach = np.ceil(success_radius / np.array([grid.z_step, grid.cell, grid.cell])).astype(int)
            cells = self._box(v, reach)
            cost = np.linalg.norm(grid.to_world(cells) - self.goal, axis=1)
            cells, cost = cells[cost <= success_radius], cost[cost <= success_radius]
        self.field = VoxelField(grid, None, cells, cost)

    def aim(self, stop_margin: float) -> None:
        """Let the expert aim ``stop_margin`` [m] inside the success radius (never deeper than half of it)."""
        self.goal_radius = max(self.success_radius - stop_margin, 0.5 * self.success_radius)

    def _box(self, v: np.ndarray, half: np.ndarray) -> np.ndarray:
        """Voxels ``(K, 3)`` of the box ``v +- half`` clipped to the grid."""
        lo, hi = np.maximum(v - half, 0), np.minimum(v + half + 1, self.grid.shape)
        return np.argwhere(np.ones(hi - lo, dtype=bool)) + lo

    @property
    def reachable(self) -> bool:
        """True when some free voxel reaches the goal."""
        return self.field.reachable

    def distance(self, xy_or_xyz: np.ndarray) -> float:
        """Geodesic distance [m] to the goal from a point ``(3,)`` (snapped to the nearest free voxel), or
        from the best altitude over a ground point ``(2,)``; inf when unreachable."""
        p = np.asarray(xy_or_xyz, dtype=float).reshape(-1)
        if len(p) == 2:
            v = self.grid.to_voxel(np.array([p[0], p[1], 0.0]))
            return float(self.field.distance[:, v[1], v[2]].min())
        d = self.field.distance_at(p, snap=True)
        # In sight of the goal the straight line is the geodesic: exact where success is decided, and it
        # removes the 26-neighbourhood's few per cent of excess length there.
        if math.isfinite(d) and segment_free(self.grid, p, self.goal):
            return min(d, float(np.linalg.norm(p - self.goal)))
        return d

    def in_goal(self, xyz: np.ndarray) -> bool:
        """True within ``success_radius`` [m] of the goal, along free space."""
        return self.distance(xyz) <= self.success_radius

    def at_goal(self, xyz: np.ndarray) -> bool:
        """True inside the region the expert aims for (``stop_margin`` inside the success radius)."""
        return self.distance(xyz) <= self.goal_radius

    def shortest_path(self, xyz: np.ndarray) -> np.ndarray:
        """The geometric shortest path ``(K, 3)`` [m] from ``xyz`` to the goal (ending at the goal when it sits
        in free space)."""
        path = self.field.path(xyz)
        return np.vstack([path, self.goal[None]]) if self._goal_seen and len(path) > 1 else path

    def path(self, xyz: np.ndarray) -> np.ndarray:
        """The expert's path ``(K, 3)`` [m]: the shortest path cut at its first point inside the goal region."""
        path = self.field.path(xyz)
        d = self.field.distance[tuple(self.grid.to_voxel(path[1:]).T)] if len(path) > 1 else np.zeros(0)
        near = np.linalg.norm(path[1:] - self.goal, axis=1) <= self.goal_radius  # maybe inside by line of sight
        inside = [k for k in np.flatnonzero((d <= self.goal_radius) | near) if self.at_goal(path[k + 1])]
        return path[: inside[0] + 2] if inside else path

    def shortest_path_length(self, xyz: np.ndarray) -> float:
        """SPL's ``l`` [m] (Anderson et al. 2018): the shortest-path distance from ``xyz`` to the goal point."""
        return self.distance(xyz)
