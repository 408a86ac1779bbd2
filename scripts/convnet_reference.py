"""A convolutional reference for the DINOv2 tower's dense heads: what the same views, labels and augmentation teach
a small conv net, so a ViT figure can be read against what the data supports.

Eight 3 x 3 conv + batch-norm + ReLU layers (stride 2 three times: 128 px -> the tower's 16 x 16 patch grid,
``width``, 2x and 4x channels; 0.58 M parameters at width 32), 1 x 1 heads for category, colour and log-depth,
the tower's dense losses (``lab.pretrain.objectives.dense_losses``, objects weighted by ``object_weight``) on the
batches and augmentations the DINOv2 stage draws (one view a step), AdamW at 2e-3 on a one-cycle schedule. Prints
the held-out accuracy of the category head on object patches (the figure ``eval_student_object_category_acc`` of
the DINOv2 stage reports for the tower) every 500 steps:

    .venv/bin/python scripts/convnet_reference.py RUN_DIR [STEPS] [WIDTH]   # e.g. runs/pretrain/lab-towers 3000 32
"""

from __future__ import annotations

import json
import sys
import time
from pathlib import Path

import numpy as np
import torch
from torch import nn

from lab.navfom.vision import IMAGENET_MEAN, IMAGENET_STD
from lab.pretrain.augment import normalise, to_float
from lab.pretrain.config import PretrainConfig
from lab.pretrain.dinov2_stage import _augmented_views
from lab.pretrain.labels import CATEGORIES, COLOURS
from lab.pretrain.objectives import dense_losses, patch_targets
from lab.pretrain.train import batch_rng, draw_indices, load_split

PATCH = 8  # [px] the tower's patch: the net's output stride


def _block(cin: int, cout: int, stride: int) -> nn.Module:
    return nn.Sequential(nn.Conv2d(cin, cout, 3, stride, 1), nn.BatchNorm2d(cout), nn.ReLU())


class ConvDense(nn.Module):
    """The reference net: ``(B, 3, 128, 128)`` -> per-patch logits and log-depth on the 16 x 16 grid."""

    def __init__(self, width: int) -> None:
        super().__init__()
        w = width
        self.body = nn.Sequential(
            _block(3, w, 2), _block(w, w, 1), _block(w, 2 * w, 2), _block(2 * w, 2 * w, 1),
            _block(2 * w, 4 * w, 2), _block(4 * w, 4 * w, 1), _block(4 * w, 4 * w, 1), _block(4 * w, 4 * w, 1),
        )  # fmt: skip
        self.category = nn.Conv2d(4 * w, len(CATEGORIES) + 1, 1)
        self.colour = nn.Conv2d(4 * w, len(COLOURS) + 1, 1)
        self.depth = nn.Conv2d(4 * w, 1, 1)

    def forward(self, x: torch.Tensor) -> dict[str, torch.Tensor]:
        f = self.body(x)
        return {
            "category": self.category(f).flatten(2).transpose(1, 2),
            "colour": self.colour(f).flatten(2).transpose(1, 2),
            "log_depth": self.depth(f).flatten(1),
        }


def object_accuracy(net: ConvDense, held: dict, targets: dict) -> float:
    """Share of the held-out object patches whose majority category the net names."""
    net.eval()
    with torch.no_grad():
        pred = torch.cat(
            [
                net(normalise(to_float(held["rgb"][i : i + 64]), IMAGENET_MEAN, IMAGENET_STD))["category"].argmax(-1)
                for i in range(0, len(held["rgb"]), 64)
            ]
        )
    net.train()
    y = targets["category"]
    return float((pred == y)[y > 0].float().mean())


def main(run: Path, steps: int, width: int) -> None:
    torch.set_num_threads(1)
    torch.manual_seed(0)
    cfg = PretrainConfig.model_validate(json.loads((run / "pretrain_config.json").read_text()))
    sec = cfg.dinov2
    keys = ("rgb", "category", "colour", "depth")
    train = load_split(cfg, run, "train", keys)
    held = load_split(cfg, run, "eval", keys, limit=cfg.eval_views)
    held_t = patch_targets(
        torch.from_numpy(held["category"]).long(),
        torch.from_numpy(held["colour"]).long(),
        torch.from_numpy(held["depth"].astype(np.float32)),
        PATCH,
    )
    net = ConvDense(width)
    print(f"conv reference: {sum(p.numel() for p in net.parameters()) / 1e6:.2f} M parameters, {steps} steps")
    opt = torch.optim.AdamW(net.parameters(), lr=2e-3, weight_decay=sec.weight_decay)
    sched = torch.optim.lr_scheduler.OneCycleLR(opt, max_lr=2e-3, total_steps=steps, pct_start=0.07)
    t0 = time.perf_counter()
    for step in range(steps):
        rng = batch_rng(cfg.seed, "dinov2", step)
        idx = draw_indices(rng, len(train["rgb"]), sec.batch_size)
        xs, targets = _augmented_views(rng, train, idx, 1, True, sec, PATCH)
        parts = dense_losses(net(normalise(xs[0], IMAGENET_MEAN, IMAGENET_STD)), targets[0], sec.object_weight)
        loss = parts["category"] + parts["colour"] + parts["depth"]
        opt.zero_grad()
        loss.backward()
        opt.step()
        sched.step()
        if (step + 1) % 500 == 0 or step + 1 == steps:
            acc = object_accuracy(net, held, held_t)
            rate = (time.perf_counter() - t0) / (step + 1)
            print(f"step {step + 1}: held-out object patches named right {acc:.1%} ({rate:.2f} s a step)", flush=True)


if __name__ == "__main__":
    if len(sys.argv) not in (2, 3, 4):
        sys.exit(__doc__)
    args = sys.argv[1:] + ["3000", "32"][len(sys.argv) - 2 :]
    main(Path(args[0]), int(args[1]), int(args[2]))
