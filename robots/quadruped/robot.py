"""The quadruped body: a Drake template of the locomotion controller's twist response, an A1 mirror."""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from lab.protocols import Embodiment
from lab.types import Camera, Command, Family, Limits, Outcome, Pose, Rig, RobotState, TwistCommand, wrap_angle
from robots.quadruped.config import QuadrupedRobotConfig
from robots.quadruped.gait import GaitOffsets, leg_angles, offsets
from robots.quadruped.mirror import A1Mirror
from robots.quadruped.template import NX, TemplateParams, accelerations, make_system
from robots.rigs import rig_from_config

RADIUS = 0.40  # [m] disc covering the A1 mirror while it trots: rear knees reach 0.37 m behind, feet 0.16 m aside
LIMIT_MARGIN = 0.9  # declared limits are 90 % of the response model's: the tracker keeps some authority
Z_LIMITS = (0.05, 0.1)  # [m/s, m/s^2] vertical "limits": z is not commanded, Limits wants positives
CAMERA_HEIGHT = 0.30  # [m] above the floor point: the A1's head camera, on the front of the trunk
CAMERA_FORWARD = 0.15  # [m] just ahead of the trunk's front face, so the body stays out of view
CAMERA_PITCH_DEG = -10.0
_STEP_STRETCH = 1.0 + 1e-6  # max step a hair above the step, so round-off never adds a tiny extra step


def declared_limits(cfg: QuadrupedRobotConfig) -> Limits:
    """Heading-frame limits from the response model, with ``LIMIT_MARGIN``."""
    m = LIMIT_MARGIN
    return Limits(
        v_max=(m * cfg.speed_max[0], m * cfg.speed_max[1], Z_LIMITS[0]),
        a_max=(m * cfg.accel_max[0], m * cfg.accel_max[1], Z_LIMITS[1]),
        yaw_rate_max=m * cfg.yaw_rate_max,
        yaw_acc_max=m * cfg.yaw_acc_max,
    )


def default_rig() -> Rig:
    """One 128x128, 90 deg front camera at the A1's head, pitched -10 deg."""
    pitch = math.radians(CAMERA_PITCH_DEG)
    return Rig((Camera(height=CAMERA_HEIGHT, pitch=pitch, forward_offset=CAMERA_FORWARD),))


def checked_twist(command: Command, body: str) -> TwistCommand:
    """``command`` if it is a finite ``TwistCommand``; the legged bodies take nothing else.

    Raises:
        TypeError: For anything but a ``TwistCommand``.
        ValueError: For a command with a non-finite component.
    """
    if not isinstance(command, TwistCommand):
        raise TypeError(f"{body} takes a TwistCommand, got {type(command).__name__}")
    if not all(math.isfinite(v) for v in (command.vx, command.vy, command.wz)):
        raise ValueError(f"non-finite command {command}")
    return command


class QuadrupedRobot(Embodiment):
    """A quadruped driven by ``TwistCommand`` (body-frame vx, vy, wz) through its locomotion controller.

    Dynamics: the template of ``robots.quadruped.template`` in a Drake ``Simulator`` (third-order Runge-Kutta,
    fixed step ``1 / physics_hz``). The reported pose is the floor point below the trunk origin, plus the
    trot's sway (body y) and bob (z), with the gait's and the acceleration's roll and pitch; ``velocity`` is
    the gait-averaged world velocity (what the locomotion controller's odometry reports), ``angular_velocity``
    its yaw rate about world z. ``failure()`` reports a fall, sticky until ``reset``.

    Args:
        cfg: The robot's config section.
        scene: Any object with ``client`` (a PyBullet client id); the A1 mirror is added to that client.
    """

    family = Family.INDOOR
    default_controller = "twist_tracker"
    fidelity = "template"

    def __init__(self, cfg: QuadrupedRobotConfig, scene: Any) -> None:
        from pydrake.systems.analysis import ResetIntegratorFromFlags, Simulator

        self.cfg = cfg
        self.scene = scene
        self.client: int = scene.client
        self.physics_dt = 1.0 / cfg.physics_hz
        self.radius = RADIUS
        self.limits = Limits(**cfg.limits.model_dump()) if cfg.limits is not None else declared_limits(cfg)
        self.rig = rig_from_config(cfg.cameras) if cfg.cameras else default_rig()
        self.params = TemplateParams(cfg)
        self.system = make_system(self.params)
        self.simulator = Simulator(self.system)
        ResetIntegratorFromFlags(self.simulator, "runge_kutta3", self.physics_dt * _STEP_STRETCH)
        self.simulator.get_mutable_integrator().set_fixed_step_mode(True)
        self.context = self.simulator.get_mutable_context()
        self.mirror = A1Mirror(self.client)
        self.body_id = self.mirror.body_id
        self.command = TwistCommand(0.0)
        self._steps = 0  # physics steps since reset: the clock is steps * physics_dt, never drifting
        self._t_goal = 0.0  # [s] the time callers asked to advance to
        self._z0 = 0.0  # [m] floor height under the body (the reset pose's z)
        self._fall: tuple[Outcome, str] | None = None
        self._cache: tuple | None = None  # ((steps, command), state, offsets) of the last query
        self.reset(Pose())

    # -- Embodiment protocol
    def reset(self, pose: Pose) -> None:
        """Stand at rest at ``pose`` (x, y, yaw; z is the floor under the feet), command zero, clock 0 s."""
        self.context.SetTime(0.0)
        x0 = np.zeros(NX)
        x0[:3] = (pose.x, pose.y, pose.yaw)
        self.context.SetContinuousState(x0)
        self._z0 = pose.z
        self._steps, self._t_goal, self._fall, self._cache = 0, 0.0, None, None
        self.apply(TwistCommand(0.0))
        self.simulator.Initialize()
        self._check_fall()
        self._sync()

    def apply(self, command: Command) -> None:
        """Hold ``command`` until the next call (the model clips it to the gait's speed range).

        Raises:
            TypeError: For anything but a ``TwistCommand``.
            ValueError: For a command with a non-finite component.
        """
        self.command = checked_twist(command, type(self).__name__)
        self.system.get_input_port(0).FixValue(self.context, np.array([command.vx, command.vy, command.wz]))

    def advance(self, dt: float) -> None:
        """Integrate to the requested time to within half a physics step (remainders carry to the next call).

        A fall is checked at both ends of the stretch. That catches the tilt's peaks: under a held command
        the commanded acceleration ``clip((u - v) / tau)`` only shrinks as the velocity approaches ``u``, so its
        tilt is largest at the start, and the centripetal part (growing with speed) largest at the end.
        """
        if dt < 0:
            raise ValueError(f"advance needs dt >= 0, got {dt}")
        self._t_goal += dt
        n = round(self._t_goal / self.physics_dt) - self._steps
        if n <= 0:
            return
        if self._fall is None:
            self._check_fall()
        self._steps += n
        self.simulator.AdvanceTo(self._steps * self.physics_dt)
        if self._fall is None:
            self._check_fall()
        self._sync()

    def state(self) -> RobotState:
        """Pose with the gait's oscillation and tilt; gait-averaged world velocity; yaw rate [rad/s]."""
        x, off = self._now()
        c, s = math.cos(x[2]), math.sin(x[2])
        return RobotState(
            t=self._steps * self.physics_dt,
            pose=Pose(
                x[0] - s * off.sway,
                x[1] + c * off.sway,
                self._z0 + off.dz,
                float(wrap_angle(x[2])),
                off.roll,
                off.pitch,
            ),
            velocity=(c * x[3] - s * x[4], s * x[3] + c * x[4], 0.0),
            yaw_rate=x[5],
            angular_velocity=(0.0, 0.0, x[5]),
        )

    def failure(self) -> tuple[Outcome, str] | None:
        """``(Outcome.FELL, reason)`` once the base dropped below ``fall_height`` or tilted past
        ``fall_tilt_deg`` at any physics step since ``reset``; None otherwise."""
        return self._fall

    # -- extras
    def base_height(self) -> float:
        """Height [m] of the trunk origin above the world's z = 0 now."""
        return self._z0 + self.cfg.base_height + self._now()[1].dz

    def _x(self) -> list[float]:
        return self.context.get_continuous_state_vector().CopyToVector().tolist()

    def _now(self) -> tuple[list[float], GaitOffsets]:
        """State and gait offsets now, computed once per (physics step, command): the tracker, the fall check
        and the mirror all ask for them between two advances."""
        key = (self._steps, self.command)
        if self._cache is None or self._cache[0] != key:
            x = self._x()
            self._cache = (key, x, self._offsets(x))
        return self._cache[1], self._cache[2]

    def _offsets(self, x: list[float]) -> GaitOffsets:
        u = [self.command.vx, self.command.vy, self.command.wz]
        return offsets(self.cfg, x, accelerations(self.params, x, u))

    def _check_fall(self) -> None:
        off = self._now()[1]
        height = self._z0 + self.cfg.base_height + off.dz
        tilt = math.degrees(max(abs(off.roll), abs(off.pitch)))
        if height < self.cfg.fall_height:
            self._fall = (Outcome.FELL, f"base height {height:.3f} m < {self.cfg.fall_height} m")
        elif tilt > self.cfg.fall_tilt_deg:
            self._fall = (Outcome.FELL, f"tilt {tilt:.0f} deg > {self.cfg.fall_tilt_deg} deg")

    def _sync(self) -> None:
        pose = self.state().pose
        position = (pose.x, pose.y, pose.z + self.cfg.base_height)
        self.mirror.sync(position, (pose.roll, pose.pitch, pose.yaw), leg_angles(self._now()[0]))
