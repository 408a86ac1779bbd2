"""``navlab recipe FILE``: a training recipe's stages (pretrain, collect, train, evaluate) run in order by one
resumable command.

A recipe file names lab files, one per stage, relative to the recipe's directory::

    name: cotrain
    out: runs/recipe            # where the recipe keeps its state (state.json) and its log
    stages:
      - {name: demos, collect: collect.yaml}
      - {name: stage1, train: train.yaml}
      - {name: dagger1, collect: collect_dagger1.yaml}
      - {name: stage1b, train: train_dagger1.yaml}
      - {name: held_out, evaluate: evaluate.yaml}

Every stage's own command resumes where it stopped (a collection skips committed episodes, training restarts
from its last checkpoint, an evaluation from its stored episodes), so the recipe only has to remember which
stages finished: ``state.json`` records each finished stage with the content hash of its file and its measured
wall time. Rerunning the command skips finished stages whose file is unchanged and resumes the first unfinished
one; an edited stage file (and everything after it) runs again. The measured times are what the README quotes.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import time
from pathlib import Path
from typing import Any, Literal

from pydantic import Field, model_validator

from lab.config.strict import Strict

Kind = Literal["pretrain", "collect", "train", "evaluate"]
KINDS: tuple[Kind, ...] = ("pretrain", "collect", "train", "evaluate")


class RecipeStage(Strict):
    """One stage: a name and exactly one of ``pretrain`` / ``collect`` / ``train`` / ``evaluate`` (a file)."""

    name: str = Field(..., pattern=r"^[A-Za-z0-9_.-]+$")
    pretrain: str | None = None
    collect: str | None = None
    train: str | None = None
    evaluate: str | None = None
    quick: bool = Field(False, description="evaluate: quick_episodes per cell")

    @model_validator(mode="after")
    def _one_file(self) -> RecipeStage:
        given = [k for k in KINDS if getattr(self, k) is not None]
        if len(given) != 1:
            raise ValueError(f"stage {self.name}: give exactly one of {', '.join(KINDS)}")
        return self

    @property
    def kind(self) -> Kind:
        return next(k for k in KINDS if getattr(self, k) is not None)

    @property
    def file(self) -> str:
        return str(getattr(self, self.kind))


class RecipeConfig(Strict):
    """A recipe: its stages in order (module docstring)."""

    name: str = Field("recipe", pattern=r"^[A-Za-z0-9_.-]+$")
    out: str = "runs/recipe"
    stages: list[RecipeStage] = Field(..., min_length=1, max_length=100)

    @model_validator(mode="after")
    def _unique(self) -> RecipeConfig:
        names = [s.name for s in self.stages]
        if len(set(names)) != len(names):
            raise ValueError("stage names must be unique")
        return self


def validate_stage(stage: RecipeStage, path: Path) -> None:
    """Validate a stage's file against its schema (what earlier stages produce, data and checkpoints, need not
    exist yet)."""
    if stage.kind == "collect":
        from lab.data.config import load_collect_config

        load_collect_config(str(path))
    elif stage.kind == "train":
        from lab.training.config import load_train_config

        load_train_config(path)
    elif stage.kind == "evaluate":
        from lab.training.evaluate import load_eval_config

        load_eval_config(path)
    else:
        from lab.pretrain.config import load_pretrain_config

        load_pretrain_config(path)


def load_recipe(path: str | Path, overrides: list[str] | tuple[str, ...] = ()) -> tuple[RecipeConfig, Path]:
    """Read and validate a recipe; returns it and its directory. Every stage's file must exist and validate."""
    from lab.config.loader import ConfigError, load_yaml_model

    cfg = load_yaml_model(path, RecipeConfig, "recipe", overrides)
    base = Path(path).parent
    for stage in cfg.stages:
        f = base / stage.file
        if not f.is_file():
            raise ConfigError(f"{Path(path).name}: stage {stage.name}: no such file {stage.file}")
        try:
            validate_stage(stage, f)
        except ConfigError as exc:
            raise ConfigError(f"{Path(path).name}: stage {stage.name}: {exc}") from None
    return cfg, base


def _digest(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()[:16]


def _state_path(cfg: RecipeConfig) -> Path:
    return Path(cfg.out) / cfg.name / "state.json"


def read_state(cfg: RecipeConfig) -> dict[str, Any]:
    """``{stage name: {"file": digest, "wall_s": seconds, "finished": iso time}}`` of the finished stages."""
    path = _state_path(cfg)
    if not path.is_file():
        return {}
    try:
        data = json.loads(path.read_text())
    except (OSError, ValueError):
        return {}  # an unreadable state only costs re-checking stages, each of which resumes
    return data if isinstance(data, dict) else {}


def plan(cfg: RecipeConfig, base: Path) -> list[tuple[RecipeStage, bool]]:
    """Each stage and whether it is done: finished with an unchanged file, and every stage before it done."""
    state = read_state(cfg)
    out, fresh = [], True
    for stage in cfg.stages:
        rec = state.get(stage.name)
        done = fresh and isinstance(rec, dict) and rec.get("file") == _digest(base / stage.file)
        fresh = done
        out.append((stage, done))
    return out


def run_stage(stage: RecipeStage, base: Path, quiet: bool = False) -> None:
    """Run one stage's command in this process (each resumes by itself)."""
    path = base / stage.file
    if stage.kind == "collect":
        from lab.data.collect import collect
        from lab.data.config import load_collect_config

        cfg, where = load_collect_config(str(path))
        collect(cfg, where, quiet=quiet)
    elif stage.kind == "train":
        from lab.training.config import load_train_config
        from lab.training.loop import train

        train(load_train_config(path), quiet=quiet)
    elif stage.kind == "evaluate":
        from lab.training.evaluate import evaluate, load_eval_config

        ecfg, where = load_eval_config(path)
        evaluate(ecfg, where, quick=stage.quick, quiet=quiet)
    else:
        from lab.pretrain.config import load_pretrain_config
        from lab.pretrain.train import pretrain

        pretrain(load_pretrain_config(path), quiet=quiet)


def run_recipe(
    cfg: RecipeConfig, base: Path, until: str | None = None, quiet: bool = False, runner=run_stage
) -> dict[str, Any]:
    """Run every stage not done, in order, up to and including ``until``; returns the state."""
    from rich.console import Console

    console = Console(quiet=quiet)
    names = [s.name for s in cfg.stages]
    if until is not None and until not in names:
        from lab.config import ConfigError

        raise ConfigError(f"--until: no stage {until!r} (stages: {', '.join(names)})")
    state = {k: v for k, v in read_state(cfg).items() if k in names}
    path = _state_path(cfg)
    path.parent.mkdir(parents=True, exist_ok=True)
    for stage, done in plan(cfg, base):
        if done:
            console.print(f"[dim]{stage.name}: done ({stage.kind} {stage.file}, {state[stage.name]['wall_s']:.0f} s)")
        else:
            for later in names[names.index(stage.name) :]:  # what follows a stage that runs again is stale
                state.pop(later, None)
            console.print(f"[bold]{stage.name}[/]: {stage.kind} {stage.file}")
            start = time.perf_counter()
            runner(stage, base, quiet)
            wall = time.perf_counter() - start
            state[stage.name] = {
                "kind": stage.kind,
                "file": _digest(base / stage.file),
                "wall_s": round(wall, 1),
                "finished": time.strftime("%Y-%m-%dT%H:%M:%S"),
            }
            tmp = path.with_suffix(".tmp")
            tmp.write_text(json.dumps(state, indent=2) + "\n")
            tmp.replace(path)  # atomic: a kill never leaves half a state file
        if stage.name == until:
            break
    total = sum(v["wall_s"] for v in state.values())
    console.print(f"recipe {cfg.name}: {len(state)} of {len(cfg.stages)} stages done, {total / 3600:.2f} h measured")
    return state


def add_parser(sub) -> None:
    """Register ``recipe`` on the ``navlab`` subparsers."""
    p = sub.add_parser(
        "recipe",
        help="run a training recipe's stages in order (resumable)",
        description="Run a recipe's stages (pretrain, collect, train, evaluate) in order; rerun to resume.",
        epilog="example: navlab recipe experiments/cotrain/recipe.yaml --status",
    )
    p.add_argument("file", help="recipe YAML (stages)")
    p.add_argument("--until", default=None, help="stop after this stage")
    p.add_argument("--status", action="store_true", help="print which stages are done and exit")
    p.add_argument("--quiet", action="store_true")
    p.set_defaults(func=_run)


def _run(args: argparse.Namespace) -> int:
    cfg, base = load_recipe(args.file)
    if args.status:
        state = read_state(cfg)
        for stage, done in plan(cfg, base):
            took = f", {state[stage.name]['wall_s']:.0f} s" if done else ""
            print(f"{stage.name:<16} {'done' if done else 'to run':<7} {stage.kind} {stage.file}{took}")
        return 0
    run_recipe(cfg, base, args.until, args.quiet)
    return 0
