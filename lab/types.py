"""Core data types shared by every part of the lab: frozen dataclasses, importing nothing of ours (numpy only).

Conventions (docs/architecture.md, "Frames and units"): SI units, radians, seconds. World frame z up; body
frame x forward, y left, z up; yaw counter-clockwise from +x. Pose-like vectors are ``(x, y, z, yaw)``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from enum import StrEnum

import numpy as np

NUM_WAYPOINTS = 8  # M in the paper
DIMS = ("x", "y", "z", "yaw")


class Family(StrEnum):
    """Embodiment family; selects the waypoint scale ``alpha_task`` and the valid dims."""

    INDOOR = "indoor"
    UAV = "uav"
    CAR = "car"


# alpha_task of the paper (99th percentile of each dim of the training trajectories), (x, y, z, yaw)
# in (m, m, m, rad). z is unused by ground families; 1.0 keeps the scaling invertible.
ALPHA_TASK: dict[Family, tuple[float, float, float, float]] = {
    Family.INDOOR: (1.0, 0.433, 1.0, 2.09),
    Family.UAV: (7.93, 3.19, 7.85, 1.04),
    Family.CAR: (50.8, 14.9, 1.0, 1.52),
}

# Columns of (x, y, z, yaw) a family uses: ground robots and cars (x, y, yaw), UAVs all four.
VALID_DIMS: dict[Family, tuple[bool, bool, bool, bool]] = {
    Family.INDOOR: (True, True, False, True),
    Family.UAV: (True, True, True, True),
    Family.CAR: (True, True, False, True),
}


# Time [s] between consecutive waypoints for families whose plans are timed poses rather than paths. Driving
# data are ego poses every 0.5 s (nuScenes / NAVSIM at 2 Hz), so a car's plan also says how fast to go and is
# timed through those instants (``lab.timing``); None: a path, timed time-optimally under the limits (toppra).
WAYPOINT_DT: dict[Family, float | None] = {Family.INDOOR: None, Family.UAV: None, Family.CAR: 0.5}


def wrap_angle(a: float | np.ndarray) -> float | np.ndarray:
    """Wrap an angle [rad] to ``[-pi, pi)``."""
    return (a + math.pi) % (2 * math.pi) - math.pi


@dataclass(frozen=True)
class Pose:
    """A pose in the world frame: position [m] and yaw [rad]; roll and pitch [rad] for bodies that tilt."""

    x: float = 0.0
    y: float = 0.0
    z: float = 0.0
    yaw: float = 0.0
    roll: float = 0.0
    pitch: float = 0.0

    def as_array(self) -> np.ndarray:
        """``(x, y, z, yaw)`` as a float array."""
        return np.array([self.x, self.y, self.z, self.yaw], dtype=float)

    @property
    def xy(self) -> np.ndarray:
        return np.array([self.x, self.y], dtype=float)

    def to_world(self, local: np.ndarray) -> np.ndarray:
        """Map ``(..., 4)`` body-frame ``(x, y, z, yaw)`` rows of this pose into the world frame."""
        local = np.asarray(local, dtype=float)
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        out = np.empty_like(local)
        out[..., 0] = self.x + c * local[..., 0] - s * local[..., 1]
        out[..., 1] = self.y + s * local[..., 0] + c * local[..., 1]
        out[..., 2] = self.z + local[..., 2]
        out[..., 3] = self.yaw + local[..., 3]
        return out

    def to_body(self, world: np.ndarray) -> np.ndarray:
        """Inverse of :meth:`to_world`: world ``(..., 4)`` rows into this pose's body frame."""
        world = np.asarray(world, dtype=float)
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        dx, dy = world[..., 0] - self.x, world[..., 1] - self.y
        out = np.empty_like(world)
        out[..., 0] = c * dx + s * dy
        out[..., 1] = -s * dx + c * dy
        out[..., 2] = world[..., 2] - self.z
        out[..., 3] = wrap_angle(world[..., 3] - self.yaw)
        return out


@dataclass(frozen=True)
class RobotState:
    """Measured state of a body at time ``t`` [s].

    ``velocity`` is the world-frame linear velocity [m/s]; ``yaw_rate`` [rad/s]; ``angular_velocity`` is the
    world-frame angular velocity [rad/s] for bodies that need it (UAV, quadruped).
    """

    t: float
    pose: Pose
    velocity: tuple[float, float, float] = (0.0, 0.0, 0.0)
    yaw_rate: float = 0.0
    angular_velocity: tuple[float, float, float] = (0.0, 0.0, 0.0)

    @property
    def speed(self) -> float:
        """Planar speed [m/s]."""
        return math.hypot(self.velocity[0], self.velocity[1])

    def body_velocity(self) -> tuple[float, float, float]:
        """Linear velocity in the heading frame ``(forward, left, up)`` [m/s]."""
        c, s = math.cos(self.pose.yaw), math.sin(self.pose.yaw)
        vx, vy, vz = self.velocity
        return (c * vx + s * vy, -s * vx + c * vy, vz)


@dataclass(frozen=True)
class Waypoints:
    """A plan of ``NUM_WAYPOINTS`` rows ``(x, y, z, yaw)`` [m, rad] in the body frame of ``origin``.

    ``origin`` is the robot's pose when the observation behind the plan was taken. ``valid`` marks the
    columns the embodiment uses.
    """

    points: np.ndarray
    valid: tuple[bool, bool, bool, bool] = (True, True, False, True)
    origin: Pose = field(default_factory=Pose)
    t_obs: float = 0.0  # [s] time of the observation this plan answers

    def __post_init__(self) -> None:
        pts = np.asarray(self.points, dtype=float)
        if pts.shape != (NUM_WAYPOINTS, 4):
            raise ValueError(f"Waypoints.points must have shape ({NUM_WAYPOINTS}, 4), got {pts.shape}")
        pts = pts.copy()
        pts[:, ~np.asarray(self.valid)] = 0.0
        pts.setflags(write=False)
        object.__setattr__(self, "points", pts)

    @classmethod
    def stop(cls, valid: tuple[bool, bool, bool, bool], origin: Pose, t_obs: float = 0.0) -> Waypoints:
        """The all-zero plan: stay where the observation was taken."""
        return cls(np.zeros((NUM_WAYPOINTS, 4)), valid, origin, t_obs)

    def is_stop(self, tol: float = 1e-3) -> bool:
        """True when every valid coordinate is within ``tol`` of zero (NaN counts as not stop)."""
        vals = self.points[:, np.asarray(self.valid)]
        return bool(np.all(np.abs(vals) < tol))

    def world(self) -> np.ndarray:
        """The waypoints in the world frame, shape ``(8, 4)``."""
        return self.origin.to_world(self.points)


@dataclass(frozen=True)
class ReferenceSample:
    """The timed reference at one instant, world frame.

    ``position`` (x, y, z) [m], ``velocity`` [m/s], ``acceleration`` [m/s^2], ``jerk`` [m/s^3] (zeros when
    the reference does not define it), ``yaw`` [rad], ``yaw_rate`` [rad/s], ``yaw_acc`` [rad/s^2].
    """

    t: float
    position: tuple[float, float, float]
    velocity: tuple[float, float, float]
    acceleration: tuple[float, float, float]
    yaw: float
    yaw_rate: float
    yaw_acc: float = 0.0
    jerk: tuple[float, float, float] = (0.0, 0.0, 0.0)


@dataclass(frozen=True)
class Limits:
    """Kinematic limits of a body, per dimension of its heading frame (forward, left, up) and yaw.

    Velocity and acceleration limits are magnitudes: ``|v_forward| <= v_max[0]`` and so on. Lateral
    acceleration of a ground body is its centripetal acceleration, which is what tips or slides it.
    """

    v_max: tuple[float, float, float]  # [m/s] forward, lateral, vertical
    a_max: tuple[float, float, float]  # [m/s^2] forward, lateral, vertical
    yaw_rate_max: float  # [rad/s]
    yaw_acc_max: float  # [rad/s^2]

    def __post_init__(self) -> None:
        for name in ("v_max", "a_max"):
            vals = getattr(self, name)
            if len(vals) != 3 or any(not (v > 0 and math.isfinite(v)) for v in vals):
                raise ValueError(f"Limits.{name} must be three positive finite numbers, got {vals}")
        for name in ("yaw_rate_max", "yaw_acc_max"):
            v = getattr(self, name)
            if not (v > 0 and math.isfinite(v)):
                raise ValueError(f"Limits.{name} must be positive and finite, got {v}")

    def velocity_vector(self) -> np.ndarray:
        """``(v_forward, v_lateral, v_vertical, yaw_rate)`` limits as an array."""
        return np.array([*self.v_max, self.yaw_rate_max], dtype=float)

    def acceleration_vector(self) -> np.ndarray:
        """``(a_forward, a_lateral, a_vertical, yaw_acc)`` limits as an array."""
        return np.array([*self.a_max, self.yaw_acc_max], dtype=float)


@dataclass(frozen=True)
class Camera:
    """A camera on the body: azimuth ``phi`` [rad] (0 forward, CCW positive), mount height [m] above the
    body origin, pitch [rad] (negative looks down), horizontal FoV [rad], and image size [px]."""

    phi: float = 0.0
    height: float = 0.5
    pitch: float = 0.0
    hfov: float = math.radians(90.0)
    width: int = 128
    height_px: int = 128
    near: float = 0.05  # [m]
    far: float = 30.0  # [m]
    forward_offset: float = 0.0  # [m] mount distance from the body origin along the azimuth

    def __post_init__(self) -> None:
        if self.width < 1 or self.height_px < 1:
            raise ValueError(f"Camera resolution must be positive, got {self.width}x{self.height_px}")
        if not 0 < self.hfov < math.pi:
            raise ValueError(f"Camera.hfov must be in (0, pi), got {self.hfov}")

    @property
    def vfov(self) -> float:
        """Vertical FoV [rad] from the horizontal FoV and the aspect ratio."""
        return 2 * math.atan(math.tan(self.hfov / 2) * self.height_px / self.width)


@dataclass(frozen=True)
class Rig:
    """The cameras of a body, in a fixed order (the order of ``Observation.frames``)."""

    cameras: tuple[Camera, ...]

    @property
    def azimuths(self) -> tuple[float, ...]:
        return tuple(c.phi for c in self.cameras)

    def __len__(self) -> int:
        return len(self.cameras)


@dataclass(frozen=True)
class Frame:
    """One camera image: ``rgb`` uint8 ``(H, W, 3)``; ``depth`` float32 ``(H, W)`` [m] or None."""

    rgb: np.ndarray
    depth: np.ndarray | None = None


@dataclass(frozen=True)
class Observation:
    """What a policy sees at time ``t`` [s]: one frame per rig camera, the instruction, and odometry.

    ``pose`` and ``velocity`` are the body's odometry (learned policies may ignore them; the expert uses
    them). ``family`` tells the policy which waypoint scale and dims to produce.
    """

    t: float
    frames: tuple[Frame, ...]
    instruction: str
    rig: Rig
    pose: Pose
    family: Family = Family.INDOOR
    velocity: tuple[float, float, float] = (0.0, 0.0, 0.0)


# --- Commands: what a controller sends to a body. One type per actuation interface. ---


@dataclass(frozen=True)
class TwistCommand:
    """Body-frame velocity command (wheeled base ``cmd_vel``, quadruped locomotion interface)."""

    vx: float  # [m/s] forward
    vy: float = 0.0  # [m/s] left
    wz: float = 0.0  # [rad/s] yaw rate


@dataclass(frozen=True)
class RotorCommand:
    """Per-rotor thrusts [N] of a multirotor."""

    thrusts: tuple[float, ...]


@dataclass(frozen=True)
class CarCommand:
    """Longitudinal acceleration [m/s^2] and front-wheel steering angle [rad] of a car."""

    acceleration: float
    steering: float


Command = TwistCommand | RotorCommand | CarCommand


class Outcome(StrEnum):
    """How an episode ended. Failures are outcomes, counted in the metrics."""

    SUCCESS = "success"
    STOPPED_OUTSIDE = "stopped_outside_goal"
    TIMEOUT = "timeout"
    STUCK = "stuck"
    COLLISION = "collision"
    FELL = "fell"
    CRASHED = "crashed"
    TIMING_FAILED = "timing_failed"
    POLICY_ERROR = "policy_error"
    # the policy server could not be reached (connection refused, timeouts) after the client's retries; the
    # body braked to rest from its state at that moment before the episode ended
    POLICY_UNREACHABLE = "policy_unreachable"
    SETUP_FAILED = "setup_failed"  # the scene offers no valid episode (e.g. no such object)
    LOST_TARGET = "lost_target"  # a follower was not following its target when the episode's time ran out
    OFF_ROAD = "off_road"  # a car's centre left every lane of the road (highway-env's ``on_road`` false)


@dataclass(frozen=True)
class SceneObject:
    """A named object of a scene: ``category`` ("chair"), ``color`` ("red"), the room it stands in, its
    footprint centre [m], yaw [rad], half extents ``(hx, hy, hz)`` [m] of its bounding box, and PyBullet
    body id."""

    name: str
    category: str
    color: str
    room: str
    position: tuple[float, float, float]
    yaw: float
    half_extents: tuple[float, float, float]
    body_id: int = -1

    @property
    def label(self) -> str:
        """How an instruction names the object: ``"red chair"``."""
        return f"{self.color} {self.category}"

    def footprint_distance(self, xy: np.ndarray) -> np.ndarray:
        """Planar distance [m] from points ``(..., 2)`` to the object's footprint rectangle (0 inside)."""
        xy = np.asarray(xy, dtype=float)
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        dx, dy = xy[..., 0] - self.position[0], xy[..., 1] - self.position[1]
        lx, ly = np.abs(c * dx + s * dy) - self.half_extents[0], np.abs(-s * dx + c * dy) - self.half_extents[1]
        return np.hypot(np.maximum(lx, 0.0), np.maximum(ly, 0.0))


@dataclass(frozen=True)
class OccupancyGrid:
    """A 2-D occupancy grid of a scene. ``occupied[iy, ix]`` is True where an obstacle's footprint covers
    the cell; cell ``(0, 0)`` has its lower-left corner at ``origin`` [m]; cells are ``resolution`` [m]."""

    occupied: np.ndarray
    origin: tuple[float, float]
    resolution: float

    @property
    def shape(self) -> tuple[int, int]:
        return self.occupied.shape  # type: ignore[return-value]

    def to_cell(self, xy: np.ndarray) -> np.ndarray:
        """World points ``(..., 2)`` [m] to integer cells ``(..., 2)`` as ``(iy, ix)``, clipped to the grid."""
        xy = np.asarray(xy, dtype=float)
        ix = np.floor((xy[..., 0] - self.origin[0]) / self.resolution).astype(int)
        iy = np.floor((xy[..., 1] - self.origin[1]) / self.resolution).astype(int)
        h, w = self.occupied.shape
        return np.stack([np.clip(iy, 0, h - 1), np.clip(ix, 0, w - 1)], axis=-1)

    def to_world(self, cells: np.ndarray) -> np.ndarray:
        """Cells ``(..., 2)`` as ``(iy, ix)`` to the world points [m] of their centres."""
        cells = np.asarray(cells)
        x = self.origin[0] + (cells[..., 1] + 0.5) * self.resolution
        y = self.origin[1] + (cells[..., 0] + 0.5) * self.resolution
        return np.stack([x, y], axis=-1)

    def cell_centres(self) -> tuple[np.ndarray, np.ndarray]:
        """World ``x`` and ``y`` [m] of every cell centre, each of the grid's shape."""
        h, w = self.occupied.shape
        xs = self.origin[0] + (np.arange(w) + 0.5) * self.resolution
        ys = self.origin[1] + (np.arange(h) + 0.5) * self.resolution
        return np.meshgrid(xs, ys)

    @property
    def extent(self) -> tuple[float, float, float, float]:
        """``(xmin, xmax, ymin, ymax)`` [m], as matplotlib's ``imshow`` wants it."""
        h, w = self.occupied.shape
        return (
            self.origin[0],
            self.origin[0] + w * self.resolution,
            self.origin[1],
            self.origin[1] + h * self.resolution,
        )
