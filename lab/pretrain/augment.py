"""Batched, stateless image augmentation for tower pretraining: random resized crop, horizontal flip, colour jitter.

Every parameter is drawn from a numpy ``Generator`` the caller seeds from ``(seed, stage, step)``, so a resumed run
sees exactly the augmentations of a straight one. Crop and flip are one affine ``grid_sample`` per batch, applied
identically to the image (bilinear) and to its label maps (nearest: labels stay labels).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
import torch
from torch.nn import functional as fn

# RGB <-> YIQ, for hue rotation (a rotation of the I / Q chroma plane).
_YIQ = torch.tensor([[0.299, 0.587, 0.114], [0.596, -0.274, -0.322], [0.211, -0.523, 0.312]])
_LUMA = (0.299, 0.587, 0.114)


@dataclass(frozen=True)
class Draw:
    """One batch's augmentation parameters.

    Attributes:
        theta: ``(B, 2, 3)`` affine maps of ``grid_sample`` (output coords -> input coords, [-1, 1]).
        flip: ``(B,)`` bool, the view is mirrored left-right.
        jitter: ``(B, 4)`` brightness, contrast, saturation factors and hue rotation [turns].
    """

    theta: torch.Tensor
    flip: np.ndarray
    jitter: torch.Tensor


def draw(rng: np.random.Generator, n: int, aug: Any) -> Draw:
    """Parameters for ``n`` views under an ``AugmentSection`` (always the same number of draws from ``rng``)."""
    scale = rng.uniform(aug.crop_scale[0], aug.crop_scale[1], n)
    ratio = np.exp(rng.uniform(math.log(aug.crop_ratio[0]), math.log(aug.crop_ratio[1]), n))
    w = np.minimum(np.sqrt(scale * ratio), 1.0)  # crop side as a fraction of the image side
    h = np.minimum(np.sqrt(scale / ratio), 1.0)
    cx = (1.0 - w) * rng.uniform(-1.0, 1.0, n)  # crop centre in [-1, 1] coordinates, inside the image
    cy = (1.0 - h) * rng.uniform(-1.0, 1.0, n)
    flip = (rng.random(n) < 0.5) & bool(aug.flip)
    theta = np.zeros((n, 2, 3), np.float32)
    theta[:, 0, 0] = np.where(flip, -w, w)
    theta[:, 0, 2] = cx
    theta[:, 1, 1] = h
    theta[:, 1, 2] = cy
    jitter = np.stack(
        [
            rng.uniform(1 - aug.brightness, 1 + aug.brightness, n),
            rng.uniform(1 - aug.contrast, 1 + aug.contrast, n),
            rng.uniform(1 - aug.saturation, 1 + aug.saturation, n),
            rng.uniform(-aug.hue, aug.hue, n),
        ],
        axis=1,
    ).astype(np.float32)
    return Draw(torch.from_numpy(theta), flip, torch.from_numpy(jitter))


def to_float(rgb: np.ndarray) -> torch.Tensor:
    """uint8 ``(B, H, W, 3)`` -> float ``(B, 3, H, W)`` in [0, 1]."""
    return torch.from_numpy(np.ascontiguousarray(rgb)).permute(0, 3, 1, 2).float().div_(255.0)


def crop_flip(x: torch.Tensor, d: Draw, mode: str = "bilinear") -> torch.Tensor:
    """``(B, C, H, W)`` -> the crops of ``d`` resized back to ``(H, W)`` (``mode='nearest'`` for label maps)."""
    grid = fn.affine_grid(d.theta, list(x.shape), align_corners=False)
    return fn.grid_sample(x, grid, mode=mode, padding_mode="border", align_corners=False)


def jitter(x: torch.Tensor, d: Draw) -> torch.Tensor:
    """Colour jitter of ``(B, 3, H, W)`` images in [0, 1]: brightness, contrast, saturation, then hue."""
    b, c, s, hue = (d.jitter[:, i].view(-1, 1, 1, 1) for i in range(4))
    luma = torch.tensor(_LUMA).view(1, 3, 1, 1)
    x = (x * b).clamp(0, 1)
    mean = (x * luma).sum(1, keepdim=True).mean((2, 3), keepdim=True)
    x = ((x - mean) * c + mean).clamp(0, 1)
    gray = (x * luma).sum(1, keepdim=True)
    x = ((x - gray) * s + gray).clamp(0, 1)
    if bool((hue != 0).any()):
        angle = hue.view(-1) * 2 * math.pi
        cos, sin = torch.cos(angle), torch.sin(angle)
        rot = torch.zeros(len(angle), 3, 3)
        rot[:, 0, 0] = 1
        rot[:, 1, 1], rot[:, 1, 2], rot[:, 2, 1], rot[:, 2, 2] = cos, -sin, sin, cos
        m = torch.linalg.inv(_YIQ) @ rot @ _YIQ  # (B, 3, 3)
        x = torch.einsum("bij,bjhw->bihw", m, x).clamp(0, 1)
    return x


def normalise(x: torch.Tensor, mean: tuple[float, ...], std: tuple[float, ...]) -> torch.Tensor:
    """``(x - mean) / std`` per channel (the towers' input normalisation, ``lab.navfom.vision``)."""
    return (x - torch.tensor(mean).view(1, 3, 1, 1)) / torch.tensor(std).view(1, 3, 1, 1)
