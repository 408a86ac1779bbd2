"""Habitat-style discrete actions to a waypoint trajectory, by the paper's atomic operations.

The paper unifies discrete-action datasets whose actions differ in size (R2R turns 15 degrees, RxR and
HM3D-ObjNav 30) by expanding every action into atomic operations, forward 12.5 cm or turn 15 degrees, and
takes the trajectory to be the accumulation of those operations. Poses are in the body frame of the start
(x forward, y left, yaw counter-clockwise) in metres and radians.

An action is a name (``"MOVE_FORWARD"``, ``"TURN_LEFT"``, ``"TURN_RIGHT"``, ``"STOP"``; case-insensitive)
or a ``(name, amount)`` pair: metres for ``MOVE_FORWARD`` (default 0.25 m, two atomic moves), degrees for
the turns (default 15). ``STOP`` takes no amount (``None`` or 0) and ends the list: it and everything after
it produce no atomic operation (everything is still validated).
"""

from __future__ import annotations

import math
from collections.abc import Iterable

import numpy as np

from lab.types import NUM_WAYPOINTS, VALID_DIMS, Family, Pose, Waypoints

ATOMIC_FORWARD_M = 0.125  # [m] one atomic forward move
ATOMIC_TURN_DEG = 15.0  # [deg] one atomic turn
DEFAULT_AMOUNT = {"MOVE_FORWARD": 0.25, "TURN_LEFT": 15.0, "TURN_RIGHT": 15.0}
_ATOM = {"MOVE_FORWARD": ATOMIC_FORWARD_M, "TURN_LEFT": ATOMIC_TURN_DEG, "TURN_RIGHT": ATOMIC_TURN_DEG}
_UNIT = {"MOVE_FORWARD": "m", "TURN_LEFT": "deg", "TURN_RIGHT": "deg"}
_TOL = 1e-6  # relative slack for "is a multiple", so 0.375 m or float-converted degrees are accepted

Action = str | tuple[str, float | None]


def _parse(action: Action) -> tuple[str, float | None]:
    """Normalise one action to ``(NAME, amount)``; amount ``None`` for STOP."""
    if isinstance(action, str):
        name, amount = action, None
    elif isinstance(action, tuple | list) and len(action) == 2 and isinstance(action[0], str):
        name, amount = action
    else:
        raise ValueError(f"an action is a name or a (name, amount) pair, got {action!r}")
    name = name.upper()
    if name == "STOP":
        if amount not in (None, 0):
            raise ValueError(f"STOP takes no amount, got {amount!r}")
        return name, None
    if name not in _ATOM:
        raise ValueError(f"unknown action {name!r}; expected one of MOVE_FORWARD, TURN_LEFT, TURN_RIGHT, STOP")
    return name, DEFAULT_AMOUNT[name] if amount is None else float(amount)


def _count(name: str, amount: float) -> int:
    """How many atomic operations ``amount`` is; raises unless a positive multiple of the atom."""
    ratio = amount / _ATOM[name] if math.isfinite(amount) else math.nan
    n = round(ratio) if math.isfinite(ratio) else 0
    if n < 1 or abs(ratio - n) > _TOL * max(1.0, ratio):
        raise ValueError(
            f"{name} amount {amount!r} {_UNIT[name]} is not a positive multiple of the atomic "
            f"{_ATOM[name]} {_UNIT[name]}"
        )
    return n


def atomic_steps(actions: Iterable[Action]) -> list[str]:
    """Expand actions into atomic operation names (``MOVE_FORWARD`` = 0.125 m, turns = 15 degrees).

    Example: ``[("MOVE_FORWARD", 0.25), ("TURN_LEFT", 30)]`` gives two ``MOVE_FORWARD`` then two ``TURN_LEFT``.

    Raises:
        ValueError: an unknown name, a malformed action, or an amount that is not a positive multiple of the
            atomic step.
    """
    out: list[str] = []
    stopped = False
    for action in actions:
        name, amount = _parse(action)
        if name == "STOP":
            stopped = True
            continue
        n = _count(name, amount)  # validated even after STOP, so bad data never passes silently
        if not stopped:
            out.extend([name] * n)
    return out


def actions_to_waypoints(actions: Iterable[Action], num_waypoints: int = NUM_WAYPOINTS) -> np.ndarray:
    """Body-frame poses ``(x, y, z=0, yaw)`` after each of the first ``num_waypoints`` atomic operations.

    Fewer operations pad with the last pose (the robot stays); no operation gives the all-zero stop plan.
    Yaw is the cumulative heading, not wrapped (8 atomic turns reach 120 degrees = 2.094 rad, which is the
    indoor ``alpha_task`` yaw scale of 2.09 rad).

    Returns:
        Array of shape ``(num_waypoints, 4)`` [m, m, m, rad].
    """
    if num_waypoints < 1:
        raise ValueError(f"num_waypoints must be >= 1, got {num_waypoints}")
    steps = atomic_steps(actions)[:num_waypoints]
    out = np.zeros((num_waypoints, 4))
    x = y = 0.0
    turns = 0  # heading kept as an integer count of atoms so it accumulates no rounding error
    for i, step in enumerate(steps):
        if step == "MOVE_FORWARD":
            yaw = math.radians(ATOMIC_TURN_DEG * turns)
            x += ATOMIC_FORWARD_M * math.cos(yaw)
            y += ATOMIC_FORWARD_M * math.sin(yaw)
        else:
            turns += 1 if step == "TURN_LEFT" else -1  # left is counter-clockwise, positive yaw
        out[i] = (x, y, 0.0, math.radians(ATOMIC_TURN_DEG * turns))
    if steps:
        out[len(steps) :] = out[len(steps) - 1]
    return out


def to_waypoints(actions: Iterable[Action], origin: Pose | None = None, t_obs: float = 0.0) -> Waypoints:
    """The discrete actions as an indoor :class:`Waypoints` plan in the body frame of ``origin``."""
    return Waypoints(actions_to_waypoints(actions, NUM_WAYPOINTS), VALID_DIMS[Family.INDOOR], origin or Pose(), t_obs)
