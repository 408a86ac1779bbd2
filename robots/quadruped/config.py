"""The quadruped's config section (``type: quadruped``), both fidelities."""

from __future__ import annotations

from typing import Any, ClassVar, Literal

from pydantic import Field, model_validator

from lab.config.fields import NonNegFloat, bounded
from lab.config.strict import Section
from robots.config import CameraConfig, LimitsConfig, ProfiledSection

# Unitree A1 joint motors: 33.5 N m peak torque and 21 rad/s top joint speed (Unitree's published A1 specification,
# the figures Isaac Lab's A1 asset feeds its DC-motor actuator model). As there, the torque available falls
# linearly with speed in the driving direction (a DC motor's curve through both figures) and the plant's URDF
# effort limits (20 N m hip, 55 N m thigh and calf) still cap it.
PROFILES: dict[str, dict[str, Any]] = {
    "ideal": {},
    "a1": {"fidelity": "multibody", "multibody": {"motor_stall_torque": 33.5, "motor_no_load_speed": 21.0}},
}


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
    motor_stall_torque: bounded(0.0, 200.0, open_lo=True) | None = Field(
        None, description="joint motors' torque at standstill [N m] (null: the URDF effort limits alone)"
    )
    motor_no_load_speed: bounded(0.1, 200.0) | None = Field(
        None, description="joint speed where the driving torque reaches zero [rad/s] (with motor_stall_torque)"
    )

    @model_validator(mode="after")
    def _motor(self) -> QuadrupedMultibodyConfig:
        if (self.motor_stall_torque is None) != (self.motor_no_load_speed is None):
            raise ValueError("motor_stall_torque and motor_no_load_speed go together (both set or both null)")
        return self


class QuadrupedRobotConfig(ProfiledSection):
    """A legged body driven through a body-twist interface (``robots.quadruped``).

    ``template`` is a reduced-order Drake LeafSystem (planar body with first-order velocity response,
    acceleration limits and gait-induced oscillation) whose defaults are fitted to step responses of
    ``multibody``: the Unitree A1 on Drake's MultibodyPlant walked by the trot controller of
    ``robots.quadruped.locomotion`` (settings in the ``multibody`` subsection). ``profile: a1`` is that A1 with
    its joint motors' torque-speed line (``robots.quadruped.motors``); a profile fills the keys the file leaves out.
    """

    PROFILES: ClassVar[dict[str, dict[str, Any]]] = PROFILES
    type: Literal["quadruped"] = "quadruped"
    profile: Literal["ideal", "a1"] = Field(
        "ideal", description="named platform: ideal (URDF limits only) or a1 (multibody, Unitree's motor curve)"
    )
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
