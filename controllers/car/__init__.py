"""Car trackers: nuPlan's LQR (``lqr``) and pure pursuit (``pure_pursuit``) on the kinematic bicycle."""

from lab.lazy import lazy_exports

__all__ = ["LQRCarController", "PurePursuitController"]
__getattr__ = lazy_exports(
    __name__, {"LQRCarController": "controllers.car.lqr", "PurePursuitController": "controllers.car.pure_pursuit"}
)
