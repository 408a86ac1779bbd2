"""An episode's metrics as registered measures (habitat-lab's measures idea).

A measure is a function of the finished episode (:class:`EpisodeView`) returning named figures; the
episode's metrics are every measure of :data:`MEASURES`, in order. Add one with :func:`register_measure`.
The task's own figures (:meth:`lab.protocols.Task.episode_metrics`) are one measure among them.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from lab.metrics.navigation import ndtw, path_length, spl
from lab.metrics.tracking import tracking_metrics
from lab.runner.steplog import StepLog
from lab.types import VALID_DIMS, Outcome


@dataclass
class EpisodeView:
    """A finished episode as the measures see it."""

    outcome: Outcome
    plans: list[np.ndarray]  # world-frame waypoints (8, 4) of every plan
    log: StepLog
    task: Any
    robot: Any
    wall: float  # [s] wall time of the episode

    @property
    def executed(self) -> np.ndarray:
        """Executed poses ``(K, 4)`` ``(x, y, z, yaw)``, one per control step (the start included)."""
        return np.asarray(self.log.executed)

    @property
    def start(self) -> np.ndarray:
        return self.task.where(self.task.start)


Measure = Callable[[EpisodeView], dict[str, float]]
MEASURES: list[tuple[str, Measure]] = []


def register_measure(name: str) -> Callable[[Measure], Measure]:
    """Decorator appending a measure to :data:`MEASURES` under ``name`` (a name once)."""

    def deco(fn: Measure) -> Measure:
        if any(n == name for n, _ in MEASURES):
            raise KeyError(f"measure '{name}' is already registered")
        MEASURES.append((name, fn))
        return fn

    return deco


def reference_path(task: Any, start: np.ndarray) -> np.ndarray:
    """nDTW's reference: the task's own (a VLN instruction's route) when it has one, else the shortest path."""
    own = task.reference_path()
    return own if own is not None else task.oracle().shortest_path(start)


@register_measure("navigation")
def navigation(ep: EpisodeView) -> dict[str, float]:
    """Success, oracle success, SPL, navigation error, nDTW, path lengths (Habitat / VLN-CE definitions)."""
    task, executed, dims = ep.task, ep.executed, ep.task.dims
    success = ep.outcome == Outcome.SUCCESS
    walked = path_length(executed[:, :dims])
    shortest = task.oracle().shortest_path_length(ep.start)
    return {
        "success": float(success),
        "oracle_success": float(task.min_distance_seen <= task.success_radius),
        "spl": spl(success, shortest, walked),
        "navigation_error": task.distance_to_goal(executed[-1, :dims]),
        "ndtw": ndtw(reference_path(task, ep.start), executed[:, :dims]),
        "path_length": walked,
        "shortest_path": shortest,
    }


@register_measure("collisions")
def collisions(ep: EpisodeView) -> dict[str, float]:
    """Contact episodes, whether any (its mean over episodes is the collision rate CR), contact steps."""
    return {
        "collisions": float(ep.log.collisions),
        "collided": float(ep.log.collisions > 0),
        "collision_steps": float(np.sum(ep.log.contact)),
    }


@register_measure("tracking")
def tracking(ep: EpisodeView) -> dict[str, float]:
    """How far the body was from its timed reference [m, rad]."""
    executed, ref = ep.executed, np.asarray(ep.log.reference)
    # a policy that stops at once leaves only the start record: nothing was tracked, so no error either
    rows = slice(1, None) if len(executed) > 1 else slice(None)
    track = tracking_metrics(executed[rows], ref[rows], planar=not VALID_DIMS[ep.robot.family][2])
    return {"track_rmse_pos": track.rmse_pos, "track_max_pos": track.max_pos, "track_rmse_yaw": track.rmse_yaw}


@register_measure("timing")
def timing(ep: EpisodeView) -> dict[str, float]:
    """toppra's fallbacks, plans that could not start at the current velocity, plans, planning time."""
    log = ep.log
    return {
        "timing_fallbacks": float(log.fallbacks),
        "timing_start_clipped": float(log.start_clipped),
        "plans": float(len(ep.plans)),
        "plan_ms_median": float(np.median(log.plan_ms)) if log.plan_ms else 0.0,
    }


@register_measure("clock")
def clock(ep: EpisodeView) -> dict[str, float]:
    """Simulated and wall time, their ratio, rendering cost per plan, whether the policy stopped."""
    sim = float(ep.log.t[-1])
    return {
        "sim_time": sim,
        "wall_time": ep.wall,
        "real_time_factor": float(sim / ep.wall) if ep.wall > 0 else 0.0,
        "render_ms_per_plan": 1e3 * ep.log.render_s / max(len(ep.plans), 1),
        "stopped": float(ep.log.stopped),
    }


@register_measure("task")
def task_figures(ep: EpisodeView) -> dict[str, float]:
    """The task's own figures (driving scores, tracking ratios, ...)."""
    return ep.task.episode_metrics(np.asarray(ep.log.t), ep.executed, ep.plans, ep.log.plan_t)


@register_measure("actuators")
def actuator_figures(ep: EpisodeView) -> dict[str, float]:
    """The body's own actuator figures where it has them (the A1's share of ticks at its motor envelope)."""
    figures = getattr(ep.robot, "actuator_metrics", None)
    return figures() if figures is not None else {}


def episode_metrics(ep: EpisodeView) -> dict[str, float]:
    """Every registered measure's figures, in registration order."""
    out: dict[str, float] = {}
    for _, measure in MEASURES:
        out.update(measure(ep))
    return out
