"""The car's config section (``type: car``)."""

from __future__ import annotations

from typing import Literal

from pydantic import Field, field_validator

from lab.config.fields import PositiveFloat
from lab.config.strict import Section
from robots.config import CameraConfig, LimitsConfig


class CarRobotConfig(Section):
    """A car: the ego vehicle of highway-env, its kinematic bicycle stepped by highway-env (``robots.car``).

    Defaults are highway-env's: a 5 x 2 m vehicle, acceleration within +-5 m/s^2 and steering within +-45 deg
    (``ContinuousAction``), speed within 40 m/s (``Vehicle.MAX_SPEED``).
    """

    type: Literal["car"] = "car"
    length: float = Field(5.0, ge=2.0, le=12.0, description="vehicle length, also the bicycle's wheelbase [m]")
    width: float = Field(2.0, ge=1.0, le=3.0, description="[m]")
    height: float = Field(1.5, ge=0.5, le=4.0, description="box height where the car draws its own body [m]")
    max_speed: PositiveFloat = Field(40.0, le=60.0, description="[m/s]")
    acceleration_max: PositiveFloat = Field(5.0, le=15.0, description="|acceleration| command limit [m/s^2]")
    steering_max_deg: float = Field(45.0, gt=1, lt=80, description="|front-wheel angle| command limit")
    lateral_acc_max: PositiveFloat = Field(5.0, le=15.0, description="centripetal acceleration plans may ask [m/s^2]")
    yaw_acc_max: PositiveFloat = Field(2.0, le=20.0, description="yaw acceleration plans may ask [rad/s^2]")
    rig: Literal["six", "eight"] = Field("six", description="default rig: nuScenes-style 6 cameras, or 8 at 45 deg")
    image_size: tuple[int, int] = Field((160, 90), description="default rig's image width, height [px]")
    limits: LimitsConfig | None = Field(None, description="null: derived from the vehicle's limits")
    cameras: list[CameraConfig] | None = Field(None, description="null: the default rig")

    @field_validator("image_size")
    @classmethod
    def _image_size(cls, value: tuple[int, int]) -> tuple[int, int]:
        if not all(8 <= v <= 2048 for v in value):
            raise ValueError(f"image_size must be two sizes in [8, 2048] px, got {value}")
        return value
