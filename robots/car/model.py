"""The car's geometry, declared limits and default camera rigs, from its config and highway-env's model.

highway-env's kinematic bicycle (``Vehicle.step``): the centre moves at speed ``v`` along ``heading + beta``,
``beta = atan(tan(delta) / 2)``, and turns at ``v sin(beta) / (length / 2)``. That is a bicycle whose rear axle
sits ``length / 2`` behind the centre, wheelbase ``length``, rear axle moving along the heading at
``v cos(beta)`` with yaw rate ``v cos(beta) tan(delta) / length``: the model the car controllers use.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from lab.types import Camera, Limits, Rig
from robots.car.config import CarRobotConfig

# nuScenes camera azimuths [deg] (front, front-left, front-right, back-left, back-right, back) and FoVs
NUSCENES_AZIMUTHS = (0.0, 55.0, -55.0, 110.0, -110.0, 180.0)
NUSCENES_HFOV = (70.0, 70.0, 70.0, 70.0, 70.0, 110.0)
CAMERA_HEIGHT = 1.6  # [m] above the road, just over the 1.5 m box roof
CAMERA_PITCH_DEG = -5.0
CAMERA_FAR = 150.0  # [m] far enough for traffic a few seconds ahead at highway speed
CAMERA_CLEARANCE = 0.05  # [m] cameras sit this far outside the body box


@dataclass(frozen=True)
class CarGeometry:
    """Dimensions [m] and command limits of the car."""

    length: float
    width: float
    height: float
    steering_max: float  # [rad]
    acceleration_max: float  # [m/s^2]
    max_speed: float  # [m/s]

    @property
    def wheelbase(self) -> float:
        """[m] highway-env's bicycle turns about a point ``length / 2`` behind the centre: wheelbase = length."""
        return self.length

    @property
    def rear_to_centre(self) -> float:
        """[m] from the rear axle (the non-slipping point) forward to the centre, the body origin."""
        return self.length / 2

    @property
    def radius(self) -> float:
        """[m] of the disc around the centre covering the footprint."""
        return math.hypot(self.length / 2, self.width / 2)

    @property
    def beta_max(self) -> float:
        """[rad] largest slip angle of the centre, at full steering."""
        return math.atan(math.tan(self.steering_max) / 2)


def geometry(cfg: CarRobotConfig) -> CarGeometry:
    return CarGeometry(
        cfg.length, cfg.width, cfg.height, math.radians(cfg.steering_max_deg), cfg.acceleration_max, cfg.max_speed
    )


def declared_limits(cfg: CarRobotConfig) -> Limits:
    """Heading-frame limits consistent with the vehicle's.

    Forward speed and acceleration are the vehicle's command limits; the lateral speed is the centre's sideways
    slip ``v sin(beta_max)`` at full steering and top speed; the lateral (centripetal) acceleration is the
    declared ``lateral_acc_max`` (a kinematic model never slides, so a bound plans are held to); the yaw rate is
    the largest reachable within that and full steering, ``omega = v sin(beta) / (L/2)`` with
    ``v * omega <= a_lat``: ``sqrt(a_lat sin(beta_max) / (L/2))``.
    """
    g = geometry(cfg)
    sb = math.sin(g.beta_max)
    yaw_rate = min(math.sqrt(cfg.lateral_acc_max * sb / g.rear_to_centre), g.max_speed * sb / g.rear_to_centre)
    return Limits(
        v_max=(g.max_speed, g.max_speed * sb, 1.0),
        a_max=(g.acceleration_max, cfg.lateral_acc_max, 1.0),
        yaw_rate_max=yaw_rate,
        yaw_acc_max=cfg.yaw_acc_max,
    )


def mount_offset(phi: float, length: float, width: float) -> float:
    """[m] from the centre to just outside the body box along azimuth ``phi`` [rad]."""
    c, s = abs(math.cos(phi)), abs(math.sin(phi))
    return min(length / 2 / c if c > 1e-9 else math.inf, width / 2 / s if s > 1e-9 else math.inf) + CAMERA_CLEARANCE


def default_rig(cfg: CarRobotConfig) -> Rig:
    """nuScenes-style 6 cameras (``rig: six``) or 8 at 45 deg spacing with 60 deg FoV (``rig: eight``), each
    mounted on the body's outline at roof height, looking 5 deg down."""
    if cfg.rig == "six":
        views = list(zip(NUSCENES_AZIMUTHS, NUSCENES_HFOV, strict=True))
    else:
        views = [(45.0 * k if k <= 4 else 45.0 * k - 360.0, 60.0) for k in range(8)]
    w, h = cfg.image_size
    cams = []
    for az, fov in views:
        phi = math.radians(az)
        cams.append(
            Camera(
                phi=phi,
                height=CAMERA_HEIGHT,
                pitch=math.radians(CAMERA_PITCH_DEG),
                hfov=math.radians(fov),
                width=w,
                height_px=h,
                near=0.1,
                far=CAMERA_FAR,
                forward_offset=mount_offset(phi, cfg.length, cfg.width),
            )
        )
    return Rig(tuple(cams))
