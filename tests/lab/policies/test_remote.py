"""The ``remote`` policy against a real server on loopback: same plans as in-process, recovery, failures."""

from __future__ import annotations

import asyncio
import threading
import time

import numpy as np
import pytest

from lab.config import validate
from lab.policies.base import PolicyError, PolicyUnreachableError
from lab.policies.config import RemotePolicyConfig
from lab.policies.remote import RemotePolicy
from lab.runner.episode import run_episode
from lab.serve.server import ServeError, bind
from lab.types import Family, Outcome
from tests.lab.serve.helpers import (
    INSTRUCTION,
    TOKEN,
    TOKEN_ENV,
    in_process,
    observations,
    one_torch_thread,
    rig,
    start_server,
)

pytestmark = pytest.mark.episodes  # runs whole episodes, sweeps or studies

EPISODE = {
    "name": "remote",
    "seed": 3,
    "scene": {"type": "indoor", "rooms": 2, "size": [6.0, 4.5], "furniture_per_room": 1, "seed": 11},
    "robot": {"type": "wheeled", "cameras": [{"width": 64, "height_px": 64}]},
    "task": {"type": "point_goal", "min_distance": 2.5, "max_distance": 6.0},
    "runner": {"max_time_s": 4.0},
}


@pytest.fixture(autouse=True)
def _setup(monkeypatch):
    monkeypatch.setenv(TOKEN_ENV, TOKEN)
    with one_torch_thread():
        yield


@pytest.fixture(scope="module")
def server():
    with one_torch_thread():
        srv, _ = start_server()
        yield srv
        srv.stop()


def _remote(url: str, **cfg) -> RemotePolicy:
    return RemotePolicy(RemotePolicyConfig(url=url, token_env=TOKEN_ENV, **cfg), Family.INDOOR, 0)


def _free_port() -> int:
    sock = bind("127.0.0.1", 0)
    port = sock.getsockname()[1]
    sock.close()
    return port


def test_episode_through_the_server_matches_in_process(server):
    """PNG is lossless, so the server sees the in-process policy's pixels: every plan must be identical, and so
    the whole closed loop. (JPEG's only difference is the codec: see the next test.)"""
    local = run_episode(validate({**EPISODE, "policy": {"type": "navfom", "checkpoint": None}}), 0)
    remote_cfg = {"type": "remote", "url": server.url, "token_env": TOKEN_ENV, "encoding": "png"}
    remote = run_episode(validate({**EPISODE, "policy": remote_cfg}), 0)
    assert remote.outcome == local.outcome and len(remote.plans) == len(local.plans) == 8
    for a, b in zip(local.plans, remote.plans, strict=True):
        assert np.array_equal(a, b)
    assert np.array_equal(local.arrays["executed"], remote.arrays["executed"])
    assert remote.metrics["requests"] == 8 and remote.metrics["remote_sessions_recreated"] == 0
    assert remote.metrics["policy_latency_ms_p99"] >= remote.metrics["policy_latency_ms_p50"] > 0


def test_jpeg_plans_equal_in_process_on_the_same_decoded_frames(server):
    r = rig(2)
    policy = _remote(server.url)  # jpeg, quality 90
    policy.reset(INSTRUCTION, r)
    ref, act = in_process("jpeg")
    ref.reset(INSTRUCTION, r)
    for obs in observations(r, 5):
        wp = policy.act(obs)
        assert np.array_equal(wp.points, act(obs))
        assert wp.origin == obs.pose and wp.t_obs == obs.t
    policy.close()


def test_restart_mid_episode_recreates_the_session():
    """After a restart the server has no history: the client resends the observation with reset, and the
    session goes on from there as if that frame were the episode's first."""
    srv, _ = start_server()
    port = srv.port
    r, obs = rig(1), observations(rig(1), 6)
    policy = _remote(srv.url, retries=6, backoff_s=0.05, timeout_s=5.0)
    policy.reset(INSTRUCTION, r)
    for o in obs[:3]:
        policy.act(o)
    srv.stop()
    restarted: list = []

    def restart() -> None:  # back 0.3 s later, while the client is retrying
        time.sleep(0.3)
        restarted.append(start_server(port=port)[0])

    threading.Thread(target=restart).start()
    try:
        after = [policy.act(o).points for o in obs[3:]]
        stats = policy.episode_stats()
        assert stats["remote_sessions_recreated"] == 1 and stats["remote_retries"] >= 1
        fresh, act = in_process("jpeg")  # a policy whose episode starts at the restart
        fresh.reset(INSTRUCTION, r)
        for o, got in zip(obs[3:], after, strict=True):
            assert np.array_equal(got, act(o))
    finally:
        policy.close()
        for s in restarted:
            s.stop()


def test_unreachable_server_stops_safely_and_says_why():
    url = f"http://127.0.0.1:{_free_port()}"  # nothing listens there
    cfg = {"type": "remote", "url": url, "token_env": TOKEN_ENV, "retries": 2, "backoff_s": 0.01}
    rec = run_episode(validate({**EPISODE, "policy": cfg}), 0)
    assert rec.outcome == Outcome.POLICY_UNREACHABLE
    assert "connection refused" in rec.reason and "3 attempts" in rec.reason
    ex = rec.arrays["executed"]
    assert np.abs(ex - ex[0]).max() < 1e-3  # it never moved: it held its start
    assert rec.metrics["sim_time"] == pytest.approx(0.5, abs=0.03)  # held SETTLE_S, then ended
    assert rec.metrics["requests"] == 1  # no more requests once unreachable


class _HangAfter:
    """ASGI wrapper: the server stops answering /v1/act after ``n`` requests (a hung GPU box)."""

    def __init__(self, app, n: int) -> None:
        self.app, self.n, self.seen = app, n, 0

    async def __call__(self, scope, receive, send):
        if scope["type"] == "http" and scope["path"] == "/v1/act":
            self.seen += 1
            if self.seen > self.n:
                await asyncio.sleep(2.0)
                return
        await self.app(scope, receive, send)


def test_server_hanging_mid_episode_brakes_from_the_current_state():
    srv, _ = start_server(wrap=lambda app: _HangAfter(app, 4))
    try:
        # 1 s: well under the 2 s hang, and well over an answer on two loaded cores (0.3 s once timed out the
        # fourth, answered, request while the other test worker was busy)
        cfg = {"type": "remote", "url": srv.url, "token_env": TOKEN_ENV, "timeout_s": 1.0, "retries": 1,
               "backoff_s": 0.01}  # fmt: skip
        rec = run_episode(validate({**EPISODE, "policy": cfg, "runner": {"max_time_s": 10.0}}), 0)
    finally:
        srv.stop()
    assert rec.outcome == Outcome.POLICY_UNREACHABLE and "no answer within 1 s" in rec.reason
    t, ex = rec.arrays["t"], rec.arrays["executed"]
    t_fail = rec.arrays["request_t_obs"][4]  # the fifth request never came back
    assert t_fail == pytest.approx(2.0) and np.isfinite(rec.arrays["request_arrival_t"][4])
    speed = np.linalg.norm(np.diff(ex[:, :2], axis=0), axis=1) / np.diff(t)
    yaw_rate = np.abs(np.diff(np.unwrap(ex[:, 3]))) / np.diff(t)
    k = np.searchsorted(t, t_fail) - 1
    assert speed[k] > 0.01 or yaw_rate[k] > 0.01  # moving (driving or turning) when the server went away
    assert speed[-10:].max() < 1e-3 and yaw_rate[-10:].max() < 1e-3  # and at rest at the end
    assert t[-1] < t_fail + 2.0  # braked (well under 1.5 s at 0.1 m/s), held 0.5 s, ended
    assert rec.metrics["requests"] == 5


def test_missing_token_is_a_policy_error(monkeypatch):
    monkeypatch.delenv(TOKEN_ENV)
    with pytest.raises(PolicyError, match=TOKEN_ENV):
        _remote("http://127.0.0.1:9")


def test_wrong_token_is_a_policy_error_not_unreachable(server, monkeypatch):
    monkeypatch.setenv(TOKEN_ENV, "another-token-0123456789")
    policy = _remote(server.url)
    policy.reset(INSTRUCTION, rig(1))
    with pytest.raises(PolicyError, match="401") as info:
        policy.act(observations(rig(1), 1)[0])
    assert not isinstance(info.value, PolicyUnreachableError)


def test_without_url_the_policy_serves_on_loopback():
    policy = RemotePolicy(RemotePolicyConfig(), Family.INDOOR, 0)
    try:
        assert policy.url.startswith("http://127.0.0.1:")
        policy.reset(INSTRUCTION, rig(1))
        assert policy.act(observations(rig(1), 1)[0]).points.shape == (8, 4)
    finally:
        policy.close()


class _Signal:
    """ASGI wrapper: sets ``event`` once ``n`` /v1/act answers have gone out."""

    def __init__(self, app, n: int, event: threading.Event) -> None:
        self.app, self.n, self.event, self.done = app, n, event, 0

    async def __call__(self, scope, receive, send):
        await self.app(scope, receive, send)
        if scope["type"] == "http" and scope["path"] == "/v1/act":
            self.done += 1
            if self.done == self.n:
                self.event.set()


def test_episode_survives_a_server_restart():
    restart_now = threading.Event()
    srv, _ = start_server(wrap=lambda app: _Signal(app, 3, restart_now))
    servers = [srv]

    def restart() -> None:  # stop after the third answer, back 0.2 s later on the same port
        if restart_now.wait(60):
            srv.stop()
            time.sleep(0.2)
            deadline = time.monotonic() + 20.0
            while True:  # on a loaded machine the old server can hold the port a little past stop()
                try:
                    servers.append(start_server(port=srv.port)[0])
                    return
                except ServeError:
                    if time.monotonic() > deadline:
                        raise
                    time.sleep(0.2)

    threading.Thread(target=restart, daemon=True).start()
    # 10 retries from 0.05 s, doubling: the client waits up to ~51 s in all, past any restart above
    cfg = {"type": "remote", "url": srv.url, "token_env": TOKEN_ENV, "retries": 10, "backoff_s": 0.05}
    try:
        rec = run_episode(validate({**EPISODE, "policy": cfg}), 0)
    finally:
        for s in servers:
            s.stop()
    assert rec.outcome == Outcome.TIMEOUT, rec.reason  # the episode ran to its end
    assert len(servers) == 2 and rec.metrics["remote_sessions_recreated"] == 1
    assert rec.metrics["requests"] == len(rec.plans) == 8  # every request got its plan
