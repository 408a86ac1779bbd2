"""Body-level tracking of a timed reference with twist commands, for legged bodies."""

from __future__ import annotations

import math

from controllers.legged.config import TwistTrackerConfig
from lab.protocols import Controller
from lab.types import ReferenceSample, RobotState, TwistCommand, wrap_angle


class TwistTracker(Controller):
    """Tracks a timed reference with a ``TwistCommand`` (vx, vy, wz), using the body's lateral authority.

    A legged body can step sideways, so the law needs no nonholonomic terms. In the world frame::

        v = v_ref(t + h) + k_pos (p_ref - p)          h = lookahead: v_ref(t + h) ~ v_ref + h a_ref
        (vx, vy) = R(yaw)^T v
        wz = yaw_rate_ref(t + h) + k_yaw wrap(yaw_ref - yaw)

    The feedforward looks ``h`` (half a control period) ahead because the command is held for the whole
    period: the body should move at the period's mean reference velocity, not at its start value.

    Args:
        cfg: Gains [1/s] and rate [Hz]; None gives the schema's defaults.
        lookahead: Feedforward horizon [s]; None is half a control period.
    """

    def __init__(self, cfg: TwistTrackerConfig | None = None, lookahead: float | None = None) -> None:
        self.cfg = cfg if cfg is not None else TwistTrackerConfig()
        self.rate_hz = self.cfg.rate_hz
        self.lookahead = 0.5 / self.rate_hz if lookahead is None else lookahead

    def reset(self) -> None:
        """Nothing to forget: the law is memoryless."""

    def command(self, state: RobotState, reference: ReferenceSample) -> TwistCommand:
        """The body-frame twist that drives ``state`` onto ``reference``."""
        h, k = self.lookahead, self.cfg.k_pos
        (vx, vy, _), (ax, ay, _) = reference.velocity, reference.acceleration
        pose = state.pose
        wx = vx + h * ax + k * (reference.position[0] - pose.x)
        wy = vy + h * ay + k * (reference.position[1] - pose.y)
        c, s = math.cos(pose.yaw), math.sin(pose.yaw)
        e_yaw = float(wrap_angle(reference.yaw - pose.yaw))
        wz = reference.yaw_rate + h * reference.yaw_acc + self.cfg.k_yaw * e_yaw
        return TwistCommand(vx=c * wx + s * wy, vy=-s * wx + c * wy, wz=wz)
