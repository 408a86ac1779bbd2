"""A results database that is not one: garbage, flipped bytes, a foreign table, a truncated file. Each is one line
with the path and what to do; nothing is written over it."""

from __future__ import annotations

import sqlite3
from pathlib import Path

import pytest

from lab.cli import main
from lab.results.store import ResultsDatabaseError, ResultsStore

ROOT = Path(__file__).resolve().parents[3]


def _store_with_rows(path: Path, n: int = 40) -> None:
    with ResultsStore(path) as store:
        for ep in range(n):
            store.add("exp", ep, ep, "success", "ok", "go " * 50, {"success": 1.0, "spl": 0.5})
    con = sqlite3.connect(path)  # fold the WAL into the main file, so the bytes below are the rows
    con.execute("PRAGMA wal_checkpoint(TRUNCATE)")
    con.close()


def test_garbage_is_refused_and_left_untouched(tmp_path):
    path = tmp_path / "results.db"
    junk = bytes(range(256)) * 64
    path.write_bytes(junk)
    with pytest.raises(ResultsDatabaseError, match="not a usable results database") as exc:
        ResultsStore(path)
    assert str(path) in str(exc.value) and "\n" not in str(exc.value) and len(str(exc.value)) < 300
    assert path.read_bytes() == junk  # no data lost: the file is not rewritten


def test_flipped_bytes_inside_a_table_are_found_on_open(tmp_path):
    path = tmp_path / "results.db"
    _store_with_rows(path)
    data = bytearray(path.read_bytes())
    assert len(data) >= 3 * 4096
    for i in range(4096 + 8, 4096 + 2000, 7):  # scramble the b-tree page after the header page
        data[i] ^= 0xA5
    path.write_bytes(bytes(data))
    with pytest.raises(ResultsDatabaseError):
        ResultsStore(path)


def test_a_database_with_a_foreign_episodes_table_is_refused(tmp_path):
    path = tmp_path / "results.db"
    con = sqlite3.connect(path)
    con.executescript("CREATE TABLE episodes (x INTEGER); PRAGMA user_version = 2;")
    con.close()
    with pytest.raises(ResultsDatabaseError, match="lacks column"):
        ResultsStore(path)


def test_an_empty_file_beside_episode_files_is_a_truncated_store(tmp_path):
    path = tmp_path / "results.db"
    path.write_bytes(b"")
    ResultsStore(path).close()  # alone, a 0-byte file is a database nobody has written to yet: fine
    path.unlink()
    path.write_bytes(b"")
    (tmp_path / "episodes").mkdir()
    (tmp_path / "episodes" / "00000.npz").write_bytes(b"x")
    with pytest.raises(ResultsDatabaseError, match=r"empty \(0 bytes\) but"):
        ResultsStore(path)


def test_run_with_a_corrupt_store_is_one_line_exit_1(tmp_path, capsys):
    out = tmp_path / "runs"
    args = ["run", str(ROOT / "experiments" / "quickstart.yaml"), "--set", "episodes=1", "--out", str(out), "--quiet"]
    args += ["--set", "scene={type: empty}", "--set", "task={type: point_goal, min_distance: 1, max_distance: 3}"]
    assert main([*args, "--set", "runner.max_time_s=0.5"]) == 0
    capsys.readouterr()
    (db,) = out.glob("*/results.db")
    db.write_bytes(b"SQLite format 3\x00" + b"\xff" * 2000)
    assert main([*args, "--set", "runner.max_time_s=0.5"]) == 1
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "Traceback" not in err and "results.db" in err
