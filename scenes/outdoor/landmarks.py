"""Landmarks: distinctive named structures an instruction can refer to ("fly to the red tower").

Each entry builds its parts in a ground frame (z = 0 the ground, x and y about the lot centre) to fit a square
lot of half side ``half`` [m]; parts without a colour take the landmark's. Heights are drawn from the rng so no
two districts look alike, but each kind keeps its silhouette: a tower is tall and thin, a dome low and round.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import NamedTuple

import numpy as np

from scenes.indoor.furniture import DARK, METAL, Part

Builder = Callable[[np.random.Generator, float], list[Part]]


def _box(x: float, y: float, z0: float, z1: float, hx: float, hy: float, rgba: tuple | None = None) -> Part:
    """A box of half extents (hx, hy) [m] centred at (x, y) from height ``z0`` to ``z1`` [m]."""
    return Part("box", (x, y, (z0 + z1) / 2), (hx, hy, (z1 - z0) / 2), rgba=rgba)


def _cyl(x: float, y: float, z0: float, z1: float, r: float, rgba: tuple | None = None) -> Part:
    return Part("cylinder", (x, y, (z0 + z1) / 2), radius=r, length=z1 - z0, rgba=rgba)


def _tower(rng: np.random.Generator, half: float) -> list[Part]:
    h, s = rng.uniform(35.0, 40.0), min(rng.uniform(1.8, 2.5), half)
    return [
        _box(0, 0, 0, h - 2.0, s, s),
        _box(0, 0, h - 2.0, h - 0.6, 0.8 * s, 0.8 * s, DARK),
        _cyl(0, 0, h - 0.6, h, 0.4),
    ]


def _dome(rng: np.random.Generator, half: float) -> list[Part]:
    r = min(rng.uniform(5.0, 7.0), half - 0.3)
    drum = rng.uniform(0.4, 0.8) * r
    return [_cyl(0, 0, 0, drum, r), Part("sphere", (0, 0, drum), radius=r)]


def _water_tower(rng: np.random.Generator, half: float) -> list[Part]:
    legs, r = rng.uniform(14.0, 18.0), min(rng.uniform(2.5, 3.2), half - 0.3)
    a = 0.6 * r
    feet = [_box(sx * a, sy * a, 0, legs, 0.2, 0.2, METAL) for sx in (-1, 1) for sy in (-1, 1)]
    return [*feet, _cyl(0, 0, legs, legs + 5.0, r), _cyl(0, 0, legs + 5.0, legs + 5.6, 0.5 * r, DARK)]


def _crane(rng: np.random.Generator, half: float) -> list[Part]:
    mast = rng.uniform(24.0, 30.0)
    x_mast, x_tip = -half + 2.5, half - 0.5  # the jib stays over the lot, so the street below stays open
    return [
        _box(x_mast, 0, 0, mast, 0.6, 0.6),
        _box((x_mast - 3.0 + x_tip) / 2, 0, mast, mast + 0.8, (x_tip - x_mast + 3.0) / 2, 0.4),
        _box(x_mast - 2.2, 0, mast - 1.2, mast, 0.7, 0.6, METAL),  # counterweight
        _box(x_mast + 0.9, 0, mast - 1.6, mast, 0.4, 0.5, DARK),  # cab
        _box(x_mast, 0, mast + 0.8, mast + 3.0, 0.3, 0.3),
    ]


def _chimney(rng: np.random.Generator, half: float) -> list[Part]:
    h, r = rng.uniform(26.0, 32.0), min(rng.uniform(1.2, 1.8), half - 0.3)
    return [_cyl(0, 0, 0, h, r), _cyl(0, 0, h - 3.0, h - 1.5, r + 0.15, DARK)]


def _obelisk(rng: np.random.Generator, half: float) -> list[Part]:
    h = rng.uniform(16.0, 22.0)
    return [_box(0, 0, 0, 1.0, 2.0, 2.0, METAL), _box(0, 0, 1.0, h, 0.8, 0.8), _box(0, 0, h, h + 0.8, 0.5, 0.5)]


def _arch(rng: np.random.Generator, half: float) -> list[Part]:
    h, w = rng.uniform(9.0, 12.0), min(4.0, half - 1.2)
    return [_box(0, s * w, 0, h, 1.0, 1.0) for s in (-1, 1)] + [_box(0, 0, h, h + 1.8, 1.0, w + 1.0)]


def _statue(rng: np.random.Generator, half: float) -> list[Part]:
    h = rng.uniform(6.0, 8.0)
    return [
        _box(0, 0, 0, 2.0, 1.6, 1.6, METAL),
        _cyl(0, 0, 2.0, 2.0 + 0.7 * h, 0.7),
        Part("sphere", (0, 0, 2.6 + 0.7 * h), radius=0.6),
    ]


class Kind(NamedTuple):
    """A landmark kind: its category, the colour it is known by, and how it is built."""

    category: str
    color: str
    build: Builder


# In the order a district adds them: the first four are the ones a default district (4 landmarks) holds.
LANDMARKS: tuple[Kind, ...] = (
    Kind("tower", "red", _tower),
    Kind("dome", "white", _dome),
    Kind("water tower", "blue", _water_tower),
    Kind("crane", "yellow", _crane),
    Kind("chimney", "orange", _chimney),
    Kind("obelisk", "black", _obelisk),
    Kind("arch", "purple", _arch),
    Kind("statue", "green", _statue),
)
