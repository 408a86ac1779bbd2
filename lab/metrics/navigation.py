"""Navigation metrics: SR, OS, SPL, NE, nDTW, path length.

Definitions (per episode; a benchmark figure is the mean over episodes):
  * SR: 1 when the episode's outcome is success.
  * OS, oracle success: 1 when the agent came within the success radius of the goal at any time, whether or
    not it stopped there (Anderson et al. 2018; VLN-CE's "oracle success").
  * NE, navigation error: distance [m] from the agent's final position to the goal (geodesic in the lab, as in
    VLN-CE).
  * SPL (Anderson et al. 2018): ``S * l / max(p, l)``, ``l`` the shortest-path distance from the start to the
    goal, ``p`` the executed path length; when both are 0 (started at the goal, never moved) SPL is ``S``. The
    goal is what the benchmark calls the goal: the goal point for point goals and VLN (Habitat's and VLN-CE's
    SPL measure the geodesic distance to the goal position), the success region of an object goal (Habitat's
    ObjectNav measures it to the object's view points); the task's oracle knows which.
  * nDTW (Ilharco et al. 2019): ``exp(-DTW(R, Q) / (|R| * d_th))``, Euclidean point distances, ``d_th`` 3 m,
    ``R`` the reference path (the instruction's route in VLN), ``Q`` the executed path; both are resampled at
    the same spacing first so the score does not depend on how densely either was logged.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

NDTW_THRESHOLD = 3.0  # [m], d_th of Ilharco et al. for VLN
RESAMPLE_SPACING = 0.2  # [m]


def path_length(points: np.ndarray) -> float:
    """Length [m] of a polyline ``(K, D)``."""
    points = np.asarray(points, dtype=float)
    if len(points) < 2:
        return 0.0
    return float(np.linalg.norm(np.diff(points, axis=0), axis=1).sum())


def spl(success: bool, shortest: float, executed: float) -> float:
    """Success weighted by (normalised inverse) path length: ``S * l / max(p, l)``.

    Args:
        success: the episode's success ``S``.
        shortest: shortest-path distance ``l`` [m] from the start to the goal.
        executed: length ``p`` [m] of the path the agent took.
    """
    if not success:
        return 0.0
    denom = max(executed, shortest)
    return 1.0 if denom <= 1e-9 else shortest / denom


def resample(points: np.ndarray, spacing: float = RESAMPLE_SPACING) -> np.ndarray:
    """Points at equal arc-length ``spacing`` [m] along a polyline, endpoints kept."""
    points = np.asarray(points, dtype=float)
    if len(points) < 2:
        return points.copy()
    s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(points, axis=0), axis=1))])
    if s[-1] <= 1e-9:
        return points[:1].copy()
    n = max(math.ceil(s[-1] / spacing - 1e-9), 1)  # the tolerance: a 5 m path summed from 350 pieces is 5 m
    targets = np.linspace(0.0, s[-1], n + 1)
    return np.stack([np.interp(targets, s, points[:, i]) for i in range(points.shape[1])], axis=1)


def dtw(reference: np.ndarray, query: np.ndarray) -> float:
    """Dynamic time warping cost [m] between two point sequences, Euclidean local cost.

    The table is filled one anti-diagonal at a time (every cell of a diagonal depends only on the two before
    it), vectorised along the diagonal: the same sums as the cell-by-cell recursion in O(|R| + |Q|) memory and
    numpy calls, so a 700 m drive resampled at 0.2 m takes a fraction of a second, not tens.
    """
    r, q = np.asarray(reference, dtype=float), np.asarray(query, dtype=float)
    n, m = len(r), len(q)
    if n == 0 or m == 0:
        return math.inf
    prev2 = np.full(n + 1, np.inf)  # diagonal d - 2, indexed by i (acc[i, d - 2 - i])
    prev2[0] = 0.0
    prev1 = np.full(n + 1, np.inf)  # diagonal d - 1
    for d in range(2, n + m + 1):
        i = np.arange(max(1, d - m), min(n, d - 1) + 1)
        cur = np.full(n + 1, np.inf)
        cost = np.linalg.norm(r[i - 1] - q[d - i - 1], axis=-1)
        cur[i] = cost + np.minimum(np.minimum(prev1[i - 1], prev1[i]), prev2[i - 1])
        prev2, prev1 = prev1, cur
    return float(prev1[n])


def ndtw(
    reference: np.ndarray,
    query: np.ndarray,
    d_th: float = NDTW_THRESHOLD,
    spacing: float | None = RESAMPLE_SPACING,
) -> float:
    """Normalised DTW in ``(0, 1]`` of the executed path ``query`` against ``reference``, both ``(K, D)`` [m].

    Args:
        reference: the reference path ``R``.
        query: the executed path ``Q``.
        d_th: the success threshold distance [m] that normalises the DTW cost.
        spacing: [m] both paths are resampled at; None compares the point sequences as given.
    """
    if spacing is None:
        r, q = np.asarray(reference, dtype=float), np.asarray(query, dtype=float)
    else:
        r, q = resample(reference, spacing), resample(query, spacing)
    if len(r) == 0 or len(q) == 0:
        return 0.0
    return math.exp(-dtw(r, q) / (len(r) * d_th))


def oracle_success(distances: np.ndarray, radius: float) -> float:
    """OS: 1.0 when any of the agent's distances [m] to the goal (one per logged step) is within ``radius`` [m].

    An empty log (the agent never existed) is 0.0.
    """
    d = np.asarray(distances, dtype=float).reshape(-1)
    return float(len(d) > 0 and bool(np.min(d) <= radius))


def navigation_error(positions: np.ndarray, distance: Callable[[np.ndarray], float]) -> float:
    """NE [m]: ``distance`` (geodesic, or any point-to-goal distance) of the last of ``positions`` ``(K, D)``."""
    positions = np.asarray(positions, dtype=float)
    if len(positions) == 0:
        raise ValueError("navigation_error needs at least one position")
    return float(distance(positions[-1]))
