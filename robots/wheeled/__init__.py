"""The differential-drive wheeled base on PyBullet physics (``type: wheeled``)."""

from lab.lazy import lazy_exports

__all__ = ["WheeledRobot"]
__getattr__ = lazy_exports(__name__, {"WheeledRobot": "robots.wheeled.robot"})
