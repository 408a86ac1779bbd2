"""Cross-embodiment study: the same recorded waypoint predictions executed by every body.

1. Record: one episode of ``record.experiment`` (by default the expert on the wheeled base in an apartment)
   with :class:`lab.policies.replay.ReplayRecorder`; its body-frame plans become a replay file (or give
   ``record.file``). The recording's own executed path, in its start frame, is the "source" path.
2. Execute: one sweep cell per body of ``bodies`` on ``base`` (an empty floor, so no body meets obstacles the
   recording did not), each with ``policy: replay`` on that file, through ``lab.sweep.run_sweep``; every body
   gets plan ``k`` at its ``k``-th planning tick, in its own body frame, then finishes the last plan.
3. Measure, per body: tracking error (RMSE, max) against its own timed reference, the gap to the source path
   (mean, max) and to the source's endpoint, collisions, per plan index whether the timing found the plan
   feasible (toppra status, fallbacks, start-velocity clipping, limits exceeded), limit saturation (share of time
   at >= ``saturation`` of a velocity, acceleration or yaw-rate limit, ``lab.studies.execution``), whether the
   replay finished (its own stop plan) or was cut short, and the time to complete.

Why task success is not in the headline: the replay is open loop. Its plans were predicted in another scene for
another goal, and ``run_sweep`` still needs a task, so ``base.task`` draws a goal on the empty floor that no
replayed plan aims at; every body, the recording's own included, ends with the replay's stop plan wherever the
plans took it (``stopped_outside_goal``, SR 0). Replaying on the recording's own episode instead (same scene and
goal) would make success meaningful for the source body only: the other bodies would be scored on whether their
drift happened to miss the apartment's furniture and land within the goal radius, one bit that mixes execution
with scene luck, and the obstacles would end replays the plans never accounted for. The honest measure of "got
where the source got" is the end gap itself, with ``ends at source end`` (end gap within the recorded task's
success radius) as its yes/no form. So the headline (``execution_gap``) reports execution fidelity only, and the
episode outcome against the random goal goes to a secondary table, ``episode_end``, titled as not a study measure
(a collision, fall or timeout there is also the ``replay: cut short`` of the headline).

Writes ``execution_gap.{md,csv}`` (the headline), ``feasibility.{md,csv}`` (per plan index and body),
``episode_end.{md,csv}``, ``paths.png`` (executed paths overlaid in the start frame), ``tracking_error.png``
(error against time per body), ``feasibility.png`` and ``study_report.{md,html}`` into the sweep's run directory.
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


def cell_base(study: dict[str, Any], replay_file: str | Path) -> dict[str, Any]:
    """The experiment tree under every body's cell: ``base`` replaying ``replay_file`` (``lab.studies.schema``
    validates the same tree)."""
    name = study.get("name", "cross_embodiment")
    return deep_merge(study["base"], {"name": name, "policy": {"type": "replay", "file": str(replay_file)}})


FINISHED = ("success", "stopped_outside_goal")  # the replay's own stop plan ended the episode

HEADLINE_COLUMNS = [
    "body",
    "recording's body",
    "track RMSE [m]",
    "track max [m]",
    "yaw RMSE [rad]",
    "path gap mean [m]",
    "path gap max [m]",
    "end gap [m]",
    "ends at source end",
    "collisions",
    "infeasible plans",
    "fallbacks",
    "start clipped",
    "sat v",
    "sat a",
    "sat yaw rate",
    "plans",
    "replay",
    "time to complete [s]",
]
EPISODE_END_COLUMNS = ["body", "outcome", "reason", "SR vs random goal", "distance to random goal [m]"]


def body_measures(
    label: str,
    row: dict[str, Any],
    arrays: dict[str, np.ndarray],
    source: np.ndarray | None,
    sat: dict[str, float],
    flying: bool,
    is_source: bool,
    end_radius: float,
) -> dict[str, Any]:
    """What the study measures of one body's replay (its sweep row, episode arrays, limit saturation)."""
    m = row["metrics"]
    path = in_start_frame(arrays["executed"])
    gap_mean, gap_max, end_gap = path_gap(path, source) if source is not None else (np.nan, np.nan, np.nan)
    feas = plan_feasibility(arrays)
    outcome = str(row["outcome"])
    return {
        "body": label,
        "is_source": is_source,
        "track_rmse": float(m["track_rmse_pos"]),
        "track_max": float(m["track_max_pos"]),
        "yaw_rmse": yaw_error_rms(arrays),
        "gap_mean": gap_mean,
        "gap_max": gap_max,
        "end_gap": end_gap,
        "at_source_end": None if np.isnan(end_gap) else bool(end_gap <= end_radius),
        "collisions": int(m["collisions"]),
        "infeasible": sum(is_infeasible(f) for f in feas),
        "fallbacks": int(m["timing_fallbacks"]),
        "start_clipped": int(m["timing_start_clipped"]),
        "sat": sat,
        "plans": int(m["plans"]),
        "finished": outcome in FINISHED,
        "time": float(m["sim_time"]),
        "outcome": outcome,
        "reason": str(row.get("reason", "")),
        "success": float(m.get("success", np.nan)),
        "goal_distance": float(m.get("navigation_error", np.nan)),
        # for the plots and the feasibility table
        "arrays": arrays,
        "path": path,
        "feasibility": feas,
        "flying": flying,
    }


def headline_table(measures: list[dict[str, Any]], note: str = "") -> Table:
    """``execution_gap``: how faithfully each body executed the same plans (one row per body)."""
    table = Table(
        "execution_gap", "Execution fidelity per body: the same plans on every body", HEADLINE_COLUMNS, note=note
    )
    for v in measures:
        at_end = v["at_source_end"]
        table.rows.append(
            [
                v["body"],
                "yes" if v["is_source"] else "no",
                v["track_rmse"],
                v["track_max"],
                v["yaw_rmse"],
                v["gap_mean"],
                v["gap_max"],
                v["end_gap"],
                "-" if at_end is None else ("yes" if at_end else "no"),
                v["collisions"],
                v["infeasible"],
                v["fallbacks"],
                v["start_clipped"],
                v["sat"]["sat_v"],
                v["sat"]["sat_a"],
                v["sat"]["sat_yaw_rate"],
                v["plans"],
                "finished" if v["finished"] else f"cut short: {v['outcome']}",
                v["time"],
            ]
        )
    return table


def episode_end_table(measures: list[dict[str, Any]]) -> Table:
    """``episode_end``: each replay's episode outcome against the sweep task's random goal (not a measure of the
    study: no plan aims at that goal)."""
    table = Table(
        "episode_end",
        "Episode end against the sweep task's random goal (NOT a study measure: no replayed plan aims at it)",
        EPISODE_END_COLUMNS,
        note="The runner needs a task, so base.task draws a goal the recording never saw. A replay ends with its own "
        "stop plan wherever the plans took it: stopped_outside_goal, or success only where that point happens to lie "
        "within the goal's radius; SR and the distance to that goal say nothing about execution. Any other outcome "
        "(collision, fell, timeout, stuck) cut the replay short: the headline's replay column.",
    )
    for v in measures:
        table.rows.append([v["body"], v["outcome"], v["reason"], v["success"], v["goal_distance"]])
    return table


def _end_radius(record_spec: dict[str, Any]) -> float:
    """The success radius of the recorded experiment's task (1 m when it has none or there is no experiment)."""
    task = (record_spec.get("experiment") or {}).get("task") or {}
    return float(task.get("success_radius", 1.0))


def _source_robot(record_spec: dict[str, Any]) -> dict[str, Any] | None:
    if record_spec.get("file") or not record_spec.get("experiment"):
        return None
    return validate(record_spec["experiment"]).robot.model_dump()


def run(study: dict[str, Any], out: str | Path | None = None, **sweep_args: Any) -> Path:
    """Run the study (module docstring); returns the run directory. ``sweep_args`` go to ``run_sweep``."""
    from lab.sweep.execute import cell_dir, run_sweep
    from lab.sweep.expand import Cell

    name = study.get("name", "cross_embodiment")
    root = Path(out or study.get("out", "runs"))
    replay_file, source = record(study["record"], root, name)
    recording = read_replay(replay_file)
    base = cell_base(study, replay_file)
    chosen = study.get("run_bodies") or list(study["bodies"])
    cells = [Cell(i, dict(study["bodies"][b]), b) for i, b in enumerate(chosen)]
    result = run_sweep(base, root, cells=cells, name=name, **sweep_args)
    run_dir = result.run_dir
    fraction = study.get("saturation", 0.95)
    end_radius = _end_radius(study["record"])
    source_robot = _source_robot(study["record"])

    measures = []
    for cell, cfg in zip(result.cells, result.configs, strict=True):
        row = next(r for r in result.rows if r["cell"] == cell.index and r["episode"] == 0)
        arrays = load_episode(cell_dir(run_dir, cell.index) / "episodes" / "00000.npz")
        flying = bool(VALID_DIMS[_family(cfg)][2])
        sat = saturation(arrays["t"], arrays["executed"], _limits(cfg), fraction, flying=flying)
        is_source = source_robot is not None and cfg.robot.model_dump() == source_robot
        measures.append(body_measures(cell.label, row, arrays, source, sat, flying, is_source, end_radius))
    note = (
        f"{len(recording.plans)} recorded plans ({recording.source}), scale {base['policy'].get('scale', 'metric')}. "
        "track: executed against the body's own timed reference; path gap: each executed point to the recording's "
        "executed path, start frame; end gap: final position to the recording's endpoint; ends at source end: end "
        f"gap <= {end_radius:g} m (the recorded task's success radius); sat: share of time at >= {fraction:g} of "
        "a limit; plans: planning ticks answered (recorded plans, finish ticks, the stop); replay: finished (its "
        "own stop) or cut short by the episode's outcome"
    )
    gap = headline_table(measures, note)
    ends = episode_end_table(measures)
    per_body = {v["body"]: v for v in measures}
    feas_table = _feasibility_table(per_body)
    figures = [
        _plot_paths(run_dir, per_body, source),
        _plot_errors(run_dir, per_body),
        _plot_feasibility(run_dir, per_body),
    ]
    intro = (
        f"The same {len(recording.plans)} waypoint predictions executed by {len(cells)} bodies on "
        f"{base['scene']['type']} ground. Every body gets plan k at its k-th planning tick, in its own body frame. "
        "The study measures execution, not navigation: no replayed plan aims at the sweep task's goal, so the "
        "success rate there (episode_end, and the generic report.html's SR / SPL) is not a result of this study."
    )
    write_report(run_dir, "Cross-embodiment execution gap", intro, [gap, feas_table, ends], figures)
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
        "infeasible: a fallback, start_velocity_clipped, limits_exceeded or retimed "
        "(duplicates: repeated waypoints dropped)",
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
