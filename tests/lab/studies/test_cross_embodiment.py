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
    assert is_infeasible("start_velocity_clipped") and is_infeasible("fallback:unsolvable") and is_infeasible("retimed")
    assert not is_infeasible("duplicates") and not is_infeasible("ok")


def _fake_replay(dx: float, outcome: str = "stopped_outside_goal") -> tuple[dict, dict]:
    """A body's sweep row and episode arrays: 2 s along +x with the executed path ``dx`` behind its reference."""
    t = np.arange(0.0, 2.0, 0.02)
    reference = np.column_stack([0.5 * t, np.zeros_like(t), np.zeros_like(t), np.zeros_like(t)])
    executed = reference - [dx, 0.0, 0.0, 0.0]
    executed[0] = reference[0]
    arrays = {
        "t": t,
        "executed": executed,
        "reference": reference,
        "plan_status": np.array(["toppra", "toppra", "fallback:unsolvable", "toppra"]),
        "plan_flags": np.array(["", "start_velocity_clipped", "", ""]),
    }
    metrics = {
        "track_rmse_pos": dx,
        "track_max_pos": dx,
        "collisions": 0.0,
        "timing_fallbacks": 1.0,
        "timing_start_clipped": 1.0,
        "plans": 5.0,
        "sim_time": 2.0,
        "success": 0.0,
        "navigation_error": 6.0,
    }
    return {"outcome": outcome, "reason": "stop plan outside the goal", "metrics": metrics}, arrays


def test_headline_table_leads_with_execution_fidelity_not_task_success():
    from lab.studies.cross_embodiment import EPISODE_END_COLUMNS, body_measures, episode_end_table, headline_table

    sat = {"sat_v": 0.5, "sat_a": 0.25, "sat_yaw_rate": 0.0}
    row, arrays = _fake_replay(0.0)
    source = arrays["executed"].copy()  # the recording's own path: the source body retraces it
    measures = [body_measures("wheeled", row, arrays, source, sat, False, True, 1.0)]
    row, arrays = _fake_replay(0.3, outcome="collision")
    measures.append(body_measures("car", row, arrays, source, sat, False, False, 0.25))
    table = headline_table(measures, "note")
    assert table.name == "execution_gap" and table.columns[:8] == [
        "body",
        "recording's body",
        "track RMSE [m]",
        "track max [m]",
        "yaw RMSE [rad]",
        "path gap mean [m]",
        "path gap max [m]",
        "end gap [m]",
    ]
    assert not {"outcome", "SR", "success"} & set(table.columns)  # no goal was aimed at: not a headline measure
    rows = {r[0]: dict(zip(table.columns, r, strict=True)) for r in table.rows}
    wheeled, car = rows["wheeled"], rows["car"]
    assert wheeled["recording's body"] == "yes" and car["recording's body"] == "no"
    assert wheeled["end gap [m]"] == 0.0 and wheeled["ends at source end"] == "yes" and wheeled["replay"] == "finished"
    # 0.3 m behind at the end (the last sample, 0.3 m short of the source's endpoint), radius 0.25 m
    assert abs(car["end gap [m]"] - 0.3) < 1e-9 and car["ends at source end"] == "no"
    assert car["replay"] == "cut short: collision" and car["track RMSE [m]"] == 0.3
    assert (car["infeasible plans"], car["fallbacks"], car["start clipped"], car["plans"]) == (2, 1, 1, 5)
    assert car["sat v"] == 0.5 and car["time to complete [s]"] == 2.0
    ends = episode_end_table(measures)  # task success against the random goal: secondary, and labelled so
    assert ends.name == "episode_end" and "NOT a study measure" in ends.title
    assert ends.columns == EPISODE_END_COLUMNS and ends.rows[1][:2] == ["car", "collision"]
    # a given replay file has no source path: the gaps are unknown, not zero
    row, arrays = _fake_replay(0.1)
    lone = headline_table([body_measures("uav", row, arrays, None, sat, True, False, 1.0)]).rows[0]
    assert np.isnan(lone[7]) and lone[8] == "-"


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
    assert (wheeled["recording's body"], car["recording's body"]) == ("yes", "no")
    assert wheeled["ends at source end"] == "yes" and wheeled["replay"] == "finished"
    assert "outcome" not in wheeled  # task success against the random goal is the secondary table's
    ends = list(csv.DictReader((run_dir / "episode_end.csv").open()))
    assert [r["body"] for r in ends] == ["wheeled", "car"] and all(r["outcome"] for r in ends)
    feas = list(csv.DictReader((run_dir / "feasibility.csv").open()))
    assert len(feas) == int(wheeled["plans"]) - 1  # one row per timed plan (the final stop ends the episode)
    for name in ("paths.png", "tracking_error.png", "feasibility.png", "study_report.html"):
        assert (run_dir / name).is_file()
