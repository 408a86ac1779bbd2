"""The quadruped's reduced-order ("template") dynamics as a Drake ``LeafSystem``.

A real quadruped is driven through its locomotion controller's twist interface; seen from there, the body
velocities follow the command like a first-order system whose time constants are the gait's response
(``tau_v``, ``tau_w``), with the commanded twist clipped to the gait's speed range and the rate of change
clipped to what the feet can push (``accel_max``, ``yaw_acc_max``). That is this model:

    state x = (x, y, yaw, v_forward, v_lateral, yaw_rate, gait_phase)      [m, m, rad, m/s, m/s, rad/s, rad]
    input u = (vx, vy, wz) commanded, body frame                             [m/s, m/s, rad/s]
    v_f' = clip((clip(vx, +-v_max_f) - v_f) / tau_v, +-a_max_f)   (likewise lateral and yaw)
    (x', y') = R(yaw) (v_f, v_l),   yaw' = yaw_rate,   phase' = 2 pi gait_hz * activity

The gait phase is a seventh state (beyond the planar six) so the trot advances with how fast the body moves
(``activity``: 0 at rest, 1 from a slow walk up) and stands still when the body does.
"""

from __future__ import annotations

import math

import numpy as np

from robots.quadruped.config import QuadrupedRobotConfig

NX = 7  # state size
WALK_SPEED = 0.2  # [m/s] from this speed up the trot runs at full frequency and amplitude
TURN_RADIUS = 0.2  # [m] lever that turns a yaw rate into foot speed (half the A1's hip spacing)


def _clip(v: float, lim: float) -> float:
    return -lim if v < -lim else (lim if v > lim else v)


def activity(v_f: float, v_l: float, w: float) -> float:
    """How hard the legs work, in [0, 1]: foot speed over ``WALK_SPEED`` (1 from a slow walk up)."""
    return min(1.0, (math.hypot(v_f, v_l) + TURN_RADIUS * abs(w)) / WALK_SPEED)


class TemplateParams:
    """The model's parameters from a config section (plain floats: the derivative is evaluated often)."""

    def __init__(self, cfg: QuadrupedRobotConfig) -> None:
        self.tau_v, self.tau_w = cfg.tau_v, cfg.tau_w
        self.v_max = cfg.speed_max  # [m/s] forward, lateral
        self.a_max = cfg.accel_max  # [m/s^2] forward, lateral
        self.w_max, self.dw_max = cfg.yaw_rate_max, cfg.yaw_acc_max
        self.omega = 2 * math.pi * cfg.gait_hz  # [rad/s]


def accelerations(p: TemplateParams, x: list[float], u: list[float]) -> tuple[float, float, float]:
    """Body-frame ``(a_forward, a_lateral, yaw_acc)`` [m/s^2, m/s^2, rad/s^2] at state ``x``, command ``u``."""
    a_f = _clip((_clip(u[0], p.v_max[0]) - x[3]) / p.tau_v, p.a_max[0])
    a_l = _clip((_clip(u[1], p.v_max[1]) - x[4]) / p.tau_v, p.a_max[1])
    dw = _clip((_clip(u[2], p.w_max) - x[5]) / p.tau_w, p.dw_max)
    return a_f, a_l, dw


def derivatives(p: TemplateParams, x: list[float], u: list[float]) -> list[float]:
    """Time derivative of the state ``x`` (see the module docstring) under command ``u``."""
    a_f, a_l, dw = accelerations(p, x, u)
    c, s = math.cos(x[2]), math.sin(x[2])
    return [
        c * x[3] - s * x[4],
        s * x[3] + c * x[4],
        x[5],
        a_f,
        a_l,
        dw,
        p.omega * activity(x[3], x[4], x[5]),
    ]


def make_system(params: TemplateParams):  # -> pydrake LeafSystem (imported lazily: heavy)
    """The template as a Drake ``LeafSystem``: input port ``twist`` (3), state output port ``state`` (7)."""
    from pydrake.systems.framework import BasicVector, LeafSystem

    class QuadrupedTemplate(LeafSystem):
        """Reduced-order quadruped: first-order, rate-limited response of the body twist to the command."""

        def __init__(self) -> None:
            super().__init__()
            self.params = params
            self.DeclareContinuousState(NX)
            self.twist_port = self.DeclareVectorInputPort("twist", BasicVector(3))
            self.DeclareVectorOutputPort("state", BasicVector(NX), self._output)

        def DoCalcTimeDerivatives(self, context, derivs) -> None:  # noqa: N802 (Drake's name)
            x = context.get_continuous_state_vector().CopyToVector().tolist()
            u = self.twist_port.Eval(context).tolist()
            derivs.get_mutable_vector().SetFromVector(np.array(derivatives(self.params, x, u)))

        def _output(self, context, out) -> None:
            out.SetFromVector(context.get_continuous_state_vector().CopyToVector())

    return QuadrupedTemplate()
