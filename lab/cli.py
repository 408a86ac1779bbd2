# PYTHON_ARGCOMPLETE_OK  (argcomplete: `navlab completion bash`)
"""``navlab``: the lab's one command line. Parses arguments, loads the config, calls the runner.

Bad input (a malformed experiment, a bad override, a missing file) exits 2 with one line on stderr.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence

from lab import recipe as recipe_cli
from lab.cli_help import (
    NavlabParser,
    add_completion_parser,
    add_examples,
    enable_completion,
    print_commands,
)
from lab.config import ConfigError, load_experiment, load_raw
from lab.config import doc as config_doc
from lab.config.loader import clip, clip_path
from lab.data import cli as collect_cli
from lab.pretrain import cli as pretrain_cli
from lab.report import cli as report_cli
from lab.results.store import ResultsDatabaseError
from lab.ros import cli as ros_cli
from lab.serve import cli as serve_cli
from lab.studies import cli as study_cli
from lab.sweep import cli as sweep_cli
from lab.training import cli as train_cli
from lab.view import cli as view_cli

EXIT_USAGE = 2
BENCHES = ("timing", "loop", "policy", "track", "template-fit", "serve", "sweep", "train", "probe", "gym", "ros")


def _parser() -> argparse.ArgumentParser:
    parser = NavlabParser(prog="navlab", description="NavFoM Lab: run navigation experiments.")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")

    def add_config_args(p: argparse.ArgumentParser) -> None:
        p.add_argument("file", help="YAML file (validate: any lab file; run: an experiment or a sweep)")
        sweep_cli.add_override_arg(p, "robot.mass=8")

    run = sub.add_parser("run", help="run an experiment (resumes a finished part)")
    add_config_args(run)
    run.add_argument("--out", default=None, help="root of run directories (default: output.dir)")
    run.add_argument("--episodes", type=int, default=None, help="shorthand for --set episodes=N")
    run.add_argument("--video", action="store_true", help="shorthand for --set output.video=true")
    run.add_argument("--quiet", action="store_true", help="no progress bar or table")
    run.set_defaults(func=_run)

    val = sub.add_parser(
        "validate", help="check a file without running it: experiment, sweep, study, collection, training, evaluation"
    )
    add_config_args(val)
    val.add_argument("--print", dest="show", action="store_true", help="print the resolved config")
    val.set_defaults(func=_validate)

    config_doc.add_parser(sub)
    serve_cli.add_parser(sub)
    study_cli.add_parser(sub)
    collect_cli.add_parser(sub)
    train_cli.add_parser(sub)
    pretrain_cli.add_parser(sub)
    recipe_cli.add_parser(sub)
    train_cli.add_eval_parser(sub)
    sweep_cli.add_parser(sub)
    report_cli.add_parsers(sub)

    bench = sub.add_parser("bench", help="speed and accuracy benchmarks")
    bench.add_argument(
        "name",
        choices=BENCHES,
    )
    bench.add_argument(
        "--n",
        type=_positive_int,
        default=None,
        help="problem count (timing: plans; loop: episodes; track: random plans; serve: requests; gym: steps)",
    )
    bench.add_argument("--data", default=None, help="dataset directory of `bench train` (default: a small one)")
    bench.add_argument(
        "--corpus", default=None, help="`bench probe`: pretraining corpus (default: runs/pretrain/lab-towers/corpus)"
    )
    bench.add_argument("--towers", default=None, help="`bench probe`: tower directory (default: the shipped ones)")
    bench.add_argument("--out", default=None, help="`bench probe`: write probe.json and probe.md here")
    bench.add_argument(
        "--grid",
        type=_positive_int,
        default=None,
        help="`bench probe`: pool the tower features to GRID x GRID (default: NavFoM's coarse 2 x 2)",
    )
    bench.add_argument(
        "--robot", choices=["uav", "wheeled", "quadruped", "car"], default="uav", help="body of `bench track`"
    )
    bench.add_argument(
        "--against", choices=["rotorpy"], default=None, help="`bench track --robot uav`: beside a peer simulator"
    )
    bench.set_defaults(func=_bench_command)
    view_cli.add_parser(sub)
    ros_cli.add_parser(sub)
    add_completion_parser(sub)
    add_examples(sub)
    return parser


def _positive_int(text: str) -> int:
    """argparse type: a whole number >= 1 (argparse turns the ValueError into its one usage line)."""
    value = int(text)
    if value < 1:
        raise ValueError(text)
    return value


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``navlab`` console script; returns the exit code."""
    parser = _parser()
    enable_completion(parser)
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:  # argparse already printed its one-line usage error
        return int(exc.code or 0)
    if args.command is None:
        return print_commands(parser)
    try:
        return int(args.func(args))
    except ConfigError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return EXIT_USAGE
    except ResultsDatabaseError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 1
    except OSError as exc:  # e.g. an output directory that cannot be written, a path too long for the system
        print(f"error: {clip_path(str(exc.filename or ''))}: {clip(str(exc.strerror or exc))}", file=sys.stderr)
        return EXIT_USAGE if args.command == "validate" else 1  # validate writes nothing: a bad path is bad input
    except KeyboardInterrupt:
        print("interrupted: finished episodes are saved; run the same command again to resume", file=sys.stderr)
        return 130
    return 0


def _validate(args: argparse.Namespace) -> int:
    """``navlab validate``: any lab file (experiment, sweep, study, collection, training, evaluation)."""
    from lab.config.files import validate_file

    print(validate_file(args.file, args.overrides, args.show))
    return 0


def _run(args: argparse.Namespace) -> int:
    """``navlab run``: an experiment, or a sweep file as a sweep (local process pool)."""
    overrides = list(args.overrides)
    if args.episodes is not None:
        overrides.append(f"episodes={args.episodes}")
    if args.video:
        overrides.append("output.video=true")
    raw = load_raw(args.file, overrides)
    if "sweep" in raw:
        return sweep_cli.run_raw(raw, args.out, quiet=args.quiet)
    cfg = load_experiment(args.file, overrides)
    from lab.runner.experiment import run_experiment

    result = run_experiment(cfg, args.out, quiet=args.quiet)
    print(f"results: {result.run_dir}")
    return 0


def _bench_command(args: argparse.Namespace) -> int:
    """``navlab bench NAME``."""
    if args.name == "probe":
        from lab.bench import probe as bench_probe

        kwargs = {"corpus": args.corpus} if args.corpus else {}
        bench_probe.main(towers=args.towers, out=args.out, grid=args.grid, **kwargs)
        return 0
    if args.name == "ros":
        from lab.bench import ros as bench_ros

        bench_ros.main(**({"steps": args.n} if args.n else {}))
        return 0
    if args.name == "gym":
        from lab.bench import gym as bench_gym

        bench_gym.main(**({"steps": args.n} if args.n else {}))
        return 0
    if args.name == "train":
        from lab.bench import train as bench_train

        bench_train.main(args.data, **({"steps": args.n} if args.n else {}))
        return 0
    if args.against is not None:
        if args.name != "track" or args.robot != "uav":
            raise ConfigError("--against rotorpy compares the UAV: navlab bench track --robot uav --against rotorpy")
        from lab.bench import track_rotorpy

        track_rotorpy.main()
        return 0
    return _bench(args.name, args.n, args.robot)


def _bench(name: str, n: int | None, robot: str = "uav") -> int:
    if name == "track" and robot == "quadruped":
        from lab.bench import track_quadruped

        track_quadruped.main(**({"n": n} if n is not None else {}))
    elif name == "track" and robot == "car":
        from lab.bench import track_car

        track_car.print_table(track_car.run(**({"n_random": n} if n is not None else {})))
    elif name == "track":
        from lab.bench import track

        track.main(robot, **({"n": n} if n is not None else {}))
    elif name == "template-fit":
        from lab.bench import template_fit

        template_fit.main()
    elif name == "timing":
        from lab.bench import timing

        timing.main(**({"n": n} if n else {}))
    elif name == "policy":
        from lab.bench import policy

        policy.main()
    elif name == "sweep":
        from lab.bench import sweep

        sweep.main(**({"episodes": n} if n else {}))
    elif name == "serve":
        from lab.bench import serve

        serve.main(**({"n": n} if n else {}))
    else:
        from lab.bench import loop

        loop.main(**({"episodes": n} if n else {}))
    return 0


if __name__ == "__main__":
    sys.exit(main())
