"""The visual feature cache: frozen-encoder features of every recorded image, pooled, stored once.

The paper caches visual features offline (the encoders are frozen, so an image's features never change);
training then skips DINOv2 + SigLIP entirely and only runs the trainable projector. The cache stores, per
image (step row x camera, in the steps table's row order and rig order), the pooled features *before* the
projector: ``fine`` ``(N, fine_grid**2, C_v)`` and ``coarse`` ``(N, coarse_grid**2, C_v)`` as float16 ``.npy``
files (memory-mapped when read), under ``DATA/features/<encoder fingerprint>/``. The fingerprint hashes the
frozen weights and grid sizes, so a cache is only ever used with the encoders that made it; ``meta.json``
records the shards it covers, so a dataset that grew gets a fresh cache.
"""

from __future__ import annotations

import json
import shutil
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from lab.data.shards import decode_image, read_table


@dataclass
class FeatureCache:
    """A loaded cache: ``offsets[r]`` is the first image index of step row ``r`` (its cameras follow)."""

    fine: np.ndarray  # (N, K_fine, C_v) float16, memory-mapped
    coarse: np.ndarray  # (N, K_coarse, C_v) float16
    offsets: np.ndarray  # (rows + 1,) int64

    def index(self, row: int, camera: int) -> int:
        return int(self.offsets[row]) + camera


def _covered_shards(root: Path) -> list[str]:
    return sorted(p.name for p in root.glob("steps-[0-9][0-9][0-9][0-9][0-9].parquet"))


def cache_dir(root: str | Path, fingerprint: str) -> Path:
    return Path(root) / "features" / fingerprint


def load_cache(root: str | Path, fingerprint: str) -> FeatureCache | None:
    """The cache for these encoders if it exists and covers every shard of the dataset, else None."""
    d = cache_dir(root, fingerprint)
    meta_path = d / "meta.json"
    if not meta_path.is_file():
        return None
    meta = json.loads(meta_path.read_text())
    if meta.get("shards") != _covered_shards(Path(root)):
        return None
    return FeatureCache(
        np.load(d / "fine.npy", mmap_mode="r"), np.load(d / "coarse.npy", mmap_mode="r"), np.load(d / "offsets.npy")
    )


def build_cache(root: str | Path, model, batch: int = 64, quiet: bool = False) -> FeatureCache:
    """Encode every image of the dataset once with ``model``'s frozen towers and store the pooled features.

    Written into a temporary directory and renamed into place, so an interrupted build leaves no cache.
    """
    import torch
    from rich.progress import Progress

    root = Path(root)
    vision = model.vision
    fp = vision.encoder_fingerprint()
    cached = load_cache(root, fp)
    if cached is not None:
        return cached
    table = read_table(root, "steps", ["images"])
    images = table.column("images").to_pylist()
    counts = np.array([len(x) for x in images], dtype=np.int64)
    offsets = np.concatenate([[0], np.cumsum(counts)])
    flat = [img for row in images for img in row]
    n = len(flat)
    k_f, k_c, c_v = model.config.fine_tokens, model.config.coarse_tokens, vision.feat_dim
    final = cache_dir(root, fp)
    tmp = final.with_name(final.name + ".tmp")
    shutil.rmtree(tmp, ignore_errors=True)
    tmp.mkdir(parents=True)
    fine = np.lib.format.open_memmap(tmp / "fine.npy", mode="w+", dtype=np.float16, shape=(n, k_f, c_v))
    coarse = np.lib.format.open_memmap(tmp / "coarse.npy", mode="w+", dtype=np.float16, shape=(n, k_c, c_v))
    with Progress(disable=quiet) as progress, torch.inference_mode():
        bar = progress.add_task("feature cache", total=n)
        for i in range(0, n, batch):
            # group by image size (rigs of different resolutions share a dataset)
            chunk = [decode_image(b) for b in flat[i : i + batch]]
            for shape in {c.shape for c in chunk}:
                idx = [j for j, c in enumerate(chunk) if c.shape == shape]
                f, c = vision.pooled_features(np.stack([chunk[j] for j in idx]))
                fine[[i + j for j in idx]] = f.float().numpy().astype(np.float16)
                coarse[[i + j for j in idx]] = c.float().numpy().astype(np.float16)
            progress.update(bar, advance=len(chunk))
    fine.flush()
    coarse.flush()
    del fine, coarse
    np.save(tmp / "offsets.npy", offsets)
    meta = {"fingerprint": fp, "images": n, "shards": _covered_shards(root), "dtype": "float16"}
    (tmp / "meta.json").write_text(json.dumps(meta, indent=2) + "\n")
    shutil.rmtree(final, ignore_errors=True)
    tmp.rename(final)
    cached = load_cache(root, fp)
    assert cached is not None
    return cached
