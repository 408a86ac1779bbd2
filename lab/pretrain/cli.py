"""``navlab pretrain CONFIG``: the argparse part (the stages are :mod:`lab.pretrain.train`)."""

from __future__ import annotations

import argparse
import sys

from lab.sweep.cli import add_override_arg

EXIT_USAGE = 2
STAGE_CHOICES = ("corpus", "siglip", "dinov2", "all")


def add_parser(sub: argparse._SubParsersAction) -> None:
    """Register ``pretrain`` on the ``navlab`` subparsers."""
    p = sub.add_parser(
        "pretrain",
        help="render the lab corpus and pretrain the DINOv2 / SigLIP vision towers (resumes every stage)",
    )
    _args(p)
    p.set_defaults(func=run)


def _args(p: argparse.ArgumentParser) -> None:
    p.add_argument("file", help="pretraining YAML (e.g. experiments/pretrain/lab_towers.yaml)")
    add_override_arg(p, "dinov2.steps=100")
    p.add_argument(
        "--stage",
        choices=STAGE_CHOICES,
        default="all",
        help="run one stage (corpus, siglip, dinov2) or all of them in order (default)",
    )
    p.add_argument("--quiet", action="store_true", help="no progress bars or messages")


def run(args: argparse.Namespace) -> int:
    """Run ``navlab pretrain``: 0 on success, 2 (with one ``error:`` line on stderr) on a bad config or corpus."""
    from lab.config import ConfigError

    try:
        from lab.pretrain.config import load_pretrain_config
        from lab.pretrain.train import pretrain

        cfg = load_pretrain_config(args.file, args.overrides)
        pretrain(cfg, quiet=args.quiet, stage=args.stage)
    except ConfigError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return EXIT_USAGE
    return 0


def main(argv: list[str] | None = None) -> int:
    """Entry point of ``python -m lab.pretrain.cli``."""
    p = argparse.ArgumentParser(prog="lab.pretrain.cli")
    _args(p)
    return run(p.parse_args(argv))


if __name__ == "__main__":
    sys.exit(main())
