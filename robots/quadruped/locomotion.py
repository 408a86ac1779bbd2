"""The A1's onboard locomotion controller: a body twist command in, joint targets and torques out (a trot).

``TrotController`` runs at ``control_hz`` inside ``robots.quadruped.multibody.MultibodyQuadruped`` (the role
of the A1's own controller; the lab's 50 Hz ``twist_tracker`` sits above it and only sends twists). Per tick:

1. The command is capped to the gait's speed range and rate limited (``cmd_accel``, ``cmd_yaw_acc``), so a
   step in the command becomes a ramp the feet can push.
2. ``TrotSchedule`` advances the trot: diagonal pairs FR + RL and FL + RR swing in turn, half a period
   each. It starts from and stops at a phase boundary (all four feet down) only, so the body stands on four
   feet when the command and the body velocity are ~0. Starting and stopping have hysteresis: a standing
   body starts on a command above ``START_SPEED`` / ``START_YAW_RATE`` (or when pushed faster than
   ``STOP_SPEED`` / ``STOP_YAW_RATE``); a trotting one keeps trotting while the command is above the lower
   ``HOLD_SPEED`` / ``HOLD_YAW_RATE`` or the body still moves, and stops only after ``SETTLE_CYCLES`` whole
   quiet cycles (every foot has stepped back under its hip), so a command hovering near zero (a tracker
   settling on its goal) does not start and stop the gait every half cycle.
3. Stance feet move in the trunk frame against the commanded twist (``-v - w x p``, with ``v`` and ``w``
   the command plus ``STANCE_FEEDBACK`` times its error against the measured body twist, clipped to
   ``FEEDBACK_LIMIT``, which takes out the ~8 % the trot otherwise overshoots by): the joint PD then pushes
   the body along. Their height stays ``-(base_height - toe radius)`` in the trunk frame.
4. Attitude: on two diagonal feet, a trunk-frame target holds nothing about the support line through them
   (turning the whole robot about that line leaves every trunk-frame foot position unchanged), so a roll or
   pitch picked up there was only undone by the next touchdown, and under quick lateral and yaw demands it
   grew step after step until the robot fell over the line. The stance targets are therefore sent rotated by
   ``attitude_gain`` times the trunk's tilt, ``p = Ry(k pitch) Rx(k roll) p_target`` (their rates get the
   matching ``k w x p``): the PD then sees ``~k theta x p`` whenever the trunk tilts, rotation about the
   support line included, and pushes the trunk back level. The gain ramps in over ``ATTITUDE_BLEND`` of a
   stance after touchdown, so the joint targets never jump; swing feet keep plain trunk-frame targets.
5. Swing feet travel from lift-off to a Raibert touchdown point: ``hip + v_cmd T_st / 2 + k (v - v_cmd)``
   plus the yaw-rate term ``(T_st / 2) w_cmd x hip``, with a minimum-jerk horizontal blend and a
   ``swing_height`` lift. ``k = raibert_gain`` is ~``sqrt(h / g)``, the capture point's time constant: a
   velocity error is caught within a step (sideways too, where the body otherwise drifts over the support
   line). All foot targets stay inside the leg's reach (``MAX_STEP``, ``REACH``), so the IK does not
   saturate and flip a leg straight.
6. Leg IK turns the foot targets into joint targets (and their rates through the foot Jacobians); the
   feedforward is the weight carried by the stance feet, ``tau = -J^T R^T (0, 0, m g / n)``, so the PD works
   only on errors and the body does not sag by ``m g / k``.

All state is plain numpy in fixed-size arrays; nothing is random, so runs are deterministic.
"""

from __future__ import annotations

import math

import numpy as np

from robots.quadruped.config import QuadrupedRobotConfig
from robots.quadruped.leg_kinematics import foot_jacobians, leg_ik, nominal_feet

G = 9.81  # [m/s^2]
A1_MASS = 12.458  # [kg] the URDF's total: the controller's model, unchanged by a plant's ``mass_scale``
# Pair A (FR, RL) swings in the first half of the cycle, pair B (FL, RR) in the second.
PAIR_B = np.array([False, True, True, False])
START_SPEED = 0.02  # [m/s] a command above this (or START_YAW_RATE) starts the trot of a standing body
START_YAW_RATE = 0.05  # [rad/s]
HOLD_SPEED = 0.01  # [m/s] a trotting body keeps trotting while the command is above this (or HOLD_YAW_RATE)
HOLD_YAW_RATE = 0.025  # [rad/s]
STOP_SPEED = 0.1  # [m/s] the trot stops (at a phase boundary) only once the body is slower than this, and a
# standing body pushed faster than this starts stepping (the Raibert term then places the feet to catch it)
STOP_YAW_RATE = 0.2  # [rad/s]
SETTLE_CYCLES = 1  # whole trot cycles with the command and the body quiet before the trot stops
VELOCITY_TAU = 0.05  # [s] low-pass on the measured body velocity the foot placement feeds back
STANCE_FEEDBACK = np.array([1.0, 1.0, 1.0])  # stance feet slide at cmd + k (cmd - measured): 8 % -> 3 % error
# (2 halves it again at 0.5 m/s but makes the trot yaw away at 0.9 m/s)
FEEDBACK_LIMIT = np.array([0.15, 0.15, 0.3])  # [m/s, m/s, rad/s] the feedback's error is clipped to this: the
# steady error is a few % of the command; a large one (a push, a stumble, a turn the body lags) is the foot
# placement's to catch, and doubling it into the stance slide ran the stance feet out of reach and yawed the
# body away
ATTITUDE_BLEND = 0.3  # the attitude gain of a stance foot ramps in over this fraction of a stance
# Reach: horizontal offsets of the foot targets from under the hip stay inside ellipses with these half axes
# (x, y) [m], inside the leg's workspace at stance height (the leg at most 0.342 m of its 0.359 m).
MAX_STEP = np.array([0.15, 0.15])  # [m] touchdown points
REACH = np.array([0.2, 0.15])  # [m] stance feet (they slide on from their touchdown points)


def tilt_of(rot: np.ndarray) -> tuple[float, float]:
    """Roll and pitch [rad] of ``R = Rz(yaw) Ry(pitch) Rx(roll)``."""
    return math.atan2(rot[2, 1], rot[2, 2]), -math.asin(max(-1.0, min(1.0, rot[2, 0])))


def tilt_powers(tilt: tuple[float, float], k: np.ndarray) -> np.ndarray:
    """``Ry(k pitch) Rx(k roll)`` for each scale in ``k`` (n,): the trunk's tilt scaled, ``(n, 3, 3)``."""
    roll, pitch = k * tilt[0], k * tilt[1]
    cr, sr, cp, sp = np.cos(roll), np.sin(roll), np.cos(pitch), np.sin(pitch)
    out = np.empty((len(k), 3, 3))
    out[:, 0, 0], out[:, 0, 1], out[:, 0, 2] = cp, sp * sr, sp * cr
    out[:, 1, 0], out[:, 1, 1], out[:, 1, 2] = 0.0, cr, -sr
    out[:, 2, 0], out[:, 2, 1], out[:, 2, 2] = -sp, cp * sr, cp * cr
    return out


def clip_ellipse(offset: np.ndarray, radii: np.ndarray) -> np.ndarray:
    """Horizontal offsets ``(n, 2)`` pulled back radially onto the ellipse with half axes ``radii`` where outside."""
    r = np.hypot(offset[:, 0] / radii[0], offset[:, 1] / radii[1])
    return offset / np.maximum(1.0, r)[:, None]


def min_jerk(s: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Minimum-jerk blend ``10 s^3 - 15 s^4 + 6 s^5`` on ``s`` in [0, 1] and its derivative in ``s``."""
    s2 = s * s
    return s2 * s * (10 - 15 * s + 6 * s2), 30 * s2 * (1 - s) ** 2


def lift(s: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Swing height profile ``sin^2(pi s)`` (0 with zero slope at both ends, 1 at mid swing) and its slope."""
    return np.sin(np.pi * s) ** 2, np.pi * np.sin(2 * np.pi * s)


class TrotSchedule:
    """Which feet are down: a trot of two diagonal pairs, counted in controller ticks (exact, no drift).

    The cycle has ``2 n`` ticks, ``n = round(period / (2 dt))``; pair A swings in ticks 1..n, pair B in
    n+1..2n. The trot starts and stops only at a boundary (tick 0 or n), where all four feet are down.

    Args:
        period: Full trot cycle [s].
        dt: Controller tick [s].
    """

    def __init__(self, period: float, dt: float) -> None:
        self.half_ticks = max(1, round(period / (2 * dt)))
        self.dt = dt
        self.reset()

    def reset(self) -> None:
        """Standing on four feet at the start of the cycle."""
        self.tick = 0
        self.walking = False

    @property
    def swing_time(self) -> float:
        """Duration of one swing (= one stance, a half cycle) [s]."""
        return self.half_ticks * self.dt

    def step(self, keep_walking: bool) -> None:
        """Advance one tick; start the trot if ``keep_walking``, stop it at the next boundary if not."""
        if not self.walking:
            if not keep_walking:
                return
            self.walking = True
        self.tick += 1
        if self.tick % self.half_ticks == 0:
            if not keep_walking:
                self.walking = False  # the swinging pair has just touched down: four feet down
            self.tick %= 2 * self.half_ticks

    def swinging(self) -> np.ndarray:
        """Per leg (FR, FL, RR, RL), whether its foot is in the air after this tick."""
        if not self.walking:
            return np.zeros(4, dtype=bool)
        second_half = self.tick > self.half_ticks or self.tick == 0
        return PAIR_B if second_half else ~PAIR_B

    def swing_progress(self) -> float:
        """How far the swinging pair is through its swing, in (0, 1] (1 at touchdown); 0 when standing."""
        if not self.walking:
            return 0.0
        k = self.tick % self.half_ticks
        return 1.0 if k == 0 else k / self.half_ticks


class TrotController:
    """Trot locomotion controller of the A1: twist command -> joint position, velocity targets and torques.

    Args:
        cfg: The quadruped config: ``base_height`` [m], the speed caps and the ``multibody`` settings
            (gait period, swing height, Raibert gain, command rate limits).
        dt: Controller tick [s] (``1 / control_hz``, rounded to plant steps by the caller).
        mass: Body mass [kg] the feedforward carries (the controller's model, not the plant's).
    """

    def __init__(self, cfg: QuadrupedRobotConfig, dt: float, mass: float = A1_MASS) -> None:
        mb = cfg.multibody
        self.dt = dt
        self.schedule = TrotSchedule(mb.gait_period, dt)
        self.swing_height = mb.swing_height
        self.raibert_gain = mb.raibert_gain
        self.attitude_gain = mb.attitude_gain
        self.weight = mass * G
        self.nominal = nominal_feet(cfg.base_height, mb.stance_width)
        self.foot_z = self.nominal[0, 2]  # [m] stance foot height in the trunk frame
        self.v_cap = np.array([cfg.speed_max[0], cfg.speed_max[1], cfg.yaw_rate_max])
        self.dv_max = dt * np.array([mb.cmd_accel[0], mb.cmd_accel[1], mb.cmd_yaw_acc])
        self.alpha = dt / (VELOCITY_TAU + dt)  # low-pass weight of one tick
        self.blend_ticks = max(1, round(ATTITUDE_BLEND * self.schedule.half_ticks))
        self.settle_ticks = SETTLE_CYCLES * 2 * self.schedule.half_ticks
        self.reset()

    def reset(self, feet: np.ndarray | None = None) -> None:
        """Forget the motion: standing, command zero, foot targets at ``feet`` (trunk frame, default nominal)."""
        self.schedule.reset()
        self.command = np.zeros(3)  # wanted (vx, vy, wz) [m/s, m/s, rad/s], body frame
        self.ramped = np.zeros(3)  # the rate-limited command the feet follow
        self.v_meas = np.zeros(3)  # low-passed body-frame (vx, vy, wz)
        self.target = (self.nominal if feet is None else feet).copy()
        self.target_rate = np.zeros((4, 3))
        self.liftoff = self.target.copy()
        self.touchdown = self.target.copy()
        self.sent = self.target.copy()  # the foot targets last sent to the IK (attitude feedback included)
        self.quiet_ticks = 0  # ticks the command and the body have been below the hold / stop thresholds
        self._was_swinging = np.zeros(4, dtype=bool)
        self._stance_ticks = np.full(4, self.blend_ticks)  # ticks since touchdown (the stand: settled)

    def set_command(self, vx: float, vy: float, wz: float) -> None:
        """The body twist to walk at: forward, left [m/s] and yaw rate [rad/s], capped to the gait's range."""
        self.command = np.clip(np.array([vx, vy, wz]), -self.v_cap, self.v_cap)

    def keep_walking(self) -> bool:
        """Whether the trot should run this tick (it stops only at a phase boundary): start / stop hysteresis.

        Standing, the trot starts on a command above ``START_*`` or a body moving faster than ``STOP_*`` (a
        push). Trotting, the command only has to stay above the lower ``HOLD_*``; once it and the body are
        quiet, the trot goes on for ``SETTLE_CYCLES`` more cycles (each foot steps back under its hip) and a
        single tick of command or motion restarts that count.
        """
        cmd, meas = self.ramped, self.v_meas
        walking = self.schedule.walking
        speed, yaw_rate = (HOLD_SPEED, HOLD_YAW_RATE) if walking else (START_SPEED, START_YAW_RATE)
        active = (
            math.hypot(cmd[0], cmd[1]) > speed
            or abs(cmd[2]) > yaw_rate
            or math.hypot(meas[0], meas[1]) > STOP_SPEED  # still moving (or pushed): keep stepping
            or abs(meas[2]) > STOP_YAW_RATE
        )
        self.quiet_ticks = 0 if active else self.quiet_ticks + 1
        return active or (walking and self.quiet_ticks < self.settle_ticks)

    def update(
        self, rot: np.ndarray, v_world: np.ndarray, w_world: np.ndarray, q: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """One tick: joint targets ``(q_des, v_des)`` and feedforward torques, each ``(4, 3)``.

        Args:
            rot: Trunk orientation ``R_WB`` (3, 3).
            v_world: Trunk origin velocity in the world [m/s] (3,).
            w_world: Trunk angular velocity in the world [rad/s] (3,).
            q: Measured joint angles [rad] (4, 3).

        Returns:
            Joint position targets [rad], joint velocity targets [rad/s], feedforward torques [N m].
        """
        self.ramped += np.clip(self.command - self.ramped, -self.dv_max, self.dv_max)
        self._measure(rot, v_world, w_world)
        cmd, meas = self.ramped, self.v_meas
        self.schedule.step(self.keep_walking())
        swinging = self.schedule.swinging()
        stance = ~swinging
        lifting = swinging & ~self._was_swinging
        self._stance_ticks[stance & self._was_swinging] = 0
        self._stance_ticks[stance] += 1
        self._was_swinging = swinging
        # A swing starts from the target last sent (attitude feedback included): the joint targets never jump.
        self.liftoff[lifting] = self.sent[lifting]
        self._move_stance(stance, cmd + STANCE_FEEDBACK * np.clip(cmd - meas, -FEEDBACK_LIMIT, FEEDBACK_LIMIT))
        if swinging.any():
            self._move_swing(swinging, cmd, meas)
        # Attitude feedback: stance targets turned by k times the tilt (k ramping in after touchdown), and
        # their rates by k w x p, with w the trunk's roll and pitch rates.
        tilt = tilt_of(rot)
        k = np.where(stance, self.attitude_gain * np.minimum(1.0, self._stance_ticks / self.blend_ticks), 0.0)
        turn = tilt_powers(tilt, k)
        sent = np.einsum("lij,lj->li", turn, self.target)
        wx, wy = rot[:, 0] @ w_world, rot[:, 1] @ w_world  # the trunk-frame roll and pitch rates
        rate = np.einsum("lij,lj->li", turn, self.target_rate)
        rate[:, 0] += k * wy * sent[:, 2]  # + k (wx, wy, 0) x p
        rate[:, 1] -= k * wx * sent[:, 2]
        rate[:, 2] += k * (wx * sent[:, 1] - wy * sent[:, 0])
        self.sent = sent
        q_des = leg_ik(sent)
        jac = foot_jacobians(q_des)
        v_des = np.linalg.solve(jac, rate[:, :, None])[:, :, 0]
        # Weight share of each stance foot, pushed into the ground: tau = J^T f with f the foot's force on
        # the ground in the trunk frame, (R^T e_z) (-m g / n). Uses the measured angles: that is where the
        # legs are when the ground pushes back.
        f = np.outer(stance, rot[2] * (-self.weight / max(1, stance.sum())))
        tau = np.einsum("lij,li->lj", foot_jacobians(q), f)
        return q_des, v_des, tau

    def _measure(self, rot: np.ndarray, v_world: np.ndarray, w_world: np.ndarray) -> None:
        """Low-pass the heading-frame body velocity (forward, left, yaw rate): the trot's sway averages out."""
        c, s = rot[0, 0], rot[1, 0]
        norm = math.hypot(c, s) or 1.0
        c, s = c / norm, s / norm
        v = np.array([c * v_world[0] + s * v_world[1], -s * v_world[0] + c * v_world[1], w_world[2]])
        self.v_meas += self.alpha * (v - self.v_meas)

    def _move_stance(self, stance: np.ndarray, cmd: np.ndarray) -> None:
        """Stance feet slide back against the commanded twist, at the stance height (trunk frame), in reach."""
        p = self.target
        rate = np.zeros((4, 3))
        rate[:, 0] = -cmd[0] + cmd[2] * p[:, 1]  # -(v + w x p)
        rate[:, 1] = -cmd[1] - cmd[2] * p[:, 0]
        rate[~stance] = 0.0
        home = self.nominal[:, :2]
        moved = home + clip_ellipse(p[:, :2] + rate[:, :2] * self.dt - home, REACH)
        rate[stance, :2] = (moved[stance] - p[stance, :2]) / self.dt  # zero where the reach stops a foot
        p[stance, :2] = moved[stance]
        p[stance, 2] = self.foot_z
        self.target_rate[stance] = rate[stance]

    def _move_swing(self, swinging: np.ndarray, cmd: np.ndarray, meas: np.ndarray) -> None:
        """Swing feet: min-jerk from lift-off to the Raibert touchdown point, with a ``swing_height`` lift."""
        t_stance = self.schedule.swing_time
        home = self.nominal[swinging, :2]
        half = 0.5 * t_stance
        step = np.empty_like(home)
        step[:, 0] = cmd[0] * half - cmd[2] * half * home[:, 1]
        step[:, 1] = cmd[1] * half + cmd[2] * half * home[:, 0]
        step += self.raibert_gain * (meas[:2] - cmd[:2])
        td = home + clip_ellipse(step, MAX_STEP)
        s = self.schedule.swing_progress()
        b, db = min_jerk(np.array(s))
        h, dh = lift(np.array(s))
        ds = 1.0 / t_stance  # d s / d t
        lo = self.liftoff[swinging]
        p = np.empty((len(lo), 3))
        p[:, :2] = lo[:, :2] + (td - lo[:, :2]) * b
        p[:, 2] = lo[:, 2] + (self.foot_z - lo[:, 2]) * b + self.swing_height * h
        rate = np.empty_like(p)
        rate[:, :2] = (td - lo[:, :2]) * db * ds
        rate[:, 2] = ((self.foot_z - lo[:, 2]) * db + self.swing_height * dh) * ds
        self.target[swinging] = p
        self.target_rate[swinging] = rate
        self.touchdown[swinging, :2] = td


__all__ = ["A1_MASS", "TrotController", "TrotSchedule", "clip_ellipse", "lift", "min_jerk", "tilt_of", "tilt_powers"]
