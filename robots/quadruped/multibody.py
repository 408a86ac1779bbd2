"""The quadruped at fidelity ``multibody``: the Unitree A1 on Drake's MultibodyPlant, walked by a trot.

Physics is ``robots.quadruped.a1_plant`` (discrete SAP, point contact on the toes, implicit in-plant joint
PD); the A1's onboard controller is ``robots.quadruped.locomotion.TrotController`` at ``control_hz``,
run inside ``advance``. The body takes the same ``TwistCommand`` interface as the template and mirrors the
A1 into the scene's PyBullet world after every ``advance``.
"""

from __future__ import annotations

import logging
import math
from typing import Any

import numpy as np

from lab.protocols import Embodiment
from lab.types import Command, Family, Limits, Outcome, Pose, RobotState, TwistCommand, wrap_angle
from robots.quadruped.a1_plant import A1Plant, build_a1
from robots.quadruped.config import QuadrupedRobotConfig
from robots.quadruped.leg_kinematics import standing_joint_angles
from robots.quadruped.locomotion import TrotController
from robots.quadruped.mirror import A1Mirror
from robots.quadruped.motors import limit_feedforward
from robots.quadruped.robot import RADIUS, checked_twist, declared_limits, default_rig
from robots.rigs import rig_from_config

SETTLE_S = 0.2  # [s] the stand is settled this long at reset (contact compression), then the clock restarts


class _DropHalfSpaceWarning(logging.Filter):
    """Drake warns that a rigid half-space takes no part in deformable contact; there is none here."""

    def filter(self, record: logging.LogRecord) -> bool:
        return "half spaces are not currently supported" not in record.getMessage()


logging.getLogger("drake").addFilter(_DropHalfSpaceWarning())


def quat_to_rot(w: float, x: float, y: float, z: float) -> np.ndarray:
    """Rotation matrix of the quaternion ``(w, x, y, z)``, normalised first.

    The plant's discrete update drifts the floating base's quaternion off unit length (~1e-4 over a second
    of trotting); Drake normalises when it evaluates poses, and so must this.
    """
    n = math.sqrt(w * w + x * x + y * y + z * z)
    w, x, y, z = w / n, x / n, y / n, z / n
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )


def rot_to_rpy(rot: np.ndarray) -> tuple[float, float, float]:
    """Roll, pitch, yaw [rad] of ``R = Rz(yaw) Ry(pitch) Rx(roll)`` (Drake's and PyBullet's convention)."""
    roll = math.atan2(rot[2, 1], rot[2, 2])
    pitch = -math.asin(max(-1.0, min(1.0, rot[2, 0])))
    yaw = math.atan2(rot[1, 0], rot[0, 0])
    return roll, pitch, yaw


class MultibodyQuadruped(Embodiment):
    """The Unitree A1 (12 actuated joints, 12.46 kg) on Drake, driven by ``TwistCommand`` through its trot.

    Dynamics: ``robots.quadruped.a1_plant`` stepped at ``multibody.time_step`` (``physics_dt``) by a Drake
    ``Simulator``; every ``round(1 / (control_hz * time_step))`` steps the trot controller reads the trunk
    pose and velocity and the joint angles, and writes the PD targets and feedforward torques (a zero-order
    hold, as on the robot). The plant's floor is z = 0; the scene's floor height (the reset pose's z) is added
    to everything reported.

    Time step: 2 ms by default, with the controller at 500 Hz (one tick per step, the rate of the A1's own
    low-level loop). Measured here (0.5 m/s open-loop command; stand for 2 s; one shared CPU core):

    ==========  ==========  ============  ==============  ================
    step        controller  walk speed    stand sag       real-time factor
    ==========  ==========  ============  ==============  ================
    1 ms        1000 Hz     0.516 m/s     0.06 mm         1.9x
    2 ms        500 Hz      0.514 m/s     0.5 mm          3.6x
    5 ms        200 Hz      0.508 m/s     2.0 mm          8.3x
    10 ms       100 Hz      0.494 m/s     4.5 mm          14.7x
    ==========  ==========  ============  ==============  ================

    SAP with the implicit PD is stable over the whole range the schema allows (to 10 ms); 2 ms stays within
    0.5 % of the 1 ms gait and keeps the contact compression (SAP's time-step-dependent compliance) under a
    millimetre, at ~4x real time: ~0.25 ms of Drake and ~0.2 ms of Python per step.

    ``state()`` reports the trunk origin: ``pose.z`` is its height minus ``base_height`` (the floor height
    while standing, as the template reports it), roll, pitch, yaw of the trunk; ``velocity`` the trunk
    origin's world velocity, ``angular_velocity`` the trunk's world angular velocity, ``yaw_rate`` its z.

    Args:
        cfg: The robot's config section (``fidelity: multibody``; settings in ``cfg.multibody``).
        scene: Any object with ``client`` (a PyBullet client id); the A1 mirror is added to that client.
    """

    family = Family.INDOOR
    default_controller = "twist_tracker"
    fidelity = "multibody"

    def __init__(self, cfg: QuadrupedRobotConfig, scene: Any) -> None:
        mb = cfg.multibody
        self.cfg = cfg
        self.scene = scene
        self.client: int = scene.client
        self.physics_dt = mb.time_step
        self.radius = RADIUS
        self.limits = Limits(**cfg.limits.model_dump()) if cfg.limits is not None else declared_limits(cfg)
        self.rig = rig_from_config(cfg.cameras) if cfg.cameras else default_rig()
        self.a1: A1Plant = build_a1(mb)
        self.plant = self.a1.plant
        self.steps_per_tick = max(1, round(1.0 / (mb.control_hz * mb.time_step)))
        self.controller = TrotController(cfg, self.steps_per_tick * mb.time_step)
        self.mirror = A1Mirror(self.client)
        self.body_id = self.mirror.body_id
        self.command = TwistCommand(0.0)
        self._q_stand = standing_joint_angles(cfg.base_height, mb.stance_width)
        self._steps = 0  # physics steps since reset: the clock is steps * physics_dt, never drifting
        self._t_goal = 0.0  # [s] the time callers asked to advance to
        self._z0 = 0.0  # [m] floor height (the reset pose's z)
        self._n0 = 0  # plant steps taken by the settling before the reset's t = 0
        self._fall: tuple[Outcome, str] | None = None
        self._motor_ticks = 0  # controller ticks since reset, and those where a joint hit the motor envelope
        self._motor_saturated = 0
        self.reset(Pose())

    # -- Embodiment protocol
    def reset(self, pose: Pose) -> None:
        """Stand at rest at ``pose`` (x, y, yaw; z is the floor under the feet), command zero, clock 0 s.

        The joints start at the standing IK solution for ``base_height``, toes touching the floor; the
        controller then holds that stand for ``SETTLE_S`` so the contacts compress and the PD takes the
        weight, after which the body is put back at ``pose``'s x, y, yaw at rest and the clock restarts.
        """
        self._z0 = pose.z
        self._place(pose.x, pose.y, pose.yaw, self.cfg.base_height, self._q_stand.ravel())
        self.controller.reset()
        self._fall = None
        self.apply(TwistCommand(0.0))
        sim = self.a1.simulator
        sim.get_mutable_context().SetTime(0.0)
        sim.Initialize()
        k = self.steps_per_tick
        settle = k * math.ceil(SETTLE_S / (k * self.physics_dt))
        for n in range(0, settle, k):
            self._control()
            sim.AdvanceTo((n + k) * self.physics_dt)
        q = self.plant.GetPositions(self.a1.context)
        self._place(pose.x, pose.y, pose.yaw, float(q[6]), q[self.a1.q_joints])
        self._n0 = settle
        self._steps, self._t_goal, self._fall = 0, 0.0, None
        self._motor_ticks = self._motor_saturated = 0
        self._sync()

    def apply(self, command: Command) -> None:
        """Hold ``command`` (body-frame vx, vy [m/s], wz [rad/s]) until the next call.

        Raises:
            TypeError: For anything but a ``TwistCommand``.
            ValueError: For a command with a non-finite component.
        """
        self.command = checked_twist(command, type(self).__name__)
        self.controller.set_command(command.vx, command.vy, command.wz)

    def advance(self, dt: float) -> None:
        """Step the plant to the requested time to within half a physics step (remainders carry over).

        The controller runs at the start of every control period (every ``steps_per_tick`` steps since
        reset) and checks for a fall there.
        """
        if dt < 0:
            raise ValueError(f"advance needs dt >= 0, got {dt}")
        self._t_goal += dt
        goal = round(self._t_goal / self.physics_dt)
        if goal <= self._steps:
            return
        sim, k = self.a1.simulator, self.steps_per_tick
        while self._steps < goal:
            if self._steps % k == 0:
                self._control()
            nxt = min(goal, (self._steps // k + 1) * k)
            # Times as whole steps times the step, as Drake computes its periodic update times: after
            # AdvanceTo(n dt) exactly the updates at 0, dt, ..., (n - 1) dt have run, never one more.
            sim.AdvanceTo((self._n0 + nxt) * self.physics_dt)
            self._steps = nxt
        self._sync()

    def state(self) -> RobotState:
        """Trunk pose (z less ``base_height``), world velocity [m/s], yaw rate and angular velocity [rad/s]."""
        x = self.plant.GetPositionsAndVelocities(self.a1.context)
        rot = quat_to_rot(*x[0:4])
        roll, pitch, yaw = rot_to_rpy(rot)
        nq = self.plant.num_positions()
        w, v = x[nq : nq + 3], x[nq + 3 : nq + 6]
        return RobotState(
            t=self._steps * self.physics_dt,
            pose=Pose(
                float(x[4]), float(x[5]), float(x[6]) + self._z0 - self.cfg.base_height, wrap_angle(yaw), roll, pitch
            ),
            velocity=(float(v[0]), float(v[1]), float(v[2])),
            yaw_rate=float(w[2]),
            angular_velocity=(float(w[0]), float(w[1]), float(w[2])),
        )

    def failure(self) -> tuple[Outcome, str] | None:
        """``(Outcome.FELL, reason)`` once the trunk was lower than ``fall_height`` above the floor or tilted
        past ``fall_tilt_deg`` at any controller tick since ``reset``; None otherwise."""
        return self._fall

    # -- extras
    def actuator_metrics(self) -> dict[str, float]:
        """``motor_saturation``: share of controller ticks since reset at which a joint's torque hit the motors'
        torque-speed envelope (only with ``multibody.motor_stall_torque`` set)."""
        if self.cfg.multibody.motor_stall_torque is None:
            return {}
        return {"motor_saturation": self._motor_saturated / max(self._motor_ticks, 1)}

    def base_height(self) -> float:
        """Height [m] of the trunk origin above the world's z = 0 now."""
        return float(self.plant.GetPositions(self.a1.context)[6]) + self._z0

    def joint_positions(self) -> np.ndarray:
        """The 12 joint angles [rad], FR, FL, RR, RL x hip, upper (thigh), lower (calf)."""
        return self.plant.GetPositions(self.a1.context)[self.a1.q_joints]

    def shove(self, dv_world: tuple[float, float, float]) -> None:
        """Add ``dv_world`` [m/s] (world frame) to the trunk's velocity, as an impulsive push would.

        The joint rates are kept, so the legs move along with the trunk: the whole robot's momentum changes
        by ``m dv`` and the feet start sliding; friction and the controller take it from there.
        """
        ctx = self.a1.context
        v = self.plant.GetVelocities(ctx)
        v[3:6] += np.asarray(dv_world, dtype=float)
        self.plant.SetVelocities(ctx, v)

    # -- internals
    def _place(self, x: float, y: float, yaw: float, z: float, joints: np.ndarray) -> None:
        """Trunk origin at (x, y, z) [m] in the plant (floor at 0), level, heading ``yaw``; legs at ``joints``."""
        ctx = self.a1.context
        q = np.zeros(self.plant.num_positions())
        q[0:4] = (math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2))
        q[4:7] = (x, y, z)
        q[self.a1.q_joints] = joints
        self.plant.SetPositions(ctx, q)
        self.plant.SetVelocities(ctx, np.zeros(self.plant.num_velocities()))

    def _control(self) -> None:
        """One controller tick: read the plant, check for a fall, write the PD targets and feedforward."""
        a1 = self.a1
        x = self.plant.GetPositionsAndVelocities(a1.context)
        nq = self.plant.num_positions()
        rot = quat_to_rot(*x[0:4])
        if self._fall is None:
            self._check_fall(float(x[6]), rot)
        q = x[a1.q_joints].reshape(4, 3)
        q_des, v_des, tau = self.controller.update(rot, x[nq + 3 : nq + 6], x[nq : nq + 3], q)
        mb = self.cfg.multibody
        if mb.motor_stall_torque is not None:
            # The drive delivers what its speed allows: the PD's torque at this tick's state plus the
            # feedforward, moved into the envelope through the feedforward (the PD itself stays implicit).
            v = x[nq + a1.v_joints].reshape(4, 3)
            pd = mb.kp * (q_des - q) + mb.kd * (v_des - v)
            tau, saturated = limit_feedforward(
                pd, tau, v, mb.motor_stall_torque, mb.motor_no_load_speed, a1.effort_limit.reshape(4, 3)
            )
            self._motor_ticks += 1
            self._motor_saturated += int(saturated.any())
        order = a1.actuator_of_leg
        d = np.empty(24)
        d[order] = q_des.ravel()
        d[12 + order] = v_des.ravel()
        a1.desired_state.FixValue(a1.context, d)
        u = np.empty(12)
        u[order] = tau.ravel()
        a1.feedforward.FixValue(a1.context, u)

    def _check_fall(self, height: float, rot: np.ndarray) -> None:
        # Tilt of the trunk's z axis from vertical bounds both |roll| and |pitch| from above; use the
        # Euler angles themselves, as the template and the config's ``fall_tilt_deg`` do.
        roll, pitch, _ = rot_to_rpy(rot)
        tilt = math.degrees(max(abs(roll), abs(pitch)))
        if height < self.cfg.fall_height:
            self._fall = (Outcome.FELL, f"base height {height:.3f} m < {self.cfg.fall_height} m above the floor")
        elif tilt > self.cfg.fall_tilt_deg:
            self._fall = (Outcome.FELL, f"tilt {tilt:.0f} deg > {self.cfg.fall_tilt_deg} deg")

    def _sync(self) -> None:
        """Put the PyBullet mirror where the plant is: trunk origin pose and the 12 joint angles."""
        q = self.plant.GetPositions(self.a1.context)
        roll, pitch, yaw = rot_to_rpy(quat_to_rot(*q[0:4]))
        position = (float(q[4]), float(q[5]), float(q[6]) + self._z0)
        self.mirror.sync(position, (roll, pitch, yaw), q[self.a1.q_joints].tolist())
