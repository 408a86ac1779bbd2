"""The city district's config section (``type: outdoor``)."""

from __future__ import annotations

from typing import Literal

from pydantic import Field, model_validator

from lab.config.fields import Seed, bounded, check_grid
from lab.config.strict import Section


class OutdoorSceneConfig(Section):
    """A procedurally generated city district to fly in (``scenes.outdoor``)."""

    type: Literal["outdoor"] = "outdoor"
    seed: Seed | None = Field(None, description="scene seed; null: a new district per episode")
    size: bounded(20.0, 500.0) = Field(100.0, description="side of the square district [m]")
    blocks: int = Field(4, ge=1, le=10, description="city blocks per side")
    street_width: float = Field(12.0, ge=4.0, le=40.0, description="[m]")
    building_height: tuple[bounded(1.0, 200.0), bounded(1.0, 200.0)] = Field((6.0, 30.0), description="min, max [m]")
    trees: int = Field(40, ge=0, le=500)
    landmarks: int = Field(4, ge=0, le=20, description="distinctly coloured named structures (towers, domes)")
    ceiling: bounded(3.0, 200.0) = Field(40.0, description="highest altitude flown and planned [m]")
    resolution: float = Field(0.5, gt=0.05, le=2.0, description="occupancy grid cell [m]")
    renderer: Literal["tiny", "egl"] = "tiny"

    @model_validator(mode="after")
    def _shape(self) -> OutdoorSceneConfig:
        check_grid(self.size, self.size, self.resolution)
        if self.building_height[1] < self.building_height[0]:
            raise ValueError(f"building_height: max {self.building_height[1]} is below min {self.building_height[0]}")
        return self
