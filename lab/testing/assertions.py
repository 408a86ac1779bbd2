"""Assertions for controller-tracking tests, with the measured numbers in the failure message."""

from __future__ import annotations

from lab.metrics.tracking import TrackingMetrics
from lab.testing.track import TrackReport

_UNITS = {"rmse_pos": "m", "max_pos": "m", "rmse_yaw": "rad", "max_yaw": "rad"}


def assert_tracks(
    report: TrackReport | TrackingMetrics,
    *,
    rmse_pos: float | None = None,
    max_pos: float | None = None,
    rmse_yaw: float | None = None,
    max_yaw: float | None = None,
) -> None:
    """Fail unless every given bound holds: position errors [m], yaw errors [rad]; None skips a bound.

    Raises:
        AssertionError: Naming each violated bound with its measured value, then all the metrics.
    """
    metrics = report.metrics if isinstance(report, TrackReport) else report
    name = report.name if isinstance(report, TrackReport) else "tracking"
    bounds = {"rmse_pos": rmse_pos, "max_pos": max_pos, "rmse_yaw": rmse_yaw, "max_yaw": max_yaw}
    failed = [
        f"{key} {getattr(metrics, key):.4f} {_UNITS[key]} > bound {bound:.4f} {_UNITS[key]}"
        for key, bound in bounds.items()
        if bound is not None and not getattr(metrics, key) <= bound  # NaN fails too
    ]
    if failed:
        raise AssertionError(f"{name} not tracked: {'; '.join(failed)} [{metrics}]")
