"""Loading experiment files: YAML parsing, ``--set`` overrides, validation, one-line errors."""

from __future__ import annotations

import hashlib
import json
from pathlib import Path
from typing import Any

import yaml
from pydantic import ValidationError

from lab.config.schema import ExperimentConfig


class ConfigError(ValueError):
    """A malformed experiment; its message is one line naming the field path and the reason."""


def load_experiment(path: str | Path, overrides: list[str] | tuple[str, ...] = ()) -> ExperimentConfig:
    """Read, override and validate an experiment file.

    Args:
        path: YAML file.
        overrides: ``"a.b.c=value"`` strings; ``value`` is parsed as YAML (``3``, ``true``, ``[1, 2]``).

    Raises:
        ConfigError: on a missing file, bad YAML, a bad override, or a schema violation.
    """
    raw = load_raw(path, overrides)
    if "sweep" in raw:
        raise ConfigError(f"{path}: sweep: a sweep file holds many configs; run it with `navlab sweep` (lab.sweep)")
    return validate(raw)


def load_raw(path: str | Path, overrides: list[str] | tuple[str, ...] = ()) -> dict[str, Any]:
    """Read an experiment file and apply ``--set`` overrides without validating (a sweep file's whole tree).

    Raises:
        ConfigError: on a missing file, bad YAML, a non-mapping top level or a bad override.
    """
    raw = read_yaml_mapping(path)
    for item in overrides:
        apply_override(raw, item)
    return raw


def read_yaml_mapping(path: str | Path, what: str = "experiment") -> dict[str, Any]:
    """Parse a YAML file whose top level is a mapping (an empty file is ``{}``).

    Raises:
        ConfigError: a missing file, bad YAML (with line and column) or a non-mapping top level.
    """
    path = Path(path)
    if not path.is_file():
        raise ConfigError(f"{path}: no such {what} file")
    try:
        raw = yaml.safe_load(path.read_text())
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" (line {mark.line + 1}, column {mark.column + 1})" if mark else ""
        problem = getattr(exc, "problem", None) or str(exc).splitlines()[0]
        raise ConfigError(f"{path}: invalid YAML{where}: {problem}") from None
    except UnicodeDecodeError:
        raise ConfigError(f"{path}: not a text file") from None
    if raw is None:
        raw = {}
    if not isinstance(raw, dict):
        raise ConfigError(f"{path}: the top level must be a mapping, got {type(raw).__name__}")
    return raw


def load_yaml_model(path: str | Path, model: type, what: str, overrides: list[str] | tuple[str, ...] = ()) -> Any:
    """Read a YAML file, apply ``--set`` overrides and validate it as the pydantic ``model`` (collection,
    training and evaluation files use this; experiments use :func:`load_experiment`).

    Raises:
        ConfigError: one line naming the file or field and the reason.
    """
    raw = read_yaml_mapping(path, what)
    for item in overrides:
        apply_override(raw, item)
    try:
        return model.model_validate(raw)
    except ValidationError as exc:
        raise ConfigError(format_error(exc, raw)) from None


def validate(raw: dict[str, Any]) -> ExperimentConfig:
    """Validate a raw experiment tree, turning the first pydantic error into a one-line ConfigError."""
    try:
        return ExperimentConfig.model_validate(raw)
    except ValidationError as exc:
        raise ConfigError(format_error(exc, raw)) from None


def apply_override(raw: dict[str, Any], item: str) -> None:
    """Apply one ``"a.b.c=value"`` override to ``raw`` in place, creating mappings on the way."""
    key, sep, text = item.partition("=")
    if not sep or not key.strip():
        raise ConfigError(f"--set {item}: expected PATH=VALUE")
    try:
        value = yaml.safe_load(text)
    except yaml.YAMLError:
        raise ConfigError(f"--set {item}: value is not valid YAML") from None
    try:
        set_path(raw, key.strip(), value)
    except ConfigError as exc:
        raise ConfigError(f"--set {item}: {exc}") from None


def set_path(raw: dict[str, Any], path: str, value: Any) -> None:
    """Set the dotted config ``path`` (``"robot.mass"``) of ``raw`` to ``value`` in place, creating mappings.

    Raises:
        ConfigError: when the path has an empty component or a parent on it exists and is not a mapping.
    """
    parts = path.split(".")
    if not all(parts):
        raise ConfigError(f"{path!r}: empty component in the config path")
    node: Any = raw
    for i, part in enumerate(parts[:-1]):
        nxt = node.get(part)
        if nxt is None:
            nxt = {}
            node[part] = nxt
        if not isinstance(nxt, dict):
            raise ConfigError(f"{'.'.join(parts[: i + 1])} is not a mapping")
        node = nxt
    node[parts[-1]] = value


def format_error(exc: ValidationError, raw: Any) -> str:
    """One line: ``path.to.field: reason, got value`` for the first error of ``exc``."""
    err = exc.errors(include_url=False)[0]
    path = _data_path(err["loc"], raw)
    kind, msg = err["type"], err["msg"]
    got = err.get("input")
    if kind == "union_tag_invalid":
        ctx = err.get("ctx", {})
        expected = ctx.get("expected_tags", "").replace("'", "")
        section = path[-1] if path else "component"
        return f"{_join([*path, 'type'])}: unknown {section} type {ctx.get('tag')!r} (expected one of: {expected})"
    if kind == "extra_forbidden":
        return f"{_join(path)}: unknown key"
    if kind == "missing":
        return f"{_join(path)}: required field is missing"
    reason = _reason(kind, msg, err.get("ctx", {}))
    if kind in ("value_error", "assertion_error") or got is None or isinstance(got, dict):
        return f"{_join(path)}: {reason}"
    return f"{_join(path)}: {reason}, got {got!r}"


def _reason(kind: str, msg: str, ctx: dict[str, Any]) -> str:
    bounds = {"greater_than": ">", "greater_than_equal": ">=", "less_than": "<", "less_than_equal": "<="}
    if kind in bounds and ctx:
        return f"must be {bounds[kind]} {next(iter(ctx.values()))}"
    if msg.startswith("Value error, "):
        msg = msg[len("Value error, ") :]
    return msg[0].lower() + msg[1:] if msg else kind


def _data_path(loc: tuple[Any, ...], raw: Any) -> list[str]:
    """The YAML path of a pydantic ``loc``: drops union tags and model names that are not in the data."""
    out: list[str] = []
    node = raw
    for part in loc:
        in_dict = isinstance(node, dict) and part in node
        in_list = isinstance(node, list) and isinstance(part, int) and 0 <= part < len(node)
        if in_dict or in_list:
            node = node[part]
            out.append(str(part))
        elif isinstance(node, dict | list):
            # a union member's name or tag: not part of the user's path
            continue
        else:
            out.append(str(part))
            node = None
    return out


def _join(path: list[str]) -> str:
    return ".".join(path) if path else "(top level)"


def config_hash(cfg: ExperimentConfig) -> str:
    """A short stable hash of the resolved config, keying its results.

    Output settings and the episode count are left out: neither changes what episode ``i`` does, so asking
    for more episodes of the same experiment resumes it instead of starting over. Every ``checkpoint`` the
    config names adds its content fingerprint: new weights under the same name are a new experiment.
    """
    data = cfg.model_dump(mode="json", exclude={"output", "episodes"})
    weights = _checkpoint_fingerprints(data)
    if weights:
        data["_weights"] = weights
    return hashlib.sha256(json.dumps(data, sort_keys=True).encode()).hexdigest()[:16]


def _checkpoint_fingerprints(node: Any, where: str = "") -> dict[str, str]:
    """``{field path: fingerprint}`` of every ``checkpoint`` string in a dumped config (policy, learner, the
    remote policy's local section)."""
    from lab.navfom.shipped import checkpoint_fingerprint

    out: dict[str, str] = {}
    if isinstance(node, dict):
        for key, value in node.items():
            path = f"{where}.{key}" if where else str(key)
            if key == "checkpoint" and isinstance(value, str):
                fp = checkpoint_fingerprint(value)
                if fp is not None:
                    out[path] = fp
            else:
                out.update(_checkpoint_fingerprints(value, path))
    elif isinstance(node, list):
        for i, value in enumerate(node):
            out.update(_checkpoint_fingerprints(value, f"{where}[{i}]"))
    return out


def dump_resolved(cfg: ExperimentConfig) -> str:
    """The resolved config as YAML (every default written out)."""
    return yaml.safe_dump(cfg.model_dump(mode="json"), sort_keys=False)
