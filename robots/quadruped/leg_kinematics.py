"""Unitree A1 leg kinematics: forward kinematics, analytic inverse kinematics, foot Jacobian.

All four legs at once, as ``(4, 3)`` arrays in the order FR, FL, RR, RL (rows) x hip abduction, thigh
("upper"), calf ("lower") (columns), matching the URDF of ``pybullet_data/a1/a1.urdf``. Foot positions are
the toe-sphere centres in the trunk frame (x forward, y left, z up) [m].

A leg's chain, from the URDF: the hip joint sits at ``HIP_POSITIONS[i]`` on the trunk and turns about x;
the thigh joint is ``ABDUCTION[i]`` (+-0.08505 m) out along the hip link's y and turns about y, like the knee
0.2 m below it; the toe is 0.2 m below the knee. With ``s1 = sin q1``, ``s12 = sin(q1 + q2)`` and so on::

    x  = -l1 s1 - l2 s12                 (sagittal plane of the leg, before abduction)
    zs = -l1 c1 - l2 c12
    (y, z) = R_x(q0) (d, zs)             (abduction turns the (d, zs) point about the hip's x axis)

Positive thigh angles swing the foot back, the knee bends backwards (``q2 < 0``).
"""

from __future__ import annotations

import numpy as np

LEGS = ("FR", "FL", "RR", "RL")
THIGH = 0.2  # [m] thigh joint to knee joint (URDF FR_lower_joint origin)
CALF = 0.2  # [m] knee joint to toe centre (URDF FR_toe_fixed origin)
TOE_RADIUS = 0.02  # [m] the toe collision sphere
# Hip (abduction) joint positions in the trunk frame [m], and the signed y offset of the thigh joint from it.
HIP_POSITIONS = np.array([[0.183, -0.047, 0.0], [0.183, 0.047, 0.0], [-0.183, -0.047, 0.0], [-0.183, 0.047, 0.0]])
ABDUCTION = np.array([-0.08505, 0.08505, -0.08505, 0.08505])
# Knee range of the URDF [rad]: the IK takes the backward-bending branch inside it.
KNEE_LIMITS = (-2.69653369433, -0.916297857297)


def foot_positions(q: np.ndarray) -> np.ndarray:
    """Toe centres in the trunk frame [m], ``(4, 3)``, at joint angles ``q`` [rad] ``(4, 3)``."""
    q0, q1, q2 = q[:, 0], q[:, 1], q[:, 2]
    q12 = q1 + q2
    x = -THIGH * np.sin(q1) - CALF * np.sin(q12)
    zs = -THIGH * np.cos(q1) - CALF * np.cos(q12)
    c0, s0 = np.cos(q0), np.sin(q0)
    out = np.empty((4, 3))
    out[:, 0] = x
    out[:, 1] = c0 * ABDUCTION - s0 * zs
    out[:, 2] = s0 * ABDUCTION + c0 * zs
    return out + HIP_POSITIONS


def foot_jacobians(q: np.ndarray) -> np.ndarray:
    """``d foot / d q`` in the trunk frame, ``(4, 3, 3)`` (leg, foot axis, joint) [m/rad]."""
    q0, q1, q2 = q[:, 0], q[:, 1], q[:, 2]
    q12 = q1 + q2
    s1, c1, s12, c12 = np.sin(q1), np.cos(q1), np.sin(q12), np.cos(q12)
    c0, s0 = np.cos(q0), np.sin(q0)
    x = -THIGH * s1 - CALF * s12
    zs = -THIGH * c1 - CALF * c12
    y = c0 * ABDUCTION - s0 * zs
    z = s0 * ABDUCTION + c0 * zs
    dzs1, dzs2 = -x, CALF * s12  # d zs / d q1, d zs / d q2
    jac = np.zeros((4, 3, 3))
    jac[:, 0, 1] = zs  # d x / d q1 = -l1 c1 - l2 c12
    jac[:, 0, 2] = -CALF * c12
    jac[:, 1, 0] = -z
    jac[:, 2, 0] = y
    jac[:, 1, 1] = -s0 * dzs1
    jac[:, 2, 1] = c0 * dzs1
    jac[:, 1, 2] = -s0 * dzs2
    jac[:, 2, 2] = c0 * dzs2
    return jac


def leg_ik(p: np.ndarray) -> np.ndarray:
    """Joint angles [rad] ``(4, 3)`` that put the toe centres at ``p`` [m] ``(4, 3)`` (trunk frame).

    Closed form: the abduction angle makes the foot's (y, z) distance from the hip axis agree with the
    thigh-joint offset ``d`` and the sagittal leg length ``L``; the planar two-link problem then gives the knee
    (backward branch, ``q2 < 0``) and thigh. The abduction takes the branch with the toe below the thigh
    joint in the leg's plane (``zs < 0``), the walking workspace. Unreachable targets are projected onto the
    workspace boundary (leg straight, or folded to the knee limit), so the result is always finite.
    """
    r = p - HIP_POSITIONS
    px, py, pz = r[:, 0], r[:, 1], r[:, 2]
    d = ABDUCTION
    ell_sq = np.maximum(py * py + pz * pz - d * d, 1e-12)
    ell = np.sqrt(ell_sq)  # the leg's length projected into its sagittal plane
    # (py, pz) = R_x(q0) (d, -L): q0 is the angle of the foot minus the angle of (d, -L).
    q0 = np.arctan2(pz, py) - np.arctan2(-ell, d)
    q0 = (q0 + np.pi) % (2 * np.pi) - np.pi
    cos_knee = (px * px + ell_sq - THIGH * THIGH - CALF * CALF) / (2 * THIGH * CALF)
    q2 = -np.arccos(np.clip(cos_knee, np.cos(-KNEE_LIMITS[0]), np.cos(-KNEE_LIMITS[1])))
    # Planar 2R with angles measured from -z toward -x: (-x, L) = (l1 s1 + l2 s12, l1 c1 + l2 c12).
    q1 = np.arctan2(-px, ell) - np.arctan2(CALF * np.sin(q2), THIGH + CALF * np.cos(q2))
    return np.stack([q0, q1, q2], axis=1)


def standing_joint_angles(height: float, stance_width: float = 0.0) -> np.ndarray:
    """Joint angles [rad] ``(4, 3)`` that hold the trunk origin ``height`` [m] above a flat floor, level.

    Each toe sits straight below its thigh joint (``stance_width`` [m] further out to the side), its sphere
    touching the floor.
    """
    return leg_ik(nominal_feet(height, stance_width))


def nominal_feet(height: float, stance_width: float = 0.0) -> np.ndarray:
    """Toe centres [m] ``(4, 3)`` of the level stand at trunk ``height`` [m]: below the thigh joints."""
    feet = HIP_POSITIONS.copy()
    feet[:, 1] += ABDUCTION + np.sign(ABDUCTION) * stance_width
    feet[:, 2] = -(height - TOE_RADIUS)
    return feet
