"""``navlab bench policy``: NavFoM step latency and tokens per step against the horizon, on the tiny preset.

Three measurements, all in one process so their ratios are meaningful on a shared machine:

1. Per-step latency and tokens versus horizon ``T`` (history frames), with BATS (``B`` = 2048, deterministic
   mode) and with keep-all (no budget), for 1 and 4 cameras. The history cache is filled with ``T`` frames
   first (their coarse tokens, as the policy would have cached them), then one step is timed.
2. Per-step encode cost with the frame cache against re-encoding the whole history at ``T`` = 100.
3. A full policy step (encode + BATS + LLM + head) with 4 cameras at ``B`` = 2048, at a horizon past the
   point where the budget fills.
4. Encode cost per image (both towers, grid pooling, projector) with the preset's random towers and with the
   towers pretrained on lab renders (``dinov2_path: lab-dinov2``, ``siglip_path: lab-siglip``), and a 4-camera
   policy step with the lab towers at the 4-camera fill horizon.
"""

from __future__ import annotations

import time

import numpy as np

from lab.navfom.policy_config import NavFoMPolicyConfig
from lab.types import Camera, Family, Frame, Observation, Pose, Rig

HORIZONS = (10, 30, 89, 100, 300, 400, 600, 1000)
KEEP_ALL_MAX_T = 300  # keep-all past this needs > 6000 tokens per step; its growth is already clear
KEEP_ALL_BUDGET = 1_000_000


def _rig(n: int, size: int = 128) -> Rig:
    return Rig(tuple(Camera(phi=2 * np.pi * k / n, width=size, height_px=size) for k in range(n)))


def _observation(rig: Rig, seed: int = 0) -> Observation:
    rng = np.random.default_rng(seed)
    frames = tuple(Frame(rng.integers(0, 256, (c.height_px, c.width, 3), dtype=np.uint8)) for c in rig.cameras)
    return Observation(0.0, frames, "go to the red chair in the kitchen", rig, Pose(), Family.INDOOR)


def _policy(budget: int, rig: Rig):
    from lab.navfom.policy import NavFoMPolicy

    pol = NavFoMPolicy(NavFoMPolicyConfig(budget=budget), Family.INDOOR, seed=0)
    pol.reset("go to the red chair in the kitchen", rig)
    return pol


def _timed_step(pol, obs: Observation, horizon: int, repeats: int) -> tuple[float, int]:
    """Median wall time [ms] of one step at ``horizon`` cached history frames, and its token count."""
    pol.prefill_history(obs, horizon)
    pol.act(obs)  # warm-up: first calls at a new sequence length allocate
    times = []
    for _ in range(repeats):
        pol.truncate_history(horizon)
        t0 = time.perf_counter()
        pol.act(obs)
        times.append(1e3 * (time.perf_counter() - t0))
    return float(np.median(times)), pol.last_tokens


def run(horizons: tuple[int, ...] = HORIZONS, repeats: int = 7) -> dict:
    """All three measurements as plain numbers."""
    import torch

    torch.manual_seed(0)
    rows = []
    for n_cam in (1, 4):
        rig = _rig(n_cam)
        obs = _observation(rig)
        bats, keep = _policy(2048, rig), _policy(KEEP_ALL_BUDGET, rig)
        for T in horizons:
            ms_b, tok_b = _timed_step(bats, obs, T, repeats)
            ms_k, tok_k = _timed_step(keep, obs, T, repeats) if T <= KEEP_ALL_MAX_T else (float("nan"), -1)
            rows.append(
                {"cameras": n_cam, "T": T, "bats_ms": ms_b, "bats_tokens": tok_b, "all_ms": ms_k, "all_tokens": tok_k}
            )
    # cache versus re-encoding the history at T = 100
    cache = {}
    for n_cam in (1, 4):
        rig = _rig(n_cam)
        obs = _observation(rig)
        pol = _policy(2048, rig)
        cached_ms, _ = _timed_step(pol, obs, 100, repeats)
        images = np.stack([f.rgb for f in obs.frames] * 101)  # the whole history plus the current frames
        t0 = time.perf_counter()
        with torch.inference_mode():
            for chunk in np.array_split(images, max(len(images) // 32, 1)):
                pol.model.encode_images(chunk)
        reencode_ms = 1e3 * (time.perf_counter() - t0) + cached_ms
        cache[n_cam] = {"cached_ms": cached_ms, "reencode_ms": reencode_ms, "speedup": reencode_ms / cached_ms}
    return {"rows": rows, "cache": cache, "towers": tower_costs(repeats)}


def tower_costs(repeats: int = 7, images: int = 32) -> dict[str, dict[str, float]]:
    """Per-image encode time [ms] (a batch of ``images``) of random and lab-pretrained towers, and the
    lab-tower checkpoint-free policy's 4-camera step at T = 100 [ms]."""
    import torch

    from lab.navfom.model import NavFoM
    from lab.navfom.policy import NavFoMPolicy
    from lab.navfom.shipped import TOWERS

    out: dict[str, dict[str, float]] = {}
    batch = np.random.default_rng(0).integers(0, 256, (images, 128, 128, 3), dtype=np.uint8)
    variants = {"random towers": {}, "lab towers": {"dinov2_path": "lab-dinov2", "siglip_path": "lab-siglip"}}
    for name, paths in variants.items():
        if paths and not (TOWERS / "dinov2" / "config.json").is_file():
            continue
        model = NavFoM.from_preset("tiny", seed=0, **paths).eval()
        with torch.inference_mode():
            model.encode_images(batch)  # warm-up
            times = []
            for _ in range(repeats):
                t0 = time.perf_counter()
                model.encode_images(batch)
                times.append(1e3 * (time.perf_counter() - t0) / images)
        row = {"encode_ms_per_image": float(np.median(times))}
        rig = _rig(4)
        obs = _observation(rig)
        pol = NavFoMPolicy(NavFoMPolicyConfig(checkpoint=None, budget=2048, **paths), Family.INDOOR, seed=0)
        pol.reset("go to the red chair in the kitchen", rig)
        row["step_4cam_ms"], _ = _timed_step(pol, obs, 100, repeats)
        out[name] = row
    return out


def fill_horizon(rows: list[dict], cameras: int, budget: int = 2048) -> int:
    """The first benchmarked horizon whose BATS step sits at the budget (tokens within 5 % of ``budget``)."""
    full = [r["T"] for r in rows if r["cameras"] == cameras and r["bats_tokens"] >= 0.95 * budget]
    return min(full) if full else max(r["T"] for r in rows)


def main(horizons: tuple[int, ...] = HORIZONS) -> None:
    """Print the tables."""
    from rich.console import Console
    from rich.table import Table

    res = run(horizons)
    console = Console()
    table = Table(title="NavFoM tiny: one policy step against the horizon T (history frames)")
    for col in ("cameras", "T", "BATS ms", "BATS tokens", "BATS / at fill", "keep-all ms", "keep-all tokens"):
        table.add_column(col, justify="right")
    for n_cam in (1, 4):
        rows = [r for r in res["rows"] if r["cameras"] == n_cam]
        t_fill = fill_horizon(res["rows"], n_cam)
        base = next(r["bats_ms"] for r in rows if r["T"] == t_fill)
        for r in rows:
            keep = "-" if r["all_tokens"] < 0 else f"{r['all_ms']:.1f}"
            table.add_row(
                str(n_cam), str(r["T"]), f"{r['bats_ms']:.1f}", str(r["bats_tokens"]),
                f"{r['bats_ms'] / base:.2f}x" if r["T"] >= t_fill else "",
                keep, "-" if r["all_tokens"] < 0 else str(r["all_tokens"]),
            )  # fmt: skip
    console.print(table)
    cache = Table(title="frame cache at T = 100: one step, cached coarse tokens vs re-encoding the history")
    for col in ("cameras", "cached step ms", "re-encode step ms", "speed-up"):
        cache.add_column(col, justify="right")
    for n_cam, c in res["cache"].items():
        cache.add_row(str(n_cam), f"{c['cached_ms']:.1f}", f"{c['reencode_ms']:.0f}", f"{c['speedup']:.1f}x")
    console.print(cache)
    towers = Table(title="vision towers: encode cost per 128 px image and a 4-camera step at T = 100 (B = 2048)")
    for col in ("towers", "encode ms / image", "4-camera step ms"):
        towers.add_column(col, justify="right")
    for name, row in res["towers"].items():
        towers.add_row(name, f"{row['encode_ms_per_image']:.2f}", f"{row['step_4cam_ms']:.1f}")
    console.print(towers)
