"""Drake's ``QuadrotorPlant`` integrated at a fixed step, with wind and a floor added between steps.

State (Drake's order): ``x = (x, y, z, roll, pitch, yaw, xd, yd, zd, rolld, pitchd, yawd)``, world frame,
``R = Rz(yaw) Ry(pitch) Rx(roll)``; input: the four rotor commands ``u_i = F_i / kF``.

Why this integrator: a ``Simulator`` on the bare plant with Drake's third-order Runge-Kutta in fixed-step
mode runs the whole flow in C++ (~14 ms of wall time per 10 s simulated at 500 Hz here), far faster than
stepping any integrator from Python (even a 1.8 us derivative evaluation costs more in Python glue than a
step does in C++). The plant has no external-force port, so forces it does not model are applied by operator
splitting around each chunk of at most ``KICK_DT`` of plant flow (Strang: half a kick, the flow, half a kick):

- wind drag ``-c (v - w)``: its exact solution over ``h / 2`` (``v <- w + (v - w) exp(-c h / 2m)``), stable
  for any drag; gusts are held over a chunk. The splitting error is second order in ``c h / m`` (1e-3 for
  0.1 N s/m at 10 ms).
- the floor: an inelastic, frictionless contact at the landing gear: the centre of mass cannot go below
  ``GEAR_HEIGHT`` and a downward velocity there is removed. The fastest speed it had at such a contact during
  the last ``step`` is kept as ``impact_speed``, so a crash can be told from a landing.

The plant's roll-pitch-yaw state is singular at pitch +-90 deg, where Drake raises; that ends the
integration (``fault`` says why, the body stays where it was) instead of the episode's process: a frame that
pitched that far has crashed anyway, and the robot reports it as such.
"""

from __future__ import annotations

import math

import numpy as np

from robots.uav.config import UavRobotConfig
from robots.uav.model import GEAR_HEIGHT
from robots.uav.wind import Wind

KICK_DT = 0.01  # [s] longest plant flow between two applications of the external forces
_STEP_STRETCH = 1.0 + 1e-6  # max step a hair above the step, so float round-off never adds a tiny extra step


class QuadrotorDynamics:
    """The plant, its fixed-step simulator, the held rotor input, and the forces added by splitting.

    Args:
        cfg: Mass [kg], arm length [m], inertia [kg m^2], kF, kM of the frame.
        physics_dt: Integration step [s].
        wind: The episode's wind field.
    """

    def __init__(self, cfg: UavRobotConfig, physics_dt: float, wind: Wind) -> None:
        from pydrake.examples import QuadrotorPlant
        from pydrake.systems.analysis import ResetIntegratorFromFlags, Simulator

        self.cfg = cfg
        self.physics_dt = physics_dt
        self.wind = wind
        self.plant = QuadrotorPlant(cfg.mass, cfg.arm_length, np.diag(cfg.inertia), cfg.k_f, cfg.k_m)
        self.simulator = Simulator(self.plant)
        ResetIntegratorFromFlags(self.simulator, "runge_kutta3", physics_dt * _STEP_STRETCH)
        self.simulator.get_mutable_integrator().set_fixed_step_mode(True)
        self.context = self.simulator.get_mutable_context()
        self._port = self.plant.get_input_port(0)
        self._kick_steps = max(1, round(KICK_DT / physics_dt))
        self.steps = 0  # physics steps since the last reset
        self.impact_speed = 0.0  # [m/s] fastest floor contact (that removed a downward velocity) in the last step()
        self.fault = ""  # why integration stopped (pitch at the gimbal lock of the plant's angles); "" while fine
        self.set_state(np.zeros(12))
        self.set_thrusts(np.zeros(4))

    @property
    def t(self) -> float:
        """Time [s] since the last ``set_state``: ``steps * physics_dt`` exactly."""
        return self.steps * self.physics_dt

    @property
    def x(self) -> np.ndarray:
        """A copy of the 12-vector state."""
        return self.context.get_continuous_state_vector().CopyToVector()

    def set_state(self, x: np.ndarray) -> None:
        """Place the plant at state ``x`` with the clock at 0 s."""
        self.steps = 0
        self.impact_speed = 0.0
        self.fault = ""
        self.context.SetTime(0.0)
        self.context.SetContinuousState(np.asarray(x, dtype=float))
        self.simulator.Initialize()

    def set_thrusts(self, thrusts: np.ndarray) -> None:
        """Hold rotor thrusts [N] (already within their bounds) until the next call."""
        self._port.FixValue(self.context, np.asarray(thrusts, dtype=float) / self.cfg.k_f)

    def step(self, n: int) -> None:
        """Advance ``n`` physics steps in chunks of at most ``KICK_DT``, adding wind and the floor between."""
        self.impact_speed = 0.0
        while n > 0:
            k = min(n, self._kick_steps)
            h = k * self.physics_dt
            self.wind.step(h)
            if self.wind.active:
                self._kick(0.5 * h)
            self.steps += k
            if self.fault:  # the clock still runs so callers stay in step; the body is frozen where it failed
                n -= k
                continue
            try:
                self.simulator.AdvanceTo(self.steps * self.physics_dt)
            except RuntimeError as exc:  # Drake refuses to integrate at the roll-pitch-yaw gimbal lock
                self.fault = str(exc).split(".")[0]
                n -= k
                continue
            if self.wind.active:
                self._kick(0.5 * h)
            self._floor()
            n -= k

    def _kick(self, h: float) -> None:
        """Exact drag flow over ``h`` [s] on the velocity (position and attitude unchanged)."""
        x = self.x
        w = self.wind.velocity()
        decay = math.exp(-self.cfg.wind.drag * h / self.cfg.mass)
        x[6:9] = w + (x[6:9] - w) * decay
        self.context.SetContinuousState(x)

    def _floor(self) -> None:
        x = self.x
        if x[2] >= GEAR_HEIGHT:
            return
        if x[8] < 0.0:
            self.impact_speed = max(self.impact_speed, float(np.linalg.norm(x[6:9])))
            x[8] = 0.0
        x[2] = GEAR_HEIGHT
        self.context.SetContinuousState(x)
