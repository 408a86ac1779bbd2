"""The indoor scene class (the package docstring describes its world)."""

from __future__ import annotations

import numpy as np

from lab.types import OccupancyGrid, SceneObject
from scenes.indoor.build import FLOOR_RGBA, build_furniture, build_walls
from scenes.indoor.config import IndoorSceneConfig
from scenes.indoor.layout import Door, Layout, Room, generate_layout
from scenes.indoor.occupancy import layout_occupancy, pad_for, rect_window, room_masks
from scenes.indoor.placement import place_furniture
from scenes.indoor.query import parse
from scenes.world import GeneratedScene, add_floor

__all__ = ["Door", "IndoorScene", "Layout", "Room"]


def _height_map(walls: OccupancyGrid, objects: tuple[SceneObject, ...], wall_height: float) -> np.ndarray:
    """Wall height over walls and outside, each piece's top (centre z + half height) over its footprint [m]."""
    hm = walls.occupied * np.float32(wall_height)
    for o in objects:
        window, mask = rect_window(walls, o.position[:2], o.half_extents[:2], o.yaw, pad_for(walls.resolution))
        top = np.float32(o.position[2] + o.half_extents[2])
        hm[window] = np.where(mask, np.maximum(hm[window], top), hm[window])
    return hm


class IndoorScene(GeneratedScene):
    """An apartment of ``cfg.rooms`` rooms (fewer only when ``cfg.size`` cannot hold that many rooms of 2.2 m)
    with ``cfg.furniture_per_room`` pieces each (fewer where a piece would block a path; see
    :mod:`scenes.indoor.placement`).

    Attributes:
        layout: the floor plan (rooms, doors, wall pieces).
        rooms: the rooms, bottom row first, left to right.
        doors: the doorways.
        objects: the furniture as scene objects.
        occupancy: walls, outside and furniture footprints at ``cfg.resolution`` [m].
        height_map: per occupancy cell, the wall height over walls and outside, a piece's top over its
            footprint, 0 on open floor [m]; ``ceiling`` is the wall height.
        wall_ids: the PyBullet bodies holding the walls (16 pieces per body).
    """

    def _build(self, cfg: IndoorSceneConfig, rng: np.random.Generator) -> None:
        """Plan, furnish, rasterise, then create the bodies (in that order, so the rng stream is fixed)."""
        self.layout: Layout = generate_layout(rng, cfg.size, cfg.rooms, cfg.door_width)
        self.rooms: tuple[Room, ...] = self.layout.rooms
        self.doors: tuple[Door, ...] = self.layout.doors
        walls = layout_occupancy(self.layout, cfg.resolution)
        placements, occupied = place_furniture(rng, self.layout, walls, cfg.furniture_per_room)
        occupied.setflags(write=False)
        self.occupancy = OccupancyGrid(occupied, walls.origin, cfg.resolution)
        half = max(cfg.size) / 2 + 1.0
        self.floor_id = add_floor(self.client, half, FLOOR_RGBA)
        self.wall_ids: tuple[int, ...] = build_walls(self.client, self.layout, cfg.wall_height)
        self.objects: tuple[SceneObject, ...] = build_furniture(self.client, placements)
        self.ceiling = cfg.wall_height  # rooms have ceilings: nothing flies above the walls
        self.height_map = _height_map(walls, self.objects, cfg.wall_height)

    def room_at(self, xy: np.ndarray) -> Room | None:
        """The room whose bounds (to the wall centre lines) contain ``xy`` [m], or None outside the apartment."""
        return next((r for r in self.rooms if r.contains(np.asarray(xy, dtype=float))), None)

    def find_objects(self, query: str) -> list[SceneObject]:
        """Objects a phrase names, case-insensitively, with plurals and synonyms: "red chair", "Couches",
        "potted plant", "tv". A colour alone ("the red one") matches every object of that colour; a phrase naming
        an unknown thing ("purple unicorn") or nothing matches none."""
        color, category, rest = parse(query)
        if category is None and (color is None or rest):
            return []
        return [
            o
            for o in self.objects
            if (category is None or o.category == category) and (color is None or o.color == color)
        ]

    def labels(self) -> list[str]:
        """Distinct "colour category" labels of the scene's objects, sorted."""
        return sorted({o.label for o in self.objects})

    def _allowed_cells(self, radius: float) -> np.ndarray:
        """Room interiors (doorways join them; outside cells are occupied, so nothing leaves the apartment)."""
        return np.logical_or.reduce(room_masks(self.layout, self.occupancy))
