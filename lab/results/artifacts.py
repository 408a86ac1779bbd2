"""Per-episode files: trajectories (npz), the top-down plot (PNG) and the camera video (GIF or MP4)."""

from __future__ import annotations

import textwrap
from pathlib import Path

import numpy as np

from lab.runner.episode import EpisodeRecord

COLORS = {
    "red": "#d62728",
    "green": "#2ca02c",
    "blue": "#1f77b4",
    "yellow": "#e6c229",
    "orange": "#ff7f0e",
    "purple": "#9467bd",
    "white": "#f0f0f0",
    "black": "#222222",
    "brown": "#8c564b",
    "grey": "#8c8c8c",
    "gray": "#8c8c8c",
}


def save_trajectories(rec: EpisodeRecord, path: Path) -> None:
    """Executed and reference trajectories ``(K, 4)`` with times, collisions and all plans, as npz.

    The map keys (``map_occupied``, ``map_extent`` [m] as ``(xmin, xmax, ymin, ymax)``, ``map_start``
    ``(x, y, yaw)``, ``map_goal_points``, ``map_shortest_path``) let reports draw the episode over its world
    without rebuilding the scene.
    """
    plans = np.asarray(rec.plans) if rec.plans else np.zeros((0, 8, 4))
    np.savez_compressed(path, plans=plans, **rec.arrays, **_map_arrays(rec.scene_info))


def _map_arrays(info: dict) -> dict[str, np.ndarray]:
    """The top-down map of an episode as plain arrays (empty when the episode never built a world)."""
    grid = info.get("occupancy")
    if grid is None:
        return {}
    start = info["start"]
    out = {
        "map_occupied": np.asarray(grid.occupied, dtype=bool),
        "map_extent": np.asarray(grid.extent, dtype=float),
        "map_start": np.array([start.x, start.y, start.yaw], dtype=float),
        "map_goal_points": np.asarray(info.get("goal_points", np.zeros((0, 3))), dtype=float),
        "map_shortest_path": np.asarray(info.get("shortest_path", np.zeros((0, 2))), dtype=float),
    }
    return out


def plot_topdown(rec: EpisodeRecord, path: Path) -> None:
    """Map, objects, start, goal, shortest path, executed path, reference and plans, seen from above."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Circle, Rectangle

    info = rec.scene_info
    grid = info["occupancy"]
    flying = bool(rec.arrays) and rec.scene_info.get("dims") == 3
    if flying:  # a second panel: altitude against time, with the obstacle tops below the body
        fig, (ax, side) = plt.subplots(2, 1, figsize=(7, 8.5), dpi=110, height_ratios=(3, 1))
    else:
        fig, ax = plt.subplots(figsize=(7, 6), dpi=110)
    ax.imshow(
        grid.occupied, origin="lower", extent=grid.extent, cmap="Greys", vmin=0, vmax=1.6, interpolation="nearest"
    )
    for obj in info["objects"]:
        hx, hy = obj.half_extents[:2]
        rect = Rectangle(
            (obj.position[0] - hx, obj.position[1] - hy),
            2 * hx,
            2 * hy,
            angle=float(np.degrees(obj.yaw)),
            rotation_point="center",
            facecolor=COLORS.get(obj.color, "#999999"),
            edgecolor="k",
            lw=0.5,
            alpha=0.9,
        )
        ax.add_patch(rect)
        ax.annotate(obj.label, obj.position[:2], fontsize=5, ha="center", va="bottom", color="#333333")
    if info.get("goal_distance") is None:  # a 3-D goal: its success sphere seen from above
        for g in info["goal_points"]:
            ax.add_patch(Circle(g[:2], info["success_radius"], fill=False, ls="--", ec="#2ca02c", lw=1.0))
    else:  # the true success region: geodesic distance to the target <= radius
        xs, ys = grid.cell_centres()
        dist = np.where(np.isfinite(info["goal_distance"]), info["goal_distance"], 1e6)
        ax.contour(xs, ys, dist, levels=[info["success_radius"]], colors="#2ca02c", linestyles="--", linewidths=1.0)
    for g in info["goal_points"]:
        ax.plot(g[0], g[1], marker="*", color="#2ca02c", ms=12)
    sp = info["shortest_path"]
    ax.plot(sp[:, 0], sp[:, 1], ":", color="#2ca02c", lw=1.2, label="shortest path")
    route = info.get("reference_path")
    if route is not None and len(route):  # the task's own reference (a VLN route, a followed person's walk)
        ax.plot(route[:, 0], route[:, 1], "-.", color="#9467bd", lw=1.2, label="reference path")
    for plan in rec.plans:
        ax.plot(plan[:, 0], plan[:, 1], ".", color="#ff7f0e", ms=1.5, alpha=0.6)
    if rec.arrays:
        ref, ex = rec.arrays["reference"], rec.arrays["executed"]
        ax.plot(ref[:, 0], ref[:, 1], "--", color="#ff7f0e", lw=0.9, label="reference")
        ax.plot(ex[:, 0], ex[:, 1], "-", color="#1f77b4", lw=1.4, label="executed")
        hits = rec.arrays["collision"].astype(bool)
        if hits.any():
            ax.plot(ex[hits, 0], ex[hits, 1], "x", color="#d62728", ms=4, label="contact")
    start = info["start"]
    ax.plot(start.x, start.y, "o", color="#1f77b4", ms=6, label="start")
    ax.arrow(start.x, start.y, 0.4 * np.cos(start.yaw), 0.4 * np.sin(start.yaw), head_width=0.12, color="#1f77b4")
    m = rec.metrics
    instruction = "\n".join(textwrap.wrap(f"episode {rec.index}: {rec.instruction}", 110))  # long VLN texts
    ax.set_title(
        f"{instruction}\n{rec.outcome.value}  SPL {m.get('spl', 0):.2f}  "
        f"track RMSE {100 * m.get('track_rmse_pos', 0):.1f} cm",
        fontsize=8,
    )
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_aspect("equal")
    ax.legend(fontsize=6, loc="upper right")
    if flying:
        _altitude_panel(side, rec)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def _altitude_panel(ax, rec: EpisodeRecord) -> None:
    """Executed and reference altitude [m] over time, and the highest obstacle under the body."""
    t, ex, ref = rec.arrays["t"], rec.arrays["executed"], rec.arrays["reference"]
    heights = rec.scene_info.get("height_map")
    if heights is not None:
        grid = rec.scene_info["occupancy"]
        cells = grid.to_cell(ex[:, :2])
        ax.fill_between(t, 0, heights[cells[:, 0], cells[:, 1]], color="#999999", alpha=0.5, label="obstacle below")
    ax.plot(t, ref[:, 2], "--", color="#ff7f0e", lw=0.9, label="reference")
    ax.plot(t, ex[:, 2], "-", color="#1f77b4", lw=1.2, label="executed")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("altitude [m]")
    ax.legend(fontsize=6, loc="upper right")


def save_video(frames: list[np.ndarray], path: Path, fps: float) -> Path:
    """Write camera frames as MP4 (ffmpeg from imageio-ffmpeg) or, failing that, GIF; returns the path."""
    import imageio.v2 as imageio

    if not frames:
        return path
    try:
        imageio.mimsave(path.with_suffix(".mp4"), frames, fps=fps, macro_block_size=1)
        return path.with_suffix(".mp4")
    except (ImportError, RuntimeError, OSError):
        gif = path.with_suffix(".gif")
        imageio.mimsave(gif, frames, duration=1.0 / fps)
        return gif
