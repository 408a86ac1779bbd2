"""The SQLite results store: keys (experiment, cell, episode), resume sets, no duplicates, v1 migration."""

from __future__ import annotations

import sqlite3

import pytest

from lab.results.store import VERSION, ResultsStore


def test_rows_are_keyed_by_experiment_cell_and_episode(tmp_path):
    with ResultsStore(tmp_path / "results.db") as store:
        for cell in (0, 1):
            for ep in (0, 2):
                store.add(
                    "exp",
                    ep,
                    100 + ep,
                    "success",
                    "ok",
                    "go",
                    {"success": 1.0, "spl": 0.5 * cell},
                    cell=cell,
                    config_hash=f"cfg{cell}",
                    overrides={"robot.mass": 6.0 + cell},
                )
        store.add("other", 0, 1, "timeout", "t", "", {})
        assert store.finished_keys("exp") == {(0, 0), (0, 2), (1, 0), (1, 2)}
        assert store.finished("exp", cell=1) == {0, 2}
        assert store.finished("exp", cell=5) == set()
        rows = store.rows("exp")
        assert [(r["cell"], r["episode"]) for r in rows] == [(0, 0), (0, 2), (1, 0), (1, 2)]
        assert rows[2]["overrides"] == {"robot.mass": 7.0} and rows[2]["config_hash"] == "cfg1"
        assert rows[3]["metrics"] == {"success": 1.0, "spl": 0.5} and rows[3]["seed"] == 102
        with pytest.raises(sqlite3.IntegrityError):  # never written twice
            store.add("exp", 2, 0, "success", "", "", {}, cell=1)
        assert len(store.rows()) == 5
        assert set(store.experiments()) == {"exp", "other"}


def test_a_version_1_database_migrates_in_place(tmp_path):
    path = tmp_path / "results.db"
    with sqlite3.connect(path) as db:  # the schema before sweeps
        db.executescript(
            """CREATE TABLE episodes (config_hash TEXT NOT NULL, episode INTEGER NOT NULL, seed INTEGER NOT NULL,
            outcome TEXT NOT NULL, reason TEXT NOT NULL, instruction TEXT NOT NULL, success REAL, spl REAL,
            metrics TEXT NOT NULL, finished_at REAL NOT NULL, PRIMARY KEY (config_hash, episode));
            INSERT INTO episodes VALUES ('abc', 0, 7, 'success', 'r', 'i', 1.0, 0.9, '{"spl": 0.9}', 1.0);
            INSERT INTO episodes VALUES ('abc', 1, 8, 'timeout', 'r', 'i', 0.0, 0.0, '{"spl": 0.0}', 2.0);"""
        )
    with ResultsStore(path) as store:
        rows = store.rows("abc")
        assert [(r["cell"], r["episode"], r["seed"], r["config_hash"]) for r in rows] == [
            (0, 0, 7, "abc"),
            (0, 1, 8, "abc"),
        ]
        assert rows[0]["metrics"] == {"spl": 0.9} and rows[0]["overrides"] == {}
        assert store.finished("abc") == {0, 1}
        store.add("abc", 2, 9, "success", "", "", {"spl": 1.0})
    with sqlite3.connect(path) as db:
        assert db.execute("PRAGMA user_version").fetchone()[0] == VERSION
        assert db.execute("SELECT COUNT(*) FROM episodes").fetchone()[0] == 3
        tables = {r[0] for r in db.execute("SELECT name FROM sqlite_master WHERE type = 'table'")}
    assert tables == {"episodes"}
    with ResultsStore(path) as store:  # reopening a current database changes nothing
        assert len(store.rows()) == 3
