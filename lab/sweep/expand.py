"""Expanding a ``sweep:`` block into cells, and a cell into its validated config.

A sweep block maps dotted config paths to lists of values::

    sweep:
      robot.mass: [6.0, 8.0]
      execution.latency_s: [0.0, 0.2, 0.4]
      zip:                                  # optional: paths whose lists advance together
        - [robot.wheel_radius, robot.track_width]
      robot.wheel_radius: [0.05, 0.06]
      robot.track_width: [0.30, 0.36]

The cells are the grid product of the *axes*, in the block's order, the last axis varying fastest (like
nested loops written top to bottom). A path is an axis of its own unless it is in a ``zip`` group; a zip
group is one axis, placed where its first path appears, whose lists (all the same length) advance together.
Nested mappings are flattened (``robot: {mass: [6, 8]}`` is ``robot.mass: [6, 8]``). Unknown paths and bad
values are caught when each cell's config is validated (:func:`cell_config`), with the cell named.

Seeds: a cell's episodes use the base ``seed`` exactly as a single run does (episode ``i`` gets
``episode_seed(seed, i)``), so cells that differ only in a perturbation see the same scenes, starts and goals
("common random numbers"): differences between cells are the perturbation's, not the draw's. Sweep ``seed``
itself (``seed: [0, 1, 2]``) for independent replicates.
"""

from __future__ import annotations

import copy
import itertools
import json
from dataclasses import dataclass, field
from typing import Any

from lab.config import ConfigError, ExperimentConfig, set_path, validate
from lab.config.loader import clip

ZIP_KEY = "zip"


@dataclass(frozen=True)
class Cell:
    """One point of a sweep: the overrides applied to the base config."""

    index: int  # 0.. in deterministic expansion order
    overrides: dict[str, Any] = field(default_factory=dict)  # dotted config path -> value
    label: str = ""  # short human label, e.g. "robot.mass=8.0, execution.latency_s=0.2"


def label_of(overrides: dict[str, Any]) -> str:
    """``"robot.mass=8.0, execution.latency_s=0.2"``; ``"base"`` for a cell without overrides."""
    if not overrides:
        return "base"
    return ", ".join(f"{k}={_short(v)}" for k, v in overrides.items())


def _short(value: Any) -> str:
    if isinstance(value, dict | list):
        return json.dumps(value, separators=(",", ":"))
    return str(value)


def make_cells(overrides: list[dict[str, Any]]) -> list[Cell]:
    """Cells from explicit override mappings, in order (for studies that are not a grid)."""
    return [Cell(i, dict(o), label_of(dict(o))) for i, o in enumerate(overrides)]


def _flatten(block: dict[str, Any], prefix: str = "") -> dict[str, Any]:
    out: dict[str, Any] = {}
    for key, value in block.items():
        if not isinstance(key, str) or not key:
            raise ConfigError(f"sweep: keys must be config paths, got {key!r}")
        path = f"{prefix}{key}"
        if isinstance(value, dict):
            out.update(_flatten(value, path + "."))
        else:
            out[path] = value
    return out


def expand(sweep: dict[str, Any] | None) -> list[Cell]:
    """The cells of a ``sweep:`` block, in deterministic order (see the module docstring).

    Args:
        sweep: the block, or ``None`` / ``{}`` for a single cell without overrides.

    Raises:
        ConfigError: a non-mapping block, a value that is not a non-empty list, a malformed ``zip``, a zip path
            that is not swept or is in two groups, or zip lists of unequal lengths.
    """
    if not sweep:
        return [Cell(0, {}, label_of({}))]
    if not isinstance(sweep, dict):
        raise ConfigError(f"sweep: must map config paths to lists of values, got {type(sweep).__name__}")
    body = dict(sweep)
    groups = _zip_groups(body.pop(ZIP_KEY, None))
    paths = _flatten(body)
    if not paths:
        raise ConfigError("sweep: no config paths to sweep")
    _check_axes(paths)
    grouped = _check_groups(groups, paths)
    axes: list[list[dict[str, Any]]] = []  # per axis: the override mapping of each of its positions
    placed: set[int] = set()
    for path, values in paths.items():
        g = grouped.get(path)
        if g is None:
            axes.append([{path: v} for v in values])
        elif g not in placed:
            placed.add(g)
            axes.append(
                [dict(zip(groups[g], vs, strict=True)) for vs in zip(*(paths[p] for p in groups[g]), strict=True)]
            )
    cells = []
    for i, combo in enumerate(itertools.product(*axes)):
        overrides = {k: v for part in combo for k, v in part.items()}
        cells.append(Cell(i, overrides, label_of(overrides)))
    return cells


def _check_axes(paths: dict[str, Any]) -> None:
    """Every swept path holds a non-empty list."""
    for path, values in paths.items():
        if not isinstance(values, list):
            raise ConfigError(f"sweep.{path}: must be a list of values, got {type(values).__name__} {values!r}")
        if not values:
            raise ConfigError(f"sweep.{path}: empty list (a sweep axis needs at least one value)")


def _check_groups(groups: list[list[str]], paths: dict[str, Any]) -> dict[str, int]:
    """``{path: zip group}``; every zipped path is swept, in one group, with lists of one length per group."""
    grouped: dict[str, int] = {}
    for g, group in enumerate(groups):
        for path in group:
            if path not in paths:
                raise ConfigError(f"sweep.zip[{g}]: {path} is not a swept path")
            if path in grouped:
                raise ConfigError(f"sweep.zip[{g}]: {path} is already in zip group {grouped[path]}")
            grouped[path] = g
        lengths = {p: len(paths[p]) for p in group}
        if len(set(lengths.values())) > 1:
            detail = ", ".join(f"{p} has {n}" for p, n in lengths.items())
            raise ConfigError(f"sweep.zip[{g}]: lists must have equal lengths ({detail})")
    return grouped


def _zip_groups(spec: Any) -> list[list[str]]:
    if spec is None:
        return []
    if not isinstance(spec, list) or not all(isinstance(g, list) for g in spec):
        raise ConfigError("sweep.zip: must be a list of groups, each a list of swept paths")
    for g, group in enumerate(spec):
        if len(group) < 2 or not all(isinstance(p, str) for p in group):
            raise ConfigError(f"sweep.zip[{g}]: a group is a list of at least 2 swept paths, got {group!r}")
    return [list(g) for g in spec]


def base_tree(raw: dict[str, Any]) -> dict[str, Any]:
    """The experiment tree without its ``sweep`` block (a deep copy)."""
    return copy.deepcopy({k: v for k, v in raw.items() if k != "sweep"})


def cell_config(raw: dict[str, Any], cell: Cell) -> ExperimentConfig:
    """The validated config of ``cell``: ``raw`` minus ``sweep`` with the cell's overrides applied.

    Raises:
        ConfigError: naming the cell, e.g. ``sweep cell 3 (robot.mass=-1): robot.mass: must be > 0, got -1``.
    """
    tree = base_tree(raw)
    try:
        for path, value in cell.overrides.items():
            set_path(tree, path, copy.deepcopy(value))
        return validate(tree)
    except ConfigError as exc:
        raise ConfigError(f"sweep cell {cell.index} ({clip(cell.label, 60)}): {exc}") from None


def cell_configs(raw: dict[str, Any], cells: list[Cell] | None = None) -> list[ExperimentConfig]:
    """Every cell's validated config (``cells`` default: the expansion of ``raw["sweep"]``)."""
    cells = expand(raw.get("sweep")) if cells is None else cells
    return [cell_config(raw, c) for c in cells]
