"""The quadruped (``type: quadruped``): a Drake template of the twist response, mirrored as a Unitree A1."""

from robots.quadruped.robot import QuadrupedRobot

__all__ = ["QuadrupedRobot"]
