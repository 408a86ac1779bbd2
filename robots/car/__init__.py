"""The car (``type: car``): highway-env's kinematic bicycle, in a driving scene or on a private road."""

from lab.lazy import lazy_exports

__all__ = ["CarRobot"]
__getattr__ = lazy_exports(__name__, {"CarRobot": "robots.car.robot"})
