"""The quadrotor on Drake's ``QuadrotorPlant`` dynamics (``type: uav``)."""

from robots.uav.robot import UavRobot

__all__ = ["UavRobot"]
