"""Reading a run directory for a report: its cells, their configs, the stored rows and the episode files.

Both layouts are read: a sweep's (``cells.json``, ``cells/<cell>/config.yaml``, ``cells/<cell>/episodes/``)
and a single run's (``config.yaml``, ``episodes/``), the latter as one cell ``0`` labelled ``base``.

What the report can do without is not fatal: a ``config.yaml`` that is not YAML, not a mapping or does not
validate, and an episode file (npz) that is not readable or lacks the arrays the figures need, each give one
warning line (``warn``, default: ``warning: ...`` on stderr) and the report goes on without them (the run
named by its directory, the body ``?``, that episode left out of the figures). What it cannot do without
raises one-line errors: ``ResultsDatabaseError`` for a ``results.db`` that is not a results database,
``ConfigError`` for a ``cells.json`` that is not one.
"""

from __future__ import annotations

import json
import sys
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from lab.config import ConfigError, validate
from lab.config.loader import read_yaml_mapping
from lab.results.export import read_cells, read_rows

Warn = Callable[[str], None]

# Arrays every episode file holds (lab.results.artifacts.save_trajectories) and the figures read.
TRAJECTORY_KEYS = ("t", "executed", "reference")
MAP_KEYS = ("map_occupied", "map_extent", "map_start")


def warn_stderr(message: str) -> None:
    """The default ``warn``: one ``warning: ...`` line on stderr."""
    print(f"warning: {message}", file=sys.stderr)


@dataclass
class CellData:
    """One cell of a run: its overrides, resolved config tree and stored rows."""

    index: int
    label: str
    overrides: dict[str, Any]
    config: dict[str, Any]  # the resolved config (as written to config.yaml)
    episodes_dir: Path
    rows: list[dict[str, Any]] = field(default_factory=list)
    warn: Warn = field(default=warn_stderr, repr=False, compare=False)
    _unreadable: set[Path] = field(default_factory=set, repr=False, compare=False)

    def metric(self, key: str) -> list[float]:
        """Per-episode values of ``key`` over the episodes that ran and measured it (numbers only)."""
        out = []
        for r in self.rows:
            v = r["metrics"].get(key)
            if isinstance(v, int | float) and not isinstance(v, bool):
                out.append(float(v))
        return out

    def npz(self, episode: int) -> dict[str, np.ndarray] | None:
        """The episode's saved arrays (trajectories, plans, map), or None when it has none or they are not
        usable (warned once per file: the figures skip that episode)."""
        path = self.episodes_dir / f"{episode:05d}.npz"
        if path in self._unreadable or not path.is_file():
            return None
        data, problem = read_episode_arrays(path)
        if problem is not None:
            self._unreadable.add(path)
            self.warn(f"{path}: {problem}; its episode is left out of the figures")
            return None
        return data

    @property
    def body(self) -> str:
        """``robot.type``, plus the quadruped's fidelity (template and multibody are different bodies)."""
        robot = self.config.get("robot", {})
        if not isinstance(robot, dict):
            return "?"
        kind = str(robot.get("type", "?"))
        return f"{kind} ({robot['fidelity']})" if kind == "quadruped" and "fidelity" in robot else kind


@dataclass
class RunData:
    """A run directory's cells in index order, and the warnings reading it gave (so far)."""

    run_dir: Path
    name: str
    cells: list[CellData]
    is_sweep: bool
    warnings: list[str] = field(default_factory=list)

    def swept_paths(self) -> list[str]:
        """Config paths whose value differs between cells, in first-seen order."""
        paths: list[str] = []
        for c in self.cells:
            for p in c.overrides:
                if p not in paths:
                    paths.append(p)
        return [p for p in paths if len({json.dumps(c.overrides.get(p), default=str) for c in self.cells}) > 1]

    def bodies(self) -> list[str]:
        """Distinct bodies in cell order."""
        return list(dict.fromkeys(c.body for c in self.cells))


def read_episode_arrays(path: Path) -> tuple[dict[str, np.ndarray] | None, str | None]:
    """An episode file's arrays, or None and what is wrong with it (not an npz archive, pickled data, a
    missing array, an array of the wrong shape or type)."""
    # a corrupt file raises anything here: BadZipFile, ValueError, EOFError, OSError, zlib.error, ...
    try:
        loaded = np.load(path, allow_pickle=False)
    except Exception as exc:
        if "pickled" in str(exc):  # neither zip nor npy magic: numpy would only unpickle it, which is refused
            return None, "not an npz file (unrecognised bytes; pickled data is never loaded)"
        return None, f"not a readable npz file ({_reason(exc)})"
    if isinstance(loaded, np.ndarray):
        return None, "a single .npy array, not an npz archive of an episode"
    try:
        with loaded:
            data = {k: loaded[k] for k in loaded.files}
    except Exception as exc:
        if "allow_pickle" in str(exc):
            return None, "holds object arrays (pickled data), which are never loaded"
        return None, f"an array in it cannot be read ({_reason(exc)})"
    problem = episode_arrays_problem(data)
    return (None, problem) if problem else (data, None)


def _reason(exc: BaseException) -> str:
    """``"zlib.error: Error -3 while decompressing data"``: the exception's type and its first line."""
    kind = type(exc).__qualname__
    if type(exc).__module__ != "builtins":
        kind = f"{type(exc).__module__}.{kind}"
    text = (str(exc).splitlines() or [""])[0][:80]
    return f"{kind}: {text}" if text else kind


def episode_arrays_problem(data: dict[str, Any]) -> str | None:
    """What keeps the report's figures from drawing these episode arrays, or None when they are usable."""
    missing = [k for k in TRAJECTORY_KEYS if k not in data]
    if missing:
        return f"no {', '.join(missing)} array{'s' if len(missing) > 1 else ''}"
    for key, a in data.items():
        if not isinstance(a, np.ndarray):
            return f"{key} is not an array"
    numeric = [*TRAJECTORY_KEYS, "collision", *MAP_KEYS, "map_goal_points", "map_shortest_path"]
    for key in (k for k in numeric if k in data):
        if data[key].dtype.kind not in "biuf":
            return f"{key} holds {data[key].dtype} values, not numbers"
    t = data["t"]
    if t.ndim != 1:
        return f"t has shape {t.shape}, expected (K,)"
    if not np.all(np.isfinite(t)):
        return "t holds non-finite times"
    k = len(t)
    for key in ("executed", "reference"):
        a = data[key]
        if a.ndim != 2 or a.shape[0] != k or a.shape[1] < 3:
            return f"{key} has shape {a.shape}, expected ({k}, 4) like t {t.shape}"
    if "collision" in data and data["collision"].shape != (k,):
        return f"collision has shape {data['collision'].shape}, expected ({k},)"
    return _map_problem(data) if any(key in data for key in MAP_KEYS) else None


def _map_problem(data: dict[str, Any]) -> str | None:
    """What is wrong with an episode's map arrays (``map_*``), or None."""
    missing = [key for key in MAP_KEYS if key not in data]
    if missing:
        return f"a map without {', '.join(missing)}"
    occ, extent, start = data["map_occupied"], data["map_extent"], data["map_start"]
    if occ.ndim != 2 or occ.size == 0:
        return f"map_occupied has shape {occ.shape}, expected a 2-D grid"
    if extent.shape != (4,) or not np.all(np.isfinite(extent)) or not (extent[0] < extent[1] and extent[2] < extent[3]):
        return f"map_extent is not (xmin, xmax, ymin, ymax): {np.array2string(extent.ravel()[:8])}"
    if start.ndim != 1 or len(start) < 2 or not np.all(np.isfinite(start)):
        return f"map_start has shape {start.shape}, expected (3,) finite"
    for key in ("map_goal_points", "map_shortest_path"):
        a = data.get(key)
        if a is not None and a.size and (a.ndim != 2 or a.shape[1] < 2):
            return f"{key} has shape {a.shape}, expected (N, 2)"
    return None


def _read_config(path: Path, warn: Warn) -> dict[str, Any]:
    """A cell's resolved config tree; ``{}`` (and a warning) when it is missing, unreadable or invalid."""
    if not path.is_file():
        return {}
    try:
        raw = read_yaml_mapping(path, "run config")
    except ConfigError as exc:
        warn(f"{exc}; the report goes on without it")
        return {}
    try:
        validate(raw)
    except ConfigError as exc:
        warn(f"{path}: does not validate ({exc}); the report uses its values as written")
    return raw


def load_run(run_dir: str | Path, warn: Warn | None = None) -> RunData:
    """Read ``run_dir`` (a sweep or a single run); warnings go to ``warn`` (default: stderr) and ``warnings``.

    Raises:
        ResultsDatabaseError: ``results.db`` is not a results database, or holds rows it cannot decode.
        ConfigError: ``cells.json`` is not a list of cells.
    """
    run_dir = Path(run_dir)
    warnings: list[str] = []

    def note(message: str) -> None:
        warnings.append(message)
        (warn or warn_stderr)(message)

    rows = read_rows(run_dir / "results.db")
    meta = read_cells(run_dir)
    if meta is not None:
        cells = []
        for m in meta:
            d = run_dir / "cells" / f"{m['index']:04d}"
            config = _read_config(d / "config.yaml", note)
            cells.append(CellData(m["index"], m["label"], m["overrides"], config, d / "episodes", warn=note))
        is_sweep = True
    else:
        config = _read_config(run_dir / "config.yaml", note)
        cells = [CellData(0, "base", {}, config, run_dir / "episodes", warn=note)]
        is_sweep = False
    by_index = {c.index: c for c in cells}
    for r in rows:
        if r["cell"] in by_index:
            by_index[r["cell"]].rows.append(r)
    name = cells[0].config.get("name") if cells else None
    return RunData(run_dir, str(name or run_dir.name), cells, is_sweep, warnings)
