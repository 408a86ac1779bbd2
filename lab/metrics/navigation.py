"""Navigation metrics: SR, OS, SPL, NE, nDTW, path length.

Definitions:
  * SPL (Anderson et al. 2018): ``S * l / max(p, l)``, ``l`` the shortest path length to success, ``p`` the
    executed path length; when both are 0 (started inside the goal, never moved) SPL is ``S``.
  * nDTW (Ilharco et al. 2019): ``exp(-DTW(R, Q) / (|R| * d_th))``, Euclidean point distances, ``d_th`` 3 m;
    both paths are resampled at the same spacing first so the score does not depend on how densely the
    executed path was logged.
"""

from __future__ import annotations

import math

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
    """Success weighted by (normalised inverse) path length."""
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
    n = max(math.ceil(s[-1] / spacing), 1)
    targets = np.linspace(0.0, s[-1], n + 1)
    return np.stack([np.interp(targets, s, points[:, i]) for i in range(points.shape[1])], axis=1)


def dtw(reference: np.ndarray, query: np.ndarray) -> float:
    """Dynamic time warping cost [m] between two point sequences, Euclidean local cost."""
    r, q = np.asarray(reference, dtype=float), np.asarray(query, dtype=float)
    cost = np.linalg.norm(r[:, None, :] - q[None, :, :], axis=-1)
    acc = np.full((len(r) + 1, len(q) + 1), np.inf)
    acc[0, 0] = 0.0
    for i in range(1, len(r) + 1):
        row, prev = acc[i], acc[i - 1]
        for j in range(1, len(q) + 1):
            row[j] = cost[i - 1, j - 1] + min(prev[j], row[j - 1], prev[j - 1])
    return float(acc[-1, -1])


def ndtw(
    reference: np.ndarray, query: np.ndarray, d_th: float = NDTW_THRESHOLD, spacing: float = RESAMPLE_SPACING
) -> float:
    """Normalised DTW in ``(0, 1]`` of the executed path ``query`` against ``reference``."""
    r, q = resample(reference, spacing), resample(query, spacing)
    if len(r) == 0 or len(q) == 0:
        return 0.0
    return math.exp(-dtw(r, q) / (len(r) * d_th))
