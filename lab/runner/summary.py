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
    ("navigation_error", "NE (m)", 1.0, "{:.2f}"),
    ("ndtw", "nDTW", 1.0, "{:.3f}"),
    ("tracking_rate", "TR", 100.0, "{:.0f}%"),
    ("collisions", "collisions", 1.0, "{:.2f}"),
    ("collided", "CR", 100.0, "{:.0f}%"),
    ("pdms", "PDMS", 1.0, "{:.3f}"),  # driving (lab.metrics.driving): PDM-style score and its sub-scores
    ("nc", "NC", 1.0, "{:.3f}"),
    ("dac", "DAC", 1.0, "{:.3f}"),
    ("ttc", "TTC", 1.0, "{:.3f}"),
    ("ep", "EP", 1.0, "{:.3f}"),
    ("comfort", "C", 1.0, "{:.3f}"),
    ("ol_l2_avg", "L2 1-3 s (m)", 1.0, "{:.2f}"),
    ("ol_col_avg", "plan collisions 1-3 s", 100.0, "{:.1f}%"),
    ("track_rmse_pos", "track RMSE (cm)", 100.0, "{:.1f}"),
    ("track_max_pos", "track max (cm)", 100.0, "{:.1f}"),
    ("track_rmse_yaw", "yaw RMSE (deg)", 57.29577951308232, "{:.1f}"),
    ("timing_fallbacks", "fallbacks", 1.0, "{:.1f}"),
    ("sim_time", "episode time (s)", 1.0, "{:.1f}"),
    ("real_time_factor", "RTF", 1.0, "{:.1f}x"),
    ("render_ms_per_plan", "render (ms/plan)", 1.0, "{:.1f}"),
)


def summarize(rows: list[dict[str, Any]]) -> dict[str, Any]:
    """Means over episodes of every metric, the outcome counts, and the episode count.

    Episodes that never started (``setup_failed``) count in the outcomes but not in the metric means.
    """
    ran = [r for r in rows if r["metrics"]]
    keys = sorted({k for r in ran for k in r["metrics"]})
    values = {k: np.array([r["metrics"][k] for r in ran if k in r["metrics"]], dtype=float) for k in keys}
    return {
        "episodes": len(rows),
        "ran": len(ran),
        "means": {k: float(v.mean()) for k, v in values.items()},
        "std": {k: float(v.std()) for k, v in values.items()},
        "min": {k: float(v.min()) for k, v in values.items()},
        "max": {k: float(v.max()) for k, v in values.items()},
        "outcomes": Counter(r["outcome"] for r in rows),
    }


def summary_table(summary: dict[str, Any], title: str):
    """A rich Table, one metric a row: mean, standard deviation, min and max over the episodes."""
    from rich.table import Table

    table = Table(title=title, title_style="bold", caption=f"{summary['ran']} of {summary['episodes']} episodes ran")
    table.add_column("metric")
    for col in ("mean", "std", "min", "max"):
        table.add_column(col, justify="right")
    for key, name, scale, fmt in COLUMNS:
        if key in summary["means"]:
            stats = (summary[s][key] * scale for s in ("means", "std", "min", "max"))
            table.add_row(name, *(fmt.format(v) for v in stats))
    return table


def outcome_line(summary: dict[str, Any]) -> str:
    """``success 18, timeout 1, stuck 1``."""
    return ", ".join(f"{k} {v}" for k, v in sorted(summary["outcomes"].items(), key=lambda kv: -kv[1]))
