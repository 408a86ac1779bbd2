"""A run directory's results as one flat table: one row per episode, overrides and metrics as columns.

Columns, in order: ``experiment_hash, cell, label, episode, seed, outcome, reason, instruction, config_hash``,
then one column per swept config path (named by the path, e.g. ``robot.mass``; a path that collides with a
fixed column, such as ``seed``, is named ``sweep.seed``), then one column per metric (SI units, names as in
``lab.runner.episode``), then ``finished_at`` [s, Unix time]. A metric an episode lacks is null. Override
values that are lists or mappings are JSON text; a column mixing numbers and text is text.

Errors are one line: ``lab.results.store.ResultsDatabaseError`` for a ``results.db`` that is not a results
database (or holds a row that cannot be decoded), ``lab.config.ConfigError`` for a ``cells.json`` that is not
a list of cells.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from lab.config.loader import ConfigError
from lab.results.store import ResultsDatabaseError, ResultsStore

FIXED = ("experiment_hash", "cell", "label", "episode", "seed", "outcome", "reason", "instruction", "config_hash")


def read_cells(run_dir: Path) -> list[dict[str, Any]] | None:
    """A sweep's ``cells.json``: per cell ``index`` (int), ``label`` (str) and ``overrides`` (a mapping);
    None for a single run (no ``cells.json``).

    Raises:
        ConfigError: the file is not JSON, or not a list of such cells.
    """
    path = Path(run_dir) / "cells.json"
    if not path.is_file():
        return None
    try:
        meta = json.loads(path.read_text())
    except (ValueError, UnicodeDecodeError) as exc:
        raise ConfigError(f"{path}: not valid JSON ({str(exc).splitlines()[0][:80]})") from None
    if not isinstance(meta, list):
        raise ConfigError(f"{path}: expected a list of cells, got {type(meta).__name__}")
    cells = []
    for i, m in enumerate(meta):
        try:
            index, label, overrides = int(m["index"]), str(m["label"]), m.get("overrides", {})
        except (TypeError, KeyError, ValueError, AttributeError):
            raise ConfigError(f"{path}: entry {i} is not a cell with an integer index and a label") from None
        if not isinstance(overrides, dict):
            raise ConfigError(f"{path}: entry {i}: overrides must be a mapping, got {type(overrides).__name__}")
        cells.append({**m, "index": index, "label": label, "overrides": overrides})
    return cells


def cell_labels(run_dir: Path) -> dict[int, str]:
    """Cell index -> label from ``cells.json`` (a single run's one cell is ``base``)."""
    meta = read_cells(run_dir)
    if meta is None:
        return {0: "base"}
    return {c["index"]: c["label"] for c in meta}


def flat_rows(run_dir: str | Path) -> list[dict[str, Any]]:
    """Every stored row of ``run_dir`` flattened to one mapping per episode, all with the same keys."""
    run_dir = Path(run_dir)
    rows = read_rows(run_dir / "results.db")
    labels = cell_labels(run_dir)
    override_cols: dict[str, str] = {}  # path -> column name, in first-seen order
    metric_cols: set[str] = set()
    for r in rows:
        for path in r["overrides"]:
            override_cols.setdefault(path, f"sweep.{path}" if path in FIXED or path == "finished_at" else path)
        metric_cols.update(r["metrics"])
    metrics = sorted(metric_cols - set(override_cols.values()) - set(FIXED))
    out = []
    for r in rows:
        flat: dict[str, Any] = {k: r[k] for k in FIXED if k != "label"}
        flat["label"] = labels.get(r["cell"], "")
        for path, col in override_cols.items():
            flat[col] = _scalar(r["overrides"].get(path))
        for m in metrics:
            flat[m] = r["metrics"].get(m)
        flat["finished_at"] = r["finished_at"]
        out.append({k: flat[k] for k in (*FIXED, *override_cols.values(), *metrics, "finished_at")})
    return _unify(out)


def read_rows(db: Path) -> list[dict[str, Any]]:
    """Every stored row of the results database ``db`` (``ResultsStore.rows``), decodable or an error.

    Raises:
        ResultsDatabaseError: ``db`` is missing (a reader never creates one) or not a results database, or a row's
            JSON cannot be decoded.
    """
    if not Path(db).is_file():
        raise ResultsDatabaseError(f"{db}: no results database there")
    with ResultsStore(db) as store:
        try:
            rows = store.rows()
        except ValueError as exc:  # a row's metrics or overrides are not JSON
            raise ResultsDatabaseError(f"{db}: a stored row cannot be decoded ({str(exc)[:80]})") from None
    for r in rows:
        for key in ("metrics", "overrides"):
            if not isinstance(r[key], dict):
                r[key] = {}
    return rows


def _scalar(value: Any) -> Any:
    if isinstance(value, dict | list):
        return json.dumps(value, sort_keys=True)
    return value


def _unify(rows: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """Give every column one type: ints and floats mix as floats; anything mixed with text becomes text."""
    if not rows:
        return rows
    for col in rows[0]:
        kinds = {type(r[col]) for r in rows if r[col] is not None}
        if len(kinds) <= 1:
            continue
        if kinds <= {int, float}:
            for r in rows:
                r[col] = None if r[col] is None else float(r[col])
        else:
            for r in rows:
                r[col] = None if r[col] is None else (r[col] if isinstance(r[col], str) else json.dumps(r[col]))
    return rows


def to_table(run_dir: str | Path):
    """The flat table as a ``pyarrow.Table``."""
    import pyarrow as pa

    rows = flat_rows(run_dir)
    if not rows:
        return pa.table({k: pa.array([], pa.string()) for k in (*FIXED, "finished_at")})
    return pa.Table.from_pylist(rows)


def export(run_dir: str | Path, fmt: str = "parquet", out: str | Path | None = None) -> Path:
    """Write the flat table of ``run_dir`` as parquet or CSV; returns the file (default ``results.<fmt>``)."""
    run_dir = Path(run_dir)
    path = Path(out) if out else run_dir / f"results.{fmt}"
    path.parent.mkdir(parents=True, exist_ok=True)
    table = to_table(run_dir)
    if fmt == "parquet":
        import pyarrow.parquet as pq

        pq.write_table(table, path)
    elif fmt == "csv":
        import pyarrow.csv as pacsv

        pacsv.write_csv(table, path)
    else:
        raise ValueError(f"unknown export format {fmt!r} (expected parquet or csv)")
    return path
