"""The trot controller on synthetic states: gait schedule, start and stop, foot placement, swing, feedforward."""

from __future__ import annotations

import numpy as np
import pytest

from robots.quadruped.config import QuadrupedRobotConfig
from robots.quadruped.leg_kinematics import foot_jacobians, foot_positions, nominal_feet, standing_joint_angles
from robots.quadruped.locomotion import (
    A1_MASS,
    MAX_STEP,
    REACH,
    STANCE_FEEDBACK,
    G,
    TrotController,
    TrotSchedule,
    lift,
    min_jerk,
    tilt_of,
    tilt_powers,
)

CFG = QuadrupedRobotConfig(fidelity="multibody")
DT = 0.002  # [s] 500 Hz, the default controller tick
HALF = 90  # ticks per half cycle: 0.36 s / 2 / 2 ms
PAIR_A = np.array([True, False, False, True])  # FR + RL
Q_STAND = standing_joint_angles(CFG.base_height)


def to_cycle_start(ctrl: TrotController, v=(0.0, 0.0, 0.0), w=(0.0, 0.0, 0.0), cycles: int = 8) -> None:
    """Tick through ``cycles`` trot cycles (ramp and velocity filter settle), to the end of one: the next tick
    starts pair A's swing."""
    tick(ctrl, v, w, n=cycles * 2 * HALF)
    while not (ctrl.schedule.walking and ctrl.schedule.tick == 0):
        tick(ctrl, v, w)


def tick(ctrl: TrotController, v=(0.0, 0.0, 0.0), w=(0.0, 0.0, 0.0), n: int = 1, rot=None):
    """``n`` ticks with the trunk at ``rot`` (None: level), world velocity ``v``, angular velocity ``w``; the last
    output."""
    rot = np.eye(3) if rot is None else rot
    for _ in range(n):
        out = ctrl.update(rot, np.asarray(v, float), np.asarray(w, float), Q_STAND)
    return out


def tilted(roll: float, pitch: float, yaw: float = 0.0) -> np.ndarray:
    """``Rz(yaw) Ry(pitch) Rx(roll)``."""
    cy, sy = np.cos(yaw), np.sin(yaw)
    rz = np.array([[cy, -sy, 0.0], [sy, cy, 0.0], [0.0, 0.0, 1.0]])
    return rz @ tilt_powers((roll, pitch), np.array([1.0]))[0]


def test_blends_are_smooth_and_end_where_they_should():
    s = np.array([0.0, 0.5, 1.0])
    b, db = min_jerk(s)
    h, dh = lift(s)
    assert b == pytest.approx([0.0, 0.5, 1.0]) and db == pytest.approx([0.0, 1.875, 0.0])
    assert h == pytest.approx([0.0, 1.0, 0.0]) and dh == pytest.approx([0.0, 0.0, 0.0], abs=1e-12)


def test_schedule_alternates_diagonal_pairs_and_counts_exact_ticks():
    sched = TrotSchedule(0.36, DT)
    assert sched.half_ticks == HALF and sched.swing_time == pytest.approx(0.18)
    assert not sched.swinging().any() and sched.swing_progress() == 0.0
    sched.step(True)
    assert (sched.swinging() == PAIR_A).all() and sched.swing_progress() == pytest.approx(1 / HALF)
    for _ in range(HALF - 1):
        sched.step(True)
    assert (sched.swinging() == PAIR_A).all() and sched.swing_progress() == 1.0  # touching down
    sched.step(True)
    assert (sched.swinging() == ~PAIR_A).all() and sched.swing_progress() == pytest.approx(1 / HALF)
    for _ in range(HALF - 1):
        sched.step(True)
    assert sched.tick == 0 and (sched.swinging() == ~PAIR_A).all() and sched.swing_progress() == 1.0


def test_schedule_stops_only_at_a_phase_boundary():
    sched = TrotSchedule(0.36, DT)
    for _ in range(30):
        sched.step(True)
    for _ in range(HALF - 30):  # asked to stop mid swing: the pair finishes its swing first
        assert sched.walking and sched.swinging().sum() == 2
        sched.step(False)
    assert not sched.walking and not sched.swinging().any() and sched.tick == HALF
    sched.step(False)
    assert sched.tick == HALF  # standing: the clock of the gait does not run
    sched.step(True)  # restarts with the other pair, from the boundary it stopped at
    assert (sched.swinging() == ~PAIR_A).all() and sched.swing_progress() == pytest.approx(1 / HALF)


def test_stands_still_without_a_command():
    ctrl = TrotController(CFG, DT)
    q_des, v_des, tau = tick(ctrl, n=500)
    assert not ctrl.schedule.walking
    assert np.allclose(q_des, Q_STAND, atol=1e-12) and np.allclose(v_des, 0.0)
    # Feedforward: each foot pushes a quarter of the weight into the ground, tau = J^T f.
    force = np.linalg.solve(np.transpose(foot_jacobians(Q_STAND), (0, 2, 1)), tau[:, :, None])[:, :, 0]
    assert np.allclose(force, np.tile([0.0, 0.0, -A1_MASS * G / 4], (4, 1)), atol=1e-9)


def test_small_commands_and_noise_do_not_start_the_gait():
    ctrl = TrotController(CFG, DT)
    ctrl.set_command(0.01, 0.01, 0.03)  # below START_SPEED, START_YAW_RATE
    tick(ctrl, v=(0.02, 0.0, 0.0), n=200)
    assert not ctrl.schedule.walking


def test_gait_start_and_stop_have_hysteresis():
    # A command hovering near zero (a tracker settling on its goal) must not start and stop the trot every half
    # cycle: standing, 0.015 m/s (below START_SPEED) does not start it; trotting, a command flickering between
    # 0.015 and 0 m/s keeps it going; it stops only after a whole quiet cycle, at a phase boundary.
    ctrl = TrotController(CFG, DT)
    ctrl.set_command(0.015, 0.0, 0.0)
    tick(ctrl, n=300)
    assert not ctrl.schedule.walking
    ctrl.set_command(0.05, 0.0, 0.0)
    tick(ctrl, n=10)
    assert ctrl.schedule.walking
    for k in range(40):  # 3.2 s of a command flickering every 40 ms
        ctrl.set_command(0.015 if k % 2 == 0 else 0.0, 0.0, 0.0)
        for _ in range(40):
            tick(ctrl)
            assert ctrl.schedule.walking
    ctrl.set_command(0.0, 0.0, 0.0)
    n = 0
    while ctrl.schedule.walking:
        tick(ctrl)
        n += 1
    assert 2 * HALF <= n <= 3 * HALF + 5 and ctrl.schedule.tick % HALF == 0
    assert np.allclose(ctrl.target[:, :2], nominal_feet(CFG.base_height)[:, :2], atol=1e-9)  # every foot home


def test_a_blip_restarts_the_settling_cycle():
    ctrl = TrotController(CFG, DT)
    ctrl.set_command(0.3, 0.0, 0.0)
    tick(ctrl, n=200)
    ctrl.set_command(0.0, 0.0, 0.0)
    tick(ctrl, n=2 * HALF - 20)  # almost a quiet cycle ...
    ctrl.set_command(0.0, 0.3, 0.0)  # ... then a blip of a lateral command: the ramp takes it over HOLD_SPEED
    tick(ctrl, n=8)
    ctrl.set_command(0.0, 0.0, 0.0)
    tick(ctrl, n=2 * HALF - 40)
    assert ctrl.schedule.walking
    tick(ctrl, n=3 * HALF)
    assert not ctrl.schedule.walking


def test_a_push_starts_stepping():
    ctrl = TrotController(CFG, DT)
    tick(ctrl, v=(0.0, 0.5, 0.0), n=50)  # body knocked sideways at 0.5 m/s, no command
    assert ctrl.schedule.walking


def test_command_is_capped_and_rate_limited():
    ctrl = TrotController(CFG, DT)
    ctrl.set_command(5.0, -5.0, 9.0)
    assert ctrl.command == pytest.approx([CFG.speed_max[0], -CFG.speed_max[1], CFG.yaw_rate_max])
    tick(ctrl)
    mb = CFG.multibody
    assert ctrl.ramped == pytest.approx([mb.cmd_accel[0] * DT, -mb.cmd_accel[1] * DT, mb.cmd_yaw_acc * DT])


def test_raibert_touchdown_point_and_stance_motion():
    ctrl = TrotController(CFG, DT)
    ctrl.set_command(0.5, 0.0, 0.0)
    # Walking at 0.4 m/s under a 0.5 m/s command (after the ramp and the velocity filter have settled), at the
    # start of a pair-A swing: the touchdown point is the hip, plus half a stance at the command, plus the
    # Raibert gain on the velocity error.
    to_cycle_start(ctrl, v=(0.4, 0.0, 0.0))
    stance_before = ctrl.target[~PAIR_A].copy()
    tick(ctrl, v=(0.4, 0.0, 0.0))
    assert (ctrl.schedule.swinging() == PAIR_A).all()
    home = nominal_feet(CFG.base_height)
    t_stance = 0.18
    want_x = home[PAIR_A, 0] + 0.5 * t_stance / 2 + CFG.multibody.raibert_gain * (0.4 - 0.5)
    assert ctrl.touchdown[PAIR_A, 0] == pytest.approx(want_x, abs=1e-9)
    assert ctrl.touchdown[PAIR_A, 1] == pytest.approx(home[PAIR_A, 1], abs=1e-9)
    # Stance feet slide back at the command plus the velocity feedback, at the stance height.
    rate = 0.5 + STANCE_FEEDBACK[0] * (0.5 - 0.4)
    assert ctrl.target[~PAIR_A, 0] - stance_before[:, 0] == pytest.approx(-rate * DT, abs=1e-12)
    assert ctrl.target[~PAIR_A, 2] == pytest.approx(home[~PAIR_A, 2])


def test_yaw_rate_moves_the_touchdown_point_around_the_body():
    ctrl = TrotController(CFG, DT)
    ctrl.set_command(0.0, 0.0, 1.0)
    to_cycle_start(ctrl, w=(0.0, 0.0, 1.0))
    tick(ctrl, w=(0.0, 0.0, 1.0))
    home = nominal_feet(CFG.base_height)[PAIR_A, :2]
    half = 0.09  # half a stance [s]
    want = home + half * np.column_stack([-home[:, 1], home[:, 0]])  # (T_st / 2) w x p
    assert ctrl.touchdown[PAIR_A, :2] == pytest.approx(want, abs=1e-9)


def test_swing_foot_lifts_swing_height_at_mid_swing_and_lands_on_target():
    ctrl = TrotController(CFG, DT)
    ctrl.set_command(0.5, 0.0, 0.0)
    to_cycle_start(ctrl, v=(0.5, 0.0, 0.0))
    lo = ctrl.target[PAIR_A].copy()
    tick(ctrl, v=(0.5, 0.0, 0.0), n=HALF // 2)
    stance_z = nominal_feet(CFG.base_height)[0, 2]
    assert ctrl.target[PAIR_A, 2] == pytest.approx(stance_z + CFG.multibody.swing_height, abs=1e-9)
    tick(ctrl, v=(0.5, 0.0, 0.0), n=HALF - HALF // 2)
    assert ctrl.schedule.swing_progress() == 1.0
    assert ctrl.target[PAIR_A] == pytest.approx(ctrl.touchdown[PAIR_A], abs=1e-12)
    assert ctrl.target[PAIR_A, 0] - lo[:, 0] == pytest.approx(0.5 * 0.18, abs=1e-9)  # one stance's travel


def test_joint_targets_reach_the_foot_targets():
    ctrl = TrotController(CFG, DT)
    ctrl.set_command(0.4, 0.2, 0.5)
    q_des, _, _ = tick(ctrl, v=(0.3, 0.1, 0.0), n=321)
    assert np.abs(foot_positions(q_des) - ctrl.target).max() < 1e-9


def test_attitude_feedback_turns_the_stance_targets_against_the_tilt():
    roll, pitch = 0.05, -0.03
    rot = tilted(roll, pitch, yaw=0.7)
    assert tilt_of(rot) == pytest.approx((roll, pitch), abs=1e-12)
    ctrl = TrotController(CFG, DT)  # standing: four stance feet, their attitude gain settled
    q_des, v_des, _ = tick(ctrl, rot=rot, n=50)
    k = CFG.multibody.attitude_gain
    want = np.einsum("ij,lj->li", tilt_powers((roll, pitch), np.array([k]))[0], ctrl.target)
    assert ctrl.sent == pytest.approx(want, abs=1e-12)
    assert np.abs(foot_positions(q_des) - ctrl.sent).max() < 1e-9
    # Rolled left side up: the left legs are shortened (their feet go up in the trunk frame), the right ones
    # lengthened, and every foot is pushed left (k h sin(roll)), which rolls the trunk back.
    rolled = TrotController(CFG, DT)
    tick(rolled, rot=tilted(roll, 0.0), n=50)
    dz = rolled.sent[:, 2] - rolled.target[:, 2]
    left = rolled.target[:, 1] > 0
    assert (dz[left] > 0.005).all() and (dz[~left] < -0.005).all()
    assert (rolled.sent[:, 1] - rolled.target[:, 1] > 0.01).all()
    # A roll rate gives the targets the matching rate k w x p, so the PD damps it.
    q_des, v_des, _ = tick(ctrl, rot=rot, w=rot @ np.array([0.4, 0.0, 0.0]))
    foot_rate = np.einsum("lij,lj->li", foot_jacobians(q_des), v_des)
    assert foot_rate == pytest.approx(k * np.cross([0.4, 0.0, 0.0], ctrl.sent), abs=1e-3)  # (+ a slight slide)
    # Off (attitude_gain 0), the targets are sent as they are.
    off = TrotController(QuadrupedRobotConfig(fidelity="multibody", multibody={"attitude_gain": 0.0}), DT)
    tick(off, rot=rot, n=50)
    assert off.sent == pytest.approx(off.target, abs=1e-12)


def test_attitude_gain_ramps_in_without_jumps():
    # Trotting with the trunk tilted 3 deg: the sent foot targets move smoothly through every touchdown and
    # lift-off (the gain ramps in after touchdown; a swing starts from the last target sent).
    ctrl = TrotController(CFG, DT)
    ctrl.set_command(0.5, 0.0, 0.0)
    rot = tilted(0.05, 0.03)
    tick(ctrl, v=(0.5, 0.0, 0.0), rot=rot, n=400)
    jumps = []
    for _ in range(4 * HALF):
        before = ctrl.sent.copy()
        tick(ctrl, v=(0.5, 0.0, 0.0), rot=rot)
        jumps.append(np.abs(ctrl.sent - before).max())
    step_at_touchdown = CFG.multibody.attitude_gain * 0.05 * CFG.base_height  # ~k theta h, 14 mm
    assert max(jumps) < 0.004 < step_at_touchdown / 3  # swing feet move ~2.5 mm a tick at most


def test_foot_targets_stay_in_reach():
    # A body that does not follow a large command (stance feedback doubles the slide): stance feet stop at the
    # edge of the reach instead of sliding on out of the leg's workspace, and the IK reaches every target.
    ctrl = TrotController(CFG, DT)
    ctrl.set_command(1.0, -0.5, 1.5)
    home = nominal_feet(CFG.base_height)[:, :2]
    for _ in range(6 * HALF):
        q_des, v_des, _ = tick(ctrl)
        off = (ctrl.target[:, :2] - home) / np.maximum(REACH, MAX_STEP)
        assert (np.hypot(off[:, 0], off[:, 1]) <= 1 + 1e-9).all()
        assert np.abs(foot_positions(q_des) - ctrl.sent).max() < 1e-9 and np.isfinite(v_des).all()


def test_deterministic():
    outs = []
    for _ in range(2):
        ctrl = TrotController(CFG, DT)
        ctrl.set_command(0.5, -0.1, 0.3)
        outs.append(np.concatenate([a.ravel() for a in tick(ctrl, v=(0.45, 0.0, 0.0), n=400)]))
    assert np.array_equal(outs[0], outs[1])
