"""The goal oracle: geodesic distances to a task's target and the clearance-aware path an expert follows."""

from __future__ import annotations

import numpy as np

from lab.planning.geodesic import GeodesicField, free_space
from lab.protocols import Oracle
from lab.types import OccupancyGrid


class GoalOracle(Oracle):
    """Privileged shortest-path knowledge of one goal.

    Two fields share the free space of a disc of ``robot_radius``:

    * ``target``: the geometric geodesic distance [m] to the target (a point, or an object's footprint).
      Metrics use it: success (``<= success_radius``), navigation error, SPL's shortest path length.
    * ``expert``: distance to the goal region ``target <= success_radius - stop_margin``, with a cost that
      grows near walls, so an expert keeps its distance from obstacles and doorframes.

    Args:
        grid: occupancy grid of the scene.
        clearance: clearance map [m] of the grid.
        robot_radius: radius [m] of the disc covering the body.
        target_cells: ``(S, 2)`` free cells next to the target, and ``target_cost`` their distance [m] to it.
        success_radius: [m].
        stop_margin: [m] how far inside the success radius the expert aims.
        preferred_clearance: [m] below this clearance the expert's path cost rises.
        spl_to_region: SPL's ``l`` is the distance into the success region (an object goal, whose goal is the
            region it can be seen from) rather than to the target itself (a point goal).
    """

    def __init__(
        self,
        grid: OccupancyGrid,
        clearance: np.ndarray,
        robot_radius: float,
        target_cells: np.ndarray,
        target_cost: np.ndarray,
        success_radius: float,
        stop_margin: float = 0.3,
        preferred_clearance: float = 0.5,
        spl_to_region: bool = False,
    ) -> None:
        self.grid = grid
        self.spl_to_region = spl_to_region
        self.success_radius = success_radius
        self.free = free_space(clearance, robot_radius)
        keep = self.free[target_cells[:, 0], target_cells[:, 1]]
        self.target = GeodesicField(grid, self.free, target_cells[keep], target_cost[keep])
        self._fallback_cells = target_cells[keep]
        # 1 in the open, up to 1 + 4 at the robot's own radius: a soft wall repulsion.
        deficit = np.clip((preferred_clearance - clearance) / max(preferred_clearance - robot_radius, 1e-6), 0, 1)
        self._cell_cost = 1.0 + 4.0 * deficit
        self.stop_margin = -1.0
        self.aim(stop_margin)

    def aim(self, stop_margin: float) -> None:
        """Let the expert aim ``stop_margin`` [m] inside the success radius (never deeper than half of it):
        rebuilds the expert field; success and the metrics' distances do not change."""
        if stop_margin == self.stop_margin:
            return
        self.stop_margin = float(stop_margin)
        self.goal_radius = max(self.success_radius - stop_margin, 0.5 * self.success_radius)
        goal_cells = np.argwhere(self.target.distance <= self.goal_radius)
        if len(goal_cells) == 0:  # target unreachable: fall back on the target field itself
            goal_cells = self._fallback_cells
        self.expert = GeodesicField(self.grid, self.free, goal_cells, cell_cost=self._cell_cost)

    @property
    def reachable(self) -> bool:
        """True when some free cell can reach the target."""
        return bool(np.isfinite(self.target.distance).any())

    def distance(self, xy: np.ndarray) -> float:
        """Geodesic distance [m] from ``xy`` to the target (inf when unreachable)."""
        return float(self.target.at(np.asarray(xy, dtype=float)))

    def in_goal(self, xy: np.ndarray) -> bool:
        """True when ``xy`` lies within the success radius of the target, along free space."""
        return self.distance(xy) <= self.success_radius

    def at_goal(self, xy: np.ndarray) -> bool:
        """True inside the region the expert aims for (``stop_margin`` inside the success radius)."""
        return self.distance(xy) <= self.goal_radius

    def path(self, xy: np.ndarray) -> np.ndarray:
        """The expert's path ``(K, 2)`` [m] from ``xy`` into the goal region."""
        return self.expert.path(xy)

    def shortest_path(self, xy: np.ndarray) -> np.ndarray:
        """The geometric shortest path ``(K, 2)`` [m] from ``xy`` to the target (nDTW's reference)."""
        return self.target.path(xy)

    def shortest_path_length(self, xy: np.ndarray) -> float:
        """SPL's ``l`` [m] (Anderson et al. 2018): the shortest-path distance from ``xy`` to the goal, which is
        the target (a point goal, as Habitat and VLN-CE measure it) or, with ``spl_to_region``, the success
        region (an object goal, as Habitat's ObjectNav measures it to the object's view points)."""
        d = self.distance(xy)
        return max(d - self.success_radius, 0.0) if self.spl_to_region else d

    def distance_field(self) -> np.ndarray:
        """The geodesic field to the target over the grid [m] (the plots draw its success contour)."""
        return self.target.distance
