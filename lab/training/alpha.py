"""``alpha_task`` fitted to the training data, as the paper defines it: per family, the 99th percentile of each
waypoint dimension's magnitude.

NavFoM's planning head ends in ``tanh``, so a waypoint can be at most ``alpha_task`` from the body. The paper's
table is the 99th percentile of *its* data. The lab's data move at other scales: the protocol's UAV flies inside a
5 x 5 m room at a fixed altitude and turns up to 3 rad in a plan (the paper's UAV scale, 7.93 m / 1.04 rad, is
for outdoor flight), and the highway car covers about 90 m in a plan (the paper's car scale is 50.8 m). With the
paper's scales the car cannot ask for its own speed and the UAV cannot turn round, while every error of the UAV's
head is multiplied by 7.9 m. Fitting the scales to the data the model is trained on is the paper's rule applied
to the lab.
"""

from __future__ import annotations

from collections.abc import Iterable

import numpy as np

from lab.types import VALID_DIMS, Family

PERCENTILE = 99.0
# A column the data (almost) never moves in, such as a UAV that keeps its altitude, still gets a small usable range
# instead of a zero scale (a division by zero for the targets).
FLOOR = 0.1  # [m] or [rad]


def fit_alpha_task(
    samples: Iterable[tuple[str, np.ndarray]],
    base: dict[str, tuple[float, float, float, float]],
    percentile: float = PERCENTILE,
    floor: float = FLOOR,
) -> dict[str, tuple[float, float, float, float]]:
    """Per-family ``(x, y, z, yaw)`` scales [m, m, m, rad] from ``(family, (8, 4) waypoints)`` samples.

    Each used column gets the ``percentile`` of ``|value|`` over every waypoint of the family's samples, at least
    ``floor``; a column the family does not use, and a family without samples, keep their ``base`` value.

    Args:
        samples: ``(family name, metric body-frame waypoints)`` pairs.
        base: the scales to start from (the model's ``alpha_task``).
        percentile: which percentile of the magnitudes (the paper's 99).
        floor: smallest scale [m or rad].
    """
    by_family: dict[str, list[np.ndarray]] = {}
    for family, wp in samples:
        by_family.setdefault(family, []).append(np.abs(np.asarray(wp, dtype=np.float64)).reshape(-1, 4))
    out = {k: tuple(float(v) for v in vals) for k, vals in base.items()}
    for family, chunks in by_family.items():
        mags = np.concatenate(chunks)
        fitted = np.maximum(np.percentile(mags, percentile, axis=0), floor)
        valid = np.asarray(VALID_DIMS[Family(family)])
        old = np.asarray(out.get(family, fitted), dtype=np.float64)
        out[family] = tuple(float(round(v, 3)) for v in np.where(valid, fitted, old))  # type: ignore[assignment]
    return out  # type: ignore[return-value]
