"""What a pretraining run's DINOv2 tower calls each object category, on its own training views and on held-out ones.

Reads the run's last DINOv2-stage checkpoint (tower + dense heads, so the run's objectives must include ``dense``)
and scores the dense category head on the object patches (majority label of each 8 x 8 patch) of 1000 training
views and the held-out views, per category: the share named right and the most frequent answers. A category
missed on both is not learned at all, rather than learned and not carried over to new scenes:

    .venv/bin/python scripts/tower_categories.py RUN_DIR      # the out of a `navlab pretrain ... --stage dinov2` run
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np
import torch
from safetensors.torch import load_model

from lab.navfom.vision import IMAGENET_MEAN, IMAGENET_STD
from lab.pretrain.augment import normalise, to_float
from lab.pretrain.config import PretrainConfig
from lab.pretrain.dinov2_stage import DinoState
from lab.pretrain.labels import CATEGORIES
from lab.pretrain.objectives import patch_targets
from lab.pretrain.train import load_split

VIEWS = 1000  # training views scored (evenly spaced over the split); every held-out view is scored
MIN_PATCHES = 20  # categories with fewer object patches in a split are not reported for it


def _name(label: int) -> str:
    return "structure" if label == 0 else CATEGORIES[label - 1]


def category_table(state: DinoState, split: dict, patch: int) -> dict[str, dict]:
    """Per category: ``n`` object patches, ``acc`` named right, ``top`` the three most frequent answers."""
    student = state.student.eval()
    t = patch_targets(
        torch.from_numpy(split["category"]).long(),
        torch.from_numpy(split["colour"]).long(),
        torch.from_numpy(split["depth"].astype(np.float32)),
        patch,
    )
    preds = []
    with torch.no_grad():
        for i in range(0, len(split["rgb"]), 64):
            pixels = normalise(to_float(split["rgb"][i : i + 64]), IMAGENET_MEAN, IMAGENET_STD)
            tokens = student.tower(pixel_values=pixels).last_hidden_state[:, 1:]
            preds.append(student.dense(tokens)["category"].argmax(-1))
    pred, y = torch.cat(preds).numpy().ravel(), t["category"].numpy().ravel()
    out = {}
    for c in range(1, len(CATEGORIES) + 1):
        mask = y == c
        if mask.sum() < MIN_PATCHES:
            continue
        votes = np.bincount(pred[mask], minlength=len(CATEGORIES) + 1) / mask.sum()
        top = np.argsort(-votes)[:3]
        out[CATEGORIES[c - 1]] = {
            "n": int(mask.sum()),
            "acc": float(votes[c]),
            "top": [(_name(int(j)), float(votes[j])) for j in top],
        }
    obj = y > 0
    out["all objects"] = {"n": int(obj.sum()), "acc": float((pred == y)[obj].mean()), "top": []}
    return out


def main(run: Path) -> None:
    torch.set_num_threads(1)
    cfg = PretrainConfig.model_validate(json.loads((run / "pretrain_config.json").read_text()))
    if "dense" not in cfg.dinov2.objectives:
        sys.exit(f"error: {run}: the run has no dense heads (objectives {cfg.dinov2.objectives})")
    steps = sorted((run / "checkpoints" / "dinov2").glob("step-*"))
    if not steps:
        sys.exit(f"error: {run}: no DINOv2-stage checkpoint")
    state = DinoState(cfg)
    load_model(state, str(steps[-1] / "model.safetensors"))
    patch = int(state.student.tower.config.patch_size)
    keys = ("rgb", "category", "colour", "depth")
    tables = {
        "train": category_table(state, load_split(cfg, run, "train", keys, VIEWS), patch),
        "held out": category_table(state, load_split(cfg, run, "eval", keys), patch),
    }
    print(f"{run} ({steps[-1].name}): object patches named right, and the most frequent answers")
    for name in tables["held out"]:
        cells = []
        for split, table in tables.items():
            row = table.get(name)
            top = ", ".join(f"{k} {v:.0%}" for k, v in row["top"]) if row else ""
            cells.append(f"{split} {row['acc']:5.1%} ({top})" if row else f"{split}   -")
        print(f"  {name:12s} " + " | ".join(cells))


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(Path(sys.argv[1]))
