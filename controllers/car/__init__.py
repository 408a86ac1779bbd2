"""Car trackers: nuPlan's LQR (``lqr``) and pure pursuit (``pure_pursuit``) on the kinematic bicycle."""

from controllers.car.lqr import LQRCarController
from controllers.car.pure_pursuit import PurePursuitController

__all__ = ["LQRCarController", "PurePursuitController"]
