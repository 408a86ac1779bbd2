"""Tracking error between an executed trajectory and its reference, sampled at the same instants."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from lab.types import wrap_angle


@dataclass(frozen=True)
class TrackingMetrics:
    """Position error [m] and yaw error [rad] statistics over ``n_samples`` paired samples."""

    rmse_pos: float  # [m]
    max_pos: float  # [m]
    rmse_yaw: float  # [rad]
    max_yaw: float  # [rad]
    n_samples: int

    def __str__(self) -> str:
        return (
            f"pos rmse {self.rmse_pos:.4f} m, max {self.max_pos:.4f} m; "
            f"yaw rmse {self.rmse_yaw:.4f} rad, max {self.max_yaw:.4f} rad (n={self.n_samples})"
        )


def tracking_metrics(executed: np.ndarray, reference: np.ndarray, planar: bool = True) -> TrackingMetrics:
    """Errors of ``executed`` against ``reference``, both ``(K, 4)`` rows ``(x, y, z, yaw)`` [m, rad].

    Row ``k`` of each array is the same instant. The yaw error is wrapped to ``[-pi, pi)``, so unwrapped and
    wrapped yaw columns compare alike. ``planar`` ignores ``z`` (ground bodies); otherwise the position error
    is the 3-D distance.

    Raises:
        ValueError: When the shapes differ, are not ``(K, 4)``, or ``K`` is 0.
    """
    executed = np.asarray(executed, dtype=float)
    reference = np.asarray(reference, dtype=float)
    if executed.shape != reference.shape or executed.ndim != 2 or executed.shape[1] != 4 or len(executed) == 0:
        raise ValueError(f"need two (K, 4) arrays with K >= 1, got {executed.shape} and {reference.shape}")
    dims = 2 if planar else 3
    pos = np.linalg.norm(executed[:, :dims] - reference[:, :dims], axis=1)
    yaw = np.abs(wrap_angle(executed[:, 3] - reference[:, 3]))
    return TrackingMetrics(
        rmse_pos=float(np.sqrt(np.mean(pos**2))),
        max_pos=float(pos.max()),
        rmse_yaw=float(np.sqrt(np.mean(yaw**2))),
        max_yaw=float(yaw.max()),
        n_samples=len(executed),
    )
