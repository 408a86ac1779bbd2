"""A real local Ray cluster (``ray start --head``, 2 CPUs, loopback) runs a sweep with the pool's results."""

from __future__ import annotations

import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import pytest

from lab.sweep.execute import run_sweep
from tests.lab.sweep.conftest import fast_raw
from tests.lab.sweep.test_execute import assert_same_metrics

pytestmark = pytest.mark.episodes  # runs whole episodes, sweeps or studies

RAY = Path(sys.executable).with_name("ray")


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture
def ray_cluster():
    """``ray start --head --block`` in its own session; yields the address; kills that session's processes.

    Stopping by process group, not ``ray stop --force``: the latter kills every Ray process of the user on
    the machine, other people's clusters included. RAY_AUTH_MODE=disabled keeps a token file left in ~/.ray by
    an earlier local ``ray.init`` from switching this loopback-only cluster to token auth.
    """
    port = _free_port()
    temp = tempfile.mkdtemp(prefix="ray", dir="/tmp")  # short: Ray's socket paths must fit in 107 bytes
    log = Path(temp) / "start.log"
    cmd = [
        str(RAY),
        "start",
        "--head",
        "--block",
        "--num-cpus",
        "2",
        "--port",
        str(port),
        "--node-ip-address",
        "127.0.0.1",
        "--disable-usage-stats",
        "--include-dashboard=false",
        "--temp-dir",
        temp,
    ]
    env = dict(os.environ, RAY_AUTH_MODE="disabled")
    with log.open("w") as out:
        proc = subprocess.Popen(cmd, stdout=out, stderr=subprocess.STDOUT, env=env, start_new_session=True)
    try:
        deadline = time.monotonic() + 90
        while "Ray runtime started" not in log.read_text():
            assert proc.poll() is None and time.monotonic() < deadline, log.read_text()[-2000:]
            time.sleep(0.2)
        yield f"127.0.0.1:{port}"
    finally:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait(10)
        shutil.rmtree(temp, ignore_errors=True)


def test_ray_cluster_gives_the_pools_results(ray_cluster, tmp_path, monkeypatch):
    monkeypatch.setenv("RAY_AUTH_MODE", "disabled")
    raw = fast_raw()
    on_ray = run_sweep(raw, tmp_path / "ray", executor="ray", address=ray_cluster, quiet=True)
    pool = run_sweep(raw, tmp_path / "pool", executor="pool", workers=2, quiet=True)
    assert len(on_ray.rows) == 4 and on_ray.experiment_hash == pool.experiment_hash
    assert_same_metrics(on_ray.rows, pool.rows)
    files = sorted(p.relative_to(on_ray.run_dir) for p in on_ray.run_dir.rglob("*.png"))
    assert files == sorted(p.relative_to(pool.run_dir) for p in pool.run_dir.rglob("*.png")) and len(files) == 4
