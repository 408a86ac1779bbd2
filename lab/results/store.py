"""The run's embedded SQLite results database: one row per (experiment hash, cell, episode).

Rows are written in one transaction each, right after their episode, by the driver process only (pool and Ray
workers return their records; the driver writes), so a killed run keeps every episode it finished and a rerun
skips them: a finished episode is never run or written twice (the primary key refuses a second row).

Keys: ``experiment_hash`` names the experiment (a single run's config hash; a sweep's hash of its cells'
resolved configs), ``cell`` the sweep cell (0 for a single run), ``episode`` the episode index. Every row also
holds its cell's own resolved ``config_hash`` and the cell's ``overrides`` (JSON), so a row is self-describing.

Schema versions (``PRAGMA user_version``): 1 (unversioned, before sweeps) keyed ``(config_hash, episode)``;
2 adds ``experiment_hash``, ``cell`` and ``overrides``. Opening a version-1 database migrates it in place, in
one transaction: its rows become cell 0 of the experiment named by their config hash, nothing is lost.
"""

from __future__ import annotations

import json
import sqlite3
import time
from pathlib import Path
from typing import Any

VERSION = 2

SCHEMA = """
CREATE TABLE IF NOT EXISTS episodes (
    experiment_hash TEXT NOT NULL,
    cell            INTEGER NOT NULL,
    episode         INTEGER NOT NULL,
    config_hash     TEXT NOT NULL,     -- the cell's resolved config
    overrides       TEXT NOT NULL,     -- JSON object: dotted config path -> value, the cell's sweep values
    seed            INTEGER NOT NULL,
    outcome         TEXT NOT NULL,
    reason          TEXT NOT NULL,
    instruction     TEXT NOT NULL,
    success         REAL,
    spl             REAL,
    metrics         TEXT NOT NULL,     -- JSON object of every scalar metric
    finished_at     REAL NOT NULL,     -- [s] Unix time
    PRIMARY KEY (experiment_hash, cell, episode)
);
"""

# Version 1 -> 2: SQLite cannot change a primary key, so the table is rebuilt (the documented way).
MIGRATE_V1 = """
ALTER TABLE episodes RENAME TO episodes_v1;
{schema}
INSERT INTO episodes
    SELECT config_hash, 0, episode, config_hash, '{{}}', seed, outcome, reason, instruction, success, spl, metrics,
           finished_at
    FROM episodes_v1;
DROP TABLE episodes_v1;
"""

COLUMNS = (
    "experiment_hash, cell, episode, config_hash, overrides, seed, outcome, reason, instruction, metrics, finished_at"
)


class ResultsDatabaseError(RuntimeError):
    """A results file that is not a usable results database; the message is one line with the path and what to
    do. Nothing is written to such a file, so the rows it may still hold are never overwritten."""


class ResultsStore:
    """SQLite store of episode results at ``path`` (created, or migrated to the current schema, on open).

    Raises:
        ResultsDatabaseError: ``path`` is not an SQLite database (garbage, flipped bytes), is one without the
            results table's columns, or is an empty file beside episode files it should describe.
    """

    def __init__(self, path: str | Path) -> None:
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._refuse_truncated()
        try:
            self._db = sqlite3.connect(self.path)
        except sqlite3.Error as exc:
            raise ResultsDatabaseError(f"{self.path}: cannot open the results database ({exc})") from None
        try:
            # quick_check reads every page: flipped bytes inside a table fail here, not halfway through a run
            check = self._db.execute("PRAGMA quick_check").fetchone()
            if check is None or check[0] != "ok":
                raise sqlite3.DatabaseError(str(check[0] if check else "no answer")[:80])
            self._db.execute("PRAGMA journal_mode=WAL")
            self._migrate()
            self._check_columns()
        except sqlite3.Error as exc:
            self._db.close()
            raise ResultsDatabaseError(
                f"{self.path}: not a usable results database ({str(exc)[:80]}); move it aside to start over, or "
                "restore it from a copy"
            ) from None

    def _refuse_truncated(self) -> None:
        """An empty ``results.db`` beside episode files is a truncated store, not a new one: opening it would
        silently run every episode again over the files of the lost rows."""
        if not self.path.is_file() or self.path.stat().st_size:
            return
        wal = self.path.with_name(self.path.name + "-wal")
        if wal.is_file() and wal.stat().st_size:
            return  # the rows are in the write-ahead log; SQLite recovers them on open
        episodes = self.path.parent / "episodes"
        if episodes.is_dir() and any(episodes.iterdir()):
            raise ResultsDatabaseError(
                f"{self.path}: the results database is empty (0 bytes) but {episodes} holds episode files; restore "
                "it from a copy, or delete the run directory to run every episode again"
            )

    def _check_columns(self) -> None:
        cols = {r[1] for r in self._db.execute("PRAGMA table_info(episodes)")}
        missing = [c.strip() for c in COLUMNS.split(",") if c.strip() not in cols]
        if missing:
            raise sqlite3.DatabaseError(f"table episodes lacks column {missing[0]}")

    def _migrate(self) -> None:
        version = self._db.execute("PRAGMA user_version").fetchone()[0]
        if version >= VERSION:
            return
        cols = {r[1] for r in self._db.execute("PRAGMA table_info(episodes)")}
        script = MIGRATE_V1.format(schema=SCHEMA) if cols and "cell" not in cols else SCHEMA
        # executescript commits first; wrapping in BEGIN/COMMIT makes the rebuild all-or-nothing
        self._db.executescript(f"BEGIN;\n{script}\nPRAGMA user_version = {VERSION};\nCOMMIT;")

    def finished(self, experiment_hash: str, cell: int = 0) -> set[int]:
        """Episode indices already stored for one cell of ``experiment_hash``."""
        rows = self._db.execute(
            "SELECT episode FROM episodes WHERE experiment_hash = ? AND cell = ?", (experiment_hash, cell)
        )
        return {r[0] for r in rows}

    def finished_keys(self, experiment_hash: str) -> set[tuple[int, int]]:
        """``(cell, episode)`` pairs already stored for ``experiment_hash``."""
        rows = self._db.execute("SELECT cell, episode FROM episodes WHERE experiment_hash = ?", (experiment_hash,))
        return {(c, e) for c, e in rows}

    def add(
        self,
        experiment_hash: str,
        episode: int,
        seed: int,
        outcome: str,
        reason: str,
        instruction: str,
        metrics: dict[str, float],
        *,
        cell: int = 0,
        config_hash: str | None = None,
        overrides: dict[str, Any] | None = None,
    ) -> None:
        """Insert one episode's row in its own transaction (an existing row for the key is an error).

        Args:
            experiment_hash: the experiment's key (a single run: its config hash).
            episode: episode index within the cell.
            seed: the episode's seed.
            outcome: an ``Outcome`` value.
            reason: why the episode ended.
            instruction: the task's instruction text.
            metrics: scalar metrics, SI units (see ``lab.runner.episode``).
            cell: sweep cell index (0 for a single run).
            config_hash: the cell's resolved config hash (default: ``experiment_hash``).
            overrides: the cell's dotted-path overrides (default: none).
        """
        with self._db:
            self._db.execute(
                f"INSERT INTO episodes ({COLUMNS}, success, spl) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
                (
                    experiment_hash,
                    cell,
                    episode,
                    config_hash or experiment_hash,
                    json.dumps(overrides or {}, sort_keys=True),
                    seed,
                    outcome,
                    reason,
                    instruction,
                    json.dumps(metrics, sort_keys=True),
                    time.time(),
                    metrics.get("success"),
                    metrics.get("spl"),
                ),
            )

    def rows(self, experiment_hash: str | None = None) -> list[dict[str, Any]]:
        """All rows (of one experiment) ordered by cell and episode, metrics and overrides decoded."""
        query = f"SELECT {COLUMNS} FROM episodes"
        args: tuple = ()
        if experiment_hash is not None:
            query += " WHERE experiment_hash = ?"
            args = (experiment_hash,)
        out = []
        for exp, cell, ep, h, overrides, seed, outcome, reason, instr, metrics, finished in self._db.execute(
            query + " ORDER BY experiment_hash, cell, episode", args
        ):
            out.append(
                {
                    "experiment_hash": exp,
                    "config_hash": h,
                    "cell": cell,
                    "episode": ep,
                    "seed": seed,
                    "outcome": outcome,
                    "reason": reason,
                    "instruction": instr,
                    "metrics": json.loads(metrics),
                    "overrides": json.loads(overrides),
                    "finished_at": finished,
                }
            )
        return out

    def experiments(self) -> list[str]:
        """Experiment hashes present, most recently written first."""
        rows = self._db.execute(
            "SELECT experiment_hash FROM episodes GROUP BY experiment_hash ORDER BY MAX(finished_at) DESC"
        )
        return [r[0] for r in rows]

    def close(self) -> None:
        self._db.close()

    def __enter__(self) -> ResultsStore:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
