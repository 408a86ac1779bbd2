"""Sim-to-real perturbations in the closed loop: what the body's sensors, actuators and model get wrong.

The episode loop (``lab.runner.episode``) sees the body through :class:`PerturbedBody` (Gymnasium's wrapper
idea: the body with imperfect sensors and actuators) and the world's cameras through :class:`PerturbedCameras`;
both draw on one :class:`Perturbations` per episode, at four places:

- :meth:`Perturbations.render`: frames are rendered from a rig whose cameras are offset by the extrinsic error
  (``perturb.camera``), then Gaussian noise is added to the RGB (``image_noise_std``, intensity units) and the
  depth (``depth_noise_std`` [m]). The observation still carries the nominal rig: the policy believes its
  calibration.
- :meth:`Perturbations.sense`: the state the policy, the timing and the controller see. With odometry drift the
  pose is dead-reckoned from the true motion of every control step plus a seeded random walk in the body
  frame (x, y, yaw), whose standard deviation grows with the square root of the distance travelled and of the
  time elapsed. Velocities are rotated by the heading error. The true state still judges the task.
- :meth:`Perturbations.actuate`: the command the body receives passes a first-order lag (time constant
  ``actuator.lag_s``) and a pure delay of whole control steps (``actuator.delay_s``). Commands are frozen
  dataclasses of floats or tuples of floats (``lab.types``); every such field is filtered, whatever the family.
- :meth:`Perturbations.reference_row`: with drift the reference lives in the odometry frame; it is mapped into
  the world with the odometry-to-world transform of the moment each reference first took over, so tracking
  error is the physical distance from the path the body was asked to follow (drift since that moment counts,
  drift before it does not: that shows in the task metrics).
- mass mismatch is the body's own :meth:`lab.protocols.Embodiment.scale_mass`: the true mass and inertia are
  scaled after the body is built, while the planner's limits and the controller's model stay the nominal ones
  (wheeled: the chassis in PyBullet; UAV: Drake's plant rebuilt with the scaled frame).

Every hook returns its input unchanged when its knob is at the default, so a run with the default section is
the same run, bit for bit, as one without it. Draws come from generators seeded with
``(perturb.seed, episode seed, stream)``, one stream per knob, so changing one knob leaves the others' draws
alone (common random numbers across a sweep's cells).
"""

from __future__ import annotations

import dataclasses
import math
from collections import deque
from typing import Any

import numpy as np

from lab.config.schema import PerturbationConfig
from lab.protocols import Embodiment
from lab.types import Command, Frame, Pose, Rig, RobotState, wrap_angle

_STREAM_IMAGE, _STREAM_DRIFT = 11, 12  # generator streams of the knobs that draw


class ActuatorFilter:
    """First-order lag and pure delay on every numeric field of a command dataclass.

    The lag is the exact discretisation of ``tau y' = u - y`` for a command held over one control period ``dt``:
    ``y <- y + (1 - exp(-dt / tau)) (u - y)``. The delay holds back commands by ``round(delay_s / dt)`` steps; the
    first command fills the line, so a body starting at rest keeps its rest command (a hovering UAV its hover
    thrusts) instead of receiving zeros.

    Args:
        lag_s: Time constant [s]; 0 is no lag.
        delay_s: Delay [s], rounded to whole control steps.
        dt: Control period [s].
    """

    def __init__(self, lag_s: float, delay_s: float, dt: float) -> None:
        self.alpha = 1.0 - math.exp(-dt / lag_s) if lag_s > 0 else 1.0
        self.steps = round(delay_s / dt)
        self._line: deque[Command] = deque()
        self._state: Command | None = None

    def __call__(self, command: Command) -> Command:
        if self.steps:
            if not self._line:
                self._line.extend([command] * self.steps)
            self._line.append(command)
            command = self._line.popleft()
        if self.alpha < 1.0:
            self._state = command if self._state is None else _blend(self._state, command, self.alpha)
            command = self._state
        return command


def _blend(old: Any, new: Any, alpha: float) -> Any:
    """``old + alpha (new - old)`` field by field for a frozen dataclass of floats and float tuples."""
    if type(old) is not type(new):  # a body switching interfaces mid-episode: nothing to filter against
        return new
    changes = {}
    for f in dataclasses.fields(new):
        a, b = getattr(old, f.name), getattr(new, f.name)
        if isinstance(b, tuple):
            changes[f.name] = tuple(x + alpha * (y - x) for x, y in zip(a, b, strict=True))
        elif isinstance(b, int | float):
            changes[f.name] = a + alpha * (b - a)
    return dataclasses.replace(new, **changes)


class OdometryDrift:
    """Dead reckoning with a seeded random walk: integrates each step's true body-frame motion plus noise.

    Args:
        cfg: Drift rates.
        rng: The drift's generator.
    """

    def __init__(self, cfg: Any, rng: np.random.Generator) -> None:
        self.cfg = cfg
        self.rng = rng
        self._true: Pose | None = None
        self._t = 0.0  # [s] time of the last state
        self._odom: np.ndarray | None = None  # (x, y, yaw) of the odometry estimate

    def __call__(self, state: RobotState) -> RobotState:
        pose = state.pose
        if self._true is None:  # the first state: odometry starts exact
            self._true, self._t, self._odom = pose, state.t, np.array([pose.x, pose.y, pose.yaw])
            return state
        prev = self._true
        step = prev.to_body(np.array([pose.x, pose.y, pose.z, pose.yaw]))  # true motion in the last body frame
        dist, dt = math.hypot(step[0], step[1]), max(state.t - self._t, 0.0)
        c = self.cfg
        sd_xy = math.sqrt(c.xy_per_m**2 * dist + c.xy_per_s**2 * dt)
        sd_yaw = math.sqrt(c.yaw_per_m**2 * dist + c.yaw_per_s**2 * dt)
        nx, ny, nyaw = self.rng.standard_normal(3)  # three draws every step: the stream never depends on motion
        dx, dy, dyaw = step[0] + sd_xy * nx, step[1] + sd_xy * ny, step[3] + sd_yaw * nyaw
        x, y, yaw = self._odom
        cy, sy = math.cos(yaw), math.sin(yaw)
        self._odom = np.array([x + cy * dx - sy * dy, y + sy * dx + cy * dy, float(wrap_angle(yaw + dyaw))])
        self._true, self._t = pose, state.t
        return self.seen(state)

    def seen(self, state: RobotState) -> RobotState:
        """``state`` with the odometry pose and velocities rotated by the heading error."""
        x, y, yaw = self._odom
        err = float(wrap_angle(yaw - state.pose.yaw))
        c, s = math.cos(err), math.sin(err)

        def rot(v: tuple[float, float, float]) -> tuple[float, float, float]:
            return (c * v[0] - s * v[1], s * v[0] + c * v[1], v[2])

        pose = dataclasses.replace(state.pose, x=float(x), y=float(y), yaw=float(yaw))
        return dataclasses.replace(
            state, pose=pose, velocity=rot(state.velocity), angular_velocity=rot(state.angular_velocity)
        )

    def to_world(self, true: Pose) -> tuple[float, float, float]:
        """The odometry-to-world transform ``(dx, dy, dyaw)`` now (``true`` is the true pose)."""
        x, y, yaw = self._odom
        dyaw = float(wrap_angle(true.yaw - yaw))
        c, s = math.cos(dyaw), math.sin(dyaw)
        return (true.x - (c * x - s * y), true.y - (s * x + c * y), dyaw)


class Perturbations:
    """The episode's perturbations; see the module docstring.

    Args:
        cfg: The ``perturb`` section.
        episode_seed: Mixed into every draw.
        dt: Control period [s].
    """

    def __init__(self, cfg: PerturbationConfig, episode_seed: int, dt: float) -> None:
        self.cfg = cfg
        cam = cfg.camera
        self._extrinsic = (math.radians(cam.azimuth_deg), cam.height, math.radians(cam.pitch_deg))
        self._noisy = cfg.image_noise_std > 0 or cfg.depth_noise_std > 0
        self._image_rng = np.random.default_rng([cfg.seed, episode_seed, _STREAM_IMAGE])
        odo = cfg.odometry
        drifting = any(v > 0 for v in (odo.xy_per_m, odo.yaw_per_m, odo.xy_per_s, odo.yaw_per_s))
        drift_rng = np.random.default_rng([cfg.seed, episode_seed, _STREAM_DRIFT])
        self.drift = OdometryDrift(odo, drift_rng) if drifting else None
        act = cfg.actuator
        self.actuator = ActuatorFilter(act.lag_s, act.delay_s, dt) if act.lag_s > 0 or act.delay_s > 0 else None
        self._anchor: tuple[int, tuple[float, float, float]] | None = None  # (id of reference, transform)
        self._drift_err: list[float] = []

    # -- observation
    def render(self, scene: Any, rig: Rig, pose: Pose) -> tuple[Frame, ...]:
        """``scene.render`` from the miscalibrated rig, with pixel and depth noise."""
        if any(self._extrinsic):
            rig = self.true_rig(rig)
        frames = scene.render(rig, pose)
        if not self._noisy:
            return frames
        return tuple(self._add_noise(f) for f in frames)

    def true_rig(self, rig: Rig) -> Rig:
        """Where the cameras really are: ``rig`` offset by the extrinsic errors."""
        d_phi, d_h, d_pitch = self._extrinsic
        cams = tuple(
            dataclasses.replace(c, phi=c.phi + d_phi, height=c.height + d_h, pitch=c.pitch + d_pitch)
            for c in rig.cameras
        )
        return Rig(cams)

    def _add_noise(self, frame: Frame) -> Frame:
        rgb, depth = frame.rgb, frame.depth
        if self.cfg.image_noise_std > 0:
            noise = self._image_rng.normal(0.0, self.cfg.image_noise_std, rgb.shape)
            rgb = np.clip(np.rint(rgb + noise), 0, 255).astype(np.uint8)
        if self.cfg.depth_noise_std > 0 and depth is not None:
            noise = self._image_rng.normal(0.0, self.cfg.depth_noise_std, depth.shape)
            depth = np.maximum(depth + noise, 0.0).astype(np.float32)
        return Frame(rgb=rgb, depth=depth)

    # -- state estimate
    def sense(self, state: RobotState) -> RobotState:
        """The state the policy, the timing and the controller see (the true one without drift)."""
        if self.drift is None:
            return state
        seen = self.drift(state)
        self._drift_err.append(math.hypot(seen.pose.x - state.pose.x, seen.pose.y - state.pose.y))
        return seen

    def reference_row(self, reference: Any, row: np.ndarray, true: Pose) -> np.ndarray:
        """The logged reference ``row`` ``(x, y, z, yaw)`` in the world frame (see the module docstring)."""
        if self.drift is None:
            return row
        if self._anchor is None or self._anchor[0] != id(reference):
            self._anchor = (id(reference), self.drift.to_world(true))
        dx, dy, dyaw = self._anchor[1]
        c, s = math.cos(dyaw), math.sin(dyaw)
        return np.array([dx + c * row[0] - s * row[1], dy + s * row[0] + c * row[1], row[2], row[3] + dyaw])

    # -- actuation
    def actuate(self, command: Command) -> Command:
        """The command the body receives."""
        return command if self.actuator is None else self.actuator(command)

    def metrics(self) -> dict[str, float]:
        """Figures of the perturbations themselves (none when nothing drifts, so defaults add no keys)."""
        if self.drift is None:
            return {}
        err = np.asarray(self._drift_err) if self._drift_err else np.zeros(1)
        return {"odometry_error_final": float(err[-1]), "odometry_error_max": float(err.max())}


class PerturbedBody(Embodiment):
    """The body as the loop drives it: commands pass the actuator filter, :meth:`sensed_state` is what the policy,
    the timing and the controller see (:meth:`state` stays the true one, which judges the task). Every other
    attribute is the body's own.

    Args:
        body: the embodiment.
        perturbations: the episode's perturbations.
    """

    def __init__(self, body: Embodiment, perturbations: Perturbations) -> None:
        self.body, self.perturbations = body, perturbations

    def apply(self, command: Command) -> None:
        self.body.apply(self.perturbations.actuate(command))

    def sensed_state(self, state: RobotState) -> RobotState:
        """The sensed version of the true ``state`` just read (odometry drift; the state itself without)."""
        return self.perturbations.sense(state)

    def reset(self, pose: Pose) -> None:
        self.body.reset(pose)

    def advance(self, dt: float) -> None:
        self.body.advance(dt)

    def state(self) -> RobotState:
        return self.body.state()

    def failure(self) -> Any:
        return self.body.failure()

    def scale_mass(self, scale: float) -> None:
        self.body.scale_mass(scale)

    def __getattr__(self, name: str) -> Any:  # family, limits, rig, radius, body_id, ...: the body's
        return getattr(self.__dict__["body"], name)


class PerturbedCameras:
    """The scene's cameras with extrinsic errors and image noise (:meth:`Perturbations.render`).

    Args:
        scene: the world.
        perturbations: the episode's perturbations.
    """

    def __init__(self, scene: Any, perturbations: Perturbations) -> None:
        self.scene, self.perturbations = scene, perturbations

    def render(self, rig: Rig, pose: Pose) -> tuple[Frame, ...]:
        """Frames from the miscalibrated rig at ``pose``, with pixel and depth noise."""
        return self.perturbations.render(self.scene, rig, pose)
