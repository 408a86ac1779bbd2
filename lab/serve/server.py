"""Running the policy server: ``navlab serve`` (uvicorn, blocking) and :class:`LoopbackServer` (a thread).

The listening socket is bound before the model loads, so a port in use fails at once with one line instead of
after the model's load time.
"""

from __future__ import annotations

import errno
import ipaddress
import logging
import socket
import threading
import time
from pathlib import Path
from typing import Any

from lab.navfom.policy_config import NavFoMPolicyConfig
from lab.serve.app import ServerLimits, create_app
from lab.serve.sessions import SessionStore

log = logging.getLogger("lab.serve")


class ServeError(RuntimeError):
    """The server cannot start (bad checkpoint, port in use); the message is one line."""


def load_model(cfg: NavFoMPolicyConfig) -> tuple[Any, dict[str, Any]]:
    """The model ``cfg`` names (checkpoint, else preset and init seed), in eval mode, and a description of it."""
    import torch

    from lab.navfom.model import NavFoM

    if cfg.threads:
        torch.set_num_threads(cfg.threads)
    if cfg.checkpoint is not None:
        from lab.navfom.shipped import resolve_checkpoint

        path = resolve_checkpoint(cfg.checkpoint)  # "navfom-tiny": the shipped checkpoint
        if not (Path(path) / "navfom_config.json").is_file():
            raise ServeError(f"--checkpoint {cfg.checkpoint}: no NavFoM checkpoint (navfom_config.json) there")
        try:
            model = NavFoM.from_pretrained(path)
        except (OSError, ValueError) as exc:
            raise ServeError(f"cannot load NavFoM checkpoint {cfg.checkpoint}: {str(exc).splitlines()[0]}") from None
        info: dict[str, Any] = {"source": "checkpoint", "checkpoint": str(Path(path).resolve())}
    else:
        model = NavFoM.from_preset(cfg.preset, seed=cfg.init_seed)
        info = {"source": "preset", "preset": cfg.preset, "init_seed": cfg.init_seed}
    return model.eval(), info


def build_app(
    cfg: NavFoMPolicyConfig, token: str, limits: ServerLimits | None = None, model: Any = None
) -> tuple[Any, SessionStore]:
    """The ASGI app and its session store; ``model`` reuses an already loaded model (tests, benchmarks)."""
    limits = limits or ServerLimits()
    if model is None:
        model, info = load_model(cfg)
    else:
        info = {"source": "in-process", "preset": cfg.preset, "init_seed": cfg.init_seed}
    store = SessionStore(model, cfg, limits.max_sessions, limits.session_ttl_s)
    return create_app(store, token, limits, info), store


def bind(host: str, port: int) -> socket.socket:
    """A listening TCP socket on ``host:port`` (port 0: a free one).

    Raises:
        ServeError: the address is in use, not local, or not allowed.
    """
    family = socket.AF_INET6 if ":" in host else socket.AF_INET
    # proto IPPROTO_TCP, not 0: asyncio sets TCP_NODELAY only on sockets that say they are TCP, and without it
    # every response waits ~40 ms for the client's delayed ACK (headers and body are written separately).
    sock = socket.socket(family, socket.SOCK_STREAM, socket.IPPROTO_TCP)
    # SO_REUSEADDR: a restarted server may bind while connections of the old one sit in TIME_WAIT.
    sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
    try:
        sock.bind((host, port))
        sock.listen(128)
    except OSError as exc:
        sock.close()
        reason = "address already in use" if exc.errno == errno.EADDRINUSE else (exc.strerror or str(exc))
        raise ServeError(f"cannot listen on {host}:{port}: {reason}") from None
    sock.setblocking(False)
    return sock


def _uvicorn_server(app: Any, log_level: str, access_log: bool) -> Any:
    import uvicorn

    config = uvicorn.Config(
        app,
        log_level=log_level,
        access_log=access_log,
        lifespan="off",
        timeout_graceful_shutdown=2,
        timeout_keep_alive=30,  # [s] robots send every 0.5 s or so; keep their connection open between sends
    )
    return uvicorn.Server(config)


class LoopbackServer:
    """A policy server in a daemon thread of this process, on ``host`` (default loopback).

    For tests, benchmarks and ``remote`` policies without a ``url``. ``port=0`` picks a free port; a given port
    lets a test restart a server where the old one listened.
    """

    def __init__(self, app: Any, host: str = "127.0.0.1", port: int = 0, log_level: str = "warning") -> None:
        self.app, self.host, self.log_level = app, host, log_level
        self._sock = bind(host, port)
        self.port = self._sock.getsockname()[1]
        self._server: Any = None
        self._thread: threading.Thread | None = None

    @property
    def url(self) -> str:
        return f"http://{self.host}:{self.port}"

    def start(self, timeout: float = 10.0) -> LoopbackServer:
        """Serve in the background; returns once requests are accepted."""
        self._server = _uvicorn_server(self.app, self.log_level, access_log=False)
        self._thread = threading.Thread(
            target=self._server.run, kwargs={"sockets": [self._sock]}, name=f"navlab-serve-{self.port}", daemon=True
        )
        self._thread.start()
        deadline = time.monotonic() + timeout
        while not self._server.started:
            if not self._thread.is_alive() or time.monotonic() > deadline:
                raise ServeError(f"server on {self.url} did not start")
            time.sleep(0.01)
        return self

    def stop(self, timeout: float = 5.0) -> None:
        """Stop accepting, finish what is in flight (up to uvicorn's graceful timeout), close the socket."""
        if self._server is not None:
            self._server.should_exit = True
        if self._thread is not None:
            self._thread.join(timeout)
        self._sock.close()

    def __enter__(self) -> LoopbackServer:
        return self.start()

    def __exit__(self, *exc: object) -> None:
        self.stop()


def is_loopback(host: str) -> bool:
    """True for ``localhost`` and loopback addresses (where the token cannot be sniffed off a network)."""
    if host == "localhost":
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        return False


def serve(
    cfg: NavFoMPolicyConfig,
    token: str,
    host: str,
    port: int,
    limits: ServerLimits,
    log_level: str = "info",
    access_log: bool = False,
) -> None:
    """Run the server in the foreground until interrupted (``navlab serve``).

    Raises:
        ServeError: the port cannot be bound or the model cannot be loaded.
    """
    sock = bind(host, port)  # before the model: a port in use fails fast
    try:
        if not is_loopback(host):
            log.warning(
                "serving on %s over plain HTTP: put a TLS-terminating proxy in front on untrusted networks", host
            )
        app, _ = build_app(cfg, token, limits)
        server = _uvicorn_server(app, log_level, access_log)
        print(f"navlab serve: NavFoM on http://{host}:{sock.getsockname()[1]} (Ctrl-C stops)", flush=True)
        server.run(sockets=[sock])
    finally:
        sock.close()
