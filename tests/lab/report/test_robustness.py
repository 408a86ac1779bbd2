"""`navlab report` and `navlab export` on damaged run directories: one line, never a traceback.

A results.db that is not SQLite, a cells.json that is not one, a missing directory: one ``error:`` line and a
non-zero exit. A config.yaml or an episode npz the report can do without: one ``warning:`` line naming the
file, and the report is still written (the bad episode left out of the figures).
"""

from __future__ import annotations

import shutil
import sqlite3
import zipfile
from pathlib import Path

import numpy as np
import pytest

from lab.cli import main
from lab.config import validate
from lab.report.build import build_report
from lab.results.store import ResultsStore
from lab.runner.experiment import run_experiment
from tests.lab.sweep.conftest import fast_raw

pytestmark = pytest.mark.episodes  # runs whole episodes, sweeps or studies

GARBAGE = bytes(range(256)) * 16  # 4 KiB that are not an SQLite file (nor an npz)


@pytest.fixture(scope="module")
def tiny_run(tmp_path_factory) -> Path:
    """A 2-episode single run on the empty floor (about 1 s), copied by each test before damaging it."""
    raw = fast_raw()
    raw.pop("sweep")
    return run_experiment(validate(raw), tmp_path_factory.mktemp("tiny"), quiet=True).run_dir


@pytest.fixture
def run_dir(tiny_run, tmp_path) -> Path:
    return Path(shutil.copytree(tiny_run, tmp_path / "run"))


def one_line(err: str) -> str:
    """The single line of ``err`` (asserted: one line, short, no traceback)."""
    assert "Traceback" not in err
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    assert len(lines[0]) < 300, lines[0]
    return lines[0]


def report(run_dir: Path, capsys) -> tuple[int, str]:
    capsys.readouterr()
    code = main(["report", str(run_dir), "--out", str(run_dir / "rep")])
    return code, capsys.readouterr().err


def test_the_undamaged_run_reports_without_warnings(run_dir, capsys):
    code, err = report(run_dir, capsys)
    assert code == 0 and err == ""
    html = (run_dir / "rep" / "report.html").read_text()
    assert html.count("<img ") == 2 and "Warnings" not in html


@pytest.mark.parametrize("command", ["report", "export"])
def test_results_db_that_is_not_sqlite(run_dir, capsys, command):
    (run_dir / "results.db").write_bytes(GARBAGE)
    capsys.readouterr()
    assert main([command, str(run_dir)]) == 1
    line = one_line(capsys.readouterr().err)
    assert line.startswith("error: ") and "results.db" in line and "not a usable results database" in line
    assert not (run_dir / "report.html").exists() and not (run_dir / "results.parquet").exists()


@pytest.mark.parametrize("command", ["report", "export"])
def test_stored_row_that_cannot_be_decoded(run_dir, capsys, command):
    with sqlite3.connect(run_dir / "results.db") as db:
        db.execute("UPDATE episodes SET metrics = '{not json' WHERE episode = 0")
    capsys.readouterr()
    assert main([command, str(run_dir)]) == 1
    assert "a stored row cannot be decoded" in one_line(capsys.readouterr().err)


@pytest.mark.parametrize("command", ["report", "export"])
def test_missing_run_directory_and_a_file(tmp_path, capsys, command):
    assert main([command, str(tmp_path / "nowhere")]) == 2
    assert one_line(capsys.readouterr().err).endswith("not a run directory (no such directory)")
    (tmp_path / "file").write_text("x")
    assert main([command, str(tmp_path / "file")]) == 2
    assert one_line(capsys.readouterr().err).endswith("not a run directory (not a directory)")


@pytest.mark.parametrize(
    "text",
    [
        "[1, 2",  # JSON that is not valid
        '{"index": 0}',  # not a list
        '[{"label": "x"}]',  # a cell without an index
        '[{"index": 0, "label": "x", "overrides": [1]}]',  # overrides that are not a mapping
    ],
)
@pytest.mark.parametrize("command", ["report", "export"])
def test_cells_json_that_is_not_a_list_of_cells(tmp_path, capsys, command, text):
    ResultsStore(tmp_path / "results.db").close()
    (tmp_path / "cells.json").write_text(text)
    assert main([command, str(tmp_path)]) == 2
    line = one_line(capsys.readouterr().err)
    assert line.startswith("error: ") and "cells.json" in line


@pytest.mark.parametrize(
    ("text", "says"),
    [
        ("name: [unclosed\nrobot: {type: wheeled\n", "invalid YAML"),
        ("- a list\n- not a mapping\n", "the top level must be a mapping, got list"),
        ("name: odd\nrobot: wheeled\n", "does not validate"),  # fails validation; robot is not even a mapping
    ],
)
def test_config_yaml_the_report_can_do_without(run_dir, capsys, text, says):
    (run_dir / "config.yaml").write_text(text)
    code, err = report(run_dir, capsys)
    assert code == 0
    line = one_line(err)
    assert line.startswith("warning: ") and "config.yaml" in line and says in line
    html = (run_dir / "rep" / "report.html").read_text()
    assert html.count("<img ") == 2 and "Warnings" in html and says in html  # the report, with the warning


def _flip_bytes(path: Path) -> None:
    data = bytearray(path.read_bytes())
    data[len(data) // 2 : len(data) // 2 + 50] = b"x" * 50
    path.write_bytes(bytes(data))


def _zip_without_arrays(path: Path) -> None:
    with zipfile.ZipFile(path, "w") as z:
        z.writestr("readme.txt", "no arrays here")


def _npz_without_trajectories(path: Path) -> None:
    np.savez(path, plans=np.zeros((3, 8, 4)), something=np.arange(4))


def _wrong_shapes(field: str):
    def damage(path: Path) -> None:
        with np.load(path) as data:
            arrays = {k: data[k] for k in data.files}
        arrays[field] = {"executed": arrays["executed"][:, :2], "t": arrays["t"][:-5], "map_extent": np.zeros(3)}[field]
        np.savez(path, **arrays)

    return damage


def _npy_not_npz(path: Path) -> None:
    with open(path, "wb") as f:
        np.save(f, np.arange(10))


def _pickled(path: Path) -> None:
    np.savez(path, t=np.array([{"a": 1}], dtype=object), allow_pickle=True)


@pytest.mark.parametrize(
    ("damage", "says"),
    [
        (lambda p: p.write_bytes(GARBAGE), "not an npz file (unrecognised bytes"),
        (lambda p: p.write_bytes(p.read_bytes()[:300]), "not a readable npz file (zipfile.BadZipFile"),  # truncated
        (lambda p: p.write_bytes(b""), "not a readable npz file (EOFError"),
        (_flip_bytes, "an array in it cannot be read ("),  # zlib.error or a bad CRC
        (_zip_without_arrays, "no t, executed, reference arrays"),
        (_npz_without_trajectories, "no t, executed, reference arrays"),
        (_wrong_shapes("executed"), "executed has shape"),
        (_wrong_shapes("t"), "executed has shape"),  # t shorter than the trajectories
        (_wrong_shapes("map_extent"), "map_extent is not"),
        (_npy_not_npz, "not an npz archive"),
        (_pickled, "holds object arrays (pickled data)"),  # object arrays need pickle: refused
    ],
)
def test_junk_episode_file_is_left_out_of_the_figures(run_dir, capsys, damage, says):
    bad = run_dir / "episodes" / "00000.npz"
    damage(bad)
    code, err = report(run_dir, capsys)
    assert code == 0
    line = one_line(err)  # one warning, although three figures look at that episode
    assert line.startswith("warning: ") and str(bad) in line and says in line
    html = (run_dir / "rep" / "report.html").read_text()
    # the trajectory grid falls back to episode 1; the tracking plot draws episode 1 alone
    assert html.count("<img ") == 2 and "Warnings" in html


def test_every_episode_file_junk_still_gives_a_report(run_dir, capsys):
    for path in sorted((run_dir / "episodes").glob("*.npz")):
        path.write_bytes(GARBAGE)
    code, err = report(run_dir, capsys)
    assert code == 0 and "Traceback" not in err
    assert len(err.strip().splitlines()) == 2  # one line per file
    html = (run_dir / "rep" / "report.html").read_text()
    assert "<img " not in html and "<table>" in html  # the tables stand; no figure to draw


def test_warnings_go_to_the_callback_and_the_report(run_dir, capsys):
    (run_dir / "config.yaml").write_text("[")
    (run_dir / "episodes" / "00001.npz").write_bytes(GARBAGE)
    seen: list[str] = []
    rep = build_report(run_dir, warn=seen.append)
    assert len(seen) == 2 and "config.yaml" in seen[0] and "00001.npz" in seen[1]
    assert capsys.readouterr().err == ""  # a callback replaces stderr
    assert rep.title.startswith("run: ")  # no config: the run is named by its directory
