"""The legged twist tracker's config section (``type: twist_tracker``)."""

from __future__ import annotations

from typing import ClassVar, Literal

from pydantic import Field

from lab.config.fields import NonNegFloat
from lab.config.strict import Section


class TwistTrackerConfig(Section):
    """Body-level tracking of a timed reference with twist commands, for legged bodies (``controllers.legged``)."""

    bodies: ClassVar[tuple[str, ...]] = ("quadruped",)  # robot types it drives

    type: Literal["twist_tracker"] = "twist_tracker"
    rate_hz: float = Field(50.0, gt=0, le=1000)
    k_pos: NonNegFloat = Field(2.0, description="position feedback [1/s]")
    k_yaw: NonNegFloat = Field(3.0, description="heading feedback [1/s]")
