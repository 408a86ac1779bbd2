"""Tracking controllers for legged bodies driven through a body-twist interface."""

from controllers.legged.twist_tracker import TwistTracker

__all__ = ["TwistTracker"]
