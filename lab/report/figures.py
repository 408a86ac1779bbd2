"""The report's plots, each returned as PNG bytes (matplotlib, Agg backend; imported on first use).

- :func:`trajectory_grid`: per cell, one episode's executed and reference paths over its occupancy map.
- :func:`trajectory_overlay`: every cell's executed path of one episode on the shared map (cells of a sweep
  see the same scene per episode, so this shows what the swept variable changed).
- :func:`tracking_error_plot`: position tracking error [m] against time [s], per cell.
- :func:`metric_vs_variable`: metrics against one swept variable, mean with a 95 % CI band.
- :func:`body_bars`: metrics per body, mean with 95 % CI error bars.
"""

from __future__ import annotations

import io
import json
import math
from typing import Any

import numpy as np

from lab.report.load import CellData
from lab.report.stats import interval

MAX_PANELS = 12  # cells drawn in the trajectory grid (more would be unreadable)


def _plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def close_all() -> None:
    """Close every open figure (after a plot failed half way), when matplotlib was ever imported."""
    import sys

    if "matplotlib.pyplot" in sys.modules:
        sys.modules["matplotlib.pyplot"].close("all")


def _png(fig) -> bytes:
    buf = io.BytesIO()
    fig.savefig(buf, format="png")
    _plt().close(fig)
    return buf.getvalue()


def _draw_map(ax, data: dict[str, np.ndarray]) -> None:
    extent = tuple(data["map_extent"])
    ax.imshow(
        data["map_occupied"], origin="lower", extent=extent, cmap="Greys", vmin=0, vmax=1.6, interpolation="nearest"
    )
    sp = data.get("map_shortest_path")
    if sp is not None and len(sp):
        ax.plot(sp[:, 0], sp[:, 1], ":", color="#2ca02c", lw=1.0, label="shortest path")
    for g in data.get("map_goal_points", np.zeros((0, 2))):
        ax.plot(g[0], g[1], marker="*", color="#2ca02c", ms=10)
    s = data["map_start"]
    ax.plot(s[0], s[1], "o", color="#1f77b4", ms=5)
    ax.set_aspect("equal")


def _zoom(ax, paths: list[np.ndarray], data: dict[str, np.ndarray], margin: float = 1.5) -> None:
    """Limit the view to the paths, start and goals (an outdoor map is 100 m wide; the path may be 10 m)."""
    pts = [p[:, :2] for p in paths if len(p)]
    pts.append(data["map_start"][None, :2])
    goals = data.get("map_goal_points")
    if goals is not None and len(goals):
        pts.append(goals[:, :2])
    xy = np.concatenate(pts)
    xy = xy[np.all(np.isfinite(xy), axis=1)]  # a diverged episode's NaN poses; the start is always finite
    lo, hi = xy.min(axis=0) - margin, xy.max(axis=0) + margin
    ext = data["map_extent"]
    ax.set_xlim(max(lo[0], ext[0]), min(hi[0], ext[1]))
    ax.set_ylim(max(lo[1], ext[2]), min(hi[1], ext[3]))


def first_episode_with_map(cell: CellData) -> tuple[int, dict[str, np.ndarray]] | None:
    """The lowest episode of ``cell`` whose npz holds a map, and its arrays."""
    for r in sorted(cell.rows, key=lambda r: r["episode"]):
        data = cell.npz(r["episode"])
        if data is not None and "map_occupied" in data:
            return r["episode"], data
    return None


def trajectory_grid(cells: list[CellData]) -> bytes | None:
    """A panel per cell (the first :data:`MAX_PANELS`): executed (solid) and reference (dashed) over the map."""
    found = [(c, first_episode_with_map(c)) for c in cells[:MAX_PANELS]]
    found = [(c, f) for c, f in found if f is not None]
    if not found:
        return None
    plt = _plt()
    cols = min(3, len(found))
    rows = math.ceil(len(found) / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(4.2 * cols, 3.8 * rows), dpi=90, squeeze=False)
    for ax in axes.flat[len(found) :]:
        ax.axis("off")
    for ax, (cell, (episode, data)) in zip(axes.flat, found, strict=False):
        _draw_map(ax, data)
        ref, ex = data["reference"], data["executed"]
        ax.plot(ref[:, 0], ref[:, 1], "--", color="#ff7f0e", lw=0.9, label="reference")
        ax.plot(ex[:, 0], ex[:, 1], "-", color="#1f77b4", lw=1.3, label="executed")
        hits = data.get("collision", np.zeros(len(ex))).astype(bool)
        if hits.any():
            ax.plot(ex[hits, 0], ex[hits, 1], "x", color="#d62728", ms=3, label="contact")
        outcome = next((r["outcome"] for r in cell.rows if r["episode"] == episode), "")
        ax.set_title(f"cell {cell.index}: {cell.label}\nepisode {episode}: {outcome}", fontsize=7)
        _zoom(ax, [ref, ex], data)
        ax.tick_params(labelsize=6)
    axes.flat[0].legend(fontsize=6, loc="upper right")
    fig.tight_layout()
    return _png(fig)


def trajectory_overlay(cells: list[CellData], episode: int = 0) -> bytes | None:
    """Every cell's executed path of ``episode`` on one map, when all cells share that episode's map."""
    datas = [(c, c.npz(episode)) for c in cells]
    datas = [(c, d) for c, d in datas if d is not None and "map_occupied" in d]
    if len(datas) < 2:
        return None
    ref = datas[0][1]
    same = all(
        d["map_occupied"].shape == ref["map_occupied"].shape
        and np.array_equal(d["map_occupied"], ref["map_occupied"])
        and np.allclose(d["map_start"], ref["map_start"])
        for _, d in datas
    )
    if not same:
        return None
    plt = _plt()
    fig, ax = plt.subplots(figsize=(7, 6), dpi=100)
    _draw_map(ax, ref)
    colours = plt.get_cmap("viridis")(np.linspace(0, 0.9, len(datas)))
    for colour, (c, d) in zip(colours, datas, strict=True):
        ax.plot(d["executed"][:, 0], d["executed"][:, 1], "-", color=colour, lw=1.2, label=f"{c.index}: {c.label}")
    _zoom(ax, [d["executed"] for _, d in datas], ref)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title(f"episode {episode}: executed path of every cell (same scene and start)", fontsize=8)
    ax.legend(fontsize=6, loc="upper right")
    fig.tight_layout()
    return _png(fig)


def position_error(data: dict[str, np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
    """Time [s] and position tracking error [m]: planar, or 3-D when the reference leaves the ground plane."""
    ex, ref = data["executed"], data["reference"]
    dims = 3 if np.ptp(ref[:, 2]) > 0.05 else 2
    return data["t"], np.linalg.norm(ex[:, :dims] - ref[:, :dims], axis=1)


def tracking_error_plot(cells: list[CellData], max_cells: int = 10) -> bytes | None:
    """Position tracking error against time: thin lines per episode, the bold line the mean over episodes."""
    plt = _plt()
    fig, ax = plt.subplots(figsize=(8, 4), dpi=100)
    colours = plt.get_cmap("tab10")(np.arange(max_cells) % 10)
    drawn = 0
    for colour, cell in zip(colours, cells[:max_cells], strict=False):
        series = []
        for r in cell.rows:
            data = cell.npz(r["episode"])
            if data is not None and len(data.get("t", ())) > 1:
                series.append(position_error(data))
        if not series:
            continue
        for t, e in series:
            ax.plot(t, 100 * e, "-", color=colour, lw=0.5, alpha=0.3)
        end = max(t[-1] for t, _ in series)
        grid = np.arange(0.0, end, max(0.1, end / 10_000))  # at most 10^4 samples, whatever the episode length
        alive = [np.where(grid <= t[-1], np.interp(grid, t, e), np.nan) for t, e in series]
        with np.errstate(invalid="ignore"):
            mean = np.nanmean(np.vstack(alive), axis=0)
        ax.plot(grid, 100 * mean, "-", color=colour, lw=1.8, label=f"{cell.index}: {cell.label} (n={len(series)})")
        drawn += 1
    if not drawn:
        plt.close(fig)
        return None
    ax.set_xlabel("t [s]")
    ax.set_ylabel("position tracking error [cm]")
    ax.set_title("tracking error against time (bold: mean over the episodes still running)", fontsize=9)
    ax.legend(fontsize=6, loc="upper right")
    fig.tight_layout()
    return _png(fig)


def _value_key(v: Any) -> str:
    return json.dumps(v, sort_keys=True, default=str)


def metric_vs_variable(cells: list[CellData], path: str, metrics: list[tuple[str, str, float]]) -> bytes | None:
    """One panel per metric: its mean and 95 % CI against the values of ``path``, pooled over other axes.

    Numeric values get a line with a shaded CI band; other values (a body type, a list) get points with error
    bars at evenly spaced positions.
    """
    groups: dict[str, tuple[Any, list[CellData]]] = {}
    for c in cells:
        if path in c.overrides:
            v = c.overrides[path]
            groups.setdefault(_value_key(v), (v, []))[1].append(c)
    if len(groups) < 2:
        return None
    values = [v for v, _ in groups.values()]
    numeric = all(isinstance(v, int | float) and not isinstance(v, bool) for v in values)
    order = sorted(groups, key=lambda k: groups[k][0]) if numeric else list(groups)
    xs = [float(groups[k][0]) for k in order] if numeric else list(range(len(order)))
    shown = [(k, n, s) for k, n, s in metrics if any(c.metric(k) for c in cells)]
    if not shown:
        return None
    plt = _plt()
    fig, axes = plt.subplots(1, len(shown), figsize=(3.4 * len(shown), 3.0), dpi=100, squeeze=False)
    for ax, (key, name, scale) in zip(axes[0], shown, strict=True):
        cis = [interval(key, [x for c in groups[k][1] for x in c.metric(key)]) for k in order]
        mean = np.array([ci.mean for ci in cis]) * scale
        lo = np.array([ci.lo for ci in cis]) * scale
        hi = np.array([ci.hi for ci in cis]) * scale
        if numeric:
            ax.plot(xs, mean, "o-", color="#1f77b4", lw=1.5, ms=4)
            ax.fill_between(xs, lo, hi, color="#1f77b4", alpha=0.2, lw=0)
        else:
            ax.errorbar(xs, mean, yerr=_mean_err(cis, scale)[1], fmt="o", color="#1f77b4", capsize=3)
            ax.set_xticks(xs, [str(groups[k][0])[:14] for k in order], rotation=30, fontsize=6, ha="right")
        ax.set_title(name, fontsize=9)
        ax.set_xlabel(path, fontsize=7)
        ax.tick_params(labelsize=6)
        ax.grid(alpha=0.3)
    fig.suptitle(f"metrics against {path} (mean, 95% CI)", fontsize=9)
    fig.tight_layout()
    return _png(fig)


def _mean_err(cis: list, scale: float) -> tuple[np.ndarray, np.ndarray]:
    """Scaled means and the ``(2, n)`` error-bar extents of intervals (0 where an interval is undefined)."""
    mean = np.array([ci.mean for ci in cis]) * scale
    lo = np.array([ci.lo for ci in cis]) * scale
    hi = np.array([ci.hi for ci in cis]) * scale
    err = np.vstack([mean - lo, hi - mean])
    return np.nan_to_num(mean), np.where(np.isfinite(err) & (err > 0), err, 0.0)


def body_bars(cells: list[CellData], metrics: list[tuple[str, str, float]]) -> bytes | None:
    """One panel per metric: a bar per body (cells pooled by body), mean with 95 % CI error bars."""
    bodies: dict[str, list[CellData]] = {}
    for c in cells:
        bodies.setdefault(c.body, []).append(c)
    if len(bodies) < 2:
        return None
    shown = [(k, n, s) for k, n, s in metrics if any(c.metric(k) for c in cells)]
    if not shown:
        return None
    plt = _plt()
    fig, axes = plt.subplots(1, len(shown), figsize=(3.4 * len(shown), 3.0), dpi=100, squeeze=False)
    names = list(bodies)
    for ax, (key, name, scale) in zip(axes[0], shown, strict=True):
        cis = [interval(key, [x for c in bodies[b] for x in c.metric(key)]) for b in names]
        mean, err = _mean_err(cis, scale)
        ax.bar(range(len(names)), mean, yerr=err, color="#1f77b4", alpha=0.8, capsize=3)
        ax.set_xticks(range(len(names)), names, rotation=30, fontsize=6, ha="right")
        ax.set_title(name, fontsize=9)
        ax.tick_params(labelsize=6)
    fig.suptitle("per body (mean, 95% CI)", fontsize=9)
    fig.tight_layout()
    return _png(fig)
