"""Aggregating episode rows into the summary table printed at the end of a run."""

from __future__ import annotations

from collections import Counter
from typing import Any

import numpy as np

# (metric key, column title, scale, format): what the summary shows, in this order.
COLUMNS = (
    ("success", "SR", 100.0, "{:.0f}%"),
    ("oracle_success", "OS", 100.0, "{:.0f}%"),
    ("spl", "SPL", 1.0, "{:.3f}"),
    ("navigation_error", "NE [m]", 1.0, "{:.2f}"),
    ("ndtw", "nDTW", 1.0, "{:.3f}"),
    ("collisions", "collisions", 1.0, "{:.2f}"),
    ("track_rmse_pos", "track RMSE [cm]", 100.0, "{:.1f}"),
    ("track_max_pos", "track max [cm]", 100.0, "{:.1f}"),
    ("track_rmse_yaw", "yaw RMSE [deg]", 57.29577951308232, "{:.1f}"),
    ("timing_fallbacks", "fallbacks", 1.0, "{:.1f}"),
    ("sim_time", "time [s]", 1.0, "{:.1f}"),
    ("real_time_factor", "RTF", 1.0, "{:.1f}x"),
)


def summarize(rows: list[dict[str, Any]]) -> dict[str, Any]:
    """Means over episodes of every metric, the outcome counts, and the episode count.

    Episodes that never started (``setup_failed``) count in the outcomes but not in the metric means.
    """
    ran = [r for r in rows if r["metrics"]]
    keys = sorted({k for r in ran for k in r["metrics"]})
    means = {k: float(np.mean([r["metrics"][k] for r in ran if k in r["metrics"]])) for k in keys}
    return {"episodes": len(rows), "ran": len(ran), "means": means, "outcomes": Counter(r["outcome"] for r in rows)}


def summary_table(summary: dict[str, Any], title: str):
    """A rich Table of the summary (one row: means over episodes)."""
    from rich.table import Table

    table = Table(title=title, title_style="bold")
    table.add_column("episodes", justify="right")
    for _, name, _, _ in COLUMNS:
        table.add_column(name, justify="right")
    means = summary["means"]
    cells = [f"{summary['ran']}/{summary['episodes']}"]
    for key, _, scale, fmt in COLUMNS:
        cells.append(fmt.format(means[key] * scale) if key in means else "-")
    table.add_row(*cells)
    return table


def outcome_line(summary: dict[str, Any]) -> str:
    """``success 18, timeout 1, stuck 1``."""
    return ", ".join(f"{k} {v}" for k, v in sorted(summary["outcomes"].items(), key=lambda kv: -kv[1]))
