"""The quadruped (``type: quadruped``): the Unitree A1 on Drake, at one of two fidelities.

``template`` (:class:`QuadrupedRobot`) is a reduced-order Drake LeafSystem of the locomotion controller's
twist response; ``multibody`` (:class:`robots.quadruped.multibody.MultibodyQuadruped`) is the A1 on Drake's
MultibodyPlant walked by the trot controller of ``controllers.legged.locomotion``. Both take the same
``TwistCommand`` interface and mirror the A1 into the scene's PyBullet world.
"""

from __future__ import annotations

from typing import Any

from lab.config.schema import QuadrupedRobotConfig
from robots import ROBOTS
from robots.quadruped.robot import QuadrupedRobot

__all__ = ["QuadrupedRobot", "make_quadruped"]


@ROBOTS.register("quadruped")
def make_quadruped(cfg: QuadrupedRobotConfig, scene: Any) -> Any:
    """The quadruped body of ``cfg.fidelity`` in ``scene``'s world."""
    if cfg.fidelity == "multibody":
        from robots.quadruped.multibody import MultibodyQuadruped  # heavier: the whole A1 plant

        return MultibodyQuadruped(cfg, scene)
    return QuadrupedRobot(cfg, scene)
