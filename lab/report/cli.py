"""``navlab report`` and ``navlab export``: the command lines over a finished (or partial) run directory.

Neither prints a traceback for a bad run directory: a path that is not one exits 2 with one line; a
``results.db`` that is not a results database raises ``ResultsDatabaseError`` and a ``cells.json`` that is not
one ``ConfigError``, which ``lab.cli.main`` prints as one line (exit 1 and 2). A bad ``config.yaml`` or episode
file only costs the report a warning line (``lab.report.load``).
"""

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
    rep.set_defaults(func=run_report)
    exp.set_defaults(func=run_export)


def _check_run_dir(path: str) -> Path | None:
    """``path`` as a run directory, or None after one ``error:`` line saying why it is not one."""
    run_dir = Path(path)
    if not run_dir.exists():
        why = "no such directory"
    elif not run_dir.is_dir():
        why = "not a directory"
    elif not (run_dir / "results.db").is_file():
        why = "no results.db"
    else:
        return run_dir
    print(f"error: {run_dir}: not a run directory ({why})", file=sys.stderr)
    return None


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
