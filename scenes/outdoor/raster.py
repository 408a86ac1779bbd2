"""Rasterising a district: occupancy (footprints grown by a margin), height map (tops), street and area masks.

Each part of a piece is rasterised on its own, so a crane's jib raises the height map only under the jib, not
over its whole bounding box. Boxes use :func:`scenes.indoor.occupancy.rect_window`; cylinders and spheres use
their round footprints. One vectorised window per part, never a loop over cells.
"""

from __future__ import annotations

import math

import numpy as np

from lab.types import OccupancyGrid
from scenes.indoor.furniture import Part
from scenes.indoor.occupancy import pad_for, rect_window
from scenes.outdoor.plan import District, Piece

MARGIN = 0.5  # [m] grown around every footprint in the occupancy grid


def _disc_window(grid: OccupancyGrid, centre: tuple[float, float], r: float) -> tuple[tuple[slice, slice], np.ndarray]:
    """Cells whose squares come within ``r`` [m] of ``centre``: ``(window, mask)`` as in ``rect_window``."""
    res, (ox, oy), (h, w) = grid.resolution, grid.origin, grid.occupied.shape
    i0, i1 = max(math.floor((centre[1] - r - oy) / res), 0), min(math.ceil((centre[1] + r - oy) / res), h)
    j0, j1 = max(math.floor((centre[0] - r - ox) / res), 0), min(math.ceil((centre[0] + r - ox) / res), w)
    x, y = ox + np.arange(j0, j1) * res, oy + np.arange(i0, i1) * res  # lower-left corners
    gx = np.maximum(np.maximum(x - centre[0], centre[0] - x - res), 0.0)
    gy = np.maximum(np.maximum(y - centre[1], centre[1] - y - res), 0.0)
    r = max(r - 1e-6, 0.0)  # a disc that only touches a cell along its boundary does not cover it
    return (slice(i0, i1), slice(j0, j1)), gy[:, None] ** 2 + gx[None, :] ** 2 < r * r


def _part_windows(
    grid: OccupancyGrid, piece: Piece, part: Part, grow: float
) -> tuple[tuple[slice, slice], np.ndarray, float]:
    """Window and mask of one part's footprint grown by ``grow`` [m], and the part's top [m]."""
    c, s = math.cos(piece.yaw), math.sin(piece.yaw)
    px, py, pz = part.pos
    centre = (piece.centre[0] + c * px - s * py, piece.centre[1] + s * px + c * py)
    z = piece.half[2] + pz  # part centre above the ground
    if part.shape == "box":
        window, mask = rect_window(grid, centre, part.half[:2], piece.yaw, grow + pad_for(grid.resolution))
        return window, mask, z + part.half[2]
    window, mask = _disc_window(grid, centre, part.radius + grow)
    return window, mask, z + (part.length / 2 if part.shape == "cylinder" else part.radius)


def rasterise(district: District, resolution: float) -> tuple[OccupancyGrid, np.ndarray]:
    """The occupancy grid over the district square (footprints grown by ``MARGIN``) and the height map
    (float32 tops [m] over the exact footprints, 0 elsewhere)."""
    n = round(district.size / resolution)
    h = district.size / 2
    grid = OccupancyGrid(np.zeros((n, n), dtype=bool), (-h, -h), resolution)
    occ, hm = np.zeros((n, n), dtype=bool), np.zeros((n, n), dtype=np.float32)
    for piece in district.pieces:
        for part in piece.parts:
            window, mask, _ = _part_windows(grid, piece, part, MARGIN)
            occ[window] |= mask
            window, mask, top = _part_windows(grid, piece, part, 0.0)
            hm[window] = np.where(mask, np.maximum(hm[window], np.float32(max(top, 0.0))), hm[window])
    occ.setflags(write=False)
    return OccupancyGrid(occ, grid.origin, resolution), hm


def area_masks(district: District, grid: OccupancyGrid) -> dict[str, np.ndarray]:
    """For each area, the cells whose centres lie within its kerb."""
    xs, ys = grid.cell_centres()
    out = {}
    for a in district.areas:
        x0, y0, x1, y1 = a.bounds
        out[a.name] = (xs >= x0) & (xs <= x1) & (ys >= y0) & (ys <= y1)
    return out


def street_mask(district: District, grid: OccupancyGrid) -> np.ndarray:
    """Cells wholly on a street: their squares overlap no block (cells straddling a kerb are not streets)."""
    xs, ys = grid.cell_centres()
    h = grid.resolution / 2 - 1e-9
    on_block = np.zeros(grid.shape, dtype=bool)
    for a in district.areas:
        x0, y0, x1, y1 = a.bounds
        on_block |= (xs > x0 - h) & (xs < x1 + h) & (ys > y0 - h) & (ys < y1 + h)
    return ~on_block
