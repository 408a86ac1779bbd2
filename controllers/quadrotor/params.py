"""Frame parameters a quadrotor controller needs, and the rotor allocation (mixer) with its priorities.

Rotor layout and signs are those of Drake's ``QuadrotorPlant`` (a "+" frame): rotor 0 on +x (front), 1 on +y
(left), 2 on -x (rear), 3 on -y (right), arm ``L``; with thrusts ``F_i`` [N] and ``c = kM / kF`` [m]::

    T  = F0 + F1 + F2 + F3        Mx = L (F1 - F3)        My = L (F2 - F0)        Mz = c (F0 - F1 + F2 - F3)
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from robots.uav.config import UavRobotConfig

GRAVITY = 9.81  # [m/s^2] as in QuadrotorPlant


@dataclass(frozen=True)
class QuadrotorParams:
    """Mass [kg], principal inertia [kg m^2] (body frame), arm [m], kF, kM, per-rotor thrust bound [N]."""

    mass: float
    inertia: tuple[float, float, float]
    arm: float
    k_f: float
    k_m: float
    thrust_max: float
    gravity: float = GRAVITY

    @classmethod
    def from_config(cls, cfg: UavRobotConfig) -> QuadrotorParams:
        return cls(
            mass=cfg.mass,
            inertia=tuple(cfg.inertia),
            arm=cfg.arm_length,
            k_f=cfg.k_f,
            k_m=cfg.k_m,
            thrust_max=cfg.thrust_to_weight * cfg.mass * GRAVITY / 4,
        )

    @classmethod
    def of(cls, robot: Any) -> QuadrotorParams:
        """Parameters of ``robot``: a :class:`UavRobotConfig`, a ``QuadrotorParams``, or a body with a ``cfg``
        of that type (its ``thrust_max`` attribute wins when it has one).

        Raises:
            TypeError: When none of these describes a quadrotor.
        """
        if isinstance(robot, QuadrotorParams):
            return robot
        if isinstance(robot, UavRobotConfig):
            return cls.from_config(robot)
        cfg = getattr(robot, "cfg", None)
        if not isinstance(cfg, UavRobotConfig):
            raise TypeError(f"a quadrotor controller cannot bind to {type(robot).__name__} (no UavRobotConfig cfg)")
        params = cls.from_config(cfg)
        t_max = getattr(robot, "thrust_max", None)
        if t_max is not None:
            params = cls(params.mass, params.inertia, params.arm, params.k_f, params.k_m, float(t_max))
        return params

    @property
    def hover_thrust(self) -> float:
        """Per-rotor thrust [N] that holds the weight."""
        return self.mass * self.gravity / 4


def allocate(thrust: float, moment: np.ndarray, params: QuadrotorParams) -> tuple[np.ndarray, bool]:
    """Rotor thrusts [N] for collective ``thrust`` [N] and body ``moment`` (Mx, My, Mz) [N m], within ``[0, T_max]``.

    Priorities when the request does not fit: roll and pitch first, then collective thrust, then yaw. In the
    "+" frame each axis pair works alone: rotors 1/3 make roll (``+-a``, ``a = Mx / 2L``), 0/2 pitch
    (``-+b``, ``b = My / 2L``), all four the yaw (``+-d``, ``d = Mz / 4c``) about a common base ``T / 4``.

    1. ``a`` and ``b`` are scaled by one factor into ``T_max / 2`` (the most a pair can differ about a mid
       base), so the roll-pitch moment keeps its direction;
    2. the base is the one nearest ``T / 4`` that leaves both pairs inside ``[0, T_max]`` (thrust gives way to
       attitude: a frame that keeps its attitude can recover its altitude, not the other way round);
    3. ``d`` is clipped to what all four rotors still allow; yaw is the slowest and least critical axis.

    Returns:
        The four thrusts, and whether anything had to give way.
    """
    L, c, t_max = params.arm, params.k_m / params.k_f, params.thrust_max
    a_want, b_want, d_want = moment[0] / (2 * L), moment[1] / (2 * L), moment[2] / (4 * c)
    half = 0.5 * t_max
    peak = max(abs(a_want), abs(b_want))
    shrink = half / peak if peak > half else 1.0  # one factor for both: the moment keeps its direction
    a, b = a_want * shrink, b_want * shrink
    need = max(abs(a), abs(b))
    base = min(max(thrust / 4, need), t_max - need)
    # d adds to rotors 0 and 2 (which carry -b and +b) and subtracts from 1 and 3 (+a and -a).
    d_lo = max(-(base - abs(b)), base + abs(a) - t_max)
    d_hi = min(t_max - base - abs(b), base - abs(a))
    d = min(max(d_want, d_lo), d_hi)
    gave_way = a != a_want or b != b_want or abs(base - thrust / 4) > 1e-12 or d != d_want
    return np.array([base - b + d, base + a - d, base + b + d, base - a - d]), gave_way


def mix(thrust: float, moment: np.ndarray, params: QuadrotorParams) -> np.ndarray:
    """The exact (unsaturated) rotor thrusts [N] of collective ``thrust`` [N] and body ``moment`` [N m]."""
    L, c = params.arm, params.k_m / params.k_f
    a, b, d = moment[0] / (2 * L), moment[1] / (2 * L), moment[2] / (4 * c)
    base = thrust / 4
    return np.array([base - b + d, base + a - d, base + b + d, base - a - d])
