"""Rasterising a floor plan and furniture footprints into an occupancy grid, and reachability on it.

Vectorised numpy: each rectangle is tested against the cell centres of its own bounding window at once, so
the cost is one array operation per rectangle, never a Python loop over cells.
"""

from __future__ import annotations

import math

import numpy as np
from scipy import ndimage

from lab.types import OccupancyGrid
from scenes.indoor.layout import Layout

MARGIN = 0.5  # [m] of grid beyond the exterior walls (outside, marked occupied)


def empty_grid(layout: Layout, resolution: float) -> OccupancyGrid:
    """An all-free grid covering the apartment plus ``MARGIN`` [m] on every side."""
    x0, y0, x1, y1 = layout.bounds
    w = round((x1 - x0 + 2 * MARGIN) / resolution)
    h = round((y1 - y0 + 2 * MARGIN) / resolution)
    return OccupancyGrid(np.zeros((h, w), dtype=bool), (x0 - MARGIN, y0 - MARGIN), resolution)


def rect_window(
    grid: OccupancyGrid, centre: tuple[float, float], half: tuple[float, float], yaw: float, pad: float
) -> tuple[tuple[slice, slice], np.ndarray]:
    """Cells whose centres lie in an oriented rectangle grown by ``pad`` [m] on each side.

    Args:
        grid: the grid (only its geometry is used).
        centre: rectangle centre (x, y) [m].
        half: half extents along the rectangle's own axes [m].
        yaw: rectangle orientation [rad].
        pad: growth [m]; half a cell (less a hair) marks every cell the footprint overlaps.

    Returns:
        ``(window, mask)``: a pair of slices into the grid and the boolean mask of that window.
    """
    c, s = math.cos(yaw), math.sin(yaw)
    hx, hy = half[0] + pad, half[1] + pad
    ax, ay = abs(c) * hx + abs(s) * hy, abs(s) * hx + abs(c) * hy  # world-axis half extents
    res, (ox, oy) = grid.resolution, grid.origin
    h, w = grid.occupied.shape
    i0, i1 = max(math.floor((centre[1] - ay - oy) / res), 0), min(math.ceil((centre[1] + ay - oy) / res), h)
    j0, j1 = max(math.floor((centre[0] - ax - ox) / res), 0), min(math.ceil((centre[0] + ax - ox) / res), w)
    dx = (ox + (np.arange(j0, j1) + 0.5) * res - centre[0])[None, :]
    dy = (oy + (np.arange(i0, i1) + 0.5) * res - centre[1])[:, None]
    mask = (np.abs(c * dx + s * dy) <= hx) & (np.abs(-s * dx + c * dy) <= hy)
    return (slice(i0, i1), slice(j0, j1)), mask


def pad_for(resolution: float) -> float:
    """Growth [m] that marks cells a footprint overlaps, but not cells it only touches along a boundary."""
    return 0.5 * resolution - 1e-6


def mark_rect(
    occ: np.ndarray, grid: OccupancyGrid, centre: tuple[float, float], half: tuple[float, float], yaw: float = 0.0
) -> None:
    """OR an oriented rectangle's footprint (see :func:`rect_window`) into ``occ`` in place."""
    window, mask = rect_window(grid, centre, half, yaw, pad_for(grid.resolution))
    occ[window] |= mask


def layout_occupancy(layout: Layout, resolution: float) -> OccupancyGrid:
    """Walls, plus everything outside the exterior walls, rasterised at ``resolution`` [m]."""
    grid = empty_grid(layout, resolution)
    occ = grid.occupied.copy()
    xs, ys = grid.cell_centres()
    x0, y0, x1, y1 = layout.bounds
    occ |= (xs < x0) | (xs > x1) | (ys < y0) | (ys > y1)
    for wall in layout.walls:
        mark_rect(occ, grid, wall.centre, wall.half)
    return OccupancyGrid(occ, grid.origin, resolution)


def room_masks(layout: Layout, grid: OccupancyGrid) -> list[np.ndarray]:
    """For each room, the cells whose centres lie inside its wall faces."""
    xs, ys = grid.cell_centres()
    out = []
    for room in layout.rooms:
        a, b, c, d = room.interior
        out.append((xs > a) & (xs < c) & (ys > b) & (ys < d))
    return out


def reachable_region(
    occupied: np.ndarray, resolution: float, radius: float, rooms: list[np.ndarray]
) -> np.ndarray | None:
    """Cells a disc of ``radius`` [m] can reach from every room, or None when some room is cut off.

    The free space is eroded by the radius (distance transform), split into 4-connected components, and the
    one component present in every room is returned (the biggest if, improbably, several are).
    """
    free = ndimage.distance_transform_edt(~occupied) * resolution > radius
    labels, n = ndimage.label(free)
    if n == 0:
        return None
    common = None
    for mask in rooms:
        present = np.unique(labels[mask])
        present = set(present[present > 0].tolist())
        common = present if common is None else common & present
        if not common:
            return None
    counts = np.bincount(labels.ravel())
    best = max(sorted(common), key=lambda k: counts[k])
    return labels == best


def near_reachable(
    reach: np.ndarray,
    grid: OccupancyGrid,
    centre: tuple[float, float],
    half: tuple[float, float],
    yaw: float,
    dist: float,
) -> bool:
    """True when a reachable cell lies within ``dist`` [m] of the oriented rectangle's footprint."""
    window, _ = rect_window(grid, centre, half, yaw, dist)  # superset: the rectangle grown by dist
    i, j = window
    res, (ox, oy) = grid.resolution, grid.origin
    dx = (ox + (np.arange(j.start, j.stop) + 0.5) * res - centre[0])[None, :]
    dy = (oy + (np.arange(i.start, i.stop) + 0.5) * res - centre[1])[:, None]
    c, s = math.cos(yaw), math.sin(yaw)
    lx = np.maximum(np.abs(c * dx + s * dy) - half[0], 0.0)
    ly = np.maximum(np.abs(-s * dx + c * dy) - half[1], 0.0)
    return bool(np.any(reach[window] & (np.hypot(lx, ly) <= dist)))
