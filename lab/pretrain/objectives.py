"""The pretraining objectives: SigLIP's sigmoid image-text loss, dense simulator-label heads, DINO self-distillation.

SigLIP (Zhai et al. 2023): ``logits = exp(t') * img @ txt.T + b`` with a learnable log-temperature ``t'``
(init ``log 10``) and bias ``b`` (init -10), labels ``z = +1`` for matching pairs and -1 otherwise, loss
``mean -log sigmoid(z * logits)`` over all pairs. Many views share a caption ("an empty road"), so every pair
whose captions are the same string is a positive, not only the diagonal. The image embedding is the mean of
``SiglipVisionModel``'s ``last_hidden_state`` (the patch tokens NavFoM reads) through a linear projection; the
text embedding is ``SiglipTextModel``'s ``pooler_output`` (its own head); both L2-normalised.

Dense: linear heads on the DINOv2 patch tokens predict each patch's majority category and colour (cross-entropy,
0 = structure / none, object patches up-weighted) and its mean log-depth (L1). DINO (Caron et al. 2021):
cross-entropy between the student's softmax (``student_temp``) and the centred, sharpened teacher softmax
(``teacher_temp``) of the other view, through an MLP -> L2-normalised bottleneck -> weight-normalised prototype
head.

Instance: each object's patch tokens averaged over its mask (each patch weighted by its pixels of the object)
predict its category and colour (cross-entropy). The dense heads ask every patch of a uniformly coloured box what
the box is, which the patch alone cannot tell; the instance heads ask the object's patches together.

Pooled: what the policy reads is the patch tokens *average-pooled* over a coarse grid (2 x 2 for history frames),
and there an object of a few patches is diluted by the structure around it. Linear heads on the grid-pooled patch
tokens (each grid of ``pooled_grids``, 1 = the whole view) predict which categories are in each cell (binary
cross-entropy, positives up-weighted by ``object_weight``) and the category and colour covering most of the
cell's object patches (cross-entropy over the object classes, cells with objects only).
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import torch
from torch import nn
from torch.nn import functional as fn

from lab.pretrain.labels import CATEGORIES, COLOURS, MIN_PIXELS

MIN_DEPTH = 0.05  # [m] floor of the log-depth target


# --- SigLIP -------------------------------------------------------------------------------------------------------


def caption_targets(captions: Sequence[str]) -> torch.Tensor:
    """``(B, B)`` float: +1 where two captions are the same string, else -1 (the diagonal is always +1)."""
    ids: dict[str, int] = {}
    codes = torch.tensor([ids.setdefault(c, len(ids)) for c in captions])
    return (codes[:, None] == codes[None, :]).float() * 2 - 1


def sigmoid_loss(
    img: torch.Tensor, txt: torch.Tensor, log_scale: torch.Tensor, bias: torch.Tensor, targets: torch.Tensor
) -> torch.Tensor:
    """SigLIP's loss: mean over all ``(image, text)`` pairs of ``-log sigmoid(z * (exp(log_scale) img.txt + b))``.

    Args:
        img / txt: ``(B, D)`` L2-normalised embeddings.
        log_scale / bias: scalar tensors (log-temperature and bias).
        targets: ``(B, B)`` +1 / -1 (:func:`caption_targets`).
    """
    logits = log_scale.exp() * img @ txt.T + bias
    return -fn.logsigmoid(targets * logits).mean()


class SiglipHeads(nn.Module):
    """The training-only parts of the image-text objective: the image projection, log-temperature and bias."""

    def __init__(self, vision_dim: int, embed_dim: int, log_scale: float = math.log(10.0), bias: float = -10.0):
        super().__init__()
        self.image_proj = nn.Linear(vision_dim, embed_dim)
        self.logit_scale = nn.Parameter(torch.tensor(float(log_scale)))
        self.logit_bias = nn.Parameter(torch.tensor(float(bias)))


def image_embeddings(vision: nn.Module, proj: nn.Module, pixels: torch.Tensor) -> torch.Tensor:
    """L2-normalised ``proj(mean of last_hidden_state)`` of SigLIP-normalised ``(B, 3, S, S)`` pixels."""
    tokens = vision(pixel_values=pixels).last_hidden_state
    return fn.normalize(proj(tokens.mean(1)), dim=-1)


def text_embeddings(text: nn.Module, ids: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
    """L2-normalised ``pooler_output`` of ``SiglipTextModel`` on padded ids (``lab.pretrain.text``)."""
    return fn.normalize(text(input_ids=ids, attention_mask=mask).pooler_output, dim=-1)


# --- dense heads --------------------------------------------------------------------------------------------------


def majority(labels: torch.Tensor, patch: int, classes: int) -> torch.Tensor:
    """``(B, H, W)`` integer labels -> ``(B, H/patch, W/patch)`` majority label of each patch (ties: lowest)."""
    b, h, w = labels.shape
    gh, gw = h // patch, w // patch
    cell = (torch.arange(h) // patch)[:, None] * gw + (torch.arange(w) // patch)[None, :]  # (H, W)
    cell = cell[None] + (torch.arange(b) * gh * gw)[:, None, None]
    counts = torch.bincount((cell * classes + labels.long()).view(-1), minlength=b * gh * gw * classes)
    return counts.view(b, gh, gw, classes).argmax(-1)


def patch_targets(
    category: torch.Tensor, colour: torch.Tensor, depth: torch.Tensor, patch: int
) -> dict[str, torch.Tensor]:
    """Per-patch targets from ``(B, H, W)`` maps: majority ``category`` / ``colour`` (long) and mean
    ``log_depth`` (float), each ``(B, N)`` in row-major patch order (the order of the tower's patch tokens)."""
    b = category.shape[0]
    log_depth = fn.avg_pool2d(depth.float().clamp(min=MIN_DEPTH).log()[:, None], patch)[:, 0]
    return {
        "category": majority(category, patch, len(CATEGORIES) + 1).view(b, -1),
        "colour": majority(colour, patch, len(COLOURS) + 1).view(b, -1),
        "log_depth": log_depth.reshape(b, -1),
    }


class DenseHeads(nn.Module):
    """Linear per-patch heads: category (``1 + len(CATEGORIES)``), colour (``1 + len(COLOURS)``), log-depth."""

    def __init__(self, dim: int) -> None:
        super().__init__()
        self.category = nn.Linear(dim, len(CATEGORIES) + 1)
        self.colour = nn.Linear(dim, len(COLOURS) + 1)
        self.depth = nn.Linear(dim, 1)

    def forward(self, patches: torch.Tensor) -> dict[str, torch.Tensor]:
        """``(B, N, D)`` patch tokens -> logits ``(B, N, C)`` and ``log_depth`` ``(B, N)``."""
        return {
            "category": self.category(patches),
            "colour": self.colour(patches),
            "log_depth": self.depth(patches)[..., 0],
        }


def category_balance(pixel_counts: torch.Tensor, power: float) -> torch.Tensor | None:
    """Per-category weights ``(len(CATEGORIES),)`` from the training maps' pixel counts per category (index 0 =
    structure, dropped): ``(count / mean count) ** -power`` over the categories seen, scaled to a count-weighted mean
    of 1 so ``object_weight`` keeps its meaning; unseen categories get 1. None for ``power == 0`` (no balancing)."""
    if power == 0:
        return None
    counts = pixel_counts[1:].double()
    seen = counts > 0
    w = torch.ones_like(counts)
    w[seen] = (counts[seen] / counts[seen].mean()).pow(-power)
    w[seen] *= counts[seen].sum() / (w[seen] * counts[seen]).sum()
    return w.float()


def dense_losses(
    pred: dict[str, torch.Tensor],
    target: dict[str, torch.Tensor],
    object_weight: float = 1.0,
    category_weights: torch.Tensor | None = None,
) -> dict[str, torch.Tensor]:
    """Mean per-patch losses: ``category`` / ``colour`` cross-entropy, ``depth`` L1 on log-depth.

    Structure covers ~95 % of the patches of the lab's renders, so the cross-entropies weight a patch whose target
    is an object (class > 0) by ``object_weight`` (a weighted mean; 1: plain cross-entropy). ``category_weights``
    (:func:`category_balance`) further weight each object category's patches in the category loss: one category
    (sofa) holds over a third of the object patches, and the tiny tower's head names most furniture "sofa".
    """
    out = {}
    for key in ("category", "colour"):
        t = target[key].flatten()
        ce = fn.cross_entropy(pred[key].flatten(0, 1), t, reduction="none")
        w = torch.where(t > 0, object_weight, 1.0)
        if key == "category" and category_weights is not None:
            w = w * torch.cat([w.new_ones(1), category_weights.to(w)])[t]
        out[key] = (ce * w).sum() / w.sum()
    out["depth"] = fn.l1_loss(pred["log_depth"], target["log_depth"])
    return out


# --- pooled heads -------------------------------------------------------------------------------------------------


def cell_fractions(labels: torch.Tensor, classes: int, side: int, grid: int) -> torch.Tensor:
    """``(B, N)`` per-patch labels on a ``side x side`` patch grid -> ``(B, grid * grid, classes)``: the share of
    each cell's patches with each label (cells as :func:`lab.navfom.vision.VisionEncoder.grid_pool` makes them)."""
    onehot = fn.one_hot(labels.view(-1, side, side), classes).permute(0, 3, 1, 2).float()
    return fn.adaptive_avg_pool2d(onehot, grid).flatten(2).transpose(1, 2)


def grid_pool_tokens(patches: torch.Tensor, side: int, grid: int) -> torch.Tensor:
    """``(B, side * side, D)`` patch tokens -> ``(B, grid * grid, D)`` cell means (row-major, as NavFoM pools)."""
    b, _, d = patches.shape
    maps = patches.transpose(1, 2).reshape(b, d, side, side)
    return fn.adaptive_avg_pool2d(maps, grid).flatten(2).transpose(1, 2)


class PooledHeads(nn.Module):
    """Linear heads on grid-pooled patch tokens: category presence, main object category and main colour."""

    def __init__(self, dim: int) -> None:
        super().__init__()
        self.present = nn.Linear(dim, len(CATEGORIES))
        self.category = nn.Linear(dim, len(CATEGORIES))
        self.colour = nn.Linear(dim, len(COLOURS))


def pooled_losses(
    heads: PooledHeads,
    patches: torch.Tensor,
    target: dict[str, torch.Tensor],
    grids: Sequence[int],
    object_weight: float = 1.0,
    category_weights: torch.Tensor | None = None,
) -> dict[str, torch.Tensor]:
    """Mean over ``grids`` of the pooled heads' losses (module docstring) on ``(B, N, D)`` patch tokens against
    :func:`patch_targets`' per-patch ``category`` / ``colour``: keys ``present``, ``category``, ``colour``
    (``category_weights``: class weights of the main-category cross-entropy, :func:`category_balance`)."""
    side = math.isqrt(patches.shape[1])
    sums: dict[str, torch.Tensor] = {}
    for grid in grids:
        tokens = grid_pool_tokens(patches, side, grid)
        cat = cell_fractions(target["category"], len(CATEGORIES) + 1, side, grid)[..., 1:]
        col = cell_fractions(target["colour"], len(COLOURS) + 1, side, grid)[..., 1:]
        present = (cat > 0).float()
        weight = torch.where(present > 0, object_weight, 1.0)
        parts = {"present": fn.binary_cross_entropy_with_logits(heads.present(tokens), present, weight=weight)}
        has = cat.sum(-1) > 0
        for key, head, frac in (("category", heads.category, cat), ("colour", heads.colour, col)):
            rows = has & (frac.sum(-1) > 0)
            logits = head(tokens)[rows]
            cw = category_weights.to(logits) if key == "category" and category_weights is not None else None
            parts[key] = (
                fn.cross_entropy(logits, frac[rows].argmax(-1), weight=cw) if len(logits) else logits.sum() * 0.0
            )
        for key, value in parts.items():
            sums[key] = sums.get(key, 0.0) + value / len(grids)
    return sums


# --- instance heads -----------------------------------------------------------------------------------------------


class InstanceHeads(nn.Module):
    """Linear heads on each object's mask-pooled patch tokens: its category and its colour."""

    def __init__(self, dim: int) -> None:
        super().__init__()
        self.category = nn.Linear(dim, len(CATEGORIES))
        self.colour = nn.Linear(dim, len(COLOURS))


def instance_tokens(
    patches: torch.Tensor,
    instance: torch.Tensor,
    category: torch.Tensor,
    colour: torch.Tensor,
    patch: int,
    min_pixels: int = MIN_PIXELS,
) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
    """Each object's mean patch token, weighted by how many of the patch's pixels it covers, and its labels.

    Args:
        patches: ``(B, N, D)`` patch tokens of ``(B, H, W)`` maps (``N = (H / patch) * (W / patch)``).
        instance / category / colour: ``(B, H, W)`` integer maps (instance 0 = structure; colour 0 = none).
        min_pixels: objects covering fewer pixels are left out (default: the labels' ``MIN_PIXELS``).

    Returns:
        ``tokens (K, D)``, ``category (K,)`` (index into ``CATEGORIES``), ``colour (K,)`` (index into ``COLOURS``,
        -1 for none) of the K objects kept, in view order then instance order.
    """
    b, h, w = instance.shape
    gw = w // patch
    n = patches.shape[1]
    cell = ((torch.arange(h) // patch)[:, None] * gw + (torch.arange(w) // patch)[None, :]).view(1, -1)
    inst = instance.long().view(b, -1)
    m = int(inst.max()) + 1 if inst.numel() else 1
    view = torch.arange(b)[:, None]
    counts = torch.bincount(((view * n + cell) * m + inst).view(-1), minlength=b * n * m).view(b, n, m)[..., 1:]
    pixels = counts.sum(1)  # (B, M - 1)
    keep = pixels >= min_pixels
    pooled = torch.einsum("bnm,bnd->bmd", counts.to(patches.dtype), patches) / pixels.clamp(min=1)[..., None]

    def label(maps: torch.Tensor, classes: int) -> tuple[torch.Tensor, torch.Tensor]:
        idx = (view * m + inst) * classes + maps.long().view(b, -1)
        votes = torch.bincount(idx.view(-1), minlength=b * m * classes).view(b, m, classes)[:, 1:]
        return votes[..., 1:].argmax(-1), votes[..., 1:].sum(-1) * 2 > votes.sum(-1)  # class, mostly labelled

    cat, has_cat = label(category, len(CATEGORIES) + 1)
    col, has_col = label(colour, len(COLOURS) + 1)
    keep = keep & has_cat  # an object of an unknown category (structure) is not a target
    return pooled[keep], cat[keep], torch.where(has_col, col, -1)[keep]


def instance_losses(
    heads: InstanceHeads, tokens: torch.Tensor, category: torch.Tensor, colour: torch.Tensor
) -> dict[str, torch.Tensor]:
    """Cross-entropies of the instance heads on :func:`instance_tokens`' output: keys ``category``, ``colour``
    (objects without a colour left out of that one); zero (with gradient) when there is no object."""
    zero = tokens.sum() * 0.0
    out = {"category": fn.cross_entropy(heads.category(tokens), category) if len(tokens) else zero}
    has = colour >= 0
    out["colour"] = fn.cross_entropy(heads.colour(tokens[has]), colour[has]) if bool(has.any()) else zero
    return out


# --- DINO ---------------------------------------------------------------------------------------------------------


class DinoHead(nn.Module):
    """DINO's projection head: 3-layer MLP -> L2-normalised bottleneck -> cosine to ``prototypes`` (the
    weight-normalised last layer with its gain fixed at 1)."""

    def __init__(self, dim: int, hidden: int, bottleneck: int, prototypes: int) -> None:
        super().__init__()
        self.mlp = nn.Sequential(
            nn.Linear(dim, hidden), nn.GELU(), nn.Linear(hidden, hidden), nn.GELU(), nn.Linear(hidden, bottleneck)
        )
        self.prototypes = nn.Parameter(torch.randn(prototypes, bottleneck) * 0.02)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return fn.normalize(self.mlp(x), dim=-1) @ fn.normalize(self.prototypes, dim=-1).T


def dino_loss(
    student: torch.Tensor, teacher: torch.Tensor, center: torch.Tensor, student_temp: float, teacher_temp: float
) -> torch.Tensor:
    """Cross-entropy of every student view to every other view's teacher distribution, averaged.

    Args:
        student / teacher: ``(V, B, K)`` head outputs of ``V`` views (teacher: no gradient).
        center: ``(K,)`` running mean of the teacher's outputs (subtracted before sharpening).
    """
    t = fn.softmax((teacher.detach() - center) / teacher_temp, dim=-1)
    s = fn.log_softmax(student / student_temp, dim=-1)
    terms = [-(t[i] * s[j]).sum(-1).mean() for i in range(len(t)) for j in range(len(s)) if i != j]
    return torch.stack(terms).mean()


def entropies(teacher: torch.Tensor, center: torch.Tensor, teacher_temp: float) -> tuple[float, float]:
    """Collapse monitors of teacher outputs ``(..., K)``: the mean per-sample entropy (-> 0 when sharp; log K
    when uniform) and the entropy of the batch-mean distribution (-> 0 when every sample picks one prototype)."""
    p = fn.softmax((teacher - center) / teacher_temp, dim=-1).flatten(0, -2)
    per = -(p * p.clamp_min(1e-12).log()).sum(-1).mean()
    m = p.mean(0)
    return float(per), float(-(m * m.clamp_min(1e-12).log()).sum())
