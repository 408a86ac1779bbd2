"""Pure pursuit for the car (Coulter 1992), the classic geometric tracker, for comparison with the LQR.

Steering: the rear axle aims at the reference rear-axle point a look-ahead distance ``l = max(l_min,
t_look v)`` away along the reference, ``delta = atan(2 L sin(alpha) / l)`` with ``alpha`` the point's bearing
in the body frame. Speed: the reference's acceleration plus a P term on the speed error, both taken half a
control period ahead (the command is held for the period).
"""

from __future__ import annotations

import math

import numpy as np

from controllers.car.common import Bicycle, axle_track, lateral_errors, nearest_time, rear_axle
from controllers.car.config import PurePursuitControllerConfig
from lab.protocols import Controller
from lab.types import CarCommand, ReferenceSample, RobotState

SEARCH_DT = 0.05  # [s] step of the search along the reference for the look-ahead point
SEARCH_T = 6.0  # [s] how far along the reference it is searched


class PurePursuitController(Controller):
    """Pure pursuit with a speed loop (see the module docstring); ``bind(robot)`` reads the bicycle."""

    def __init__(self, cfg: PurePursuitControllerConfig | None = None) -> None:
        self.cfg = cfg if cfg is not None else PurePursuitControllerConfig()
        self.rate_hz = self.cfg.rate_hz
        self.bicycle = Bicycle()
        self.reference = None
        self.last_errors: tuple[float, float] = (0.0, 0.0)

    def bind(self, robot) -> None:
        self.bicycle = Bicycle.of(robot)

    def set_reference(self, reference) -> None:
        self.reference = reference

    def reset(self) -> None:
        self.last_errors = (0.0, 0.0)

    def command(self, state: RobotState, reference: ReferenceSample) -> CarCommand:
        cfg, bike = self.cfg, self.bicycle
        xy, yaw, v = rear_axle(state, bike.rear_to_centre)
        half = 0.5 / self.rate_hz
        now = axle_track(self.reference, reference, np.array([reference.t + half]), bike)
        t_near = nearest_time(self.reference, reference, xy, bike)
        track = axle_track(
            self.reference, reference, t_near + SEARCH_DT * np.arange(round(SEARCH_T / SEARCH_DT) + 1), bike
        )
        self.last_errors = lateral_errors(xy, yaw, track.xy[0], track.heading[0])
        look = max(cfg.lookahead_min, cfg.lookahead_time * abs(v))
        dist = np.linalg.norm(track.xy - xy, axis=1)
        ahead = np.nonzero(dist >= look)[0]
        if len(ahead):
            target = track.xy[ahead[0]]
        else:  # the reference ends within the look-ahead: aim past its end, along its last heading
            h = track.heading[-1]
            target = track.xy[-1] + max(look - dist[-1], 0.0) * np.array([math.cos(h), math.sin(h)])
        dx, dy = target - xy
        local_y = -math.sin(yaw) * dx + math.cos(yaw) * dy
        dist_sq = max(dx * dx + dy * dy, 1e-12)
        steering = math.atan(2.0 * bike.wheelbase * local_y / dist_sq)  # sin(alpha) / l = local_y / l^2
        accel = float(now.accel[0] + cfg.k_speed * (now.speed[0] - v))
        return CarCommand(
            float(np.clip(accel, -bike.acceleration_max, bike.acceleration_max)),
            float(np.clip(steering, -bike.steering_max, bike.steering_max)),
        )
