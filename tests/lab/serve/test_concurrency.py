"""Fifty robots at once on one server: every session gets exactly the plans its own history implies."""

from __future__ import annotations

import threading

import numpy as np
import pytest

from lab.policies.config import RemotePolicyConfig
from lab.policies.remote import RemotePolicy
from lab.types import Family
from tests.lab.serve.helpers import TOKEN, TOKEN_ENV, in_process, observations, one_torch_thread, rig, start_server

SESSIONS = 50
STEPS = 3


@pytest.fixture(scope="module")
def server():
    with one_torch_thread():
        srv, store = start_server()
        yield srv, store
        srv.stop()


def test_fifty_concurrent_sessions_do_not_mix(server, monkeypatch):
    srv, store = server
    monkeypatch.setenv(TOKEN_ENV, TOKEN)
    r = rig(1, 32)
    cfg = RemotePolicyConfig(url=srv.url, token_env=TOKEN_ENV, timeout_s=60.0, retries=0)
    streams = [observations(r, STEPS, seed=k) for k in range(SESSIONS)]  # each robot sees its own frames
    answers: list[list[np.ndarray]] = [[] for _ in range(SESSIONS)]
    errors: list[BaseException] = []
    start = threading.Barrier(SESSIONS, timeout=60)

    def robot(k: int) -> None:
        try:
            policy = RemotePolicy(cfg, Family.INDOOR, k)
            policy.reset("go to the red chair", r)
            start.wait()  # all fifty in flight together
            answers[k] = [policy.act(obs).points for obs in streams[k]]
            policy.client.close()  # keep the session: the store must hold all fifty at the end
        except BaseException as exc:  # reported below, not lost in the thread
            errors.append(exc)

    threads = [threading.Thread(target=robot, args=(k,)) for k in range(SESSIONS)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(120)
    assert not errors, errors[0]
    assert len(store) == SESSIONS
    with one_torch_thread():
        for k in (0, 17, 49):  # a sample checked against an in-process policy fed the same JPEG pixels
            policy, act = in_process("jpeg")
            policy.reset("go to the red chair", r)
            for step, obs in enumerate(streams[k]):
                assert np.array_equal(answers[k][step], act(obs)), (k, step)
    assert not np.array_equal(answers[0][-1], answers[1][-1])  # different histories, different plans
