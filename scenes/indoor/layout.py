"""Apartment floor plans from a seed: rooms by recursive binary space partition, walls, and doorways.

Pure numpy (no simulator). Coordinates are world metres; the apartment is centred on the world origin, so it
spans ``[-W/2, W/2] x [-D/2, D/2]``. Room bounds run to the centre lines of the walls around them; every wall is
``WALL_THICKNESS`` thick and centred on its line. Split lines and door centres are snapped to ``SNAP`` metres
from the apartment's lower-left corner, so with a 0.05 m (or coarser divisor) occupancy grid every wall face
lies on a cell boundary and rasterises to whole cells.
"""

from __future__ import annotations

import math

import numpy as np

from scenes.indoor.plan import (
    JUNCTION_CLEARANCE,
    MIN_ROOM_SIDE,
    SNAP,
    WALL_THICKNESS,
    Bounds,
    Door,
    Layout,
    Room,
    WallBox,
)

__all__ = ["Door", "Layout", "Room", "WallBox", "generate_layout"]

_EPS = 1e-9


def _snap(v: float, base: float) -> float:
    return round(base + round((v - base) / SNAP) * SNAP, 9)  # round(.., 9): -0.6, not -0.5999999999999996


def _split(rng: np.random.Generator, box: Bounds, n: int, corner: tuple[float, float]) -> list[Bounds] | None:
    """Split ``box`` into ``n`` rectangles no side shorter than ``MIN_ROOM_SIDE``; None when it gets stuck."""
    rects = [box]
    while len(rects) < n:
        sides = np.array([[r[2] - r[0], r[3] - r[1]] for r in rects])
        splittable = sides >= 2 * MIN_ROOM_SIDE + _EPS
        cand = np.flatnonzero(splittable.any(axis=1))
        if cand.size == 0:
            return None
        # Area-weighted choice: big rooms are split first mostly, but the plan still varies with the seed.
        area = sides[cand].prod(axis=1)
        i = int(cand[rng.choice(cand.size, p=area / area.sum())])
        w, h = float(sides[i][0]), float(sides[i][1])
        if splittable[i].all():
            axis = int(np.argmax(sides[i])) if abs(w - h) > 0.5 else int(rng.integers(2))
        else:
            axis = int(np.argmax(splittable[i]))
        x0, y0, x1, y1 = rects[i]
        lo_edge, length = (x0, w) if axis == 0 else (y0, h)
        # Keep splits away from the edges so rooms stay roughly balanced, never below the minimum side.
        lo = max(MIN_ROOM_SIDE, 0.35 * length)
        hi = min(length - MIN_ROOM_SIDE, 0.65 * length)
        t = _snap(lo_edge + rng.uniform(lo, max(lo, hi)), corner[axis])
        t = round(min(max(t, lo_edge + MIN_ROOM_SIDE), lo_edge + length - MIN_ROOM_SIDE), 9)
        pieces = [(x0, y0, t, y1), (t, y0, x1, y1)] if axis == 0 else [(x0, y0, x1, t), (x0, t, x1, y1)]
        rects[i : i + 1] = pieces
    return rects


def _adjacency(rects: list[Bounds], door_width: float) -> list[tuple[int, int, str, float, float, float]]:
    """Pairs of rooms sharing enough wall for a doorway: (i, j, along, line, lo, hi) with the overlap [lo, hi]."""
    need = door_width + 2 * (JUNCTION_CLEARANCE + WALL_THICKNESS / 2)
    edges = []
    for i, a in enumerate(rects):
        for j in range(i + 1, len(rects)):
            b = rects[j]
            for k in (0, 1):  # k = 0: a shared vertical wall (it runs along y); k = 1: a horizontal one
                if abs(a[k + 2] - b[k]) < _EPS:
                    line = a[k + 2]
                elif abs(b[k + 2] - a[k]) < _EPS:
                    line = a[k]
                else:
                    continue
                along = "y" if k == 0 else "x"
                o = 1 - k
                lo, hi = max(a[o], b[o]), min(a[o + 2], b[o + 2])
                if hi - lo >= need - _EPS:
                    edges.append((i, j, along, line, lo, hi))
    return edges


def _doors(rng: np.random.Generator, edges: list, n: int, door_width: float, corner: tuple[float, float]) -> list:
    """A random spanning tree of the adjacency graph (Kruskal on shuffled edges), plus one extra door half the
    time; returns [(i, j, along, centre)] or None when the rooms cannot all be joined."""
    parent = list(range(n))

    def find(u: int) -> int:
        while parent[u] != u:
            u = parent[u]
        return u

    chosen, spare = [], []
    for e in (edges[k] for k in rng.permutation(len(edges))):
        ri, rj = find(e[0]), find(e[1])
        if ri != rj:
            parent[ri] = rj
            chosen.append(e)
        else:
            spare.append(e)
    if len(chosen) != n - 1:
        return None
    if spare and rng.random() < 0.5:
        chosen.append(spare[0])  # a loop makes some routes have two ways round
    out = []
    for i, j, along, line, lo, hi in chosen:
        m = JUNCTION_CLEARANCE + WALL_THICKNESS / 2 + door_width / 2
        base = corner[0] if along == "x" else corner[1]
        k_lo, k_hi = math.ceil((lo + m - base) / SNAP - _EPS), math.floor((hi - m - base) / SNAP + _EPS)
        c = round(base + int(rng.integers(k_lo, k_hi + 1)) * SNAP, 9) if k_lo <= k_hi else (lo + hi) / 2
        out.append((i, j, along, (c, line) if along == "x" else (line, c)))
    return out


def _walls(rects: list[Bounds], doors: list[Door], width: float) -> list[WallBox]:
    """Merge every room edge into maximal collinear wall lines, then cut the doorway openings out of them."""
    lines: dict[tuple[str, float], list[list[float]]] = {}
    exact: dict[tuple[str, float], float] = {}  # the line's coordinate as the rooms give it, not the rounded key
    for x0, y0, x1, y1 in rects:
        for along, c, a, b in (("x", y0, x0, x1), ("x", y1, x0, x1), ("y", x0, y0, y1), ("y", x1, y0, y1)):
            key = (along, round(c, 6))
            lines.setdefault(key, []).append([a, b])
            exact.setdefault(key, float(c))
    half_t = WALL_THICKNESS / 2
    out = []
    for key, spans in sorted(lines.items()):
        along, c = key[0], exact[key]
        spans.sort()
        merged = [spans[0][:]]
        for a, b in spans[1:]:
            if a <= merged[-1][1] + _EPS:
                merged[-1][1] = max(merged[-1][1], b)
            else:
                merged.append([a, b])
        cuts = sorted(
            (d.centre[0] if along == "x" else d.centre[1])
            for d in doors
            if d.along == along and abs((d.centre[1] if along == "x" else d.centre[0]) - c) < 1e-6
        )
        for a, b in merged:
            # Pieces end at junctions (extended by half a thickness to fill corners) or at door jambs (exact).
            ends = [a - half_t]
            for u in (u for u in cuts if a < u < b):
                ends += [u - width / 2, u + width / 2]
            ends.append(b + half_t)
            for s, e in zip(ends[0::2], ends[1::2], strict=True):
                if e - s > _EPS:
                    mid, half = (s + e) / 2, (e - s) / 2
                    out.append(WallBox((mid, c), (half, half_t)) if along == "x" else WallBox((c, mid), (half_t, half)))
    return out


def _kinds(rng: np.random.Generator, rects: list[Bounds]) -> list[str]:
    """Room kinds: the largest is the living room, the smallest (of three or more) the bathroom, one long thin
    room a hallway, the rest kitchen, bedroom, then a shuffled mix."""
    areas = np.array([(r[2] - r[0]) * (r[3] - r[1]) for r in rects])
    order = list(np.argsort(-areas, kind="stable"))
    kinds: list[str | None] = [None] * len(rects)
    kinds[order[0]] = "living room"
    if len(rects) >= 3:
        kinds[order[-1]] = "bathroom"
    for i in order[1:]:
        w, h = rects[i][2] - rects[i][0], rects[i][3] - rects[i][1]
        if kinds[i] is None and max(w, h) / min(w, h) >= 2.2 and "hallway" not in kinds:
            kinds[i] = "hallway"
    pool = ["kitchen", "bedroom", *rng.permutation(["office", "dining room", "bedroom", "office"]), "bedroom"]
    rest = [i for i in rng.permutation(len(rects)) if kinds[i] is None]
    for i, kind in zip(rest, pool, strict=False):
        kinds[i] = str(kind)
    return [k or "bedroom" for k in kinds]


def generate_layout(rng: np.random.Generator, size: tuple[float, float], n_rooms: int, door_width: float) -> Layout:
    """A connected floor plan of ``n_rooms`` rooms in a ``size`` (width, depth) [m] apartment; one room is a
    studio (four walls, no doorway).

    Retries the partition until every room can be reached through doorways of ``door_width`` [m]; when the
    apartment is too small for ``n_rooms`` rooms of ``MIN_ROOM_SIDE``, it keeps the most rooms it managed.

    Raises:
        ValueError: when no connected plan with at least two rooms exists for these dimensions.
    """
    w, d = float(size[0]), float(size[1])
    box = (-w / 2, -d / 2, w / 2, d / 2)
    corner = (box[0], box[1])
    if n_rooms == 1:
        return _assemble(rng, [box], [], (w, d), door_width)
    for target in range(n_rooms, 1, -1):
        for _ in range(30):
            rects = _split(rng, box, target, corner)
            if rects is None:
                continue
            rects.sort(key=lambda r: (round(r[1], 6), round(r[0], 6)))  # rows bottom-up, then left to right
            found = _doors(rng, _adjacency(rects, door_width), len(rects), door_width, corner)
            if found is not None:
                return _assemble(rng, rects, found, (w, d), door_width)
    raise ValueError(f"no connected plan of >= 2 rooms with {door_width} m doors fits a {w} x {d} m apartment")


def _assemble(
    rng: np.random.Generator, rects: list[Bounds], found: list, size: tuple[float, float], dw: float
) -> Layout:
    """Name the rooms (kind, then "kind 2" for repeats) and build the doors and wall pieces."""
    kinds = _kinds(rng, rects)
    seen: dict[str, int] = {}
    names = []
    for k in kinds:
        seen[k] = seen.get(k, 0) + 1
        names.append(k if seen[k] == 1 else f"{k} {seen[k]}")
    rooms = tuple(Room(n, k, tuple(float(v) for v in r)) for n, k, r in zip(names, kinds, rects, strict=True))
    doors = [Door((float(c[0]), float(c[1])), along, dw, (names[i], names[j])) for i, j, along, c in found]
    return Layout(size, rooms, tuple(doors), tuple(_walls(rects, doors, dw)))
