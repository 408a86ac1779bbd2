"""The wheeled base's config section (``type: wheeled``)."""

from __future__ import annotations

from typing import Literal

from pydantic import Field

from lab.config.fields import bounded
from lab.config.strict import Section
from robots.config import CameraConfig, LimitsConfig


class WheeledRobotConfig(Section):
    """A differential-drive base on PyBullet physics (``robots.wheeled``)."""

    type: Literal["wheeled"] = "wheeled"
    mass: bounded(0.5, 500.0) = Field(6.0, description="chassis mass [kg]")
    wheel_radius: float = Field(0.05, gt=0.01, le=0.3, description="[m]")
    track_width: float = Field(0.30, gt=0.1, le=0.5, description="distance between the wheels [m]")
    wheel_torque_max: bounded(0.0, 100.0, open_lo=True) = Field(1.5, description="per-wheel motor torque limit [N m]")
    wheel_speed_max: bounded(0.0, 500.0, open_lo=True) = Field(20.0, description="per-wheel speed limit [rad/s]")
    limits: LimitsConfig | None = Field(None, description="null: the robot's declared limits")
    cameras: list[CameraConfig] | None = Field(None, description="null: the default rig (1 front camera)")
