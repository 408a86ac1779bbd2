"""Closed-loop evaluation of trained policies on held-out scenes (``navlab evaluate FILE``).

An evaluation file names task experiments (body + task + scene), policies and camera rigs; every experiment
runs as one sweep over ``policy x rig`` (:func:`lab.sweep.execute.run_sweep`, so it resumes and runs on the
local pool or Ray), with the evaluation's own seed, so the scenes differ from the training data's. With
``collections:`` (collection files) or ``data:`` (datasets) given, the evaluation checks that no evaluated
scene seed occurs in the training data and says so. Collection files suffice on a fresh clone: a source's
episode seeds are a function of its seed and episode index, so they are the dataset's seeds without the
data; datasets that are absent are named as not checked. The result is a table per (experiment, policy, rig)
of the file's ``metrics`` (SR and SPL by default; nDTW, TR and CR for the protocol), each with its 95 %
interval, in markdown, CSV and JSON.
"""

from __future__ import annotations

import csv
import json
import math
from collections.abc import Callable
from pathlib import Path
from typing import Any, Literal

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
        rigs: name -> camera sections (``robot.cameras``); null: the body's own default rig (the car's six).
        tasks: the experiments.
        metrics: the table's columns per rig, each a mean with its 95 % interval (:data:`METRICS`): ``sr``
            success rate, ``spl``, ``ndtw`` (against the reference path), ``tr`` tracking rate (share of the
            episode following), ``cr`` collision rate (share of episodes with a collision); driving: ``pdms``
            (the PDM-style score) and ``afc`` at-fault collision rate (share of episodes whose NC is 0).
    """

    name: str = Field("eval", pattern=r"^[A-Za-z0-9_.-]+$")
    seed: int = Field(7, ge=0, le=2**32 - 1)
    episodes: int = Field(20, ge=1, le=100_000)
    quick_episodes: int = Field(2, ge=1, le=100_000)
    out: str = "runs/eval"
    data: list[str] = Field(default_factory=list)
    collections: list[str] = Field(default_factory=list)
    policies: dict[str, dict[str, Any]] = Field(..., min_length=1)
    rigs: dict[str, list[dict[str, Any]] | None] = Field(..., min_length=1)
    tasks: list[EvalTask] = Field(..., min_length=1)
    metrics: list[Literal["sr", "spl", "ndtw", "tr", "cr", "pdms", "afc"]] = Field(
        default_factory=lambda: ["sr", "spl"], min_length=1
    )


# column -> (the store's metric name, its interval, read from a results row; None where the row lacks it)
METRICS: dict[str, tuple[str, str, Callable[[dict[str, Any]], float | None]]] = {
    "sr": ("success", "SR", lambda r: float(r["outcome"] == "success")),
    "spl": ("spl", "SPL", lambda r: float(r["metrics"].get("spl", 0.0) or 0.0)),
    "ndtw": ("ndtw", "nDTW", lambda r: r["metrics"].get("ndtw")),
    "tr": ("tracking_rate", "TR", lambda r: r["metrics"].get("tracking_rate")),
    "cr": ("collided", "CR", lambda r: r["metrics"].get("collided")),
    "pdms": ("pdms", "PDMS", lambda r: r["metrics"].get("pdms")),
    "afc": ("at_fault_collision", "AFC", lambda r: _at_fault(r["metrics"])),
}


def _at_fault(metrics: dict[str, Any]) -> float | None:
    """1 where a driving episode had an at-fault collision (its no-collision score NC is 0), else 0; None for a task
    without NC (not driving)."""
    nc = metrics.get("nc")
    return None if nc is None else float(nc == 0.0)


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
        for cams in cfg.rigs.values():  # null: keep the experiment's own cameras
            overrides.append({"policy": section} if cams is None else {"policy": section, "robot.cameras": cams})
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
            table.append(_row(task.name, policy, rig, rows, cfg.metrics))
    held = ""
    if cfg.data or cfg.collections:
        held = held_out_check(cfg, base, eval_seeds, collected)
        console.print(held)
    _write(out, cfg, table, held, quick)
    console.print(f"evaluation table: {out / 'table.md'}")
    console.print((out / "table.md").read_text())
    return table


def _row(task: str, policy: str, rig: str, rows: list[dict[str, Any]], metrics: list[str]) -> dict[str, Any]:
    """One table row: each metric's mean and 95 % interval over ``rows`` (NaN where no row has the metric), the
    mean number of collisions and the outcome counts."""
    row: dict[str, Any] = {"task": task, "policy": policy, "rig": rig, "episodes": len(rows)}
    for key in dict.fromkeys(["sr", "spl", *metrics]):
        name, _, read = METRICS[key]
        values = [float(v) for v in map(read, rows) if v is not None]
        mean, lo, hi = _mean_ci(name, values) if values else (math.nan, math.nan, math.nan)
        row.update({key: mean, f"{key}_lo95": lo, f"{key}_hi95": hi})
    row["collisions"] = sum(float(r["metrics"].get("collisions", 0.0) or 0.0) for r in rows) / max(len(rows), 1)
    row["outcomes"] = _count([r["outcome"] for r in rows])
    return row


def _cell_text(row: dict[str, Any] | None, key: str) -> str:
    """``"34 % [22, 48]"`` for rates and scores in percent with the interval (from 3 episodes on); ``"0.81"`` for
    SPL; ``"0.78 [0.70, 0.85]"`` for PDMS (a score in [0, 1], as NAVSIM writes it); ``-`` where the task has no
    such metric."""
    if row is None or not math.isfinite(row[key]):
        return "-"
    if key == "spl":
        return f"{row[key]:.2f}"
    lo, hi = row[f"{key}_lo95"], row[f"{key}_hi95"]
    bounded = math.isfinite(lo) and math.isfinite(hi)
    if key == "pdms":
        return f"{row[key]:.2f}" + (f" [{lo:.2f}, {hi:.2f}]" if bounded else "")
    text = f"{100 * row[key]:.0f} %"
    if bounded:
        text += f" [{100 * lo:.0f}, {100 * hi:.0f}]"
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
    keys = list(dict.fromkeys(cfg.metrics))
    head = "| task | policy | " + " | ".join(f"{METRICS[k][1]} {r}" for r in rigs for k in keys) + " |"
    shown = " / ".join(METRICS[k][1] for k in keys)
    lines = [f"# {cfg.name}{' (quick)' if quick else ''}: {shown} on held-out scenes (seed {cfg.seed})", ""]
    if held:
        lines += [held, ""]
    lines += [head, "|" + " --- |" * (2 + len(keys) * len(rigs))]
    by = {(r["task"], r["policy"], r["rig"]): r for r in table}
    for task in dict.fromkeys(r["task"] for r in table):
        for policy in cfg.policies:
            cells = [_cell_text(by.get((task, policy, rig)), k) for rig in rigs for k in keys]
            lines.append(f"| {task} | {policy} | " + " | ".join(cells) + " |")
    n = {r["episodes"] for r in table}
    lines += ["", f"episodes per cell: {sorted(n)}"]
    (out / "table.md").write_text("\n".join(lines) + "\n")
