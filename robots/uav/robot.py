"""The quadrotor body: Drake ``QuadrotorPlant`` dynamics, a kinematic mirror in the scene's PyBullet world."""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from lab.protocols import Embodiment
from lab.types import Camera, Command, Family, Outcome, Pose, Rig, RobotState, RotorCommand, wrap_angle
from robots.rigs import rig_from_config
from robots.uav.config import UavRobotConfig
from robots.uav.dynamics import QuadrotorDynamics
from robots.uav.mirror import create_mirror, sync_mirror
from robots.uav.model import GEAR_HEIGHT, covering_radius, declared_limits, rotor_limits
from robots.uav.wind import Wind

CAMERA_PITCH_DEG = -15.0  # UAV cameras look a little down, at the ground ahead
TAKEOFF_CLEARANCE = 0.05  # [m] above the resting height: from here on, touching the floor can be a crash
TOUCHDOWN_SPEED = 0.5  # [m/s] a floor contact faster than this after takeoff is a ground strike, not a landing
OBSTACLE_MARGIN = 0.05  # [m] the frame's bottom below its centre when judged against obstacle tops
SATURATION_TOL = 1e-9  # [N] a rotor this close to a bound has no authority left in that direction


def default_rig(radius: float) -> Rig:
    """Four 128x128, 90 deg cameras at the centre's height, pitched -15 deg: front, left, rear, right
    (azimuths 0, 90, 180, 270 deg), each mounted just beyond its arm's propeller so the frame stays out of view."""
    return Rig(
        tuple(
            Camera(
                phi=math.radians(az),
                height=0.0,
                pitch=math.radians(CAMERA_PITCH_DEG),
                forward_offset=radius + 0.01,
            )
            for az in (0.0, 90.0, 180.0, 270.0)
        )
    )


class UavRobot(Embodiment):
    """A quadrotor driven by ``RotorCommand`` (four thrusts [N], Drake's rotor order, see ``robots.uav.model``).

    The reported pose is the centre of mass, world frame, with roll, pitch and yaw (``R = Rz Ry Rx``, yaw
    wrapped to ``[-pi, pi)``); ``velocity`` and ``angular_velocity`` are world frame, ``yaw_rate`` is the world
    z component of the angular velocity. Thrusts are clipped to ``[0, thrust_max]`` per rotor in ``apply``;
    ``saturated`` says whether the command held now had a rotor at or beyond a bound and
    ``saturation_fraction`` is the share of simulated time since ``reset`` that was so.

    Controllers that need the frame's parameters read ``cfg`` (a :class:`UavRobotConfig`) through ``bind``.

    Args:
        cfg: The robot's config section.
        scene: Any object with ``client`` (PyBullet id) and ``seed``; ``obstacle_height(xy, radius)`` is used
            for collisions when the scene has it.
    """

    family = Family.UAV
    default_controller = "se3"

    def __init__(self, cfg: UavRobotConfig, scene: Any) -> None:
        self.cfg = cfg
        self.scene = scene
        self.client: int = scene.client
        self.physics_dt = 1.0 / cfg.physics_hz
        rotors = rotor_limits(cfg)
        self.thrust_max, self.hover_thrust = rotors.thrust_max, rotors.hover  # [N] per rotor
        self.radius = covering_radius(cfg)
        self.limits = declared_limits(cfg)
        self.rig = rig_from_config(cfg.cameras) if cfg.cameras else default_rig(self.radius)
        self.wind = Wind(cfg.wind, int(getattr(scene, "seed", 0)))
        self.dynamics = QuadrotorDynamics(cfg, self.physics_dt, self.wind)
        self.body_id = create_mirror(self.client, cfg)
        self.thrusts = np.full(4, self.hover_thrust)  # [N] held now, after clipping
        self.saturated = False
        self._t_goal = 0.0
        self._saturated_time = 0.0
        self.took_off = False
        self._crash: tuple[Outcome, str] | None = None
        self._checked_at = -1  # physics step whose state the crash checks last saw
        self.reset(Pose(z=1.0))

    # -- Embodiment protocol
    def scale_mass(self, scale: float) -> None:
        """Drake's plant rebuilt with mass and inertia times ``scale``; the rotors' thrust bound and the
        controller's model (``self.cfg``) stay nominal."""
        cfg = self.cfg
        heavy = cfg.model_copy(update={"mass": cfg.mass * scale, "inertia": tuple(i * scale for i in cfg.inertia)})
        self.dynamics = QuadrotorDynamics(heavy, self.physics_dt, self.wind)

    def reset(self, pose: Pose) -> None:
        """Hover at rest at ``pose`` (on the landing gear if ``pose.z`` is lower), rotors at hover thrust, clock 0."""
        x = np.zeros(12)
        x[:6] = (pose.x, pose.y, max(pose.z, GEAR_HEIGHT), pose.roll, pose.pitch, pose.yaw)
        self.wind.reset()
        self.dynamics.set_state(x)
        self._t_goal, self._saturated_time = 0.0, 0.0
        self.took_off = x[2] > GEAR_HEIGHT + TAKEOFF_CLEARANCE
        self._crash, self._checked_at = None, -1
        self.apply(RotorCommand((self.hover_thrust,) * 4))
        sync_mirror(self.client, self.body_id, x)

    def apply(self, command: Command) -> None:
        """Hold the four rotor thrusts [N], each clipped to ``[0, thrust_max]``, until the next call.

        Raises:
            TypeError: For anything but a ``RotorCommand``.
            ValueError: For a command without four finite thrusts.
        """
        if not isinstance(command, RotorCommand):
            raise TypeError(f"UavRobot takes a RotorCommand, got {type(command).__name__}")
        wanted = command.thrusts
        if len(wanted) != 4 or not all(math.isfinite(f) for f in wanted):
            raise ValueError(f"a RotorCommand for a quadrotor needs 4 finite thrusts, got {wanted}")
        t_max = self.thrust_max
        tol = SATURATION_TOL + 1e-9 * t_max
        self.saturated = any(f <= tol or f >= t_max - tol for f in wanted)
        self.thrusts = np.array([min(max(float(f), 0.0), t_max) for f in wanted])
        self.dynamics.set_thrusts(self.thrusts)

    def advance(self, dt: float) -> None:
        """Integrate to the requested time to within half a physics step (remainders carry to the next call)."""
        if dt < 0:
            raise ValueError(f"advance needs dt >= 0, got {dt}")
        self._t_goal += dt
        n = round(self._t_goal / self.physics_dt) - self.dynamics.steps
        if n <= 0:
            return
        if self.saturated:
            self._saturated_time += n * self.physics_dt
        self.dynamics.step(n)
        x = self.dynamics.x
        self.took_off = self.took_off or x[2] > GEAR_HEIGHT + TAKEOFF_CLEARANCE
        if self._crash is None:  # sticky: a crash between two failure() calls is not forgotten
            self._crash = self._flight_failure(x) or self._obstacle_failure(x)
            self._checked_at = self.dynamics.steps
        sync_mirror(self.client, self.body_id, x)

    def state(self) -> RobotState:
        """Centre-of-mass pose and world velocity; angular velocity from the roll-pitch-yaw rates."""
        x = self.dynamics.x.tolist()  # plain floats: cheaper than numpy scalars for this much arithmetic
        roll, pitch, yaw = x[3], x[4], x[5]
        w = _angular_velocity(roll, pitch, yaw, x[9], x[10], x[11])
        return RobotState(
            t=self.dynamics.t,
            pose=Pose(x[0], x[1], x[2], float(wrap_angle(yaw)), roll, pitch),
            velocity=(x[6], x[7], x[8]),
            yaw_rate=w[2],
            angular_velocity=w,
        )

    # -- extras
    @property
    def saturation_fraction(self) -> float:
        """Share of the simulated time since ``reset`` with a rotor command at or beyond a thrust bound."""
        t = self.dynamics.t
        return self._saturated_time / t if t > 0 else float(self.saturated)

    def tilt(self) -> float:
        """Angle [rad] between the body z axis and the world z axis."""
        x = self.dynamics.x
        return math.acos(max(-1.0, min(1.0, math.cos(x[3]) * math.cos(x[4]))))

    def failure(self) -> tuple[Outcome, str] | None:
        """``(Outcome.CRASHED, reason)`` once the flight is over (sticky until ``reset``), else None.

        - a non-finite state, or the integration stopped at the plant's gimbal lock (pitch +-90 deg);
        - tilt beyond ``crash_tilt_deg``;
        - a ground strike: after takeoff (centre once ``TAKEOFF_CLEARANCE`` above its resting height), a floor
          contact at more than ``TOUCHDOWN_SPEED`` (a slower one is a landing);
        - an obstacle: when the scene offers ``obstacle_height(xy, radius)`` (highest obstacle top [m] within
          the covering disc; 0 over open floor), the frame's bottom (``OBSTACLE_MARGIN`` below the centre)
          under a top above the floor.

        All are checked after every ``advance`` (a crash between two calls is not missed) and here.
        """
        if self._crash is None and self._checked_at != self.dynamics.steps:  # advance checked this state already
            self._crash = self._obstacle_failure(self.dynamics.x)
        return self._crash

    def _obstacle_failure(self, x: np.ndarray) -> tuple[Outcome, str] | None:
        height = getattr(self.scene, "obstacle_height", None)
        if height is None:
            return None
        top = float(height(x[:2], self.radius))  # 0 over open floor: the floor is the ground strike's business
        if top > 0.0 and x[2] - OBSTACLE_MARGIN < top:
            return Outcome.CRASHED, f"hit an obstacle {top:.2f} m high at z {x[2]:.2f} m"
        return None

    def _flight_failure(self, x: np.ndarray) -> tuple[Outcome, str] | None:
        if not np.isfinite(x).all():
            return Outcome.CRASHED, "non-finite state"
        if self.dynamics.fault:
            return Outcome.CRASHED, f"flipped over ({self.dynamics.fault})"
        tilt = math.acos(max(-1.0, min(1.0, math.cos(x[3]) * math.cos(x[4]))))
        if tilt > math.radians(self.cfg.crash_tilt_deg):
            return Outcome.CRASHED, f"tilt {math.degrees(tilt):.0f} deg > {self.cfg.crash_tilt_deg:.0f} deg"
        if self.took_off and self.dynamics.impact_speed > TOUCHDOWN_SPEED:
            return Outcome.CRASHED, f"ground strike at {self.dynamics.impact_speed:.2f} m/s"
        return None


def _angular_velocity(r: float, p: float, y: float, rd: float, pd: float, yd: float) -> tuple[float, float, float]:
    """World-frame angular velocity [rad/s] of ``R = Rz(y) Ry(p) Rx(r)`` from the angle rates (Drake's
    ``rpydot2angularvel``)."""
    cy, sy, cp, sp = math.cos(y), math.sin(y), math.cos(p), math.sin(p)
    return (cy * cp * rd - sy * pd, sy * cp * rd + cy * pd, -sp * rd + yd)
