"""Running sweeps: a real spawned process pool gives the serial run's metrics; resume; files; the CLI."""

from __future__ import annotations

import sqlite3

import numpy as np
import pytest
import yaml

from lab.cli import main
from lab.sweep.execute import cell_dir, run_sweep
from lab.sweep.expand import make_cells
from lab.sweep.task import deterministic_metrics
from tests.lab.sweep.conftest import fast_raw, serial_sweep  # noqa: F401  (module fixture)

pytestmark = pytest.mark.episodes  # runs whole episodes, sweeps or studies


def _by_key(rows):
    return {(r["cell"], r["episode"]): r for r in rows}


def assert_same_metrics(rows_a, rows_b, tol=1e-9):
    """Same (cell, episode) keys, seeds and outcomes, and every deterministic metric equal to ``tol``."""
    a, b = _by_key(rows_a), _by_key(rows_b)
    assert a.keys() == b.keys()
    for key in a:
        assert (a[key]["seed"], a[key]["outcome"]) == (b[key]["seed"], b[key]["outcome"])
        ma, mb = deterministic_metrics(a[key]["metrics"]), deterministic_metrics(b[key]["metrics"])
        assert ma.keys() == mb.keys() and len(ma) > 15
        np.testing.assert_allclose([ma[k] for k in ma], [mb[k] for k in ma], rtol=0, atol=tol)


def test_serial_sweep_stores_rows_files_and_common_seeds(serial_sweep):  # noqa: F811
    res = serial_sweep
    assert len(res.cells) == 2 and res.skipped == 0 and len(res.rows) == 4
    assert [(r["cell"], r["episode"]) for r in res.rows] == [(0, 0), (0, 1), (1, 0), (1, 1)]
    # common random numbers: episode i has the same seed, hence the same start, in every cell
    assert res.rows[0]["seed"] == res.rows[2]["seed"] != res.rows[1]["seed"]
    assert {r["overrides"]["robot.mass"] for r in res.rows if r["cell"] == 1} == {12.0}
    assert len({r["config_hash"] for r in res.rows}) == 2
    for cell in (0, 1):
        d = cell_dir(res.run_dir, cell)
        assert yaml.safe_load((d / "config.yaml").read_text())["robot"]["mass"] == [6.0, 12.0][cell]
        for ep in (0, 1):
            npz = np.load(d / "episodes" / f"{ep:05d}.npz")
            assert npz["executed"].shape[1] == 4 and npz["map_occupied"].ndim == 2
            assert (d / "episodes" / f"{ep:05d}_topdown.png").stat().st_size > 10_000
    starts = [np.load(cell_dir(res.run_dir, c) / "episodes" / "00000.npz")["map_start"] for c in (0, 1)]
    np.testing.assert_array_equal(starts[0], starts[1])
    assert all(r["outcome"] == "success" for r in res.rows)


def test_pool_matches_serial_and_resume_skips_everything(serial_sweep, tmp_path):  # noqa: F811
    pool = run_sweep(fast_raw(), tmp_path, executor="pool", workers=2, quiet=True)
    assert pool.experiment_hash == serial_sweep.experiment_hash
    assert_same_metrics(pool.rows, serial_sweep.rows)
    again = run_sweep(fast_raw(), tmp_path, executor="pool", workers=2, quiet=True)
    assert again.skipped == 4 and len(again.rows) == 4
    # one more episode per cell: only the two new episodes run, in the same run directory
    more = run_sweep(fast_raw(episodes=3), tmp_path, executor="serial", quiet=True)
    assert more.run_dir == pool.run_dir and more.skipped == 4 and len(more.rows) == 6
    with sqlite3.connect(pool.run_dir / "results.db") as db:
        n, distinct = db.execute("SELECT COUNT(*), COUNT(DISTINCT cell || '/' || episode) FROM episodes").fetchone()
    assert n == distinct == 6


def test_explicit_cells_replace_the_block(tmp_path):
    cells = make_cells([{}, {"execution.latency_s": 0.3}])
    res = run_sweep(fast_raw(episodes=1), tmp_path, executor="serial", quiet=True, cells=cells, name="study")
    assert res.run_dir.name.startswith("study-") and [c.label for c in res.cells] == ["base", "execution.latency_s=0.3"]
    assert [r["overrides"] for r in res.rows] == [{}, {"execution.latency_s": 0.3}]
    # the latency is real: the perturbed cell's plans arrive 0.3 s after their observations
    assert res.rows[1]["metrics"]["requests"] > 0 and res.rows[0]["metrics"] != res.rows[1]["metrics"]


def test_cli_sweep_run_and_validate(tmp_path, capsys):
    exp = tmp_path / "s.yaml"
    exp.write_text(yaml.safe_dump(fast_raw(episodes=1)))
    assert main(["validate", str(exp)]) == 0
    assert capsys.readouterr().out.strip().endswith("ok (2 cells, 2 episodes)")
    assert main(["sweep", str(exp), "--serial", "--quiet", "--out", str(tmp_path / "runs")]) == 0
    assert "(2 cells, 2 episodes)" in capsys.readouterr().out
    # `navlab run` on a sweep file runs the sweep (pool) and resumes the serial run's directory
    assert main(["run", str(exp), "--quiet", "--out", str(tmp_path / "runs")]) == 0
    assert len(list((tmp_path / "runs").iterdir())) == 1
    assert main(["sweep", str(exp), "--set", "sweep.robot.mass=[-1]"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: sweep cell 0 (robot.mass=-1): robot.mass: must be >= 0.5") and err.count("\n") == 1
    assert main(["sweep", str(exp), "--serial", "--ray"]) == 2  # exclusive executors: argparse's usage error
