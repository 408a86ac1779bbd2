"""Linear probes and caption retrieval: what the vision towers' features, as NavFoM sees them, know about a view.

**Features.** A probe reads exactly what the policy reads: :meth:`lab.navfom.vision.VisionEncoder.pooled_features`
(resize to the config's ``image_size``, each tower's own normalisation, patch grids resampled to ``patch_grid``,
DINOv2 and SigLIP channels concatenated), taking the coarse ``coarse_grid x coarse_grid`` grid flattened row-major,
token by token: 4 x (64 + 64) = 512 dims for the tiny shapes. Per-tower features are the same tokens restricted to
one tower's channels (4 x 64 = 256 dims each).

**Probes.** Multinomial logistic regression (one linear layer, cross-entropy), trained full batch with L-BFGS
(float64, one torch thread) on standardised features (the training probe views' mean and std). The L2 weight
decay is chosen from ``WEIGHT_DECAYS`` (strongest first, each fit warm-started from the last) by accuracy on a
validation split of the *training* probe data (20 % of the scenes held out whole when there are at least two; else
random views), then the probe is refitted on all the training probe data and scored once on the eval shards
(held-out scenes). Tasks (labels from :func:`lab.pretrain.labels.shard_labels`, views where a label is -1 are
left out of that task):

- ``main_category``: the category covering the most pixels, accuracy over ``CATEGORIES``;
- ``present``: which categories are in view (>= ``MIN_PIXELS`` pixels), one binary logistic output per category,
  reported as the *mean per-category balanced accuracy* ((TPR + TNR) / 2, chance 0.5) over the categories with
  both positive and negative eval views; every view counts;
- ``nearest_colour`` / ``nearest_side``: colour and image third of the nearest object in view;
- ``depth_bin``: the bin of the view's median depth (``DEPTH_BINS``), every view counts.

The same views, labels and probe settings are used for random and pretrained towers: "random" is
``NavFoMConfig.preset('tiny')`` with the towers drawn after ``torch.manual_seed(0)`` (:func:`build_vision`), as
``NavFoM.from_preset`` seeds its random init; "pretrained" is the same preset with ``dinov2_path`` /
``siglip_path``.

**Retrieval.** Image-to-caption top-1 for the SigLIP tower with the text tower trained against it: the candidates
are the *distinct* captions of the eval views; an image scores 1 when its own caption string scores highest.
Any :class:`RetrievalModel` plugs in; :func:`load_retrieval` reads the ``towers/siglip_text`` layout
(:class:`SiglipRetrieval`). Without a text tower the baseline is chance, 1 / number of distinct captions.
"""

from __future__ import annotations

import math
import time
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import torch
from torch import nn

from lab.pretrain.features import (
    Log,
    _quiet,
    build_vision,
    has_towers,
    tiny_config,
    tower_feature_sets,
)
from lab.pretrain.labels import CATEGORIES, COLOURS, DEPTH_BINS, SIDES
from lab.pretrain.probe_views import (
    ProbeViews,
)
from lab.pretrain.retrieval import (
    RetrievalModel,
    caption_retrieval,
    has_text_tower,
    load_retrieval,
)

WEIGHT_DECAYS: tuple[float, ...] = (1e-5, 1e-4, 1e-3, 1e-2, 1e-1, 1.0)


@contextmanager
def torch_threads(n: int | None) -> Iterator[None]:
    """Run with ``n`` torch intra-op threads (None: leave the setting), restoring the old count after. The probes
    are small problems: on the lab's shared 2-core machines one thread fitted them 5-15x faster than two, and
    ran the tiny towers 4x faster (OpenMP threads spin against the other jobs)."""
    if n is None:
        yield
        return
    old = torch.get_num_threads()
    torch.set_num_threads(n)
    try:
        yield
    finally:
        torch.set_num_threads(old)


# ---------------------------------------------------------------------------------------------------------------
# Probes


@dataclass(frozen=True)
class ProbeTask:
    """One probe: ``label`` is a key of :func:`shard_labels`; ``multilabel`` tasks read a ``(N, K)`` 0/1 array."""

    name: str
    title: str
    num_classes: int
    multilabel: bool = False
    short: str = ""

    @property
    def metric(self) -> str:
        return "mean balanced accuracy" if self.multilabel else "accuracy"


TASKS: tuple[ProbeTask, ...] = (
    ProbeTask("main_category", "main category in view", len(CATEGORIES), short="main category"),
    ProbeTask("present", "categories present (mean balanced acc.)", len(CATEGORIES), multilabel=True, short="present*"),
    ProbeTask("nearest_colour", "colour of the nearest object", len(COLOURS), short="nearest colour"),
    ProbeTask("nearest_side", "side of the nearest object", len(SIDES), short="nearest side"),
    ProbeTask("depth_bin", "median depth bin", len(DEPTH_BINS) + 1, short="depth bin"),
)


def task_rows(task: ProbeTask, labels: dict[str, np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
    """Indices of the views ``task`` uses and their targets (class indices, or ``(n, K)`` 0/1 for multilabel)."""
    y = labels[task.name]
    if task.multilabel:
        return np.arange(len(y)), y.astype(np.int64)
    keep = np.nonzero(y >= 0)[0]
    return keep, y[keep].astype(np.int64)


@dataclass
class LinearProbe:
    """A fitted linear probe: standardisation, then ``x @ weight + bias``."""

    mean: np.ndarray
    std: np.ndarray
    weight: np.ndarray  # (D, K)
    bias: np.ndarray  # (K,)
    multilabel: bool
    weight_decay: float

    def logits(self, x: np.ndarray) -> np.ndarray:
        return ((np.asarray(x, np.float64) - self.mean) / self.std) @ self.weight + self.bias

    def predict(self, x: np.ndarray) -> np.ndarray:
        """Class indices ``(N,)``, or 0/1 ``(N, K)`` for a multilabel probe."""
        z = self.logits(x)
        return (z > 0).astype(np.int64) if self.multilabel else z.argmax(1)


def balanced_accuracy(pred: np.ndarray, y: np.ndarray) -> float:
    """Mean over the columns with both classes in ``y`` of ``(TPR + TNR) / 2``; nan when there is none."""
    pos, neg = y == 1, y == 0
    ok = pos.any(0) & neg.any(0)
    if not ok.any():
        return math.nan
    tpr = ((pred == 1) & pos).sum(0)[ok] / pos.sum(0)[ok]
    tnr = ((pred == 0) & neg).sum(0)[ok] / neg.sum(0)[ok]
    return float(np.mean((tpr + tnr) / 2))


def score(pred: np.ndarray, y: np.ndarray, multilabel: bool) -> float:
    """Accuracy, or mean balanced accuracy for multilabel targets; nan for no views."""
    if len(y) == 0:
        return math.nan
    return balanced_accuracy(pred, y) if multilabel else float(np.mean(pred == y))


def _lbfgs(
    x: torch.Tensor, y: torch.Tensor, k: int, multilabel: bool, wd: float, max_iter: int, init: nn.Linear | None
) -> nn.Linear:
    layer = nn.Linear(x.shape[1], k, dtype=x.dtype)
    with torch.no_grad():
        if init is None:
            layer.weight.zero_()
            layer.bias.zero_()
        else:  # warm start (the weight-decay path)
            layer.weight.copy_(init.weight)
            layer.bias.copy_(init.bias)
    opt = torch.optim.LBFGS(
        layer.parameters(),
        lr=1.0,
        max_iter=max_iter,
        history_size=20,
        tolerance_grad=1e-5,
        tolerance_change=1e-9,
        line_search_fn="strong_wolfe",
    )
    loss_fn = nn.BCEWithLogitsLoss() if multilabel else nn.CrossEntropyLoss()
    target = y.to(x.dtype) if multilabel else y

    def closure() -> torch.Tensor:
        opt.zero_grad()
        loss = loss_fn(layer(x), target) + 0.5 * wd * layer.weight.pow(2).sum()
        loss.backward()
        return loss

    opt.step(closure)
    return layer


def _standardise(x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    if not len(x):
        return np.zeros(x.shape[1]), np.ones(x.shape[1])
    return x.mean(0, dtype=np.float64), np.maximum(x.std(0, dtype=np.float64), 1e-6)


def validation_split(n: int, groups: np.ndarray | None, fraction: float, seed: int) -> np.ndarray:
    """A boolean validation mask over ``n`` views: whole groups (scenes) when there are at least two, else
    random views; at least one view on each side when ``n >= 2``."""
    rng = np.random.default_rng(seed)
    if groups is not None and len(np.unique(groups)) >= 2:
        uniq = np.unique(groups)
        n_val = min(max(1, round(fraction * len(uniq))), len(uniq) - 1)
        return np.isin(groups, rng.choice(uniq, n_val, replace=False))
    mask = np.zeros(n, bool)
    if n >= 2:
        mask[rng.choice(n, min(max(1, round(fraction * n)), n - 1), replace=False)] = True
    return mask


def fit_probe(
    x: np.ndarray,
    y: np.ndarray,
    num_classes: int,
    *,
    multilabel: bool = False,
    groups: np.ndarray | None = None,
    weight_decays: Sequence[float] = WEIGHT_DECAYS,
    val_fraction: float = 0.2,
    seed: int = 0,
    max_iter: int = 200,
    threads: int | None = 1,
) -> LinearProbe:
    """A linear probe of ``y`` on ``x`` (module docstring): weight decay chosen on a validation split of these
    training views (``groups``: scene ids, held out whole), then refitted on all of them.

    Args:
        x: ``(N, D)`` features.
        y: ``(N,)`` class indices in ``[0, num_classes)``, or ``(N, num_classes)`` 0/1 when ``multilabel``.
        num_classes: K outputs (classes absent from ``y`` are never predicted, but the head keeps them).
        threads: torch threads while fitting (:func:`torch_threads`; one is fastest for problems this small).
    """
    with torch_threads(threads):
        return _fit_probe(x, y, num_classes, multilabel, groups, weight_decays, val_fraction, seed, max_iter)


def _fit_probe(
    x: np.ndarray,
    y: np.ndarray,
    num_classes: int,
    multilabel: bool,
    groups: np.ndarray | None,
    weight_decays: Sequence[float],
    val_fraction: float,
    seed: int,
    max_iter: int,
) -> LinearProbe:
    x = np.asarray(x, np.float64)
    y = np.asarray(y, np.int64)
    mean, std = _standardise(x)
    xs = torch.as_tensor((x - mean) / std, dtype=torch.float64)
    yt = torch.as_tensor(y)
    wds = sorted(weight_decays, reverse=True)  # strongest first: a tie keeps the more regularised probe
    best_wd, init = wds[0], None
    val = validation_split(len(x), groups, val_fraction, seed)
    if len(wds) > 1 and val.any() and (~val).any():
        tr, va = torch.as_tensor(~val), torch.as_tensor(val)
        best, prev = -math.inf, None
        for wd in wds:  # the regularisation path, each fit warm-started from the last
            prev = _lbfgs(xs[tr], yt[tr], num_classes, multilabel, wd, max_iter, prev)
            with torch.no_grad():
                z = prev(xs[va]).numpy()
            acc = score((z > 0).astype(np.int64) if multilabel else z.argmax(1), y[val], multilabel)
            acc = -1.0 if math.isnan(acc) else acc
            if acc > best + 1e-9:
                best, best_wd, init = acc, wd, prev
    layer = _lbfgs(xs, yt, num_classes, multilabel, best_wd, max_iter, init)
    weight, bias = layer.weight.detach().numpy().T.copy(), layer.bias.detach().numpy().copy()
    return LinearProbe(mean, std, weight, bias, multilabel, best_wd)


def majority_score(task: ProbeTask, y_train: np.ndarray, y_eval: np.ndarray) -> float:
    """What a constant guess scores: the most frequent training class (multilabel: 0.5, the balanced-accuracy
    chance level)."""
    if len(y_eval) == 0:
        return math.nan
    if task.multilabel:
        return 0.5
    guess = int(np.bincount(y_train, minlength=task.num_classes).argmax()) if len(y_train) else 0
    return float(np.mean(y_eval == guess))


def run_probes(
    train_features: dict[str, np.ndarray],
    train_labels: dict[str, np.ndarray],
    eval_features: dict[str, np.ndarray],
    eval_labels: dict[str, np.ndarray],
    *,
    groups: np.ndarray | None = None,
    tasks: Sequence[ProbeTask] = TASKS,
    seed: int = 0,
    log: Log = _quiet,
    **fit_kwargs: Any,
) -> dict[str, dict[str, Any]]:
    """Fit and score every task on every feature set (same views, same settings for each).

    Returns:
        ``{task: {"n_train", "n_eval", "majority", "accuracy": {set: float}, "weight_decay": {set: float}}}``
        (accuracy nan where a task has no training or no eval views).
    """
    out: dict[str, dict[str, Any]] = {}
    for task in tasks:
        i_tr, y_tr = task_rows(task, train_labels)
        i_ev, y_ev = task_rows(task, eval_labels)
        row: dict[str, Any] = {
            "n_train": len(i_tr),
            "n_eval": len(i_ev),
            "majority": majority_score(task, y_tr, y_ev),
            "accuracy": {},
            "weight_decay": {},
        }
        for name, feats in train_features.items():
            if len(i_tr) == 0 or len(i_ev) == 0:
                row["accuracy"][name], row["weight_decay"][name] = math.nan, math.nan
                continue
            g = groups[i_tr] if groups is not None else None
            probe = fit_probe(
                feats[i_tr], y_tr, task.num_classes, multilabel=task.multilabel, groups=g, seed=seed, **fit_kwargs
            )
            row["accuracy"][name] = score(probe.predict(eval_features[name][i_ev]), y_ev, task.multilabel)
            row["weight_decay"][name] = probe.weight_decay
        log(f"  {task.name}: " + ", ".join(f"{k} {v:.3f}" for k, v in row["accuracy"].items()))
        out[task.name] = row
    return out


# ---------------------------------------------------------------------------------------------------------------
# The whole evaluation


def evaluate(
    train: ProbeViews,
    held_out: ProbeViews,
    towers: str | Path | None = None,
    *,
    text_dir: str | Path | None = None,
    retrieval: RetrievalModel | None = None,
    batch_size: int = 64,
    seed: int = 0,
    threads: int | None = 1,
    log: Log = _quiet,
    grid: int | None = None,
    **fit_kwargs: Any,
) -> dict[str, Any]:
    """Probe random towers and, when ``towers`` holds them, pretrained ones on the same views; caption retrieval
    with ``retrieval`` or the text tower of ``text_dir`` (default ``towers/siglip_text``). ``fit_kwargs`` go to
    :func:`fit_probe` (``weight_decays``, ``max_iter``, ...); ``threads``: torch threads while it runs
    (:func:`torch_threads`); ``grid``: probe a ``grid x grid`` pooling of the towers' patch features instead of
    the coarse grid (:func:`lab.pretrain.features.coarse_features`).

    Returns:
        ``{"n_train", "n_eval", "random": run_probes(...), "pretrained": run_probes(...) | None,
        "retrieval": {"top1": float | None, "chance", "n_images", "n_captions"}, "seconds": {...}}``.
    """
    with torch_threads(threads):
        out: dict[str, Any] = {"n_train": len(train), "n_eval": len(held_out), "seconds": {}}
        setups: list[tuple[str, str | Path | None]] = [("random", None)]
        if has_towers(towers):
            setups.append(("pretrained", towers))
        else:
            out["pretrained"] = None
        for name, root in setups:
            t0 = time.perf_counter()
            log(f"{name} towers: features of {len(train)} train + {len(held_out)} eval views")
            encoder = build_vision(tiny_config(root))
            f_tr = tower_feature_sets(encoder, train.rgb, batch_size, log, grid)
            f_ev = tower_feature_sets(encoder, held_out.rgb, batch_size, log, grid)
            del encoder
            t1 = time.perf_counter()
            log(f"{name} towers: probes")
            out[name] = run_probes(
                f_tr, train.labels, f_ev, held_out.labels, groups=train.scene, seed=seed, log=log, **fit_kwargs
            )
            out["seconds"][name] = {"features": t1 - t0, "probes": time.perf_counter() - t1}
        distinct = len(np.unique(held_out.caption))
        rec: dict[str, Any] = {"top1": None, "chance": 1.0 / max(distinct, 1), "n_images": len(held_out)}
        rec["n_captions"] = distinct
        if retrieval is None and towers is not None:
            text_dir = text_dir if text_dir is not None else Path(towers) / "siglip_text"
            if has_text_tower(text_dir) and has_towers(towers):
                retrieval = load_retrieval(text_dir, Path(towers) / "siglip")
        if retrieval is not None and len(held_out):
            t0 = time.perf_counter()
            log(f"caption retrieval: {len(held_out)} images x {distinct} distinct captions")
            rec.update(caption_retrieval(retrieval, held_out.rgb, list(held_out.caption)))
            out["seconds"]["retrieval"] = time.perf_counter() - t0
        out["retrieval"] = rec
        return out
