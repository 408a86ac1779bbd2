"""Kanayama-style trajectory tracking for differential-drive (unicycle) bodies.

Reference: Y. Kanayama et al., "A stable tracking control method for an autonomous mobile robot", ICRA 1990.
The heading term here is not scaled by the reference speed, so a reference that turns on the spot
(zero forward speed) is still tracked.
"""

from __future__ import annotations

import math

from controllers.unicycle.config import UnicycleControllerConfig
from lab.protocols import Controller
from lab.types import ReferenceSample, RobotState, TwistCommand, wrap_angle


class UnicycleController(Controller):
    """Tracks a timed reference with a ``TwistCommand`` (forward speed and yaw rate).

    With the errors in the robot's frame (``e_x`` along the heading, ``e_y`` to the left, ``e_theta`` the
    wrapped heading error), the reference forward speed ``v_r`` (reference velocity projected on the
    reference heading) and yaw rate ``w_r``::

        v = v_r cos(e_theta) + k_x e_x
        w = w_r + v_r k_y e_y + k_theta sin(e_theta)

    ``v_r`` and ``w_r`` are taken ``lookahead`` seconds ahead with the reference's acceleration, because the
    command is held for a whole control period: the body should move at the period's mean reference speed,
    not at its speed at the period's start.

    Args:
        cfg: Gains and rate; None gives the schema's defaults.
        lookahead: Acceleration feedforward horizon [s]; None is half a control period.
    """

    def __init__(self, cfg: UnicycleControllerConfig | None = None, lookahead: float | None = None) -> None:
        self.cfg = cfg if cfg is not None else UnicycleControllerConfig()
        self.rate_hz = self.cfg.rate_hz
        self.lookahead = 0.5 / self.rate_hz if lookahead is None else lookahead
        self.last_errors: tuple[float, float, float] = (0.0, 0.0, 0.0)

    def reset(self) -> None:
        """Forget the last errors (the law itself is memoryless)."""
        self.last_errors = (0.0, 0.0, 0.0)

    @staticmethod
    def errors(state: RobotState, reference: ReferenceSample) -> tuple[float, float, float]:
        """``(e_x, e_y, e_theta)`` [m, m, rad]: the reference pose seen from the robot's frame."""
        c, s = math.cos(state.pose.yaw), math.sin(state.pose.yaw)
        dx, dy = reference.position[0] - state.pose.x, reference.position[1] - state.pose.y
        return (c * dx + s * dy, -s * dx + c * dy, float(wrap_angle(reference.yaw - state.pose.yaw)))

    def feedforward(self, reference: ReferenceSample) -> tuple[float, float]:
        """Reference forward speed [m/s] and yaw rate [rad/s], ``lookahead`` seconds ahead."""
        c, s = math.cos(reference.yaw), math.sin(reference.yaw)
        (vx, vy, _), (ax, ay, _) = reference.velocity, reference.acceleration
        v_r = c * vx + s * vy + self.lookahead * (c * ax + s * ay)
        w_r = reference.yaw_rate + self.lookahead * reference.yaw_acc
        return v_r, w_r

    def command(self, state: RobotState, reference: ReferenceSample) -> TwistCommand:
        """The twist that drives the robot onto ``reference`` (``vy`` is always 0)."""
        e_x, e_y, e_theta = self.errors(state, reference)
        self.last_errors = (e_x, e_y, e_theta)
        v_r, w_r = self.feedforward(reference)
        cfg = self.cfg
        v = v_r * math.cos(e_theta) + cfg.k_x * e_x
        w = w_r + v_r * cfg.k_y * e_y + cfg.k_theta * math.sin(e_theta)
        return TwistCommand(vx=v, vy=0.0, wz=w)
