"""Driving scenes (``type: driving``): highway-env scenarios with their PyBullet mirror."""

from scenes.driving.scene import DrivingScene

__all__ = ["DrivingScene"]
