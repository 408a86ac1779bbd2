"""parameterize on regular plans: limits, boundary conditions, geometry, fallbacks, time-scaling, determinism."""

from __future__ import annotations

import math
import subprocess
import sys

import numpy as np
import pytest

import lab.timing.parameterization as param_module
from lab.bench.timing import random_plan
from lab.config.schema import TimingConfig
from lab.timing import TimedReference, limit_ratio, parameterize
from lab.types import Limits, Pose, RobotState, Waypoints
from tests.lab.timing.helpers import LIMITS, UAV, moving, straight


def test_limits_hold_on_1000_random_plans() -> None:
    rng = np.random.default_rng(7)
    worst_v = worst_a = 0.0
    statuses: dict[str, int] = {}
    for _ in range(1000):
        plan, state = random_plan(rng)
        ref = parameterize(plan, state, LIMITS)
        r = limit_ratio(ref, LIMITS)
        worst_v, worst_a = max(worst_v, r.velocity), max(worst_a, r.acceleration)
        statuses[ref.status] = statuses.get(ref.status, 0) + 1
        assert "limits_exceeded" not in ref.flags
    assert worst_v <= 1.01 and worst_a <= 1.01
    assert worst_v <= 1.0 + 1e-6 and worst_a <= 1.0 + 1e-6  # the measured check makes it exact, not just 1 %
    assert statuses.get("toppra", 0) >= 990  # toppra solves the policy-like plans; fallback stays rare


def test_finite_differences_of_the_arrays_also_respect_the_limits() -> None:
    """A consumer that differentiates ``q`` or ``qd`` itself sees the same limits and a consistent ``qd``."""
    rng = np.random.default_rng(11)
    for _ in range(200):
        plan, state = random_plan(rng)
        ref = parameterize(plan, state, LIMITS)
        if len(ref.q) < 3:
            continue
        qd_fd = np.gradient(ref.q, ref.dt, axis=0)
        qdd_fd = np.diff(ref.qd, axis=0, prepend=ref.qd[:1]) / ref.dt
        fd = TimedReference(0.0, ref.dt, ref.q, qd_fd, qdd_fd)
        assert max(limit_ratio(fd, LIMITS)) <= 1.01
        assert np.abs(qd_fd[1:-1] - ref.qd[1:-1]).max() < 0.02  # [m/s, rad/s] q and qd agree


@pytest.mark.parametrize("speed", [0.1, 0.35, 0.69])
def test_start_velocity_equals_current_velocity(speed: float) -> None:
    pose = Pose(1.0, -2.0, 0.0, 0.7)
    state = moving(pose, forward=speed)
    ref = parameterize(straight(1.6, origin=pose), state, LIMITS)
    assert ref.status == "toppra" and "start_velocity_clipped" not in ref.flags
    np.testing.assert_allclose(ref.qd[0, :3], state.velocity, rtol=0.01, atol=1e-6)
    np.testing.assert_allclose(ref.q[0], pose.as_array(), atol=1e-12)
    assert ref.t0 == state.t


def test_start_tangent_to_a_sideways_motion() -> None:
    """A robot sliding left while the plan goes ahead still starts at its own velocity (clamped spline)."""
    pose = Pose(0.0, 0.0, 0.0, 0.0)
    state = moving(pose, forward=0.3, lateral=0.1, yaw_rate=0.2)
    ref = parameterize(straight(1.6, lateral=0.3), state, LIMITS)
    assert "start_velocity_clipped" not in ref.flags
    np.testing.assert_allclose(ref.qd[0], [0.3, 0.1, 0.0, 0.2], rtol=0.01, atol=1e-6)


def test_start_velocity_over_the_limit_is_clipped() -> None:
    state = moving(Pose(), forward=1.0)  # v_max forward is 0.7
    ref = parameterize(straight(2.0), state, LIMITS)
    assert "start_velocity_clipped" in ref.flags
    assert ref.qd[0, 0] == pytest.approx(0.7, rel=1e-3)
    assert max(limit_ratio(ref, LIMITS)) <= 1.0 + 1e-6


@pytest.mark.parametrize("seed", range(5))
def test_ends_at_rest_at_the_last_waypoint(seed: int) -> None:
    plan, state = random_plan(np.random.default_rng(seed))
    ref = parameterize(plan, state, LIMITS)
    last = plan.world()[-1]
    assert np.hypot(*(ref.q[-1, :2] - last[:2])) < 0.01
    assert abs(ref.q[-1, 3] - last[3]) < 1e-6
    np.testing.assert_allclose(ref.qd[-1], 0.0, atol=1e-9)
    after = ref.sample(ref.t_end + 1.0)
    assert after.velocity == (0.0, 0.0, 0.0) and after.yaw_rate == 0.0


def test_passes_through_every_waypoint() -> None:
    pts = np.array([[0.3, 0.0, 0, 0.0], [0.6, 0.1, 0, 0.3], [0.9, 0.25, 0, 0.5], [1.2, 0.3, 0, 0.2]] * 2, float)
    pts[4:, 0] += 1.0  # a second leg further ahead
    plan = Waypoints(pts)
    ref = parameterize(plan, moving(Pose(), forward=0.2), LIMITS)
    for wp in plan.world():
        d = np.hypot(ref.q[:, 0] - wp[0], ref.q[:, 1] - wp[1])
        k = int(np.argmin(d))
        assert d[k] < 0.02
        assert abs(ref.q[k, 3] - wp[3]) < 0.05  # yaw there too (the nearest sample is a few mm away)


def test_turn_in_place_is_time_optimal_within_limits() -> None:
    pts = np.zeros((8, 4))
    pts[:, 3] = np.linspace(1.5 / 8, 1.5, 8)
    pose = Pose(2.0, 1.0, 0.0, 3.0)
    ref = parameterize(Waypoints(pts, origin=pose), moving(pose), LIMITS)
    assert ref.status == "toppra"
    np.testing.assert_allclose(ref.q[:, :2], [[2.0, 1.0]] * len(ref.q), atol=1e-9)  # no translation at all
    assert ref.q[-1, 3] == pytest.approx(3.0 + 1.5, abs=1e-9)
    # bang-coast-bang: 1.5 rad at 1.5 rad/s with 3 (x 0.99 margin) rad/s^2 takes 1.5 s at best
    assert 1.5 <= ref.duration <= 1.5 * 1.05
    assert np.abs(ref.qd[:, 3]).max() == pytest.approx(1.5, rel=1e-3)


def test_straight_rest_to_rest_is_near_time_optimal() -> None:
    ref = parameterize(straight(1.6), moving(Pose()), LIMITS)
    optimal = 1.6 / 0.7 + 0.7 / 1.0  # accelerate to 0.7 m/s at 1 m/s^2, cruise, brake
    assert optimal <= ref.duration <= optimal * 1.03
    assert ref.qd[:, 0].max() == pytest.approx(0.7, rel=1e-3)


def test_latency_plan_is_mapped_from_its_origin_and_starts_at_the_current_pose() -> None:
    origin = Pose(1.0, 1.0, 0.0, math.pi / 2)
    now = Pose(1.0, 1.1, 0.0, math.pi / 2 + 0.05)  # moved 10 cm and turned while the plan was computed
    plan = straight(1.6, origin=origin)
    ref = parameterize(plan, moving(now, forward=0.3), LIMITS)
    np.testing.assert_allclose(ref.q[0], now.as_array(), atol=1e-12)
    np.testing.assert_allclose(ref.q[-1, :2], [1.0, 2.6], atol=0.01)  # the world goal of the plan


def test_uav_plan_uses_z_and_its_vertical_limit() -> None:
    pts = np.zeros((8, 4))
    pts[:, 0] = np.linspace(0.5, 4.0, 8)
    pts[:, 2] = np.linspace(0.5, 4.0, 8)
    lim = Limits((2.0, 2.0, 0.5), (2.0, 2.0, 1.0), 1.0, 2.0)
    pose = Pose(0, 0, 1.0, 0)
    ref = parameterize(Waypoints(pts, UAV, pose), RobotState(0.0, pose), lim)
    assert ref.q[-1, 2] == pytest.approx(5.0, abs=0.01)
    assert np.abs(ref.qd[:, 2]).max() == pytest.approx(0.5, rel=1e-3)  # vertical speed binds
    assert max(limit_ratio(ref, lim)) <= 1.0 + 1e-6


def test_ground_plan_keeps_height_constant() -> None:
    ref = parameterize(straight(1.0), RobotState(0.0, Pose(0, 0, 0.3, 0)), LIMITS)
    np.testing.assert_array_equal(ref.q[:, 2], 0.3)
    np.testing.assert_array_equal(ref.qd[:, 2], 0.0)


def test_deterministic() -> None:
    plan, state = random_plan(np.random.default_rng(3))
    a, b = parameterize(plan, state, LIMITS), parameterize(plan, state, LIMITS)
    for name in ("q", "qd", "qdd"):
        assert np.array_equal(getattr(a, name), getattr(b, name))
    assert (a.dt, a.t0, a.status, a.flags, a.time_scale) == (b.dt, b.t0, b.status, b.flags, b.time_scale)


def test_sample_dt_and_grid_points_are_honoured() -> None:
    ref = parameterize(straight(1.0), moving(Pose()), LIMITS, TimingConfig(sample_dt=0.02, grid_points=80))
    assert ref.dt == 0.02
    assert np.allclose(np.diff(ref.times)[:-1], 0.02)


def test_fallback_when_toppra_returns_nothing(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(param_module, "toppra_profile", lambda *a, **k: (None, "forced"))
    state = moving(Pose(), forward=0.4)
    ref = parameterize(straight(1.6), state, LIMITS)
    assert ref.status == "fallback:forced" and ref.is_fallback
    np.testing.assert_allclose(ref.qd[0, :3], state.velocity, rtol=0.01, atol=1e-9)  # the current speed is kept
    assert 1.6 / 0.7 < ref.duration < 2 * 1.6 / 0.7  # slower than toppra (half the acceleration), not absurdly
    for plan, s in ((straight(1.6, lateral=0.4), state), random_plan(np.random.default_rng(1))):
        ref = parameterize(plan, s, LIMITS)
        assert ref.status == "fallback:forced"
        assert max(limit_ratio(ref, LIMITS)) <= 1.0 + 1e-6
        np.testing.assert_allclose(ref.q[-1, :2], plan.world()[-1, :2], atol=0.01)
        np.testing.assert_allclose(ref.qd[-1], 0.0, atol=1e-9)


def test_fallback_names_the_exception_toppra_raised(monkeypatch: pytest.MonkeyPatch) -> None:
    import lab.timing.constraints as constraints

    def boom(*args: object, **kwargs: object) -> None:
        raise ValueError("boom")

    monkeypatch.setattr(constraints, "heading_constraints", boom)
    ref = parameterize(straight(1.0), moving(Pose()), LIMITS)
    assert ref.status == "fallback:ValueError"
    assert max(limit_ratio(ref, LIMITS)) <= 1.0 + 1e-6


def test_overshoot_is_removed_by_uniform_time_scaling(monkeypatch: pytest.MonkeyPatch) -> None:
    """Let toppra plan 30 % over the acceleration limit: the measured check slows the result down to fit."""
    monkeypatch.setattr(param_module, "ACC_MARGIN", 1.3)
    ref = parameterize(straight(1.6, lateral=0.5), moving(Pose()), LIMITS)
    r = limit_ratio(ref, LIMITS)
    assert ref.time_scale > 1.05
    assert r.velocity <= 1.0 + 1e-6 and r.acceleration <= 1.0 + 1e-6
    assert ref.meta["ratios_unscaled"][1] > 1.1  # it really was over before


def test_limit_ratio_on_an_analytic_reference() -> None:
    t = np.arange(0, 101) * 0.01
    q = np.zeros((101, 4))
    qd = np.zeros((101, 4))
    qdd = np.zeros((101, 4))
    q[:, 3] = math.pi / 2  # heading +y: world y velocity is forward in the heading frame
    qd[:, 1] = 0.35 * t
    qdd[:, 0] = 0.5  # world x is lateral (to the right) in that frame
    r = limit_ratio(TimedReference(0.0, 0.01, q, qd, qdd), LIMITS)
    assert r.velocity == pytest.approx(0.35 / 0.7) and r.acceleration == pytest.approx(0.5 / 1.0)


def test_import_lab_timing_does_not_load_toppra() -> None:
    code = "import sys, lab.timing; print('toppra' in sys.modules, 'matplotlib' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.split() == ["False", "False"]
