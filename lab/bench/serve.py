"""``navlab bench serve``: the policy server against the in-process policy, tiny NavFoM, 1 and 4 cameras.

The server runs as ``navlab serve`` in a child process on loopback (as it would on its own machine). Both it
and the in-process baseline use one torch thread: on 2 cores that leaves one core to the client, as if robot
and server were two machines, and on a loaded machine two OpenMP threads are slower, not faster (a descheduled
thread stalls the other at every barrier; measured 55 ms against 300-2300 ms per 4-camera step). Per camera count, one
episode-like sequence of ``n`` steps (the history grows as in an episode; BATS budget 2048) runs:

1. in-process: ``NavFoMPolicy.act`` on the frames (the model time a robot with the model on board would see);
2. server, one client: JPEG-encode, ``POST /v1/act``, decode the answer; the round trip is the latency a
   remote policy adds to an observation. Model time is the server's own measurement (``inference_ms``), so
   overhead = round trip - model time: encoding, HTTP, JSON, decoding, queueing. Then the last step is sent
   again ``n`` times ("cached answer"): the server answers a repeated step from its cache, so that round trip
   is the whole protocol path with no model in it;
3. server, ``clients`` concurrent sessions, each the same ``n`` steps: throughput when several robots share
   one server (inference is serialised, so requests per second stays near 1 / model time, and the overhead
   includes waiting for the other sessions' inference).

The machine's load average is printed with the table: on a shared machine other processes' load shows up in
the p99 figures.

Frames are smooth random images (upsampled noise), 128 x 128, compressing like camera frames (~3-5 kB as
JPEG at quality 90), not like white noise.
"""

from __future__ import annotations

import os
import secrets
import subprocess
import sys
import threading
import time

import numpy as np

from lab.navfom.policy_config import NavFoMPolicyConfig
from lab.types import Camera, Family, Frame, Observation, Pose, Rig

SIZE = 128
THREADS = 1  # torch intra-op threads of the server and of the in-process baseline
INSTRUCTION = "go to the red chair in the kitchen"
OVERHEAD_TARGET_MS = 20.0  # p99 of round trip - model time, 4 cameras at 128 x 128, loopback


def _frames(n_cam: int, steps: int, seed: int = 0) -> list[tuple[Frame, ...]]:
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(steps):
        cams = []
        for _ in range(n_cam):
            coarse = rng.integers(0, 256, (16, 16, 3)).astype(np.float32)
            img = np.kron(coarse, np.ones((SIZE // 16, SIZE // 16, 1), np.float32))  # blocky low frequencies
            img += rng.normal(0, 6, img.shape)
            cams.append(Frame(np.clip(img, 0, 255).astype(np.uint8)))
        out.append(tuple(cams))
    return out


def _rig(n_cam: int) -> Rig:
    return Rig(tuple(Camera(phi=2 * np.pi * k / n_cam, width=SIZE, height_px=SIZE) for k in range(n_cam)))


def _stats(ms: list[float]) -> tuple[float, float]:
    return float(np.percentile(ms, 50)), float(np.percentile(ms, 99))


def _start_server(token: str) -> tuple[subprocess.Popen, str]:
    from lab.serve.server import bind

    sock = bind("127.0.0.1", 0)  # find a free port; the child binds it again (SO_REUSEADDR)
    port = sock.getsockname()[1]
    sock.close()
    env = {**os.environ, "NAVLAB_TOKEN": token}
    cmd = [sys.executable, "-m", "lab.cli", "serve", "--preset", "tiny", "--init-seed", "0", "--port", str(port),
           "--threads", str(THREADS), "--log-level", "warning"]  # fmt: skip
    proc = subprocess.Popen(cmd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    return proc, f"http://127.0.0.1:{port}"


def _wait_healthy(client, proc: subprocess.Popen, timeout: float = 180.0) -> None:
    from lab.serve.client import ServerUnreachableError

    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if proc.poll() is not None:
            raise RuntimeError(f"navlab serve exited: {proc.stderr.read().strip() if proc.stderr else ''}")
        try:
            client.health()
            return
        except ServerUnreachableError:
            time.sleep(0.2)
    raise RuntimeError("navlab serve did not come up")


def _episode(policy, rig: Rig, frames: list[tuple[Frame, ...]]) -> list[dict]:
    """One session over ``frames``: per step the round trip [ms] and what the server (or policy) reported."""
    policy.reset(INSTRUCTION, rig)
    rows = []
    for k, f in enumerate(frames):
        obs = Observation(0.5 * k, f, INSTRUCTION, rig, Pose(), Family.INDOOR)
        t0 = time.perf_counter()
        policy.act(obs)
        total = 1e3 * (time.perf_counter() - t0)
        remote = hasattr(policy, "inference_ms")
        model = policy.inference_ms[-1] if remote else total
        server = policy.server_ms[-1] if remote else total
        rows.append({"total_ms": total, "model_ms": model, "server_ms": server})
    return rows


def run(n: int = 200, clients: int = 4, cameras: tuple[int, ...] = (1, 4)) -> dict:
    """All measurements as plain numbers."""
    import torch

    from lab.navfom.model import NavFoM
    from lab.navfom.policy import NavFoMPolicy
    from lab.policies.config import RemotePolicyConfig
    from lab.policies.remote import RemotePolicy
    from lab.serve import codec
    from lab.serve.client import PolicyClient

    torch.set_num_threads(THREADS)
    token = secrets.token_urlsafe(32)
    proc, url = _start_server(token)
    try:
        probe = PolicyClient(url, token, timeout_s=2.0, retries=0)
        _wait_healthy(probe, proc)
        model = NavFoM.from_preset("tiny", seed=0).eval()
        os.environ["NAVLAB_BENCH_TOKEN"] = token
        remote_cfg = RemotePolicyConfig(url=url, token_env="NAVLAB_BENCH_TOKEN", timeout_s=30.0)
        out = {"n": n, "clients": clients, "rows": [], "load": os.getloadavg()[0]}
        for n_cam in cameras:
            rig, frames = _rig(n_cam), _frames(n_cam, n)
            warm = _frames(n_cam, 5, seed=1)
            local = NavFoMPolicy(NavFoMPolicyConfig(), Family.INDOOR, 0, model=model)
            remote = RemotePolicy(remote_cfg, Family.INDOOR, 0)
            _episode(local, rig, warm), _episode(remote, rig, warm)  # first calls allocate
            t0 = time.perf_counter()
            inproc = _episode(local, rig, frames)
            inproc_s = time.perf_counter() - t0
            t0 = time.perf_counter()
            seq = _episode(remote, rig, frames)
            seq_s = time.perf_counter() - t0
            replay = _replays(remote.client, rig, frames[-1], n)
            conc_s, conc = _concurrent(remote_cfg, rig, frames, clients)
            remote.close()
            jpeg_kb = np.mean([len(codec.encode(f.rgb)) for f in frames[0]]) / 1024
            over = [r["total_ms"] - r["model_ms"] for r in seq]
            inside = [r["server_ms"] - r["model_ms"] for r in seq]
            cover = [r["total_ms"] - r["model_ms"] for r in conc]
            out["load"] = max(out["load"], os.getloadavg()[0])
            out["rows"].append(
                {
                    "cameras": n_cam,
                    "jpeg_kb": float(jpeg_kb),
                    "inproc_rps": n / inproc_s, "inproc": _stats([r["total_ms"] for r in inproc]),
                    "seq_rps": n / seq_s, "seq": _stats([r["total_ms"] for r in seq]),
                    "seq_model": _stats([r["model_ms"] for r in seq]), "seq_overhead": _stats(over),
                    "seq_in_server": _stats(inside),
                    "conc_rps": len(conc) / conc_s, "conc": _stats([r["total_ms"] for r in conc]),
                    "conc_overhead": _stats(cover),
                    "replay": _stats(replay),
                }
            )  # fmt: skip
        return out
    finally:
        proc.terminate()
        try:
            proc.wait(10)
        except subprocess.TimeoutExpired:
            proc.kill()


def _replays(client, rig: Rig, frames: tuple[Frame, ...], n: int) -> list[float]:
    """Round trips [ms] of one step sent again and again: the server answers a repeated step from its cache, so
    this is the whole protocol path (encode, HTTP, validation, decode, session lookup) with no model time."""
    from lab.serve import codec

    def payload() -> dict:  # encoded afresh each time, as a robot would
        cams = [
            {"phi": cam.phi, "image": {"format": "jpeg", "data": codec.to_base64(codec.encode(f.rgb))}}
            for cam, f in zip(rig.cameras, frames, strict=True)
        ]
        return {"session_id": "bench-replay", "step": 0, "reset": False, "t_obs": 0.0, "instruction": INSTRUCTION,
                "cameras": cams}  # fmt: skip

    client.act({**payload(), "reset": True})  # the one inference
    out = []
    for _ in range(n):
        t0 = time.perf_counter()
        assert client.act(payload())["cached"]
        out.append(1e3 * (time.perf_counter() - t0))
    return out


def _concurrent(cfg, rig: Rig, frames: list[tuple[Frame, ...]], clients: int) -> tuple[float, list[dict]]:
    """``clients`` robots, each its own session over the same steps; wall time [s] and every request's row."""
    from lab.policies.remote import RemotePolicy

    policies = [RemotePolicy(cfg, Family.INDOOR, k) for k in range(clients)]
    results: list[list[dict]] = [[] for _ in range(clients)]

    def drive(k: int) -> None:
        results[k] = _episode(policies[k], rig, frames)

    threads = [threading.Thread(target=drive, args=(k,)) for k in range(clients)]
    t0 = time.perf_counter()
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    wall = time.perf_counter() - t0
    for p in policies:
        p.close()
    return wall, [r for rows in results for r in rows]


def main(n: int = 200, clients: int = 4) -> None:
    """Print the table and the overhead verdict."""
    from rich.console import Console
    from rich.table import Table

    res = run(n, clients)
    console = Console(width=max(Console().width, 150))
    table = Table(title=f"NavFoM tiny over HTTP on loopback, {SIZE}x{SIZE} JPEG q90, {THREADS} torch threads, n = {n}")
    cols = ("cameras", "path", "req/s", "p50 ms", "p99 ms", "model p50", "overhead p50", "overhead p99",
            "in server p50", "in server p99")  # fmt: skip
    for col in cols:
        table.add_column(col, justify="right")
    for r in res["rows"]:
        c = str(r["cameras"])
        table.add_row(c, "in-process", f"{r['inproc_rps']:.1f}", *(f"{v:.1f}" for v in r["inproc"]), *[""] * 5)
        table.add_row(
            c, "server, 1 client", f"{r['seq_rps']:.1f}", *(f"{v:.1f}" for v in r["seq"]),
            f"{r['seq_model'][0]:.1f}", *(f"{v:.1f}" for v in (*r["seq_overhead"], *r["seq_in_server"])),
        )  # fmt: skip
        table.add_row(
            c, "server, cached answer", "", *(f"{v:.1f}" for v in r["replay"]), "0.0",
            *(f"{v:.1f}" for v in r["replay"]), "", "",
        )  # fmt: skip
        table.add_row(
            c, f"server, {res['clients']} clients", f"{r['conc_rps']:.1f}", *(f"{v:.1f}" for v in r["conc"]),
            "", *(f"{v:.1f}" for v in r["conc_overhead"]), "", "",
        )  # fmt: skip
    console.print(table)
    console.print(
        "times in ms. overhead = round trip - the server's model time (encode, HTTP, JSON, decode; with several "
        "clients also the wait for the others' inference); in server = server handler time - model time"
    )
    four = [r for r in res["rows"] if r["cameras"] == 4]
    if four:
        p99, cached = four[0]["seq_overhead"][1], four[0]["replay"][1]
        verdict = "met" if p99 <= OVERHEAD_TARGET_MS else "MISSED"
        console.print(
            f"target p99 overhead <= {OVERHEAD_TARGET_MS:g} ms (4 cameras, 1 client): {p99:.1f} ms, {verdict} "
            f"(cached answer p99 {cached:.1f} ms); JPEG {four[0]['jpeg_kb']:.1f} kB per camera"
        )
    console.print(f"1-minute load average during the run: up to {res['load']:.1f} on {os.cpu_count()} cores")
