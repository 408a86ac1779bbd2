"""The experiment schema (pydantic v2). Extra keys are forbidden; component sections are discriminated on
``type``. Each component receives only its own section.

The component sections live beside their components (``robots/wheeled/config.py``, ``lab/tasks/config.py``,
...) and reach the schema through their registries: each union below is built from one registry's
``configs()``. The loop's own sections (runner, execution, timing, perturbations, metrics, output) are here.
Defaults are the values a user gets without writing them; ``navlab validate FILE`` prints the resolved tree,
``navlab config --doc`` writes the reference of every field.
"""

from __future__ import annotations

import math
from typing import Literal

from pydantic import Field, model_validator

import controllers
import robots
import scenes
from lab import policies, tasks
from lab.config.fields import MAX_VOXELS, NonNegFloat, PositiveFloat, Seed, bounded, tagged
from lab.config.strict import Section
from lab.estimation.config import EstimationConfig
from lab.ros.config import RosConfig

SceneConfig = tagged(*scenes.SCENES.configs(), default=scenes.SCENES.default)
RobotConfig = tagged(*robots.ROBOTS.configs(), default=robots.ROBOTS.default)
ControllerConfig = tagged(*controllers.CONTROLLERS.configs(), default=controllers.CONTROLLERS.default)
PolicyConfig = tagged(*policies.POLICIES.configs(), default=policies.POLICIES.default)
TaskConfig = tagged(*tasks.TASKS.configs(), default=tasks.TASKS.default)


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
    """How plans reach the body (``lab.runner.execution``).

    ``sync``: the policy answers at once, in zero simulated time (the idealised loop). ``async``
    (docs/architecture.md): the body keeps tracking its current reference while a plan is computed from an
    observation taken at ``t_obs``; the plan takes over at the first control tick at or after
    ``t_obs + latency_s + jitter`` and is re-timed from the state then. One request is in flight at a time; a
    planning tick that finds one still in flight is skipped. ``auto``: async for a ``remote`` policy or any
    injected latency, jitter or loss, else sync.
    """

    mode: Literal["auto", "sync", "async"] = "auto"
    transport: Literal["direct", "ros"] = Field(
        "direct", description="direct: the policy is called in process; ros: through ROS 2 messages (lab.ros.bridge)"
    )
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
    timed_overrun: Literal["retime", "slow_down"] = Field(
        "retime",
        description="a driving plan whose instants the body cannot keep: followed along its path, speed changed "
        "toward the plan's within the limits (retime), or slowed down uniformly, start speed included (slow_down)",
    )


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
    video: bool = Field(False, description="write each episode's camera video (tiles, top-down inset, overlay)")
    video_fps: float = Field(
        5.0, gt=0, le=60, description="video frames per simulated second; playback runs at this rate (real time)"
    )
    video_size: int = Field(256, ge=64, le=1024, description="pixels a side of each camera tile in the video [px]")
    bag: bool = Field(False, description="write each episode as a ROS 2 bag (MCAP): odometry, tf, cameras, plans")
    save_trajectories: bool = True


class ExperimentConfig(Section):
    """One experiment: a scene, a body, its controller, a policy and a task, run for ``episodes``."""

    name: str = Field(
        "experiment", min_length=1, max_length=64, pattern=r"^[A-Za-z0-9_.-]+$", description="run directory prefix"
    )
    seed: Seed = Field(0, description="base seed; episode i uses an independent seed derived from (seed, i)")
    episodes: int = Field(1, ge=1, le=100000, description="episodes to run (more resumes a finished run)")
    scene: SceneConfig = Field(default_factory=scenes.SCENES.config(scenes.SCENES.default))
    robot: RobotConfig = Field(default_factory=robots.ROBOTS.config(robots.ROBOTS.default))
    controller: ControllerConfig | None = Field(None, description="null: the robot's default controller")
    policy: PolicyConfig = Field(default_factory=policies.POLICIES.config(policies.POLICIES.default))
    task: TaskConfig = Field(default_factory=tasks.TASKS.config(tasks.TASKS.default))
    runner: RunnerConfig = Field(default_factory=RunnerConfig)
    execution: ExecutionConfig = Field(default_factory=ExecutionConfig)
    timing: TimingConfig = Field(default_factory=TimingConfig)
    output: OutputConfig = Field(default_factory=OutputConfig)
    perturb: PerturbationConfig = Field(default_factory=PerturbationConfig)
    estimation: EstimationConfig = Field(default_factory=EstimationConfig)
    ros: RosConfig = Field(default_factory=RosConfig)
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
    def _hold_altitude(self) -> ExperimentConfig:
        if getattr(self.task, "hold_altitude", False) and self.robot.type != "uav":
            kind = self.robot.type
            raise ValueError(f"task.hold_altitude: only a flying body holds an altitude, robot.type is {kind}")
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
