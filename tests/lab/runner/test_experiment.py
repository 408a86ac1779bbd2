"""Experiments: results rows in SQLite, artefacts on disk, resume without duplicates, the CLI."""

from __future__ import annotations

import sqlite3

import pytest

from lab.cli import main
from lab.runner.experiment import run_experiment
from tests.lab.runner.conftest import make_cfg

pytestmark = pytest.mark.episodes  # runs whole episodes, sweeps or studies


def test_run_writes_rows_and_artifacts_and_resumes(tmp_path):
    cfg = make_cfg(episodes=2)
    first = run_experiment(cfg, tmp_path, quiet=True)
    assert len(first.rows) == 2 and first.skipped == 0
    assert (first.run_dir / "config.yaml").is_file()
    assert (first.run_dir / "episodes" / "00000.npz").is_file()
    assert (first.run_dir / "episodes" / "00001_topdown.png").stat().st_size > 10_000
    # more episodes of the same config: only the new one runs
    more = run_experiment(make_cfg(episodes=3), tmp_path, quiet=True)
    assert more.skipped == 2 and len(more.rows) == 3
    with sqlite3.connect(first.run_dir / "results.db") as db:
        n, distinct = db.execute("SELECT COUNT(*), COUNT(DISTINCT episode) FROM episodes").fetchone()
    assert n == distinct == 3
    assert [r["metrics"] for r in more.rows[:2]] == [r["metrics"] for r in first.rows]


def test_cli_run_end_to_end(tmp_path, capsys):
    exp = tmp_path / "e.yaml"
    exp.write_text(
        "name: cli\nepisodes: 1\nscene: {type: indoor, rooms: 2, size: [6, 4.5], seed: 11}\n"
        "task: {type: point_goal, min_distance: 2.5, max_distance: 6}\n"
    )
    code = main(["run", str(exp), "--out", str(tmp_path / "runs"), "--set", "runner.max_time_s=40", "--video"])
    out = capsys.readouterr().out
    assert code == 0
    assert "SR" in out and "SPL" in out and "outcomes:" in out
    videos = list((tmp_path / "runs").rglob("*_camera.*"))
    assert len(videos) == 1 and videos[0].stat().st_size > 1000
