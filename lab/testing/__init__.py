"""What users write controller-tracking tests with: standard references, a closed-loop runner, assertions.

Example::

    from lab.testing import assert_tracks, make_robot, references, track

    report = track(make_robot("wheeled"), MyController(), references.circle(radius=1.0, speed=0.5))
    assert_tracks(report, rmse_pos=0.05, max_pos=0.10)

Importing this package imports no simulator; ``make_robot`` and ``track`` load it when called.
"""

from lab.metrics.tracking import TrackingMetrics, tracking_metrics
from lab.testing import references
from lab.testing.assertions import assert_tracks
from lab.testing.references import circle, figure_eight, helix, line, step, turn
from lab.testing.track import TrackReport, make_robot, track

__all__ = [
    "TrackReport",
    "TrackingMetrics",
    "assert_tracks",
    "circle",
    "figure_eight",
    "helix",
    "line",
    "make_robot",
    "references",
    "step",
    "track",
    "tracking_metrics",
    "turn",
]
