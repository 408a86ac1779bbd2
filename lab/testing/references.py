"""Standard analytic references for controller tests: line, circle, figure-eight, step, helix, turn.

Each is a curve ``f(u)`` with exact derivatives, traversed with a phase ``u(t)`` whose rate ramps up from
rest and back down to rest with a quintic smoothstep (continuous acceleration, bounded jerk), so a body
starting at rest can follow it from the first sample. Position derivatives follow by the chain rule and are
exact; yaw is the heading of the curve's horizontal tangent, and its rate, acceleration and jerk are exact
too.

Every reference starts at the origin heading along +x in its own frame; ``start`` places that frame in the
world (its x, y, z and yaw). Curves turn left (counter-clockwise) unless said otherwise.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

from lab.timing.reference import TimedReference
from lab.types import Pose

# f(u) -> (f, f', f'', f''', f'''') each (K, 3): position and its first four derivatives in the curve parameter
# (the fourth gives the exact yaw jerk).
Curve = Callable[[np.ndarray], tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]]

DT = 0.01  # [s] default sample step
RAMP = 2.0  # [s] default speed-up (and slow-down) time: peak acceleration 1.875 * speed / RAMP


def _smoothstep(tau: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Integral, value, first and second derivative of the quintic smoothstep on ``tau`` in [0, 1]."""
    t = np.clip(tau, 0.0, 1.0)
    integral = 2.5 * t**4 - 3 * t**5 + t**6
    value = 10 * t**3 - 15 * t**4 + 6 * t**5
    d1 = 30 * t**2 - 60 * t**3 + 30 * t**4
    d2 = 60 * t - 180 * t**2 + 120 * t**3
    return integral, value, d1, d2


def phase(t: np.ndarray, rate: float, duration: float, ramp: float) -> tuple[np.ndarray, ...]:
    """Phase ``u(t)`` and its three time derivatives: rate ``rate`` [1/s] between a smooth start and stop.

    The phase covers ``rate * (duration - ramp)`` in all; ``ramp`` is shortened to ``duration / 2`` when the
    two ramps would overlap.
    """
    ramp = min(ramp, duration / 2)
    if ramp <= 0:
        return rate * t, np.full_like(t, rate), np.zeros_like(t), np.zeros_like(t)
    total = rate * (duration - ramp)
    up, down = t < ramp, t > duration - ramp
    i_up, v_up, a_up, j_up = _smoothstep(t / ramp)
    i_dn, v_dn, a_dn, j_dn = _smoothstep((duration - t) / ramp)
    u = np.where(up, rate * ramp * i_up, np.where(down, total - rate * ramp * i_dn, rate * (t - ramp / 2)))
    ud = rate * np.where(up, v_up, np.where(down, v_dn, 1.0))
    udd = rate / ramp * np.where(up, a_up, np.where(down, -a_dn, 0.0))
    uddd = rate / ramp**2 * np.where(up, j_up, np.where(down, j_dn, 0.0))
    return u, ud, udd, uddd


def from_curve(
    curve: Curve,
    rate: float,
    duration: float,
    *,
    ramp: float = RAMP,
    dt: float = DT,
    start: Pose | None = None,
    name: str = "curve",
    **meta: float,
) -> TimedReference:
    """The :class:`TimedReference` of ``curve`` traversed at phase rate ``rate`` [1/s] for ``duration`` [s].

    The curve must start at the origin with a tangent along +x and never have a zero tangent (yaw follows it).
    """
    t = _grid(duration, dt)
    u, ud, udd, uddd = phase(t, rate, duration, ramp)
    f, f1, f2, f3, f4 = curve(u)
    s1, s2, s3 = ud[:, None], udd[:, None], uddd[:, None]
    pos, vel = f, f1 * s1
    acc = f2 * s1**2 + f1 * s2
    jerk = f3 * s1**3 + 3 * f2 * s1 * s2 + f1 * s3
    # Heading of the horizontal tangent; k = num / den is its rate of change per unit phase, k1 and k2 the
    # first two derivatives of k in the phase.
    (x1, y1), (x2, y2), (x3, y3), (x4, y4) = ((d[:, 0], d[:, 1]) for d in (f1, f2, f3, f4))
    num, num1, num2 = x1 * y2 - y1 * x2, x1 * y3 - y1 * x3, x2 * y3 + x1 * y4 - y2 * x3 - y1 * x4
    den, den1, den2 = x1**2 + y1**2, 2 * (x1 * x2 + y1 * y2), 2 * (x2**2 + x1 * x3 + y2**2 + y1 * y3)
    k = num / den
    k1 = num1 / den - num * den1 / den**2
    k2 = num2 / den - 2 * num1 * den1 / den**2 - num * den2 / den**2 + 2 * num * den1**2 / den**3
    yaw = np.unwrap(np.arctan2(y1, x1))
    yaw_rate = k * ud
    yaw_acc = k1 * ud**2 + k * udd
    yaw_jerk = k2 * ud**3 + 3 * k1 * ud * udd + k * uddd
    q = np.column_stack([pos, yaw])
    qd = np.column_stack([vel, yaw_rate])
    qdd = np.column_stack([acc, yaw_acc])
    qddd = np.column_stack([jerk, yaw_jerk])
    q, qd, qdd, qddd = (_place(a, start or Pose(), i == 0) for i, a in enumerate((q, qd, qdd, qddd)))
    return TimedReference(0.0, dt, q, qd, qdd, status="analytic", qddd=qddd, meta={"name": name, **meta})


def _grid(duration: float, dt: float) -> np.ndarray:
    """Sample times [s] from 0 to the first grid point at or after ``duration`` (the phase is at rest there)."""
    return dt * np.arange(max(1, math.ceil(duration / dt - 1e-9)) + 1)


def _place(a: np.ndarray, start: Pose, is_position: bool) -> np.ndarray:
    """Rows of the curve's frame into the world: rotate by ``start.yaw``, and shift positions and yaw."""
    c, s = math.cos(start.yaw), math.sin(start.yaw)
    out = a.copy()
    out[:, 0], out[:, 1] = c * a[:, 0] - s * a[:, 1], s * a[:, 0] + c * a[:, 1]
    if is_position:
        out += np.array([start.x, start.y, start.z, start.yaw])
    return out


def _zeros(u: np.ndarray) -> np.ndarray:
    return np.zeros((len(u), 3))


def line(
    length: float = 3.0, speed: float = 0.5, *, ramp: float = RAMP, dt: float = DT, start: Pose | None = None
) -> TimedReference:
    """Straight ahead for ``length`` [m] at cruise ``speed`` [m/s], from rest to rest."""
    ramp = min(ramp, length / speed)

    def curve(u: np.ndarray):
        ex = np.column_stack([np.ones_like(u), np.zeros_like(u), np.zeros_like(u)])
        return ex * u[:, None], ex, _zeros(u), _zeros(u), _zeros(u)

    return from_curve(curve, speed, length / speed + ramp, ramp=ramp, dt=dt, start=start, name="line", length=length)


def circle(
    radius: float = 1.0,
    speed: float = 0.5,
    duration: float | None = None,
    *,
    clockwise: bool = False,
    ramp: float = RAMP,
    dt: float = DT,
    start: Pose | None = None,
) -> TimedReference:
    """Around a circle of ``radius`` [m] at ``speed`` [m/s] for ``duration`` [s] (None: one lap plus ramps)."""
    sign = -1.0 if clockwise else 1.0
    duration = 2 * math.pi * radius / speed + ramp if duration is None else duration

    def curve(u: np.ndarray):
        c, s, z = np.cos(u / radius), np.sin(u / radius), np.zeros_like(u)
        f = np.column_stack([radius * s, sign * radius * (1 - c), z])
        f1 = np.column_stack([c, sign * s, z])
        f2 = np.column_stack([-s, sign * c, z]) / radius
        f3 = np.column_stack([-c, -sign * s, z]) / radius**2
        f4 = np.column_stack([s, -sign * c, z]) / radius**3
        return f, f1, f2, f3, f4

    return from_curve(curve, speed, duration, ramp=ramp, dt=dt, start=start, name="circle", radius=radius)


def figure_eight(
    size: float = 2.0,
    period: float = 16.0,
    laps: float = 1.0,
    *,
    ramp: float = RAMP,
    dt: float = DT,
    start: Pose | None = None,
) -> TimedReference:
    """A Gerono lemniscate ``size`` [m] long (lobes ``size / 2`` wide), one lap per ``period`` [s].

    The curve crosses itself at the start; its lobe axis points 45 degrees to the right of the initial
    heading. The peak speed, at the crossing, is ``pi * sqrt(2) * size / period``.
    """
    a, w = size / 2, 2 * math.pi / period
    c45 = math.sqrt(0.5)

    def curve(u: np.ndarray):
        p = u * w  # the phase runs in seconds of the cruise; p in radians
        s1, c1, s2, c2 = np.sin(p), np.cos(p), np.sin(2 * p), np.cos(2 * p)
        z = np.zeros_like(u)
        raw = [
            np.column_stack([a * s1, a / 2 * s2, z]),
            np.column_stack([a * c1, a * c2, z]) * w,
            np.column_stack([-a * s1, -2 * a * s2, z]) * w**2,
            np.column_stack([-a * c1, -4 * a * c2, z]) * w**3,
            np.column_stack([a * s1, 8 * a * s2, z]) * w**4,
        ]
        # Rotate by -45 deg so that the initial tangent (1, 1) points along +x.
        return tuple(np.column_stack([c45 * (r[:, 0] + r[:, 1]), c45 * (r[:, 1] - r[:, 0]), r[:, 2]]) for r in raw)

    return from_curve(
        curve, 1.0, laps * period + ramp, ramp=ramp, dt=dt, start=start, name="figure_eight", size=size, period=period
    )


def helix(
    radius: float = 1.0,
    speed: float = 0.5,
    climb_rate: float = 0.2,
    duration: float | None = None,
    *,
    ramp: float = RAMP,
    dt: float = DT,
    start: Pose | None = None,
) -> TimedReference:
    """A climbing circle (for UAVs): ``speed`` [m/s] horizontally, ``climb_rate`` [m/s] up at cruise."""
    duration = 2 * math.pi * radius / speed + ramp if duration is None else duration
    slope = climb_rate / speed  # metres up per metre along: the climb ramps with the speed

    def curve(u: np.ndarray):
        c, s, z = np.cos(u / radius), np.sin(u / radius), np.zeros_like(u)
        return (
            np.column_stack([radius * s, radius * (1 - c), slope * u]),
            np.column_stack([c, s, np.full_like(u, slope)]),
            np.column_stack([-s, c, z]) / radius,
            np.column_stack([-c, -s, z]) / radius**2,
            np.column_stack([s, -c, z]) / radius**3,
        )

    return from_curve(curve, speed, duration, ramp=ramp, dt=dt, start=start, name="helix", radius=radius)


def step(
    distance: float = 0.5, *, t_step: float = 0.5, duration: float = 4.0, dt: float = DT, start: Pose | None = None
) -> TimedReference:
    """A position step: at rest at the start until ``t_step`` [s], then at rest ``distance`` [m] ahead.

    Velocities are zero throughout (the jump is one sample long), so it tests the pure feedback.
    """
    n = max(1, round(duration / dt))
    t = dt * np.arange(n + 1)
    q = np.zeros((n + 1, 4))
    q[t >= t_step, 0] = distance
    zeros = np.zeros_like(q)
    q = _place(q, start or Pose(), True)
    return TimedReference(
        0.0,
        dt,
        q,
        zeros,
        zeros.copy(),
        status="analytic",
        qddd=zeros.copy(),
        meta={"name": "step", "distance": distance},
    )


def turn(
    angle: float = math.pi / 2, yaw_rate: float = 1.0, *, ramp: float = RAMP, dt: float = DT, start: Pose | None = None
) -> TimedReference:
    """Turn on the spot by ``angle`` [rad] (positive counter-clockwise) at cruise ``yaw_rate`` [rad/s]."""
    ramp = min(ramp, abs(angle) / yaw_rate)
    duration = abs(angle) / yaw_rate + ramp
    t = _grid(duration, dt)
    u, ud, udd, uddd = (math.copysign(1.0, angle) * a for a in phase(t, yaw_rate, duration, ramp))
    zeros = np.zeros((len(t), 3))
    q, qd, qdd, qddd = (np.column_stack([zeros, a]) for a in (u, ud, udd, uddd))
    q = _place(q, start or Pose(), True)
    return TimedReference(0.0, dt, q, qd, qdd, status="analytic", qddd=qddd, meta={"name": "turn", "angle": angle})
