"""Building one protocol case in PyBullet: the walled room, the case's furniture where the case puts it."""

from __future__ import annotations

import numpy as np

from lab.types import OccupancyGrid, SceneObject
from scenes.indoor.build import FLOOR_RGBA, build_furniture, build_walls
from scenes.indoor.layout import generate_layout
from scenes.indoor.occupancy import layout_occupancy, mark_rect
from scenes.indoor.placement import Placement
from scenes.indoor.scene import IndoorScene, _height_map
from scenes.protocol.cases import Case, CaseFile, load_cases
from scenes.protocol.config import ProtocolSceneConfig
from scenes.world import GeneratedScene, add_floor

DOOR_WIDTH = 1.0  # [m] unused by a one-room plan (it has no doorway); generate_layout's argument


def placements(case: Case) -> list[Placement]:
    """The case's furniture as indoor placements, named ``<category>_<n>`` in order (as an apartment names
    them), all in the one room."""
    out: list[Placement] = []
    for o in case.obstacles:
        n = sum(p.category == o.category for p in out)
        name = f"{o.category.replace(' ', '_')}_{n}"
        out.append(Placement(name, o.category, o.color, "living room", tuple(o.centre), float(o.yaw), tuple(o.half)))
    return out


class ProtocolScene(IndoorScene):
    """One case of a protocol case file (``scenes.protocol``): a one-room studio of the file's ``room`` size
    holding exactly the case's furniture.

    Attributes:
        case_file: the cases of the file. case: the one this scene holds. case_index: its index.
    """

    def __init__(
        self, cfg: ProtocolSceneConfig, seed: int, episode: int = 0, case_file: CaseFile | None = None
    ) -> None:
        """``case_file`` given (the generator's cases, not yet written) is used instead of ``cfg.cases``."""
        self.case_file: CaseFile = case_file if case_file is not None else load_cases(cfg.cases)
        n = len(self.case_file.cases)
        self.case_index = cfg.case % n if cfg.case is not None else episode % n
        self.case: Case = self.case_file.cases[self.case_index]
        # the case fixes everything; its own seed (not the episode's) feeds what the build still draws
        GeneratedScene.__init__(self, cfg, self.case.seed if cfg.seed is None else cfg.seed)

    def _build(self, cfg: ProtocolSceneConfig, rng: np.random.Generator) -> None:
        size = self.case_file.room
        self.layout = generate_layout(rng, size, 1, DOOR_WIDTH)
        self.rooms = self.layout.rooms
        self.doors = self.layout.doors
        walls = layout_occupancy(self.layout, cfg.resolution)
        pieces = placements(self.case)
        occupied = walls.occupied.copy()
        for pl in pieces:
            mark_rect(occupied, walls, *pl.rect)
        occupied.setflags(write=False)
        self.occupancy = OccupancyGrid(occupied, walls.origin, cfg.resolution)
        self.floor_id = add_floor(self.client, max(size) / 2 + 1.0, FLOOR_RGBA)
        self.wall_ids = build_walls(self.client, self.layout, cfg.wall_height)
        self.objects: tuple[SceneObject, ...] = build_furniture(self.client, pieces)
        self.ceiling = cfg.wall_height
        self.height_map = _height_map(walls, self.objects, cfg.wall_height)
