"""The quadrotor on Drake's ``QuadrotorPlant`` dynamics (``type: uav``)."""

from lab.lazy import lazy_exports

__all__ = ["UavRobot"]
__getattr__ = lazy_exports(__name__, {"UavRobot": "robots.uav.robot"})
