"""What both car trackers share: the bicycle's parameters, and the reference seen from the rear axle.

The lab's references and poses are for the vehicle's centre (highway-env's position). A kinematic bicycle is
tracked at its rear axle, the point that moves along the heading, as nuPlan's tracker does. A bicycle's centre
moves along ``heading + beta`` with ``sin(beta) = rear_to_centre * yaw_rate / speed``, so the heading that fits
a moving reference is its course minus that slip: a reference whose yaw is its course (the analytic test
curves) and one whose yaw is a car's true heading (the driving expert's) map to the same rear-axle path, with
speed ``v . heading`` and curvature ``yaw_rate / speed`` from the reference's own derivatives (nuPlan has to
estimate both from poses).

Lateral errors are measured at the reference point nearest the rear axle, not at the reference point of the
current time: a car that lags along its reference would otherwise read the lag on a curve as a heading error
and cut the corner to remove it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from lab.types import ReferenceSample, RobotState, wrap_angle

MIN_SPEED = 0.5  # [m/s] below this a reference is at rest: its yaw is the heading, curvature uses this speed
NEAREST_BACK = 1.0  # [s] the nearest-point search covers this much of the reference behind the current time
NEAREST_AHEAD = 3.0  # [s] and this much ahead
NEAREST_DT = 0.02  # [s] step of that search


@dataclass(frozen=True)
class Bicycle:
    """Parameters the trackers need: wheelbase and rear-axle offset [m], command limits."""

    wheelbase: float = 5.0  # [m] highway-env: the vehicle length
    rear_to_centre: float = 2.5  # [m]
    steering_max: float = math.pi / 4  # [rad]
    acceleration_max: float = 5.0  # [m/s^2]

    @classmethod
    def of(cls, robot) -> Bicycle:
        """The bicycle of a body with a ``geometry`` like ``robots.car``'s (defaults otherwise)."""
        g = getattr(robot, "geometry", None)
        if g is None or not hasattr(g, "wheelbase"):
            return cls()
        return cls(g.wheelbase, g.rear_to_centre, g.steering_max, g.acceleration_max)

    @property
    def max_curvature(self) -> float:
        """[1/m] tightest curvature of the rear axle at full steering."""
        return math.tan(self.steering_max) / self.wheelbase


@dataclass(frozen=True)
class AxleTrack:
    """Reference rear-axle states at times ``t`` ``(K,)`` [s]: position ``(K, 2)`` [m], heading [rad], speed
    along the heading [m/s], acceleration along it [m/s^2], curvature [1/m], each ``(K,)``."""

    t: np.ndarray
    xy: np.ndarray
    heading: np.ndarray
    speed: np.ndarray
    accel: np.ndarray
    curvature: np.ndarray

    def nearest(self, xy: np.ndarray) -> int:
        """Index of the sample nearest ``xy`` ``(2,)``."""
        return int(np.argmin(np.sum((self.xy - xy) ** 2, axis=1)))


def reference_arrays(reference, sample: ReferenceSample, times: np.ndarray) -> tuple[np.ndarray, ...]:
    """Centre ``position (K, 2), velocity (K, 2), acceleration (K, 2), yaw (K,), yaw_rate (K,), yaw_acc (K,)``
    at ``times``.

    From the whole timed reference when one was set (its linear interpolation, at rest after its end, as
    ``TimedReference.sample``), else from the single sample extrapolated at constant acceleration and yaw rate.
    """
    times = np.asarray(times, dtype=float)
    if reference is None:
        h = times - sample.t
        p0, v0, a0 = (np.asarray(x[:2], dtype=float) for x in (sample.position, sample.velocity, sample.acceleration))
        pos = p0 + h[:, None] * v0 + 0.5 * (h**2)[:, None] * a0
        vel = v0 + h[:, None] * a0
        acc = np.tile(a0, (len(times), 1))
        yaw_rate = sample.yaw_rate + sample.yaw_acc * h
        return (
            pos,
            vel,
            acc,
            sample.yaw + sample.yaw_rate * h + 0.5 * sample.yaw_acc * h**2,
            yaw_rate,
            np.full(len(times), sample.yaw_acc),
        )
    last = len(reference.q) - 1
    u = np.clip((times - reference.t0) / reference.dt, 0.0, last)
    k = np.minimum(u.astype(int), max(last - 1, 0))
    w = (u - k)[:, None]
    k1 = np.minimum(k + 1, last)

    def lerp(a: np.ndarray) -> np.ndarray:
        return (1 - w) * a[k] + w * a[k1]

    q, qd, qdd = lerp(reference.q), lerp(reference.qd), lerp(reference.qdd)
    after = (times - reference.t0) / reference.dt >= last
    qd[after], qdd[after] = 0.0, 0.0
    return q[:, :2], qd[:, :2], qdd[:, :2], q[:, 3], qd[:, 3], qdd[:, 3]


def axle_track(reference, sample: ReferenceSample, times: np.ndarray, bike: Bicycle) -> AxleTrack:
    """The rear-axle view (see the module docstring) of the reference at ``times`` [s].

    The heading is the course ``chi`` less the slip ``beta = asin(l_r omega / v)``; its rate, which the
    curvature ``kappa = (chi' - beta') / v_axle`` is made of, is the course's turn rate
    ``(v x a) / v^2`` less the slip's rate ``l_r (omega' v - omega v') / (v^2 cos(beta))``.
    """
    pos, vel, acc, yaw, yaw_rate, yaw_acc = reference_arrays(reference, sample, times)
    v_c = np.hypot(vel[:, 0], vel[:, 1])
    moving = v_c > MIN_SPEED
    v_safe = np.maximum(v_c, MIN_SPEED)
    course = np.arctan2(vel[:, 1], vel[:, 0])
    backwards = np.cos(course - yaw) < 0  # a reversing reference
    course = np.where(backwards, course + np.pi, course)
    sin_beta = np.clip(bike.rear_to_centre * yaw_rate / v_safe, -0.9, 0.9)
    beta = np.arcsin(sin_beta)
    heading = np.where(moving, course - beta, yaw)
    heading = yaw + wrap_angle(heading - yaw)
    c, s = np.cos(heading), np.sin(heading)
    speed = vel[:, 0] * c + vel[:, 1] * s
    tangential = (acc[:, 0] * vel[:, 0] + acc[:, 1] * vel[:, 1]) / v_safe  # d|v|/dt
    # d(speed)/dt: the tangential part of the acceleration, not its projection on the heading (which would mix
    # in the centripetal part through the slip)
    accel = np.where(moving, tangential * np.cos(beta) * np.sign(speed), acc[:, 0] * c + acc[:, 1] * s)
    course_rate = (vel[:, 0] * acc[:, 1] - vel[:, 1] * acc[:, 0]) / v_safe**2
    beta_rate = bike.rear_to_centre * (yaw_acc * v_safe - yaw_rate * tangential) / (v_safe**2 * np.cos(beta))
    heading_rate = np.where(moving, course_rate - beta_rate, yaw_rate)
    curvature = heading_rate / np.maximum(np.abs(speed), MIN_SPEED)
    curvature = np.clip(curvature, -bike.max_curvature, bike.max_curvature)
    xy = pos - bike.rear_to_centre * np.stack([c, s], axis=1)
    return AxleTrack(np.asarray(times, dtype=float), xy, heading, speed, accel, curvature)


def nearest_time(reference, sample: ReferenceSample, xy: np.ndarray, bike: Bicycle) -> float:
    """Reference time [s] whose rear-axle point is nearest ``xy``, within the search window around ``sample.t``."""
    times = sample.t + np.arange(-NEAREST_BACK, NEAREST_AHEAD + 1e-9, NEAREST_DT)
    if reference is not None:
        times = times[times >= reference.t0] if np.any(times >= reference.t0) else times[-1:]
    track = axle_track(reference, sample, times, bike)
    return float(times[track.nearest(xy)])


def rear_axle(state: RobotState, rear_to_centre: float) -> tuple[np.ndarray, float, float]:
    """The body's rear-axle position ``(2,)`` [m], heading [rad] and speed along the heading [m/s]."""
    yaw = state.pose.yaw
    xy = state.pose.xy - rear_to_centre * np.array([math.cos(yaw), math.sin(yaw)])
    return xy, yaw, state.body_velocity()[0]


def lateral_errors(xy: np.ndarray, yaw: float, ref_xy: np.ndarray, ref_yaw: float) -> tuple[float, float]:
    """nuPlan's lateral error (left of the reference positive) [m] and heading error (ego minus reference) [rad]."""
    dx, dy = xy - ref_xy
    return float(-dx * math.sin(ref_yaw) + dy * math.cos(ref_yaw)), float(wrap_angle(yaw - ref_yaw))
