"""Tower features for the probes: NavFoM tiny's vision encoder with random or pretrained towers, each image's
coarse (pooled) DINOv2 and SigLIP tokens, the same features NavFoM's planner sees."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING, Literal

import numpy as np
import torch

if TYPE_CHECKING:
    from lab.navfom.config import NavFoMConfig
    from lab.navfom.vision import VisionEncoder

Tower = Literal["both", "dinov2", "siglip"]
TOWERS: tuple[Tower, ...] = ("both", "dinov2", "siglip")
INIT_SEED = 0  # torch seed of the random towers (NavFoM.from_preset's default seed)
Log = Callable[[str], None]  # where progress lines go


def _quiet(_: str) -> None:
    pass


def tiny_config(towers: str | Path | None = None) -> NavFoMConfig:
    """The tiny preset: random towers (``towers=None``) or the ``towers/dinov2`` and ``towers/siglip``
    ``save_pretrained`` directories."""
    from lab.navfom.config import NavFoMConfig

    if towers is None:
        return NavFoMConfig.preset("tiny")
    root = Path(towers)
    return NavFoMConfig.preset("tiny", dinov2_path=str(root / "dinov2"), siglip_path=str(root / "siglip"))


def has_towers(towers: str | Path | None) -> bool:
    """Whether ``towers`` holds both vision towers (``dinov2/config.json`` and ``siglip/config.json``)."""
    return towers is not None and all((Path(towers) / t / "config.json").is_file() for t in ("dinov2", "siglip"))


def build_vision(config: NavFoMConfig, seed: int = INIT_SEED) -> VisionEncoder:
    """NavFoM's own :class:`VisionEncoder` (projector unused), in eval mode. Random towers are drawn right after
    ``torch.manual_seed(seed)`` (the caller's global RNG is left untouched); loaded ones ignore the seed."""
    from lab.navfom.vision import VisionEncoder

    with torch.random.fork_rng(devices=[]):
        torch.manual_seed(seed)
        return VisionEncoder(config, out_dim=8).eval()


def coarse_features(
    encoder: VisionEncoder, images: np.ndarray, batch_size: int = 64, log: Log = _quiet, grid: int | None = None
) -> np.ndarray:
    """The coarse pooled features NavFoM caches for uint8 ``(N, H, W, 3)`` images: float32 ``(N, coarse_grid**2,
    C_dino + C_siglip)``; with ``grid``, the tower features grid-average-pooled to ``grid x grid`` instead
    (``grid <= fine_grid`` is a linear function of the fine tokens NavFoM reads for a current frame)."""
    if grid is not None and not 0 < grid <= encoder.config.patch_grid:
        raise ValueError(f"grid must be 1-{encoder.config.patch_grid} (the towers' patch grid), got {grid}")
    out = []
    with torch.no_grad():
        for start in range(0, len(images), batch_size):
            batch = np.ascontiguousarray(images[start : start + batch_size])
            if grid is None:
                _, pooled = encoder.pooled_features(batch)
            else:
                pooled = encoder.grid_pool(encoder.features(batch), grid)
            out.append(pooled.float().cpu().numpy())
            done = min(start + batch_size, len(images))
            if done == len(images) or (done // batch_size) % 8 == 0:
                log(f"  features {done}/{len(images)}")
    if not out:
        tokens, dim = (grid or encoder.config.coarse_grid) ** 2, encoder.feat_dim
        return np.zeros((0, tokens, dim), np.float32)
    return np.concatenate(out)


def split_towers(coarse: np.ndarray, dino_dim: int) -> dict[Tower, np.ndarray]:
    """Flattened probe features of both towers and of each alone from ``(N, T, C_dino + C_siglip)`` coarse
    features: ``{"both": (N, T * C), "dinov2": (N, T * C_dino), "siglip": (N, T * C_siglip)}``."""
    n = len(coarse)
    return {
        "both": coarse.reshape(n, -1),
        "dinov2": np.ascontiguousarray(coarse[:, :, :dino_dim]).reshape(n, -1),
        "siglip": np.ascontiguousarray(coarse[:, :, dino_dim:]).reshape(n, -1),
    }


def tower_feature_sets(
    encoder_config: NavFoMConfig | VisionEncoder,
    images: np.ndarray,
    batch_size: int = 64,
    log: Log = _quiet,
    grid: int | None = None,
) -> dict[Tower, np.ndarray]:
    """Probe features of every tower set from one pass through the towers (:func:`split_towers`; ``grid``: see
    :func:`coarse_features`)."""
    from lab.navfom.vision import VisionEncoder

    encoder = encoder_config if isinstance(encoder_config, VisionEncoder) else build_vision(encoder_config)
    coarse = coarse_features(encoder, images, batch_size, log, grid)
    return split_towers(coarse, encoder.dino.config.hidden_size)


def tower_features(
    encoder_config: NavFoMConfig | VisionEncoder, images: np.ndarray, tower: Tower = "both", batch_size: int = 64
) -> np.ndarray:
    """The features a probe reads for each uint8 ``(N, H, W, 3)`` image: NavFoM's coarse pooled grid, flattened,
    float32 ``(N, coarse_grid**2 * C)`` with ``C`` the channels of ``tower`` (``both``: 512 dims for tiny)."""
    return tower_feature_sets(encoder_config, images, batch_size)[tower]
