"""Tracking controllers for legged bodies driven through a body-twist interface."""

from lab.lazy import lazy_exports

__all__ = ["TwistTracker"]
__getattr__ = lazy_exports(__name__, {"TwistTracker": "controllers.legged.twist_tracker"})
