"""Differential flatness of a quadrotor: attitude, body rates and body angular acceleration from a force.

A quadrotor's thrust points along its body z axis, so a desired force ``F`` (world frame, [N]) fixes
``b3 = F / |F|``; the yaw ``psi`` fixes the heading ``b1c = (cos psi, sin psi, 0)``, and
``b2 = unit(b3 x b1c)``, ``b1 = b2 x b3`` (Lee, Leok, McClamroch 2010, eq. 13-14; Mellinger and Kumar 2011).
With the first two time derivatives of ``F`` and ``psi`` the rotation's derivatives follow by the chain rule,
and with them the desired body angular velocity ``Omega`` (``R' = R hat(Omega)``) and acceleration.

Also the roll-pitch-yaw conversions of Drake's ``QuadrotorPlant`` (``R = Rz(yaw) Ry(pitch) Rx(roll)``).
"""

from __future__ import annotations

import math

import numpy as np

# Three-vectors are plain float tuples here: this runs every control step, and numpy's per-call overhead on
# 3-vectors (np.cross costs ~40 us) would dominate the whole closed loop.
Vec = tuple[float, float, float]


def _cross(a: Vec, b: Vec) -> Vec:
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def _dot(a: Vec, b: Vec) -> float:
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def _lin2(ka: float, a: Vec, kb: float, b: Vec) -> Vec:
    """``ka a + kb b``."""
    return (ka * a[0] + kb * b[0], ka * a[1] + kb * b[1], ka * a[2] + kb * b[2])


def _lin3(ka: float, a: Vec, kb: float, b: Vec, kc: float, c: Vec) -> Vec:
    """``ka a + kb b + kc c``."""
    return (
        ka * a[0] + kb * b[0] + kc * c[0],
        ka * a[1] + kb * b[1] + kc * c[1],
        ka * a[2] + kb * b[2] + kc * c[2],
    )


def _unit(v: Vec, dv: Vec, ddv: Vec) -> tuple[Vec, Vec, Vec]:
    """``u = v / |v|`` and its first two time derivatives, from ``v`` and its derivatives."""
    inv = 1.0 / math.sqrt(_dot(v, v))
    u = (v[0] * inv, v[1] * inv, v[2] * inv)
    u_dv = _dot(u, dv)
    du = _lin2(inv, dv, -u_dv * inv, u)
    ddu = _lin3(inv, ddv, -2.0 * u_dv * inv, du, -(_dot(du, dv) + _dot(u, ddv)) * inv, u)
    return u, du, ddu


def attitude_from_force(
    force: Vec | np.ndarray,
    d_force: Vec | np.ndarray,
    dd_force: Vec | np.ndarray,
    yaw: float,
    yaw_rate: float,
    yaw_acc: float,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Desired rotation ``R_d`` (body to world), body angular velocity [rad/s] and acceleration [rad/s^2].

    Args:
        force: Desired force [N], world frame (must not be zero), and its first two derivatives.
        yaw: Desired yaw [rad] with its rate [rad/s] and acceleration [rad/s^2].

    ``b3`` must not be parallel to the heading ``b1c`` (tilt of 90 deg); callers limit the tilt well below.
    """
    f, df, ddf = (tuple(v.tolist()) if isinstance(v, np.ndarray) else v for v in (force, d_force, dd_force))
    b3, db3, ddb3 = _unit(f, df, ddf)
    c, s = math.cos(yaw), math.sin(yaw)
    h, h_perp = (c, s, 0.0), (-s, c, 0.0)
    dh = (yaw_rate * h_perp[0], yaw_rate * h_perp[1], 0.0)
    ddh = _lin2(yaw_acc, h_perp, -yaw_rate * yaw_rate, h)
    C = _cross(b3, h)
    dC = _lin2(1.0, _cross(db3, h), 1.0, _cross(b3, dh))
    ddC = _lin3(1.0, _cross(ddb3, h), 2.0, _cross(db3, dh), 1.0, _cross(b3, ddh))
    b2, db2, ddb2 = _unit(C, dC, ddC)
    b1 = _cross(b2, b3)
    db1 = _lin2(1.0, _cross(db2, b3), 1.0, _cross(b2, db3))
    ddb1 = _lin3(1.0, _cross(ddb2, b3), 2.0, _cross(db2, db3), 1.0, _cross(b2, ddb3))
    # hat(Omega) = R^T R' has entries b_i . b_j'; hat(Omega)' = R^T R'' - hat(Omega)^2, and hat(Omega)^2 is
    # symmetric, so Omega' is the skew part of R^T R'' alone. Both are read off as dot products.
    omega = (
        0.5 * (_dot(b3, db2) - _dot(b2, db3)),
        0.5 * (_dot(b1, db3) - _dot(b3, db1)),
        0.5 * (_dot(b2, db1) - _dot(b1, db2)),
    )
    d_omega = (
        0.5 * (_dot(b3, ddb2) - _dot(b2, ddb3)),
        0.5 * (_dot(b1, ddb3) - _dot(b3, ddb1)),
        0.5 * (_dot(b2, ddb1) - _dot(b1, ddb2)),
    )
    return np.array([b1, b2, b3]).T, np.array(omega), np.array(d_omega)


def rotation_from_rpy(roll: float, pitch: float, yaw: float) -> np.ndarray:
    """``Rz(yaw) Ry(pitch) Rx(roll)``, body to world."""
    cr, sr, cp, sp, cy, sy = (math.cos(roll), math.sin(roll), math.cos(pitch), math.sin(pitch), math.cos(yaw),
                              math.sin(yaw))  # fmt: skip
    return np.array(
        [
            [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
            [-sp, cp * sr, cp * cr],
        ]
    )


def rpy_from_rotation(R: np.ndarray) -> tuple[float, float, float]:
    """Roll, pitch, yaw [rad] of ``R = Rz Ry Rx`` (pitch in ``[-pi/2, pi/2]``)."""
    pitch = math.asin(max(-1.0, min(1.0, -R[2, 0])))
    return math.atan2(R[2, 1], R[2, 2]), pitch, math.atan2(R[1, 0], R[0, 0])


def rpy_rates(roll: float, pitch: float, yaw: float, omega_world: np.ndarray) -> np.ndarray:
    """Roll-pitch-yaw rates [rad/s] of a world-frame angular velocity (inverse of Drake's
    ``rpydot2angularvel``; singular at pitch = +-90 deg)."""
    cy, sy, cp, sp = math.cos(yaw), math.sin(yaw), math.cos(pitch), math.sin(pitch)
    wx, wy, wz = omega_world
    rd = (cy * wx + sy * wy) / cp
    pd = -sy * wx + cy * wy
    return np.array([rd, pd, wz + sp * rd])
