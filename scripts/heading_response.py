"""Print how each cell's driving plans answer the car's heading (lab.report.heading_response):

.venv/bin/python scripts/heading_response.py runs/val/navfom_multi_val_driving/runs/highway-*
"""

from __future__ import annotations

import sys
from pathlib import Path

from lab.config import ConfigError
from lab.report.heading_response import run_table
from lab.results.store import ResultsDatabaseError


def main(run_dirs: list[str]) -> int:
    if not run_dirs:
        print("usage: heading_response.py RUN_DIR [RUN_DIR ...]", file=sys.stderr)
        return 2
    tables = []
    for run_dir in run_dirs:
        if not (Path(run_dir) / "results.db").is_file():
            print(f"error: {run_dir}: no results.db (not a run directory)", file=sys.stderr)
            return 2
        try:
            tables.append(run_table(run_dir))
        except (ConfigError, ResultsDatabaseError) as exc:
            print(f"error: {run_dir}: {exc}", file=sys.stderr)
            return 2
    print(f"{'slope [m/rad]':>14} {'corr':>6} {'plans':>6}  cell")
    for table in tables:
        for label, r in table:
            print(f"{r.slope:14.1f} {r.correlation:6.2f} {r.plans:6d}  {label}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
