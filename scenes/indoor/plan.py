"""The data of a floor plan: rooms, doorways, wall pieces, and the constants that shape them.

World metres; the apartment is centred on the world origin. Room bounds run to the centre lines of the walls
around them; every wall is ``WALL_THICKNESS`` thick and centred on its line.
"""

from __future__ import annotations

from dataclasses import dataclass

from scenes.regions import Bounds, Region

WALL_THICKNESS = 0.1  # [m]
MIN_ROOM_SIDE = 2.2  # [m] shortest side a BSP split may leave
JUNCTION_CLEARANCE = 0.3  # [m] from a doorway's edge to the face of the wall meeting its wall
SNAP = 0.05  # [m]


@dataclass(frozen=True)
class Room(Region):
    """A room: unique ``name`` ("bedroom 2"), ``kind`` ("bedroom") and ``bounds`` (xmin, ymin, xmax, ymax) [m]
    to the centre lines of its walls."""

    @property
    def interior(self) -> Bounds:
        """Bounds of the free floor inside the wall faces [m]."""
        h = WALL_THICKNESS / 2
        x0, y0, x1, y1 = self.bounds
        return (x0 + h, y0 + h, x1 - h, y1 - h)

    @property
    def area(self) -> float:
        x0, y0, x1, y1 = self.bounds
        return (x1 - x0) * (y1 - y0)


@dataclass(frozen=True)
class Door:
    """A doorway: opening centre (x, y) [m], ``along`` the axis its wall runs along ("x" or "y"), clear
    ``width`` [m], and the names of the two rooms it joins."""

    centre: tuple[float, float]
    along: str
    width: float
    rooms: tuple[str, str]

    def zone(self, depth: float, margin: float = 0.0) -> tuple[tuple[float, float], tuple[float, float]]:
        """Axis-aligned rectangle ``(centre, half_extents)`` [m] covering the opening plus ``depth`` [m] of floor
        on both sides and ``margin`` [m] beyond each jamb: the floor furniture must leave clear."""
        along_half = self.width / 2 + margin
        across_half = WALL_THICKNESS / 2 + depth
        half = (along_half, across_half) if self.along == "x" else (across_half, along_half)
        return self.centre, half


@dataclass(frozen=True)
class WallBox:
    """One straight, axis-aligned wall piece: footprint centre (x, y) [m] and half extents (hx, hy) [m]."""

    centre: tuple[float, float]
    half: tuple[float, float]


@dataclass(frozen=True)
class Layout:
    """A floor plan: apartment ``size`` (width, depth) [m], rooms, doorways and wall pieces."""

    size: tuple[float, float]
    rooms: tuple[Room, ...]
    doors: tuple[Door, ...]
    walls: tuple[WallBox, ...]

    @property
    def bounds(self) -> Bounds:
        w, d = self.size
        return (-w / 2, -d / 2, w / 2, d / 2)
