"""Time parameterisation of plans under a body's limits (toppra, with fallbacks that never raise)."""

from lab.timing.reference import TimedReference

__all__ = ["TimedReference"]
