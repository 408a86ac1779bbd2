"""``navlab bench loop``: real-time factor of the quickstart episode with 1 and with 4 cameras.

Both variants run the same seeded episodes in one process, side by side, so their ratio is meaningful on a
shared machine. Real-time factor = simulated seconds / wall seconds of the whole closed loop (rendering,
policy, toppra, control, physics).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from lab.config import load_experiment
from lab.runner.episode import run_episode

QUICKSTART = Path(__file__).resolve().parents[2] / "experiments" / "quickstart.yaml"
RIGS = {
    "1 camera 128x128": ["robot.cameras=[{azimuth_deg: 0, height: 0.6, pitch_deg: -10}]"],
    "4 cameras 128x128": [
        "robot.cameras=[{azimuth_deg: 0, height: 0.6, pitch_deg: -10}, {azimuth_deg: 90, height: 0.6, pitch_deg: -10},"
        " {azimuth_deg: 180, height: 0.6, pitch_deg: -10}, {azimuth_deg: 270, height: 0.6, pitch_deg: -10}]"
    ],
}


def run(episodes: int = 3, experiment: Path = QUICKSTART) -> list[dict]:
    """Per rig: median real-time factor, wall and simulated time, render and toppra cost, over episodes."""
    rows = []
    for name, overrides in RIGS.items():
        cfg = load_experiment(experiment, overrides)
        recs = [run_episode(cfg, i) for i in range(episodes)]
        recs = [r for r in recs if r.metrics]
        m = {k: np.array([r.metrics[k] for r in recs]) for k in recs[0].metrics}
        rows.append(
            {
                "rig": name,
                "episodes": len(recs),
                "rtf_median": float(np.median(m["real_time_factor"])),
                "sim_s": float(m["sim_time"].sum()),
                "wall_s": float(m["wall_time"].sum()),
                "render_ms": float(np.median(m["render_ms_per_plan"])),
                "plan_ms": float(np.median(m["plan_ms_median"])),
                "success": float(m["success"].mean()),
            }
        )
    return rows


def main(episodes: int = 3) -> None:
    """Print the benchmark table."""
    from rich.console import Console
    from rich.table import Table

    rows = run(episodes)
    table = Table(title=f"closed-loop speed, quickstart episodes 0-{episodes - 1} (higher RTF is faster)")
    for col in ("rig", "episodes", "RTF (median)", "sim (s)", "wall (s)", "render (ms/plan)", "toppra (ms/plan)", "SR"):
        table.add_column(col, justify="right")
    for r in rows:
        table.add_row(
            r["rig"],
            str(r["episodes"]),
            f"{r['rtf_median']:.1f}x",
            f"{r['sim_s']:.1f}",
            f"{r['wall_s']:.1f}",
            f"{r['render_ms']:.1f}",
            f"{r['plan_ms']:.2f}",
            f"{100 * r['success']:.0f}%",
        )
    if len(rows) == 2:
        table.caption = f"4-camera / 1-camera RTF ratio: {rows[1]['rtf_median'] / rows[0]['rtf_median']:.2f}"
    Console().print(table)
