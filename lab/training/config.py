"""Configuration of a NavFoM training run (``navlab train CONFIG``), validated like experiments."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Any, Literal

from pydantic import Field, model_validator

from lab.config.strict import Strict
from lab.types import Family

NavWeight = Annotated[float, Field(ge=0, le=1000)]  # weight of one dim's squared error in the navigation loss
SourceWeight = Annotated[float, Field(gt=0, le=1000)]  # relative draw weight of a source under ``sampling: source``


class _Section(Strict):
    """Strict (lab.config.strict): unknown keys, non-finite numbers and booleans as numbers are errors."""


class ModelSection(_Section):
    """The model to train.

    Attributes:
        preset: architecture of a fresh model (``tiny`` on CPU; ``paper`` with local ``*_path`` weights).
        init_seed: weight-initialisation seed of a fresh model (also fixes the frozen random towers of ``tiny``).
        checkpoint: start from this NavFoM checkpoint directory or shipped name instead (fine-tuning).
        overrides: top-level NavFoMConfig fields replacing the preset's (e.g. ``llm_path``).
    """

    preset: Literal["tiny", "paper"] = "tiny"
    init_seed: int = Field(0, ge=0, le=2**32 - 1)
    checkpoint: str | None = None
    overrides: dict[str, Any] = Field(default_factory=dict)


class TrainConfig(_Section):
    """A training run.

    Attributes:
        name: run name.
        data: dataset directories made by ``navlab collect`` (relative paths: to the config file).
        out: run directory: checkpoints, TensorBoard logs, the final model.
        seed: sampling seed (batches, QA mix).
        steps: optimiser steps.
        batch_size: samples per step and process (nav + QA).
        micro_batches: length-sorted chunks a batch is computed in (less padding; same gradient up to the
            weighting of chunks by sample count).
        qa_fraction: share of QA samples in each batch (when the data has QA pairs).
        lr / min_lr_ratio: peak learning rate and the cosine floor as a fraction of it.
        warmup_steps: linear warm-up from 0.
        weight_decay / betas: AdamW's.
        grad_clip: max global gradient norm.
        budget: BATS token budget of the training sequences (stored in the checkpoint; the policy uses it).
        max_cameras: per episode keep the front camera and a random subset of the others, at most this many
            (null: all); fewer tokens per sample, see lab.training.samples.
        sampling: how navigation samples are drawn: ``step`` uniformly over every step of every episode (a
            source of long episodes weighs more), ``source`` a source (dataset and source name) uniformly, then a
            step of it uniformly, so every body x task of a mixture weighs the same.
        source_weights: with ``sampling: source``, per-family draw weights of a source (unnamed families 1), e.g.
            ``{car: 4}`` draws each car source four times as often as any other source (null: all equal).
        alpha_task: the planning head's per-family scales: ``model`` keeps the model's (the paper's table for a
            fresh preset, the checkpoint's when fine-tuning); ``fit`` sets them to the 99th percentile of each
            waypoint dimension's magnitude in the training split, the paper's rule applied to this data (see
            lab.training.alpha). The scales are stored in the checkpoint and the policy uses them.
        nav_weights: per-family weights ``(x, y, z, yaw)`` of each dim's normalised squared error in the
            navigation loss, e.g. ``{car: [1, 10, 1, 10]}`` where the car's lateral and yaw targets are small in
            the head's units (null: keep the model's, all 1 for a fresh preset). Stored in the checkpoint.
        feature_cache: ``auto`` builds / uses the cache; ``off`` encodes images every step (slow path).
        val_fraction: share of episodes held out for the validation loss (by a hash of the episode key).
        log_every / val_every / ckpt_every: in steps. keep_checkpoints: how many step checkpoints to keep.
        threads: torch CPU threads per process (null: torch's default).
        bf16: autocast to bfloat16 (GPU; on CPU it is slower).
    """

    name: str = Field("navfom", min_length=1, pattern=r"^[A-Za-z0-9_.-]+$")
    data: list[str] = Field(..., min_length=1)
    out: str = "runs/train/navfom"
    model: ModelSection = Field(default_factory=ModelSection)
    seed: int = Field(0, ge=0, le=2**32 - 1)
    steps: int = Field(1000, ge=1, le=10_000_000)
    batch_size: int = Field(16, ge=1, le=4096)
    micro_batches: int = Field(4, ge=1, le=64)
    qa_fraction: float = Field(0.125, ge=0, lt=1)
    lr: float = Field(5e-4, gt=0, le=1)
    min_lr_ratio: float = Field(0.1, ge=0, le=1)
    warmup_steps: int = Field(100, ge=0, le=10_000_000)
    weight_decay: float = Field(0.01, ge=0, le=10.0)
    betas: tuple[Annotated[float, Field(ge=0, lt=1)], Annotated[float, Field(ge=0, lt=1)]] = (0.9, 0.95)
    grad_clip: float = Field(1.0, gt=0, le=1e6)
    budget: int = Field(1024, ge=66, le=1_000_000)
    max_cameras: int | None = Field(None, ge=1, le=8)
    sampling: Literal["step", "source"] = "step"
    source_weights: dict[Family, SourceWeight] | None = None
    alpha_task: Literal["model", "fit"] = "model"
    nav_weights: dict[Family, tuple[NavWeight, NavWeight, NavWeight, NavWeight]] | None = None
    feature_cache: Literal["auto", "off"] = "auto"
    val_fraction: float = Field(0.05, ge=0, lt=1)
    log_every: int = Field(10, ge=1, le=10_000_000)
    val_every: int = Field(250, ge=1, le=10_000_000)
    ckpt_every: int = Field(250, ge=1, le=10_000_000)
    keep_checkpoints: int = Field(2, ge=1, le=1000)
    threads: int | None = Field(None, ge=1, le=256)
    bf16: bool = False

    @model_validator(mode="after")
    def _warmup(self) -> TrainConfig:
        if self.warmup_steps >= self.steps and self.steps > 1:
            raise ValueError(f"warmup_steps ({self.warmup_steps}) must be < steps ({self.steps})")
        if self.source_weights and self.sampling != "source":
            raise ValueError("source_weights needs sampling: source")
        return self


def load_train_config(path: str | Path, overrides: list[str] | tuple[str, ...] = ()) -> TrainConfig:
    """Read and validate a training file; relative ``data`` / ``out`` paths stay as written (cwd-relative),
    except ``data`` entries that only exist next to the file.

    Raises:
        lab.config.ConfigError: one line naming the field and the reason.
    """
    from lab.config.loader import load_yaml_model

    cfg = load_yaml_model(path, TrainConfig, "training", overrides)
    base = Path(path).parent
    data = [d if Path(d).exists() or not (base / d).exists() else str(base / d) for d in cfg.data]
    return cfg.model_copy(update={"data": data})
