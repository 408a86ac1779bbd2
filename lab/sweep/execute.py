"""Running a sweep: every (cell, episode) not yet stored, on the chosen executor, written as it finishes.

Run directory ``<root>/<name>-<experiment hash>/``::

    sweep.yaml                  the experiment tree as given (base config and its sweep block)
    cells.json                  per cell: index, label, overrides, resolved config hash, episode count
    results.db                  SQLite, one row per (experiment hash, cell, episode) (lab.results.store)
    cells/<cell>/config.yaml    the cell's resolved config
    cells/<cell>/episodes/      NNNNN.npz (trajectories, plans, map), NNNNN_topdown.png, NNNNN_camera.mp4

Only this (driver) process writes: workers return each episode's row and files, the driver writes the files
and then the row in its own transaction. A sweep killed at any moment keeps every row it wrote; a rerun of
the same command skips those and runs the rest, so it ends with exactly cells x episodes rows.
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from lab.config import ExperimentConfig, config_hash, dump_resolved
from lab.results.store import ResultsStore
from lab.sweep.executors import ExecutorName, stream
from lab.sweep.expand import Cell, base_tree, cell_config, expand


@dataclass
class SweepResult:
    """Where a sweep wrote its results, its cells, and every stored row."""

    run_dir: Path
    cells: list[Cell]
    rows: list[dict[str, Any]]  # config_hash, cell, episode, seed, outcome, reason, instruction, metrics, overrides
    skipped: int  # episodes found finished and not run again
    experiment_hash: str = ""
    configs: list[ExperimentConfig] = field(default_factory=list)  # per cell, resolved


def experiment_hash(cells: list[Cell], configs: list[ExperimentConfig]) -> str:
    """A short stable hash of a sweep: every cell's overrides and resolved config hash, in order.

    It changes with the base config or the sweep block (either changes some cell's resolved config) but not
    with ``episodes`` or ``output`` (like :func:`lab.config.config_hash`), so more episodes resume a sweep.
    """
    parts = [[c.overrides, config_hash(cfg)] for c, cfg in zip(cells, configs, strict=True)]
    text = json.dumps({"sweep": parts}, sort_keys=True, default=str)
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def cell_dir(run_dir: str | Path, cell: int) -> Path:
    """``run_dir/cells/0003``: where a cell's config and episode files live."""
    return Path(run_dir) / "cells" / f"{cell:04d}"


def run_sweep(
    raw: dict[str, Any],
    root: str | Path | None = None,
    executor: ExecutorName = "pool",
    workers: int | None = None,
    address: str | None = None,
    quiet: bool = False,
    cells: list[Cell] | None = None,
    name: str | None = None,
) -> SweepResult:
    """Run every cell of a sweep, resuming a run directory that already holds some of it.

    Args:
        raw: the experiment tree, possibly with a ``sweep:`` block (see :mod:`lab.sweep.expand`).
        root: parent of the run directory (default: the base config's ``output.dir``).
        executor: ``serial``, ``pool`` (local processes, the default) or ``ray``.
        workers: pool size / local Ray CPUs (default: every core).
        address: Ray cluster address (``ray`` only).
        quiet: no progress bar or table.
        cells: explicit cells, replacing the expansion of ``raw["sweep"]``.
        name: run directory prefix (default: the config's ``name``).

    Raises:
        ConfigError: a bad sweep block or a cell whose config does not validate (before anything runs).
    """
    from rich.console import Console

    cells = expand(raw.get("sweep")) if cells is None else list(cells)
    configs = [cell_config(raw, c) for c in cells]
    h = experiment_hash(cells, configs)
    run_dir = Path(root or configs[0].output.dir) / f"{name or configs[0].name}-{h}"
    _write_layout(run_dir, raw, cells, configs)
    console = Console(quiet=quiet)
    store = ResultsStore(run_dir / "results.db")
    try:
        done = store.finished_keys(h)
        tasks = [
            (cfg, c.index, e)
            for c, cfg in zip(cells, configs, strict=True)
            for e in range(cfg.episodes)
            if (c.index, e) not in done
        ]
        if done:
            console.print(f"[dim]resuming: {len(done)} episode(s) already in {run_dir / 'results.db'}[/dim]")
        by_index = {c.index: (c, cfg) for c, cfg in zip(cells, configs, strict=True)}
        with _progress(console, quiet) as progress:
            bar = progress.add_task(f"{name or configs[0].name} ({executor})", total=len(tasks), last="")
            for res in stream(tasks, executor, workers, address):
                cell, cfg = by_index[res.cell]
                episodes = cell_dir(run_dir, res.cell) / "episodes"
                for fname, data in res.files.items():  # files first: a row is only written once they exist
                    (episodes / fname).write_bytes(data)
                store.add(
                    h,
                    res.episode,
                    res.seed,
                    res.outcome,
                    res.reason,
                    res.instruction,
                    res.metrics,
                    cell=res.cell,
                    config_hash=config_hash(cfg),
                    overrides=cell.overrides,
                )
                progress.update(bar, advance=1, last=f"cell {res.cell} ep {res.episode}: {res.outcome}")
        rows = store.rows(h)
    finally:
        store.close()
    if not quiet:
        from lab.sweep.summary import sweep_table

        console.print(sweep_table(cells, rows, f"{name or configs[0].name}  ({run_dir})"))
    return SweepResult(run_dir, cells, rows, len(done), h, configs)


def _write_layout(run_dir: Path, raw: dict[str, Any], cells: list[Cell], configs: list[ExperimentConfig]) -> None:
    import yaml

    run_dir.mkdir(parents=True, exist_ok=True)
    tree = base_tree(raw)
    if raw.get("sweep"):
        tree["sweep"] = raw["sweep"]
    (run_dir / "sweep.yaml").write_text(yaml.safe_dump(tree, sort_keys=False))
    meta = []
    for c, cfg in zip(cells, configs, strict=True):
        d = cell_dir(run_dir, c.index)
        (d / "episodes").mkdir(parents=True, exist_ok=True)
        (d / "config.yaml").write_text(dump_resolved(cfg))
        meta.append(
            {
                "index": c.index,
                "label": c.label,
                "overrides": c.overrides,
                "config_hash": config_hash(cfg),
                "episodes": cfg.episodes,
            }
        )
    (run_dir / "cells.json").write_text(json.dumps(meta, indent=1, default=str))


def _progress(console: Any, quiet: bool) -> Any:
    from lab.progress import progress_bar

    return progress_bar(console, quiet)
