"""The quadrotor's mirror in the scene's PyBullet world: what cameras see and what contact queries test.

Its pose is set from the Drake state after every ``advance``; PyBullet never moves it. It has mass so that
Bullet computes its contacts with static obstacles (two static bodies are never tested), and each sync runs
``performCollisionDetection`` so ``scene.in_collision(body_id)`` is current without stepping the world
(~3 us a sync in an empty scene).
"""

from __future__ import annotations

import math

import numpy as np
import pybullet as p

from robots.uav.config import UavRobotConfig
from robots.uav.model import ARM_WIDTH, BODY_HALF_HEIGHT, PROP_RADIUS

BODY_HALF_SIDE = 0.04  # [m] centre box
PROP_HALF_THICKNESS = 0.004  # [m]
ARM_COLOR = (0.2, 0.2, 0.22, 1.0)
FRONT_COLOR = (0.85, 0.2, 0.15, 1.0)  # the front propeller, so heading is visible in videos
PROP_COLOR = (0.6, 0.6, 0.65, 0.8)


def create_mirror(client: int, cfg: UavRobotConfig) -> int:
    """A "+" frame: two crossed arm boxes, a centre box, four propeller discs (visual only); returns its id."""
    L = cfg.arm_length
    arm_half = [L, ARM_WIDTH / 2, ARM_WIDTH / 2]
    body_half = [BODY_HALF_SIDE, BODY_HALF_SIDE, BODY_HALF_HEIGHT]
    quat_z90 = p.getQuaternionFromEuler([0, 0, math.pi / 2])
    col = p.createCollisionShapeArray(
        [p.GEOM_BOX, p.GEOM_BOX, p.GEOM_BOX],
        halfExtents=[arm_half, arm_half, body_half],
        collisionFramePositions=[[0, 0, 0]] * 3,
        collisionFrameOrientations=[[0, 0, 0, 1], quat_z90, [0, 0, 0, 1]],
        physicsClientId=client,
    )
    tips = [[L, 0, ARM_WIDTH], [0, L, ARM_WIDTH], [-L, 0, ARM_WIDTH], [0, -L, ARM_WIDTH]]  # Drake's rotors 0..3
    vis = p.createVisualShapeArray(
        [p.GEOM_BOX, p.GEOM_BOX, p.GEOM_BOX] + [p.GEOM_CYLINDER] * 4,
        halfExtents=[arm_half, arm_half, body_half] + [[0, 0, 0]] * 4,
        radii=[0, 0, 0] + [PROP_RADIUS] * 4,
        lengths=[0, 0, 0] + [2 * PROP_HALF_THICKNESS] * 4,
        rgbaColors=[ARM_COLOR, ARM_COLOR, ARM_COLOR, FRONT_COLOR] + [PROP_COLOR] * 3,
        visualFramePositions=[[0, 0, 0]] * 3 + tips,
        visualFrameOrientations=[[0, 0, 0, 1], quat_z90] + [[0, 0, 0, 1]] * 5,
        physicsClientId=client,
    )
    body = p.createMultiBody(cfg.mass, col, vis, basePosition=[0, 0, 1], physicsClientId=client)
    # Never asleep (a sleeping body is skipped by the collision pass), no damping: PyBullet does not move it.
    p.changeDynamics(body, -1, activationState=p.ACTIVATION_STATE_DISABLE_SLEEPING, physicsClientId=client)
    return body


def sync_mirror(client: int, body: int, x: np.ndarray) -> None:
    """Put the mirror at the pose of Drake state ``x`` (at rest) and refresh its contacts."""
    quat = p.getQuaternionFromEuler([float(x[3]), float(x[4]), float(x[5])])
    p.resetBasePositionAndOrientation(body, [float(x[0]), float(x[1]), float(x[2])], quat, physicsClientId=client)
    p.resetBaseVelocity(body, [0, 0, 0], [0, 0, 0], physicsClientId=client)
    p.performCollisionDetection(physicsClientId=client)
