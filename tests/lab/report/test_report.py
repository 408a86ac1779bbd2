"""Reports of a sweep and of a single run: tables with the stored numbers, the expected figures."""

from __future__ import annotations

import re

import numpy as np
import pytest

from lab.cli import main
from lab.report.build import build_report, write_report
from lab.report.document import Figure, Heading, Table, Text
from lab.report.figures import position_error
from lab.report.load import load_run
from lab.report.stats import format_interval, interval
from lab.runner.experiment import run_experiment
from lab.sweep.execute import run_sweep
from tests.lab.runner.conftest import make_cfg
from tests.lab.sweep.conftest import fast_raw, serial_sweep  # noqa: F401  (module fixture)

pytestmark = pytest.mark.episodes  # runs whole episodes, sweeps or studies


def test_sweep_report_html_and_markdown(serial_sweep, tmp_path):  # noqa: F811
    html_path, md_path = write_report(serial_sweep.run_dir, tmp_path, extra=[Text("study notes")])
    html = html_path.read_text()
    # figures: robot.mass against metrics, the trajectory grid, the shared-map overlay, tracking error
    assert html.count("<img ") == 4 and html.count('src="data:image/png;base64,') == 4
    assert html.count("<table>") == 3  # task metrics, execution metrics, outcomes
    assert "robot.mass=12.0" in html and "study notes" in html
    cell1 = [r for r in serial_sweep.rows if r["cell"] == 1]
    spl = format_interval(interval("spl", [r["metrics"]["spl"] for r in cell1]), 1.0, 3)
    assert f"<td>{spl}</td>" in html
    md = md_path.read_text()
    assert md.count("](figures/") == 4 and len(list((tmp_path / "figures").glob("*.png"))) == 4
    assert "| cell | overrides | ran | SR % |" in md and "| 1 | robot.mass=12.0 | 2/2 |" in md


def test_tracking_error_comes_from_the_saved_arrays(serial_sweep):  # noqa: F811
    run = load_run(serial_sweep.run_dir)
    assert run.is_sweep and run.swept_paths() == ["robot.mass"] and run.bodies() == ["wheeled"]
    for cell, row in zip(run.cells, (serial_sweep.rows[0], serial_sweep.rows[2]), strict=True):
        t, err = position_error(cell.npz(0))
        assert t.shape == err.shape and t[0] == 0.0
        # the plotted error signal is the one behind the stored metric (RMSE over the control steps after t=0)
        assert float(np.sqrt(np.mean(err[1:] ** 2))) == pytest.approx(row["metrics"]["track_rmse_pos"], rel=1e-12)


def test_per_body_comparison_when_the_body_varies(tmp_path):
    raw = fast_raw(episodes=1, sweep={"robot": [{"type": "wheeled"}, {"type": "quadruped"}]})
    res = run_sweep(raw, tmp_path, executor="serial", quiet=True)
    rep = build_report(res.run_dir)
    headings = [b.text for b in rep.blocks if isinstance(b, Heading)]
    assert "Per body" in headings
    body_tables = [b for b in rep.blocks if isinstance(b, Table) and b.headers[0] == "body"]
    assert [row[0] for row in body_tables[1].rows] == ["wheeled", "quadruped (template)"]
    rmse = [r["metrics"]["track_rmse_pos"] for r in res.rows]
    col = body_tables[1].headers.index("track RMSE cm")
    assert [row[col] for row in body_tables[1].rows] == [f"{100 * v:.1f}" for v in rmse]  # one episode: mean only
    assert "per_body" in [b.name for b in rep.blocks if isinstance(b, Figure)]


def test_report_of_a_single_run_dir_and_the_cli(tmp_path, capsys):
    res = run_experiment(make_cfg(episodes=1), tmp_path, quiet=True)
    rep = build_report(res.run_dir)
    figures = [b for b in rep.blocks if isinstance(b, Figure)]
    assert [f.name for f in figures] == ["trajectories", "tracking"]  # nothing swept, one cell
    assert main(["report", str(res.run_dir), "--out", str(tmp_path / "rep")]) == 0
    html = (tmp_path / "rep" / "report.html").read_text()
    assert len(re.findall(r"<img ", html)) == 2 and "<td>base</td>" in html
    assert main(["report", str(tmp_path / "missing")]) == 2
    assert "not a run directory" in capsys.readouterr().err
