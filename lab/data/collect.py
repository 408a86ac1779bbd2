"""``navlab collect CONFIG``: expert rollouts recorded into a Parquet dataset, resumable.

Each episode of each source runs the source's experiment with the expert policy and a randomised rig
(``lab.data.rigs``); a :class:`lab.data.recorder.RecordingPolicy` keeps every planning step. Episodes are
independent (their seeds derive from the source seed and index), so they run in worker processes when
``workers > 1``; the driver alone writes the shards, in episode order per source.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from lab.config import ExperimentConfig
from lab.data.config import CollectConfig, PlanNoise, SourceConfig
from lab.data.shards import DatasetWriter, EpisodeData, encode_image

_FAMILY_OF_ROBOT = {"uav": "uav", "car": "car"}  # every other body plans in the indoor family


@dataclass(frozen=True)
class EpisodeJob:
    """One rollout to do: the validated experiment (already with its rig) and where it goes."""

    key: str
    source: str
    index: int
    cfg: Any  # lab.config.ExperimentConfig
    collect: CollectConfig
    noise: PlanNoise  # the source's plan noise, else the collection's


def episode_rng(seed: int, key: str) -> np.random.Generator:
    """Generator of an episode's rig, noise and QA draws: a function of the collection seed and episode key."""
    return np.random.default_rng([seed, *key.encode()])


def source_experiment(src: SourceConfig, base_dir: Path) -> tuple[Path, ExperimentConfig]:
    """A source's experiment file (relative paths: to the collection file's directory ``base_dir``) and its
    validated config with the source's overrides and seed.

    Raises:
        ConfigError: the experiment does not validate, or its policy is not the expert.
    """
    from lab.config import ConfigError, load_experiment

    path = Path(src.experiment)
    if not path.is_absolute() and not path.is_file():
        path = base_dir / path
    try:
        exp = load_experiment(path, [*src.overrides, f"seed={src.seed}"])
    except ConfigError as exc:
        raise ConfigError(f"sources.{src.name}: {exc}") from None
    if exp.policy.type != "expert":
        raise ConfigError(f"sources.{src.name}: {path} drives policy {exp.policy.type!r}; demonstrations need expert")
    return path, exp


def plan_jobs(cfg: CollectConfig, base_dir: Path, skip: set[str]) -> list[EpisodeJob]:
    """Every episode of every source not in ``skip``, with its experiment resolved and rig drawn."""
    from lab.data.rigs import random_rig

    jobs = []
    for src in cfg.sources:
        _, exp = source_experiment(src, base_dir)
        family = _FAMILY_OF_ROBOT.get(exp.robot.type, "indoor")
        rig_spec = src.rig or cfg.rig
        for i in range(src.episodes):
            key = f"{src.name}/{i}"
            if key in skip:
                continue
            episode_cfg = exp
            if rig_spec.enabled:
                rig = random_rig(rig_spec, family, episode_rng(cfg.seed, key))
                robot = exp.robot.model_validate({**exp.robot.model_dump(), "cameras": rig})
                episode_cfg = exp.model_copy(update={"robot": robot})
            jobs.append(EpisodeJob(key, src.name, i, episode_cfg, cfg, src.noise or cfg.noise))
    return jobs


def record_seed(job: EpisodeJob) -> int:
    """The episode seed of a job (what the learner's BATS draws use)."""
    from lab.runner.episode import episode_seed

    return episode_seed(job.cfg.seed, job.index)


def _learner(cfg: CollectConfig, family, seed: int):
    """DAgger's learner policy for one episode, or None."""
    if cfg.learner.checkpoint is None:
        return None
    from lab import policies
    from lab.navfom.policy_config import NavFoMPolicyConfig

    pcfg = NavFoMPolicyConfig(checkpoint=cfg.learner.checkpoint, threads=1, stop_distance=cfg.learner.stop_distance)
    return policies.make(pcfg, family, seed)


def _labelers(cfg: CollectConfig, scene, task, policy, robot, rng: np.random.Generator) -> list:
    """Counterfactual labellers of one episode: camera-view object-goal episodes with the expert only."""
    from lab.policies.expert import ExpertPolicy

    n = cfg.counterfactual.instructions
    search = getattr(task, "search", None)
    if n <= 0 or search is None or not isinstance(policy, ExpertPolicy) or not hasattr(task, "label"):
        return []
    from lab.data.counterfactual import CounterfactualLabeler, other_labels

    labels = other_labels(scene, task.label, n, rng)
    return [CounterfactualLabeler(scene, search, policy, label, task.start, robot.rig) for label in labels]


def rollout(job: EpisodeJob) -> EpisodeData:
    """Run one recorded episode and encode its rows (runs in a worker process)."""
    from lab.data.recorder import RecordingPolicy
    from lab.runner.episode import run_episode

    holder: dict[str, RecordingPolicy] = {}
    rng = episode_rng(job.collect.seed + 1, job.key)

    def wrap(policy, *, scene, task, robot):
        learner = _learner(job.collect, robot.family, record_seed(job))
        labelers = _labelers(job.collect, scene, task, policy, robot, rng)
        holder["rec"] = RecordingPolicy(
            policy, scene, job.noise, job.collect.qa, rng, learner, job.collect.learner.probability, labelers
        )
        return holder["rec"]

    record = run_episode(job.cfg, job.index, wrap_policy=wrap)
    rec = holder["rec"].recording if "rec" in holder else None
    steps, qa = [], []
    fmt, quality = job.collect.image_format, job.collect.jpeg_quality
    # The episode itself, then each counterfactual copy: the same frames, another instruction and its labels.
    versions = [(job.key, rec.instruction if rec else "", None)]
    versions += [
        (f"{job.key}~{k + 1}", lab.instruction, lab.plans) for k, lab in enumerate(rec.labelers if rec else [])
    ]
    for s in rec.steps if rec else []:
        cams = np.asarray(s.cameras, dtype=np.float32).reshape(-1, 4)
        images = [encode_image(img, fmt, quality) for img in s.images]
        for key, instruction, plans in versions:
            plan = plans[s.step] if plans is not None else None
            steps.append(
                {
                    "episode": key,
                    "source": job.source,
                    "seed": record.seed,
                    "step": s.step,
                    "t": s.t,
                    "instruction": instruction,
                    "family": s.family,
                    "valid": list(plan.valid) if plan is not None else list(s.valid),
                    "pose": s.pose.tolist(),
                    "waypoints": np.asarray(plan.points if plan is not None else s.waypoints, np.float32)
                    .ravel()
                    .tolist(),
                    "cam_phi": cams[:, 0].tolist(),
                    "cam_height": cams[:, 1].tolist(),
                    "cam_pitch": cams[:, 2].tolist(),
                    "cam_hfov": cams[:, 3].tolist(),
                    "images": images,
                }
            )
    for p in rec.qa if rec else []:
        qa.append(
            {
                "episode": job.key,
                "kind": p.kind,
                "question": p.question,
                "answer": p.answer,
                "frames": list(p.frames),
                "camera": int(p.camera),
            }
        )
    episode = {
        "episode": job.key,
        "source": job.source,
        "seed": int(record.seed),
        "outcome": record.outcome.value,
        "steps": len(steps),
        "qa": len(qa),
    }
    return EpisodeData(episode, steps, qa)


def _results(jobs: list[EpisodeJob], workers: int) -> Iterator[EpisodeData]:
    """Rollouts in job order, on the sweep's executors (a pool of spawned workers when ``workers > 1``)."""
    from lab.sweep.executors import map_jobs

    executor = "pool" if workers > 1 else "serial"
    return map_jobs(rollout, jobs, executor, workers, ordered=True, label=lambda j: f"episode {j.key}")


def collect(cfg: CollectConfig, base_dir: str | Path = ".", quiet: bool = False) -> dict[str, Any]:
    """Roll out every missing episode of ``cfg`` into ``cfg.out``; returns counts of what is in the dataset.

    A rerun (or a run after a kill) resumes: committed episodes are skipped.
    """
    from rich.console import Console

    from lab.progress import progress_bar

    console = Console(quiet=quiet)
    meta = {
        "name": cfg.name,
        "collect": cfg.model_dump(mode="json"),
        "image_format": cfg.image_format,
        "waypoint_frame": "body frame at the observation, (8, 4) rows x, y, z, yaw [m, rad]",
    }
    writer = DatasetWriter(cfg.out, meta, cfg.shard_episodes)
    jobs = plan_jobs(cfg, Path(base_dir), writer.finished)
    if writer.finished:
        console.print(f"[dim]resuming: {len(writer.finished)} episode(s) already in {cfg.out}[/dim]")
    n_steps = n_qa = 0
    by_source: dict[str, Counter[str]] = {}
    try:
        with progress_bar(console, quiet) as progress:
            bar = progress.add_task(f"collect {cfg.name}", total=len(jobs), last="")
            for data in _results(jobs, cfg.workers):
                writer.add(data)
                n_steps += len(data.steps)
                n_qa += len(data.qa)
                by_source.setdefault(data.episode["source"], Counter())[data.episode["outcome"]] += 1
                progress.update(bar, advance=1, last=f"{data.episode['episode']}: {len(data.steps)} steps")
    finally:
        writer.flush()  # a clean stop (or Ctrl-C) commits the partial shard
    summary = {"episodes": len(writer.finished), "new_episodes": len(jobs), "new_steps": n_steps, "new_qa": n_qa}
    outcomes = dict(sum(by_source.values(), Counter()))
    summary["outcomes"] = outcomes
    summary["source_outcomes"] = {source: dict(counts) for source, counts in by_source.items()}
    console.print(
        f"{cfg.out}: {summary['episodes']} episodes ({len(jobs)} new: {n_steps} steps, {n_qa} QA pairs; "
        f"outcomes {outcomes})"
    )
    if by_source:
        console.print(outcome_table(by_source))
    return summary


def outcome_table(by_source: dict[str, dict[str, int]]) -> Any:
    """A rich table of the new episodes' outcomes per source (episodes, success %, each outcome's count): where a
    DAgger learner drove, it says which bodies and tasks it fails on, which is what the next round is chosen by."""
    from rich.table import Table

    kinds = sorted({o for counts in by_source.values() for o in counts} - {"success"})
    table = Table("source", title="new episodes by source")
    for column in ("episodes", "success", *kinds):
        table.add_column(column, justify="right")
    for source, counts in by_source.items():
        n = sum(counts.values())
        row = [str(counts.get(k, 0)) for k in kinds]
        table.add_row(source, str(n), f"{100 * counts.get('success', 0) / n:.0f} %", *row)
    return table
