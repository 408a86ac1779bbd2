"""Checkpoints shipped with the lab (pure python: the config schema resolves names without torch).

``navfom-tiny`` is the tiny NavFoM trained on CPU from lab demonstrations (``experiments/navfom_tiny``:
``collect.yaml`` -> ``train.yaml``, then DAgger rounds ``collect_daggerN.yaml`` -> ``train_daggerN.yaml``:
the shipped stage 1g is round 6's, ``train_dagger6.yaml``); its files live in
``lab/navfom/checkpoints/navfom-tiny``. ``navfom-tiny-towers`` is the same model trained on the vision towers
pretrained on lab renders (``lab/navfom/towers``) by ``experiments/navfom_tiny/recipe_towers.yaml`` (its stage
1c, ``train_towers_dagger2.yaml``), in ``lab/navfom/checkpoints/navfom-tiny-towers``. ``navfom-multi`` is stage 7
of the multi-body recipe (``experiments/navfom_multi/recipe.yaml``, ``train_stage7.yaml``): trained on every body
and task, the first checkpoint that drives the highway car from its six cameras; in
``lab/navfom/checkpoints/navfom-multi``.
"""

from __future__ import annotations

import hashlib
from functools import lru_cache
from pathlib import Path

CHECKPOINTS = Path(__file__).resolve().parent / "checkpoints"
SHIPPED = ("navfom-tiny", "navfom-tiny-towers", "navfom-multi")
# Vision towers pretrained on lab renders (`navlab pretrain experiments/pretrain/lab_towers.yaml`): transformers
# `save_pretrained` directories that `dinov2_path` / `siglip_path` name like real DINOv2 / SigLIP weights.
TOWERS = Path(__file__).resolve().parent / "towers"
SHIPPED_TOWERS = {"lab-dinov2": "dinov2", "lab-siglip": "siglip", "lab-siglip-text": "siglip_text"}


def resolve_tower(value: str | None) -> str | None:
    """A shipped tower's name (``lab-dinov2``, ``lab-siglip``) -> its directory; anything else unchanged."""
    if value in SHIPPED_TOWERS:
        return str(TOWERS / SHIPPED_TOWERS[value])
    return value


def resolve_checkpoint(value: str | None) -> str | None:
    """A shipped checkpoint's name -> its directory; anything else (a path, None) unchanged."""
    if value in SHIPPED:
        return str(CHECKPOINTS / value)
    return value


def checkpoint_fingerprint(value: str) -> str | None:
    """A short content hash of a checkpoint's files (a name or a directory), or None where there is none.

    Results are keyed by it next to the config, so a run or sweep resumed after the weights changed (a
    retrained ``navfom-tiny``, a checkpoint directory overwritten in place) starts over instead of mixing
    episodes of two models. It hashes contents, not paths or times: a copy hashes the same.
    """
    path = resolve_checkpoint(value)
    if path is None or not Path(path).is_dir():
        return None
    files = sorted(p for p in Path(path).iterdir() if p.is_file())
    return _fingerprint(tuple((str(p), p.stat().st_size, p.stat().st_mtime_ns) for p in files))


@lru_cache(maxsize=64)
def _fingerprint(files: tuple[tuple[str, int, int], ...]) -> str:
    # keyed by (path, size, mtime): config_hash runs once per results row, and a checkpoint can be GBs
    h = hashlib.sha256()
    for name, _, _ in files:
        h.update(Path(name).name.encode())
        with open(name, "rb") as f:
            for chunk in iter(lambda: f.read(1 << 20), b""):
                h.update(chunk)
    return h.hexdigest()[:16]
