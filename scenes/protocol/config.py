"""The protocol scene's config section (``type: protocol``)."""

from __future__ import annotations

from typing import Literal

from pydantic import Field, field_validator

from lab.config.fields import Seed
from lab.config.strict import Section


class ProtocolSceneConfig(Section):
    """One case of a protocol case file per episode (``scenes.protocol``): episode ``i`` runs case ``i`` modulo
    the number of cases, or always ``case`` when set."""

    type: Literal["protocol"] = "protocol"
    cases: str = Field(
        "vln",
        min_length=1,
        description="case file: a shipped set (vln, search, tracking: experiments/protocol/cases/) or a path",
    )
    case: int | None = Field(None, ge=0, le=100_000, description="run this case in every episode; null: by episode")
    seed: Seed | None = Field(None, description="seed of the scene build; null: the case's own seed")
    wall_height: float = Field(2.5, ge=1.0, le=10.0, description="[m]")
    resolution: float = Field(0.05, gt=0.01, le=0.2, description="occupancy grid cell [m]")
    renderer: Literal["tiny", "egl"] = Field("tiny", description="TinyRenderer (CPU) or the EGL plugin (GPU)")

    @field_validator("cases")
    @classmethod
    def _cases_exist(cls, value: str) -> str:
        from scenes.protocol.cases import case_path

        if not case_path(value).is_file():
            raise ValueError("no such case file (a shipped set: vln, search, tracking; or a path)")
        return value
