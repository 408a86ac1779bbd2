"""Generating a district from an rng: which block is what, its buildings, the landmarks, the street trees.

Pure numpy. The rng is drawn in a fixed order (block kinds, buildings block by block, landmarks, trees), so a
seed fixes everything. Buildings fill the part of a block inside its sidewalk and setback; landmarks stand
alone on plazas; trees line sidewalks and fill parks, never overlapping a building, a landmark or each other,
and never reaching more than ``OVERHANG`` [m] over a street.
"""

from __future__ import annotations

import math

import numpy as np

from scenes.indoor.furniture import DARK, FOLIAGE, PALETTE, Part
from scenes.outdoor.config import OutdoorSceneConfig
from scenes.outdoor.landmarks import LANDMARKS
from scenes.outdoor.plan import SETBACK, SIDEWALK, Area, Bounds, District, Piece, block_grid, recentre

MIN_SIDE = 3.0  # [m] shortest building side
GAP = 1.0  # [m] at least, between buildings of a block
CANOPY = (0.9, 1.3)  # [m] tree canopy radius range (a 2 m sidewalk holds the widest)
OVERHANG = 0.0  # [m] a canopy may reach over the street (none: streets stay open up to the kerb)
TREE_CLEARANCE = 0.1  # [m] between a canopy and a building or landmark footprint
TRUNK_RGBA = PALETTE["brown"]
ROOF_RGBA = DARK


def _split(rng: np.random.Generator, rect: Bounds, n: int, min_side: float) -> list[Bounds]:
    """``rect`` cut into up to ``n`` lots, each side at least ``min_side`` [m] (fewer lots when it cannot)."""
    x0, y0, x1, y1 = rect
    if n <= 1:
        return [rect]
    axis = 0 if (x1 - x0) >= (y1 - y0) else 1
    lo, hi = (x0, x1) if axis == 0 else (y0, y1)
    if hi - lo < 2 * min_side:
        return [rect]
    cut = rng.uniform(max(lo + min_side, lo + 0.35 * (hi - lo)), min(hi - min_side, lo + 0.65 * (hi - lo)))
    a, b = ((x0, y0, cut, y1), (cut, y0, x1, y1)) if axis == 0 else ((x0, y0, x1, cut), (x0, cut, x1, y1))
    return _split(rng, a, n // 2, min_side) + _split(rng, b, n - n // 2, min_side)


def _buildings(rng: np.random.Generator, area: Area, cfg: OutdoorSceneConfig, first: int) -> list[Piece]:
    """1 to 4 boxes inside the block's setback, each shrunk at random within its lot."""
    lots = _split(rng, area.inset(SIDEWALK + SETBACK), int(rng.integers(1, 5)), MIN_SIDE + GAP)
    out = []
    for x0, y0, x1, y1 in lots:
        hx = 0.5 * max((x1 - x0 - GAP) * rng.uniform(0.75, 1.0), MIN_SIDE)
        hy = 0.5 * max((y1 - y0 - GAP) * rng.uniform(0.75, 1.0), MIN_SIDE)
        cx = rng.uniform(x0 + GAP / 2 + hx, max(x1 - GAP / 2 - hx, x0 + GAP / 2 + hx))
        cy = rng.uniform(y0 + GAP / 2 + hy, max(y1 - GAP / 2 - hy, y0 + GAP / 2 + hy))
        hz = 0.5 * rng.uniform(*cfg.building_height)
        color = str(rng.choice(list(PALETTE)))
        roof = min(0.3, hz)  # a dark slab on top: roofs read as roofs from above
        parts = (
            Part("box", (0.0, 0.0, -roof / 2), (hx, hy, hz - roof / 2)),
            Part("box", (0.0, 0.0, hz - roof / 2), (hx - 0.2, hy - 0.2, roof / 2), rgba=ROOF_RGBA),
        )
        out.append(
            Piece(f"building_{first + len(out)}", "building", color, area.name, (cx, cy), 0.0, (hx, hy, hz), parts)
        )
    return out


def _landmarks(rng: np.random.Generator, plazas: list[Area], count: int) -> list[Piece]:
    """``count`` landmarks, dealt round-robin to the plazas, each on its own lot; kinds in catalogue order,
    a kind's second copy in the first colour not yet used for it."""
    dealt: list[list[int]] = [list(range(k, count, len(plazas))) for k in range(len(plazas))]
    used: dict[str, set[str]] = {}
    out: list[Piece] = []
    for area, ks in zip(plazas, dealt, strict=True):
        lots = _split(rng, area.inset(SIDEWALK), len(ks), 1.0)
        lots += [lots[-1]] * (len(ks) - len(lots))  # only when a tiny plaza cannot be split
        for k, (x0, y0, x1, y1) in zip(ks, lots, strict=False):
            kind = LANDMARKS[k % len(LANDMARKS)]
            taken = used.setdefault(kind.category, set())
            color = next(c for c in (kind.color, *PALETTE) if c not in taken or len(taken) >= len(PALETTE))
            taken.add(color)
            half = min(x1 - x0, y1 - y0) / 2
            yaw = float(rng.integers(4)) * math.pi / 2  # square to the streets, facing any of them
            offset, ext, parts = recentre(kind.build(rng, half))
            c, s = math.cos(yaw), math.sin(yaw)
            cx = (x0 + x1) / 2 + c * offset[0] - s * offset[1]
            cy = (y0 + y1) / 2 + s * offset[0] + c * offset[1]
            out.append(
                Piece(
                    f"{kind.category.replace(' ', '_')}_{k}", kind.category, color, area.name, (cx, cy), yaw, ext, parts
                )
            )
    return out


def _tree_spot(rng: np.random.Generator, areas: list[Area], parks: list[Area], r: float) -> tuple[Area, float, float]:
    """A candidate trunk position: in a park (a third of the time, when there are parks) or on a sidewalk."""
    if parks and rng.uniform() < 1 / 3:
        area = parks[int(rng.integers(len(parks)))]
        x0, y0, x1, y1 = area.inset(r)
        return area, rng.uniform(x0, x1), rng.uniform(y0, y1)
    area = areas[int(rng.integers(len(areas)))]
    x0, y0, x1, y1 = area.bounds
    inset = max(SIDEWALK / 2, r - OVERHANG)
    side, t = int(rng.integers(4)), rng.uniform()
    along_x, along_y = x0 + r + t * (x1 - x0 - 2 * r), y0 + r + t * (y1 - y0 - 2 * r)
    spots = ((along_x, y0 + inset), (along_x, y1 - inset), (x0 + inset, along_y), (x1 - inset, along_y))
    return area, *spots[side]


def _trees(
    rng: np.random.Generator, areas: list[Area], parks: list[Area], count: int, avoid: list[Piece]
) -> list[Piece]:
    """Up to ``count`` trees by rejection sampling (fewer where the blocks are too crowded)."""
    out: list[Piece] = []
    for _ in range(30 * count):
        if len(out) == count:
            break
        r = rng.uniform(*CANOPY)
        area, x, y = _tree_spot(rng, areas, parks, r)
        trunk = rng.uniform(2.0, 3.5)
        if any(p.distance((x, y)) < r + TREE_CLEARANCE for p in avoid) or any(
            math.hypot(x - t.centre[0], y - t.centre[1]) < 0.9 * (r + t.half[0]) for t in out
        ):
            continue
        top = trunk + 1.8 * r
        parts = [
            Part("cylinder", (0.0, 0.0, (trunk + 0.4 * r) / 2), radius=0.22, length=trunk + 0.4 * r, rgba=TRUNK_RGBA),
            Part("sphere", (0.0, 0.0, trunk + 0.8 * r), radius=r, rgba=FOLIAGE),
        ]
        _, _, moved = recentre(parts)
        out.append(Piece(f"tree_{len(out)}", "tree", "green", area.name, (x, y), 0.0, (r, r, top / 2), moved))
    return out


def generate_district(rng: np.random.Generator, cfg: OutdoorSceneConfig) -> District:
    """The district of ``cfg`` drawn from ``rng`` (see the module docstring for the order of draws)."""
    bounds = block_grid(cfg.size, cfg.blocks, cfg.street_width)
    nb = len(bounds)
    n_plaza = min(cfg.landmarks, nb)
    n_park = max(1, (nb - n_plaza) // 8) if nb - n_plaza >= 3 else 0
    order = rng.permutation(nb)
    kinds = ["block"] * nb
    for k in order[:n_plaza]:
        kinds[k] = "plaza"
    for k in order[n_plaza : n_plaza + n_park]:
        kinds[k] = "park"
    areas = [
        Area(f"{kind} {k % cfg.blocks + 1}-{k // cfg.blocks + 1}", kind, b)
        for k, (kind, b) in enumerate(zip(kinds, bounds, strict=True))
    ]
    pieces: list[Piece] = []
    for area in areas:
        if area.kind == "block":
            pieces += _buildings(rng, area, cfg, len(pieces))
    plazas = [areas[k] for k in order[:n_plaza]]
    pieces += _landmarks(rng, plazas, cfg.landmarks) if plazas else []
    parks = [a for a in areas if a.kind == "park"]
    pieces += _trees(rng, areas, parks, cfg.trees, list(pieces))
    return District(cfg.size, cfg.street_width, tuple(areas), tuple(pieces))
