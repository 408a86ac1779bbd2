"""Quadrotor tracking: geometric SE(3) control and Drake's time-varying LQR, on Drake's rotor layout."""

from controllers.quadrotor.se3 import SE3Controller
from controllers.quadrotor.tvlqr import TVLQRController

__all__ = ["SE3Controller", "TVLQRController"]
