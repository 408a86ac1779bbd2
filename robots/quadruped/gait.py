"""What the trot adds to the template's planar motion: body bob, sway, roll and pitch, and leg angles.

The template's state is the gait-averaged body; the reported pose is that plus the oscillation of a trot
(two footfalls per cycle: height bobs at twice the gait frequency, the body sways and rolls once per cycle)
and the tilt that accelerating produces (load moves to the hind or outer legs, the body pitches or rolls
against the acceleration by a fraction ``TILT_GAIN`` of the angle a free pendulum would take). Amplitudes
scale with the gait's ``activity``, so a standing robot does not oscillate.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from robots.quadruped.config import QuadrupedRobotConfig
from robots.quadruped.template import activity

G = 9.81  # [m/s^2]
TILT_GAIN = 0.3  # tilt = atan(TILT_GAIN * a / g): ~3.5 deg at 2 m/s^2, as an A1 pitches when it speeds up
ROLL_OSC = 0.02  # [rad] roll amplitude of a trot (~1 deg)
PITCH_OSC = 0.01  # [rad] pitch amplitude of a trot
# Standing leg angles [rad]: thigh and knee put the toe sphere (r = 0.02 m) on the floor below the hip at
# base height 0.28 m (two 0.2 m segments: 0.4 cos(0.86) = 0.26).
THIGH0, CALF0 = 0.86, -1.72
THIGH_SWING, CALF_LIFT = 0.25, 0.5  # [rad] cosmetic trot amplitudes


@dataclass(frozen=True)
class GaitOffsets:
    """Oscillation and tilt added to the averaged body: height [m], body-frame sway [m], roll, pitch [rad]."""

    dz: float
    sway: float
    roll: float
    pitch: float


def offsets(cfg: QuadrupedRobotConfig, x: list[float], acc: tuple[float, float, float]) -> GaitOffsets:
    """The offsets at template state ``x`` with body-frame accelerations ``acc`` (see ``accelerations``)."""
    v_f, v_l, w, phase = x[3], x[4], x[5], x[6]
    k = activity(v_f, v_l, w)
    # Acceleration of the body in its own (rotating) frame: the commanded change plus the centripetal part.
    a_fwd = acc[0] - v_l * w
    a_lat = acc[1] + v_f * w
    return GaitOffsets(
        dz=cfg.bob * k * math.sin(2 * phase),
        sway=cfg.sway * k * math.sin(phase),
        # Roll positive lifts the left side: a left (centripetal) acceleration rolls the body out, to the right.
        roll=ROLL_OSC * k * math.sin(phase) + math.atan(TILT_GAIN * a_lat / G),
        # Pitch positive is nose down: speeding up loads the hind legs and lifts the nose.
        pitch=PITCH_OSC * k * math.sin(2 * phase) - math.atan(TILT_GAIN * a_fwd / G),
    )


def leg_angles(x: list[float]) -> list[float]:
    """Twelve joint angles (FR, FL, RR, RL x hip, thigh, calf) [rad] of a trot at the template's phase.

    Diagonal pairs (FR + RL, FL + RR) swing together, half a cycle apart; a leg lifts its foot while it
    swings forward. Cosmetic only: nothing reads them but the renderer and the contact test.
    """
    k = activity(x[3], x[4], x[5])
    out: list[float] = []
    for offset in (0.0, math.pi, math.pi, 0.0):  # FR, FL, RR, RL
        s = math.sin(x[6] + offset)
        out += [0.0, THIGH0 - THIGH_SWING * k * s, CALF0 - CALF_LIFT * k * max(0.0, s)]
    return out
