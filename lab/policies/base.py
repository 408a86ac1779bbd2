"""Shared pieces of policies: errors, waypoint spacing per family."""

from __future__ import annotations

from lab.types import ALPHA_TASK, NUM_WAYPOINTS, Family


class PolicyError(RuntimeError):
    """A policy could not produce a plan (model failure, server down); the episode records it."""


def default_spacing(family: Family) -> float:
    """Distance [m] between consecutive waypoints: the family's x scale spread over the 8 waypoints.

    Indoors that is 0.125 m, the paper's atomic forward step of 12.5 cm.
    """
    return ALPHA_TASK[family][0] / NUM_WAYPOINTS
