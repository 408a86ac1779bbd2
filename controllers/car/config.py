"""The car trackers' config sections (``lqr``, ``pure_pursuit``)."""

from __future__ import annotations

from typing import ClassVar, Literal

from pydantic import Field

from lab.config.fields import NonNegFloat, PositiveFloat
from lab.config.strict import Section


class LQRCarControllerConfig(Section):
    """nuPlan's LQR tracker on the kinematic bicycle (``controllers.car``): a one-step LQR on the speed and one
    on (lateral error, heading error, steering angle) with steering rate as input, each over ``horizon`` steps
    of ``dt``. Defaults are nuPlan's / NAVSIM's."""

    bodies: ClassVar[tuple[str, ...]] = ("car",)  # robot types it drives

    type: Literal["lqr"] = "lqr"
    rate_hz: float = Field(10.0, gt=0, le=1000)
    q_long: PositiveFloat = Field(10.0, description="weight on the speed error at the horizon")
    r_long: PositiveFloat = Field(1.0, description="weight on the acceleration")
    q_lat: tuple[NonNegFloat, NonNegFloat, NonNegFloat] = Field(
        (1.0, 10.0, 0.0), description="weights on lateral error, heading error, steering angle"
    )
    r_lat: PositiveFloat = Field(1.0, description="weight on the steering rate")
    dt: PositiveFloat = Field(0.1, le=1.0, description="discretisation step [s]")
    horizon: int = Field(10, ge=2, le=100, description="steps the one-step LQR looks ahead")
    stopping_velocity: PositiveFloat = Field(0.2, description="below this reference and speed: P stop [m/s]")
    stopping_gain: PositiveFloat = Field(0.5, description="P gain of the stopping controller [1/s]")


class PurePursuitControllerConfig(Section):
    """Pure pursuit on the rear axle with a speed P loop and acceleration feed-forward (``controllers.car``)."""

    bodies: ClassVar[tuple[str, ...]] = ("car",)

    type: Literal["pure_pursuit"] = "pure_pursuit"
    rate_hz: float = Field(10.0, gt=0, le=1000)
    lookahead_time: NonNegFloat = Field(0.8, description="look-ahead distance per unit speed [s]")
    lookahead_min: PositiveFloat = Field(4.0, description="shortest look-ahead distance [m]")
    k_speed: NonNegFloat = Field(1.0, description="speed error gain [1/s]")
