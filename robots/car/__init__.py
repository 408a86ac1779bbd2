"""The car (``type: car``): highway-env's kinematic bicycle, in a driving scene or on a private road."""

from robots.car.robot import CarRobot

__all__ = ["CarRobot"]
