"""The quadruped's mirror in the scene's PyBullet world: the Unitree A1 of ``pybullet_data``, posed each step.

Its base pose and joint angles are set from the template after every ``advance``; PyBullet never moves it
(fixed base). The trunk is given mass because Bullet never tests two static bodies against each other (the
legs have mass already), and each sync runs ``performCollisionDetection`` so ``scene.in_collision(body_id)``
is current without stepping the world.
"""

from __future__ import annotations

import os

import numpy as np
import pybullet as p
import pybullet_data

TRUNK_MASS = 4.7  # [kg] the A1's trunk (the URDF's value, which a fixed base loses)
LEG_JOINTS = tuple(f"{leg}_{j}_joint" for leg in ("FR", "FL", "RR", "RL") for j in ("hip", "upper", "lower"))


class A1Mirror:
    """The A1 body in ``client``; ``sync`` puts its trunk origin at a pose and its legs at given angles."""

    def __init__(self, client: int) -> None:
        self.client = client
        path = os.path.join(pybullet_data.getDataPath(), "a1", "a1.urdf")
        self.body_id = p.loadURDF(path, [0, 0, 0.3], useFixedBase=True, physicsClientId=client)
        p.changeDynamics(
            self.body_id,
            -1,
            mass=TRUNK_MASS,
            activationState=p.ACTIVATION_STATE_DISABLE_SLEEPING,  # a sleeping body is skipped by collisions
            physicsClientId=client,
        )
        names = {
            p.getJointInfo(self.body_id, j, physicsClientId=client)[1].decode(): j
            for j in range(p.getNumJoints(self.body_id, physicsClientId=client))
        }
        self.joints = [names[n] for n in LEG_JOINTS]
        # PyBullet places a base by its inertial frame, which sits this far from the trunk origin [m].
        self.com_offset = np.asarray(p.getDynamicsInfo(self.body_id, -1, physicsClientId=client)[3])

    def sync(self, position: tuple[float, float, float], rpy: tuple[float, float, float], legs: list[float]) -> None:
        """Trunk origin at ``position`` [m] with ``rpy`` [rad], legs at ``legs`` [rad]; refresh contacts."""
        cid = self.client
        quat = p.getQuaternionFromEuler(rpy)
        rot = np.asarray(p.getMatrixFromQuaternion(quat)).reshape(3, 3)
        com = np.asarray(position) + rot @ self.com_offset
        p.resetBasePositionAndOrientation(self.body_id, com.tolist(), quat, physicsClientId=cid)
        p.resetJointStatesMultiDof(self.body_id, self.joints, [[q] for q in legs], physicsClientId=cid)
        p.performCollisionDetection(physicsClientId=cid)

    def trunk_origin(self) -> np.ndarray:
        """Where the trunk origin is now [m] (the inertial frame moved back by its offset)."""
        pos, quat = p.getBasePositionAndOrientation(self.body_id, physicsClientId=self.client)
        rot = np.asarray(p.getMatrixFromQuaternion(quat)).reshape(3, 3)
        return np.asarray(pos) - rot @ self.com_offset
