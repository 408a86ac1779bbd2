"""The quadrotor trackers' config sections (``se3``, ``tvlqr``)."""

from __future__ import annotations

from typing import ClassVar, Literal

from pydantic import Field

from lab.config.fields import NonNegFloat, PositiveFloat
from lab.config.strict import Section


class SE3ControllerConfig(Section):
    """Lee-style geometric tracking on SE(3) for multirotors (``controllers.quadrotor``)."""

    bodies: ClassVar[tuple[str, ...]] = ("uav",)  # robot types it drives

    type: Literal["se3"] = "se3"
    rate_hz: float = Field(100.0, gt=0, le=2000)
    k_x: tuple[NonNegFloat, NonNegFloat, NonNegFloat] = Field((10.0, 10.0, 12.0), description="position [1/s^2]")
    k_v: tuple[NonNegFloat, NonNegFloat, NonNegFloat] = Field((6.0, 6.0, 7.0), description="velocity [1/s]")
    k_r: tuple[NonNegFloat, NonNegFloat, NonNegFloat] = Field(
        (400.0, 400.0, 100.0), description="attitude, times the inertia [1/s^2]"
    )
    k_w: tuple[NonNegFloat, NonNegFloat, NonNegFloat] = Field(
        (40.0, 40.0, 20.0), description="body rate, times the inertia [1/s]"
    )
    max_tilt_deg: float = Field(50.0, gt=5, lt=85, description="tilt the desired force is limited to")
    min_thrust_fraction: float = Field(0.2, ge=0, lt=1, description="least vertical force, share of the weight")


class TVLQRControllerConfig(Section):
    """Drake's finite-horizon (time-varying) LQR around the timed reference (``controllers.quadrotor``)."""

    bodies: ClassVar[tuple[str, ...]] = ("uav",)

    type: Literal["tvlqr"] = "tvlqr"
    rate_hz: float = Field(100.0, gt=0, le=2000)
    q_position: PositiveFloat = 10.0
    q_velocity: PositiveFloat = 1.0
    q_attitude: PositiveFloat = 1.0
    q_rate: PositiveFloat = 0.1
    r_thrust: PositiveFloat = 0.1
    max_tilt_deg: float = Field(60.0, gt=5, lt=85, description="tilt the nominal attitude is limited to")
