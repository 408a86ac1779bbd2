"""The probes' data: held-out corpus views with their per-view labels (``lab.pretrain.labels``), and the probe
corpus rendered on demand when a corpus has no held-out shards."""

from __future__ import annotations

import hashlib
import time
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from lab.pretrain.features import Log, _quiet
from lab.pretrain.labels import shard_labels

PROBE_SEED = 1000  # corpus seed of the probe corpus rendered when a corpus has no eval shards


@dataclass
class ProbeViews:
    """Views of some shards with their labels: ``rgb`` uint8 ``(N, S, S, 3)``, ``labels`` (``shard_labels``),
    ``caption`` / ``kind`` str ``(N,)``, ``scene`` int64 ``(N,)`` (scene seeds, the groups of a validation
    split)."""

    rgb: np.ndarray
    labels: dict[str, np.ndarray]
    caption: np.ndarray
    kind: np.ndarray
    scene: np.ndarray

    def __len__(self) -> int:
        return len(self.rgb)


def load_views(paths: Sequence[str | Path], max_views: int | None = None, seed: int = 0) -> ProbeViews:
    """Views of ``paths`` with their labels: all of them, or ``max_views`` drawn uniformly (seeded) across the
    shards, in shard order."""
    counts = []
    for p in paths:
        with np.load(p, allow_pickle=False) as z:
            counts.append(len(z["caption"]))
    total = sum(counts)
    take = np.arange(total)
    if max_views is not None and total > max_views:
        take = np.sort(np.random.default_rng(seed).choice(total, max_views, replace=False))
    parts: dict[str, list] = {k: [] for k in ("rgb", "caption", "kind", "scene")}
    labels: list[dict[str, np.ndarray]] = []
    offset = 0
    for p, n in zip(paths, counts, strict=True):
        idx = take[(take >= offset) & (take < offset + n)] - offset
        offset += n
        if not len(idx):
            continue
        with np.load(p, allow_pickle=False) as z:
            shard = {k: z[k][idx] for k in ("rgb", "depth", "category", "colour", "instance", "caption")}
            shard["kind"], shard["scene_seed"] = z["kind"][idx], z["scene_seed"][idx]
        labels.append(shard_labels(shard))
        parts["rgb"].append(shard["rgb"])
        parts["caption"].append(shard["caption"])
        parts["kind"].append(shard["kind"])
        parts["scene"].append(shard["scene_seed"])
    if not labels:
        empty = shard_labels({k: np.zeros((0, 1, 1)) for k in ("rgb", "depth", "category", "colour", "instance")})
        return ProbeViews(np.zeros((0, 1, 1, 3), np.uint8), empty, np.zeros(0, str), np.zeros(0, str), np.zeros(0))
    return ProbeViews(
        np.concatenate(parts["rgb"]),
        {k: np.concatenate([lab[k] for lab in labels]) for k in labels[0]},
        np.concatenate(parts["caption"]),
        np.concatenate(parts["kind"]),
        np.concatenate(parts["scene"]).astype(np.int64),
    )


def probe_corpus_specs(seed: int = PROBE_SEED, image_size: int = 128) -> list[Any]:
    """The small probe corpus rendered when a corpus has no eval shards: every scene kind, 2 train shards
    (4 scenes x 40 views a kind each: 1280 views) and 1 eval shard (640 views), corpus seed ``seed``."""
    from lab.pretrain.corpus import KINDS, ShardSpec

    train = [ShardSpec("train", i, seed, KINDS, 4, 40, image_size) for i in range(2)]
    return [*train, ShardSpec("eval", 0, seed, KINDS, 4, 40, image_size)]


def ensure_probe_corpus(cache: str | Path, specs: Sequence[Any] | None = None, log: Log = _quiet) -> Path:
    """Render the missing shards of the probe corpus (``probe_corpus_specs``) into a directory of ``cache``
    named by the specs' hash, so a changed corpus never reuses stale shards; returns that directory."""
    from lab.pretrain.corpus import check_held_out, write_shard

    specs = list(specs if specs is not None else probe_corpus_specs())
    check_held_out(specs)
    tag = hashlib.sha256(repr(specs).encode()).hexdigest()[:10]
    root = Path(cache) / f"probe-{tag}"
    root.mkdir(parents=True, exist_ok=True)
    todo = [s for s in specs if not (root / s.name).is_file()]
    for k, spec in enumerate(todo, 1):
        t0 = time.perf_counter()
        log(f"rendering probe shard {spec.name} ({k}/{len(todo)}: {len(spec.kinds) * spec.scenes * spec.views} views)")
        write_shard(spec, root)
        log(f"  {spec.name} in {time.perf_counter() - t0:.0f} s")
    return root
