"""Observation encoding (paper, Method: Observation Encoding).

uint8 frames -> resize to ``image_size`` -> DINOv2 and SigLIP patch features (each with its own normalisation)
-> each resampled to the common ``patch_grid`` -> concatenated on channels -> grid average pooling to the fine
(8 x 8 = 64) and coarse (2 x 2 = 4) token grids -> 2-layer MLP projector into the LLM hidden size.

Both encoders are frozen (``requires_grad=False``, kept in eval mode): the paper caches history features
offline, which only works with fixed encoders, and LLaVA-style fine-tuning trains the projector and the LLM.
Features are taken from each encoder's last layer (DINOv2's final layer norm included); CLS / register tokens
are dropped so only the patch grid remains.
"""

from __future__ import annotations

import numpy as np
import torch
from torch import nn
from transformers import Dinov2Config, Dinov2Model, SiglipVisionConfig, SiglipVisionModel

from lab.navfom.config import NavFoMConfig

IMAGENET_MEAN = (0.485, 0.456, 0.406)  # DINOv2's normalisation
IMAGENET_STD = (0.229, 0.224, 0.225)
SIGLIP_MEAN = (0.5, 0.5, 0.5)  # SigLIP's normalisation: [0, 1] -> [-1, 1]
SIGLIP_STD = (0.5, 0.5, 0.5)


def build_encoders(config: NavFoMConfig) -> tuple[Dinov2Model, SiglipVisionModel]:
    """DINOv2 and SigLIP vision towers: loaded from ``*_path`` (a local ``save_pretrained`` directory, or a shipped
    tower's name: ``lab-dinov2``, ``lab-siglip``) or built from the config dicts."""
    from lab.navfom.shipped import resolve_tower

    if config.dinov2_path:
        dino = Dinov2Model.from_pretrained(resolve_tower(config.dinov2_path), local_files_only=True)
    else:
        dino = Dinov2Model(Dinov2Config(**config.dinov2))
    if config.siglip_path:
        siglip = SiglipVisionModel.from_pretrained(resolve_tower(config.siglip_path), local_files_only=True)
    else:
        siglip = SiglipVisionModel(SiglipVisionConfig(**config.siglip))
    return dino, siglip


def to_pixels(images: np.ndarray | torch.Tensor, size: int, device: torch.device) -> torch.Tensor:
    """uint8 ``(F, H, W, 3)`` (or one ``(H, W, 3)``) images -> float ``(F, 3, size, size)`` in [0, 1]."""
    x = torch.as_tensor(np.asarray(images) if isinstance(images, np.ndarray) else images, device=device)
    if x.ndim == 3:
        x = x[None]
    if x.ndim != 4 or x.shape[-1] != 3:
        raise ValueError(f"images must be (F, H, W, 3) uint8, got shape {tuple(x.shape)}")
    x = x.permute(0, 3, 1, 2).float() / 255.0
    if x.shape[-2:] != (size, size):
        # antialias so that downscaling large renders does not alias fine texture into the patches
        x = nn.functional.interpolate(x, size=(size, size), mode="bilinear", align_corners=False, antialias=True)
    return x.clamp_(0.0, 1.0)


def resample_grid(feats: torch.Tensor, grid: int) -> torch.Tensor:
    """``(F, C, h, w)`` -> ``(F, C, grid, grid)``: area averaging when shrinking, bilinear when growing."""
    if feats.shape[-2:] == (grid, grid):
        return feats
    if feats.shape[-1] >= grid and feats.shape[-2] >= grid:
        return nn.functional.adaptive_avg_pool2d(feats, grid)
    return nn.functional.interpolate(feats, size=(grid, grid), mode="bilinear", align_corners=False)


def _patch_map(tokens: torch.Tensor, side: int) -> torch.Tensor:
    """``(F, S, C)`` encoder tokens -> ``(F, C, side, side)`` patch map, dropping leading CLS / register tokens."""
    patches = tokens[:, tokens.shape[1] - side * side :]
    return patches.transpose(1, 2).reshape(tokens.shape[0], tokens.shape[2], side, side)


class VisionEncoder(nn.Module):
    """Frozen DINOv2 + SigLIP towers, grid pooling, and the trainable 2-layer MLP projector.

    Args:
        config: the model config (image size, grids, sub-model configs or paths).
        out_dim: the LLM hidden size C the projector maps into.
    """

    def __init__(self, config: NavFoMConfig, out_dim: int) -> None:
        super().__init__()
        self.config = config
        self.dino, self.siglip = build_encoders(config)
        for enc in (self.dino, self.siglip):
            enc.requires_grad_(False)
        size = config.image_size
        self.dino_side = size // self.dino.config.patch_size
        self.siglip_side = size // self.siglip.config.patch_size
        # SigLIP's learned position table is for its config's image size; interpolate when we feed another size.
        self.siglip_interp = self.siglip.config.image_size != size
        self.feat_dim = self.dino.config.hidden_size + self.siglip.config.hidden_size
        self.projector = nn.Sequential(nn.Linear(self.feat_dim, out_dim), nn.GELU(), nn.Linear(out_dim, out_dim))
        self.register_buffer("dino_mean", torch.tensor(IMAGENET_MEAN).view(1, 3, 1, 1), persistent=False)
        self.register_buffer("dino_std", torch.tensor(IMAGENET_STD).view(1, 3, 1, 1), persistent=False)
        self.register_buffer("siglip_mean", torch.tensor(SIGLIP_MEAN).view(1, 3, 1, 1), persistent=False)
        self.register_buffer("siglip_std", torch.tensor(SIGLIP_STD).view(1, 3, 1, 1), persistent=False)

    def train(self, mode: bool = True) -> VisionEncoder:
        super().train(mode)
        self.dino.eval()  # frozen towers stay in eval mode (no dropout / drop-path) even while training
        self.siglip.eval()
        return self

    def features(self, images: np.ndarray | torch.Tensor) -> torch.Tensor:
        """Concatenated patch features on the common grid, ``(F, C_dino + C_siglip, patch_grid, patch_grid)``."""
        x = to_pixels(images, self.config.image_size, self.dino_mean.device)
        dtype = self.dino.embeddings.patch_embeddings.projection.weight.dtype
        with torch.no_grad():  # frozen: never build a graph through the towers
            d = self.dino(pixel_values=((x - self.dino_mean) / self.dino_std).to(dtype)).last_hidden_state
            s = self.siglip(
                pixel_values=((x - self.siglip_mean) / self.siglip_std).to(dtype),
                interpolate_pos_encoding=self.siglip_interp,
            ).last_hidden_state
        grid = self.config.patch_grid
        d = resample_grid(_patch_map(d, self.dino_side), grid)
        s = resample_grid(_patch_map(s, self.siglip_side), grid)
        return torch.cat([d, s], dim=1)

    def pool(self, feats: torch.Tensor, grid: int) -> torch.Tensor:
        """Grid average pooling and projection: ``(F, C_v, G, G)`` -> ``(F, grid * grid, C)``."""
        return self.project(self.grid_pool(feats, grid))

    @staticmethod
    def grid_pool(feats: torch.Tensor, grid: int) -> torch.Tensor:
        """Grid average pooling: ``(F, C_v, G, G)`` -> ``(F, grid * grid, C_v)`` (row-major token order)."""
        return nn.functional.adaptive_avg_pool2d(feats, grid).flatten(2).transpose(1, 2)

    def project(self, pooled: torch.Tensor) -> torch.Tensor:
        """The trainable projector: ``(..., C_v)`` pooled features -> ``(..., C)`` tokens."""
        return self.projector(pooled.to(self.projector[0].weight.dtype))

    def pooled_features(self, images: np.ndarray | torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """What the feature cache stores: frozen-tower features pooled to the fine and coarse grids, before
        the projector, ``(F, fine_grid**2, C_v)`` and ``(F, coarse_grid**2, C_v)``."""
        feats = self.features(images)
        return self.grid_pool(feats, self.config.fine_grid), self.grid_pool(feats, self.config.coarse_grid)

    def encoder_fingerprint(self) -> str:
        """Hash of everything the pooled features depend on (frozen weights, image size, grids): the key of a
        feature cache, so a cache is never used with other encoders."""
        import hashlib

        h = hashlib.sha256()
        cfg = self.config
        h.update(f"{cfg.image_size}/{cfg.patch_grid}/{cfg.fine_grid}/{cfg.coarse_grid}".encode())
        for module in (self.dino, self.siglip):
            for name, t in sorted(module.state_dict().items()):
                h.update(name.encode())
                h.update(t.detach().float().contiguous().cpu().numpy().tobytes())
        return h.hexdigest()[:16]

    def forward(self, images: np.ndarray | torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """Encode frames into projected tokens.

        Args:
            images: uint8 ``(F, H, W, 3)`` array or tensor, any H, W.

        Returns:
            ``(fine, coarse)``: ``(F, fine_grid**2, C)`` and ``(F, coarse_grid**2, C)``.
        """
        feats = self.features(images)
        return self.pool(feats, self.config.fine_grid), self.pool(feats, self.config.coarse_grid)
