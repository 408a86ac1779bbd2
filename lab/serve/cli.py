"""``navlab serve``: the command line of the policy server (arguments and one-line errors).

Kept apart from :mod:`lab.cli` so that module stays a thin dispatcher; importing this is light.
"""

from __future__ import annotations

import argparse
import sys

from lab.serve import TOKEN_ENV

EXIT_USAGE = 2


def _port(text: str) -> int:
    try:
        port = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a port number: {text!r}") from None
    if not 0 <= port <= 65535:
        raise argparse.ArgumentTypeError(f"port must be in 0..65535, got {port}")
    return port


def _positive(kind: type):
    def parse(text: str):
        try:
            value = kind(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"not a {kind.__name__}: {text!r}") from None
        if not value > 0:
            raise argparse.ArgumentTypeError(f"must be > 0, got {text}")
        return value

    return parse


def add_parser(sub: argparse._SubParsersAction) -> None:
    """Add the ``serve`` subcommand to ``navlab``'s subparsers."""
    p = sub.add_parser(
        "serve",
        help="serve NavFoM over HTTP for remote policies (bearer token from $NAVLAB_TOKEN or --token-file)",
    )
    model = p.add_mutually_exclusive_group()
    model.add_argument(
        "--checkpoint",
        default=None,
        metavar="DIR",
        help="directory made by NavFoM.save_pretrained, or navfom-tiny (the shipped checkpoint, the default)",
    )
    model.add_argument("--preset", choices=["tiny", "paper"], default=None, help="random-init preset instead")
    p.add_argument("--init-seed", type=int, default=0, help="weight seed of a preset model")
    p.add_argument("--host", default="127.0.0.1", help="address to listen on (default loopback only)")
    p.add_argument("--port", type=_port, default=8000)
    p.add_argument("--token-file", default=None, metavar="FILE", help=f"file holding the token (else ${TOKEN_ENV})")
    p.add_argument("--token-env", default=TOKEN_ENV, metavar="VAR", help="environment variable holding the token")
    p.add_argument(
        "--budget",
        type=int,
        default=None,
        help="BATS token budget B (default: the model's; paper: 2048 sim, 1600 real)",
    )
    p.add_argument("--bats-mode", choices=["deterministic", "bernoulli"], default="deterministic")
    p.add_argument("--threads", type=_positive(int), default=None, help="torch CPU threads (default torch's)")
    p.add_argument("--max-sessions", type=_positive(int), default=256)
    p.add_argument("--session-ttl", type=_positive(float), default=300.0, metavar="S", help="idle TTL [s]")
    p.add_argument("--max-body-mb", type=_positive(float), default=8.0, help="request body limit [MiB]")
    p.add_argument("--max-pixels", type=_positive(int), default=2048 * 2048, help="pixels per image")
    p.add_argument("--max-cameras", type=_positive(int), default=9)
    p.add_argument("--log-level", choices=["critical", "error", "warning", "info", "debug"], default="info")
    p.add_argument("--access-log", action="store_true", help="log every request")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Run ``navlab serve``; returns the exit code (2 bad input, 1 cannot listen)."""
    from pydantic import ValidationError

    from lab.navfom.policy_config import NavFoMPolicyConfig
    from lab.serve.app import ServerLimits
    from lab.serve.auth import TokenError, read_token
    from lab.serve.server import ServeError, serve

    try:
        token = read_token(args.token_file, args.token_env)
        cfg = NavFoMPolicyConfig(
            checkpoint=args.checkpoint or (None if args.preset else "navfom-tiny"),
            preset=args.preset or "tiny",
            init_seed=args.init_seed,
            budget=args.budget,
            bats_mode=args.bats_mode,
            threads=args.threads,
        )
    except TokenError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return EXIT_USAGE
    except ValidationError as exc:
        err = exc.errors()[0]
        field = "--" + str(err["loc"][0]).replace("_", "-") if err["loc"] else "arguments"
        print(f"error: {field}: {err['msg'].removeprefix('Value error, ')}", file=sys.stderr)
        return EXIT_USAGE
    limits = ServerLimits(
        max_body_bytes=int(args.max_body_mb * 2**20),
        max_pixels=args.max_pixels,
        max_cameras=args.max_cameras,
        max_sessions=args.max_sessions,
        session_ttl_s=args.session_ttl,
    )
    try:
        serve(cfg, token, args.host, args.port, limits, args.log_level, args.access_log)
    except ServeError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        pass
    return 0
