"""nuPlan's LQR tracker (``nuplan.planning.simulation.controller.tracker.lqr``) for the car, as NAVSIM uses it.

Two decoupled one-step LQR problems over a horizon of ``N`` steps of ``dt``:

* longitudinal: state speed, input acceleration held over the horizon, ``v_N = v_0 + N dt a``; cost
  ``q_long (v_N - v_ref(t + N dt))^2 + r_long a^2``, so ``a = q B (v_ref - v_0) / (q B^2 + r)``, ``B = N dt``;
* lateral: state ``(e_y, e_psi, delta)`` (lateral error of the rear axle, heading error, steering angle),
  input steering rate held over the horizon, linearised bicycle ``e_y' = v e_psi``,
  ``e_psi' = v (delta / L - kappa)``, ``delta' = u``, composed along the speed profile the acceleration gives
  and the reference curvature; cost ``x_N' Q x_N + r_lat u^2`` with ``Q = diag(q_lat)``.

Near standstill (reference and speed below ``stopping_velocity``) a P controller stops the car instead. The
steering rate is integrated over the control period into the steering command (highway-env's model steers to
the commanded angle at once; the controller's own integrator is the steering state).

Departure from nuPlan: the lateral errors and the curvature profile are taken from the reference point nearest
the rear axle rather than the reference point of the current time (``controllers.car.common``), so a car
lagging along its reference does not cut corners; the speed target stays the reference's at ``t + N dt``.
"""

from __future__ import annotations

import numpy as np

from controllers.car.common import Bicycle, axle_track, lateral_errors, nearest_time, rear_axle
from controllers.car.config import LQRCarControllerConfig
from lab.protocols import Controller
from lab.types import CarCommand, ReferenceSample, RobotState, wrap_angle


def one_step_lqr(
    x0: np.ndarray,
    x_ref: np.ndarray,
    Q: np.ndarray,
    R: np.ndarray,
    A: np.ndarray,
    B: np.ndarray,
    g: np.ndarray,
    angle_indices: tuple[int, ...] = (),
) -> np.ndarray:
    """The input minimising ``(x_1 - x_ref)' Q (x_1 - x_ref) + u' R u`` for ``x_1 = A x0 + B u + g``."""
    e = A @ x0 + g - x_ref
    for i in angle_indices:
        e[i] = wrap_angle(e[i])
    return -np.linalg.solve(B.T @ Q @ B + R, B.T @ Q @ e)


class LQRCarController(Controller):
    """nuPlan's LQR tracker (see the module docstring); ``bind(robot)`` reads the car's bicycle parameters."""

    def __init__(self, cfg: LQRCarControllerConfig | None = None) -> None:
        self.cfg = cfg if cfg is not None else LQRCarControllerConfig()
        self.rate_hz = self.cfg.rate_hz
        self.bicycle = Bicycle()
        self.reference = None
        self.steering = 0.0  # [rad] the steering state the LQR integrates
        self.last_errors: tuple[float, float] = (0.0, 0.0)  # (lateral [m], heading [rad]) at the last command

    def bind(self, robot) -> None:
        self.bicycle = Bicycle.of(robot)

    def set_reference(self, reference) -> None:
        self.reference = reference

    def reset(self) -> None:
        self.steering, self.last_errors = 0.0, (0.0, 0.0)

    def command(self, state: RobotState, reference: ReferenceSample) -> CarCommand:
        cfg, bike = self.cfg, self.bicycle
        n, dt = cfg.horizon, cfg.dt
        xy, yaw, v0 = rear_axle(state, bike.rear_to_centre)
        # speed: the reference's at the horizon (nuPlan); lateral: from the nearest reference point on
        v_ref = float(axle_track(self.reference, reference, np.array([reference.t + n * dt]), bike).speed[0])
        t_near = nearest_time(self.reference, reference, xy, bike)
        track = axle_track(self.reference, reference, t_near + dt * np.arange(n), bike)
        e_y, e_psi = lateral_errors(xy, yaw, track.xy[0], track.heading[0])
        self.last_errors = (e_y, e_psi)
        if v_ref <= cfg.stopping_velocity and v0 <= cfg.stopping_velocity:
            accel, rate = -cfg.stopping_gain * (v0 - v_ref), 0.0
        else:
            accel = float(
                one_step_lqr(
                    np.array([v0]),
                    np.array([v_ref]),
                    np.diag([cfg.q_long]),
                    np.diag([cfg.r_long]),
                    np.eye(1),
                    np.array([[n * dt]]),
                    np.zeros(1),
                )[0]
            )
            speeds = v0 + accel * dt * np.arange(n)
            rate = self._lateral(np.array([e_y, e_psi, self.steering]), speeds, track.curvature)
        accel = float(np.clip(accel, -bike.acceleration_max, bike.acceleration_max))
        self.steering = float(np.clip(self.steering + rate / self.rate_hz, -bike.steering_max, bike.steering_max))
        return CarCommand(accel, self.steering)

    def _lateral(self, x0: np.ndarray, speeds: np.ndarray, curvature: np.ndarray) -> float:
        """Steering rate [rad/s] of the lateral one-step LQR along ``speeds`` [m/s] and ``curvature`` [1/m]."""
        dt, L = self.cfg.dt, self.bicycle.wheelbase
        A, B, g = np.eye(3), np.zeros((3, 1)), np.zeros(3)
        u_step = np.array([[0.0], [0.0], [dt]])
        for v, k in zip(speeds, curvature, strict=True):
            Ak = np.eye(3)
            Ak[0, 1] = v * dt
            Ak[1, 2] = v * dt / L
            gk = np.array([0.0, -v * k * dt, 0.0])
            A, B, g = Ak @ A, Ak @ B + u_step, Ak @ g + gk
        Q, R = np.diag(self.cfg.q_lat), np.diag([self.cfg.r_lat])
        return float(one_step_lqr(x0, np.zeros(3), Q, R, A, B, g, angle_indices=(1, 2))[0])
