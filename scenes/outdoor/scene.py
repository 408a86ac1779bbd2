"""The outdoor scene class (the package docstring describes its world)."""

from __future__ import annotations

import numpy as np

from lab.types import SceneObject
from scenes.outdoor.build import build_ground, build_pieces
from scenes.outdoor.config import OutdoorSceneConfig
from scenes.outdoor.generate import generate_district
from scenes.outdoor.plan import Area, District, Piece
from scenes.outdoor.query import match
from scenes.outdoor.raster import area_masks, rasterise, street_mask
from scenes.world import GeneratedScene

__all__ = ["Area", "District", "OutdoorScene", "Piece"]


class OutdoorScene(GeneratedScene):
    """A city district of ``cfg.blocks`` squared blocks: building blocks of 1 to 4 buildings, a park, and
    plazas with ``cfg.landmarks`` landmarks; ``cfg.trees`` trees on sidewalks and in parks (fewer only where no
    spot is left; see :mod:`scenes.outdoor.generate`).

    Attributes:
        district: the generated plan (areas and pieces).
        rooms: the blocks (:class:`Area`: name, kind "block" / "park" / "plaza", bounds), row by row from the
            south-west.
        objects: buildings, landmarks and trees as scene objects; ``room`` holds the block's name.
        occupancy: footprints grown by 0.5 m, at ``cfg.resolution`` [m].
        height_map: top [m] of whatever stands on each cell (exact footprints), 0 on streets and open ground.
        ceiling: ``cfg.ceiling`` [m].
        streets: mask of the cells wholly on streets (their squares overlap no block).
    """

    def _build(self, cfg: OutdoorSceneConfig, rng: np.random.Generator) -> None:
        self.district: District = generate_district(rng, cfg)
        self.rooms: tuple[Area, ...] = self.district.areas
        self.occupancy, height_map = rasterise(self.district, cfg.resolution)
        self.ceiling = cfg.ceiling
        self.height_map = height_map
        self.streets = street_mask(self.district, self.occupancy)
        self.streets.setflags(write=False)
        self.floor_id = build_ground(self.client, self.district)
        self.objects: tuple[SceneObject, ...] = build_pieces(self.client, self.district)

    def area_at(self, xy: np.ndarray) -> Area | None:
        """The block whose kerb contains ``xy`` [m], or None on a street."""
        return next((a for a in self.rooms if a.contains(np.asarray(xy, dtype=float))), None)

    def find_objects(self, query: str) -> list[SceneObject]:
        """Objects a phrase names, case-insensitively, with plurals and synonyms: "red tower", "towers", "dome",
        "tall building", "skyscraper", "water tank", "the tallest building"; see :mod:`scenes.outdoor.query`."""
        return match(self.objects, query, self.cfg.building_height)

    def labels(self) -> list[str]:
        """Distinct "colour category" labels of the scene's objects, sorted."""
        return sorted({o.label for o in self.objects})

    def _allowed_cells(self, radius: float) -> np.ndarray:
        """Streets, parks and plazas, at least ``radius`` [m] inside the district (jitter included)."""
        masks = area_masks(self.district, self.occupancy)
        open_ground = self.streets | np.logical_or.reduce(
            [masks[a.name] for a in self.rooms if a.kind != "block"] or [np.zeros_like(self.streets)]
        )
        xs, ys = self.occupancy.cell_centres()
        x0, x1, y0, y1 = self.occupancy.extent
        edge = radius + 0.5 * self.occupancy.resolution  # jittered points stay inside, as is_free wants
        return open_ground & (xs >= x0 + edge) & (xs <= x1 - edge) & (ys >= y0 + edge) & (ys <= y1 - edge)
