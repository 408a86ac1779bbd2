"""The data of a city district: areas (blocks, parks, plazas), the pieces standing in them, and the street grid.

Pure python + numpy. World metres; the district is centred on the world origin. A piece is described like a
piece of furniture (:mod:`scenes.indoor.furniture`): its parts sit in its own frame, origin at the centre of its
bounding box, z up, so a piece of half extents ``(hx, hy, hz)`` stands on the ground at ``z = -hz``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from scenes.indoor.furniture import Part
from scenes.regions import Bounds, Region

SIDEWALK = 2.0  # [m] band along a block's edge where street trees stand
SETBACK = 0.5  # [m] from the sidewalk's inner edge to the buildings
MIN_BLOCK = 9.0  # [m] shortest block side: sidewalks, setbacks and one 3 m building with its gap


@dataclass(frozen=True)
class Area(Region):
    """A city block: unique ``name`` ("block 2-3": column 2, row 3, counted from the south-west corner),
    ``kind`` ("block" holds buildings, "park" trees, "plaza" landmarks) and ``bounds`` [m] to the kerb."""

    def inset(self, d: float) -> Bounds:
        """The bounds shrunk by ``d`` [m] on every side."""
        x0, y0, x1, y1 = self.bounds
        return (x0 + d, y0 + d, x1 - d, y1 - d)


@dataclass(frozen=True)
class Piece:
    """A structure to build: ``name`` ("building_3"), ``category``, colour name, area name, footprint centre
    (x, y) [m], yaw [rad], bounding-box half extents (hx, hy, hz) [m] and parts in its own frame."""

    name: str
    category: str
    color: str
    area: str
    centre: tuple[float, float]
    yaw: float
    half: tuple[float, float, float]
    parts: tuple[Part, ...]

    def distance(self, xy: np.ndarray) -> float:
        """Planar distance [m] from ``xy`` to the footprint rectangle (0 inside)."""
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        dx, dy = xy[0] - self.centre[0], xy[1] - self.centre[1]
        lx, ly = abs(c * dx + s * dy) - self.half[0], abs(-s * dx + c * dy) - self.half[1]
        return math.hypot(max(lx, 0.0), max(ly, 0.0))


@dataclass(frozen=True)
class District:
    """A generated district: ``size`` [m] square, street width [m], the blocks and every piece."""

    size: float
    street_width: float
    areas: tuple[Area, ...]
    pieces: tuple[Piece, ...]

    @property
    def bounds(self) -> Bounds:
        h = self.size / 2
        return (-h, -h, h, h)


def block_grid(size: float, blocks: int, street_width: float) -> list[Bounds]:
    """Kerb bounds of a ``blocks`` x ``blocks`` grid, row by row from the south-west corner.

    Each block sits centred in its ``size / blocks`` [m] pitch, so streets between blocks are ``street_width``
    wide and the ring road along the district's edge is half that.

    Raises:
        ValueError: when the streets leave blocks shorter than ``MIN_BLOCK``.
    """
    pitch = size / blocks
    side = pitch - street_width
    if side < MIN_BLOCK:
        raise ValueError(f"{blocks} blocks with {street_width} m streets leave {side:.1f} m blocks in {size} m")
    out = []
    for r in range(blocks):
        for c in range(blocks):
            cx, cy = -size / 2 + (c + 0.5) * pitch, -size / 2 + (r + 0.5) * pitch
            out.append((cx - side / 2, cy - side / 2, cx + side / 2, cy + side / 2))
    return out


def _floats(v: np.ndarray) -> tuple[float, float, float]:
    return (float(v[0]), float(v[1]), float(v[2]))


def recentre(parts: list[Part]) -> tuple[tuple[float, float], tuple[float, float, float], tuple[Part, ...]]:
    """Parts given in a ground frame (z = 0 the ground) moved into their bounding box's frame.

    Returns:
        ``(offset, half, parts)``: where the box centre lies in the ground frame (x, y) [m], the box half
        extents [m] (from the ground up; parts reaching below the ground are hidden in it), and the parts.
    """
    lo, hi = np.full(3, np.inf), np.full(3, -np.inf)
    for p in parts:
        ext = np.array(p.half if p.shape == "box" else (p.radius, p.radius, p.length / 2 or p.radius))
        lo, hi = np.minimum(lo, np.array(p.pos) - ext), np.maximum(hi, np.array(p.pos) + ext)
    lo[2] = 0.0
    mid, half = (lo + hi) / 2, (hi - lo) / 2
    moved = tuple(Part(p.shape, _floats(np.array(p.pos) - mid), p.half, p.radius, p.length, p.rgba) for p in parts)
    return (float(mid[0]), float(mid[1])), (float(half[0]), float(half[1]), float(half[2])), moved
