"""Named axis-aligned regions of a scene (rooms, city blocks). Pure python: no simulator."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

Bounds = tuple[float, float, float, float]  # (xmin, ymin, xmax, ymax) [m]


@dataclass(frozen=True)
class Region:
    """A region: ``name`` unique in its scene, ``kind`` ("bedroom", "park") and ``bounds`` [m]."""

    name: str
    kind: str
    bounds: Bounds

    @property
    def centre(self) -> tuple[float, float]:
        x0, y0, x1, y1 = self.bounds
        return ((x0 + x1) / 2, (y0 + y1) / 2)

    def contains(self, xy: np.ndarray) -> bool:
        """True when ``xy`` [m] lies within the bounds (boundary included)."""
        x0, y0, x1, y1 = self.bounds
        return bool(x0 <= xy[0] <= x1 and y0 <= xy[1] <= y1)
