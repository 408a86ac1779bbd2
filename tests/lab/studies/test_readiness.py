"""The readiness envelope on hand-computed rows, the study's cells, and a tiny study run end to end."""

from __future__ import annotations

import csv

import numpy as np

from lab.studies.readiness import cell_specs, envelope


def test_envelope_is_the_last_level_of_the_passing_prefix():
    # nominal SR 0.9: SR must stay >= 0.81; RMSE <= 0.1 m
    levels = [(0.0, 0.9, 0.02), (0.1, 0.85, 0.05), (0.2, 0.81, 0.09), (0.3, 0.95, 0.12), (0.5, 0.9, 0.05)]
    assert envelope(levels, 0.9, 0.9, 0.1) == (0.2, 0.3)  # 0.3 fails on RMSE; 0.5 passing again does not count
    assert envelope(levels[:3], 0.9, 0.9, 0.1) == (0.2, None)
    assert envelope([(50, 1.0, 0.01), (25, 0.8, 0.01)], 1.0, 0.9, 0.1) == (50, 25)  # falling rates work alike
    assert envelope([(0.0, 1.0, 0.2)], 1.0, 0.9, 0.1) == (None, 0.0)  # not ready even nominally


def test_cells_per_body_and_factor():
    study = {
        "levels": 3,
        "factors": {
            "lag": {"path": "perturb.actuator.lag_s", "levels": [0, 0.1, 0.2, 0.4]},
            "wind": {
                "path": "robot.wind.velocity",
                "levels": [0, 2],
                "values": [[0, 0, 0], [2, 0, 0]],
                "bodies": ["uav"],
                "also": {"robot.wind.drag": 0.1},
            },
        },
        "bodies": {
            "wheeled": {"overrides": {"robot": {"type": "wheeled"}}},
            "uav": {"overrides": {"robot": {"type": "uav"}}, "factors": {"lag": None}},
        },
    }
    specs = cell_specs(study)
    assert [(s.body, s.factor, s.level) for s in specs][:3] == [
        ("wheeled", None, specs[0].level),
        ("wheeled", "lag", 0.2),
        ("wheeled", "lag", 0.4),
    ]
    uav = [s for s in specs if s.body == "uav"]
    assert [s.factor for s in uav] == [None, "wind"]
    assert uav[1].overrides == {"robot": {"type": "uav"}, "robot.wind.velocity": [2, 0, 0], "robot.wind.drag": 0.1}


def test_tiny_readiness_study_writes_its_tables(tmp_path):
    from lab.studies.readiness import run

    study = {
        "study": "readiness",
        "name": "tiny",
        "thresholds": {"sr_fraction": 0.9, "track_rmse": 0.1},
        "base": {
            "seed": 3,
            "episodes": 1,
            "scene": {"type": "indoor", "rooms": 2, "size": [6.0, 4.5], "furniture_per_room": 1, "seed": 11},
            "task": {"type": "point_goal", "min_distance": 2.5, "max_distance": 6.0},
            "runner": {"max_time_s": 25},
            "metrics": {"predicted_collision": True},
            "output": {"plot": False},
        },
        "factors": {
            "latency": {"path": "execution.latency_s", "levels": [0.0, 0.6], "also": {"execution.mode": "async"}}
        },
        "bodies": {"wheeled": {"overrides": {"robot": {"type": "wheeled"}}}},
    }
    run_dir = run(study, tmp_path, executor="serial", quiet=True)
    env = list(csv.DictReader((run_dir / "envelope.csv").open()))
    assert [(r["body"], r["factor"]) for r in env] == [("wheeled", "latency")]
    cells = list(csv.DictReader((run_dir / "cells.csv").open()))
    assert [(r["factor"], r["level"]) for r in cells] == [("nominal", "nan"), ("latency", "0.6")]
    assert float(cells[0]["SR"]) == 1.0 and float(cells[0]["predicted-collision rate"]) == 0.0
    # 0.6 s late plans cost this episode its success (the stop arrives outside the goal): the envelope is nominal
    assert float(env[0]["envelope"]) == 0.0 and float(env[0]["first failing level"]) == 0.6
    for name in ("envelope.md", "study_report.md", "study_report.html", "readiness_latency.png"):
        assert (run_dir / name).is_file()


def test_shipped_study_files_validate_in_every_cell(tmp_path):
    """Every cell of both shipped studies, full and quick size, is a valid experiment."""
    from pathlib import Path

    from lab.config import validate
    from lab.policies.replay import Recording, write_replay
    from lab.studies.common import deep_merge, load_study
    from lab.sweep.expand import Cell, cell_config
    from lab.types import Family

    root = Path(__file__).resolve().parents[3] / "experiments" / "studies"
    replay = write_replay(tmp_path / "r.npz", Recording(np.zeros((1, 8, 4)), np.zeros(1), (True,) * 4, Family.INDOOR))
    for quick in (False, True):
        ready = load_study(root / "sim2real_readiness.yaml", quick)
        specs = cell_specs(ready)
        assert len({s.body for s in specs}) == (6 if quick else 8)
        for i, s in enumerate(specs):
            cell_config(ready["base"], Cell(i, s.overrides, s.body))
        ce = load_study(root / "cross_embodiment.yaml", quick)
        validate(ce["record"]["experiment"])
        base = deep_merge(ce["base"], {"policy": {"file": str(replay)}})
        for i, body in enumerate(ce["bodies"]):
            cell_config(base, Cell(i, ce["bodies"][body], body))
