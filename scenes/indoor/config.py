"""The apartment scene's config section (``type: indoor``)."""

from __future__ import annotations

from typing import Literal

from pydantic import Field, model_validator

from lab.config.fields import Seed, bounded, check_grid
from lab.config.strict import Section


class IndoorSceneConfig(Section):
    """A procedurally generated apartment (``scenes.indoor``)."""

    type: Literal["indoor"] = "indoor"
    seed: Seed | None = Field(None, description="scene seed; null: a new apartment per episode")
    rooms: int = Field(4, ge=1, le=8, description="number of rooms (1: a studio)")
    size: tuple[bounded(3.0, 40.0), bounded(3.0, 40.0)] = Field((9.0, 7.0), description="apartment width, depth [m]")
    furniture_per_room: int = Field(3, ge=0, le=8)
    door_width: float = Field(1.0, ge=0.7, le=2.0, description="doorway width [m]")
    wall_height: bounded(1.0, 10.0) = Field(2.5, description="[m]")
    resolution: float = Field(0.05, gt=0.01, le=0.2, description="occupancy grid cell [m]")
    renderer: Literal["tiny", "egl"] = Field("tiny", description="TinyRenderer (CPU) or the EGL plugin (GPU)")

    @model_validator(mode="after")
    def _grid(self) -> IndoorSceneConfig:
        check_grid(*self.size, self.resolution)
        return self
