"""Routes: polylines through a scene that an instruction describes, and the oracle that follows them.

A VLN episode's expert does not take the shortest path to the goal: it follows the instruction's route (as
the reference-path followers of VLN-CE's data do), so its nDTW against the route is high even where the route
bends past a landmark. :class:`RouteOracle` keeps the progress made along the route and hands the expert the
rest of it; distances and the success rule come from an ordinary goal oracle of the route's end.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from lab.metrics.navigation import resample
from lab.planning.geodesic import GeodesicField
from lab.protocols import Oracle
from lab.types import OccupancyGrid

WINDOW = 3.0  # [m] of route ahead of the progress searched for the body's nearest point (no skipping loops)
BEHIND = 0.5  # [m] of route behind it searched too (a body pushed back by a turn)
LEAD = 0.25  # [m] the path handed to the expert starts this far ahead of the nearest route point
END_TOLERANCE = 0.3  # [m] from the route's end that counts as arrived
SPACING = 0.1  # [m] between the route points the oracle keeps


def wall_cost(clearance: np.ndarray, radius: float, preferred: float = 0.5) -> np.ndarray:
    """Per-cell path cost multiplier: 1 in the open, rising to 5 at the body's own radius (as the goal oracle's
    expert field does), so route legs keep off walls and pass doorways in their middle."""
    deficit = np.clip((preferred - clearance) / max(preferred - radius, 1e-6), 0.0, 1.0)
    return 1.0 + 4.0 * deficit


def leg(grid: OccupancyGrid, free: np.ndarray, cost: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray | None:
    """A clearance-aware grid path ``(K, 2)`` [m] from ``a`` to ``b`` (both included), or None when ``b``'s cell
    is blocked or unreachable from ``a``."""
    cell = grid.to_cell(np.asarray(b, dtype=float))
    if not free[cell[0], cell[1]]:
        return None
    field = GeodesicField(grid, free, cell[None, :], cell_cost=cost)
    if not np.isfinite(field.at(np.asarray(a, dtype=float))):
        return None
    path = field.path(a)
    return np.vstack([path, np.asarray(b, dtype=float)[None, :2]])


def join(legs: list[np.ndarray]) -> np.ndarray:
    """Legs end to end, each leg's first point (the previous leg's last) dropped, repeated points removed."""
    pts = np.vstack([legs[0], *(lg[1:] for lg in legs[1:])])
    keep = np.concatenate([[True], np.linalg.norm(np.diff(pts, axis=0), axis=1) > 1e-9])
    return pts[keep]


def arc_length(points: np.ndarray) -> np.ndarray:
    """Cumulative length [m] at each point of a polyline ``(K, D)``."""
    return np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(points, axis=0), axis=1))])


class RouteOracle(Oracle):
    """Follows ``route`` ``(K, D)`` [m] to its end; ``goal`` (a goal oracle of the end point) measures.

    The oracle is stateful over an episode: each :meth:`path` query moves the progress to the route point
    nearest the body within ``[progress - BEHIND, progress + WINDOW]`` of arc, never back past where it was,
    so a route that passes the same doorway twice is followed in order.

    Args:
        route: the route, ``D`` = 2 (ground) or 3 (flying).
        goal: a :class:`lab.planning.GoalOracle` or :class:`lab.planning.voxel_oracle.VoxelGoalOracle` whose
            target is the route's end; distances, ``in_goal`` and SPL's length come from it.
        end_tolerance: [m] from the route's end that counts as arrived (the expert stops there).
    """

    def __init__(self, route: np.ndarray, goal: Any, end_tolerance: float = END_TOLERANCE) -> None:
        # Densely resampled: a shortcut route (a few far-apart voxel-path corners) still has a point near the
        # body wherever it is, so the progress keeps up with it.
        self.route = resample(np.asarray(route, dtype=float), SPACING)
        self.end_tolerance = end_tolerance
        self.s = arc_length(self.route)
        self.goal = goal
        self.success_radius = goal.success_radius
        self.progress = 0.0  # [m] along the route

    @property
    def target(self):
        """The goal oracle's field to the target (the plots draw its success contour; 2-D goals only)."""
        return self.goal.target

    def distance_field(self) -> np.ndarray | None:
        """The goal oracle's field [m] (2-D goals only)."""
        return self.goal.distance_field()

    @property
    def length(self) -> float:
        """Route length [m]."""
        return float(self.s[-1])

    def _advance(self, here: np.ndarray) -> int:
        """Update the progress from the body's position; returns the index of the nearest route point."""
        lo, hi = self.progress - BEHIND, self.progress + WINDOW
        idx = np.flatnonzero((self.s >= lo) & (self.s <= hi))
        if len(idx) == 0:
            idx = np.array([len(self.route) - 1])
        k = int(idx[np.argmin(np.linalg.norm(self.route[idx] - here[: self.route.shape[1]], axis=1))])
        self.progress = max(self.progress, float(self.s[k]))
        return k

    def distance(self, xy: np.ndarray) -> float:
        """Geodesic distance [m] from ``xy`` to the route's end."""
        return self.goal.distance(xy)

    def in_goal(self, xy: np.ndarray) -> bool:
        """Within the success radius of the route's end."""
        return self.goal.in_goal(xy)

    def at_goal(self, xy: np.ndarray) -> bool:
        """True at the route's end (within ``end_tolerance``), having followed it there."""
        here = np.asarray(xy, dtype=float)
        self._advance(here)
        near_end = float(np.linalg.norm(here[: self.route.shape[1]] - self.route[-1])) <= self.end_tolerance
        return self.length - self.progress <= WINDOW and near_end

    def path(self, xy: np.ndarray) -> np.ndarray:
        """The rest of the route ``(K, D)`` [m] from ``xy``: ``xy``, then the route from just past its nearest
        point to the end."""
        here = np.asarray(xy, dtype=float)[: self.route.shape[1]]
        self._advance(here)
        ahead = np.flatnonzero(self.s >= self.progress + LEAD)
        rest = self.route[ahead] if len(ahead) else self.route[-1:]
        return np.vstack([here[None, :], rest])

    def shortest_path(self, xy: np.ndarray) -> np.ndarray:
        """The geometric shortest path to the route's end (for plots)."""
        return self.goal.shortest_path(xy)

    def shortest_path_length(self, xy: np.ndarray) -> float:
        """SPL's ``l`` [m]: the shortest-path distance to the goal point, as VLN-CE measures it."""
        return self.goal.shortest_path_length(xy)
