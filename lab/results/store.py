"""The run's embedded SQLite results database: one row per (experiment hash, episode).

Rows are written in one transaction each, right after their episode, so a killed run keeps every episode it
finished and a rerun of the same config skips them (a finished episode is never run or written twice).
"""

from __future__ import annotations

import json
import sqlite3
import time
from pathlib import Path
from typing import Any

SCHEMA = """
CREATE TABLE IF NOT EXISTS episodes (
    config_hash TEXT NOT NULL,
    episode     INTEGER NOT NULL,
    seed        INTEGER NOT NULL,
    outcome     TEXT NOT NULL,
    reason      TEXT NOT NULL,
    instruction TEXT NOT NULL,
    success     REAL,
    spl         REAL,
    metrics     TEXT NOT NULL,     -- JSON object of every scalar metric
    finished_at REAL NOT NULL,     -- [s] Unix time
    PRIMARY KEY (config_hash, episode)
);
"""


class ResultsStore:
    """SQLite store of episode results at ``path``."""

    def __init__(self, path: str | Path) -> None:
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._db = sqlite3.connect(self.path)
        self._db.execute("PRAGMA journal_mode=WAL")
        self._db.executescript(SCHEMA)

    def finished(self, config_hash: str) -> set[int]:
        """Episode indices already stored for ``config_hash``."""
        rows = self._db.execute("SELECT episode FROM episodes WHERE config_hash = ?", (config_hash,))
        return {r[0] for r in rows}

    def add(
        self,
        config_hash: str,
        episode: int,
        seed: int,
        outcome: str,
        reason: str,
        instruction: str,
        metrics: dict[str, float],
    ) -> None:
        """Insert one episode's row (an existing row for the same key is an error: never written twice)."""
        with self._db:
            self._db.execute(
                "INSERT INTO episodes VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
                (
                    config_hash,
                    episode,
                    seed,
                    outcome,
                    reason,
                    instruction,
                    metrics.get("success"),
                    metrics.get("spl"),
                    json.dumps(metrics, sort_keys=True),
                    time.time(),
                ),
            )

    def rows(self, config_hash: str | None = None) -> list[dict[str, Any]]:
        """All rows (of one hash) ordered by episode, metrics decoded."""
        query = "SELECT config_hash, episode, seed, outcome, reason, instruction, metrics FROM episodes"
        args: tuple = ()
        if config_hash is not None:
            query += " WHERE config_hash = ?"
            args = (config_hash,)
        out = []
        for h, ep, seed, outcome, reason, instr, metrics in self._db.execute(query + " ORDER BY episode", args):
            out.append(
                {
                    "config_hash": h,
                    "episode": ep,
                    "seed": seed,
                    "outcome": outcome,
                    "reason": reason,
                    "instruction": instr,
                    "metrics": json.loads(metrics),
                }
            )
        return out

    def close(self) -> None:
        self._db.close()
