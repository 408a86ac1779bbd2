"""``navlab sweep``: the command line of sweeps (and the branch ``navlab run`` takes on a sweep file).

Kept apart from :mod:`lab.cli` so that module stays a thin dispatcher; importing this is light.
"""

from __future__ import annotations

import argparse
import re
import sys
from typing import Any

EXIT_FAILED = 1
_ADDRESS = re.compile(r"^(ray://)?[A-Za-z0-9_.\-]+:\d{1,5}$|^auto$")


def _address(text: str) -> str:
    if not _ADDRESS.match(text):
        raise argparse.ArgumentTypeError(f"expected host:port, ray://host:port or auto, got {text!r}")
    return text


def _workers(text: str) -> int:
    try:
        n = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not an integer: {text!r}") from None
    if n < 1:
        raise argparse.ArgumentTypeError(f"must be >= 1, got {n}")
    return n


def add_override_arg(p: argparse.ArgumentParser, example: str = "episodes=10") -> None:
    """``--set PATH=VALUE`` (repeatable) into ``args.overrides``, shared by every command that reads a YAML."""
    p.add_argument(
        "--set",
        dest="overrides",
        action="append",
        default=[],
        metavar="PATH=VALUE",
        help=f"override a field of the file, e.g. --set {example} (repeatable)",
    )


def add_executor_args(p: argparse.ArgumentParser) -> None:
    """Where episodes run, as :func:`executor_of` reads it: ``--serial``, ``--ray`` or ``--address`` (one of
    them), and ``--workers``."""
    where = p.add_mutually_exclusive_group()
    where.add_argument("--serial", action="store_true", help="run episodes one by one in this process")
    where.add_argument("--ray", action="store_true", help="one Ray task per episode on a local Ray")
    where.add_argument(
        "--address",
        type=_address,
        default=None,
        help="Ray cluster: host:port (this machine is a node) or ray://host:port",
    )
    p.add_argument("--workers", type=_workers, default=None, help="pool processes / local Ray CPUs (default: cores)")


def add_parser(sub: argparse._SubParsersAction) -> None:
    """Add the ``sweep`` subcommand to ``navlab``'s subparsers."""
    p = sub.add_parser(
        "sweep",
        help="run every cell of an experiment's sweep: block (local process pool by default, or Ray); resumable",
    )
    p.add_argument("file", help="experiment YAML with a sweep: block (without one: a single cell)")
    add_override_arg(p, "episodes=10 (swept paths win)")
    p.add_argument("--out", default=None, help="root of run directories (default: output.dir)")
    add_executor_args(p)
    p.add_argument("--quiet", action="store_true", help="no progress bar or table")
    p.set_defaults(func=run)


def executor_of(args: argparse.Namespace) -> str:
    """``serial``, ``ray`` or ``pool`` from the parsed flags."""
    if getattr(args, "serial", False):
        return "serial"
    if getattr(args, "ray", False) or getattr(args, "address", None):
        return "ray"
    return "pool"


def run_raw(
    raw: dict[str, Any],
    out: str | None = None,
    executor: str = "pool",
    workers: int | None = None,
    address: str | None = None,
    quiet: bool = False,
) -> int:
    """Run a sweep tree and print where its results are; returns the exit code (1 when a task failed).

    Raises:
        ConfigError: a bad sweep block or cell (``navlab`` turns it into exit code 2).
    """
    from lab.sweep.execute import run_sweep
    from lab.sweep.executors import SweepTaskError

    try:
        result = run_sweep(raw, out, executor=executor, workers=workers, address=address, quiet=quiet)
    except SweepTaskError as exc:
        print(f"error: {exc} (finished episodes are saved; rerun to resume)", file=sys.stderr)
        return EXIT_FAILED
    except ConnectionError as exc:  # Ray: no cluster at --address
        print(f"error: ray: {str(exc).splitlines()[0] if str(exc) else type(exc).__name__}", file=sys.stderr)
        return EXIT_FAILED
    n = len(result.cells)
    print(f"results: {result.run_dir} ({n} cell{'s' * (n != 1)}, {len(result.rows)} episodes)")
    return 0


def validate_raw(raw: dict[str, Any], file: str, show: bool = False) -> str:
    """Validate every cell of a sweep tree; the ``navlab validate`` line (or, with ``show``, every resolved cell).

    Raises:
        ConfigError: the first bad cell, named (``sweep cell 3 (robot.mass=-1): robot.mass: ...``).
    """
    from lab.config import dump_resolved
    from lab.sweep.expand import cell_configs, expand

    cells = expand(raw.get("sweep"))
    configs = cell_configs(raw, cells)
    if show:
        return "\n".join(
            f"--- # cell {c.index}: {c.label}\n{dump_resolved(cfg)}" for c, cfg in zip(cells, configs, strict=True)
        )
    total = sum(cfg.episodes for cfg in configs)
    return f"{file}: ok ({len(cells)} cells, {total} episodes)"


def run(args: argparse.Namespace) -> int:
    """Run ``navlab sweep``; returns the exit code."""
    from lab.config import load_raw

    raw = load_raw(args.file, args.overrides)
    return run_raw(raw, args.out, executor_of(args), args.workers, args.address, args.quiet)
