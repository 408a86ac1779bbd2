"""``navlab validate FILE``: every file the lab reads, checked without running anything.

The kind of a file is told by its top-level keys: ``study:`` a study, ``sweep:`` a sweep, ``sources:`` a
collection, ``tasks:`` an evaluation, ``data:`` a training run, ``corpus:`` a tower pretraining, anything else an
experiment. Each kind is
validated exactly as the command that runs it validates it, down to the experiments it names (a collection's
sources, an evaluation's policy x rig cells, a study's cells), so a file that validates does not fail on a
config error later.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from lab.config.loader import ConfigError, clip_path, load_raw, read_yaml_mapping


def file_kind(raw: dict[str, Any]) -> str:
    """``study``, ``sweep``, ``collection``, ``evaluation``, ``training``, ``pretraining``, ``protocol cases``,
    ``recipe`` or ``experiment``."""
    if "stages" in raw:
        return "recipe"
    if "cases" in raw and "kind" in raw:
        return "protocol cases"
    if "study" in raw:
        return "study"
    if "sweep" in raw:
        return "sweep"
    if "sources" in raw:
        return "collection"
    if "tasks" in raw:
        return "evaluation"
    if "data" in raw:
        return "training"
    if "corpus" in raw or "dinov2" in raw:
        return "pretraining"
    return "experiment"


def validate_file(path: str | Path, overrides: list[str] | tuple[str, ...] = (), show: bool = False) -> str:
    """Validate any lab file; returns the ``navlab validate`` line (with ``show``: the resolved tree).

    Raises:
        ConfigError: one line naming the file, the field (and the cell or source) and the reason.
    """
    raw = read_yaml_mapping(path, "config")
    kind = file_kind(raw)
    if kind == "study":
        from lab.studies.schema import validate_study

        return validate_study(path, overrides)
    if kind == "collection":
        return _collection(path, overrides)
    if kind == "evaluation":
        return _evaluation(path, overrides)
    if kind == "training":
        from lab.training.config import load_train_config

        cfg = load_train_config(path, overrides)
        return f"{path}: ok (training: {cfg.steps} steps on {len(cfg.data)} dataset(s))"
    if kind == "pretraining":
        from lab.pretrain.config import load_pretrain_config

        p = load_pretrain_config(path, overrides)
        views = (p.corpus.train_shards + p.corpus.eval_shards) * len(p.corpus.kinds) * p.corpus.scenes_per_kind
        return f"{path}: ok (pretraining: {views * p.corpus.views} views, {p.siglip.steps} + {p.dinov2.steps} steps)"
    if kind == "recipe":
        from lab.recipe import load_recipe

        recipe, _ = load_recipe(path, overrides)
        return f"{path}: ok (recipe: {len(recipe.stages)} stages)"
    if kind == "protocol cases":
        from scenes.protocol.cases import load_cases

        if overrides:
            raise ConfigError(f"{path}: a case file takes no --set overrides")
        cases = load_cases(str(path))
        return f"{path}: ok (protocol cases: {len(cases.cases)} {cases.kind} cases)"
    from lab.config.loader import dump_resolved, load_experiment

    raw = load_raw(path, overrides)
    if kind == "sweep" or "sweep" in raw:
        from lab.sweep.cli import validate_raw

        return validate_raw(raw, str(path), show)
    cfg = load_experiment(path, overrides)
    return dump_resolved(cfg) if show else f"{path}: ok ({cfg.episodes} episodes)"


def _collection(path: str | Path, overrides: list[str] | tuple[str, ...]) -> str:
    from lab.data.collect import source_experiment
    from lab.data.config import load_collect_config

    cfg, base = load_collect_config(str(path), overrides)
    for src in cfg.sources:
        source_experiment(src, base)
    episodes = sum(s.episodes for s in cfg.sources)
    return f"{path}: ok (collection: {len(cfg.sources)} sources, {episodes} episodes)"


def _evaluation(path: str | Path, overrides: list[str] | tuple[str, ...]) -> str:
    from lab.sweep.expand import cell_config
    from lab.training.evaluate import load_eval_config, resolve_path, task_cells

    cfg, base = load_eval_config(path, overrides)
    n = 0
    for task in cfg.tasks:
        try:
            raw = read_yaml_mapping(resolve_path(base, task.experiment))
            raw["seed"], raw["episodes"] = cfg.seed, task.episodes or cfg.episodes
            for cell in task_cells(cfg, raw):
                cell_config(raw, cell)
                n += 1
        except ConfigError as exc:
            raise ConfigError(f"{clip_path(path)}: tasks.{task.name}: {exc}") from None
    return f"{path}: ok (evaluation: {len(cfg.tasks)} tasks x {len(cfg.policies)} policies x {len(cfg.rigs)} rigs)"
