"""``navlab report`` and ``navlab export``: the command lines over a finished (or partial) run directory."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

EXIT_USAGE = 2


def add_parsers(sub: argparse._SubParsersAction) -> None:
    """Add the ``report`` and ``export`` subcommands to ``navlab``'s subparsers."""
    rep = sub.add_parser("report", help="write report.html and report.md of a run directory (sweep or single run)")
    rep.add_argument("run_dir", help="a run directory (holds results.db)")
    rep.add_argument("--out", default=None, help="output directory (default: the run directory)")
    exp = sub.add_parser("export", help="export a run's results as a flat table (one row per episode)")
    exp.add_argument("run_dir", help="a run directory (holds results.db)")
    exp.add_argument("--format", choices=["parquet", "csv"], default="parquet")
    exp.add_argument("--out", default=None, help="output file (default: RUN_DIR/results.<format>)")


def _check_run_dir(path: str) -> Path | None:
    run_dir = Path(path)
    if not (run_dir / "results.db").is_file():
        print(f"error: {run_dir}: not a run directory (no results.db)", file=sys.stderr)
        return None
    return run_dir


def run_report(args: argparse.Namespace) -> int:
    """Run ``navlab report``; returns the exit code (2: not a run directory)."""
    from lab.report.build import write_report

    run_dir = _check_run_dir(args.run_dir)
    if run_dir is None:
        return EXIT_USAGE
    html, md = write_report(run_dir, args.out)
    print(f"report: {html}\n        {md}")
    return 0


def run_export(args: argparse.Namespace) -> int:
    """Run ``navlab export``; returns the exit code (2: not a run directory)."""
    from lab.results.export import export

    run_dir = _check_run_dir(args.run_dir)
    if run_dir is None:
        return EXIT_USAGE
    path = export(run_dir, args.format, args.out)
    print(f"exported: {path}")
    return 0
