"""Export: one row per episode, overrides and metrics as columns; parquet and CSV read back equal."""

from __future__ import annotations

import pyarrow.csv as pacsv
import pyarrow.parquet as pq

from lab.cli import main
from lab.results.export import export, flat_rows, to_table
from tests.lab.sweep.conftest import serial_sweep  # noqa: F401  (module fixture)


def test_flat_rows_hold_overrides_and_metrics_as_columns(serial_sweep):  # noqa: F811
    rows = flat_rows(serial_sweep.run_dir)
    assert len(rows) == 4
    assert [(r["cell"], r["episode"]) for r in rows] == [(0, 0), (0, 1), (1, 0), (1, 1)]
    assert [r["robot.mass"] for r in rows] == [6.0, 6.0, 12.0, 12.0]
    assert rows[2]["label"] == "robot.mass=12.0"
    by_key = {(r["cell"], r["episode"]): r for r in serial_sweep.rows}
    for r in rows:
        stored = by_key[(r["cell"], r["episode"])]
        assert r["spl"] == stored["metrics"]["spl"] and r["track_rmse_pos"] == stored["metrics"]["track_rmse_pos"]
        assert r["seed"] == stored["seed"] and r["outcome"] == stored["outcome"]
    assert len({tuple(r) for r in rows}) == 1  # every row has the same columns in the same order


def test_parquet_and_csv_round_trip(serial_sweep, tmp_path):  # noqa: F811
    table = to_table(serial_sweep.run_dir)
    parquet = export(serial_sweep.run_dir, "parquet", tmp_path / "r.parquet")
    assert pq.read_table(parquet).equals(table)
    csv = export(serial_sweep.run_dir, "csv", tmp_path / "r.csv")
    back = pacsv.read_csv(csv, convert_options=pacsv.ConvertOptions(column_types=table.schema))
    assert back.equals(table)
    assert back.num_rows == 4 and "robot.mass" in back.column_names and "track_rmse_pos" in back.column_names


def test_cli_export_and_bad_run_dir(serial_sweep, tmp_path, capsys):  # noqa: F811
    assert main(["export", str(serial_sweep.run_dir), "--format", "csv", "--out", str(tmp_path / "x.csv")]) == 0
    assert (tmp_path / "x.csv").read_text().count("\n") == 5  # header + 4 episodes
    assert main(["export", str(tmp_path / "nowhere")]) == 2
    assert capsys.readouterr().err.strip().endswith("not a run directory (no such directory)")
    (tmp_path / "empty").mkdir()
    assert main(["export", str(tmp_path / "empty")]) == 2
    assert capsys.readouterr().err.strip().endswith("not a run directory (no results.db)")


def test_reading_a_run_without_a_database_creates_nothing(tmp_path):
    import pytest

    from lab.report.load import load_run
    from lab.results.store import ResultsDatabaseError

    missing = tmp_path / "not-a-run"
    for read in (flat_rows, load_run):
        with pytest.raises(ResultsDatabaseError, match="no results database there"):
            read(missing)
    assert not missing.exists()  # a reader never makes the directory or an empty results.db
