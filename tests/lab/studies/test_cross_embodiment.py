"""A tiny cross-embodiment study: one short recording executed by two bodies, tables with the expected rows."""

from __future__ import annotations

import csv

import numpy as np

from lab.studies.execution import is_infeasible, saturation
from lab.types import Limits


def test_saturation_counts_time_at_a_limit():
    # 2 s at 0.5 m/s, then 2 s at the 1.0 m/s limit, straight ahead: half the time at the velocity limit
    t = np.arange(0, 4.0, 0.02)
    x = np.where(t < 2, 0.5 * t, 1.0 + 1.0 * (t - 2))
    ex = np.column_stack([x, np.zeros_like(t), np.zeros_like(t), np.zeros_like(t)])
    sat = saturation(t, ex, Limits((1.0, 1.0, 1.0), (100.0, 100.0, 1.0), 1.0, 1.0))
    assert abs(sat["sat_v"] - 0.5) < 0.05 and sat["sat_yaw_rate"] == 0.0
    assert is_infeasible("start_velocity_clipped") and is_infeasible("fallback:unsolvable")
    assert not is_infeasible("duplicates") and not is_infeasible("ok")


def test_tiny_cross_embodiment_study(tmp_path):
    from lab.studies.cross_embodiment import run

    study = {
        "study": "cross_embodiment",
        "name": "tiny_ce",
        "record": {
            "experiment": {
                "seed": 3,
                "scene": {"type": "indoor", "rooms": 2, "size": [6.0, 4.5], "furniture_per_room": 1, "seed": 11},
                "task": {"type": "point_goal", "min_distance": 2.5, "max_distance": 6.0},
                "runner": {"max_time_s": 40},
            }
        },
        "base": {
            "seed": 0,
            "scene": {"type": "empty", "size": 40.0},  # the study's floor: seed 0 starts well inside it
            "task": {"type": "point_goal", "min_distance": 2.0, "max_distance": 8.0},
            "policy": {"type": "replay", "on_end": "finish"},
            "runner": {"max_time_s": 40, "stuck_time_s": 40},
            "output": {"plot": False},
        },
        "bodies": {"wheeled": {"robot": {"type": "wheeled"}}, "car": {"robot": {"type": "car"}}},
    }
    run_dir = run(study, tmp_path, executor="serial", quiet=True)
    gap = list(csv.DictReader((run_dir / "execution_gap.csv").open()))
    assert [r["body"] for r in gap] == ["wheeled", "car"]
    wheeled, car = gap
    # the wheeled base is the recording's own body: it retraces the source path to within 2 cm
    assert float(wheeled["path gap max [m]"]) < 0.02
    # the car cannot turn in place: it ends metres from where the recording went
    assert float(car["end gap [m]"]) > 1.0
    feas = list(csv.DictReader((run_dir / "feasibility.csv").open()))
    assert len(feas) == int(wheeled["plans"]) - 1  # one row per timed plan (the final stop ends the episode)
    for name in ("paths.png", "tracking_error.png", "feasibility.png", "study_report.html"):
        assert (run_dir / name).is_file()
