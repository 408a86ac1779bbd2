"""Furniture placement: which pieces go in each room, where, and which ones are dropped.

Pure numpy + scipy. A piece is tried at random poses (back to a wall, or free-standing) until one keeps clear
of the room's walls, of every doorway's clear zone and of the pieces already placed; the pose is then kept only
if, with the piece rasterised, a robot disc can still reach every room and come near every piece. A piece with
no such pose within its attempts is dropped, so a small room may hold fewer than asked.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from lab.types import OccupancyGrid
from scenes.indoor.furniture import CATALOGUE, PALETTE, ROOM_FURNITURE
from scenes.indoor.layout import Layout, Room
from scenes.indoor.occupancy import mark_rect, near_reachable, reachable_region, room_masks

ROBOT_RADIUS = 0.3  # [m] disc that must reach every room after furnishing
REACH_DISTANCE = 0.8  # [m] a reachable cell must lie this close to every piece's footprint
DOOR_DEPTH = 1.0  # [m] of floor kept clear on each side of a doorway
DOOR_MARGIN = 0.1  # [m] beyond each jamb, so nothing stands flush with the opening
GAP = 0.1  # [m] between pieces
WALL_GAP = 0.02  # [m] between a wall-placed piece's back and the wall face
FREE_MARGIN = 0.15  # [m] from a free-standing piece to the walls
ATTEMPTS = 40  # random poses tried per piece
CHECKS = 4  # reachability tests per piece (each costs a distance transform)
SCALE = (0.9, 1.1)  # range of the uniform size factor applied to a catalogue piece

Rect = tuple[tuple[float, float], tuple[float, float], float]  # centre [m], half extents [m], yaw [rad]


@dataclass(frozen=True)
class Placement:
    """A piece to build: ``name`` ("chair_0"), category, colour name, room name, footprint centre (x, y) [m],
    yaw [rad] (its front faces the yaw direction) and bounding-box half extents (hx, hy, hz) [m]."""

    name: str
    category: str
    color: str
    room: str
    centre: tuple[float, float]
    yaw: float
    half: tuple[float, float, float]

    @property
    def rect(self) -> Rect:
        return self.centre, self.half[:2], self.yaw


def _corners(r: Rect) -> np.ndarray:
    (cx, cy), (hx, hy), yaw = r
    c, s = math.cos(yaw), math.sin(yaw)
    local = np.array([[hx, hy], [-hx, hy], [-hx, -hy], [hx, -hy]])
    return local @ np.array([[c, s], [-s, c]]) + (cx, cy)


def overlap(a: Rect, b: Rect, gap: float = 0.0) -> bool:
    """True when oriented rectangles ``a`` and ``b`` come closer than ``gap`` [m] along some separating axis
    (separating-axis test on the four edge normals)."""
    ca, cb = _corners(a), _corners(b)
    for yaw in (a[2], b[2]):
        for axis in ((math.cos(yaw), math.sin(yaw)), (-math.sin(yaw), math.cos(yaw))):
            pa, pb = ca @ axis, cb @ axis
            if pa.max() + gap <= pb.min() or pb.max() + gap <= pa.min():
                return False
    return True


def _inside(r: Rect, box: tuple[float, float, float, float]) -> bool:
    c = _corners(r)
    return bool(np.all(c[:, 0] >= box[0] - 1e-9) and np.all(c[:, 0] <= box[2] + 1e-9)) and bool(
        np.all(c[:, 1] >= box[1] - 1e-9) and np.all(c[:, 1] <= box[3] + 1e-9)
    )


def _candidate(rng: np.random.Generator, room: Room, mode: str, half: tuple[float, float, float]) -> Rect | None:
    """A random pose for a piece: back to one of the room's walls facing in, or free-standing near-axis-aligned."""
    x0, y0, x1, y1 = room.interior
    hx, hy = half[0], half[1]
    if mode == "any":
        mode = "wall" if rng.random() < 0.5 else "free"
    if mode == "wall":
        side = int(rng.integers(4))  # west, east, south, north wall
        yaw = (0.0, math.pi, math.pi / 2, -math.pi / 2)[side]
        if side < 2:
            lo, hi = y0 + hy + WALL_GAP, y1 - hy - WALL_GAP
            cx = x0 + hx + WALL_GAP if side == 0 else x1 - hx - WALL_GAP
            return ((cx, float(rng.uniform(lo, hi))), (hx, hy), yaw) if lo <= hi else None
        lo, hi = x0 + hy + WALL_GAP, x1 - hy - WALL_GAP
        cy = y0 + hx + WALL_GAP if side == 2 else y1 - hx - WALL_GAP
        return ((float(rng.uniform(lo, hi)), cy), (hx, hy), yaw) if lo <= hi else None
    # Free-standing: a quarter turn plus a little skew reads as furniture someone put there.
    yaw = float(rng.integers(4) * math.pi / 2 + rng.uniform(-0.4, 0.4))
    c, s = abs(math.cos(yaw)), abs(math.sin(yaw))
    ax, ay = c * hx + s * hy, s * hx + c * hy
    lx, hx_ = x0 + ax + FREE_MARGIN, x1 - ax - FREE_MARGIN
    ly, hy_ = y0 + ay + FREE_MARGIN, y1 - ay - FREE_MARGIN
    if lx > hx_ or ly > hy_:
        return None
    return ((float(rng.uniform(lx, hx_)), float(rng.uniform(ly, hy_))), (hx, hy), yaw)


def _choose(rng: np.random.Generator, kind: str, n: int) -> list[str]:
    """``n`` categories for a room of ``kind``: its signature piece, then the others in random order (cycling
    with random repeats when more are asked than the list holds)."""
    menu = ROOM_FURNITURE[kind]
    picks = [menu[0], *(menu[1 + int(k)] for k in rng.permutation(len(menu) - 1))]
    while len(picks) < n:
        picks.append(menu[int(rng.integers(len(menu)))])
    return picks[:n]


def place_furniture(
    rng: np.random.Generator, layout: Layout, walls: OccupancyGrid, per_room: int
) -> tuple[list[Placement], np.ndarray]:
    """Furnish every room of ``layout`` with up to ``per_room`` pieces.

    Colours are drawn from the palette among those not yet used for the category, so labels such as "red
    chair" stay unique in a scene (until a category has more pieces than the palette has colours).

    Args:
        rng: the scene's generator.
        layout: the floor plan.
        walls: its wall occupancy (:func:`scenes.indoor.occupancy.layout_occupancy`).
        per_room: pieces asked for per room.

    Returns:
        The kept placements and the occupancy array of walls plus their footprints.

    Raises:
        RuntimeError: when the bare floor plan already fails the reachability test (a layout bug).
    """
    res = walls.resolution
    masks = room_masks(layout, walls)
    occ = walls.occupied.copy()
    if reachable_region(occ, res, ROBOT_RADIUS, masks) is None:
        raise RuntimeError("unfurnished layout is not connected for the robot disc")
    zones: list[Rect] = [(*d.zone(DOOR_DEPTH, DOOR_MARGIN), 0.0) for d in layout.doors]
    placed: list[Placement] = []
    palette = sorted(PALETTE)
    used: dict[str, set[str]] = {}
    for room in layout.rooms:
        for cat in _choose(rng, room.kind, per_room):
            spec = CATALOGUE[cat]
            k = rng.uniform(*SCALE)
            half = (k * spec.size[0] / 2, k * spec.size[1] / 2, k * spec.size[2] / 2)
            free = [c for c in palette if c not in used.get(cat, set())] or palette
            color = free[int(rng.integers(len(free)))]
            found, checks = None, 0
            for _ in range(ATTEMPTS):
                cand = _candidate(rng, room, spec.placement, half)
                if cand is None or not _inside(cand, room.interior):
                    continue
                if any(overlap(cand, z) for z in zones) or any(overlap(cand, p.rect, GAP) for p in placed):
                    continue
                trial = occ.copy()
                mark_rect(trial, walls, *cand)
                reach = reachable_region(trial, res, ROBOT_RADIUS, masks)
                checks += 1
                if reach is not None and all(
                    near_reachable(reach, walls, *r, REACH_DISTANCE) for r in [cand, *(p.rect for p in placed)]
                ):
                    found, occ = cand, trial
                    break
                if checks >= CHECKS:
                    break
            if found is None:
                continue  # dropped: no pose that leaves the flat navigable
            n = sum(p.category == cat for p in placed)
            used.setdefault(cat, set()).add(color)
            placed.append(Placement(f"{cat.replace(' ', '_')}_{n}", cat, color, room.name, found[0], found[2], half))
    return placed, occ
