"""Tracking controllers, one package per body family. Importing this package imports no simulator.

A controller is a module with its class plus its section in the package's ``config.py``, and one
``CONTROLLERS.add`` line below.
"""

from __future__ import annotations

from typing import Any

from lab.protocols import Controller
from lab.registry import Registry

CONTROLLERS: Registry[Any] = Registry("controller", default="unicycle")
CONTROLLERS.add(
    "unicycle",
    config="controllers.unicycle.config:UnicycleControllerConfig",
    factory="controllers.unicycle.controller:UnicycleController",
)
CONTROLLERS.add(
    "twist_tracker",
    config="controllers.legged.config:TwistTrackerConfig",
    factory="controllers.legged.twist_tracker:TwistTracker",
)
CONTROLLERS.add(
    "se3", config="controllers.quadrotor.config:SE3ControllerConfig", factory="controllers.quadrotor.se3:SE3Controller"
)
CONTROLLERS.add(
    "tvlqr",
    config="controllers.quadrotor.config:TVLQRControllerConfig",
    factory="controllers.quadrotor.tvlqr:TVLQRController",
)
CONTROLLERS.add(
    "lqr", config="controllers.car.config:LQRCarControllerConfig", factory="controllers.car.lqr:LQRCarController"
)
CONTROLLERS.add(
    "pure_pursuit",
    config="controllers.car.config:PurePursuitControllerConfig",
    factory="controllers.car.pure_pursuit:PurePursuitController",
)


def make(cfg: Any) -> Controller:
    """Build the controller of config section ``cfg``."""
    return CONTROLLERS.get(cfg.type)(cfg)


def default_config(key: str) -> Any:
    """The default config section of the controller registered as ``key``."""
    return CONTROLLERS.config(key)()
