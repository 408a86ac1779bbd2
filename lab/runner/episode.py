"""One closed-loop episode: plan at ``policy_hz``, time each plan with toppra, track it at ``control_hz``.

The loop follows DESIGN.md's data flow. Everything an episode produces is returned in an
:class:`EpisodeRecord`; failures (collision, stuck, timeout, a policy error, no valid task) are outcomes.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

import controllers
import robots
import scenes
from lab import policies, tasks
from lab.config.schema import ExperimentConfig
from lab.metrics.navigation import ndtw, path_length, spl
from lab.metrics.tracking import tracking_metrics
from lab.policies.base import PolicyError, PolicyUnreachableError
from lab.runner.perturb import Perturbations, apply_mass_mismatch
from lab.runner.planning import SETTLE_S, make_planner, stop_here
from lab.tasks.base import BodySpec, TaskSetupError
from lab.timing import parameterize
from lab.types import ALPHA_TASK, VALID_DIMS, WAYPOINT_DT, Observation, Outcome, RobotState

PolicyWrapper = Callable[..., Any]  # (policy, *, scene, task, robot) -> the policy the loop calls


@dataclass
class EpisodeRecord:
    """Everything one episode produced: outcome, scalar metrics, and the logs behind them."""

    index: int
    seed: int
    outcome: Outcome
    reason: str
    metrics: dict[str, float] = field(default_factory=dict)
    instruction: str = ""
    arrays: dict[str, np.ndarray] = field(default_factory=dict)  # time series for plots and storage
    plans: list[np.ndarray] = field(default_factory=list)  # world-frame waypoints (8, 4) of every plan
    frames: list[np.ndarray] = field(default_factory=list)  # tiled camera images, when video is on
    scene_info: dict[str, Any] = field(default_factory=dict)  # occupancy, objects, goal points for plots


@dataclass
class _StepLog:
    """What the loop accumulates: per control step (time, executed and reference poses, contact) and per plan."""

    t: list[float] = field(default_factory=list)
    executed: list[np.ndarray] = field(default_factory=list)
    reference: list[np.ndarray] = field(default_factory=list)
    contact: list[bool] = field(default_factory=list)
    collisions: int = 0  # contact episodes (rising edges), not steps
    fallbacks: int = 0
    start_clipped: int = 0
    plan_ms: list[float] = field(default_factory=list)
    plan_t: list[float] = field(default_factory=list)  # [s] observation time of every plan
    render_s: float = 0.0
    status: dict[str, int] = field(default_factory=dict)
    stopped: bool = False
    plan_status: list[str] = field(default_factory=list)  # timing status of every timed plan, in order
    plan_flags: list[str] = field(default_factory=list)  # its flags, comma-joined ("start_velocity_clipped", ...)

    def record(self, state: RobotState, reference: np.ndarray, touching: bool) -> None:
        self.collisions += int(touching and not (self.contact and self.contact[-1]))
        self.t.append(state.t)
        self.executed.append(state.pose.as_array())
        self.reference.append(reference)
        self.contact.append(touching)

    def count_plan(self, reference, ms: float) -> None:
        self.plan_ms.append(ms)
        self.status[reference.status] = self.status.get(reference.status, 0) + 1
        self.fallbacks += int(reference.is_fallback)
        self.start_clipped += int("start_velocity_clipped" in reference.flags)
        self.plan_status.append(str(reference.status))
        self.plan_flags.append(",".join(reference.flags))


def episode_seed(base_seed: int, index: int) -> int:
    """Seed of episode ``index``: independent of every other episode, so resumed runs match fresh ones."""
    return int(np.random.SeedSequence([base_seed, index]).generate_state(1)[0])


def run_episode(
    cfg: ExperimentConfig, index: int, record_video: bool = False, wrap_policy: PolicyWrapper | None = None
) -> EpisodeRecord:
    """Run episode ``index`` of ``cfg`` in a fresh world and return its record.

    Args:
        cfg: the experiment.
        index: episode index (selects the seed).
        record_video: keep the tiled camera frames.
        wrap_policy: called as ``wrap_policy(policy, scene=, task=, robot=)`` once the policy is built; returns
            the policy the loop uses (demonstration recorders wrap the expert this way).
    """
    seed = episode_seed(cfg.seed, index)
    scene = scenes.make(cfg.scene, seed)
    try:
        return _run(cfg, index, seed, scene, record_video, wrap_policy)
    finally:
        scene.close()


def _run(
    cfg: ExperimentConfig,
    index: int,
    seed: int,
    scene: Any,
    record_video: bool,
    wrap_policy: PolicyWrapper | None = None,
) -> EpisodeRecord:
    wall_start = time.perf_counter()
    robot = robots.make(cfg.robot, scene)
    try:
        task = tasks.make(cfg.task, scene, BodySpec.of(robot), np.random.default_rng([seed, 1]))
    except TaskSetupError as exc:
        return EpisodeRecord(index, seed, Outcome.SETUP_FAILED, str(exc))
    controller = controllers.make(cfg.controller or controllers.default_config(robot.default_controller))
    if hasattr(controller, "bind"):  # model-based controllers (SE(3), TVLQR) need the body's parameters
        controller.bind(robot)
    oracle = task.oracle()
    apply_mass_mismatch(robot, cfg.perturb.mass_scale)  # true mass off the nominal one the planner assumes
    robot.reset(task.start)
    controller.reset()
    rec = EpisodeRecord(index, seed, Outcome.TIMEOUT, "", instruction=task.instruction)
    try:
        policy = policies.make(cfg.policy, robot.family, seed)
        if wrap_policy is not None:
            policy = wrap_policy(policy, scene=scene, task=task, robot=robot)
        if cfg.metrics.predicted_collision:  # checks every plan against the depth point cloud it was made from
            from lab.metrics.predicted_collision import PredictedCollisionProbe

            policy = PredictedCollisionProbe(policy, cfg.metrics, robot)
        policy.reset(task.instruction, robot.rig, oracle=oracle)
    except PolicyError as exc:
        rec.outcome, rec.reason = Outcome.POLICY_ERROR, str(exc)
        return rec

    control_hz = cfg.runner.control_hz or controller.rate_hz
    dt = 1.0 / control_hz
    steps_per_plan = max(round(control_hz / cfg.runner.policy_hz), 1)
    max_steps = math.ceil(cfg.runner.max_time_s / dt)
    stuck_steps = round(cfg.runner.stuck_time_s / dt)
    max_reach = cfg.timing.max_reach or 4.0 * ALPHA_TASK[robot.family][0]

    log = _StepLog()
    # What the body's sensors and actuators get wrong (lab.runner.perturb): `seen` is the state the policy, the
    # timing and the controller get; `state`, the true one, judges the task. Identical without perturbations.
    perturb = Perturbations(cfg.perturb, seed, dt)
    state: RobotState = robot.state()
    seen = perturb.sense(state)
    log.record(state, state.pose.as_array(), False)
    task.update(state)
    reference = None
    # Sync: plan in zero simulated time (as ever). Async (latency, a remote policy): see lab.runner.planning.
    planner = make_planner(cfg.execution, cfg.policy.type, policy, steps_per_plan, dt, seed)
    unreachable: tuple[str, float] | None = None  # (why, time to end) once the policy cannot be reached
    for step in range(max_steps):
        if planner.wants_observation(step):
            t_render = time.perf_counter()
            frames = perturb.render(scene, robot.rig, state.pose)
            log.render_s += time.perf_counter() - t_render
            if record_video:
                rec.frames.append(np.concatenate([f.rgb for f in frames], axis=1))
            obs = Observation(state.t, frames, task.instruction, robot.rig, seen.pose, robot.family, seen.velocity)
            planner.submit(step, obs)
        arrival = planner.poll(step, state.t)
        if arrival is not None and isinstance(arrival.error, PolicyUnreachableError):
            # No server: brake to rest from the state now, hold, then end the episode saying why.
            reference = stop_here(seen, robot, cfg.timing)
            unreachable = (str(arrival.error), reference.t_end + SETTLE_S)
            if hasattr(controller, "set_reference"):
                controller.set_reference(reference)
        elif arrival is not None and arrival.error is not None:
            rec.outcome, rec.reason = Outcome.POLICY_ERROR, str(arrival.error)
            break
        elif arrival is not None:
            plan = arrival.plan
            rec.plans.append(plan.world())
            log.plan_t.append(plan.t_obs)
            if plan.is_stop():
                verdict = task.verdict(state, "stop") if hasattr(task, "verdict") else _stop_verdict(task, state)
                if verdict is not None:
                    log.stopped = True
                    rec.outcome, rec.reason = verdict
                    break
                # The task lets the episode go on (a follower waiting for its target): brake and hold.
            t_plan = time.perf_counter()
            reference = parameterize(
                plan, seen, robot.limits, cfg.timing, max_reach=max_reach, waypoint_dt=WAYPOINT_DT[robot.family]
            )
            log.count_plan(reference, 1e3 * (time.perf_counter() - t_plan))
            planner.log.applied(state.t, reference)
            if hasattr(controller, "set_reference"):  # controllers that plan over the whole reference
                controller.set_reference(reference)
        if reference is None:  # async: before the first plan arrives the body holds its start at rest
            reference = stop_here(seen, robot, cfg.timing)
            if hasattr(controller, "set_reference"):
                controller.set_reference(reference)
        robot.apply(perturb.actuate(controller.command(seen, reference.sample(state.t))))
        robot.advance(dt)
        scene.step_world(state.t + dt)
        state = robot.state()
        if not _finite(state):
            # The physics diverged (a non-finite wind, a blown-up contact): nothing downstream can judge a NaN
            # pose, so the episode ends here on its last finite state, with the body's own verdict if it has one.
            failure = robot.failure() if hasattr(robot, "failure") else None
            rec.outcome, rec.reason = failure or (Outcome.CRASHED, f"non-finite body state at t = {state.t:.2f} s")
            break
        seen = perturb.sense(state)
        task.update(state)
        touching = scene.in_collision(robot.body_id)
        ref_now = reference.sample(state.t)
        log.record(
            state, perturb.reference_row(reference, np.array([*ref_now.position, ref_now.yaw]), state.pose), touching
        )
        failure = robot.failure() if hasattr(robot, "failure") else None
        if failure is not None:  # the body's own verdict: crashed (UAV), fell (legged)
            rec.outcome, rec.reason = failure
            break
        if touching and cfg.runner.end_on_collision:
            rec.outcome, rec.reason = Outcome.COLLISION, f"collision at t = {state.t:.2f} s"
            break
        if not task.require_stop and task.in_goal(task.where(state.pose)):
            rec.outcome, rec.reason = Outcome.SUCCESS, "entered the goal region"
            break
        if unreachable is not None and state.t >= unreachable[1]:  # braked and held: end, saying why
            rec.outcome, rec.reason = Outcome.POLICY_UNREACHABLE, f"{unreachable[0]}; stopped safely"
            break
        if len(log.executed) > stuck_steps and (step + 1) % steps_per_plan == 0:
            # Stuck: the body stayed near where it was a window ago all through the window. Not the net
            # displacement alone, which a body exploring into a dead end and back (or round a loop) also zeroes.
            window = np.asarray(log.executed[-1 - stuck_steps :])[:, : task.dims]
            moved = float(np.max(np.linalg.norm(window - window[0], axis=1)))
            if moved < cfg.runner.stuck_distance:
                rec.outcome = Outcome.STUCK
                rec.reason = f"stayed within {moved:.2f} m for the last {cfg.runner.stuck_time_s:g} s"
                break
    else:
        rec.reason = f"no stop within {cfg.runner.max_time_s} s"
        verdict = task.verdict(state, "time_up") if hasattr(task, "verdict") else None
        if verdict is not None:  # tasks that end by time (following a target): the task judges the end
            rec.outcome, rec.reason = verdict

    planner.close()
    rec.metrics, rec.arrays = _metrics(rec, log, task, robot, time.perf_counter() - wall_start)
    rec.metrics.update(perturb.metrics())  # odometry error, when it drifts
    rec.metrics.update(planner.metrics())  # requests, losses, measured policy latency (mean, p50, p99)
    rec.arrays.update(planner.log.arrays())
    rec.scene_info = _scene_info(scene, task)
    return rec


def _finite(state: RobotState) -> bool:
    """True when the state's time, pose and velocity are all finite numbers."""
    values = (state.t, *state.pose.as_array(), *state.velocity, state.yaw_rate)
    return all(math.isfinite(float(v)) for v in values)


def _stop_verdict(task: Any, state: RobotState) -> tuple[Outcome, str]:
    """The default rule on a stop plan: success inside the goal region, else stopped outside."""
    if task.in_goal(task.where(state.pose)):
        return Outcome.SUCCESS, "stop plan inside the goal"
    return Outcome.STOPPED_OUTSIDE, "stop plan outside the goal"


def _reference_path(task: Any, oracle: Any, start: np.ndarray) -> np.ndarray:
    """nDTW's reference: the task's own (a VLN instruction's route) when it has one, else the shortest path."""
    return task.reference_path() if hasattr(task, "reference_path") else oracle.shortest_path(start)


def _metrics(rec: EpisodeRecord, log: _StepLog, task: Any, robot: Any, wall: float):
    """The episode's scalar metrics and its time series."""
    oracle = task.oracle()
    t = np.asarray(log.t)
    executed, ref = np.asarray(log.executed), np.asarray(log.reference)
    # a policy that stops at once leaves only the start record: nothing was tracked, so no error either
    rows = slice(1, None) if len(executed) > 1 else slice(None)
    track = tracking_metrics(executed[rows], ref[rows], planar=not VALID_DIMS[robot.family][2])
    success = rec.outcome == Outcome.SUCCESS
    dims = task.dims
    walked = path_length(executed[:, :dims])
    start = task.where(task.start)
    shortest = oracle.shortest_path_length(start)
    metrics = {
        "success": float(success),
        "oracle_success": float(task.min_distance_seen <= task.success_radius),
        "spl": spl(success, shortest, walked),
        "navigation_error": task.distance_to_goal(executed[-1, :dims]),
        "ndtw": ndtw(_reference_path(task, oracle, start), executed[:, :dims]),
        "path_length": walked,
        "shortest_path": shortest,
        "collisions": float(log.collisions),
        "collided": float(log.collisions > 0),  # its mean over episodes is the collision rate CR
        "collision_steps": float(np.sum(log.contact)),
        "track_rmse_pos": track.rmse_pos,
        "track_max_pos": track.max_pos,
        "track_rmse_yaw": track.rmse_yaw,
        "timing_fallbacks": float(log.fallbacks),
        "timing_start_clipped": float(log.start_clipped),  # plans that could not start at the current velocity
        "plans": float(len(rec.plans)),
        "plan_ms_median": float(np.median(log.plan_ms)) if log.plan_ms else 0.0,
        "sim_time": float(t[-1]),
        "wall_time": wall,
        "real_time_factor": float(t[-1] / wall) if wall > 0 else 0.0,
        "render_ms_per_plan": 1e3 * log.render_s / max(len(rec.plans), 1),
        "stopped": float(log.stopped),
    }
    if hasattr(task, "episode_metrics"):  # task-specific figures (driving scores, tracking ratios, ...)
        metrics.update(task.episode_metrics(t, executed, rec.plans, log.plan_t))
    arrays = {"t": t, "executed": executed, "reference": ref, "collision": np.asarray(log.contact)}
    arrays["plan_status"] = np.asarray(log.plan_status, dtype=str)
    arrays["plan_flags"] = np.asarray(log.plan_flags, dtype=str)
    return metrics, arrays


def _scene_info(scene: Any, task: Any) -> dict[str, Any]:
    """What the top-down plot needs of the world and the goal."""
    oracle = task.oracle()
    return {
        "occupancy": scene.occupancy,
        "height_map": getattr(scene, "height_map", None),
        "dims": task.dims,
        "objects": scene.objects,
        "goal_points": task.goal_points(),
        "success_radius": task.success_radius,
        "goal_distance": oracle.target.distance if hasattr(oracle, "target") else None,  # 2-D field only
        "shortest_path": oracle.shortest_path(task.where(task.start)),
        "reference_path": task.reference_path() if hasattr(task, "reference_path") else None,
        "start": task.start,
    }
