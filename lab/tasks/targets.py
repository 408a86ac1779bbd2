"""Goal regions around objects: the cells next to their footprints, and how far each is from them.

The distance of a cell to an object is measured along the floor, not through walls: furniture stands against
walls 10 cm thick, so a cell in the next room can lie 0.3 m from a footprint as the crow flies. A geodesic
field from the footprints over the open floor (a point's free space) gives each cell its distance around the
wall; the goal region's sources keep only the cells that field puts within reach.
"""

from __future__ import annotations

import numpy as np

from lab.planning import GeodesicField, GoalOracle
from lab.types import OccupancyGrid, SceneObject


def footprint_distance(grid: OccupancyGrid, objects: list[SceneObject]) -> np.ndarray:
    """Per cell, the distance [m] along the open floor to the nearest footprint of ``objects`` (inf where no
    floor path leads to one); never less than the straight-line distance to it."""
    xs, ys = grid.cell_centres()
    pts = np.stack([xs, ys], axis=-1)
    straight = np.min([o.footprint_distance(pts) for o in objects], axis=0)
    inside = straight <= 0.75 * grid.resolution  # cells the footprints cover (a cell's half diagonal)
    floor = ~grid.occupied | inside
    field = GeodesicField(grid, floor, np.argwhere(inside), straight[inside])
    return np.maximum(field.distance, straight)


def object_goal_oracle(scene, objects: list[SceneObject], radius: float, success_radius: float) -> GoalOracle:
    """The goal oracle of "next to any of ``objects``": sources are the body's free cells within its radius
    plus three cells of a footprint, along the floor; SPL's length runs into the success region."""
    grid = scene.occupancy
    dist = footprint_distance(grid, objects)
    near = dist <= radius + 3 * grid.resolution
    return GoalOracle(
        grid, scene.clearance_map, radius, np.argwhere(near), dist[near], success_radius, spl_to_region=True
    )
