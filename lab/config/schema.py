"""The experiment schema (pydantic v2). Extra keys are forbidden; component sections are discriminated on
``type``. Each component receives only its own section.

Defaults are the values a user gets without writing them; ``navlab validate FILE`` prints the resolved tree.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Annotated, Any, Literal, Union

from pydantic import BaseModel, Discriminator, Field, Tag, field_validator, model_validator

from lab.config.strict import Section

# Every number is finite (lab.config.strict); these also cap what no body, scene or gain on this machine can be
# (1e6 of any SI unit), so 1e308 never reaches a simulator. Fields that have a physical range say so themselves.
PositiveFloat = Annotated[float, Field(gt=0, le=1e6, allow_inf_nan=False)]
NonNegFloat = Annotated[float, Field(ge=0, le=1e6, allow_inf_nan=False)]
Seed = Annotated[int, Field(ge=0, le=2**32 - 1)]
MAX_GRID_CELLS = 4_000_000  # a scene's occupancy grid: 2000 x 2000 cells, ~0.1 GB of planning fields
MAX_VOXELS = 1_500_000  # a UAV's voxel graph (default district: 400 k voxels), ~0.6 GB of shortest-path graph


def bounded(lo: float, hi: float, *, open_lo: bool = False) -> Any:
    """A finite float in ``[lo, hi]`` (``(lo, hi]`` with ``open_lo``)."""
    return Annotated[float, Field(gt=lo, le=hi) if open_lo else Field(ge=lo, le=hi)]


def check_grid(size_x: float, size_y: float, resolution: float) -> None:
    """Refuse a scene whose occupancy grid would exceed ``MAX_GRID_CELLS`` cells."""
    cells = math.ceil(size_x / resolution) * math.ceil(size_y / resolution)
    if cells > MAX_GRID_CELLS:
        raise ValueError(
            f"{size_x:g} x {size_y:g} m at {resolution:g} m cells is {cells} grid cells, more than {MAX_GRID_CELLS}; "
            "use a smaller scene or a coarser resolution"
        )


def by_type(default: str) -> Discriminator:
    """Discriminate a component union on ``type``; a section that omits ``type`` gets ``default``.

    So ``--set task.target=chair`` on a file without a task section means the default task, not an error.
    """

    def tag(value: Any) -> str:
        if isinstance(value, dict):
            return value.get("type", default)
        return getattr(value, "type", default)

    return Discriminator(tag)


def tagged(*members: type[BaseModel], default: str) -> Any:
    """``Annotated[Union[...], by_type(default)]`` with each member tagged by its ``type`` literal."""
    union = tuple(Annotated[m, Tag(m.model_fields["type"].default)] for m in members)
    return Annotated[union[0] if len(union) == 1 else Union[union], by_type(default)]  # noqa: UP007


# ---------------------------------------------------------------------------------------------- scenes


class IndoorSceneConfig(Section):
    """A procedurally generated apartment (``scenes.indoor``)."""

    type: Literal["indoor"] = "indoor"
    seed: Seed | None = Field(None, description="scene seed; null: a new apartment per episode")
    rooms: int = Field(4, ge=1, le=8, description="number of rooms (1: a studio)")
    size: tuple[bounded(3.0, 40.0), bounded(3.0, 40.0)] = Field((9.0, 7.0), description="apartment width, depth [m]")
    furniture_per_room: int = Field(3, ge=0, le=8)
    door_width: float = Field(1.0, ge=0.7, le=2.0, description="doorway width [m]")
    wall_height: bounded(1.0, 10.0) = Field(2.5, description="[m]")
    resolution: float = Field(0.05, gt=0.01, le=0.2, description="occupancy grid cell [m]")
    renderer: Literal["tiny", "egl"] = Field("tiny", description="TinyRenderer (CPU) or the EGL plugin (GPU)")

    @model_validator(mode="after")
    def _grid(self) -> IndoorSceneConfig:
        check_grid(*self.size, self.resolution)
        return self


class EmptySceneConfig(Section):
    """A flat floor with no obstacles, for controller tests (``scenes.empty``)."""

    type: Literal["empty"] = "empty"
    seed: Seed | None = None
    size: bounded(2.0, 100.0) = Field(20.0, description="side of the square floor [m]")
    resolution: float = Field(0.05, gt=0.01, le=0.5)
    renderer: Literal["tiny", "egl"] = "tiny"

    @model_validator(mode="after")
    def _grid(self) -> EmptySceneConfig:
        check_grid(self.size, self.size, self.resolution)
        return self


class OutdoorSceneConfig(Section):
    """A procedurally generated city district to fly in (``scenes.outdoor``)."""

    type: Literal["outdoor"] = "outdoor"
    seed: Seed | None = Field(None, description="scene seed; null: a new district per episode")
    size: bounded(20.0, 500.0) = Field(100.0, description="side of the square district [m]")
    blocks: int = Field(4, ge=1, le=10, description="city blocks per side")
    street_width: float = Field(12.0, ge=4.0, le=40.0, description="[m]")
    building_height: tuple[bounded(1.0, 200.0), bounded(1.0, 200.0)] = Field((6.0, 30.0), description="min, max [m]")
    trees: int = Field(40, ge=0, le=500)
    landmarks: int = Field(4, ge=0, le=20, description="distinctly coloured named structures (towers, domes)")
    ceiling: bounded(3.0, 200.0) = Field(40.0, description="highest altitude flown and planned [m]")
    resolution: float = Field(0.5, gt=0.05, le=2.0, description="occupancy grid cell [m]")
    renderer: Literal["tiny", "egl"] = "tiny"

    @model_validator(mode="after")
    def _shape(self) -> OutdoorSceneConfig:
        check_grid(self.size, self.size, self.resolution)
        if self.building_height[1] < self.building_height[0]:
            raise ValueError(f"building_height: max {self.building_height[1]} is below min {self.building_height[0]}")
        return self


class DrivingSceneConfig(Section):
    """A highway-env road with traffic, mirrored into PyBullet for the cameras (``scenes.driving``).

    Nulls take the scenario's own value (highway-env's defaults, ``scenes.driving.scenarios``).
    """

    type: Literal["driving"] = "driving"
    scenario: Literal["highway", "merge", "roundabout", "intersection"] = "highway"
    seed: Seed | None = Field(None, description="traffic seed; null: the episode's")
    vehicles: int | None = Field(None, ge=0, le=200, description="other vehicles at the start")
    density: PositiveFloat = Field(1.0, le=5.0, description="traffic density (highway spacing, intersection spawns)")
    lanes: int | None = Field(None, ge=1, le=6, description="lanes of the highway, merge main road or roundabout")
    exit: Literal["left", "straight", "right"] | None = Field(None, description="roundabout / intersection exit")
    duration: PositiveFloat | None = Field(None, le=600, description="driving time an episode asks for [s]")
    ego_speed: PositiveFloat | None = Field(None, le=40, description="expert's cruise speed (IDM target) [m/s]")
    simulation_hz: int = Field(20, ge=5, le=200, description="highway-env simulation_frequency [Hz]")
    control_hz: int = Field(10, ge=1, le=100, description="ego action rate, highway-env policy_frequency [Hz]")
    traffic_collisions: bool = Field(False, description="also check traffic-traffic collisions (N^2 per step)")
    mirror: bool = Field(True, description="build the PyBullet mirror (road, vehicles) the cameras render")
    mirror_margin: bounded(0.0, 1000.0, open_lo=True) = Field(
        150.0, description="road mirrored this far beyond the ego's reach [m]"
    )
    resolution: float = Field(0.5, gt=0.05, le=2.0, description="drivable-area grid cell [m]")
    renderer: Literal["tiny", "egl"] = "tiny"

    @model_validator(mode="after")
    def _rates(self) -> DrivingSceneConfig:
        if self.simulation_hz % self.control_hz:
            raise ValueError(
                f"simulation_hz ({self.simulation_hz}) must be a whole multiple of control_hz ({self.control_hz})"
            )
        return self


SceneConfig = tagged(IndoorSceneConfig, EmptySceneConfig, OutdoorSceneConfig, DrivingSceneConfig, default="indoor")

# ---------------------------------------------------------------------------------------------- robots


class LimitsConfig(Section):
    """Kinematic limits, heading frame (forward, lateral, vertical) and yaw."""

    v_max: tuple[bounded(0, 100, open_lo=True), bounded(0, 100, open_lo=True), bounded(0, 100, open_lo=True)] = Field(
        ..., description="[m/s]"
    )
    a_max: tuple[bounded(0, 100, open_lo=True), bounded(0, 100, open_lo=True), bounded(0, 100, open_lo=True)] = Field(
        ..., description="[m/s^2]"
    )
    yaw_rate_max: bounded(0, 50, open_lo=True) = Field(..., description="[rad/s]")
    yaw_acc_max: bounded(0, 500, open_lo=True) = Field(..., description="[rad/s^2]")


class CameraConfig(Section):
    """One camera of a rig; angles in degrees here for readability, radians in the code."""

    azimuth_deg: float = Field(0.0, ge=-360, le=360, description="0 forward, CCW positive")
    height: float = Field(0.5, gt=0, le=5.0, description="mount height [m]")
    pitch_deg: float = Field(0.0, ge=-89, le=89)
    hfov_deg: float = Field(90.0, gt=10, lt=170)
    width: int = Field(128, ge=8, le=2048)
    height_px: int = Field(128, ge=8, le=2048)


class WheeledRobotConfig(Section):
    """A differential-drive base on PyBullet physics (``robots.wheeled``)."""

    type: Literal["wheeled"] = "wheeled"
    mass: bounded(0.5, 500.0) = Field(6.0, description="chassis mass [kg]")
    wheel_radius: float = Field(0.05, gt=0.01, le=0.3, description="[m]")
    track_width: float = Field(0.30, gt=0.1, le=0.5, description="distance between the wheels [m]")
    wheel_torque_max: bounded(0.0, 100.0, open_lo=True) = Field(1.5, description="per-wheel motor torque limit [N m]")
    wheel_speed_max: bounded(0.0, 500.0, open_lo=True) = Field(20.0, description="per-wheel speed limit [rad/s]")
    limits: LimitsConfig | None = Field(None, description="null: the robot's declared limits")
    cameras: list[CameraConfig] | None = Field(None, description="null: the default rig (1 front camera)")


class WindConfig(Section):
    """Disturbances acting on a UAV: constant wind, Ornstein-Uhlenbeck gusts, linear drag."""

    velocity: tuple[bounded(-40, 40), bounded(-40, 40), bounded(-40, 40)] = Field(
        (0.0, 0.0, 0.0), description="mean wind, world frame [m/s] (40: a storm no quadrotor here flies in)"
    )
    gust_std: bounded(0.0, 20.0) = Field(0.0, description="gust speed standard deviation per axis [m/s]")
    gust_tau: bounded(0.01, 600.0) = Field(2.0, description="gust correlation time [s]")
    drag: bounded(0.0, 10.0) = Field(0.0, description="linear drag on the air-relative velocity [N s/m]")


class UavRobotConfig(Section):
    """A quadrotor with Drake's QuadrotorPlant dynamics (``robots.uav``); defaults are Drake's."""

    type: Literal["uav"] = "uav"
    mass: bounded(0.01, 50.0) = Field(0.775, description="[kg]")
    arm_length: bounded(0.02, 2.0) = Field(0.15, description="rotor distance from the centre [m]")
    inertia: tuple[bounded(1e-6, 10.0), bounded(1e-6, 10.0), bounded(1e-6, 10.0)] = Field(
        (0.0015, 0.0025, 0.0035), description="principal moments [kg m^2]"
    )
    k_f: bounded(0.0, 100.0, open_lo=True) = Field(1.0, description="thrust coefficient (Drake's kF)")
    k_m: bounded(0.0, 10.0, open_lo=True) = Field(0.0245, description="moment coefficient (Drake's kM)")
    thrust_to_weight: float = Field(2.5, gt=1.05, le=10.0, description="all rotors at full thrust / weight")
    max_tilt_deg: float = Field(35.0, gt=5, lt=80, description="tilt the limits are derived for")
    crash_tilt_deg: float = Field(80.0, gt=10, le=180, description="attitude beyond this is a crash")
    physics_hz: float = Field(500.0, ge=50, le=5000, description="integration rate [Hz]")
    wind: WindConfig = Field(default_factory=WindConfig)
    limits: LimitsConfig | None = Field(None, description="null: derived from thrust-to-weight and tilt")
    cameras: list[CameraConfig] | None = Field(None, description="null: front, left, right, rear")


class QuadrupedMultibodyConfig(Section):
    """The Unitree A1 on Drake's MultibodyPlant and its trot locomotion controller (fidelity ``multibody``)."""

    time_step: float = Field(0.002, gt=0, le=0.01, description="plant's discrete (SAP) step [s]")
    control_hz: float = Field(500.0, ge=50, le=2000, description="locomotion controller rate [Hz]")
    gait_period: float = Field(0.36, gt=0.1, le=2.0, description="full trot cycle [s]")
    swing_height: float = Field(0.07, gt=0, le=0.2, description="foot clearance at mid-swing [m]")
    raibert_gain: bounded(0.0, 1.0) = Field(
        0.17, description="foot placement gain on the velocity error [s] (~sqrt(h / g), the capture point's)"
    )
    attitude_gain: NonNegFloat = Field(
        1.0, le=3.0, description="stance foot targets turned by this times the trunk's tilt (0: no attitude feedback)"
    )
    kp: bounded(0.0, 1000.0, open_lo=True) = Field(60.0, description="joint stiffness of the PD loop [N m/rad]")
    kd: bounded(0.0, 100.0) = Field(2.0, description="joint damping of the PD loop [N m s/rad]")
    friction: bounded(0.0, 3.0, open_lo=True) = Field(0.8, description="foot-ground Coulomb friction coefficient")
    mass_scale: bounded(0.25, 4.0) = Field(1.0, description="multiplies every link's mass and inertia (mismatch)")
    stance_width: float = Field(0.0, ge=-0.05, le=0.1, description="feet this far outside the thigh joints [m]")
    cmd_accel: tuple[bounded(0, 20, open_lo=True), bounded(0, 20, open_lo=True)] = Field(
        (2.0, 1.5), description="rate limit on the commanded forward, lateral velocity [m/s^2]"
    )
    cmd_yaw_acc: bounded(0, 50, open_lo=True) = Field(4.0, description="rate limit on the commanded yaw rate [rad/s^2]")


class QuadrupedRobotConfig(Section):
    """A legged body driven through a body-twist interface (``robots.quadruped``).

    ``template`` is a reduced-order Drake LeafSystem (planar body with first-order velocity response,
    acceleration limits and gait-induced oscillation) whose defaults are fitted to step responses of
    ``multibody``: the Unitree A1 on Drake's MultibodyPlant walked by the trot controller of
    ``controllers.legged.locomotion`` (settings in the ``multibody`` subsection).
    """

    type: Literal["quadruped"] = "quadruped"
    fidelity: Literal["template", "multibody"] = "template"
    # Defaults fitted to the multibody A1's gait-averaged step responses (`navlab bench template-fit`).
    tau_v: bounded(0.005, 2.0) = Field(0.075, description="velocity response time constant [s]")
    tau_w: bounded(0.005, 2.0) = Field(0.04, description="yaw-rate response time constant [s]")
    accel_max: tuple[bounded(0, 20, open_lo=True), bounded(0, 20, open_lo=True)] = Field(
        (1.55, 1.43), description="forward, lateral [m/s^2]"
    )
    yaw_acc_max: bounded(0, 50, open_lo=True) = Field(4.0, description="[rad/s^2]")
    speed_max: tuple[bounded(0, 5, open_lo=True), bounded(0, 5, open_lo=True)] = Field(
        (1.0, 0.5), description="forward, lateral [m/s]"
    )
    yaw_rate_max: bounded(0, 10, open_lo=True) = Field(1.5, description="[rad/s]")
    gait_hz: bounded(0.2, 10.0) = Field(2.5, description="trot frequency [Hz]")
    bob: bounded(0.0, 0.1) = Field(0.001, description="body height oscillation amplitude [m]")
    sway: bounded(0.0, 0.1) = Field(0.001, description="lateral oscillation amplitude [m]")
    base_height: bounded(0.1, 1.5) = Field(0.28, description="nominal standing height of the base [m]")
    fall_height: bounded(0.0, 1.5, open_lo=True) = Field(0.15, description="base lower than this is a fall [m]")
    fall_tilt_deg: float = Field(45.0, gt=5, lt=90, description="roll or pitch beyond this is a fall")
    physics_hz: float = Field(
        100.0, ge=50, le=2000, description="integration rate [Hz] (RK3: h / tau = 0.04 keeps it exact to ~1e-4)"
    )
    limits: LimitsConfig | None = Field(None, description="null: derived from the response model")
    cameras: list[CameraConfig] | None = Field(None, description="null: one front camera")

    multibody: QuadrupedMultibodyConfig = Field(default_factory=lambda: QuadrupedMultibodyConfig())

    @model_validator(mode="after")
    def _fall(self) -> QuadrupedRobotConfig:
        if self.fall_height >= self.base_height:
            raise ValueError(f"fall_height ({self.fall_height}) must be below base_height ({self.base_height})")
        return self


class CarRobotConfig(Section):
    """A car: the ego vehicle of highway-env, its kinematic bicycle stepped by highway-env (``robots.car``).

    Defaults are highway-env's: a 5 x 2 m vehicle, acceleration within +-5 m/s^2 and steering within +-45 deg
    (``ContinuousAction``), speed within 40 m/s (``Vehicle.MAX_SPEED``).
    """

    type: Literal["car"] = "car"
    length: float = Field(5.0, ge=2.0, le=12.0, description="vehicle length, also the bicycle's wheelbase [m]")
    width: float = Field(2.0, ge=1.0, le=3.0, description="[m]")
    height: float = Field(1.5, ge=0.5, le=4.0, description="box height where the car draws its own body [m]")
    max_speed: PositiveFloat = Field(40.0, le=60.0, description="[m/s]")
    acceleration_max: PositiveFloat = Field(5.0, le=15.0, description="|acceleration| command limit [m/s^2]")
    steering_max_deg: float = Field(45.0, gt=1, lt=80, description="|front-wheel angle| command limit")
    lateral_acc_max: PositiveFloat = Field(5.0, le=15.0, description="centripetal acceleration plans may ask [m/s^2]")
    yaw_acc_max: PositiveFloat = Field(2.0, le=20.0, description="yaw acceleration plans may ask [rad/s^2]")
    rig: Literal["six", "eight"] = Field("six", description="default rig: nuScenes-style 6 cameras, or 8 at 45 deg")
    image_size: tuple[int, int] = Field((160, 90), description="default rig's image width, height [px]")
    limits: LimitsConfig | None = Field(None, description="null: derived from the vehicle's limits")
    cameras: list[CameraConfig] | None = Field(None, description="null: the default rig")

    @field_validator("image_size")
    @classmethod
    def _image_size(cls, value: tuple[int, int]) -> tuple[int, int]:
        if not all(8 <= v <= 2048 for v in value):
            raise ValueError(f"image_size must be two sizes in [8, 2048] px, got {value}")
        return value


RobotConfig = tagged(WheeledRobotConfig, UavRobotConfig, QuadrupedRobotConfig, CarRobotConfig, default="wheeled")

# ---------------------------------------------------------------------------------------------- controllers


class UnicycleControllerConfig(Section):
    """Kanayama-style tracking for differential-drive bodies (``controllers.unicycle``)."""

    type: Literal["unicycle"] = "unicycle"
    rate_hz: float = Field(50.0, gt=0, le=1000)
    k_x: NonNegFloat = Field(3.0, description="along-track gain [1/s]")
    k_y: NonNegFloat = Field(25.0, description="cross-track gain [1/m^2] (scaled by the reference speed)")
    k_theta: NonNegFloat = Field(4.0, description="heading gain [1/s]")


class SE3ControllerConfig(Section):
    """Lee-style geometric tracking on SE(3) for multirotors (``controllers.quadrotor``)."""

    type: Literal["se3"] = "se3"
    rate_hz: float = Field(100.0, gt=0, le=2000)
    k_x: tuple[NonNegFloat, NonNegFloat, NonNegFloat] = Field((10.0, 10.0, 12.0), description="position [1/s^2]")
    k_v: tuple[NonNegFloat, NonNegFloat, NonNegFloat] = Field((6.0, 6.0, 7.0), description="velocity [1/s]")
    k_r: tuple[NonNegFloat, NonNegFloat, NonNegFloat] = Field(
        (400.0, 400.0, 100.0), description="attitude, times the inertia [1/s^2]"
    )
    k_w: tuple[NonNegFloat, NonNegFloat, NonNegFloat] = Field(
        (40.0, 40.0, 20.0), description="body rate, times the inertia [1/s]"
    )
    max_tilt_deg: float = Field(50.0, gt=5, lt=85, description="tilt the desired force is limited to")
    min_thrust_fraction: float = Field(0.2, ge=0, lt=1, description="least vertical force, share of the weight")


class TVLQRControllerConfig(Section):
    """Drake's finite-horizon (time-varying) LQR around the timed reference (``controllers.quadrotor``)."""

    type: Literal["tvlqr"] = "tvlqr"
    rate_hz: float = Field(100.0, gt=0, le=2000)
    q_position: PositiveFloat = 10.0
    q_velocity: PositiveFloat = 1.0
    q_attitude: PositiveFloat = 1.0
    q_rate: PositiveFloat = 0.1
    r_thrust: PositiveFloat = 0.1
    max_tilt_deg: float = Field(60.0, gt=5, lt=85, description="tilt the nominal attitude is limited to")


class TwistTrackerConfig(Section):
    """Body-level tracking of a timed reference with twist commands, for legged bodies (``controllers.legged``)."""

    type: Literal["twist_tracker"] = "twist_tracker"
    rate_hz: float = Field(50.0, gt=0, le=1000)
    k_pos: NonNegFloat = Field(2.0, description="position feedback [1/s]")
    k_yaw: NonNegFloat = Field(3.0, description="heading feedback [1/s]")


class LQRCarControllerConfig(Section):
    """nuPlan's LQR tracker on the kinematic bicycle (``controllers.car``): a one-step LQR on the speed and one
    on (lateral error, heading error, steering angle) with steering rate as input, each over ``horizon`` steps
    of ``dt``. Defaults are nuPlan's / NAVSIM's."""

    type: Literal["lqr"] = "lqr"
    rate_hz: float = Field(10.0, gt=0, le=1000)
    q_long: PositiveFloat = Field(10.0, description="weight on the speed error at the horizon")
    r_long: PositiveFloat = Field(1.0, description="weight on the acceleration")
    q_lat: tuple[NonNegFloat, NonNegFloat, NonNegFloat] = Field(
        (1.0, 10.0, 0.0), description="weights on lateral error, heading error, steering angle"
    )
    r_lat: PositiveFloat = Field(1.0, description="weight on the steering rate")
    dt: PositiveFloat = Field(0.1, le=1.0, description="discretisation step [s]")
    horizon: int = Field(10, ge=2, le=100, description="steps the one-step LQR looks ahead")
    stopping_velocity: PositiveFloat = Field(0.2, description="below this reference and speed: P stop [m/s]")
    stopping_gain: PositiveFloat = Field(0.5, description="P gain of the stopping controller [1/s]")


class PurePursuitControllerConfig(Section):
    """Pure pursuit on the rear axle with a speed P loop and acceleration feed-forward (``controllers.car``)."""

    type: Literal["pure_pursuit"] = "pure_pursuit"
    rate_hz: float = Field(10.0, gt=0, le=1000)
    lookahead_time: NonNegFloat = Field(0.8, description="look-ahead distance per unit speed [s]")
    lookahead_min: PositiveFloat = Field(4.0, description="shortest look-ahead distance [m]")
    k_speed: NonNegFloat = Field(1.0, description="speed error gain [1/s]")


CONTROLLER_SECTIONS: dict[str, type[Section]] = {
    "unicycle": UnicycleControllerConfig,
    "twist_tracker": TwistTrackerConfig,
    "se3": SE3ControllerConfig,
    "tvlqr": TVLQRControllerConfig,
    "lqr": LQRCarControllerConfig,
    "pure_pursuit": PurePursuitControllerConfig,
}
ControllerConfig = tagged(*CONTROLLER_SECTIONS.values(), default="unicycle")

# ---------------------------------------------------------------------------------------------- policies


class ExpertPolicyConfig(Section):
    """Shortest path on the occupancy grid with clearance (``lab.policies.expert``)."""

    type: Literal["expert"] = "expert"
    spacing: bounded(0.0, 20.0, open_lo=True) | None = Field(
        None, description="waypoint spacing [m]; null: the family's"
    )
    turn_in_place_deg: float = Field(60.0, gt=0, le=180, description="turn on the spot above this error")
    stop_margin: bounded(0.0, 25.0) | None = Field(
        None,
        description="stop this far inside the success radius [m], at most half of it; null: the task's (0.3 m "
        "for point and object goals)",
    )


class ConstantVelocityPolicyConfig(Section):
    """Keeps going straight ahead at a constant speed (``lab.policies.constant_velocity``)."""

    type: Literal["constant_velocity"] = "constant_velocity"
    spacing: bounded(0.0, 20.0, open_lo=True) | None = Field(
        None, description="waypoint spacing [m]; null: the family's"
    )
    yaw_step_deg: float = Field(0.0, ge=-45, le=45, description="yaw change per waypoint")


class RandomPolicyConfig(Section):
    """Uniform random normalised waypoints times the family scale (``lab.policies.random``)."""

    type: Literal["random"] = "random"
    forward_only: bool = True


class NavFoMPolicyConfig(Section):
    """The NavFoM model as a policy (``lab.navfom.policy``)."""

    type: Literal["navfom"] = "navfom"
    checkpoint: str | None = Field(
        "navfom-tiny",
        description="directory made by NavFoM.save_pretrained, or 'navfom-tiny' (the checkpoint shipped with the "
        "lab, the default); null: the preset with random weights",
    )
    preset: Literal["tiny", "paper"] = Field("tiny", description="architecture when no checkpoint is given")
    dinov2_path: str | None = Field(
        None,
        description="with no checkpoint: DINOv2 tower weights, a transformers save_pretrained directory or "
        "'lab-dinov2' (pretrained on lab renders, shipped); null: the preset's random tower",
    )
    siglip_path: str | None = Field(
        None, description="with no checkpoint: SigLIP vision tower weights, a directory or 'lab-siglip' (shipped)"
    )
    init_seed: int = Field(0, ge=0, description="weight init seed of a preset model")
    budget: int | None = Field(
        None, ge=66, le=1_000_000, description="BATS token budget B; null: the model's (a checkpoint's training budget)"
    )
    stop_distance: bounded(0.0, 5.0) = Field(
        0.15,
        description="a plan whose waypoints all lie this close to the body (and turn less than stop_yaw_deg) "
        "is the STOP action [m]; 0: never",
    )
    stop_yaw_deg: NonNegFloat = Field(10.0, le=180, description="largest waypoint yaw of a STOP plan [deg]")
    eps: float = Field(0.1, gt=0, lt=1, description="BATS probability floor")
    bats_mode: Literal["deterministic", "bernoulli"] = "deterministic"
    threads: int | None = Field(None, ge=1, le=256, description="torch CPU threads; null: torch's default")

    @field_validator("dinov2_path", "siglip_path")
    @classmethod
    def _tower_exists(cls, value: str | None) -> str | None:
        from lab.navfom.shipped import resolve_tower

        if value is not None and not (Path(resolve_tower(value)) / "config.json").is_file():
            raise ValueError(f"no transformers tower (config.json) in {value[:80]!r}")
        return value

    @field_validator("checkpoint")
    @classmethod
    def _checkpoint_exists(cls, value: str | None) -> str | None:
        from lab.navfom.shipped import resolve_checkpoint

        path = resolve_checkpoint(value)  # the config keeps the name, so run hashes do not depend on the install
        if path is not None and not (Path(path) / "navfom_config.json").is_file():
            raise ValueError(f"no NavFoM checkpoint (navfom_config.json) in {value!r}")
        return value


class RemotePolicyConfig(Section):
    """A NavFoM policy server (``navlab serve``) over HTTP, as the paper deploys NavFoM (``lab.policies.remote``).

    Each episode is one server-side session (history and BATS live there). Frames travel as JPEG (the paper's
    "compressed observations") or lossless PNG. Without ``url`` the policy serves ``local`` on loopback in
    this process, so the whole HTTP path runs on one machine.
    """

    type: Literal["remote"] = "remote"
    url: str | None = Field(None, description="server base URL, e.g. http://gpu-box:8000; null: serve `local`")
    token_env: str = Field("NAVLAB_TOKEN", min_length=1, description="environment variable holding the bearer token")
    token_file: str | None = Field(None, description="file holding the bearer token (wins over token_env)")
    timeout_s: PositiveFloat = Field(10.0, le=600, description="per attempt: connect and read [s]")
    retries: int = Field(3, ge=0, le=10, description="retries after a refused or timed-out attempt")
    backoff_s: NonNegFloat = Field(0.25, le=60, description="wait before the first retry, doubling after [s]")
    encoding: Literal["jpeg", "png"] = Field("jpeg", description="frame codec: jpeg (lossy) or png (lossless)")
    jpeg_quality: int = Field(90, ge=1, le=100)
    local: NavFoMPolicyConfig = Field(default_factory=NavFoMPolicyConfig, description="the model served when no url")

    @field_validator("url")
    @classmethod
    def _http_url(cls, value: str | None) -> str | None:
        if value is not None and not value.startswith(("http://", "https://")):
            raise ValueError(f"must start with http:// or https://, got {value!r}")
        return value.rstrip("/") if value else value

    @field_validator("token_file")
    @classmethod
    def _token_file_exists(cls, value: str | None) -> str | None:
        if value is not None and not Path(value).is_file():
            raise ValueError(f"no such token file {value!r}")
        return value


class ReplayPolicyConfig(Section):
    """Plays back a recorded sequence of plans, one per planning tick (``lab.policies.replay``).

    The file is an ``.npz`` written by ``lab.policies.replay.write_replay``: ``plans`` ``(K, 8, 4)`` in the body
    frame of each plan's observation, ``t`` ``(K,)`` [s], ``valid`` ``(4,)`` and ``family``. After the last plan
    the policy answers the stop plan.
    """

    type: Literal["replay"] = "replay"
    file: str = Field(..., min_length=1, description="recorded plans (.npz, see lab.policies.replay)")
    scale: Literal["metric", "alpha"] = Field(
        "metric",
        description="metric: play the metres as recorded; alpha: rescale by alpha_task(body) / alpha_task(source)",
    )

    on_end: Literal["stop", "finish"] = Field(
        "stop", description="after the last plan: stop, or finish the last plan (its waypoints ahead) first"
    )
    finish_tolerance: bounded(0.0, 5.0, open_lo=True) = Field(
        0.15, description="finish: the last waypoint counts as reached within [m]"
    )
    finish_ticks: int = Field(20, ge=1, le=1000, description="finish: planning ticks allowed before stopping anyway")

    @field_validator("file")
    @classmethod
    def _file_exists(cls, value: str) -> str:
        if not Path(value).is_file():
            raise ValueError(f"no such replay file {value[:80]!r}")
        from lab.policies.replay import read_replay  # here: the module imports this schema

        read_replay(value)  # a file that is not a replay fails now, with its reason, not at run time
        return value


PolicyConfig = tagged(
    ExpertPolicyConfig,
    ConstantVelocityPolicyConfig,
    RandomPolicyConfig,
    NavFoMPolicyConfig,
    RemotePolicyConfig,
    ReplayPolicyConfig,
    default="expert",
)

# ---------------------------------------------------------------------------------------------- tasks


class PointGoalTaskConfig(Section):
    """Reach a point (``lab.tasks.point_goal``)."""

    type: Literal["point_goal"] = "point_goal"
    success_radius: bounded(0.0, 50.0, open_lo=True) = Field(1.0, description="distance to the goal point [m]")
    min_distance: bounded(0.0, 1000.0) = Field(3.0, description="minimum geodesic start-goal distance [m]")
    max_distance: bounded(0.0, 1000.0, open_lo=True) = Field(
        30.0, description="maximum geodesic start-goal distance [m]"
    )
    require_stop: bool = Field(True, description="success needs the policy's stop plan inside the radius")
    altitude: tuple[bounded(0.0, 200.0), bounded(0.0, 200.0)] | None = Field(
        None, description="flying bodies: start and goal altitude band [m]; null: 1 m to min(ceiling - 0.6, 10) m"
    )

    @model_validator(mode="after")
    def _distances(self) -> PointGoalTaskConfig:
        if self.max_distance <= self.min_distance:
            raise ValueError(f"max_distance must exceed min_distance ({self.min_distance})")
        if self.altitude is not None and self.altitude[1] < self.altitude[0]:
            raise ValueError(f"altitude: max {self.altitude[1]} is below min {self.altitude[0]}")
        return self


class ObjectGoalTaskConfig(Section):
    """Go to a named object, e.g. "go to the red chair" (``lab.tasks.object_goal``)."""

    type: Literal["object_goal"] = "object_goal"
    target: str | None = Field(None, description='e.g. "red chair" or "chair"; null: a random object')
    success_radius: bounded(0.0, 10.0, open_lo=True) = Field(1.0, description="distance to the object's footprint [m]")
    min_distance: bounded(0.0, 100.0) = Field(2.0, description="minimum geodesic start-goal distance [m]")
    require_stop: bool = True
    expert_view: Literal["map", "cameras"] = Field(
        "map",
        description='what the expert knows: "map" (where the object is, from the start) or "cameras" (ground '
        "bodies: it explores frontiers until a camera sees the object, then goes to it; demonstrations a "
        "policy that sees only its frames can imitate)",
    )
    view_range: float = Field(6.0, gt=0.5, le=30.0, description='"cameras": farthest the object counts as seen [m]')
    search: Literal["look_around", "frontier"] = Field(
        "look_around",
        description='"cameras": "look_around" first turns left on the spot for a full circle (a rule a policy can '
        'learn from its current frame), then explores frontiers if it saw nothing; "frontier": frontiers at once',
    )


class DrivingTaskConfig(Section):
    """Drive a highway-env scenario for its duration without collision or leaving the road (``lab.tasks.driving``).

    Success is the scene's ``duration`` driven without either; the episode record adds open-loop L2 and
    collision rates of the plans against the expert, and a PDM-style closed-loop score (``lab.metrics.driving``).
    """

    type: Literal["driving"] = "driving"
    progress_window: PositiveFloat = Field(4.0, le=4.0, description="window of the ego-progress ratio [s]")
    comfort_warmup: NonNegFloat = Field(
        2.0, le=10.0, description="first seconds left out of comfort (highway-env's start state settling) [s]"
    )


class VLNTaskConfig(Section):
    """Follow a route instruction through the apartment, R2R / VLN-CE style (``lab.tasks.vln``)."""

    type: Literal["vln"] = "vln"
    success_radius: bounded(0.0, 20.0, open_lo=True) = Field(
        3.0, description="geodesic distance to the route's end [m] (VLN-CE: 3)"
    )
    min_length: bounded(0.0, 200.0, open_lo=True) = Field(5.0, description="shortest route [m]")
    max_length: bounded(0.0, 200.0, open_lo=True) = Field(20.0, description="longest route [m]")
    rooms: tuple[Annotated[int, Field(ge=2, le=8)], Annotated[int, Field(ge=2, le=8)]] = Field(
        (2, 4), description="rooms a route runs through: min, max"
    )
    landmark_probability: float = Field(0.7, ge=0, le=1, description="chance a room passed adds a landmark")
    require_stop: bool = True

    @model_validator(mode="after")
    def _ranges(self) -> VLNTaskConfig:
        if self.max_length <= self.min_length:
            raise ValueError(f"max_length must exceed min_length ({self.min_length})")
        if self.rooms[1] < self.rooms[0]:
            raise ValueError(f"rooms: max {self.rooms[1]} is below min {self.rooms[0]}")
        return self


class ObjectSearchTaskConfig(Section):
    """Find an object named in open vocabulary, out of sight at the start (``lab.tasks.object_search``)."""

    type: Literal["object_search"] = "object_search"
    target: str | None = Field(None, description='e.g. "blue couch", "large bookcase"; null: a random object')
    success_radius: bounded(0.0, 10.0, open_lo=True) = Field(1.0, description="distance to the object's footprint [m]")
    min_distance: bounded(0.0, 100.0) = Field(3.0, description="minimum geodesic start-goal distance [m]")
    view_range: float = Field(5.0, gt=0.5, le=30.0, description="farthest an object counts as seen [m]")
    hidden_start: bool = Field(True, description="no matching object in view from the start")
    color_probability: float = Field(0.8, ge=0, le=1, description="chance a random target is named with colour")
    require_stop: bool = True


class TrackingTaskConfig(Section):
    """Follow a walking person, among look-alike distractors (``lab.tasks.tracking``)."""

    type: Literal["tracking"] = "tracking"
    shirt: str | None = Field(None, description='the target\'s shirt colour, e.g. "blue"; null: random')
    distractors: int = Field(2, ge=0, le=6, description="other people walking about")
    hard: bool = Field(False, description="distractors wear the target's shirt colour")
    speed: tuple[bounded(0.05, 2.5), bounded(0.05, 2.5)] = Field(
        (0.4, 0.5), description="walking speed range [m/s] (a slow walk about a flat; a 0.7 m/s base needs margin)"
    )
    band: tuple[bounded(0.0, 20.0), bounded(0.0, 20.0, open_lo=True)] = Field(
        (1.0, 3.0), description="following distance band [m]"
    )
    follow_distance: bounded(0.0, 20.0, open_lo=True) = Field(
        1.3, description="distance the expert keeps behind the target [m]"
    )
    view_range: float = Field(6.0, gt=0.5, le=30.0, description="farthest the target counts as in view [m]")

    @model_validator(mode="after")
    def _bands(self) -> TrackingTaskConfig:
        if self.band[1] <= self.band[0]:
            raise ValueError(f"band: max {self.band[1]} must exceed min {self.band[0]}")
        if self.speed[1] < self.speed[0]:
            raise ValueError(f"speed: max {self.speed[1]} is below min {self.speed[0]}")
        if not self.band[0] <= self.follow_distance <= self.band[1]:
            raise ValueError(f"follow_distance must lie in the band {self.band}")
        return self


class UavVlnTaskConfig(Section):
    """Fly to a landmark of the city named in an instruction and land on it (``lab.tasks.uav_vln``)."""

    type: Literal["uav_vln"] = "uav_vln"
    target: str | None = Field(None, description='e.g. "red tower"; null: a random landmark')
    success_radius: bounded(0.0, 50.0, open_lo=True) = Field(
        5.0, description="3-D geodesic distance to the landing point [m]"
    )
    min_distance: bounded(0.0, 1000.0) = Field(20.0, description="minimum geodesic start-goal distance [m]")
    max_distance: bounded(0.0, 1000.0, open_lo=True) = Field(
        150.0, description="maximum geodesic start-goal distance [m]"
    )
    altitude: tuple[bounded(0.0, 200.0), bounded(0.0, 200.0)] = Field((2.0, 8.0), description="start altitude band [m]")
    hover: float = Field(2.5, gt=0.5, le=10.0, description="landing point above the landmark's top [m]")
    landmark_probability: float = Field(0.5, ge=0, le=1, description="chance the route passes another landmark")
    require_stop: bool = True

    @model_validator(mode="after")
    def _distances(self) -> UavVlnTaskConfig:
        if self.max_distance <= self.min_distance:
            raise ValueError(f"max_distance must exceed min_distance ({self.min_distance})")
        if self.altitude[1] < self.altitude[0]:
            raise ValueError(f"altitude: max {self.altitude[1]} is below min {self.altitude[0]}")
        return self


TaskConfig = tagged(
    PointGoalTaskConfig,
    ObjectGoalTaskConfig,
    DrivingTaskConfig,
    VLNTaskConfig,
    ObjectSearchTaskConfig,
    TrackingTaskConfig,
    UavVlnTaskConfig,
    default="object_goal",
)

# ---------------------------------------------------------------------------------------------- loop


class RunnerConfig(Section):
    """Rates and termination of the closed loop."""

    policy_hz: float = Field(2.0, gt=0, le=50, description="planning rate [Hz]")
    control_hz: float | None = Field(None, gt=0, le=1000, description="null: the controller's rate")
    max_time_s: bounded(0.0, 3600.0, open_lo=True) = Field(90.0, description="episode timeout, simulated [s]")
    stuck_time_s: bounded(0.0, 600.0, open_lo=True) = Field(10.0, description="window of the stuck test [s]")
    stuck_distance: bounded(0.0, 10.0) = Field(
        0.15, description="staying this close to where the window began, all through it, is stuck [m]"
    )
    end_on_collision: bool = False


class ExecutionConfig(Section):
    """How plans reach the body (``lab.runner.planning``).

    ``sync``: the policy answers at once, in zero simulated time (the idealised loop). ``async`` (DESIGN.md): the
    body keeps tracking its current reference while a plan is computed from an observation taken at ``t_obs``;
    the plan takes over at the first control tick at or after ``t_obs + latency_s + jitter`` and is re-timed
    from the state then. One request is in flight at a time; a planning tick that finds one still in flight is
    skipped. ``auto``: async for a ``remote`` policy or any injected latency, jitter or loss, else sync.
    """

    mode: Literal["auto", "sync", "async"] = "auto"
    latency_s: NonNegFloat = Field(0.0, le=10.0, description="injected observation-to-plan delay, simulated [s]")
    jitter_s: NonNegFloat = Field(0.0, le=10.0, description="extra delay per request, uniform in [0, jitter_s] [s]")
    loss: float = Field(0.0, ge=0, le=1, description="probability a request is dropped (its plan never arrives)")
    seed: Seed = Field(0, description="seed of the jitter and loss draws (mixed with the episode seed)")

    @model_validator(mode="after")
    def _sync_is_ideal(self) -> ExecutionConfig:
        if self.mode == "sync" and (self.latency_s or self.jitter_s or self.loss):
            raise ValueError("latency_s, jitter_s and loss need mode async (or auto); sync plans in zero time")
        return self


class TimingConfig(Section):
    """Time parameterisation of plans (``lab.timing``)."""

    grid_points: int = Field(50, ge=10, le=1000, description="toppra grid size")
    yaw_length: bounded(0.0, 10.0, open_lo=True) = Field(0.3, description="metres of path per radian of yaw [m/rad]")
    max_reach: bounded(0.0, 1000.0, open_lo=True) | None = Field(None, description="[m]; null: 4x the family's x scale")
    sample_dt: float = Field(0.01, gt=0, le=0.1, description="reference sampling step [s]")


class CameraErrorConfig(Section):
    """Extrinsic calibration error: frames are rendered from cameras offset by these, the policy is told the
    nominal rig."""

    azimuth_deg: float = Field(0.0, ge=-90, le=90, description="error in every camera's azimuth [deg]")
    height: float = Field(0.0, ge=-1.0, le=1.0, description="error in every camera's mount height [m]")
    pitch_deg: float = Field(0.0, ge=-45, le=45, description="error in every camera's pitch [deg]")


class ActuatorConfig(Section):
    """What lies between the controller's command and the body: a first-order lag and a pure delay."""

    lag_s: NonNegFloat = Field(0.0, le=5.0, description="first-order lag time constant on every command field [s]")
    delay_s: NonNegFloat = Field(0.0, le=5.0, description="pure transport delay, whole control steps [s]")


class OdometryDriftConfig(Section):
    """Seeded random walk of the pose the policy and controller see (x, y, yaw in the body frame of each step);
    the true pose still judges the task. Standard deviations grow with the square root of distance or time."""

    xy_per_m: NonNegFloat = Field(0.0, le=1.0, description="position drift std after 1 m travelled [m/sqrt(m)]")
    yaw_per_m: NonNegFloat = Field(0.0, le=1.0, description="heading drift std after 1 m travelled [rad/sqrt(m)]")
    xy_per_s: NonNegFloat = Field(0.0, le=1.0, description="position drift std after 1 s [m/sqrt(s)]")
    yaw_per_s: NonNegFloat = Field(0.0, le=1.0, description="heading drift std after 1 s [rad/sqrt(s)]")


class PerturbationConfig(Section):
    """Sim-to-real imperfections applied in the closed loop (``lab.runner.perturb``); defaults change nothing.

    Latency (``execution``), control rate (``runner.control_hz``), wind (uav ``robot.wind``), friction and the
    multibody quadruped's mass (``robot.multibody``) have their own sections.
    """

    seed: Seed = Field(0, description="seed of the noise and drift draws (mixed with the episode seed)")
    image_noise_std: NonNegFloat = Field(0.0, le=255, description="Gaussian RGB noise std [intensity, 0-255]")
    depth_noise_std: NonNegFloat = Field(0.0, le=10, description="Gaussian depth noise std [m]")
    camera: CameraErrorConfig = Field(default_factory=CameraErrorConfig)
    actuator: ActuatorConfig = Field(default_factory=ActuatorConfig)
    odometry: OdometryDriftConfig = Field(default_factory=OdometryDriftConfig)
    mass_scale: PositiveFloat = Field(
        1.0,
        ge=0.25,
        le=4.0,
        description="true mass and inertia / what the planner and controller assume (wheeled, uav)",
    )


class MetricsConfig(Section):
    """Optional per-episode metrics (``lab.metrics.predicted_collision``)."""

    predicted_collision: bool = Field(False, description="check every plan against the depth cameras' point cloud")
    clearance: bounded(0.0, 5.0, open_lo=True) | None = Field(
        None, description="a plan closer than this is a collision [m]; null: body radius"
    )
    path_step: float = Field(0.05, gt=0.005, le=0.5, description="interpolation step along the plan [m]")
    floor_margin: NonNegFloat = Field(0.05, le=1.0, description="ground bodies: points this low are floor [m]")
    max_height: bounded(0.0, 200.0, open_lo=True) = Field(
        1.5, description="ground bodies: points above this clear the body [m]"
    )
    max_range: bounded(0.0, 200.0, open_lo=True) = Field(8.0, description="depth beyond this is not an obstacle [m]")


class OutputConfig(Section):
    """Where and what a run writes."""

    dir: str = "runs"
    plot: bool = True
    video: bool = False
    video_fps: float = Field(4.0, gt=0, le=60)
    save_trajectories: bool = True


class ExperimentConfig(Section):
    """One experiment: a scene, a body, its controller, a policy and a task, run for ``episodes``."""

    name: str = Field("experiment", min_length=1, max_length=64, pattern=r"^[A-Za-z0-9_.-]+$")
    seed: Seed = Field(0, description="base seed; episode i uses an independent seed derived from (seed, i)")
    episodes: int = Field(1, ge=1, le=100000)
    scene: SceneConfig = Field(default_factory=IndoorSceneConfig)
    robot: RobotConfig = Field(default_factory=WheeledRobotConfig)
    controller: ControllerConfig | None = Field(None, description="null: the robot's default controller")
    policy: PolicyConfig = Field(default_factory=ExpertPolicyConfig)
    task: TaskConfig = Field(default_factory=ObjectGoalTaskConfig)
    runner: RunnerConfig = Field(default_factory=RunnerConfig)
    execution: ExecutionConfig = Field(default_factory=ExecutionConfig)
    timing: TimingConfig = Field(default_factory=TimingConfig)
    output: OutputConfig = Field(default_factory=OutputConfig)
    perturb: PerturbationConfig = Field(default_factory=PerturbationConfig)
    metrics: MetricsConfig = Field(default_factory=MetricsConfig)

    @model_validator(mode="after")
    def _mass_mismatch(self) -> ExperimentConfig:
        if self.perturb.mass_scale != 1.0 and self.robot.type not in ("wheeled", "uav"):
            raise ValueError(
                "perturb.mass_scale applies to wheeled and uav bodies; the multibody quadruped has "
                "robot.multibody.mass_scale, the template and the car have no mass"
            )
        return self

    @model_validator(mode="after")
    def _voxels(self) -> ExperimentConfig:
        """A UAV plans on a voxel grid of its scene (``lab.tasks.aerial.voxel_grid``: ~0.2 m cells indoors, ~1 m
        outdoors): refuse one whose shortest-path graph would not fit this machine's memory (~0.4 kB a voxel)."""
        if self.robot.type != "uav" or self.scene.type not in ("indoor", "outdoor"):
            return self
        res = self.scene.resolution
        cell = (max(1, round(0.2 / res)) if res < 0.2 else max(1, round(1.0 / res))) * res
        sx, sy = self.scene.size if self.scene.type == "indoor" else (self.scene.size, self.scene.size)
        top = self.scene.wall_height if self.scene.type == "indoor" else self.scene.ceiling
        voxels = math.ceil(sx / cell) * math.ceil(sy / cell) * math.ceil(top / cell)
        if voxels > MAX_VOXELS:
            raise ValueError(
                f"a UAV in this scene plans over {voxels} voxels of {cell:g} m, more than {MAX_VOXELS}; use a smaller "
                "scene or a lower scene.ceiling"
            )
        return self

    @model_validator(mode="after")
    def _stop_margin(self) -> ExperimentConfig:
        margin = getattr(self.policy, "stop_margin", None)
        radius = getattr(self.task, "success_radius", None)
        if margin is not None and radius is not None and margin >= radius:
            raise ValueError(f"policy.stop_margin ({margin}) must be smaller than task.success_radius ({radius})")
        return self

    @model_validator(mode="after")
    def _rates(self) -> ExperimentConfig:
        control_hz = self.runner.control_hz or (self.controller.rate_hz if self.controller else 50.0)
        if control_hz < self.runner.policy_hz:
            raise ValueError(f"runner.control_hz ({control_hz}) must be >= runner.policy_hz")
        if not math.isfinite(control_hz):
            raise ValueError("runner.control_hz must be finite")
        return self
