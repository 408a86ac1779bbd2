"""Closed-loop evaluation of trained policies on held-out scenes (``navlab evaluate FILE``).

An evaluation file names task experiments (body + task + scene), policies and camera rigs; every experiment
runs as one sweep over ``policy x rig`` (:func:`lab.sweep.execute.run_sweep`, so it resumes and runs on the
local pool or Ray), with the evaluation's own seed, so the scenes differ from the training data's. With
``collections:`` (collection files) or ``data:`` (datasets) given, the evaluation checks that no evaluated
scene seed occurs in the training data and says so. Collection files suffice on a fresh clone: a source's
episode seeds are a function of its seed and episode index, so they are the dataset's seeds without the
data; datasets that are absent are named as not checked. The result is a table of SR and SPL per
(experiment, policy, rig), in markdown, CSV and JSON.
"""

from __future__ import annotations

import csv
import json
import math
from pathlib import Path
from typing import Any

from pydantic import Field

from lab.config.strict import Strict


class _Section(Strict):
    """Strict (lab.config.strict): unknown keys, non-finite numbers and booleans as numbers are errors."""


class EvalTask(_Section):
    """One task experiment: ``experiment`` is a YAML path (relative to the evaluation file)."""

    name: str = Field(..., pattern=r"^[A-Za-z0-9_.-]+$")
    experiment: str
    episodes: int | None = Field(None, ge=1, le=100_000, description="null: the evaluation's episodes")


class EvalConfig(_Section):
    """An evaluation: tasks x policies x rigs on held-out seeds.

    Attributes:
        name: run name (the directory under ``out``).
        seed: experiment seed of every task (episode and scene seeds derive from it; keep it apart from the
            training sources' seeds).
        episodes: episodes per cell.
        quick_episodes: episodes per cell with ``--quick``.
        out: root of the run directories.
        data: training datasets whose scene seeds must not appear in the evaluation.
        collections: collection files (relative to the evaluation file) whose sources' episode seeds must
            not appear in the evaluation; unlike ``data`` they need no collected data.
        policies: name -> policy section; a section of the experiment's own policy type is merged into the
            experiment's section (keeps e.g. the UAV expert's waypoint spacing).
        rigs: name -> camera sections (``robot.cameras``).
        tasks: the experiments.
    """

    name: str = Field("eval", pattern=r"^[A-Za-z0-9_.-]+$")
    seed: int = Field(7, ge=0, le=2**32 - 1)
    episodes: int = Field(20, ge=1, le=100_000)
    quick_episodes: int = Field(2, ge=1, le=100_000)
    out: str = "runs/eval"
    data: list[str] = Field(default_factory=list)
    collections: list[str] = Field(default_factory=list)
    policies: dict[str, dict[str, Any]] = Field(..., min_length=1)
    rigs: dict[str, list[dict[str, Any]]] = Field(..., min_length=1)
    tasks: list[EvalTask] = Field(..., min_length=1)


def load_eval_config(path: str | Path, overrides: list[str] | tuple[str, ...] = ()) -> tuple[EvalConfig, Path]:
    """Read and validate an evaluation file; returns it and its directory."""
    from lab.config.loader import load_yaml_model

    return load_yaml_model(path, EvalConfig, "evaluation", overrides), Path(path).parent


def resolve_path(base: Path, p: str) -> Path:
    """``p`` as given when absolute or present, else relative to the evaluation file's directory ``base``."""
    q = Path(p)
    return q if q.is_absolute() or q.exists() else base / q


def task_cells(cfg: EvalConfig, raw: dict[str, Any]) -> list:
    """The ``policy x rig`` cells of one experiment tree."""
    from lab.sweep.expand import make_cells

    own = dict(raw.get("policy") or {"type": "expert"})
    overrides = []
    for pol in cfg.policies.values():
        section = {**own, **pol} if pol.get("type", own.get("type")) == own.get("type") else dict(pol)
        for cams in cfg.rigs.values():
            overrides.append({"policy": section, "robot.cameras": cams})
    return make_cells(overrides)


def training_seeds(roots: list[Path]) -> set[int]:
    """Every episode (= scene) seed of the training datasets."""
    from lab.data.shards import read_table

    seeds: set[int] = set()
    for root in roots:
        seeds |= set(read_table(root, "episodes", ["seed"]).column("seed").to_pylist())
    return seeds


def collection_seeds(paths: list[Path]) -> set[int]:
    """Every episode (= scene) seed the collection files record, derived as the collector derives them."""
    from lab.data.config import load_collect_config
    from lab.runner.episode import episode_seed

    seeds: set[int] = set()
    for path in paths:
        cfg, _ = load_collect_config(str(path))
        for src in cfg.sources:
            seeds |= {episode_seed(src.seed, i) for i in range(src.episodes)}
    return seeds


def held_out_check(cfg: EvalConfig, base: Path, eval_seeds: set[int], collected: set[int]) -> str:
    """One line: how many evaluated scene seeds occur in the training data.

    Args:
        collected: :func:`collection_seeds` of the evaluation's collection files (read before the run, so
            a bad file fails it at once).
    """
    seeds = set(collected)
    roots = {d: resolve_path(base, d) for d in cfg.data}
    present = [r for r in roots.values() if (r / "dataset.json").is_file()]
    seeds |= training_seeds(present)
    checked = []
    if cfg.collections:
        checked.append(f"{len(cfg.collections)} collection files")
    if present:
        checked.append(f"{len(present)} datasets")
    line = (
        f"held-out check: {len(eval_seeds & seeds)} of {len(eval_seeds)} evaluation scene seeds occur in the "
        f"training data ({' and '.join(checked) or 'nothing'} checked)"
    )
    absent = [d for d, r in roots.items() if r not in present]  # as written: they resolve nowhere
    if absent:
        line += f"; datasets absent, not checked: {', '.join(absent)}"
    return line


def _mean_ci(metric: str, values: list[float]) -> tuple[float, float, float]:
    """Mean and 95 % interval ``(lo, hi)`` as the report computes them (``lab.report.stats``: Wilson for SR, a
    bootstrap inside [0, 1] for SPL; NaN bounds below 3 episodes)."""
    from lab.report.stats import interval

    ci = interval(metric, values)
    return ci.mean, ci.lo, ci.hi


def evaluate(
    cfg: EvalConfig,
    base: Path,
    quick: bool = False,
    executor: str = "pool",
    workers: int | None = None,
    address: str | None = None,
    quiet: bool = False,
) -> list[dict[str, Any]]:
    """Run every task's sweep and write ``table.md``, ``table.csv`` and ``results.json`` under ``out/name``."""
    from rich.console import Console

    from lab.config.loader import read_yaml_mapping
    from lab.sweep.execute import run_sweep

    console = Console(quiet=quiet)
    out = Path(cfg.out) / (cfg.name + ("-quick" if quick else ""))
    out.mkdir(parents=True, exist_ok=True)
    names = [(p, r) for p in cfg.policies for r in cfg.rigs]
    collected = collection_seeds([resolve_path(base, c) for c in cfg.collections])
    table: list[dict[str, Any]] = []
    eval_seeds: set[int] = set()
    for task in cfg.tasks:
        raw = read_yaml_mapping(resolve_path(base, task.experiment))
        raw["seed"] = cfg.seed
        raw["episodes"] = cfg.quick_episodes if quick else (task.episodes or cfg.episodes)
        raw.setdefault("output", {})["dir"] = str(out / "runs")
        cells = task_cells(cfg, raw)
        res = run_sweep(raw, out / "runs", executor, workers, address, quiet, cells=cells, name=task.name)
        for cell in res.cells:
            rows = [r for r in res.rows if r["cell"] == cell.index]
            eval_seeds |= {int(r["seed"]) for r in rows}
            policy, rig = names[cell.index]
            sr, sr_lo, sr_hi = _mean_ci("success", [float(r["outcome"] == "success") for r in rows])
            spl, spl_lo, spl_hi = _mean_ci("spl", [float(r["metrics"].get("spl", 0.0) or 0.0) for r in rows])
            table.append(
                {
                    "task": task.name,
                    "policy": policy,
                    "rig": rig,
                    "episodes": len(rows),
                    "sr": sr,
                    "sr_lo95": sr_lo,
                    "sr_hi95": sr_hi,
                    "spl": spl,
                    "spl_lo95": spl_lo,
                    "spl_hi95": spl_hi,
                    "collisions": sum(float(r["metrics"].get("collisions", 0.0) or 0.0) for r in rows)
                    / max(len(rows), 1),
                    "outcomes": _count([r["outcome"] for r in rows]),
                }
            )
    held = ""
    if cfg.data or cfg.collections:
        held = held_out_check(cfg, base, eval_seeds, collected)
        console.print(held)
    _write(out, cfg, table, held, quick)
    console.print(f"evaluation table: {out / 'table.md'}")
    console.print((out / "table.md").read_text())
    return table


def _sr_text(row: dict[str, Any]) -> str:
    """``"34 % [22, 48]"``: SR and its Wilson interval in percent (the interval from 3 episodes on)."""
    text = f"{100 * row['sr']:.0f} %"
    if math.isfinite(row["sr_lo95"]) and math.isfinite(row["sr_hi95"]):
        text += f" [{100 * row['sr_lo95']:.0f}, {100 * row['sr_hi95']:.0f}]"
    return text


def _count(items: list[str]) -> dict[str, int]:
    out: dict[str, int] = {}
    for i in items:
        out[i] = out.get(i, 0) + 1
    return out


def _write(out: Path, cfg: EvalConfig, table: list[dict[str, Any]], held: str, quick: bool) -> None:
    (out / "results.json").write_text(json.dumps({"held_out": held, "rows": table}, indent=2) + "\n")
    with (out / "table.csv").open("w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=[k for k in table[0] if k != "outcomes"])
        w.writeheader()
        for row in table:
            w.writerow({k: v for k, v in row.items() if k != "outcomes"})
    rigs = list(cfg.rigs)
    head = "| task | policy | " + " | ".join(f"SR {r} | SPL {r}" for r in rigs) + " |"
    lines = [f"# {cfg.name}{' (quick)' if quick else ''}: SR / SPL on held-out scenes (seed {cfg.seed})", ""]
    if held:
        lines += [held, ""]
    lines += [head, "|" + " --- |" * (2 + 2 * len(rigs))]
    by = {(r["task"], r["policy"], r["rig"]): r for r in table}
    for task in dict.fromkeys(r["task"] for r in table):
        for policy in cfg.policies:
            cells = []
            for rig in rigs:
                r = by.get((task, policy, rig))
                cells += [_sr_text(r), f"{r['spl']:.2f}"] if r else ["-", "-"]
            lines.append(f"| {task} | {policy} | " + " | ".join(cells) + " |")
    n = {r["episodes"] for r in table}
    lines += ["", f"episodes per cell: {sorted(n)}"]
    (out / "table.md").write_text("\n".join(lines) + "\n")
