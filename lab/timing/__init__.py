"""Time parameterisation of plans under a body's limits (toppra, with fallbacks that never raise).

``import lab.timing`` stays light: toppra is imported on the first :func:`parameterize` call.
"""

from lab.timing.limits_check import Ratios, limit_ratio
from lab.timing.parameterization import parameterize
from lab.timing.reference import TimedReference

__all__ = ["Ratios", "TimedReference", "limit_ratio", "parameterize"]
