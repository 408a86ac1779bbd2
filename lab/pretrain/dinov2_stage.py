"""The DINOv2 stage of tower pretraining: the DINOv2-shaped tower with its configured objectives (dense heads on
the simulator's labels, pooled heads on grid-pooled tokens, instance heads on each object's mask-pooled tokens, DINO
self-distillation against an EMA teacher); the
loop, checkpoints and export are ``lab.pretrain.train``'s."""

from __future__ import annotations

import copy
import math
from pathlib import Path
from typing import Any

import numpy as np
import torch
from torch import nn

from lab.pretrain.augment import crop_flip, draw, jitter, normalise, to_float
from lab.pretrain.config import PretrainConfig
from lab.pretrain.labels import CATEGORIES
from lab.pretrain.objectives import (
    DenseHeads,
    DinoHead,
    InstanceHeads,
    PooledHeads,
    category_balance,
    cell_fractions,
    dense_losses,
    dino_loss,
    entropies,
    grid_pool_tokens,
    instance_losses,
    instance_tokens,
    patch_targets,
    pooled_losses,
)
from lab.pretrain.train import (
    IMAGENET_MEAN,
    IMAGENET_STD,
    STREAM,
    Stage,
    _chunks,
    _save_tower,
    batch_rng,
    draw_indices,
    load_split,
)


class DinoStudent(nn.Module):
    """The DINOv2 stage's trained modules: the tower, the dense and pooled heads and the DINO head (each when
    used)."""

    def __init__(self, cfg: PretrainConfig) -> None:
        from transformers import Dinov2Config, Dinov2Model

        super().__init__()
        sec = cfg.dinov2
        self.tower = Dinov2Model(Dinov2Config(**sec.tower))
        dim = self.tower.config.hidden_size
        self.dense = DenseHeads(dim) if "dense" in sec.objectives else None
        self.pooled = PooledHeads(dim) if "pooled" in sec.objectives else None
        self.instance = InstanceHeads(dim) if "instance" in sec.objectives else None
        self.head = (
            DinoHead(dim, sec.head_hidden, sec.head_bottleneck, sec.prototypes) if "dino" in sec.objectives else None
        )


class DinoState(nn.Module):
    """Everything the DINOv2 stage checkpoints: the student, the EMA teacher (tower + head) and the centre."""

    def __init__(self, cfg: PretrainConfig) -> None:
        super().__init__()
        self.sec = cfg.dinov2
        self.student = DinoStudent(cfg)
        self.teacher: nn.Module | None = None
        if self.student.head is not None:
            self.teacher = nn.ModuleDict(
                {"tower": copy.deepcopy(self.student.tower), "head": copy.deepcopy(self.student.head)}
            )
            self.teacher.requires_grad_(False)
            self.teacher.eval()
            self.register_buffer("center", torch.zeros(cfg.dinov2.prototypes))


def _augmented_views(rng, train: dict, idx, views: int, dense: bool, sec: Any, patch: int) -> tuple[list, list]:
    """``views`` augmentations of the batch ``idx`` (crop, flip, colour jitter) and, with ``dense``, each view's
    patch targets cropped and flipped the same way (nearest-neighbour maps: category, colour, depth; with an
    ``instance`` map in ``train``, the cropped pixel maps too, as ``pixel_category`` / ``_colour`` / ``_instance``)."""
    base = to_float(train["rgb"][idx])
    maps = None
    with_instance = dense and "instance" in train
    if dense:
        names = ("category", "colour", "instance") if with_instance else ("category", "colour")
        maps = torch.from_numpy(np.stack([train[k][idx] for k in names], 1)).float()
        maps = torch.cat([maps, torch.from_numpy(train["depth"][idx][:, None].astype(np.float32))], 1)
    xs, targets = [], []
    for _ in range(views):
        d = draw(rng, len(idx), sec.augment)
        xs.append(jitter(crop_flip(base, d), d))
        if maps is not None:
            m = crop_flip(maps, d, mode="nearest")
            cat, col = m[:, 0].round().long(), m[:, 1].round().long()
            t = patch_targets(cat, col, m[:, -1], patch)
            if with_instance:
                t.update(pixel_category=cat, pixel_colour=col, pixel_instance=m[:, 2].round().long())
            targets.append(t)
    return xs, targets


def _dense_loss(
    student: DinoStudent, tokens, targets: list[dict], sec: Any, total, res: dict, balance: torch.Tensor | None
) -> torch.Tensor:
    """``total`` plus the weighted dense-head losses of both views' patch tokens; their parts go into ``res``."""
    target = {k: torch.cat([t[k] for t in targets]) for k in ("category", "colour", "log_depth")}
    parts = dense_losses(student.dense(tokens[:, 1:]), target, sec.object_weight, balance)
    total = total + sec.category_weight * parts["category"] + sec.colour_weight * parts["colour"]
    total = total + sec.depth_weight * parts["depth"]
    res.update({f"dense_{k}": v for k, v in parts.items()})
    return total


def _pooled_loss(
    student: DinoStudent, tokens, targets: list[dict], sec: Any, total, res: dict, balance: torch.Tensor | None
) -> torch.Tensor:
    """``total`` plus the weighted pooled-head losses of both views' grid-pooled patch tokens (parts into
    ``res``)."""
    target = {k: torch.cat([t[k] for t in targets]) for k in ("category", "colour")}
    parts = pooled_losses(student.pooled, tokens[:, 1:], target, sec.pooled_grids, sec.object_weight, balance)
    res.update({f"pooled_{k}": v for k, v in parts.items()})
    return total + sec.pooled_weight * sum(parts.values())


def _instance_loss(student: DinoStudent, tokens, targets: list[dict], sec: Any, total, res: dict, patch: int):
    """``total`` plus the weighted instance-head losses of both views' objects (parts into ``res``)."""
    maps = {k: torch.cat([t[f"pixel_{k}"] for t in targets]) for k in ("instance", "category", "colour")}
    objects = instance_tokens(tokens[:, 1:], maps["instance"], maps["category"], maps["colour"], patch)
    parts = instance_losses(student.instance, *objects)
    res.update({f"instance_{k}": v for k, v in parts.items()})
    return total + sec.instance_weight * sum(parts.values())


def _instance_scores(student: DinoStudent, tokens, held: dict, patch: int, who: str) -> dict[str, float]:
    """Held-out accuracy of the instance heads (category, colour) on the objects of the held-out views."""
    maps = {k: torch.from_numpy(held[k]).long() for k in ("instance", "category", "colour")}
    pooled, cat, col = instance_tokens(tokens[:, 1:], maps["instance"], maps["category"], maps["colour"], patch)
    res = {f"{who}_instance_category_acc": float((student.instance.category(pooled).argmax(-1) == cat).float().mean())}
    has = col >= 0
    res[f"{who}_instance_colour_acc"] = float(
        (student.instance.colour(pooled[has]).argmax(-1) == col[has]).float().mean()
    )
    return res


def _pooled_scores(student: DinoStudent, tokens, held_t: dict, who: str) -> dict[str, float]:
    """Held-out accuracy of the pooled main-category head on NavFoM's coarse 2 x 2 cells that hold objects."""
    patches = tokens[:, 1:]
    side = math.isqrt(patches.shape[1])
    cells = grid_pool_tokens(patches, side, 2)
    frac = cell_fractions(held_t["category"], len(CATEGORIES) + 1, side, 2)[..., 1:]
    rows = frac.sum(-1) > 0
    pred = student.pooled.category(cells[rows]).argmax(-1)
    return {f"{who}_pooled_category_acc": float((pred == frac[rows].argmax(-1)).float().mean())}


def _dino_loss(state: DinoState, tokens, pixels, views: int, n: int, sec: Any, total, res: dict) -> torch.Tensor:
    """``total`` plus the weighted DINO loss of the student's class tokens against the EMA teacher's (each view
    against the other); updates the teacher centre; entropies go into ``res``."""
    student, teacher = state.student, state.teacher
    s = student.head(tokens[:, 0]).view(views, n, -1)
    with torch.no_grad():
        t = teacher["head"](teacher["tower"](pixel_values=pixels).last_hidden_state[:, 0])
        t = t.view(views, n, -1)
    value = dino_loss(s, t, state.center, sec.student_temp, sec.teacher_temp)
    per, marginal = entropies(t, state.center, sec.teacher_temp)
    with torch.no_grad():
        state.center.mul_(sec.center_momentum).add_(t.flatten(0, 1).mean(0), alpha=1 - sec.center_momentum)
    res.update({"dino": value, "teacher_entropy": per, "teacher_marginal_entropy": marginal})
    return total + sec.dino_weight * value


def _dense_scores(student: DinoStudent, tokens, held_t: dict, objects, sec: Any, who: str) -> dict[str, float]:
    """Held-out dense losses and accuracies (all patches, object patches) of ``who``'s tower tokens."""
    res: dict[str, float] = {}
    pred = student.dense(tokens[:, 1:])
    for k, v in dense_losses(pred, held_t, sec.object_weight).items():
        res[f"{who}_dense_{k}"] = float(v)
    cat = pred["category"].argmax(-1)
    col = pred["colour"].argmax(-1)
    res[f"{who}_category_acc"] = float((cat == held_t["category"]).float().mean())
    res[f"{who}_object_category_acc"] = float((cat == held_t["category"])[objects].float().mean())
    res[f"{who}_object_colour_acc"] = float((col == held_t["colour"])[objects].float().mean())
    return res


def _category_weights(train: dict, sec: Any) -> torch.Tensor | None:
    """The category losses' class weights (:func:`category_balance`) from the training maps' pixel counts."""
    if sec.category_balance == 0:
        return None
    counts = np.bincount(train["category"].ravel(), minlength=len(CATEGORIES) + 1)
    return category_balance(torch.from_numpy(counts), sec.category_balance)


def _objectives_total(
    state: DinoState, tokens, pixels, targets: list[dict], views: int, n: int, balance, patch: int, res: dict
) -> torch.Tensor:
    """The weighted sum of the configured objectives' losses on one step's tokens (their parts into ``res``)."""
    student, sec = state.student, state.sec
    total = tokens.new_zeros(())
    if student.dense is not None:
        total = _dense_loss(student, tokens, targets, sec, total, res, balance)
    if student.pooled is not None:
        total = _pooled_loss(student, tokens, targets, sec, total, res, balance)
    if student.instance is not None:
        total = _instance_loss(student, tokens, targets, sec, total, res, patch)
    if student.head is not None:
        total = _dino_loss(state, tokens, pixels, views, n, sec, total, res)
    return total


def dinov2_stage(cfg: PretrainConfig, out: Path) -> Stage:
    """The DINOv2 stage (module docstring)."""
    sec = cfg.dinov2
    torch.manual_seed(cfg.seed + STREAM["dinov2"])
    state = DinoState(cfg)
    student, teacher = state.student, state.teacher
    dense, dino = "dense" in sec.objectives, "dino" in sec.objectives
    pooled, instance = "pooled" in sec.objectives, "instance" in sec.objectives
    maps = dense or pooled or instance  # they read the simulator's label maps, cropped with the views
    patch = int(student.tower.config.patch_size)
    keys = ("rgb", "category", "colour", "depth") if maps else ("rgb",)
    with_instance = ("instance",) if instance else ()
    train = load_split(cfg, out, "train", keys + with_instance)
    held = load_split(cfg, out, "eval", ("rgb", "category", "colour", "depth", *with_instance), limit=cfg.eval_views)
    rgb = train["rgb"]
    views = 2 if dino else 1
    balance = _category_weights(train, sec) if maps else None

    def loss(step: int) -> dict[str, torch.Tensor | float]:
        rng = batch_rng(cfg.seed, "dinov2", step)
        idx = draw_indices(rng, len(rgb), sec.batch_size)
        xs, targets = _augmented_views(rng, train, idx, views, maps, sec, patch)
        pixels = normalise(torch.cat(xs), IMAGENET_MEAN, IMAGENET_STD)
        tokens = student.tower(pixel_values=pixels).last_hidden_state
        res: dict[str, torch.Tensor | float] = {}
        total = _objectives_total(state, tokens, pixels, targets, views, len(idx), balance, patch, res)
        res["loss"] = total
        return res

    def after_step(step: int) -> None:
        if teacher is None:
            return
        m = 1.0 - (1.0 - sec.momentum) * 0.5 * (1.0 + math.cos(math.pi * (step + 1) / sec.steps))
        with torch.no_grad():
            for mod, src in ((teacher["tower"], student.tower), (teacher["head"], student.head)):
                for pt, ps in zip(mod.parameters(), src.parameters(), strict=True):
                    pt.mul_(m).add_(ps.detach(), alpha=1.0 - m)

    held_t = patch_targets(
        torch.from_numpy(held["category"]).long(),
        torch.from_numpy(held["colour"]).long(),
        torch.from_numpy(held["depth"].astype(np.float32)),
        patch,
    )
    objects = held_t["category"] > 0

    def evaluate() -> dict[str, float]:
        res: dict[str, float] = {}
        towers = {"student": student.tower, **({"teacher": teacher["tower"]} if teacher is not None else {})}
        for who, tower in towers.items():
            toks = [
                tower(pixel_values=normalise(to_float(held["rgb"][s]), IMAGENET_MEAN, IMAGENET_STD)).last_hidden_state
                for s in _chunks(len(objects), 64)
            ]
            tokens = torch.cat(toks)
            if dense:
                res.update(_dense_scores(student, tokens, held_t, objects, sec, who))
            if pooled:
                res.update(_pooled_scores(student, tokens, held_t, who))
            if instance:
                res.update(_instance_scores(student, tokens, held, patch, who))
            if who == "teacher":
                out_t = teacher["head"](tokens[:, 0])
                per, marginal = entropies(out_t, state.center, sec.teacher_temp)
                res.update({"teacher_entropy": per, "teacher_marginal_entropy": marginal})
        return res

    def export() -> dict[str, str]:
        tower = teacher["tower"] if teacher is not None and sec.export == "teacher" else student.tower
        return {"dinov2": _save_tower(tower, out / "towers" / "dinov2")}

    extra = {
        "train_views": len(rgb),
        "eval_views": len(objects),
        "eval_object_patch_share": float(objects.float().mean()),
        "exported": sec.export if dino else "student",
    }
    return Stage("dinov2", state, student, loss, evaluate, export, after_step, extra)
