"""Sim-to-real readiness study: per body, one-factor-at-a-time perturbation sweeps and the readiness envelope.

Cells: for every body, its nominal cell (the body's overrides only) and, for every factor that applies to it,
one cell per non-nominal level. A factor's first level is the nominal one and reuses the body's nominal cell
(``also`` overrides, e.g. ``execution.mode: async`` for latency, are applied to the other levels only). All cells
share episode seeds (``lab.sweep``), so every level sees the same apartments, starts and goals.

Envelope (:func:`envelope`): walking a factor's levels outwards from nominal, the last level at which the
success rate stays >= ``thresholds.sr_fraction`` x the body's nominal SR and the mean tracking RMSE stays <=
``thresholds.track_rmse`` [m], every level before it passing too. Levels are ordered from benign to severe in
the study file (a falling control rate is written 50, 25, 10).

The policy is the expert (near 100 % SR nominally, so losses are the perturbation's); it reads the task's
oracle, not pixels, so image noise and camera error reach it only through the predicted-collision check
(``metrics.predicted_collision``, ``lab.metrics.predicted_collision``). ``--set base.policy.type=navfom`` runs
the study on NavFoM instead.

Writes ``envelope.{md,csv}``, ``cells.{md,csv}`` (SR, SPL, RMSE, collision and predicted-collision rates per
cell), ``readiness_<factor>.png`` (metrics against the level per body, thresholds marked) and
``study_report.{md,html}`` into the sweep's run directory.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from lab.studies.common import Table, deep_merge, write_report


@dataclass(frozen=True)
class CellSpec:
    """What a cell of the study is: a body at one level of one factor (``factor`` None: the body's nominal)."""

    body: str
    factor: str | None
    level: float
    overrides: dict[str, Any] = field(default_factory=dict)


def _pick(levels: list[Any], n: int | None) -> list[int]:
    """Indices of ``n`` levels spread over the list, first and last included (all when ``n`` is None)."""
    if n is None or n >= len(levels):
        return list(range(len(levels)))
    return sorted({round(x) for x in np.linspace(0, len(levels) - 1, n)})


def factors_of(study: dict[str, Any], body: str) -> dict[str, dict[str, Any]]:
    """The factors that apply to ``body``: the study's, restricted by each factor's ``bodies``, replaced or
    dropped (``null``) by the body's own ``factors`` entries."""
    spec = study["bodies"][body]
    out = {}
    for name, f in (study.get("factors") or {}).items():
        if f.get("bodies") and body not in f["bodies"]:
            continue
        out[name] = f
    for name, f in (spec.get("factors") or {}).items():
        if f is None:
            out.pop(name, None)
        else:
            out[name] = deep_merge(out.get(name, {}), f)
    return out


def cell_specs(study: dict[str, Any]) -> list[CellSpec]:
    """Every cell of the study, in order: per body its nominal cell, then each factor's non-nominal levels."""
    n_levels = study.get("levels")
    cells = []
    for body in study.get("run_bodies") or list(study["bodies"]):
        nominal = dict(study["bodies"][body].get("overrides") or {})
        cells.append(CellSpec(body, None, float("nan"), nominal))
        for name, f in factors_of(study, body).items():
            levels, values = f["levels"], f.get("values") or f["levels"]
            paths = f["path"] if isinstance(f["path"], list) else [f["path"]]
            for i in _pick(levels, n_levels)[1:]:
                over = dict(nominal)
                over.update({p: values[i] for p in paths})
                over.update(f.get("also") or {})
                cells.append(CellSpec(body, name, float(levels[i]), over))
    return cells


def envelope(
    levels: list[tuple[float, float, float]], nominal_sr: float, sr_fraction: float, rmse_max: float
) -> tuple[float | None, float | None]:
    """The readiness envelope of one factor.

    Args:
        levels: ``(level, SR, mean tracking RMSE [m])``, ordered from nominal (first) outwards.
        nominal_sr: the body's nominal success rate.
        sr_fraction: SR must stay >= this times ``nominal_sr``.
        rmse_max: mean tracking RMSE must stay <= this [m].

    Returns:
        ``(envelope, first_failure)``: the last level of the passing prefix (None when even the first fails) and
        the first level that fails (None when all pass).
    """
    best = None
    for level, sr, rmse in levels:
        if not (sr >= sr_fraction * nominal_sr - 1e-12 and rmse <= rmse_max):
            return best, level
        best = level
    return best, None


def _mean(rows: list[dict[str, Any]], key: str) -> float:
    vals = [r["metrics"].get(key, np.nan) for r in rows]
    return float(np.mean(vals)) if vals else float("nan")


def run(study: dict[str, Any], out: str | Path | None = None, **sweep_args: Any) -> Path:
    """Run the study (module docstring); returns the run directory. ``sweep_args`` go to ``run_sweep``."""
    from lab.sweep.execute import run_sweep
    from lab.sweep.expand import Cell

    name = study.get("name", "sim2real_readiness")
    root = Path(out or study.get("out", "runs"))
    specs = cell_specs(study)
    cells = [Cell(i, s.overrides, f"{s.body} {s.factor or 'nominal'}={s.level:g}") for i, s in enumerate(specs)]
    result = run_sweep(deep_merge(study["base"], {"name": name}), root, cells=cells, name=name, **sweep_args)
    thr = study.get("thresholds") or {}
    sr_fraction, rmse_max = float(thr.get("sr_fraction", 0.9)), float(thr.get("track_rmse", 0.1))

    stats: dict[int, dict[str, float]] = {}
    for i in range(len(specs)):
        rows = [r for r in result.rows if r["cell"] == i]
        stats[i] = {
            "episodes": float(len(rows)),
            "sr": _mean(rows, "success"),
            "spl": _mean(rows, "spl"),
            "rmse": _mean(rows, "track_rmse_pos"),
            "collided": _mean(rows, "collided"),
            "pred": _mean(rows, "pred_collision_rate"),
        }
    cells_table = Table(
        "cells",
        "Every cell",
        [
            "body",
            "factor",
            "level",
            "episodes",
            "SR",
            "SPL",
            "track RMSE [m]",
            "collision rate",
            "predicted-collision rate",
        ],
    )
    for i, s in enumerate(specs):
        st = stats[i]
        cells_table.rows.append(
            [
                s.body,
                s.factor or "nominal",
                s.level,
                int(st["episodes"]),
                st["sr"],
                st["spl"],
                st["rmse"],
                st["collided"],
                st["pred"],
            ]
        )
    env_table = Table(
        "envelope",
        "Readiness envelope",
        [
            "body",
            "factor",
            "unit",
            "envelope",
            "first failing level",
            "nominal SR",
            "SR at envelope",
            "RMSE at envelope [m]",
        ],
        note=f"envelope: the largest level (from nominal outwards) with SR >= {sr_fraction:g} x nominal SR and "
        f"track RMSE <= {rmse_max:g} m; '-' as envelope: even the first level fails",
    )
    series: dict[str, dict[str, list[tuple[float, dict[str, float]]]]] = {}
    for body in dict.fromkeys(s.body for s in specs):
        nominal_i = next(i for i, s in enumerate(specs) if s.body == body and s.factor is None)
        nom = stats[nominal_i]
        for fname, f in factors_of(study, body).items():
            pts = [(float(f["levels"][0]), nom)]
            pts += [(s.level, stats[i]) for i, s in enumerate(specs) if s.body == body and s.factor == fname]
            series.setdefault(fname, {})[body] = pts
            env, fail = envelope([(lv, st["sr"], st["rmse"]) for lv, st in pts], nom["sr"], sr_fraction, rmse_max)
            at = next((st for lv, st in pts if lv == env), None) if env is not None else None
            env_table.rows.append(
                [
                    body,
                    fname,
                    f.get("unit", ""),
                    "-" if env is None else env,
                    "-" if fail is None else fail,
                    nom["sr"],
                    at["sr"] if at else float("nan"),
                    at["rmse"] if at else float("nan"),
                ]
            )
    figures = [
        _plot_factor(result.run_dir, fname, per_body, sr_fraction, rmse_max, study)
        for fname, per_body in series.items()
    ]
    policy = study["base"].get("policy", {}).get("type", "expert")
    intro = (
        f"One-factor-at-a-time perturbations per body; policy {policy}; {len(specs)} cells, "
        f"{int(stats[0]['episodes'])} episodes each, common random numbers across cells."
    )
    write_report(result.run_dir, "Sim-to-real readiness", intro, [env_table, cells_table], figures)
    return result.run_dir


def _plot_factor(
    run_dir: Path, factor: str, per_body: dict[str, list], sr_fraction: float, rmse_max: float, study: dict
) -> str:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 3, figsize=(13, 3.6), dpi=100)
    for k, (body, pts) in enumerate(per_body.items()):
        color = f"C{k}"
        x = [p[0] for p in pts]
        axes[0].plot(x, [p[1]["sr"] for p in pts], "o-", color=color, label=body)
        axes[0].axhline(sr_fraction * pts[0][1]["sr"], color=color, ls=":", lw=1)
        axes[1].plot(x, [100 * p[1]["rmse"] for p in pts], "o-", color=color, label=body)
        axes[2].plot(x, [p[1]["pred"] for p in pts], "o-", color=color, label=body)
    axes[1].axhline(100 * rmse_max, color="k", ls="--", lw=1, label="threshold")
    unit = (study.get("factors", {}).get(factor) or {}).get("unit", "")
    for ax, ylabel in zip(axes, ["SR (dotted: threshold)", "track RMSE [cm]", "predicted-collision rate"], strict=True):
        ax.set_xlabel(f"{factor} [{unit}]" if unit else factor)
        ax.set_ylabel(ylabel)
        ax.grid(alpha=0.3)
    axes[0].set_ylim(-0.05, 1.05)
    axes[1].legend(fontsize=7)
    fig.suptitle(f"Readiness: {factor}")
    fig.tight_layout()
    fname = f"readiness_{factor}.png"
    fig.savefig(run_dir / fname)
    plt.close(fig)
    return fname
