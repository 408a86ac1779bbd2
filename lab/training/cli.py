"""``navlab train CONFIG``: the argparse part (the loop is :mod:`lab.training.loop`).

Data-parallel: ``torchrun --nproc_per_node 2 -m lab.training.cli CONFIG`` (or ``navlab train --nproc 2``,
which launches exactly that), gloo on CPU, nccl on GPU.
"""

from __future__ import annotations

import argparse
import subprocess
import sys

from lab.sweep.cli import add_executor_args, add_override_arg


def add_parser(sub) -> None:
    """Register ``train`` on the ``navlab`` subparsers."""
    p = sub.add_parser("train", help="train NavFoM on collected data (resumes from the latest checkpoint)")
    _args(p)
    p.add_argument("--nproc", type=int, default=1, help="data-parallel processes (launched with torchrun)")
    p.set_defaults(func=run)


def _args(p: argparse.ArgumentParser) -> None:
    p.add_argument("file", help="training YAML")
    add_override_arg(p, "steps=100")
    p.add_argument("--quiet", action="store_true")


def run(args: argparse.Namespace) -> int:
    """Train in this process, or relaunch under torchrun when ``--nproc > 1``."""
    from lab.training.config import load_train_config

    cfg = load_train_config(args.file, args.overrides)  # validate before launching anything
    if getattr(args, "nproc", 1) > 1:
        cmd = [sys.executable, "-m", "torch.distributed.run", "--standalone", f"--nproc_per_node={args.nproc}"]
        cmd += ["-m", "lab.training.cli", args.file]
        for o in args.overrides:
            cmd += ["--set", o]
        if args.quiet:
            cmd.append("--quiet")
        return subprocess.call(cmd)
    from lab.training.loop import train

    train(cfg, quiet=args.quiet)
    return 0


def main(argv: list[str] | None = None) -> int:
    """Entry point of ``python -m lab.training.cli`` (what torchrun runs in each process)."""
    from lab.config import ConfigError

    p = argparse.ArgumentParser(prog="lab.training.cli")
    _args(p)
    args = p.parse_args(argv)
    try:
        return run(args)
    except ConfigError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())


def add_eval_parser(sub) -> None:
    """Register ``evaluate`` (closed-loop SR / SPL on held-out scenes) on the ``navlab`` subparsers."""
    p = sub.add_parser("evaluate", help="closed-loop SR / SPL of policies x rigs on held-out scenes")
    p.add_argument("file", help="evaluation YAML (tasks, policies, rigs, seed)")
    add_override_arg(p, "seed=11")
    p.add_argument("--quick", action="store_true", help="quick_episodes per cell instead of episodes")
    add_executor_args(p)
    p.add_argument("--quiet", action="store_true")
    p.set_defaults(func=run_eval)


def run_eval(args: argparse.Namespace) -> int:
    """Run ``navlab evaluate``."""
    from lab.sweep.cli import executor_of
    from lab.training.evaluate import evaluate, load_eval_config

    cfg, base = load_eval_config(args.file, args.overrides)
    evaluate(cfg, base, args.quick, executor_of(args), args.workers, args.address, args.quiet)
    return 0
