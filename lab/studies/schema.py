"""The study-file schema (pydantic v2) and :func:`validate_study`: a study is checked whole before anything runs.

A study file (``experiments/studies/*.yaml``) is discriminated on ``study:`` (:data:`StudyConfig`): one model per
kind, ``extra="forbid"`` and frozen like the experiment sections (``lab.config.schema.Section``), numbers finite.
``base`` is an experiment tree (a mapping) merged under every cell, and every cell the study expands to is
validated as an experiment (``lab.config.validate``), the cross-embodiment recording too, so a bad base, body or
level fails with the file and the cell named, e.g.::

    experiments/studies/sim2real_readiness.yaml: cell 3 (bodies.wheeled, factors.latency.levels.3=-0.3):
    execution.latency_s: must be >= 0.0, got -0.3

The ``quick:`` block (merged over the file by ``--quick``) is checked the same way, as the tree it makes; its
errors read ``FILE: quick: ...``. Overrides (``--set PATH=VALUE``) are applied to both trees first, after the
quick block where there is one, exactly as ``navlab study`` runs them. Every error is a one-line
:class:`lab.config.ConfigError` (under 300 characters; offending values are quoted by a short prefix only).

Readiness levels are finite and within +-``LEVEL_BOUND`` (every swept quantity, s, Hz, m, deg, x nominal, m/s,
is well inside it); the physical bound of each level is the experiment schema's at its path, checked per cell, and
the nominal (first) level is checked there too (set alone on the body's nominal cell).
"""

from __future__ import annotations

import copy
import tempfile
from pathlib import Path
from typing import Annotated, Any, Literal, Union

from pydantic import BaseModel, Discriminator, Field, Tag, ValidationError, model_validator

from lab.config import ConfigError, ExperimentConfig, apply_override, set_path, validate
from lab.config.loader import format_error, read_yaml_mapping
from lab.config.schema import Section
from lab.studies.common import deep_merge

MAX_LINE = 292  # a message; with the CLI's "error: " in front, an error line is shorter than 300 characters
MAX_VALUE = 40  # characters of an offending value quoted in an error
LEVEL_BOUND = 1e4

Name = Annotated[str, Field(min_length=1, max_length=64, pattern=r"^[A-Za-z0-9_.-]+$")]
ConfigPath = Annotated[
    str, Field(min_length=1, max_length=200, pattern=r"^[A-Za-z_][A-Za-z0-9_]*(\.[A-Za-z_][A-Za-z0-9_]*)*$")
]
Level = Annotated[float, Field(strict=True, ge=-LEVEL_BOUND, le=LEVEL_BOUND, allow_inf_nan=False)]
Fraction = Annotated[float, Field(gt=0, le=1, allow_inf_nan=False)]
Overrides = dict[ConfigPath, Any]  # dotted config path -> value, set on a cell's tree (lab.config.set_path)


# ------------------------------------------------------------------------------------------ cross-embodiment


class RecordSpec(Section):
    """Where the replayed plans come from: an episode of ``experiment`` recorded, or an existing ``file``."""

    file: str | None = Field(None, min_length=1, description="an existing replay file (lab.policies.replay)")
    episode: int = Field(0, ge=0, le=100000, description="the episode of experiment to record")
    experiment: dict[str, Any] | None = Field(None, description="the experiment recorded (an experiment tree)")

    @model_validator(mode="after")
    def _source(self) -> RecordSpec:
        if self.file is None and self.experiment is None:
            raise ValueError("give experiment (the episode to record) or file (an existing replay file)")
        return self


class CrossEmbodimentStudy(Section):
    """``lab.studies.cross_embodiment``: one recording replayed by every body."""

    study: Literal["cross_embodiment"]
    name: Name = "cross_embodiment"
    out: str = Field("runs", min_length=1, description="root of run directories")
    saturation: Fraction = Field(0.95, description="share of a limit that counts as at the limit")
    record: RecordSpec
    base: dict[str, Any] = Field(..., description="experiment tree under every cell (policy: replay)")
    bodies: dict[Name, Overrides] = Field(..., min_length=1, description="body name -> its cell's overrides")
    run_bodies: list[Name] | None = Field(None, min_length=1, description="the bodies run; null: all")
    quick: dict[str, Any] | None = Field(None, description="merged over the file by --quick")


# ------------------------------------------------------------------------------------------ readiness


class Thresholds(Section):
    sr_fraction: Fraction = Field(0.9, description="SR must stay >= this x the body's nominal SR")
    track_rmse: float = Field(0.1, gt=0, le=10, allow_inf_nan=False, description="mean tracking RMSE bound [m]")


def _check_levels(levels: list[float] | None, values: list[Any] | None) -> None:
    if levels is None:
        return
    seen = set()
    for lv in levels:
        if lv in seen:
            raise ValueError(f"levels: {lv:g} is listed twice")
        seen.add(lv)
    if values is not None and len(values) != len(levels):
        raise ValueError(f"values: {len(values)} entries for {len(levels)} levels")


class Factor(Section):
    """One perturbation: the config path(s) it sets, its levels from nominal (first) outwards."""

    path: ConfigPath | list[ConfigPath] = Field(..., description="config path(s) every level is set at")
    levels: list[Level] = Field(..., min_length=2, max_length=100, description="nominal first, then outwards")
    values: list[Any] | None = Field(None, description="what is set per level, when not the level itself")
    unit: str = Field("", max_length=100)
    also: Overrides = Field(default_factory=dict, description="set on non-nominal levels")
    bodies: list[Name] | None = Field(None, min_length=1, description="the bodies it applies to; null: all")

    @model_validator(mode="after")
    def _levels(self) -> Factor:
        if isinstance(self.path, list) and not self.path:
            raise ValueError("path: an empty list")
        _check_levels(self.levels, self.values)
        return self


class BodyFactor(Section):
    """A body's own entry for a factor: merged over the study's factor of that name (or a new factor)."""

    path: ConfigPath | list[ConfigPath] | None = None
    levels: list[Level] | None = Field(None, min_length=2, max_length=100)
    values: list[Any] | None = None
    unit: str | None = Field(None, max_length=100)
    also: Overrides | None = None

    @model_validator(mode="after")
    def _levels(self) -> BodyFactor:
        _check_levels(self.levels, self.values)
        return self


class ReadinessBody(Section):
    overrides: Overrides = Field(default_factory=dict, description="the body's nominal cell")
    factors: dict[Name, BodyFactor | None] = Field(default_factory=dict, description="null: the factor dropped")


class ReadinessStudy(Section):
    """``lab.studies.readiness``: one-factor-at-a-time sweeps per body and the readiness envelope."""

    study: Literal["readiness"]
    name: Name = "sim2real_readiness"
    out: str = Field("runs", min_length=1, description="root of run directories")
    thresholds: Thresholds = Field(default_factory=Thresholds)
    levels: int | None = Field(None, ge=2, le=100, description="levels spread over each list; null: every level")
    base: dict[str, Any] = Field(..., description="experiment tree under every cell")
    factors: dict[Name, Factor] = Field(default_factory=dict)
    bodies: dict[Name, ReadinessBody] = Field(..., min_length=1)
    run_bodies: list[Name] | None = Field(None, min_length=1, description="the bodies run; null: all")
    quick: dict[str, Any] | None = Field(None, description="merged over the file by --quick")


def _study_tag(value: Any) -> Any:
    return value.get("study") if isinstance(value, dict) else getattr(value, "study", None)


MODELS: dict[str, type[BaseModel]] = {"cross_embodiment": CrossEmbodimentStudy, "readiness": ReadinessStudy}
StudyConfig = Annotated[
    Union[tuple(Annotated[m, Tag(k)] for k, m in MODELS.items())],  # noqa: UP007
    Discriminator(_study_tag),
]
"""A study file, discriminated on ``study:`` (:func:`check_study` validates a file by its kind's model, so error
paths are the file's own)."""


# ------------------------------------------------------------------------------------------ validation


def short(value: Any, n: int = MAX_VALUE) -> str:
    """``repr(value)``, at most ``n`` characters (a prefix and ``...``)."""
    text = repr(value)
    return text if len(text) <= n else text[: n - 3] + "..."


def one_line(msg: str) -> str:
    """``msg`` as one line under 300 characters, a trailing ``, got VALUE`` cut to a short prefix."""
    msg = " ".join(str(msg).split())
    head, sep, got = msg.rpartition(", got ")
    if sep and len(got) > MAX_VALUE:
        msg = f"{head}, got {got[: MAX_VALUE - 3]}..."
    return msg if len(msg) <= MAX_LINE else msg[: MAX_LINE - 3] + "..."


def _model_error(exc: ValidationError, raw: Any, model: type | None = None) -> str:
    return one_line(format_error(exc, raw, model))


class _Check:
    """One study tree under check; :meth:`fail` raises its one-line error with the file (and size) named."""

    def __init__(self, path: str | Path, tree: dict[str, Any], label: str) -> None:
        self.path, self.tree, self.label = str(path), tree, label

    def fail(self, msg: str) -> ConfigError:
        return ConfigError(one_line(f"{self.path}: {self.label}{msg}"))


def _parse_model(check: _Check) -> BaseModel:
    from lab.studies import STUDIES

    tree = check.tree
    kind = tree.get("study")
    if not isinstance(kind, str) or kind not in STUDIES:
        got = "nothing" if kind is None else short(kind)
        raise check.fail(f"study: expected one of {', '.join(STUDIES.keys())}, got {got}")
    try:
        return STUDIES.config(kind).model_validate(tree)
    except ValidationError as exc:
        raise check.fail(_model_error(exc, tree, STUDIES.config(kind))) from None


def _chosen(check: _Check, model: Any) -> list[str]:
    chosen = list(model.run_bodies or model.bodies)
    for i, body in enumerate(chosen):
        if body not in model.bodies:
            raise check.fail(f"run_bodies.{i}: unknown body {short(body)} (bodies: {', '.join(model.bodies)})")
        if body in chosen[:i]:
            raise check.fail(f"run_bodies.{i}: {short(body)} is listed twice")
    return chosen


def _experiment(check: _Check, where: str, tree: dict[str, Any], overrides: dict[str, Any]) -> ExperimentConfig:
    """``tree`` with ``overrides`` set (as a sweep cell is), validated as an experiment; errors name ``where``."""
    tree = copy.deepcopy(tree)
    try:
        for key, value in overrides.items():
            set_path(tree, key, copy.deepcopy(value))
        return validate(tree)
    except ConfigError as exc:
        raise check.fail(f"{where}: {exc}") from None


def _cross_embodiment(check: _Check, model: CrossEmbodimentStudy, placeholder: Path) -> str:
    from lab.studies.cross_embodiment import cell_base

    chosen = _chosen(check, model)
    if model.record.file is not None:
        if not Path(model.record.file).is_file():
            raise check.fail(f"record.file: no such replay file {short(model.record.file)}")
        replay = Path(model.record.file)
    else:  # recorded when the study runs: any file stands in for it here
        replay = placeholder
        _experiment(check, "record.experiment", model.record.experiment or {}, {})
    base = cell_base(check.tree, replay)
    configs = [_experiment(check, f"cell {i} (bodies.{b})", base, model.bodies[b]) for i, b in enumerate(chosen)]
    episodes = sum(c.episodes for c in configs)
    return f"cross_embodiment: {len(chosen)} bodies, {len(configs)} cells, {episodes} episodes"


def _readiness(check: _Check, model: ReadinessStudy) -> str:
    from lab.studies.readiness import cell_specs, factors_of

    chosen = _chosen(check, model)
    for name, f in model.factors.items():
        for i, body in enumerate(f.bodies or []):
            if body not in model.bodies:
                raise check.fail(f"factors.{name}.bodies.{i}: unknown body {short(body)}")
    merged: dict[tuple[str, str], Factor] = {}
    for body in chosen:
        for name, f in factors_of(check.tree, body).items():
            try:
                merged[body, name] = Factor.model_validate(f)
            except ValidationError as exc:
                msg = _model_error(exc, f, Factor)
                msg = msg[len("(top level)") :] if msg.startswith("(top level): ") else f".{msg}"
                raise check.fail(f"bodies.{body}.factors.{name}{msg}") from None
    base = deep_merge(check.tree["base"], {"name": model.name})
    specs = cell_specs(check.tree)
    episodes = 0
    for i, s in enumerate(specs):
        where = f"bodies.{s.body}"
        if s.factor is not None:
            j = merged[s.body, s.factor].levels.index(s.level)
            where += f", {_levels_at(model, s.body, s.factor)}.{j}={s.level:g}"
        episodes += _experiment(check, f"cell {i} ({where})", base, s.overrides).episodes
    for (body, name), f in merged.items():  # the nominal level is a value of its path too
        nominal = dict(model.bodies[body].overrides)
        paths = f.path if isinstance(f.path, list) else [f.path]
        nominal.update({p: (f.values or f.levels)[0] for p in paths})
        _experiment(check, f"bodies.{body}, {_levels_at(model, body, name)}.0 (nominal)", base, nominal)
    n_factors = len({name for _, name in merged})
    return f"readiness: {len(chosen)} bodies, {n_factors} factors, {len(specs)} cells, {episodes} episodes"


def _levels_at(model: ReadinessStudy, body: str, factor: str) -> str:
    own = model.bodies[body].factors.get(factor)
    return f"bodies.{body}.factors.{factor}.levels" if own and own.levels else f"factors.{factor}.levels"


def _check(check: _Check, placeholder: Path) -> str:
    model = _parse_model(check)
    if isinstance(model, CrossEmbodimentStudy):
        return _cross_embodiment(check, model, placeholder)
    return _readiness(check, model)


def _placeholder_replay(path: Path) -> Path:
    """A one-plan replay file standing in for the recording a cross-embodiment study makes when it runs."""
    import numpy as np

    from lab.policies.replay import Recording, write_replay
    from lab.types import VALID_DIMS, Family

    rec = Recording(np.zeros((1, 8, 4)), np.zeros(1), VALID_DIMS[Family.INDOOR], Family.INDOOR, "placeholder")
    return write_replay(path, rec)


def check_study(
    path: str | Path, overrides: list[str] | tuple[str, ...] = (), quick: bool = False
) -> tuple[dict[str, Any], str]:
    """The study tree ``navlab study [--quick]`` runs (``quick`` merged over the file, then ``overrides``) and its
    summary; the file at its full size and with its ``quick`` block are both checked (module docstring).

    Raises:
        ConfigError: one line naming the file, the field or cell, and the reason.
    """
    raw = read_yaml_mapping(path, "study")
    q = raw.pop("quick", None)
    if q is None:
        q = {}

    def on_quick(item: str) -> bool:  # --set quick.PATH=VALUE changes the quick block itself
        key = item.partition("=")[0].strip()
        return key == "quick" or key.startswith("quick.")

    def apply(tree: dict[str, Any], items: list[str]) -> dict[str, Any]:
        for item in items:
            try:
                apply_override(tree, item)
            except ConfigError as exc:
                raise ConfigError(one_line(str(exc))) from None
        return tree

    q = apply({"quick": q}, [o for o in overrides if on_quick(o)])["quick"]
    if not isinstance(q, dict):
        raise ConfigError(one_line(f"{path}: quick: must be a mapping, got {type(q).__name__}"))
    if "quick" in q:
        raise ConfigError(one_line(f"{path}: quick.quick: a quick block cannot hold another"))
    rest = [o for o in overrides if not on_quick(o)]  # after the quick block, as navlab study --quick runs

    def tree(with_quick: bool) -> dict[str, Any]:
        return apply(deep_merge(raw, q) if with_quick else copy.deepcopy(raw), rest)

    full, small = tree(False), tree(True)
    with tempfile.TemporaryDirectory(prefix="navlab-study-") as tmp:
        placeholder = _placeholder_replay(Path(tmp) / "recording.npz")
        summaries = {False: _check(_Check(path, full, ""), placeholder)}
        if q:
            summaries[True] = _check(_Check(path, small, "quick: "), placeholder)
    if quick:
        return small, summaries.get(True, summaries[False]).replace(":", " --quick:", 1)
    return full, summaries[False]


def validate_study(path: str | Path, overrides: list[str] | tuple[str, ...] = (), quick: bool = False) -> str:
    """Check a study file whole, as ``navlab study [--quick] [--set ...]`` would run it (module docstring).

    Returns:
        one line, e.g. ``FILE: ok (cross_embodiment: 5 bodies, 5 cells, 5 episodes)``.

    Raises:
        ConfigError: one line, e.g. ``FILE: cell 2 (bodies.uav): robot.type: unknown robot type ...``.
    """
    _, summary = check_study(path, overrides, quick)
    return f"{path}: ok ({summary})"
