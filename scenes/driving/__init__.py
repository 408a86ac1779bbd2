"""Driving scenes (``type: driving``): highway-env scenarios with their PyBullet mirror."""

from lab.lazy import lazy_exports

__all__ = ["DrivingScene"]
__getattr__ = lazy_exports(__name__, {"DrivingScene": "scenes.driving.scene"})
