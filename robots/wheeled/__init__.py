"""The differential-drive wheeled base on PyBullet physics (``type: wheeled``)."""

from robots.wheeled.robot import WheeledRobot

__all__ = ["WheeledRobot"]
