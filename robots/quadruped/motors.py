"""Joint motors with a torque-speed envelope: the torque a DC motor drive can deliver at its present speed.

The envelope is the four-quadrant DC-motor line through the stall torque ``S`` and the no-load speed ``V``: in
the driving direction the available torque falls linearly to zero at ``V`` (back-EMF eats the supply voltage);
against the motion (braking) it rises, ``-S (1 + v / V)``; both are capped by the joint's effort limit ``E``:

    lo(v) = clip(-S (1 + v / V), -E, E),    hi(v) = clip(S (1 - v / V), -E, E)

Beyond ``V`` even the upper bound turns negative: the motor cannot hold the speed and brakes.
"""

from __future__ import annotations

import numpy as np


def torque_bounds(
    speed: np.ndarray, stall_torque: float, no_load_speed: float, effort_limit: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """``(lo, hi)`` torque bounds [N m] at joint ``speed`` [rad/s] (any shape; ``effort_limit`` broadcasts)."""
    hi = np.clip(stall_torque * (1.0 - speed / no_load_speed), -effort_limit, effort_limit)
    lo = np.clip(-stall_torque * (1.0 + speed / no_load_speed), -effort_limit, effort_limit)
    return lo, hi


def limit_feedforward(
    pd_torque: np.ndarray,
    feedforward: np.ndarray,
    speed: np.ndarray,
    stall_torque: float,
    no_load_speed: float,
    effort_limit: np.ndarray,
) -> tuple[np.ndarray, np.ndarray]:
    """Feedforward torques [N m] that bring the drive's total (``pd_torque`` + ``feedforward``, as computed at
    the tick's state) inside the envelope at ``speed``, and a boolean mask of the joints that saturated."""
    total = pd_torque + feedforward
    lo, hi = torque_bounds(speed, stall_torque, no_load_speed, effort_limit)
    limited = np.clip(total, lo, hi)
    return feedforward + (limited - total), limited != total
