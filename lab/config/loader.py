"""Loading experiment files: YAML parsing, ``--set`` overrides, validation, one-line errors."""

from __future__ import annotations

import functools
import hashlib
import json
from pathlib import Path
from typing import Any

import yaml
from pydantic import ValidationError

from lab.config.schema import ExperimentConfig
from lab.config.suggest import did_you_mean, keys_at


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
        raise ConfigError(
            f"{clip_path(path)}: sweep: a sweep file holds many configs; run it with `navlab sweep` (lab.sweep)"
        )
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
        raise ConfigError(f"{clip_path(path)}: no such {what} file")
    if path.stat().st_size > MAX_FILE_BYTES:
        raise ConfigError(f"{clip_path(path)}: {path.stat().st_size} bytes is too large for a {what} file")
    try:
        raw = parse_yaml(path.read_text())
    except ConfigError as exc:
        raise ConfigError(f"{clip_path(path)}: {exc}") from None
    except UnicodeDecodeError:
        raise ConfigError(f"{clip_path(path)}: not a text file") from None
    if raw is None:
        raw = {}
    if not isinstance(raw, dict):
        raise ConfigError(f"{clip_path(path)}: the top level must be a mapping, got {type(raw).__name__}")
    return raw


# Limits on what a config file may be: far above any real experiment (the largest shipped file has ~200 values,
# nests 6 deep and is 4 kB), far below what would take a noticeable time or memory to validate.
MAX_FILE_BYTES = 1 << 20  # [bytes]
MAX_VALUES = 100_000  # values after expanding YAML aliases ("billion laughs" expands to 10^9)
MAX_DEPTH = 32  # nesting of mappings and lists
MAX_TEXT = 80  # characters of an offending value or path quoted in an error line


def clip(text: str, limit: int = MAX_TEXT) -> str:
    """``text`` cut to ``limit`` characters with an ellipsis: errors never quote a whole offending value."""
    return text if len(text) <= limit else text[: limit - 3] + "..."


def clip_path(path: str | Path, limit: int = MAX_TEXT) -> str:
    """A path cut to ``limit`` characters from the front, so the file's own name stays readable."""
    text = str(path)
    return text if len(text) <= limit else "..." + text[-(limit - 3) :]


def short_repr(value: Any) -> str:
    """A bounded ``repr`` of ``value``: never walks more than a few items or levels of a large structure."""
    import reprlib

    r = reprlib.Repr()
    r.maxlevel, r.maxlist, r.maxtuple, r.maxdict, r.maxstring, r.maxother, r.maxlong = 2, 4, 4, 4, 40, 40, 40
    return clip(r.repr(value))


def parse_yaml(text: str) -> Any:
    """``yaml.safe_load`` with the limits above.

    Raises:
        ConfigError: invalid YAML (with line and column), nesting deeper than ``MAX_DEPTH``, more than
            ``MAX_VALUES`` values once aliases are expanded, or an integer too long to convert.
    """
    try:
        tree = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" (line {mark.line + 1}, column {mark.column + 1})" if mark else ""
        problem = getattr(exc, "problem", None) or str(exc).splitlines()[0]
        raise ConfigError(f"invalid YAML{where}: {clip(str(problem))}") from None
    except RecursionError:
        raise ConfigError(f"nesting deeper than {MAX_DEPTH} levels") from None
    except ValueError as exc:  # an integer of thousands of digits (Python's int conversion limit)
        raise ConfigError(f"invalid value: {clip(str(exc).split(';')[0])}") from None
    check_tree(tree)
    return tree


def check_tree(tree: Any) -> None:
    """Refuse a parsed tree nested deeper than ``MAX_DEPTH`` or holding more than ``MAX_VALUES`` values.

    Aliases make a YAML tree a graph whose nodes repeat; counting each node's expanded size once (memoised by
    identity) measures the expansion without performing it.
    """
    sizes: dict[int, int] = {}
    # iterative post-order walk: the depth guard must not itself recurse
    stack: list[tuple[Any, int, bool]] = [(tree, 1, False)]
    while stack:
        node, depth, done = stack.pop()
        if not isinstance(node, dict | list):
            continue
        if depth > MAX_DEPTH:
            raise ConfigError(f"nesting deeper than {MAX_DEPTH} levels")
        children = list(node.values()) if isinstance(node, dict) else node
        if done:
            total = 1 + sum(sizes.get(id(c), 1) for c in children)
            if total > MAX_VALUES:
                raise ConfigError(f"more than {MAX_VALUES} values once YAML aliases are expanded")
            sizes[id(node)] = total
        elif id(node) not in sizes:
            stack.append((node, depth, True))
            stack.extend((c, depth + 1, False) for c in children if id(c) not in sizes)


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
        raise ConfigError(format_error(exc, raw, model)) from None


def validate(raw: dict[str, Any]) -> ExperimentConfig:
    """Validate a raw experiment tree, turning the first pydantic error into a one-line ConfigError."""
    try:
        return ExperimentConfig.model_validate(raw)
    except ValidationError as exc:
        raise ConfigError(format_error(exc, raw, ExperimentConfig)) from None


def apply_override(raw: dict[str, Any], item: str) -> None:
    """Apply one ``"a.b.c=value"`` override to ``raw`` in place, creating mappings on the way."""
    key, sep, text = item.partition("=")
    if not sep or not key.strip():
        raise ConfigError(f"--set {clip(item)}: expected PATH=VALUE")
    try:
        value = parse_yaml(text)
    except ConfigError as exc:
        raise ConfigError(f"--set {clip(key)}: {exc}") from None
    try:
        set_path(raw, key.strip(), value)
    except ConfigError as exc:
        raise ConfigError(f"--set {clip(key)}: {exc}") from None


def set_path(raw: dict[str, Any], path: str, value: Any) -> None:
    """Set the dotted config ``path`` (``"robot.mass"``) of ``raw`` to ``value`` in place, creating mappings.

    Raises:
        ConfigError: when the path has an empty component or a parent on it exists and is not a mapping.
    """
    parts = path.split(".")
    if not all(parts):
        raise ConfigError(f"{clip(path)!r}: empty component in the config path")
    if len(parts) > MAX_DEPTH:
        raise ConfigError(f"config path deeper than {MAX_DEPTH} levels")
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


def format_error(exc: ValidationError, raw: Any, model: type | None = None) -> str:
    """One line: ``path.to.field: reason, got value`` for the first error of ``exc``; with the validated
    ``model``, an unknown key or type names the closest known one."""
    err = exc.errors(include_url=False, include_input=False, include_context=True)[0]
    got = _first_input(exc)
    path = _data_path(err["loc"], raw)
    kind, msg = err["type"], err["msg"]
    if kind == "union_tag_invalid":
        ctx = err.get("ctx", {})
        expected = ctx.get("expected_tags", "").replace("'", "")
        section = path[-1] if path else "component"
        tag = clip(str(ctx.get("tag")), 40)
        hint = did_you_mean(str(ctx.get("tag")), expected.replace(",", " ").split())
        return f"{_join([*path, 'type'])}: unknown {section} type {tag!r}{hint} (expected one of: {expected})"
    if kind == "extra_forbidden":
        hint = did_you_mean(str(err["loc"][-1]), keys_at(model, err["loc"][:-1])) if model is not None else ""
        return f"{_join(path)}: unknown key{hint}"
    if kind == "missing":
        return f"{_join(path)}: required field is missing"
    reason = clip(_reason(kind, msg, err.get("ctx", {})), 160)
    if kind in ("value_error", "assertion_error") or got is None or isinstance(got, dict):
        return f"{_join(path)}: {reason}" if path else reason  # a rule across sections names its fields itself
    return f"{_join(path)}: {reason}, got {short_repr(got)}"


def _first_input(exc: ValidationError) -> Any:
    """The offending value of the first error, without pydantic copying every error's whole input."""
    for err in exc.errors(include_url=False, include_context=False):
        return err.get("input")
    return None


def _reason(kind: str, msg: str, ctx: dict[str, Any]) -> str:
    bounds = {"greater_than": ">", "greater_than_equal": ">=", "less_than": "<", "less_than_equal": "<="}
    if kind in bounds and ctx:
        return f"must be {bounds[kind]} {next(iter(ctx.values()))}"
    if kind in ("model_type", "model_attributes_type", "dict_type"):
        return "must be a mapping (a section of keys)"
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
            out.append(clip(str(part), 40))
        elif isinstance(part, str) and (part in _union_tags() or not part.isidentifier()):
            # a union member's tag ("wheeled") or name ("function-after[...]"): not part of the user's path
            continue
        elif isinstance(node, dict):  # a missing key: the error is about it
            out.append(clip(str(part), 40))
            node = None
        else:  # a scalar (or null) where a section belongs: the error is about the value itself
            break
    return out


@functools.cache
def _union_tags() -> frozenset[str]:
    """Every component ``type`` tag of the schema (they appear in pydantic's error locations)."""
    from lab.config import strict

    tags: set[str] = set()
    todo = list(strict.Section.__subclasses__())
    while todo:
        cls = todo.pop()
        todo.extend(cls.__subclasses__())
        field = cls.model_fields.get("type")
        if field is not None and isinstance(field.default, str):
            tags.add(field.default)
    return frozenset(tags)


def _join(path: list[str]) -> str:
    return ".".join(path) if path else "(top level)"


def config_hash(cfg: ExperimentConfig) -> str:
    """A short stable hash of the resolved config, keying its results.

    Output settings, the episode count and the ROS topic names (``ros``) are left out: none changes what episode
    ``i`` does, so asking for more episodes of the same experiment resumes it instead of starting over. Every
    ``checkpoint`` the config names adds its content fingerprint: new weights under the same name are a new
    experiment; so does a protocol scene's case file.
    """
    data = cfg.model_dump(mode="json", exclude={"output", "episodes", "ros"})
    weights = _checkpoint_fingerprints(data)
    if weights:
        data["_weights"] = weights
    return hashlib.sha256(json.dumps(data, sort_keys=True).encode()).hexdigest()[:16]


def _checkpoint_fingerprints(node: Any, where: str = "") -> dict[str, str]:
    """``{field path: fingerprint}`` of every ``checkpoint`` and vision-tower path in a dumped config (policy,
    learner, the remote policy's local section), and of the protocol scene's case file."""
    from lab.navfom.shipped import checkpoint_fingerprint, resolve_tower
    from scenes.protocol.cases import cases_fingerprint

    out: dict[str, str] = {}
    if isinstance(node, dict):
        for key, value in node.items():
            path = f"{where}.{key}" if where else str(key)
            if key in ("checkpoint", "dinov2_path", "siglip_path") and isinstance(value, str):
                fp = checkpoint_fingerprint(resolve_tower(value))  # weights, by content: new towers, new run
                if fp is not None:
                    out[path] = fp
            elif key == "cases" and isinstance(value, str) and node.get("type") == "protocol":
                fp = cases_fingerprint(value)  # edited cases under the same name are a new experiment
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
