"""One closed-loop episode: plan at ``policy_hz``, time each plan with toppra, track it at ``control_hz``.

The data flow is docs/architecture.md's. The loop builds the episode's parts from their registries, then at
every control step: observe and plan when the execution mode asks (:mod:`lab.runner.execution`), time a plan
that arrived, command the body, step physics and the world, record, and ask the end rules
(:mod:`lab.runner.end_rules`). Metrics come from the registered measures (:mod:`lab.runner.measures`).
Everything an episode produces is returned in an :class:`EpisodeRecord`; failures (collision, stuck, timeout,
a policy error, no valid task) are outcomes.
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
from lab.policies.base import PolicyError, PolicyUnreachableError
from lab.runner.end_rules import StepView, diverged, end_rules, first_verdict
from lab.runner.execution import SETTLE_S, Arrival, make_planner, stop_here
from lab.runner.measures import EpisodeView, episode_metrics
from lab.runner.perturb import Perturbations, PerturbedBody, PerturbedCameras
from lab.runner.steplog import StepLog
from lab.tasks.base import BodySpec, TaskSetupError
from lab.timing import parameterize
from lab.types import ALPHA_TASK, WAYPOINT_DT, Observation, Outcome, RobotState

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
    scene = scenes.make(cfg.scene, seed, index)
    try:
        return _run(cfg, index, seed, scene, record_video, wrap_policy)
    finally:
        scene.close()


def _run(cfg, index, seed, scene, record_video, wrap_policy) -> EpisodeRecord:
    wall_start = time.perf_counter()
    robot = robots.make(cfg.robot, scene)
    try:
        task = tasks.make(cfg.task, scene, BodySpec.of(robot), np.random.default_rng([seed, 1]))
    except TaskSetupError as exc:
        return EpisodeRecord(index, seed, Outcome.SETUP_FAILED, str(exc))
    controller = controllers.make(cfg.controller or controllers.default_config(robot.default_controller))
    controller.bind(robot)  # model-based controllers (SE(3), TVLQR) read the body's parameters
    oracle = task.oracle()
    if cfg.perturb.mass_scale != 1.0:  # true mass off the nominal one the planner and controller assume
        robot.scale_mass(cfg.perturb.mass_scale)
    robot.reset(task.start)
    controller.reset()
    rec = EpisodeRecord(index, seed, Outcome.TIMEOUT, "", instruction=task.instruction)
    try:
        policy = _make_policy(cfg, robot, seed, scene, task, wrap_policy)
        policy.reset(task.instruction, robot.rig, oracle=oracle)
    except PolicyError as exc:
        rec.outcome, rec.reason = Outcome.POLICY_ERROR, str(exc)
        return rec
    loop = _Loop(cfg, seed, scene, robot, task, controller, policy, rec, record_video)
    loop.run()
    loop.finish(time.perf_counter() - wall_start)
    return rec


def _make_policy(cfg, robot, seed, scene, task, wrap_policy) -> Any:
    """The policy the loop calls: the configured one inside its wrappers (recorders, the collision probe)."""
    policy = policies.make(cfg.policy, robot.family, seed)
    if wrap_policy is not None:
        policy = wrap_policy(policy, scene=scene, task=task, robot=robot)
    if cfg.metrics.predicted_collision:  # checks every plan against the depth point cloud it was made from
        from lab.metrics.predicted_collision import PredictedCollisionProbe

        policy = PredictedCollisionProbe(policy, cfg.metrics, robot)
    return policy


class _Loop:
    """The control loop of one episode, its parts built (see the module docstring)."""

    def __init__(self, cfg, seed, scene, robot, task, controller, policy, rec, record_video) -> None:
        self.cfg, self.scene, self.robot, self.task = cfg, scene, robot, task
        self.controller, self.rec, self.record_video = controller, rec, record_video
        control_hz = cfg.runner.control_hz or controller.rate_hz
        self.dt = 1.0 / control_hz
        self.steps_per_plan = max(round(control_hz / cfg.runner.policy_hz), 1)
        self.max_steps = math.ceil(cfg.runner.max_time_s / self.dt)
        self.max_reach = cfg.timing.max_reach or 4.0 * ALPHA_TASK[robot.family][0]
        self.rules = end_rules(cfg.runner, self.dt, self.steps_per_plan)
        self.log = StepLog()
        # What the body's sensors and actuators get wrong (lab.runner.perturb): `seen` is the state the policy,
        # the timing and the controller get; `state`, the true one, judges the task. Identical without them.
        self.perturb = Perturbations(cfg.perturb, seed, self.dt)
        self.body = PerturbedBody(robot, self.perturb)
        self.cameras = PerturbedCameras(scene, self.perturb)
        self.state: RobotState = robot.state()
        self.seen = self.body.sensed_state(self.state)
        self.log.record(self.state, self.state.pose.as_array(), False)
        task.update(self.state)
        self.reference: Any = None
        # Sync: plan in zero simulated time (as ever). Async (latency, a remote policy): lab.runner.execution.
        self.planner = make_planner(cfg.execution, cfg.policy.type, policy, self.steps_per_plan, self.dt, seed)
        self.unreachable: tuple[str, float] | None = None  # (why, time to end) once the policy cannot be reached

    def run(self) -> None:
        """Step until an end rule or event ends the episode, or time runs out (the task judges that end)."""
        for step in range(self.max_steps):
            if self.planner.wants_observation(step):
                self._observe(step)
            verdict = self._take_plan(self.planner.poll(step, self.state.t))
            if verdict is None:
                verdict = self._control_step(step)
            if verdict is not None:
                self.rec.outcome, self.rec.reason = verdict
                return
        self.rec.reason = f"no stop within {self.cfg.runner.max_time_s} s"
        verdict = self.task.verdict(self.state, "time_up")
        if verdict is not None:  # tasks that end by time (following a target): the task judges the end
            self.rec.outcome, self.rec.reason = verdict

    def _observe(self, step: int) -> None:
        """Render the cameras (through the perturbations) and hand the observation to the planner."""
        t_render = time.perf_counter()
        frames = self.cameras.render(self.robot.rig, self.state.pose)
        self.log.render_s += time.perf_counter() - t_render
        if self.record_video:
            self.rec.frames.append(np.concatenate([f.rgb for f in frames], axis=1))
        robot, seen = self.robot, self.seen
        obs = Observation(
            self.state.t, frames, self.task.instruction, robot.rig, seen.pose, robot.family, seen.velocity
        )
        self.planner.submit(step, obs)

    def _follow(self, reference: Any) -> None:
        self.reference = reference
        self.controller.set_reference(reference)  # for controllers that plan over the whole reference

    def _take_plan(self, arrival: Arrival | None) -> tuple[Outcome, str] | None:
        """Time an arrived plan and make it the reference; the stop plan asks the task for its verdict."""
        if arrival is None:
            return None
        if isinstance(arrival.error, PolicyUnreachableError):
            # No server: brake to rest from the state now, hold, then end the episode saying why.
            self._follow(stop_here(self.seen, self.robot, self.cfg.timing))
            self.unreachable = (str(arrival.error), self.reference.t_end + SETTLE_S)
            return None
        if arrival.error is not None:
            return Outcome.POLICY_ERROR, str(arrival.error)
        plan = arrival.plan
        self.rec.plans.append(plan.world())
        self.log.plan_t.append(plan.t_obs)
        if plan.is_stop():
            verdict = self.task.verdict(self.state, "stop")
            if verdict is not None:
                self.log.stopped = True
                return verdict
            # The task lets the episode go on (a follower waiting for its target): brake and hold.
        t_plan = time.perf_counter()
        family = self.robot.family
        reference = parameterize(
            plan,
            self.seen,
            self.robot.limits,
            self.cfg.timing,
            max_reach=self.max_reach,
            waypoint_dt=WAYPOINT_DT[family],
        )
        self.log.count_plan(reference, 1e3 * (time.perf_counter() - t_plan))
        self.planner.log.applied(self.state.t, reference)
        self._follow(reference)
        return None

    def _control_step(self, step: int) -> tuple[Outcome, str] | None:
        """Command the body, step physics and the world, record, and ask the end rules."""
        if self.reference is None:  # async: before the first plan arrives the body holds its start at rest
            self._follow(stop_here(self.seen, self.robot, self.cfg.timing))
        robot, reference = self.body, self.reference
        robot.apply(self.controller.command(self.seen, reference.sample(self.state.t)))
        robot.advance(self.dt)
        self.scene.step_world(self.state.t + self.dt)
        state = robot.state()
        verdict = diverged(robot, state)
        if verdict is not None:
            return verdict
        self.state, self.seen = state, robot.sensed_state(state)
        self.task.update(state)
        touching = self.scene.in_collision(robot.body_id)
        ref_now = reference.sample(state.t)
        row = np.array([*ref_now.position, ref_now.yaw])
        self.log.record(state, self.perturb.reference_row(reference, row, state.pose), touching)
        view = StepView(step, state, touching, self.log, self.task, robot, self.unreachable)
        return first_verdict(self.rules, view)

    def finish(self, wall: float) -> None:
        """Close the planner, then the metrics, time series and plot data of the record."""
        rec, log = self.rec, self.log
        self.planner.close()
        rec.metrics = episode_metrics(EpisodeView(rec.outcome, rec.plans, log, self.task, self.robot, wall))
        rec.metrics.update(self.perturb.metrics())  # odometry error, when it drifts
        rec.metrics.update(self.planner.metrics())  # requests, losses, measured policy latency (mean, p50, p99)
        rec.arrays = {
            "t": np.asarray(log.t),
            "executed": np.asarray(log.executed),
            "reference": np.asarray(log.reference),
            "collision": np.asarray(log.contact),
            "plan_status": np.asarray(log.plan_status, dtype=str),
            "plan_flags": np.asarray(log.plan_flags, dtype=str),
        }
        rec.arrays.update(self.planner.log.arrays())
        rec.scene_info = _scene_info(self.scene, self.task)


def _scene_info(scene: Any, task: Any) -> dict[str, Any]:
    """What the top-down plot needs of the world and the goal."""
    oracle = task.oracle()
    return {
        "occupancy": scene.occupancy,
        "height_map": scene.height_map,
        "dims": task.dims,
        "objects": scene.objects,
        "goal_points": task.goal_points(),
        "success_radius": task.success_radius,
        "goal_distance": oracle.distance_field(),  # 2-D field only
        "shortest_path": oracle.shortest_path(task.where(task.start)),
        "reference_path": task.reference_path(),
        "start": task.start,
    }
