"""Random 8-waypoint plans for the tracking benchmarks, drawn like the random policy's."""

from __future__ import annotations

import numpy as np

from lab.types import ALPHA_TASK, NUM_WAYPOINTS, VALID_DIMS, Family, Pose, Waypoints


def random_plans(n: int, family: Family, start: Pose | None = None, seed: int = 0) -> list[Waypoints]:
    """``n`` plans of ``family`` from ``start``: normalised points uniform in ``[-1, 1]``, forward (``|x|``),
    sorted by x, times the family's ``alpha_task``; seeded, so every benchmark run flies the same plans."""
    rng = np.random.default_rng(seed)
    origin = start if start is not None else Pose()
    plans = []
    for _ in range(n):
        u = rng.uniform(-1.0, 1.0, size=(NUM_WAYPOINTS, 4))
        u[:, 0] = np.abs(u[:, 0])
        u = u[np.argsort(u[:, 0])]
        plans.append(Waypoints(u * np.asarray(ALPHA_TASK[family]), VALID_DIMS[family], origin))
    return plans
