"""The table a sweep prints when it ends: one row per cell, mean and 95 % CI of the headline metrics."""

from __future__ import annotations

from collections import Counter
from typing import Any

from lab.report.stats import format_interval, interval
from lab.sweep.expand import Cell

# (metric key, column title, scale): the sweep table's metrics, in this order.
HEADLINE = (
    ("success", "SR %", 100.0),
    ("spl", "SPL", 1.0),
    ("track_rmse_pos", "track RMSE cm", 100.0),
    ("collisions", "collisions", 1.0),
)


def fmt_interval(metric: str, values: list[float], scale: float) -> str:
    """``"0.812 [0.701, 0.923]"`` (mean and 95 % CI, scaled); ``"-"`` when nothing was measured."""
    digits = {"success": 0, "track_rmse_pos": 1}.get(metric, 3)
    return format_interval(interval(metric, values), scale, digits)


def sweep_table(cells: list[Cell], rows: list[dict[str, Any]], title: str):
    """A rich Table: per cell its label, episode count, headline metrics with CIs and outcome counts."""
    from rich.table import Table

    caption = "mean [95% CI]: Wilson for rates, bootstrap for bounded metrics, Student-t otherwise; none below 3"
    table = Table(title=title, title_style="bold", caption=caption)
    table.add_column("cell", justify="right")
    table.add_column("overrides")
    table.add_column("n", justify="right")
    for _, name, _ in HEADLINE:
        table.add_column(name, justify="right")
    table.add_column("outcomes")
    for c in cells:
        mine = [r for r in rows if r["cell"] == c.index]
        ran = [r["metrics"] for r in mine if r["metrics"]]
        stats = [fmt_interval(k, [m[k] for m in ran if k in m], s) for k, _, s in HEADLINE]
        outcomes = Counter(r["outcome"] for r in mine)
        table.add_row(str(c.index), c.label, str(len(mine)), *stats, ", ".join(f"{k} {v}" for k, v in outcomes.items()))
    return table
