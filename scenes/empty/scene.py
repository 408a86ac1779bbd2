"""A flat, empty floor: the world controller-tracking tests run in."""

from __future__ import annotations

import numpy as np

from lab.types import OccupancyGrid
from scenes.empty.config import EmptySceneConfig
from scenes.world import PyBulletScene, add_floor


class EmptyScene(PyBulletScene):
    """A ``size`` x ``size`` m floor centred on the origin, bordered by nothing."""

    def __init__(self, cfg: EmptySceneConfig, seed: int, episode: int = 0) -> None:
        super().__init__(seed, use_egl=cfg.renderer == "egl")
        half = cfg.size / 2
        self.floor_id = add_floor(self.client, half, (0.75, 0.75, 0.72, 1.0))
        n = round(cfg.size / cfg.resolution)
        self.occupancy = OccupancyGrid(np.zeros((n, n), dtype=bool), (-half, -half), cfg.resolution)
        # No obstacles: clearance is the distance to the floor's edge.
        xs, ys = self.occupancy.cell_centres()
        self._clearance = np.minimum(half - np.abs(xs), half - np.abs(ys))
