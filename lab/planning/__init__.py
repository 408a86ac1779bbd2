"""Shortest paths on occupancy grids: geodesic distance fields and the goal oracle experts plan on."""

from lab.planning.geodesic import GeodesicField, free_space
from lab.planning.oracle import GoalOracle

__all__ = ["GeodesicField", "GoalOracle", "free_space"]
