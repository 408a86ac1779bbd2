"""The furniture catalogue: categories, sizes, colours, and how each piece is made of primitives.

Pure python (no simulator). Every piece is described in its own frame: origin at the centre of its bounding
box, +x its front (the side that faces the room), y across, z up; a piece of half extents ``(hx, hy, hz)``
spans ``[-hx, hx] x [-hy, hy] x [-hz, hz]`` and stands on the floor at ``z = -hz``. ``scenes.indoor.build``
turns the parts into ONE PyBullet multibody per piece (a compound of boxes, cylinders and spheres), which keeps
the body count, and so the render and contact cost, small.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

RGBA = tuple[float, float, float, float]

# Named colours instructions can use ("the red chair"); saturated enough to tell apart at 128 x 128 px.
PALETTE: dict[str, RGBA] = {
    "red": (0.85, 0.12, 0.12, 1.0),
    "green": (0.15, 0.65, 0.2, 1.0),
    "blue": (0.12, 0.3, 0.85, 1.0),
    "yellow": (0.95, 0.85, 0.1, 1.0),
    "orange": (0.98, 0.5, 0.05, 1.0),
    "purple": (0.55, 0.2, 0.7, 1.0),
    "white": (0.97, 0.97, 0.97, 1.0),
    "black": (0.08, 0.08, 0.08, 1.0),
    "brown": (0.5, 0.3, 0.12, 1.0),
    "grey": (0.5, 0.5, 0.5, 1.0),
}
FOLIAGE: RGBA = (0.13, 0.45, 0.15, 1.0)
LINEN: RGBA = (0.93, 0.92, 0.88, 1.0)
DARK: RGBA = (0.12, 0.12, 0.12, 1.0)
METAL: RGBA = (0.62, 0.62, 0.65, 1.0)


@dataclass(frozen=True)
class Part:
    """One primitive of a piece: ``shape`` "box" (``half`` extents [m]), "cylinder" (``radius`` [m], ``length``
    [m] along z) or "sphere" (``radius``); ``pos`` is its centre [m] in the piece frame; ``rgba`` None takes
    the piece's colour."""

    shape: str
    pos: tuple[float, float, float]
    half: tuple[float, float, float] = (0.0, 0.0, 0.0)
    radius: float = 0.0
    length: float = 0.0
    rgba: RGBA | None = None


Builder = Callable[[float, float, float], list[Part]]


@dataclass(frozen=True)
class Category:
    """A kind of furniture: ``size`` (depth along x, width along y, height) [m]; ``placement`` "wall" (back
    against a wall, facing the room), "free" (free-standing, any yaw) or "any"; ``build`` makes its parts from
    its half extents."""

    name: str
    size: tuple[float, float, float]
    placement: str
    build: Builder


def _box(hz: float, x: float, y: float, z0: float, z1: float, hx: float, hy: float, rgba: RGBA | None = None) -> Part:
    """A box of half extents (hx, hy) [m] centred at (x, y), from height ``z0`` to ``z1`` [m] above the floor."""
    return Part("box", (x, y, (z0 + z1) / 2 - hz), (hx, hy, (z1 - z0) / 2), rgba=rgba)


def _cyl(hz: float, x: float, y: float, z0: float, z1: float, r: float, rgba: RGBA | None = None) -> Part:
    return Part("cylinder", (x, y, (z0 + z1) / 2 - hz), radius=r, length=z1 - z0, rgba=rgba)


def _chair(hx: float, hy: float, hz: float) -> list[Part]:
    top, seat = 2 * hz, 0.5 * hz  # seat at about 0.46 m on a 0.9 m chair
    legs = [_box(hz, sx * (hx - 0.025), sy * (hy - 0.025), 0, seat, 0.02, 0.02) for sx in (-1, 1) for sy in (-1, 1)]
    return [_box(hz, 0, 0, seat, seat + 0.05, hx, hy), _box(hz, -hx + 0.025, 0, seat + 0.05, top, 0.025, hy), *legs]


def _table(hx: float, hy: float, hz: float) -> list[Part]:
    top = 2 * hz
    legs = [_box(hz, sx * (hx - 0.06), sy * (hy - 0.06), 0, top - 0.04, 0.03, 0.03) for sx in (-1, 1) for sy in (-1, 1)]
    return [_box(hz, 0, 0, top - 0.04, top, hx, hy), *legs]


def _desk(hx: float, hy: float, hz: float) -> list[Part]:
    top = 2 * hz
    sides = [_box(hz, 0, s * (hy - 0.02), 0, top - 0.04, hx - 0.02, 0.02) for s in (-1, 1)]
    return [_box(hz, 0, 0, top - 0.04, top, hx, hy), *sides, _box(hz, -hx + 0.04, 0, 0.3, top - 0.04, 0.02, hy - 0.04)]


def _sofa(hx: float, hy: float, hz: float) -> list[Part]:
    top, back, arm = 2 * hz, 0.1, 0.08  # back and arm half thicknesses [m]
    feet = [_box(hz, sx * (hx - 0.06), sy * (hy - 0.06), 0, 0.08, 0.03, 0.03, DARK) for sx in (-1, 1) for sy in (-1, 1)]
    return [
        _box(hz, back, 0, 0.08, 0.45, hx - back, hy - 2 * arm),
        _box(hz, -hx + back, 0, 0.08, top, back, hy),
        *(_box(hz, back, s * (hy - arm), 0.08, 0.62, hx - back, arm) for s in (-1, 1)),
        *feet,
    ]


def _bed(hx: float, hy: float, hz: float) -> list[Part]:
    top = 2 * hz
    return [
        _box(hz, 0.02, 0, 0, 0.35, hx - 0.02, hy),
        _box(hz, -hx + 0.02, 0, 0, top, 0.02, hy),
        _box(hz, 0.04, 0, 0.35, 0.55, hx - 0.08, hy - 0.04, LINEN),
        _box(hz, -hx + 0.3, 0, 0.55, 0.65, 0.15, hy - 0.2, LINEN),
        _box(hz, 0.3, 0, 0.55, 0.6, hx - 0.3, hy - 0.02),  # blanket in the bed's colour
    ]


def _cabinet(hx: float, hy: float, hz: float) -> list[Part]:
    top = 2 * hz
    handles = [_box(hz, hx - 0.01, s * 0.06, 0.55 * top, 0.75 * top, 0.01, 0.015, METAL) for s in (-1, 1)]
    return [
        _box(hz, -0.01, 0, 0, 0.06, hx - 0.04, hy - 0.03, DARK),
        _box(hz, -0.01, 0, 0.06, top, hx - 0.01, hy),
        *handles,
    ]


def _bookshelf(hx: float, hy: float, hz: float) -> list[Part]:
    top, n = 2 * hz, 4
    parts = [
        _box(hz, -hx + 0.01, 0, 0, top, 0.01, hy),
        *(_box(hz, 0, s * (hy - 0.015), 0, top, hx, 0.015) for s in (-1, 1)),
    ]
    for k in range(n + 1):
        z = k * (top - 0.03) / n
        parts.append(_box(hz, 0, 0, z, z + 0.03, hx, hy - 0.03))
        if k < n:  # a row of books on each shelf, so it reads as a bookshelf and not a cabinet
            parts.append(_box(hz, -0.02, -0.1 * hy, z + 0.03, z + 0.28, hx - 0.04, 0.6 * hy, LINEN))
    return parts


def _plant(hx: float, hy: float, hz: float) -> list[Part]:
    top, r = 2 * hz, min(hx, hy)
    return [_cyl(hz, 0, 0, 0, 0.35 * top, 0.65 * r), Part("sphere", (0, 0, hz - r), radius=r, rgba=FOLIAGE)]


def _lamp(hx: float, hy: float, hz: float) -> list[Part]:
    top, r = 2 * hz, min(hx, hy)
    return [
        _cyl(hz, 0, 0, 0, 0.04, 0.6 * r),
        _cyl(hz, 0, 0, 0.04, top - 0.3, 0.02, METAL),
        _cyl(hz, 0, 0, top - 0.35, top, r),
    ]


def _tv_stand(hx: float, hy: float, hz: float) -> list[Part]:
    top = 2 * hz
    return [
        _box(hz, 0, 0, 0, 0.5, hx, hy),
        _box(hz, -0.05, 0, 0.5, 0.56, 0.08, 0.15, DARK),
        _box(hz, -0.05, 0, 0.56, top, 0.03, 0.8 * hy, DARK),  # the screen
    ]


def _toilet(hx: float, hy: float, hz: float) -> list[Part]:
    top, r = 2 * hz, 0.9 * hy
    return [
        _box(hz, -hx + 0.1, 0, 0.4, top, 0.1, hy),
        _box(hz, -0.05, 0, 0, 0.38, 0.15, 0.6 * hy),
        _cyl(hz, hx - r, 0, 0.05, 0.42, r),
    ]


def _sink(hx: float, hy: float, hz: float) -> list[Part]:
    top = 2 * hz
    return [_cyl(hz, -0.3 * hx, 0, 0, top - 0.15, 0.08), _box(hz, 0, 0, top - 0.15, top, hx, hy)]


CATALOGUE: dict[str, Category] = {
    c.name: c
    for c in (
        Category("chair", (0.45, 0.45, 0.9), "free", _chair),
        Category("armchair", (0.8, 0.85, 0.85), "any", _sofa),
        Category("table", (0.8, 1.2, 0.75), "free", _table),
        Category("sofa", (0.9, 1.9, 0.85), "wall", _sofa),
        Category("bed", (2.0, 1.4, 0.9), "wall", _bed),
        Category("cabinet", (0.5, 0.9, 1.3), "wall", _cabinet),
        Category("bookshelf", (0.35, 0.9, 1.8), "wall", _bookshelf),
        Category("plant", (0.45, 0.45, 1.0), "any", _plant),
        Category("lamp", (0.4, 0.4, 1.6), "any", _lamp),
        Category("tv stand", (0.45, 1.4, 1.05), "wall", _tv_stand),
        Category("desk", (0.7, 1.2, 0.75), "wall", _desk),
        Category("toilet", (0.7, 0.4, 0.8), "wall", _toilet),
        Category("sink", (0.5, 0.6, 0.9), "wall", _sink),
    )
}

# What each kind of room holds; the first entry is its signature piece and is always placed first. Repeats
# (two chairs) are allowed by listing a category twice.
ROOM_FURNITURE: dict[str, tuple[str, ...]] = {
    "living room": ("sofa", "tv stand", "armchair", "table", "plant", "lamp", "bookshelf"),
    "kitchen": ("table", "chair", "cabinet", "sink", "plant", "chair"),
    "bedroom": ("bed", "cabinet", "lamp", "plant", "desk", "chair"),
    "bathroom": ("toilet", "sink", "cabinet", "plant"),
    "office": ("desk", "chair", "bookshelf", "plant", "lamp", "cabinet"),
    "dining room": ("table", "chair", "chair", "cabinet", "plant", "lamp"),
    "hallway": ("plant", "cabinet", "lamp", "bookshelf", "chair"),
}


def parts(category: str, half: tuple[float, float, float]) -> list[Part]:
    """The primitives of a ``category`` piece with bounding-box half extents ``half`` [m], in its own frame."""
    return CATALOGUE[category].build(*half)
