"""The quadruped body of a config's fidelity: the template or the multibody A1."""

from __future__ import annotations

from typing import Any

from robots.quadruped.config import QuadrupedRobotConfig
from robots.quadruped.robot import QuadrupedRobot


def make_quadruped(cfg: QuadrupedRobotConfig, scene: Any) -> Any:
    """The quadruped body of ``cfg.fidelity`` in ``scene``'s world."""
    if cfg.fidelity == "multibody":
        from robots.quadruped.multibody import MultibodyQuadruped  # heavier: the whole A1 plant

        return MultibodyQuadruped(cfg, scene)
    return QuadrupedRobot(cfg, scene)
