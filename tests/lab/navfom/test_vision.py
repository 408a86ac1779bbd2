"""Observation encoding: preprocessing, patch grids, grid pooling, projector, frozen encoders."""

from __future__ import annotations

import numpy as np
import pytest
import torch
from torch import nn

from lab.navfom.config import NavFoMConfig
from lab.navfom.vision import IMAGENET_MEAN, IMAGENET_STD, VisionEncoder, _patch_map, resample_grid, to_pixels


@pytest.fixture(scope="module")
def enc() -> VisionEncoder:
    torch.manual_seed(0)
    return VisionEncoder(NavFoMConfig.preset("tiny"), out_dim=48).eval()


def images(n: int, h: int = 96, w: int = 160, seed: int = 0) -> np.ndarray:
    return np.random.default_rng(seed).integers(0, 256, (n, h, w, 3), dtype=np.uint8)


def test_to_pixels_resizes_and_scales() -> None:
    x = to_pixels(images(2, 60, 90), 128, torch.device("cpu"))
    assert x.shape == (2, 3, 128, 128) and x.dtype == torch.float32
    assert float(x.min()) >= 0.0 and float(x.max()) <= 1.0
    white = to_pixels(np.full((40, 50, 3), 255, np.uint8), 32, torch.device("cpu"))  # single (H, W, 3) frame
    assert white.shape == (1, 3, 32, 32)
    torch.testing.assert_close(white, torch.ones_like(white))
    with pytest.raises(ValueError, match=r"\(F, H, W, 3\)"):
        to_pixels(np.zeros((2, 8, 8), np.uint8), 32, torch.device("cpu"))


def test_patch_map_drops_cls_and_is_row_major() -> None:
    tok = torch.arange(2 * (1 + 16) * 3, dtype=torch.float32).view(2, 17, 3)  # CLS + 4 x 4 patches
    m = _patch_map(tok, 4)
    assert m.shape == (2, 3, 4, 4)
    torch.testing.assert_close(m[1, :, 2, 3], tok[1, 1 + 2 * 4 + 3])


def test_resample_grid_area_down_bilinear_up() -> None:
    x = torch.randn(1, 5, 16, 16)
    down = resample_grid(x, 8)
    torch.testing.assert_close(down, nn.functional.avg_pool2d(x, 2))  # area mean of 2 x 2 blocks
    up = resample_grid(torch.ones(1, 2, 8, 8) * 3.0, 16)
    torch.testing.assert_close(up, torch.full((1, 2, 16, 16), 3.0))
    assert resample_grid(x, 16) is x


@pytest.mark.parametrize("n", [1, 3])
def test_encode_shapes(enc: VisionEncoder, n: int) -> None:
    with torch.no_grad():
        fine, coarse = enc(images(n))
    assert fine.shape == (n, 64, 48) and coarse.shape == (n, 4, 48)
    assert torch.isfinite(fine).all() and torch.isfinite(coarse).all()


def test_features_concatenate_both_encoders_on_the_common_grid(enc: VisionEncoder) -> None:
    with torch.no_grad():
        feats = enc.features(images(2))
    assert feats.shape == (2, 64 + 64, 16, 16)  # DINOv2 16 x 16 native, SigLIP 8 x 8 upsampled
    assert enc.dino_side == 16 and enc.siglip_side == 8


def test_each_encoder_gets_its_own_normalisation(enc: VisionEncoder, monkeypatch: pytest.MonkeyPatch) -> None:
    seen: dict[str, torch.Tensor] = {}
    for name in ("dino", "siglip"):
        mod = getattr(enc, name)
        orig = mod.forward

        def spy(*args, _orig=orig, _name=name, **kw):  # type: ignore[no-untyped-def]
            seen[_name] = kw["pixel_values"]
            return _orig(*args, **kw)

        monkeypatch.setattr(mod, "forward", spy)
    with torch.no_grad():
        enc(np.full((1, 20, 20, 3), 255, np.uint8))
    dino_white = (1.0 - torch.tensor(IMAGENET_MEAN)) / torch.tensor(IMAGENET_STD)
    torch.testing.assert_close(seen["dino"][0, :, 0, 0], dino_white)
    torch.testing.assert_close(seen["siglip"][0, :, 0, 0], torch.ones(3))  # (1 - 0.5) / 0.5


def test_grid_pooling_then_projection(enc: VisionEncoder) -> None:
    feats = torch.randn(1, enc.feat_dim, 16, 16)
    with torch.no_grad():
        fine = enc.pool(feats, 8)
        coarse = enc.pool(feats, 2)
        # fine token r * 8 + c is the projection of the mean over the 2 x 2 patch block (r, c)
        r, c = 5, 2
        block = feats[0, :, 2 * r : 2 * r + 2, 2 * c : 2 * c + 2].mean(dim=(1, 2))
        torch.testing.assert_close(fine[0, r * 8 + c], enc.projector(block))
        block = feats[0, :, 8:16, 0:8].mean(dim=(1, 2))  # coarse token 2 = lower-left 8 x 8 quadrant
        torch.testing.assert_close(coarse[0, 2], enc.projector(block))


def test_frames_are_encoded_independently(enc: VisionEncoder) -> None:
    imgs = images(3, seed=1)
    with torch.no_grad():
        both, _ = enc(imgs)
        one, _ = enc(imgs[1:2])
        as_tensor, _ = enc(torch.from_numpy(imgs))
    torch.testing.assert_close(both[1:2], one, atol=1e-5, rtol=1e-4)
    torch.testing.assert_close(both, as_tensor)


def test_encoders_frozen_projector_trained(enc: VisionEncoder) -> None:
    enc.train()
    assert not enc.dino.training and not enc.siglip.training  # frozen towers stay in eval mode
    fine, coarse = enc(images(1))
    (fine.square().mean() + coarse.square().mean()).backward()
    assert all(p.grad is None for p in enc.dino.parameters())
    assert all(p.grad is None for p in enc.siglip.parameters())
    assert all(p.grad is not None and float(p.grad.norm()) > 0 for p in enc.projector.parameters())
    enc.zero_grad(set_to_none=True)
    enc.eval()


def test_encoder_sizes_other_than_their_config_are_interpolated() -> None:
    # Real weights come at the encoders' pretraining size (DINOv2 518, SigLIP 384); we feed image_size.
    cfg = NavFoMConfig.preset("tiny")
    cfg = cfg.model_copy(
        update={"dinov2": {**cfg.dinov2, "image_size": 64}, "siglip": {**cfg.siglip, "image_size": 64}}
    )
    enc = VisionEncoder(cfg, out_dim=32).eval()
    assert enc.siglip_interp
    with torch.no_grad():
        fine, coarse = enc(images(2))
    assert fine.shape == (2, 64, 32) and coarse.shape == (2, 4, 32)
