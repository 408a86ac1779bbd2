"""The driving scene's config section (``type: driving``)."""

from __future__ import annotations

from typing import Literal

from pydantic import Field, model_validator

from lab.config.fields import PositiveFloat, Seed, bounded
from lab.config.strict import Section


class DrivingSceneConfig(Section):
    """A highway-env road with traffic, mirrored into PyBullet for the cameras (``scenes.driving``).

    Nulls take the scenario's own value (highway-env's defaults, ``scenes.driving.scenarios``).
    """

    type: Literal["driving"] = "driving"
    scenario: Literal["highway", "merge", "roundabout", "intersection"] = "highway"
    seed: Seed | None = Field(None, description="traffic seed; null: the episode's")
    vehicles: int | None = Field(None, ge=0, le=200, description="other vehicles at the start")
    density: PositiveFloat = Field(1.0, le=5.0, description="traffic density (highway spacing, intersection spawns)")
    lanes: int | None = Field(None, ge=1, le=6, description="lanes of the highway, merge main road or roundabout")
    exit: Literal["left", "straight", "right"] | None = Field(None, description="roundabout / intersection exit")
    duration: PositiveFloat | None = Field(None, le=600, description="driving time an episode asks for [s]")
    ego_speed: PositiveFloat | None = Field(None, le=40, description="expert's cruise speed (IDM target) [m/s]")
    simulation_hz: int = Field(20, ge=5, le=200, description="highway-env simulation_frequency [Hz]")
    control_hz: int = Field(10, ge=1, le=100, description="ego action rate, highway-env policy_frequency [Hz]")
    traffic_collisions: bool = Field(False, description="also check traffic-traffic collisions (N^2 per step)")
    mirror: bool = Field(True, description="build the PyBullet mirror (road, vehicles) the cameras render")
    mirror_margin: bounded(0.0, 1000.0, open_lo=True) = Field(
        150.0, description="road mirrored this far beyond the ego's reach [m]"
    )
    resolution: float = Field(0.5, gt=0.05, le=2.0, description="drivable-area grid cell [m]")
    renderer: Literal["tiny", "egl"] = "tiny"

    @model_validator(mode="after")
    def _rates(self) -> DrivingSceneConfig:
        if self.simulation_hz % self.control_hz:
            raise ValueError(
                f"simulation_hz ({self.simulation_hz}) must be a whole multiple of control_hz ({self.control_hz})"
            )
        return self
