"""Cross-embodiment study: the same recorded waypoint predictions executed by every body.

1. Record: one episode of ``record.experiment`` (by default the expert on the wheeled base in an apartment)
   with :class:`lab.policies.replay.ReplayRecorder`; its body-frame plans become a replay file (or give
   ``record.file``). The recording's own executed path, in its start frame, is the "source" path.
2. Execute: one sweep cell per body of ``bodies`` on ``base`` (an empty floor, so no body meets obstacles the
   recording did not), each with ``policy: replay`` on that file, through ``lab.sweep.run_sweep``; every body
   gets plan ``k`` at its ``k``-th planning tick, in its own body frame, then finishes the last plan.
3. Measure, per body: tracking error (RMSE, max), time to complete, collisions, limit saturation (share of time
   at >= ``saturation`` of a velocity, acceleration or yaw-rate limit, ``lab.studies.execution``), the gap to
   the source path, and per plan index whether the timing found the plan feasible (toppra status, fallbacks,
   start-velocity clipping, limits exceeded).

Writes ``execution_gap.{md,csv}``, ``feasibility.{md,csv}`` (per plan index and body), ``paths.png`` (executed
paths overlaid in the start frame), ``tracking_error.png`` (error against time per body), ``feasibility.png``
and ``study_report.{md,html}`` into the sweep's run directory.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from lab.config import config_hash, validate
from lab.policies.replay import ReplayRecorder, read_replay, write_replay
from lab.studies.common import Table, deep_merge, write_report
from lab.studies.execution import (
    in_start_frame,
    is_infeasible,
    load_episode,
    path_gap,
    plan_feasibility,
    saturation,
    tracking_error,
    yaw_error_rms,
)
from lab.types import VALID_DIMS


def record(spec: dict[str, Any], root: Path, name: str) -> tuple[Path, np.ndarray | None]:
    """The replay file of the study and the source's executed path in its start frame (None for a given file).

    A recording made before for the same experiment (same config hash) is reused.
    """
    if spec.get("file"):
        return Path(spec["file"]), None
    from lab.runner.episode import run_episode

    cfg = validate(spec["experiment"])
    episode = int(spec.get("episode", 0))
    path = root / f"{name}-recordings" / f"{config_hash(cfg)}-{episode}.npz"
    source = path.with_name(path.stem + "_source.npy")
    if path.is_file() and source.is_file():
        return path, np.load(source)
    recorder = ReplayRecorder(f"{cfg.name} episode {episode}: {cfg.policy.type} on {cfg.robot.type}")
    rec = run_episode(cfg, episode, wrap_policy=recorder.wrap)
    write_replay(path, recorder.recording())
    executed = in_start_frame(rec.arrays["executed"])
    np.save(source, executed)
    return path, executed


def _limits(cfg: Any) -> Any:
    """The declared limits of ``cfg``'s body (built once in its scene)."""
    import robots
    import scenes

    scene = scenes.make(cfg.scene, 0)
    try:
        return robots.make(cfg.robot, scene).limits
    finally:
        scene.close()


def run(study: dict[str, Any], out: str | Path | None = None, **sweep_args: Any) -> Path:
    """Run the study (module docstring); returns the run directory. ``sweep_args`` go to ``run_sweep``."""
    from lab.sweep.execute import cell_dir, run_sweep
    from lab.sweep.expand import Cell

    name = study.get("name", "cross_embodiment")
    root = Path(out or study.get("out", "runs"))
    replay_file, source = record(study["record"], root, name)
    recording = read_replay(replay_file)
    base = deep_merge(study["base"], {"name": name, "policy": {"type": "replay", "file": str(replay_file)}})
    chosen = study.get("run_bodies") or list(study["bodies"])
    cells = [Cell(i, dict(study["bodies"][b]), b) for i, b in enumerate(chosen)]
    result = run_sweep(base, root, cells=cells, name=name, **sweep_args)
    run_dir = result.run_dir

    gap = Table(
        "execution_gap",
        "Execution gap per body",
        [
            "body",
            "outcome",
            "track RMSE [m]",
            "track max [m]",
            "yaw RMSE [rad]",
            "time to complete [s]",
            "path gap mean [m]",
            "path gap max [m]",
            "end gap [m]",
            "collisions",
            "sat v",
            "sat a",
            "sat yaw rate",
            "plans",
            "infeasible plans",
            "fallbacks",
            "start clipped",
        ],
        note=f"{len(recording.plans)} recorded plans ({recording.source}), scale "
        f"{base['policy'].get('scale', 'metric')}; sat: share of time at >= {study.get('saturation', 0.95):g} of a "
        "limit; path/end gap: against the recording's own executed path, start frame",
    )
    per_body: dict[str, dict[str, Any]] = {}
    for cell, cfg in zip(result.cells, result.configs, strict=True):
        row = next(r for r in result.rows if r["cell"] == cell.index and r["episode"] == 0)
        m = row["metrics"]
        arrays = load_episode(cell_dir(run_dir, cell.index) / "episodes" / "00000.npz")
        flying = bool(VALID_DIMS[_family(cfg)][2])
        sat = saturation(arrays["t"], arrays["executed"], _limits(cfg), study.get("saturation", 0.95), flying=flying)
        path = in_start_frame(arrays["executed"])
        gaps = path_gap(path, source) if source is not None else (np.nan, np.nan, np.nan)
        feas = plan_feasibility(arrays)
        per_body[cell.label] = {"arrays": arrays, "path": path, "feasibility": feas, "flying": flying}
        gap.rows.append(
            [
                cell.label,
                row["outcome"],
                m["track_rmse_pos"],
                m["track_max_pos"],
                yaw_error_rms(arrays),
                m["sim_time"],
                *gaps,
                int(m["collisions"]),
                sat["sat_v"],
                sat["sat_a"],
                sat["sat_yaw_rate"],
                int(m["plans"]),
                sum(is_infeasible(f) for f in feas),
                int(m["timing_fallbacks"]),
                int(m["timing_start_clipped"]),
            ]
        )
    feas_table = _feasibility_table(per_body)
    figures = [
        _plot_paths(run_dir, per_body, source),
        _plot_errors(run_dir, per_body),
        _plot_feasibility(run_dir, per_body),
    ]
    intro = (
        f"The same {len(recording.plans)} waypoint predictions executed by {len(cells)} bodies on "
        f"{base['scene']['type']} ground. Every body gets plan k at its k-th planning tick, in its own body frame."
    )
    write_report(run_dir, "Cross-embodiment execution gap", intro, [gap, feas_table], figures)
    return run_dir


def _family(cfg: Any) -> Any:
    from lab.types import Family

    return {"uav": Family.UAV, "car": Family.CAR}.get(cfg.robot.type, Family.INDOOR)


def _feasibility_table(per_body: dict[str, dict[str, Any]]) -> Table:
    """One row per plan index: each body's verdict on that plan, and how many bodies found it infeasible."""
    bodies = list(per_body)
    n = max((len(v["feasibility"]) for v in per_body.values()), default=0)
    table = Table(
        "feasibility",
        "Feasibility per plan index",
        ["plan", *bodies, "bodies infeasible"],
        note="ok: timed by toppra (cars: through the waypoint times) within the limits from the current velocity; "
        "infeasible: a fallback, start_velocity_clipped or limits_exceeded (duplicates: repeated waypoints dropped)",
    )
    for k in range(n):
        verdicts = [v["feasibility"][k] if k < len(v["feasibility"]) else "" for v in per_body.values()]
        table.rows.append([k, *verdicts, sum(is_infeasible(x) for x in verdicts)])
    return table


def _plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _plot_paths(run_dir: Path, per_body: dict[str, dict[str, Any]], source: np.ndarray | None) -> str:
    plt = _plt()
    fig, ax = plt.subplots(figsize=(7, 6), dpi=110)
    if source is not None:
        ax.plot(source[:, 0], source[:, 1], "k--", lw=2.0, label="recording (source)")
    for body, v in per_body.items():
        ax.plot(v["path"][:, 0], v["path"][:, 1], lw=1.3, label=body)
    ax.set_xlabel("x, start frame [m]")
    ax.set_ylabel("y, start frame [m]")
    ax.set_aspect("equal")
    ax.legend(fontsize=7)
    ax.set_title("Executed paths of the same predictions")
    fig.tight_layout()
    fig.savefig(run_dir / "paths.png")
    plt.close(fig)
    return "paths.png"


def _plot_errors(run_dir: Path, per_body: dict[str, dict[str, Any]]) -> str:
    plt = _plt()
    fig, ax = plt.subplots(figsize=(8, 4), dpi=110)
    for body, v in per_body.items():
        t, err = tracking_error(v["arrays"], v["flying"])
        ax.plot(t, 100 * err, lw=1.0, label=body)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("tracking error [cm]")
    ax.legend(fontsize=7)
    ax.set_title("Position error against the timed reference")
    fig.tight_layout()
    fig.savefig(run_dir / "tracking_error.png")
    plt.close(fig)
    return "tracking_error.png"


def _plot_feasibility(run_dir: Path, per_body: dict[str, dict[str, Any]]) -> str:
    plt = _plt()
    bodies = list(per_body)
    n = max((len(v["feasibility"]) for v in per_body.values()), default=1)
    grid = np.full((len(bodies), n), np.nan)
    for i, v in enumerate(per_body.values()):
        for k, f in enumerate(v["feasibility"]):
            grid[i, k] = 0.0 if not is_infeasible(f) else (2.0 if ("fallback" in f or "limits_exceeded" in f) else 1.0)
    fig, ax = plt.subplots(figsize=(max(6, 0.25 * n), 0.5 * len(bodies) + 1.5), dpi=110)
    ax.imshow(grid, aspect="auto", cmap="RdYlGn_r", vmin=0, vmax=2, interpolation="nearest")
    ax.set_yticks(range(len(bodies)), bodies, fontsize=8)
    ax.set_xlabel("plan index")
    ax.set_title(
        "Plan feasibility: green ok, yellow start velocity clipped, red fallback / limits exceeded", fontsize=9
    )
    fig.tight_layout()
    fig.savefig(run_dir / "feasibility.png")
    plt.close(fig)
    return "feasibility.png"
