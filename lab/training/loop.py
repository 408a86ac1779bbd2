"""The training loop: co-training on mixed nav + QA batches, data-parallel under ``torchrun``.

One optimiser step: every process draws its own ``batch_size`` samples (a stateless draw keyed by
``(seed, step, rank)``, so a resumed run continues with exactly the batches a straight run would have seen),
builds the sequences, computes ``L = beta * L_nav + L_QA`` and back-propagates; DistributedDataParallel
averages the gradients (gloo on CPU, nccl on GPU); gradients are clipped to ``grad_clip``; AdamW steps; the
learning rate follows a linear warm-up then a cosine decay to ``min_lr_ratio * lr``. Rank 0 logs to
TensorBoard, shows the progress bar, validates, and writes checkpoints ``out/checkpoints/step-NNNNNNN``
(model + optimiser + scheduler); a rerun of the same command resumes from the latest one.
"""

from __future__ import annotations

import json
import math
import os
import shutil
import time
from pathlib import Path
from typing import Any

import numpy as np
import torch
from torch import nn

from lab.training.config import TrainConfig

TRAINER_STATE = "trainer.pt"


def lr_factor(step: int, warmup: int, total: int, floor: float) -> float:
    """Learning-rate multiplier at ``step``: linear warm-up over ``warmup`` steps, then cosine to ``floor``."""
    if warmup and step < warmup:
        return (step + 1) / warmup
    progress = min(max(step - warmup, 0) / max(total - warmup, 1), 1.0)
    return floor + (1.0 - floor) * 0.5 * (1.0 + math.cos(math.pi * progress))


def spec_tokens(spec: Any) -> int:
    """Approximate sequence length of a sample [tokens] (TVI + visual tokens; text is short)."""
    if hasattr(spec, "history"):
        return 65 * len(spec.current) + 5 * len(spec.history)
    return sum(65 if spec.kind == "image" else 5 for _ in spec.frames)


class TrainStep(nn.Module):
    """The model plus its frame features, with the loss as ``forward`` (what DDP wraps).

    Args:
        model: the NavFoM model.
        features: a :class:`lab.training.batch.FrameFeatures`.
        micro_batches: the batch is sorted by sequence length and cut into this many chunks, each padded only
            to its own longest sequence (history lengths vary ~10x, so one padded batch wastes most of its
            compute); the chunk losses are averaged weighted by their sample counts.
    """

    def __init__(self, model: nn.Module, features: Any, micro_batches: int = 1) -> None:
        super().__init__()
        self.model = model
        self.features = features
        self.micro_batches = micro_batches

    def forward(self, specs: list) -> dict[str, torch.Tensor]:
        from lab.training.batch import build_batch

        order = sorted(range(len(specs)), key=lambda i: spec_tokens(specs[i]))
        n = max(1, min(self.micro_batches, len(specs)))
        chunks = [[specs[i] for i in part] for part in np.array_split(order, n) if len(part)]
        n_nav = sum(1 for s in specs if hasattr(s, "history"))
        n_qa = len(specs) - n_nav
        nav_loss: torch.Tensor | float = 0.0
        qa_loss: torch.Tensor | float = 0.0
        for chunk in chunks:
            res = self.model.loss(build_batch(self.model, chunk, self.features))
            c_nav = sum(1 for s in chunk if hasattr(s, "history"))
            # each term averaged over its own samples, as one un-chunked batch would (up to token weighting)
            nav_loss = nav_loss + res["nav_loss"] * (c_nav / n_nav if n_nav else 0.0)
            qa_loss = qa_loss + res["qa_loss"] * ((len(chunk) - c_nav) / n_qa if n_qa else 0.0)
        loss = self.model.config.beta * nav_loss + qa_loss
        return {"loss": loss, "nav_loss": nav_loss, "qa_loss": qa_loss}


def _dist() -> tuple[int, int]:
    """(rank, world size); initialises the process group under torchrun."""
    world = int(os.environ.get("WORLD_SIZE", "1"))
    if world > 1 and not torch.distributed.is_initialized():
        backend = "nccl" if torch.cuda.is_available() else "gloo"
        torch.distributed.init_process_group(backend=backend)
    rank = torch.distributed.get_rank() if world > 1 else 0
    return rank, world


def _barrier(world: int) -> None:
    if world > 1:
        torch.distributed.barrier()


def build_model(cfg: TrainConfig):
    """The model to train: a checkpoint, or a fresh preset with the run's token budget."""
    from lab.navfom.model import NavFoM
    from lab.navfom.shipped import resolve_checkpoint

    if cfg.model.checkpoint:
        model = NavFoM.from_pretrained(resolve_checkpoint(cfg.model.checkpoint))  # a directory or a shipped name
    else:
        model = NavFoM.from_preset(cfg.model.preset, seed=cfg.model.init_seed, **cfg.model.overrides)
    model.config = model.config.model_copy(update={"budget": cfg.budget})
    return model


def param_groups(model: nn.Module, weight_decay: float) -> list[dict[str, Any]]:
    """AdamW groups: decay on matrices, none on biases, norms and single vectors (E_base, E_A)."""
    decay, no_decay = [], []
    for p in model.parameters():
        if p.requires_grad:
            (decay if p.ndim >= 2 else no_decay).append(p)
    return [{"params": decay, "weight_decay": weight_decay}, {"params": no_decay, "weight_decay": 0.0}]


def draw_batch(index, cfg: TrainConfig, step: int, rank: int, split: str = "train") -> list:
    """The samples of one process at one step (stateless: a function of seed, step and rank)."""
    rng = np.random.default_rng([cfg.seed, step, rank])
    nav, qa = index.nav[split], index.qa[split]
    n_qa = round(cfg.qa_fraction * cfg.batch_size) if qa else 0
    n_nav = cfg.batch_size - n_qa
    if cfg.sampling == "source" and nav:
        groups = index.source_groups(split)  # a source (uniformly unless weighted), then one of its samples
        if cfg.source_weights:
            w = source_draw_weights(index, cfg, split)
            picks = [groups[int(g)] for g in rng.choice(len(groups), n_nav, p=w / w.sum())]
        else:
            picks = [groups[int(g)] for g in rng.integers(0, len(groups), n_nav)]
        specs = [nav[int(g[rng.integers(0, len(g))])] for g in picks]
    else:
        specs = [nav[int(i)] for i in rng.integers(0, len(nav), n_nav)]
    specs += [qa[int(i)] for i in rng.integers(0, len(qa), n_qa)]
    return specs


def source_draw_weights(index, cfg: TrainConfig, split: str) -> np.ndarray:
    """The relative draw weight of each of ``index.source_groups(split)``: its family's ``source_weights``, 1
    for a family not named (all 1 without ``source_weights``)."""
    weights = cfg.source_weights or {}
    return np.array([weights.get(f, 1.0) for f in index.source_families(split)])


def family_shares(index, cfg: TrainConfig, split: str = "train") -> dict[str, float]:
    """The expected share of each family among a batch's navigation samples under ``cfg.sampling`` (and
    ``cfg.source_weights``), rounded to 1e-4."""
    if cfg.sampling == "source":
        families = index.source_families(split)
        w = source_draw_weights(index, cfg, split)
    else:
        families = [spec.family for spec in index.nav[split]]
        w = np.ones(len(families))
    total = w.sum() or 1.0
    shares: dict[str, float] = {}
    for f, x in zip(families, w, strict=True):
        shares[f] = shares.get(f, 0.0) + float(x) / total
    return {f: round(v, 4) for f, v in sorted(shares.items())}


def _latest(out: Path) -> Path | None:
    ckpts = sorted((out / "checkpoints").glob("step-*"))
    ckpts = [c for c in ckpts if (c / TRAINER_STATE).is_file()]
    return ckpts[-1] if ckpts else None


def _save(out: Path, model, opt, sched, step: int, keep: int) -> None:
    from lab.navfom.checkpoint import save

    ckpt = out / "checkpoints" / f"step-{step:07d}"
    tmp = ckpt.with_name(ckpt.name + ".tmp")
    shutil.rmtree(tmp, ignore_errors=True)
    save(model, tmp)
    torch.save({"step": step, "optimizer": opt.state_dict(), "scheduler": sched.state_dict()}, tmp / TRAINER_STATE)
    shutil.rmtree(ckpt, ignore_errors=True)
    tmp.rename(ckpt)
    for old in sorted((out / "checkpoints").glob("step-*"))[:-keep]:
        shutil.rmtree(old, ignore_errors=True)


def _restore(ckpt: Path, model, opt, sched) -> int:
    from safetensors.torch import load_model

    from lab.navfom.checkpoint import WEIGHTS_FILE

    load_model(model, str(ckpt / WEIGHTS_FILE))
    state = torch.load(ckpt / TRAINER_STATE, weights_only=False)
    opt.load_state_dict(state["optimizer"])
    sched.load_state_dict(state["scheduler"])
    return int(state["step"])


@torch.no_grad()
def validate(step_module: TrainStep, index, cfg: TrainConfig, max_samples: int = 64) -> dict[str, float] | None:
    """Mean losses over the first ``max_samples`` validation nav samples (and QA samples, if any)."""
    nav = index.nav["val"][:max_samples]
    qa = index.qa["val"][: max(max_samples // 8, 1)] if index.qa["val"] else []
    if not nav:
        return None
    step_module.eval()
    out = {}
    for name, specs in (("val_nav_loss", nav), ("val_qa_loss", qa)):
        if not specs:
            continue
        losses = []
        for i in range(0, len(specs), cfg.batch_size):
            chunk = specs[i : i + cfg.batch_size]
            res = step_module(chunk)
            losses.append((float(res["nav_loss" if name == "val_nav_loss" else "qa_loss"]), len(chunk)))
        out[name] = sum(v * n for v, n in losses) / sum(n for _, n in losses)
    step_module.train()
    return out


def train(cfg: TrainConfig, quiet: bool = False, until: int | None = None) -> dict[str, Any]:
    """Run (or resume) the training of ``cfg``; returns the final summary (also written to ``out/summary.json``).

    Args:
        cfg: the run.
        quiet: no progress bar or messages.
        until: stop after this step (with a checkpoint) instead of ``cfg.steps``; a later call resumes. The
            schedule is always the full run's.
    """
    from rich.console import Console

    from lab.data.features import build_cache, load_cache
    from lab.training.batch import FrameFeatures
    from lab.training.samples import SampleIndex

    rank, world = _dist()
    if cfg.threads:
        torch.set_num_threads(cfg.threads)
    console = Console(quiet=quiet or rank != 0)
    out = Path(cfg.out)
    if rank == 0:
        out.mkdir(parents=True, exist_ok=True)
        (out / "train_config.json").write_text(json.dumps(cfg.model_dump(mode="json"), indent=2) + "\n")
    model = build_model(cfg)
    model.train()
    index = SampleIndex(cfg.data, cfg.budget, model.config.eps, cfg.val_fraction, cfg.max_cameras)
    if not index.nav["train"]:
        from lab.config import ConfigError

        raise ConfigError(f"data: no navigation samples in {cfg.data} (collect some with `navlab collect`)")
    if cfg.alpha_task == "fit":  # every rank fits the same scales: the index is the same everywhere
        from lab.training.alpha import fit_alpha_task

        alpha = fit_alpha_task(((s.family, s.waypoints) for s in index.nav["train"]), model.config.alpha_task)
        model.config = model.config.model_copy(update={"alpha_task": alpha})
        console.print(f"alpha_task fitted to the data: {alpha}")
    if cfg.nav_weights is not None:  # validated by TrainConfig; the model stores them with the checkpoint
        weights = {k.value: tuple(float(x) for x in v) for k, v in cfg.nav_weights.items()}
        model.config = model.config.model_copy(update={"nav_weights": weights})
    if rank == 0:
        seeds = sorted(index.episode_seeds)
        (out / "train_seeds.json").write_text(json.dumps(seeds) + "\n")  # evaluation checks it is disjoint
    caches = None
    if cfg.feature_cache == "auto":
        if rank == 0:
            for root in cfg.data:
                build_cache(root, model, quiet=quiet)
        _barrier(world)
        fp = model.vision.encoder_fingerprint()
        caches = [load_cache(root, fp) for root in cfg.data]
    features = FrameFeatures([Path(r) for r in cfg.data], caches, model.vision)
    step_module = TrainStep(model, features, cfg.micro_batches)
    runner: nn.Module = step_module
    if world > 1:
        runner = nn.parallel.DistributedDataParallel(step_module, find_unused_parameters=True)
    opt = torch.optim.AdamW(param_groups(model, cfg.weight_decay), lr=cfg.lr, betas=cfg.betas)
    sched = torch.optim.lr_scheduler.LambdaLR(
        opt, lambda s: lr_factor(s, cfg.warmup_steps, cfg.steps, cfg.min_lr_ratio)
    )
    start = 0
    latest = _latest(out)
    if latest is not None:
        start = _restore(latest, model, opt, sched)
        console.print(f"[dim]resuming from {latest} (step {start})[/dim]")
    writer = None
    if rank == 0:
        from torch.utils.tensorboard import SummaryWriter

        writer = SummaryWriter(str(out / "tb"))
    console.print(f"{cfg.name}: {index.counts()} samples, {world} process(es), cache {'on' if caches else 'off'}")
    stop = min(until, cfg.steps) if until is not None else cfg.steps
    summary = _loop(cfg, runner, step_module, model, index, opt, sched, start, stop, rank, world, writer, console)
    if rank == 0 and stop < cfg.steps:
        writer.close()
        summary["stopped_at"] = stop
    elif rank == 0:
        final = out / "model"
        model.save_pretrained(final)
        summary.update({"model": str(final), "feature_cache": caches is not None, "processes": world})
        summary["alpha_task"] = {k: list(v) for k, v in model.config.alpha_task.items()}
        summary["nav_weights"] = {k: list(v) for k, v in model.config.nav_weights.items()}
        summary["family_shares"] = family_shares(index, cfg)
        summary.update(index.counts())
        (out / "summary.json").write_text(json.dumps(summary, indent=2) + "\n")
        writer.close()
        console.print(f"model: {final}  ({summary.get('samples_per_s', float('nan')):.1f} samples/s)")
    _barrier(world)
    return summary


def _loop(
    cfg, runner, step_module, model, index, opt, sched, start, stop, rank, world, writer, console
) -> dict[str, Any]:
    from lab.progress import progress_bar

    out = Path(cfg.out)
    summary: dict[str, Any] = {"steps": cfg.steps}
    times: list[float] = []
    with progress_bar(console, rank != 0, field="info") as progress:
        bar = progress.add_task("train", total=cfg.steps, completed=start, info="")
        for step in range(start, stop):
            t0 = time.perf_counter()
            specs = draw_batch(index, cfg, step, rank)
            with torch.autocast("cuda" if torch.cuda.is_available() else "cpu", torch.bfloat16, enabled=cfg.bf16):
                res = runner(specs)
            res["loss"].backward()
            grad_norm = float(nn.utils.clip_grad_norm_(model.parameters(), cfg.grad_clip))
            opt.step()
            sched.step()
            opt.zero_grad(set_to_none=True)
            times.append(time.perf_counter() - t0)
            done = step + 1
            if rank == 0:
                vals = {k: float(v.detach()) for k, v in res.items()}
                if done % cfg.log_every == 0 or done == cfg.steps:
                    for k, v in vals.items():
                        writer.add_scalar(f"train/{k}", v, done)
                    writer.add_scalar("train/lr", sched.get_last_lr()[0], done)
                    writer.add_scalar("train/grad_norm", grad_norm, done)
                    recent = times[-cfg.log_every :]
                    writer.add_scalar("train/samples_per_s", cfg.batch_size * world * len(recent) / sum(recent), done)
                summary.update({"loss": vals["loss"], "nav_loss": vals["nav_loss"], "qa_loss": vals["qa_loss"]})
                info = f"loss {vals['loss']:.4f} nav {vals['nav_loss']:.4f} qa {vals['qa_loss']:.3f}"
                progress.update(bar, completed=done, info=info)
            if done % cfg.val_every == 0 or done == cfg.steps:
                val = validate(step_module, index, cfg) if rank == 0 else None
                if val and rank == 0:
                    for k, v in val.items():
                        writer.add_scalar(f"val/{k}", v, done)
                    summary.update(val)
            if rank == 0 and (done % cfg.ckpt_every == 0 or done in (cfg.steps, stop)):
                _save(out, model, opt, sched, done, cfg.keep_checkpoints)
    steady = times[min(3, len(times) - 1) :] if times else []
    if steady:
        summary["samples_per_s"] = cfg.batch_size * world * len(steady) / sum(steady)
        summary["step_s"] = float(np.median(steady))
    return summary
