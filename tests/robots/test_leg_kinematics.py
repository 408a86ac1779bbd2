"""A1 leg kinematics: FK(IK(p)) == p, the Jacobian against finite differences, FK against Drake's plant."""

from __future__ import annotations

import numpy as np
import pytest

from robots.quadruped.leg_kinematics import (
    ABDUCTION,
    CALF,
    HIP_POSITIONS,
    THIGH,
    TOE_RADIUS,
    foot_jacobians,
    foot_positions,
    leg_ik,
    nominal_feet,
    standing_joint_angles,
)

RNG = np.random.default_rng(7)


def random_angles(n: int) -> list[np.ndarray]:
    """``n`` sets of (4, 3) joint angles in the walking workspace: hips +-0.6, thighs -0.5..1.8, knees
    -2.6..-1.0, with every toe at least 5 cm below its thigh joint in the leg's plane (above that, the
    abduction has a second, flipped solution the IK does not take)."""
    out: list[np.ndarray] = []
    while len(out) < n:
        q = np.column_stack([RNG.uniform(-0.6, 0.6, 4), RNG.uniform(-0.5, 1.8, 4), RNG.uniform(-2.6, -1.0, 4)])
        sagittal_z = -THIGH * np.cos(q[:, 1]) - CALF * np.cos(q[:, 1] + q[:, 2])
        if np.all(sagittal_z < -0.05):
            out.append(q)
    return out


def test_standing_pose_puts_toes_below_the_thigh_joints():
    q = standing_joint_angles(0.28)
    feet = foot_positions(q)
    assert np.allclose(feet[:, 0], HIP_POSITIONS[:, 0], atol=1e-12)
    assert np.allclose(feet[:, 1], HIP_POSITIONS[:, 1] + ABDUCTION, atol=1e-12)
    assert np.allclose(feet[:, 2], -(0.28 - TOE_RADIUS), atol=1e-12)
    # Two 0.2 m segments folded symmetrically to 0.26 m: knee = -2 thigh, hips straight.
    assert np.allclose(q[:, 0], 0.0) and np.allclose(q[:, 2], -2 * q[:, 1])
    assert q[0, 1] == pytest.approx(np.arccos(0.26 / 0.4), abs=1e-12)


@pytest.mark.parametrize("q", random_angles(20))
def test_fk_of_ik_is_identity_in_the_workspace(q):
    p = foot_positions(q)
    q_ik = leg_ik(p)
    assert np.abs(foot_positions(q_ik) - p).max() < 1e-9
    assert np.abs(q_ik - q).max() < 1e-9  # one branch (knee backwards) covers this range


def test_ik_of_unreachable_targets_stays_finite():
    far = nominal_feet(0.28)
    far[:, 2] = -0.6  # 0.6 m below the hips: longer than the 0.4 m leg
    q = leg_ik(far)
    assert np.isfinite(q).all() and np.all(q[:, 2] <= -0.916)  # knee clamped to its URDF limit


@pytest.mark.parametrize("q", random_angles(5))
def test_jacobian_matches_finite_differences(q):
    jac = foot_jacobians(q)
    eps = 1e-6
    for j in range(3):
        dq = np.zeros((4, 3))
        dq[:, j] = eps
        numeric = (foot_positions(q + dq) - foot_positions(q - dq)) / (2 * eps)
        assert np.abs(jac[:, :, j] - numeric).max() < 1e-8


def test_fk_and_ik_agree_with_drakes_plant():
    """Drake's own forward kinematics of the A1 URDF (trunk at the origin) gives the same toe centres."""
    from robots.quadruped.a1_plant import TOES, build_a1
    from robots.quadruped.config import QuadrupedMultibodyConfig

    a1 = build_a1(QuadrupedMultibodyConfig())
    plant, ctx = a1.plant, a1.context
    for q in [*random_angles(3), standing_joint_angles(0.28)]:
        x = np.zeros(plant.num_positions())
        x[0] = 1.0  # identity quaternion: the trunk frame is the world frame
        x[a1.q_joints] = q.ravel()
        plant.SetPositions(ctx, x)
        drake_feet = np.array([plant.GetBodyByName(name).EvalPoseInWorld(ctx).translation() for name in TOES])
        assert np.abs(foot_positions(q) - drake_feet).max() < 1e-12
        assert np.abs(leg_ik(drake_feet) - q).max() < 1e-9
