"""Tracking controllers, one module per body family. Importing this package imports no simulator."""

from __future__ import annotations

from typing import Any

from lab.protocols import Controller
from lab.registry import Registry

CONTROLLERS: Registry[Any] = Registry("controller")
CONTROLLERS.register_lazy("unicycle", "controllers.unicycle:UnicycleController")
CONTROLLERS.register_lazy("se3", "controllers.quadrotor:SE3Controller")
CONTROLLERS.register_lazy("tvlqr", "controllers.quadrotor:TVLQRController")
CONTROLLERS.register_lazy("twist_tracker", "controllers.legged:TwistTracker")
CONTROLLERS.register_lazy("lqr", "controllers.car:LQRCarController")
CONTROLLERS.register_lazy("pure_pursuit", "controllers.car:PurePursuitController")


def make(cfg: Any) -> Controller:
    """Build the controller of config section ``cfg``."""
    return CONTROLLERS.get(cfg.type)(cfg)
