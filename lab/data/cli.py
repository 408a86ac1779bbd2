"""``navlab collect CONFIG``: the argparse part (the work is in :mod:`lab.data.collect`)."""

from __future__ import annotations

import argparse

from lab.sweep.cli import add_override_arg


def add_parser(sub) -> None:
    """Register ``collect`` on the ``navlab`` subparsers."""
    p = sub.add_parser("collect", help="record expert demonstrations into a Parquet dataset (resumable)")
    p.add_argument("file", help="collection YAML (sources, rig randomisation, QA, noise)")
    add_override_arg(p, "workers=1")
    p.add_argument("--out", default=None, help="dataset directory (default: the file's `out`)")
    p.add_argument("--workers", type=int, default=None, help="parallel rollout processes")
    p.add_argument("--quiet", action="store_true")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Run ``navlab collect``; ConfigError propagates to the CLI's one-line handler."""
    from lab.data.collect import collect
    from lab.data.config import load_collect_config

    overrides = list(args.overrides)
    if args.out:
        overrides.append(f"out={args.out}")
    if args.workers:
        overrides.append(f"workers={args.workers}")
    cfg, base = load_collect_config(args.file, overrides)
    collect(cfg, base, quiet=args.quiet)
    return 0
