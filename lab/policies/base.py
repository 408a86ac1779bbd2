"""Shared pieces of policies: errors, waypoint spacing per family."""

from __future__ import annotations

from lab.types import ALPHA_TASK, NUM_WAYPOINTS, Family


class PolicyError(RuntimeError):
    """A policy could not produce a plan (model failure, server down); the episode records it."""


class PolicyUnreachableError(PolicyError):
    """A remote policy's server could not be reached (refused, timed out) after retries.

    The runner answers it with a safe stop (brake to rest from the state at that moment) and ends the episode
    as ``Outcome.POLICY_UNREACHABLE``, where any other :class:`PolicyError` ends it at once.
    """


def default_spacing(family: Family) -> float:
    """Distance [m] between consecutive waypoints: the family's x scale spread over the 8 waypoints.

    Indoors that is 0.125 m, the paper's atomic forward step of 12.5 cm.
    """
    return ALPHA_TASK[family][0] / NUM_WAYPOINTS
