"""Quadrotor tracking: geometric SE(3) control and Drake's time-varying LQR, on Drake's rotor layout."""

from lab.lazy import lazy_exports

__all__ = ["SE3Controller", "TVLQRController"]
__getattr__ = lazy_exports(
    __name__, {"SE3Controller": "controllers.quadrotor.se3", "TVLQRController": "controllers.quadrotor.tvlqr"}
)
