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
from lab.estimation import make_estimation
from lab.policies.base import PolicyError, PolicyUnreachableError
from lab.results.video import VideoRecorder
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
    frames: list[np.ndarray] = field(default_factory=list)  # video frames (lab.results.video), when video is on
    observations: list[tuple[float, Any]] = field(default_factory=list)  # (t, camera frames), when output.bag is on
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
    loop, rec = start_episode(cfg, index, seed, scene, record_video, wrap_policy)
    if loop is None:
        return rec
    loop.run()
    loop.finish(time.perf_counter() - wall_start)
    return rec


def start_episode(
    cfg: ExperimentConfig,
    index: int,
    seed: int,
    scene: Any,
    record_video: bool = False,
    wrap_policy: PolicyWrapper | None = None,
    policy: Any = None,
) -> tuple[EpisodeLoop | None, EpisodeRecord]:
    """Build episode ``index``'s body, task, controller and policy in ``scene`` and its loop, ready to step.

    ``policy`` replaces the configured one (the Gymnasium environment feeds its actions this way). Returns
    ``(None, record)`` when the episode ends before its first step (no valid task, a policy that fails to reset);
    the record then holds that outcome.
    """
    robot = robots.make(cfg.robot, scene)
    try:
        task = tasks.make(cfg.task, scene, BodySpec.of(robot), np.random.default_rng([seed, 1]))
    except TaskSetupError as exc:
        return None, EpisodeRecord(index, seed, Outcome.SETUP_FAILED, str(exc))
    controller = controllers.make(cfg.controller or controllers.default_config(robot.default_controller))
    controller.bind(robot)  # model-based controllers (SE(3), TVLQR) read the body's parameters
    oracle = task.oracle()
    if cfg.perturb.mass_scale != 1.0:  # true mass off the nominal one the planner and controller assume
        robot.scale_mass(cfg.perturb.mass_scale)
    robot.reset(task.start)
    controller.reset()
    rec = EpisodeRecord(index, seed, Outcome.TIMEOUT, "", instruction=task.instruction)
    try:
        if policy is None:
            policy = _make_policy(cfg, robot, seed, scene, task, wrap_policy)
        policy.reset(task.instruction, robot.rig, oracle=oracle)
    except PolicyError as exc:
        rec.outcome, rec.reason = Outcome.POLICY_ERROR, str(exc)
        return None, rec
    return EpisodeLoop(cfg, seed, scene, robot, task, controller, policy, rec, record_video), rec


def _make_policy(cfg, robot, seed, scene, task, wrap_policy) -> Any:
    """The policy the loop calls: the configured one inside its wrappers (recorders, altitude hold, the collision
    probe)."""
    policy = policies.make(cfg.policy, robot.family, seed)
    if cfg.execution.transport == "ros":  # observations and plans travel as ROS 2 messages (lab.ros.bridge)
        from lab.ros.bridge import RosBridgePolicy

        policy = RosBridgePolicy(policy, robot.family)
    if wrap_policy is not None:
        policy = wrap_policy(policy, scene=scene, task=task, robot=robot)
    altitude = getattr(task, "hold_altitude", None)
    if altitude is not None:  # the protocol's UAV flown at its set altitude (lab.policies.altitude_hold)
        from lab.policies.altitude_hold import AltitudeHold

        policy = AltitudeHold(policy, altitude)
    if cfg.metrics.predicted_collision:  # checks every plan against the depth point cloud it was made from
        from lab.metrics.predicted_collision import PredictedCollisionProbe

        policy = PredictedCollisionProbe(policy, cfg.metrics, robot)
    return policy


class EpisodeLoop:
    """The control loop of one episode, its parts built (see the module docstring).

    :meth:`run` steps it to its end; a caller that supplies the observations' answers itself (the Gymnasium
    environment) steps it with :meth:`wants_observation`, :meth:`observe`, :meth:`tick` and :meth:`time_up`.
    """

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
        # With estimation, everything that reads the state reads the estimator's (lab.estimation).
        self.estimation = make_estimation(cfg.estimation, robot.family, self.dt, seed, self.seen)
        self.log.record(self.state, self.state.pose.as_array(), False)
        task.update(self.state)
        self.reference: Any = None
        # Sync: plan in zero simulated time (as ever). Async (latency, a remote policy): lab.runner.execution.
        self.planner = make_planner(cfg.execution, cfg.policy.type, policy, self.steps_per_plan, self.dt, seed)
        self.unreachable: tuple[str, float] | None = None  # (why, time to end) once the policy cannot be reached
        self._asked: tuple[int, bool] | None = None  # (step, answer) of the planner's last wants_observation
        self.video = _video_recorder(cfg, scene, robot, task) if record_video else None
        self._film()

    def run(self) -> None:
        """Step until an end rule or event ends the episode, or time runs out (the task judges that end)."""
        for step in range(self.max_steps):
            verdict = self.tick(step)
            if verdict is not None:
                self.rec.outcome, self.rec.reason = verdict
                return
        self.time_up()

    def tick(self, step: int, observation: Observation | None = None) -> tuple[Outcome, str] | None:
        """One control step: hand the planner an observation when it wants one (``observation``, or one rendered
        now), take a plan that is due, command the body and step the world. Returns the verdict ending the
        episode at this step, or None."""
        if self.wants_observation(step):
            self.planner.submit(step, observation if observation is not None else self.observe())
        verdict = self._take_plan(self.planner.poll(step, self.state.t))
        if verdict is None:
            verdict = self._control_step(step)
        return verdict

    def wants_observation(self, step: int) -> bool:
        """Whether control step ``step`` starts with an observation for the policy (asked of the planner once a
        step: an asynchronous planner counts the ticks it skips)."""
        if self._asked is None or self._asked[0] != step:
            self._asked = (step, self.planner.wants_observation(step))
        return self._asked[1]

    def time_up(self) -> None:
        """End the episode at ``runner.max_time_s``: a timeout, unless the task judges that end (a follower)."""
        self.rec.reason = f"no stop within {self.cfg.runner.max_time_s} s"
        verdict = self.task.verdict(self.state, "time_up")
        if verdict is not None:  # tasks that end by time (following a target): the task judges the end
            self.rec.outcome, self.rec.reason = verdict

    def observe(self) -> Observation:
        """Render the cameras (through the perturbations) into the observation the policy gets now."""
        t_render = time.perf_counter()
        frames = self.cameras.render(self.robot.rig, self.state.pose)
        self.log.render_s += time.perf_counter() - t_render
        if self.cfg.output.bag:  # the episode's bag carries every camera image (lab.ros.bags)
            self.rec.observations.append((self.state.t, frames))
        robot, seen = self.robot, self.seen
        return Observation(
            self.state.t, frames, self.task.instruction, robot.rig, seen.pose, robot.family, seen.velocity
        )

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
        if self.estimation is not None:
            self.seen = self.estimation.update(self.seen)
        self.task.update(state)
        touching = self.scene.in_collision(robot.body_id)
        ref_now = reference.sample(state.t)
        row = np.array([*ref_now.position, ref_now.yaw])
        self.log.record(state, self.perturb.reference_row(reference, row, state.pose), touching)
        self._film()
        view = StepView(step, state, touching, self.log, self.task, robot, self.unreachable)
        return first_verdict(self.rules, view)

    def _film(self) -> None:
        """Add a video frame when one is due (cameras re-rendered at the video's size, the plan in force)."""
        if self.video is None or not self.video.due(self.state.t):
            return
        frames = self.cameras.render(self.video.rig, self.state.pose)
        plan = self.rec.plans[-1] if self.rec.plans else None
        self.video.add(self.state.t, [f.rgb for f in frames], self.state.pose, plan)

    def finish(self, wall: float) -> None:
        """Close the planner, then the metrics, time series and plot data of the record."""
        rec, log = self.rec, self.log
        self.planner.close()
        rec.metrics = episode_metrics(EpisodeView(rec.outcome, rec.plans, log, self.task, self.robot, wall))
        rec.metrics.update(self.perturb.metrics())  # odometry error, when it drifts
        if self.estimation is not None:
            rec.metrics.update(self.estimation.metrics())  # est_position_rmse, est_yaw_rmse_deg, ...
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
        if self.video is not None:
            rec.frames = self.video.finish(rec.outcome.value, rec.reason)


def _video_recorder(cfg: ExperimentConfig, scene: Any, robot: Any, task: Any) -> VideoRecorder:
    """The episode's video: the rig's cameras at ``output.video_size`` beside the map inset."""
    size = cfg.output.video_size
    world = (scene.occupancy, scene.objects, task.goal_points()) if scene.occupancy is not None else None
    return VideoRecorder(robot.rig, task.instruction, world, cfg.output.video_fps, size)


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
