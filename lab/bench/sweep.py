"""``navlab bench sweep``: episodes per minute of one sweep run serially, on a local process pool, and on Ray.

The same wheeled object-goal episodes (``experiments/wheeled_objectnav.yaml`` with four cameras and a 60 s cap)
run three times into fresh run directories: ``serial`` (this process), ``pool`` (2 spawned workers) and
``ray`` (a local Ray with 2 CPUs, one task per episode). Wall time is the whole ``run_sweep`` call: it
includes starting the pool's workers and Ray's workers importing the lab, but not ``ray.init`` itself (timed
apart: a cluster is started once and reused). "steady" rates count rows from the first to the last written,
leaving out the workers' start-up (importing PyBullet and the lab, about 2 s). Every episode also writes
its npz and top-down plot, as a real sweep does. Episodes are deterministic, so the three runs must give the
same metrics (checked).
"""

from __future__ import annotations

import tempfile
import time
from pathlib import Path

from lab.config import load_raw
from lab.sweep.execute import run_sweep
from lab.sweep.task import deterministic_metrics

EXPERIMENT = Path(__file__).resolve().parents[2] / "experiments" / "wheeled_objectnav.yaml"
# Four 128x128 cameras at 90 degree steps, NavFoM's multi-view setting: about 1.5 s of wall time per episode.
FOUR_CAMERAS = (
    "robot.cameras=[" + ", ".join(f"{{azimuth_deg: {a}, height: 0.6, pitch_deg: -10}}" for a in (0, 90, 180, 270)) + "]"
)


def run(episodes: int = 16, workers: int = 2, max_time_s: float = 60.0) -> list[dict]:
    """Per executor: wall time [s], episodes per minute, ratio against serial, whether metrics match serial."""
    import ray

    raw = load_raw(EXPERIMENT, [f"episodes={episodes}", f"runner.max_time_s={max_time_s}", FOUR_CAMERAS])
    out = []
    reference = None
    with tempfile.TemporaryDirectory(prefix="navlab-bench-sweep-") as tmp:
        for executor in ("serial", "pool", "ray"):
            init_s = 0.0
            if executor == "ray":
                t0 = time.perf_counter()
                ray.init(num_cpus=workers, include_dashboard=False, log_to_driver=False, logging_level="ERROR")
                init_s = time.perf_counter() - t0
            try:
                t0, unix0 = time.perf_counter(), time.time()
                res = run_sweep(raw, Path(tmp) / executor, executor=executor, workers=workers, quiet=True)
                wall = time.perf_counter() - t0
            finally:
                if executor == "ray":
                    ray.shutdown()
            done = sorted(r["finished_at"] for r in res.rows)  # [s] Unix time each row was written
            metrics = [deterministic_metrics(r["metrics"]) for r in res.rows]
            reference = metrics if reference is None else reference
            out.append(
                {
                    "executor": executor,
                    "workers": 1 if executor == "serial" else workers,
                    "episodes": len(res.rows),
                    "wall_s": wall,
                    "init_s": init_s,
                    "per_min": 60.0 * len(res.rows) / wall,
                    "first_s": done[0] - unix0,  # start-up + the first episode
                    # steady state: the rate between the first and the last row, start-up excluded
                    "steady_per_min": 60.0 * (len(done) - 1) / max(done[-1] - done[0], 1e-9),
                    "same": metrics == reference,
                    "sim_s": sum(r["metrics"].get("sim_time", 0.0) for r in res.rows),
                }
            )
    for row in out:
        row["ratio"] = row["per_min"] / out[0]["per_min"]
        row["steady_ratio"] = row["steady_per_min"] / out[0]["steady_per_min"]
    return out


def main(episodes: int = 16) -> None:
    """Print the benchmark table."""
    from rich.console import Console
    from rich.table import Table

    rows = run(episodes)
    table = Table(title=f"sweep throughput: {episodes} wheeled object-goal episodes, 4 cameras (higher is faster)")
    cols = (
        "executor",
        "workers",
        "episodes",
        "wall (s)",
        "first row (s)",
        "episodes/min",
        "vs serial",
        "steady /min",
        "steady vs serial",
        "ray.init (s)",
        "same",
    )
    for col in cols:
        table.add_column(col, justify="right")
    for r in rows:
        table.add_row(
            r["executor"],
            str(r["workers"]),
            str(r["episodes"]),
            f"{r['wall_s']:.1f}",
            f"{r['first_s']:.1f}",
            f"{r['per_min']:.1f}",
            f"{r['ratio']:.2f}x",
            f"{r['steady_per_min']:.1f}",
            f"{r['steady_ratio']:.2f}x",
            f"{r['init_s']:.1f}" if r["executor"] == "ray" else "",
            "yes" if r["same"] else "NO",
        )
    table.caption = (
        f"simulated {rows[0]['sim_s']:.0f} s per run; wall: the whole run_sweep call; steady: rows per minute from"
        " the first row to the last (worker start-up excluded); same: metrics equal to serial's (wall-clock aside)"
    )
    Console().print(table)
