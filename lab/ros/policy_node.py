"""``navlab ros policy EXPERIMENT``: any lab policy as a ROS 2 node that plans from camera topics.

The node subscribes to ``/camera_<i>/image_raw`` (one per camera of the experiment's rig: azimuths, FoVs and
mount heights come from the experiment's ``robot`` section, the robot's own parameters), ``/odom`` and
``/instruction``; once every camera's image and the odometry of one stamp have arrived it builds the lab's
``Observation``, asks the experiment's policy (NavFoM in process, through ``navlab serve`` with ``policy: {type:
remote}``, or a baseline) and publishes the 8 waypoints as a ``nav_msgs/Path`` in ``odom`` on ``/plan``, stamped
with the observation's time. Policies that need the simulator's oracle (the expert) cannot run here.

With ``cmd_vel=True`` (bodies driven by velocity commands: the wheeled base, the quadruped) the node also does the
robot's side of the lab: each plan is timed by toppra under the body's limits from the odometry of its
observation, and at ``cmd_rate_hz`` the body's own controller turns the latest odometry and the reference into a
``geometry_msgs/Twist`` on ``/cmd_vel`` (time from the odometry's stamps: simulated in lockstep, the robot's
clock on a robot).
"""

from __future__ import annotations

import time
from concurrent.futures import Future, ThreadPoolExecutor
from pathlib import Path
from typing import Any

from lab.ros import messages
from lab.types import Observation

TWIST_CONTROLLERS = ("unicycle", "twist_tracker")  # controllers whose command is a TwistCommand (cmd_vel)
COMPUTE_KEPT = 256  # planned stamps whose compute time is kept for lab.ros.bridge (it pops each one it reads)


class RosPolicy:
    """The experiment's policy behind ROS topics (module docstring).

    Args:
        node: the ``rclpy`` node to subscribe and publish on.
        policy: a lab policy (:func:`lab.policies.make`).
        rig: the cameras its observations are built with (the robot's parameters).
        family: the body's family.
        tracker: the ``cmd_vel`` side (``from_experiment(..., cmd_vel=True)``), or None.
    """

    def __init__(self, node: Any, policy: Any, rig: Any, family: Any, tracker: Any = None) -> None:
        from nav_msgs.msg import Odometry
        from nav_msgs.msg import Path as PathMsg
        from rclpy.qos import DurabilityPolicy, QoSProfile
        from sensor_msgs.msg import Image
        from std_msgs.msg import String

        self.node, self.policy, self.rig, self.family, self.tracker = node, policy, rig, family, tracker
        self.oracle: Any = None  # in-process only: handed to policies that read the simulator (lab.ros.bridge)
        self.instruction: str | None = None
        self.plans = 0
        self.compute_ms: dict[int, float] = {}  # [ms] the policy's own time per planned stamp
        self._frames: dict[int, dict[int, Any]] = {}
        self._odom: dict[int, Any] = {}
        self._started = False
        latched = QoSProfile(depth=1, durability=DurabilityPolicy.TRANSIENT_LOCAL)
        self.plan = node.create_publisher(PathMsg, "plan", 10)
        # The model runs in a worker thread, one request at a time (a session's history grows in order): the
        # executor's thread stays free for the 50 Hz cmd_vel timer and for incoming frames while a plan is made;
        # an observation that finds a plan in flight is skipped, as the lab's asynchronous execution does.
        self._pool = ThreadPoolExecutor(max_workers=1, thread_name_prefix="navlab-ros-policy")
        self._in_flight: Future | None = None
        self._closed = False
        self.error: BaseException | None = None
        self.skipped = 0
        node.create_subscription(String, "instruction", self._on_instruction, latched)
        node.create_subscription(Odometry, "odom", self._on_odom, 10)
        for i in range(len(self.rig)):
            node.create_subscription(Image, f"camera_{i}/image_raw", lambda m, i=i: self._on_image(i, m), 10)

    @classmethod
    def from_experiment(
        cls,
        experiment: str | Path,
        node: Any,
        seed: int = 0,
        overrides: list[str] | None = None,
        cmd_vel: bool = False,
        cmd_rate_hz: float = 50.0,
    ) -> RosPolicy:
        """The experiment's policy (and, with ``cmd_vel``, its body's timing and controller) on ``node``."""
        from lab import policies
        from lab.config import ConfigError, load_experiment
        from lab.gym.env import _body_of

        cfg = load_experiment(experiment, overrides or [])
        if cfg.policy.type == "expert":
            raise ConfigError(
                "policy: the expert reads the simulator's oracle; over ROS use navfom, remote or a baseline"
            )
        rig, family = _body_of(cfg)
        tracker = _Tracker(cfg, node, cmd_rate_hz) if cmd_vel else None
        return cls(node, policies.make(cfg.policy, family, seed), rig, family, tracker)

    def _on_instruction(self, msg: Any) -> None:
        if msg.data != self.instruction:  # a new instruction is a new episode: the policy forgets its history
            self.instruction = msg.data
            self._started = False

    def _on_image(self, index: int, msg: Any) -> None:
        key = round(messages.seconds(msg.header.stamp) * messages.NANO)
        self._frames.setdefault(key, {})[index] = messages.frame_of(msg)
        self._maybe_plan(key)

    def _on_odom(self, msg: Any) -> None:
        key = round(messages.seconds(msg.header.stamp) * messages.NANO)
        self._odom[key] = messages.state_of(msg)
        if self.tracker is not None:
            self.tracker.state = self._odom[key]
        self._maybe_plan(key)

    def _maybe_plan(self, key: int) -> None:
        frames = self._frames.get(key, {})
        if key not in self._odom or len(frames) < len(self.rig) or self.instruction is None:
            return
        state = self._odom.pop(key)
        self._frames.pop(key)
        for pending in (self._odom, self._frames):  # older stamps than a planned step are never needed
            for old in [k for k in pending if k < key]:
                del pending[old]
        if self._closed:
            return
        if self._in_flight is not None and not self._in_flight.done():
            self.skipped += 1
            return
        reset = not self._started or state.t == 0.0
        self._started = True
        obs = Observation(
            state.t,
            tuple(frames[i] for i in range(len(self.rig))),
            self.instruction,
            self.rig,
            state.pose,
            self.family,
            state.velocity,
        )
        self._in_flight = self._pool.submit(self._plan, obs, state, reset)
        self._in_flight.add_done_callback(self._report)

    def _report(self, future: Future) -> None:
        """A policy failure is logged and kept (``error``), never lost in the worker thread."""
        exc = future.exception()
        if exc is not None:
            self.error = exc
            self.node.get_logger().error(f"planning failed: {type(exc).__name__}: {str(exc)[:200]}")

    def _plan(self, obs: Observation, state: Any, reset: bool) -> None:
        """In the worker thread: ask the policy, publish the plan, hand it to the tracker."""
        if reset:
            self.policy.reset(obs.instruction, self.rig, oracle=self.oracle)
        t0 = time.perf_counter()
        plan = self.policy.act(obs)
        self.compute_ms[round(obs.t * messages.NANO)] = 1e3 * (time.perf_counter() - t0)
        if len(self.compute_ms) > COMPUTE_KEPT:  # a standalone node has no bridge popping them: keep it bounded
            del self.compute_ms[next(iter(self.compute_ms))]
        self.plan.publish(messages.path(plan.world(), state.t))
        self.plans += 1
        if self.tracker is not None:
            self.tracker.follow(plan, state)

    def close(self) -> None:
        self._closed = True  # frames still queued for this node's subscriptions are ignored from now on
        self._pool.shutdown(wait=True)
        self.policy.close()


class _Tracker:
    """The robot's side: toppra timing of each plan and the body's controller at ``rate_hz`` onto ``/cmd_vel``."""

    def __init__(self, cfg: Any, node: Any, rate_hz: float) -> None:
        from geometry_msgs.msg import Twist

        import controllers
        import robots
        import scenes
        from lab.config import ConfigError
        from lab.runner.episode import episode_seed

        scene = scenes.make(cfg.scene, episode_seed(cfg.seed, 0), 0)
        try:
            robot = robots.make(cfg.robot, scene)
            self.limits, self.family = robot.limits, robot.family
            self.controller = controllers.make(cfg.controller or controllers.default_config(robot.default_controller))
            self.controller.bind(robot)
        finally:
            scene.close()
        if robot.default_controller not in TWIST_CONTROLLERS:
            raise ConfigError(f"--cmd-vel drives velocity-commanded bodies (wheeled, quadruped), not {cfg.robot.type}")
        self.timing, self.twist = cfg.timing, Twist
        self.cmd = node.create_publisher(Twist, "cmd_vel", 10)
        self.reference: Any = None
        self.state: Any = None
        self.commands = 0
        node.create_timer(1.0 / rate_hz, self.tick)

    def follow(self, plan: Any, state: Any) -> None:
        from lab.timing import parameterize
        from lab.types import WAYPOINT_DT

        self.reference = parameterize(plan, state, self.limits, self.timing, waypoint_dt=WAYPOINT_DT[self.family])
        self.controller.set_reference(self.reference)

    def tick(self) -> None:
        """One controller step on the latest odometry (nothing before the first plan)."""
        if self.reference is None or self.state is None:
            return
        command = self.controller.command(self.state, self.reference.sample(self.state.t))
        msg = self.twist()
        msg.linear.x, msg.linear.y, msg.angular.z = float(command.vx), float(command.vy), float(command.wz)
        self.cmd.publish(msg)
        self.commands += 1
