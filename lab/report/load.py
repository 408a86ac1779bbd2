"""Reading a run directory for a report: its cells, their configs, the stored rows and the episode files.

Both layouts are read: a sweep's (``cells.json``, ``cells/<cell>/config.yaml``, ``cells/<cell>/episodes/``)
and a single run's (``config.yaml``, ``episodes/``), the latter as one cell ``0`` labelled ``base``.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from lab.results.store import ResultsStore


@dataclass
class CellData:
    """One cell of a run: its overrides, resolved config tree and stored rows."""

    index: int
    label: str
    overrides: dict[str, Any]
    config: dict[str, Any]  # the resolved config (as written to config.yaml)
    episodes_dir: Path
    rows: list[dict[str, Any]] = field(default_factory=list)

    def metric(self, key: str) -> list[float]:
        """Per-episode values of ``key`` over the episodes that ran and measured it."""
        return [float(r["metrics"][key]) for r in self.rows if key in r["metrics"] and r["metrics"][key] is not None]

    def npz(self, episode: int) -> dict[str, np.ndarray] | None:
        """The episode's saved arrays (trajectories, plans, map), or None when it has none."""
        path = self.episodes_dir / f"{episode:05d}.npz"
        if not path.is_file():
            return None
        with np.load(path) as data:
            return {k: data[k] for k in data.files}

    @property
    def body(self) -> str:
        """``robot.type``, plus the quadruped's fidelity (template and multibody are different bodies)."""
        robot = self.config.get("robot", {})
        kind = str(robot.get("type", "?"))
        return f"{kind} ({robot['fidelity']})" if kind == "quadruped" and "fidelity" in robot else kind


@dataclass
class RunData:
    """A run directory's cells in index order."""

    run_dir: Path
    name: str
    cells: list[CellData]
    is_sweep: bool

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


def load_run(run_dir: str | Path) -> RunData:
    """Read ``run_dir`` (a sweep or a single run)."""
    run_dir = Path(run_dir)
    with ResultsStore(run_dir / "results.db") as store:
        rows = store.rows()
    meta_file = run_dir / "cells.json"
    if meta_file.is_file():
        cells = []
        for m in json.loads(meta_file.read_text()):
            d = run_dir / "cells" / f"{int(m['index']):04d}"
            config = yaml.safe_load((d / "config.yaml").read_text()) if (d / "config.yaml").is_file() else {}
            cells.append(CellData(int(m["index"]), m["label"], m["overrides"], config or {}, d / "episodes"))
        is_sweep = True
    else:
        cfg_file = run_dir / "config.yaml"
        config = yaml.safe_load(cfg_file.read_text()) if cfg_file.is_file() else {}
        cells = [CellData(0, "base", {}, config or {}, run_dir / "episodes")]
        is_sweep = False
    by_index = {c.index: c for c in cells}
    for r in rows:
        if r["cell"] in by_index:
            by_index[r["cell"]].rows.append(r)
    name = (cells[0].config.get("name") if cells else None) or run_dir.name
    return RunData(run_dir, str(name), cells, is_sweep)
