"""Running an experiment: episodes in order, each stored as it finishes; resumable; summary at the end.

A single run takes the sweep's path on its serial executor (:func:`lab.sweep.executors.stream`, one cell):
the same task renders each episode's files and returns its row, and this driver writes both, in the single
run's layout (``<run dir>/episodes/``, ``config.yaml``, ``results.db``).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

from lab.config import ExperimentConfig, config_hash, dump_resolved
from lab.results.store import ResultsStore
from lab.runner.summary import outcome_line, summarize, summary_table


@dataclass
class RunResult:
    """Where a run wrote its results, and their summary."""

    run_dir: Path
    config_hash: str
    summary: dict[str, Any]
    rows: list[dict[str, Any]]
    skipped: int  # episodes found finished and not run again


def run_dir_for(cfg: ExperimentConfig, root: str | Path | None = None) -> Path:
    """``<output.dir>/<name>-<config hash>``: a changed config never mixes with an old one's results."""
    return Path(root or cfg.output.dir) / f"{cfg.name}-{config_hash(cfg)}"


def run_experiment(cfg: ExperimentConfig, root: str | Path | None = None, quiet: bool = False) -> RunResult:
    """Run every episode of ``cfg`` not yet in the run's store; print progress and the summary table."""
    from rich.console import Console

    from lab.progress import progress_bar
    from lab.sweep.executors import stream

    console = Console(quiet=quiet)
    h = config_hash(cfg)
    run_dir = run_dir_for(cfg, root)
    (run_dir / "episodes").mkdir(parents=True, exist_ok=True)
    (run_dir / "config.yaml").write_text(dump_resolved(cfg))
    store = ResultsStore(run_dir / "results.db")
    try:
        done = store.finished(h)
        todo = [i for i in range(cfg.episodes) if i not in done]
        if done:
            console.print(f"[dim]resuming: {len(done)} episode(s) already in {run_dir / 'results.db'}[/dim]")
        with progress_bar(console, quiet) as progress:
            bar = progress.add_task(cfg.name, total=len(todo), last="")
            for res in stream([(cfg, 0, i) for i in todo], "serial"):
                for fname, data in res.files.items():  # files first: a row is only written once they exist
                    (run_dir / "episodes" / fname).write_bytes(data)
                store.add(h, res.episode, res.seed, res.outcome, res.reason, res.instruction, res.metrics)
                progress.update(bar, advance=1, last=f"ep {res.episode}: {res.outcome}")
        rows = store.rows(h)
    finally:
        store.close()
    summary = summarize(rows)
    console.print(summary_table(summary, f"{cfg.name}  ({run_dir})"))
    console.print(f"outcomes: {outcome_line(summary)}")
    return RunResult(run_dir, h, summary, rows, len(done))
