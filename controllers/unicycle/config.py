"""The unicycle tracker's config section (``type: unicycle``)."""

from __future__ import annotations

from typing import ClassVar, Literal

from pydantic import Field

from lab.config.fields import NonNegFloat
from lab.config.strict import Section


class UnicycleControllerConfig(Section):
    """Kanayama-style tracking for differential-drive bodies (``controllers.unicycle``)."""

    bodies: ClassVar[tuple[str, ...]] = ("wheeled",)  # robot types it drives

    type: Literal["unicycle"] = "unicycle"
    rate_hz: float = Field(50.0, gt=0, le=1000)
    k_x: NonNegFloat = Field(3.0, description="along-track gain [1/s]")
    k_y: NonNegFloat = Field(25.0, description="cross-track gain [1/m^2] (scaled by the reference speed)")
    k_theta: NonNegFloat = Field(4.0, description="heading gain [1/s]")
