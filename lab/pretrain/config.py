"""Configuration of a tower pretraining run (``navlab pretrain CONFIG``), validated like the lab's other files.

Sections: ``corpus`` (what ``lab.pretrain.corpus.build_corpus`` renders), ``siglip`` (the SigLIP-shaped vision
tower trained with the sigmoid image-text loss against a small text tower) and ``dinov2`` (the DINOv2-shaped tower
trained with dense simulator-label heads and / or DINO self-distillation). The tower shapes default to NavFoM's
``tiny`` preset, so the saved towers drop into ``dinov2_path`` / ``siglip_path`` of that preset.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Annotated, Any, Literal

from pydantic import Field, field_validator, model_validator

from lab.config.strict import Strict

Kind = Literal["apartment", "studio", "district", "road"]
Objective = Literal["dense", "pooled", "instance", "dino"]
Unit = Annotated[float, Field(ge=0, le=1)]
Positive = Annotated[float, Field(gt=0, le=100)]


def _tiny(name: str) -> dict[str, Any]:
    from lab.navfom.config import NavFoMConfig

    return dict(getattr(NavFoMConfig.preset("tiny"), name))


def default_text_tower() -> dict[str, Any]:
    """``SiglipTextConfig`` keywords of the tiny text tower (the vocabulary fields are filled from the tokenizer).

    ``max_position_embeddings`` is also the tokenizer's padded length: the longest caption the corpus writes is
    32 words plus the end token (``lab.pretrain.captions``), so 40 leaves room.
    """
    return {
        "hidden_size": 64,
        "intermediate_size": 128,
        "num_hidden_layers": 2,
        "num_attention_heads": 4,
        "max_position_embeddings": 40,
    }


class _Section(Strict):
    """Strict (lab.config.strict): unknown keys, non-finite numbers and booleans as numbers are errors."""


class CorpusSection(_Section):
    """The rendered corpus (format: ``lab.pretrain`` docstring).

    Attributes:
        seed: corpus seed (scenes, cameras, lighting, colours of every shard).
        kinds: scene kinds in every shard.
        scenes_per_kind: scenes of each kind in a shard.
        views: views rendered from each scene.
        image_size: square render side [px] (NavFoM tiny feeds 128 px to both towers).
        train_shards / eval_shards: shard counts; evaluation shards use held-out scene seeds.
        workers: rendering processes.
        closeup: share of training views framed on one object at a narrow FoV (``corpus.closeup_view``);
            evaluation shards never have them, so held-out figures stay on the rigs' own views.
    """

    seed: int = Field(0, ge=0, le=2**32 - 1)
    kinds: list[Kind] = Field(default_factory=lambda: ["apartment", "studio", "district", "road"], min_length=1)
    scenes_per_kind: int = Field(6, ge=1, le=1000)
    views: int = Field(40, ge=1, le=10_000)
    image_size: int = Field(128, ge=16, le=1024)
    train_shards: int = Field(16, ge=1, le=10_000)
    eval_shards: int = Field(1, ge=1, le=10_000)
    workers: int = Field(2, ge=1, le=256)
    closeup: float = Field(0.0, ge=0.0, le=1.0)

    @field_validator("kinds")
    @classmethod
    def _unique(cls, kinds: list[str]) -> list[str]:
        if len(set(kinds)) != len(kinds):
            raise ValueError(f"kinds: each kind once, got {kinds}")
        return kinds

    @property
    def views_per_shard(self) -> int:
        return len(self.kinds) * self.scenes_per_kind * self.views


class AugmentSection(_Section):
    """Training-time augmentation of a batch (one draw per view, stateless from the seed and the step).

    Attributes:
        crop_scale: area fraction of the random resized crop (``[1, 1]``: no crop); the crop is resized back to
            the image size. Dense label maps are cropped with the image.
        crop_ratio: aspect-ratio range of the crop (width / height).
        flip: horizontal flip with probability 0.5. Flipping swaps left and right: SigLIP's captions have their
            ``left`` / ``right`` words swapped with the image.
        brightness / contrast / saturation: jitter factors drawn from ``[1 - x, 1 + x]``.
        hue: hue rotation drawn from ``[-hue, hue]`` turns. Object colours are labels (colour heads, captions),
            so the default leaves hue alone.
    """

    crop_scale: tuple[Unit, Unit] = (0.6, 1.0)
    crop_ratio: tuple[Positive, Positive] = (3 / 4, 4 / 3)
    flip: bool = True
    brightness: float = Field(0.3, ge=0, lt=1)
    contrast: float = Field(0.3, ge=0, lt=1)
    saturation: float = Field(0.3, ge=0, lt=1)
    hue: float = Field(0.0, ge=0, le=0.5)

    @model_validator(mode="after")
    def _ranges(self) -> AugmentSection:
        if not 0 < self.crop_scale[0] <= self.crop_scale[1]:
            raise ValueError(f"crop_scale: need 0 < min <= max <= 1, got {list(self.crop_scale)}")
        if self.crop_ratio[0] > self.crop_ratio[1]:
            raise ValueError(f"crop_ratio: need min <= max, got {list(self.crop_ratio)}")
        return self


class _Optim(_Section):
    """AdamW with a linear warm-up then a cosine decay to ``min_lr_ratio * lr``.

    Attributes:
        steps: optimiser steps. batch_size: views per step.
        lr / min_lr_ratio / warmup_steps / weight_decay / betas / grad_clip: the optimiser and schedule.
    """

    steps: int = Field(1000, ge=1, le=10_000_000)
    batch_size: int = Field(64, ge=2, le=4096)
    lr: float = Field(1e-3, gt=0, le=1)
    min_lr_ratio: float = Field(0.05, ge=0, le=1)
    warmup_steps: int = Field(100, ge=0, le=10_000_000)
    weight_decay: float = Field(0.05, ge=0, le=10.0)
    betas: tuple[Annotated[float, Field(ge=0, lt=1)], Annotated[float, Field(ge=0, lt=1)]] = (0.9, 0.98)
    grad_clip: float = Field(1.0, gt=0, le=1e6)

    @model_validator(mode="after")
    def _warmup(self) -> _Optim:
        if self.warmup_steps >= self.steps and self.steps > 1:
            raise ValueError(f"warmup_steps ({self.warmup_steps}) must be < steps ({self.steps})")
        return self


class SiglipSection(_Optim):
    """The SigLIP-shaped tower: sigmoid image-text loss against a small ``SiglipTextModel`` on the captions.

    Attributes:
        tower: ``SiglipVisionConfig`` keywords (default: NavFoM tiny's ``siglip``).
        text: ``SiglipTextConfig`` keywords of the text tower; ``vocab_size`` and the special token ids come from
            the word tokenizer, ``projection_size`` is ``embed_dim``, ``max_position_embeddings`` is the padded
            caption length.
        embed_dim: width of the shared embedding (the image projection head and the text tower's head).
        init_logit_scale / init_logit_bias: the learnable log-temperature and bias (SigLIP: log 10 and -10).
        augment: image augmentation.
    """

    steps: int = Field(6000, ge=1, le=10_000_000)
    warmup_steps: int = Field(200, ge=0, le=10_000_000)
    tower: dict[str, Any] = Field(default_factory=lambda: _tiny("siglip"))
    text: dict[str, Any] = Field(default_factory=default_text_tower)
    embed_dim: int = Field(64, ge=1, le=4096)
    init_logit_scale: float = Field(math.log(10.0), ge=-10, le=10)
    init_logit_bias: float = Field(-10.0, ge=-100, le=100)
    augment: AugmentSection = Field(default_factory=lambda: AugmentSection(crop_scale=(0.8, 1.0)))

    @field_validator("text")
    @classmethod
    def _text(cls, text: dict[str, Any]) -> dict[str, Any]:
        fixed = {"vocab_size", "pad_token_id", "eos_token_id", "bos_token_id", "projection_size"}
        if fixed & set(text):
            raise ValueError(f"{', '.join(sorted(fixed & set(text)))}: set by the tokenizer / embed_dim")
        return text


class Dinov2Section(_Optim):
    """The DINOv2-shaped tower.

    Objectives (summed with their weights):

    - ``dense``: linear heads on the last-layer patch tokens against the simulator's labels on the patch grid:
      category cross-entropy (``1 + len(CATEGORIES)`` classes, structure = 0), colour cross-entropy
      (``1 + len(COLOURS)`` classes, none = 0), each the majority label of the patch's pixels, and an L1 loss on
      the patch's mean log-depth.
    - ``pooled``: linear heads on the patch tokens average-pooled over each grid of ``pooled_grids`` (what the
      policy reads): which categories are in each cell, and the category and colour of most of its object
      patches.
    - ``instance``: linear heads on each object's mask-pooled patch tokens (the mean over its patches, weighted
      by its pixels in each) predict its category and colour.
    - ``dino``: DINO self-distillation of the CLS token: student and EMA teacher see two augmented views; the
      teacher's output is centred (EMA centre) and sharpened (``teacher_temp``), the student's is cross-entropy
      to the other view's teacher output through a small projection head onto ``prototypes``.

    Attributes:
        objectives: which of ``dense`` / ``pooled`` / ``instance`` / ``dino``.
        category_weight / colour_weight / depth_weight / pooled_weight / instance_weight / dino_weight: loss
            weights.
        pooled_grids: grid sides of the ``pooled`` heads (1: the whole view; 2: NavFoM's coarse grid).
        object_weight: weight of a patch whose category / colour target is an object rather than structure in
            those cross-entropies (structure is ~95 % of the patches: with 1 the category head learns
            "structure everywhere" first).
        category_balance: power ``p`` of the per-category weights of the dense and pooled category losses,
            ``(pixels of the category / mean) ** -p`` from the training maps (0: none; 0.5: inverse square root;
            1: inverse frequency). Sofas hold over a third of the object pixels, and the tiny tower names most
            furniture "sofa", on its own training views too; 0.5 moved its answers among the furniture but not off
            "sofa" (measured, docs/navfom.md), so the default stays 0.
        prototypes / head_hidden / head_bottleneck: the DINO head (MLP -> L2-normalised bottleneck ->
            weight-normalised prototypes).
        student_temp / teacher_temp: softmax temperatures. center_momentum: EMA of the teacher centre.
        momentum: teacher EMA momentum at step 0, raised to 1 on a cosine over the run (0.99: a ~100-step
            horizon for runs of thousands of steps; DINO's 0.996 is for ~10^5).
        export: the weights saved as the tower when ``dino`` is on (DINO evaluates the teacher); the student
            without ``dino``.
        tower: ``Dinov2Config`` keywords (default: NavFoM tiny's ``dinov2``).
        augment: augmentation of each view.
    """

    steps: int = Field(3000, ge=1, le=10_000_000)
    warmup_steps: int = Field(200, ge=0, le=10_000_000)
    batch_size: int = Field(32, ge=2, le=4096)
    weight_decay: float = Field(0.04, ge=0, le=10.0)
    grad_clip: float = Field(3.0, gt=0, le=1e6)
    objectives: list[Objective] = Field(default_factory=lambda: ["dense", "pooled", "dino"], min_length=1)
    category_weight: float = Field(1.0, ge=0, le=1e3)
    colour_weight: float = Field(1.0, ge=0, le=1e3)
    depth_weight: float = Field(1.0, ge=0, le=1e3)
    pooled_weight: float = Field(1.0, ge=0, le=1e3)
    instance_weight: float = Field(1.0, ge=0, le=1e3)
    pooled_grids: list[Annotated[int, Field(ge=1, le=64)]] = Field(default_factory=lambda: [1, 2], min_length=1)
    dino_weight: float = Field(1.0, ge=0, le=1e3)
    object_weight: float = Field(5.0, gt=0, le=1e3)
    category_balance: float = Field(0.0, ge=0, le=2.0)
    prototypes: int = Field(256, ge=2, le=65536)
    head_hidden: int = Field(256, ge=1, le=8192)
    head_bottleneck: int = Field(64, ge=1, le=8192)
    student_temp: float = Field(0.1, gt=0, le=10)
    teacher_temp: float = Field(0.04, gt=0, le=10)
    center_momentum: float = Field(0.9, ge=0, lt=1)
    momentum: float = Field(0.99, ge=0, le=1)
    export: Literal["teacher", "student"] = "teacher"
    tower: dict[str, Any] = Field(default_factory=lambda: _tiny("dinov2"))
    augment: AugmentSection = Field(default_factory=lambda: AugmentSection(crop_scale=(0.5, 1.0)))

    @field_validator("objectives")
    @classmethod
    def _unique(cls, objectives: list[str]) -> list[str]:
        if len(set(objectives)) != len(objectives):
            raise ValueError(f"objectives: each objective once, got {objectives}")
        return objectives


class PretrainConfig(Strict):
    """A tower pretraining run (stages: corpus, siglip, dinov2; each resumable).

    Attributes:
        name: run name.
        out: run directory: ``corpus/``, ``checkpoints/{siglip,dinov2}/``, ``tb/``, ``towers/``, ``summary.json``.
        seed: training seed (initialisation, batch draws, augmentation); the corpus has its own.
        corpus / siglip / dinov2: the stages.
        threads: torch CPU threads (null: 2). On cores another job is using, 1 thread ran 5-14x faster than 2
            (measured: OpenMP threads waiting on each other).
        log_every / eval_every / ckpt_every: in steps; ``keep_checkpoints`` per tower.
        eval_views: views of the evaluation shards scored at each evaluation (evenly spaced over the split, so
            every kind and scene is in; unaugmented).
    """

    name: str = Field("lab-towers", min_length=1, pattern=r"^[A-Za-z0-9_.-]+$")
    out: str = "runs/pretrain/lab-towers"
    seed: int = Field(0, ge=0, le=2**32 - 1)
    corpus: CorpusSection = Field(default_factory=CorpusSection)
    siglip: SiglipSection = Field(default_factory=SiglipSection)
    dinov2: Dinov2Section = Field(default_factory=Dinov2Section)
    threads: int | None = Field(2, ge=1, le=256)
    log_every: int = Field(10, ge=1, le=10_000_000)
    eval_every: int = Field(500, ge=1, le=10_000_000)
    ckpt_every: int = Field(250, ge=1, le=10_000_000)
    keep_checkpoints: int = Field(2, ge=1, le=1000)
    eval_views: int = Field(256, ge=1, le=1_000_000)

    @model_validator(mode="after")
    def _shapes(self) -> PretrainConfig:
        size = self.corpus.image_size
        for name, tower in (("siglip", self.siglip.tower), ("dinov2", self.dinov2.tower)):
            patch = int(tower.get("patch_size", 16 if name == "siglip" else 14))
            if size % patch:
                raise ValueError(f"{name}.tower.patch_size: {patch} does not divide corpus.image_size {size}")
        if int(self.siglip.tower.get("image_size", 224)) != size:
            raise ValueError(
                f"siglip.tower.image_size: must equal corpus.image_size ({size}): SigLIP's position table is "
                f"trained at one size, got {self.siglip.tower.get('image_size', 224)}"
            )
        return self


def load_pretrain_config(path: str | Path, overrides: list[str] | tuple[str, ...] = ()) -> PretrainConfig:
    """Read and validate a pretraining file (``out`` stays as written: relative to the working directory).

    Raises:
        lab.config.ConfigError: one line naming the field and the reason.
    """
    from lab.config.loader import load_yaml_model

    return load_yaml_model(path, PretrainConfig, "pretraining", overrides)
