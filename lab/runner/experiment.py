"""Running an experiment: episodes in order, each stored as it finishes; resumable; summary at the end."""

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
    from lab.results.artifacts import plot_topdown, save_trajectories, save_video
    from lab.runner.episode import episode_seed, run_episode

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
            for i in todo:
                rec = run_episode(cfg, i, record_video=cfg.output.video)
                stem = run_dir / "episodes" / f"{i:05d}"
                if rec.arrays:
                    if cfg.output.save_trajectories:
                        save_trajectories(rec, stem.with_suffix(".npz"))
                    if cfg.output.plot:
                        plot_topdown(rec, stem.with_name(stem.name + "_topdown.png"))
                    if cfg.output.video and rec.frames:
                        save_video(rec.frames, stem.with_name(stem.name + "_camera"), cfg.output.video_fps)
                store.add(h, i, episode_seed(cfg.seed, i), rec.outcome.value, rec.reason, rec.instruction, rec.metrics)
                progress.update(bar, advance=1, last=f"ep {i}: {rec.outcome.value}")
        rows = store.rows(h)
    finally:
        store.close()
    summary = summarize(rows)
    console.print(summary_table(summary, f"{cfg.name}  ({run_dir})"))
    console.print(f"outcomes: {outcome_line(summary)}")
    return RunResult(run_dir, h, summary, rows, len(done))
