"""Tower pretraining: corpus, SigLIP, DINOv2, towers (``navlab pretrain CONFIG``; format: ``lab.pretrain``).

1. **corpus**: ``build_corpus`` renders every missing shard into ``OUT/corpus`` (resumable shard by shard).
2. **siglip**: the SigLIP-shaped vision tower, a linear image projection and a small ``SiglipTextModel`` trained
   with the sigmoid loss on (view, caption) pairs (``lab.pretrain.objectives``).
3. **dinov2**: the DINOv2-shaped tower with the configured objectives (dense label heads, DINO).
   The two training stages live in ``lab.pretrain.siglip_stage`` and ``lab.pretrain.dinov2_stage``.
4. **towers**: at the end of each training stage, ``save_pretrained`` directories ``OUT/towers/siglip``,
   ``OUT/towers/siglip_text`` (text tower + ``tokenizer.json`` + ``heads.safetensors``: the image projection,
   log-temperature and bias a retrieval probe needs) and ``OUT/towers/dinov2``.

Each training stage loads its split into memory, draws each step's batch and augmentation statelessly from
``(seed, stage, step)``, steps AdamW on a warm-up + cosine schedule and writes checkpoints
``OUT/checkpoints/{stage}/step-NNNNNNN`` (``model.safetensors``: every trained module and buffer, EMA teacher and
DINO centre included; ``trainer.pt``: optimiser and scheduler); a rerun resumes from the latest one and ends with
the same weights as a straight run. TensorBoard scalars go to ``OUT/tb`` (``{stage}/train/*``,
``{stage}/eval/*``), the final numbers to ``OUT/summary.json``.
"""

from __future__ import annotations

import json
import math
import shutil
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import torch
from torch import nn

from lab.pretrain.config import PretrainConfig

STAGES = ("corpus", "siglip", "dinov2")
STREAM = {"siglip": 1, "dinov2": 2}  # batch-draw streams and init-seed offsets of the training stages
TRAINER_STATE = "trainer.pt"
CORPUS_SPEC = "pretrain_corpus.json"  # the corpus section a corpus directory was rendered from
WEIGHTS = "model.safetensors"
HEADS_FILE = "heads.safetensors"
IMAGENET_MEAN, IMAGENET_STD = (0.485, 0.456, 0.406), (0.229, 0.224, 0.225)  # as lab.navfom.vision
SIGLIP_MEAN, SIGLIP_STD = (0.5, 0.5, 0.5), (0.5, 0.5, 0.5)


def lr_factor(step: int, warmup: int, total: int, floor: float) -> float:
    """Learning-rate multiplier: linear warm-up over ``warmup`` steps, then cosine to ``floor``."""
    if warmup and step < warmup:
        return (step + 1) / warmup
    progress = min(max(step - warmup, 0) / max(total - warmup, 1), 1.0)
    return floor + (1.0 - floor) * 0.5 * (1.0 + math.cos(math.pi * progress))


def batch_rng(seed: int, stage: str, step: int) -> np.random.Generator:
    """The generator of one step's batch and augmentation: a function of ``(seed, stage, step)`` only."""
    return np.random.default_rng([seed, STREAM[stage], step])


def draw_indices(rng: np.random.Generator, n: int, batch: int) -> np.ndarray:
    """``batch`` view indices of ``n``: distinct when ``n >= batch``, else with replacement."""
    return np.sort(rng.choice(n, batch, replace=n < batch))


def param_groups(module: nn.Module, weight_decay: float) -> list[dict[str, Any]]:
    """AdamW groups: decay on matrices, none on biases, norms, scalars and position / class vectors of rank 1."""
    decay, rest = [], []
    for p in module.parameters():
        if p.requires_grad:
            (decay if p.ndim >= 2 else rest).append(p)
    return [{"params": decay, "weight_decay": weight_decay}, {"params": rest, "weight_decay": 0.0}]


# --- corpus -------------------------------------------------------------------------------------------------------


def corpus_stage(cfg: PretrainConfig, out: Path, console: Any, quiet: bool) -> dict[str, Any]:
    """Render every missing shard (stage 1)."""
    from lab.pretrain.corpus import build_corpus, shard_specs
    from lab.progress import progress_bar

    root = out / "corpus"
    check_corpus(cfg, root)
    root.mkdir(parents=True, exist_ok=True)
    (root / CORPUS_SPEC).write_text(json.dumps(corpus_spec(cfg), indent=2) + "\n")
    specs = shard_specs(cfg.corpus)
    done = sum((root / s.name).is_file() for s in specs)
    before, t0 = done, time.perf_counter()
    info = f"{cfg.corpus.views_per_shard} views a shard"
    with progress_bar(console, quiet, field="info") as progress:
        bar = progress.add_task("corpus", total=len(specs), completed=done, info=info)
        for path in build_corpus(cfg.corpus, root, cfg.corpus.workers):
            done += 1
            progress.update(bar, completed=done, info=f"{info}, {path.name}")
    seconds = time.perf_counter() - t0
    rendered = done - before
    return {
        "dir": str(root),
        "shards": len(specs),
        "views": len(specs) * cfg.corpus.views_per_shard,
        "rendered_shards": rendered,
        "render_s": round(seconds, 2),
        "s_per_view": round(seconds / (rendered * cfg.corpus.views_per_shard), 4) if rendered else None,
    }


def corpus_spec(cfg: PretrainConfig) -> dict[str, Any]:
    """What the shards' content depends on: the corpus section without the shard counts and workers (more
    shards extend a corpus; the existing ones stay valid)."""
    return cfg.corpus.model_dump(mode="json", exclude={"train_shards", "eval_shards", "workers"})


def check_corpus(cfg: PretrainConfig, root: Path) -> None:
    """Refuse a corpus directory rendered from another corpus section (its ``pretrain_corpus.json``).

    Raises:
        lab.config.ConfigError: naming the first field that differs.
    """
    from lab.config import ConfigError

    path = root / CORPUS_SPEC
    if not path.is_file():
        return
    there, here = json.loads(path.read_text()), corpus_spec(cfg)
    fields = type(cfg.corpus).model_fields
    for key in here:
        # a field added after the corpus was rendered (closeup) reads as its default, which is what rendered it
        rendered = there.get(key, fields[key].default)
        if rendered != here[key]:
            raise ConfigError(
                f"corpus.{key}: {root} was rendered with {rendered!r}, the config says {here[key]!r} "
                "(use another out, or the same corpus section)"
            )


def load_split(cfg: PretrainConfig, out: Path, split: str, keys: tuple[str, ...], limit: int | None = None):
    """The arrays ``keys`` of every ``split`` shard of the configured corpus, concatenated; with ``limit``, that
    many views evenly spaced over the split (shards hold their kinds one after another: the first views of a
    shard are all apartments).

    Raises:
        lab.config.ConfigError: a shard is missing or was rendered with another corpus shape.
    """
    from lab.config import ConfigError
    from lab.pretrain.corpus import shard_specs

    root = out / "corpus"
    check_corpus(cfg, root)
    specs = [s for s in shard_specs(cfg.corpus) if s.split == split]
    missing = [s.name for s in specs if not (root / s.name).is_file()]
    if missing:
        raise ConfigError(f"corpus: {len(missing)} {split} shard(s) missing in {root} (run the corpus stage first)")
    per = cfg.corpus.views_per_shard
    keep = None
    if limit is not None and limit < per * len(specs):
        keep = np.unique(np.linspace(0, per * len(specs) - 1, limit).round().astype(np.int64))
    total = per * len(specs) if keep is None else len(keep)
    arrays: dict[str, Any] = {}
    filled = 0
    for i, spec in enumerate(specs):
        rows = None if keep is None else keep[(keep >= i * per) & (keep < (i + 1) * per)] - i * per
        if rows is not None and not len(rows):
            continue
        with np.load(root / spec.name, allow_pickle=False) as z:
            if len(z["caption"]) != per:
                raise ConfigError(
                    f"corpus: {spec.name} holds {len(z['caption'])} views, the config makes {per}: it was "
                    "rendered with another corpus section (use another out)"
                )
            for k in keys:
                a = z[k] if rows is None else z[k][rows]
                if a.dtype.kind == "U":  # text: widths differ between shards
                    arrays.setdefault(k, []).extend(a.tolist())
                    continue
                if k not in arrays:  # filled in place: no second copy of the split while loading
                    arrays[k] = np.empty((total, *a.shape[1:]), a.dtype)
                arrays[k][filled : filled + len(a)] = a
        filled += per if rows is None else len(rows)
    return {k: np.asarray(v, dtype=str) if isinstance(v, list) else v for k, v in arrays.items()}


# --- the shared loop ----------------------------------------------------------------------------------------------


@dataclass
class Stage:
    """What the loop needs of a training stage.

    Attributes:
        name: ``siglip`` or ``dinov2``.
        module: everything checkpointed (trained modules and state buffers).
        trainable: the module whose parameters AdamW steps.
        loss: ``step -> {"loss": tensor with graph, other scalars}``.
        evaluate: ``() -> {metric: value}`` on the evaluation views.
        export: ``() -> {tower: directory}``, writing the towers.
        after_step: called with the step after each optimiser step (EMA teacher).
    """

    name: str
    module: nn.Module
    trainable: nn.Module
    loss: Callable[[int], dict[str, torch.Tensor | float]]
    evaluate: Callable[[], dict[str, float]]
    export: Callable[[], dict[str, str]]
    after_step: Callable[[int], None] | None = None
    extra: dict[str, Any] = field(default_factory=dict)


def _ckpts(root: Path) -> list[Path]:
    return sorted(c for c in root.glob("step-*") if not c.name.endswith(".tmp") and (c / TRAINER_STATE).is_file())


def _save(root: Path, stage: Stage, opt, sched, step: int, keep: int) -> None:
    from safetensors.torch import save_model

    ckpt = root / f"step-{step:07d}"
    tmp = ckpt.with_name(ckpt.name + ".tmp")
    shutil.rmtree(tmp, ignore_errors=True)
    tmp.mkdir(parents=True)
    save_model(stage.module, str(tmp / WEIGHTS))
    torch.save({"step": step, "optimizer": opt.state_dict(), "scheduler": sched.state_dict()}, tmp / TRAINER_STATE)
    shutil.rmtree(ckpt, ignore_errors=True)
    tmp.rename(ckpt)
    for old in _ckpts(root)[:-keep]:
        shutil.rmtree(old, ignore_errors=True)


def _restore(ckpt: Path, stage: Stage, opt, sched) -> int:
    from safetensors.torch import load_model

    load_model(stage.module, str(ckpt / WEIGHTS))
    state = torch.load(ckpt / TRAINER_STATE, weights_only=False)
    opt.load_state_dict(state["optimizer"])
    sched.load_state_dict(state["scheduler"])
    return int(state["step"])


def run_stage(
    stage: Stage, sec: Any, cfg: PretrainConfig, out: Path, console: Any, quiet: bool, writer, until: int | None
) -> dict[str, Any]:
    """Train (or resume) one stage to ``sec.steps`` (or ``until``), then export its towers."""
    from lab.progress import progress_bar

    root = out / "checkpoints" / stage.name
    opt = torch.optim.AdamW(param_groups(stage.trainable, sec.weight_decay), lr=sec.lr, betas=sec.betas)
    sched = torch.optim.lr_scheduler.LambdaLR(
        opt, lambda s: lr_factor(s, sec.warmup_steps, sec.steps, sec.min_lr_ratio)
    )
    start = 0
    ckpts = _ckpts(root)
    if ckpts:
        start = _restore(ckpts[-1], stage, opt, sched)
        console.print(f"[dim]{stage.name}: resuming from {ckpts[-1]} (step {start})[/dim]")
    stop = min(until, sec.steps) if until is not None else sec.steps
    params = [p for p in stage.trainable.parameters() if p.requires_grad]
    summary: dict[str, Any] = {"steps": sec.steps, "batch_size": sec.batch_size}
    times: list[float] = []
    window: dict[str, list[float]] = {}
    with progress_bar(console, quiet, field="info") as progress:
        bar = progress.add_task(stage.name, total=sec.steps, completed=start, info="")
        for step in range(start, stop):
            t0 = time.perf_counter()
            stage.trainable.train()
            res = stage.loss(step)
            res["loss"].backward()
            grad_norm = float(nn.utils.clip_grad_norm_(params, sec.grad_clip))
            opt.step()
            sched.step()
            opt.zero_grad(set_to_none=True)
            if stage.after_step is not None:
                stage.after_step(step)
            times.append(time.perf_counter() - t0)
            done = step + 1
            vals = {k: float(v.detach()) if torch.is_tensor(v) else float(v) for k, v in res.items()}
            for k, v in vals.items():
                window.setdefault(k, []).append(v)
            if done % cfg.log_every == 0 or done == sec.steps:
                for k, v in window.items():
                    writer.add_scalar(f"{stage.name}/train/{k}", float(np.mean(v)), done)
                writer.add_scalar(f"{stage.name}/train/lr", sched.get_last_lr()[0], done)
                writer.add_scalar(f"{stage.name}/train/grad_norm", grad_norm, done)
                recent = times[-cfg.log_every :]
                writer.add_scalar(f"{stage.name}/train/step_s", sum(recent) / len(recent), done)
                summary.update({f"train_{k}": float(np.mean(v)) for k, v in window.items()})
                window = {}
            progress.update(bar, completed=done, info=f"loss {vals['loss']:.4f}")
            if done % cfg.eval_every == 0 or done == sec.steps:
                for k, v in _evaluate(stage).items():
                    writer.add_scalar(f"{stage.name}/eval/{k}", v, done)
                    summary[f"eval_{k}"] = v
            if done % cfg.ckpt_every == 0 or done in (sec.steps, stop):
                _save(root, stage, opt, sched, done, cfg.keep_checkpoints)
        writer.flush()
    steady = times[min(3, len(times) - 1) :] if times else []
    if steady:
        summary["step_s"] = float(np.median(steady))
    if stop < sec.steps:
        summary["stopped_at"] = stop
        return summary
    if start >= sec.steps:  # already finished: the numbers of the final weights
        summary.update({f"eval_{k}": v for k, v in _evaluate(stage).items()})
    summary["towers"] = stage.export()
    summary.update(stage.extra)
    return summary


def _evaluate(stage: Stage) -> dict[str, float]:
    stage.trainable.eval()
    with torch.no_grad():
        return stage.evaluate()


def _save_tower(model: Any, directory: Path) -> str:
    """``save_pretrained`` into ``directory`` atomically (temporary sibling, then rename)."""
    from transformers.utils import logging as hf_logging

    tmp = directory.with_name(directory.name + ".tmp")
    shutil.rmtree(tmp, ignore_errors=True)
    shown = hf_logging.is_progress_bar_enabled()
    hf_logging.disable_progress_bar()  # transformers' own "Writing model shards" bar
    try:
        model.save_pretrained(str(tmp))
    finally:
        if shown:
            hf_logging.enable_progress_bar()
    shutil.rmtree(directory, ignore_errors=True)
    tmp.rename(directory)
    return str(directory)


def _chunks(n: int, size: int):
    for i in range(0, n, size):
        yield slice(i, min(i + size, n))


# --- entry point --------------------------------------------------------------------------------------------------


def pretrain(cfg: PretrainConfig, quiet: bool = False, stage: str = "all", until: int | None = None) -> dict:
    """Run (or resume) the stages of ``cfg`` (module docstring); returns the summary (also ``OUT/summary.json``).

    Args:
        cfg: the run.
        quiet: no progress bars or messages.
        stage: ``corpus``, ``siglip``, ``dinov2`` or ``all`` (in that order).
        until: stop each training stage after this step (with a checkpoint) instead of its ``steps``; a later
            call resumes. The schedules are always the full run's.
    """
    from rich.console import Console
    from torch.utils.tensorboard import SummaryWriter

    from lab.pretrain.dinov2_stage import dinov2_stage
    from lab.pretrain.siglip_stage import siglip_stage

    if stage not in (*STAGES, "all"):
        raise ValueError(f"stage: expected one of {', '.join((*STAGES, 'all'))}, got {stage!r}")
    torch.set_num_threads(cfg.threads or 2)
    console = Console(quiet=quiet)
    out = Path(cfg.out)
    out.mkdir(parents=True, exist_ok=True)
    (out / "pretrain_config.json").write_text(json.dumps(cfg.model_dump(mode="json"), indent=2) + "\n")
    summary_path = out / "summary.json"
    summary: dict[str, Any] = json.loads(summary_path.read_text()) if summary_path.is_file() else {}
    summary["name"] = cfg.name
    todo = STAGES if stage == "all" else (stage,)
    if "corpus" in todo:
        summary["corpus"] = corpus_stage(cfg, out, console, quiet)
    writer = SummaryWriter(str(out / "tb"))
    try:
        for name in ("siglip", "dinov2"):
            if name in todo:
                build = siglip_stage if name == "siglip" else dinov2_stage
                res = run_stage(build(cfg, out), getattr(cfg, name), cfg, out, console, quiet, writer, until)
                if "stopped_at" not in res:  # a rerun of a finished stage keeps the training numbers it had
                    res = {k: v for k, v in {**summary.get(name, {}), **res}.items() if k != "stopped_at"}
                summary[name] = res
                summary_path.write_text(json.dumps(summary, indent=2) + "\n")
                if "towers" in summary[name]:
                    console.print(f"{name}: {', '.join(summary[name]['towers'].values())}")
    finally:
        writer.close()
    summary_path.write_text(json.dumps(summary, indent=2) + "\n")
    return summary
