"""The empty floor's config section (``type: empty``)."""

from __future__ import annotations

from typing import Literal

from pydantic import Field, model_validator

from lab.config.fields import Seed, bounded, check_grid
from lab.config.strict import Section


class EmptySceneConfig(Section):
    """A flat floor with no obstacles, for controller tests (``scenes.empty``)."""

    type: Literal["empty"] = "empty"
    seed: Seed | None = None
    size: bounded(2.0, 100.0) = Field(20.0, description="side of the square floor [m]")
    resolution: float = Field(0.05, gt=0.01, le=0.5)
    renderer: Literal["tiny", "egl"] = "tiny"

    @model_validator(mode="after")
    def _grid(self) -> EmptySceneConfig:
        check_grid(self.size, self.size, self.resolution)
        return self
