"""The nominal state and input of Drake's ``QuadrotorPlant`` along a timed reference, by differential flatness.

For every sample of the reference (world ``x, y, z, yaw`` with velocity, acceleration and jerk; snap by
finite differences of the jerk) the desired force ``F = m (a + g e3)`` and its derivatives give the attitude,
body rates and body angular acceleration (:mod:`controllers.quadrotor.flatness`); from those:

- the plant state ``x0 = (xyz, rpy, xyz', rpy')``, yaw unwrapped along the reference's own yaw;
- the plant input ``u0 = mix(|F|, J dOmega + Omega x J Omega) / kF``, unsaturated (the exact inverse).
"""

from __future__ import annotations

import math

import numpy as np

from controllers.quadrotor.flatness import attitude_from_force, rpy_from_rotation, rpy_rates
from controllers.quadrotor.params import QuadrotorParams, mix
from lab.timing.reference import TimedReference
from lab.types import wrap_angle

E3 = np.array([0.0, 0.0, 1.0])


MIN_THRUST_FRACTION = 0.2  # least vertical force of the nominal, share of the weight


def nominal(
    reference: TimedReference, params: QuadrotorParams, max_tilt: float = 1.0
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Sample times [s] ``(K,)``, nominal states ``(12, K)`` and plant inputs ``(4, K)`` along ``reference``.

    Where the reference asks for more tilt than ``max_tilt`` [rad] (or for less than ``MIN_THRUST_FRACTION``
    of the weight upwards) the nominal force is limited, with its derivatives scaled alike: an infeasible
    reference then gets a nominal that is merely wrong, not one at the plant's gimbal lock (pitch 90 deg),
    where the Riccati solve would fail.
    """
    tan_tilt = math.tan(max_tilt)
    m, g, J = params.mass, params.gravity, np.asarray(params.inertia, float)
    q, qd, qdd = reference.q, reference.qd, reference.qdd
    jerk = reference.qddd if reference.qddd is not None else np.zeros_like(q)
    snap = np.gradient(jerk, reference.dt, axis=0) if len(q) > 1 else np.zeros_like(q)
    n = len(q)
    X, U = np.zeros((12, n)), np.zeros((4, n))
    for k in range(n):
        force, d_force, dd_force = m * (qdd[k, :3] + g * E3), m * jerk[k, :3], m * snap[k, :3]
        fz = max(force[2], MIN_THRUST_FRACTION * m * g)
        scale = min(1.0, fz * tan_tilt / max(math.hypot(force[0], force[1]), 1e-12))
        if scale < 1.0 or fz != force[2]:
            force = np.array([scale * force[0], scale * force[1], fz])
            d_force, dd_force = scale * d_force, scale * dd_force
        R, w, dw = attitude_from_force(force, d_force, dd_force, q[k, 3], qd[k, 3], qdd[k, 3])
        roll, pitch, yaw = rpy_from_rotation(R)
        yaw = q[k, 3] + float(wrap_angle(yaw - q[k, 3]))
        X[:3, k], X[3:6, k], X[6:9, k] = q[k, :3], (roll, pitch, yaw), qd[k, :3]
        X[9:, k] = rpy_rates(roll, pitch, yaw, R @ w)
        moment = J * dw + np.cross(w, J * w)  # offline: numpy speed does not matter here
        U[:, k] = mix(float(force @ R[:, 2]), moment, params) / params.k_f
    return reference.times, X, U


def yaw_frame(yaw: float) -> np.ndarray:
    """The 12x12 map of a state error into the frame turned by ``yaw`` about z (positions and velocities
    rotated by ``-yaw``; angles and their rates unchanged: at hover ``Rz(yaw) Ry Rx`` keeps roll and pitch)."""
    c, s = np.cos(yaw), np.sin(yaw)
    rot = np.array([[c, s], [-s, c]])
    T = np.eye(12)
    T[0:2, 0:2] = rot
    T[6:8, 6:8] = rot
    return T
