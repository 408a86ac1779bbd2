"""Perturbations: each knob changes what it should by a measured amount and is exactly a no-op at its default."""

from __future__ import annotations

import math

import numpy as np
import pytest

import robots
import scenes
from lab.config import validate
from lab.config.schema import OdometryDriftConfig, PerturbationConfig
from lab.runner.episode import run_episode
from lab.runner.perturb import ActuatorFilter, OdometryDrift, Perturbations
from lab.types import Pose, RobotState, RotorCommand, TwistCommand
from tests.lab.runner.conftest import EASY, make_cfg

pytestmark = pytest.mark.episodes  # runs whole episodes, sweeps or studies


def test_default_section_is_bit_for_bit_the_unperturbed_run():
    plain = run_episode(validate(EASY), 0)
    # every knob at its default, the seed changed: nothing may draw, so nothing may differ
    explicit = run_episode(validate({**EASY, "perturb": {"seed": 7, "camera": {}, "actuator": {}, "odometry": {}}}), 0)
    assert np.array_equal(plain.arrays["executed"], explicit.arrays["executed"])
    assert np.array_equal(plain.arrays["reference"], explicit.arrays["reference"])
    timing_free = {k: v for k, v in plain.metrics.items() if "time" not in k and "ms" not in k and "factor" not in k}
    assert timing_free == {k: explicit.metrics[k] for k in timing_free}
    assert set(plain.metrics) == set(explicit.metrics)  # no extra keys either


def test_default_hooks_return_their_inputs():
    p = Perturbations(PerturbationConfig(), 123, 0.02)
    state = RobotState(1.0, Pose(1, 2, 0, 0.3), (0.5, 0.1, 0.0))
    cmd = TwistCommand(0.4, 0.0, 0.2)
    row = np.array([1.0, 2.0, 0.0, 0.3])
    assert p.sense(state) is state and p.actuate(cmd) is cmd and p.reference_row(None, row, state.pose) is row
    assert p.metrics() == {}


def test_first_order_lag_and_delay_are_exact():
    dt, tau = 0.02, 0.1
    lag = ActuatorFilter(tau, 0.0, dt)
    lag(TwistCommand(0.0))
    out = [lag(TwistCommand(1.0, 0.0, -2.0)) for _ in range(10)]
    n = np.arange(1, 11)
    assert np.allclose([c.vx for c in out], 1 - np.exp(-n * dt / tau), atol=1e-12)
    assert np.allclose([c.wz for c in out], -2 * (1 - np.exp(-n * dt / tau)), atol=1e-12)
    # tuples of floats (rotor thrusts) filter field by field
    rotors = ActuatorFilter(tau, 0.0, dt)
    rotors(RotorCommand((2.0, 2.0, 2.0, 2.0)))
    assert rotors(RotorCommand((3.0, 2.0, 1.0, 2.0))).thrusts == pytest.approx(
        (2 + (1 - math.exp(-0.2)), 2.0, 2 - (1 - math.exp(-0.2)), 2.0)
    )
    delay = ActuatorFilter(0.0, 0.1, dt)  # 5 control steps
    got = [delay(TwistCommand(float(i))).vx for i in range(8)]
    assert got == [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 2.0]  # the first command fills the line


def test_actuator_lag_degrades_closed_loop_tracking():
    nominal = run_episode(validate(EASY), 0).metrics["track_rmse_pos"]
    lagged = run_episode(make_cfg(perturb={"actuator": {"lag_s": 0.2}}), 0).metrics["track_rmse_pos"]
    assert nominal < 0.01 and lagged > 2.5 * nominal  # measured: 0.005 m -> 0.018 m


def test_odometry_drift_is_a_random_walk_per_metre():
    # 10 m straight ahead in 5 cm steps, 0.1 m/sqrt(m) position drift, no heading drift: the lateral error after
    # 10 m is Gaussian with std 0.1 * sqrt(10) = 0.316 m
    cfg = OdometryDriftConfig(xy_per_m=0.1)
    errors = []
    for seed in range(300):
        drift = OdometryDrift(cfg, np.random.default_rng(seed))
        for k in range(201):
            seen = drift(RobotState(0.05 * k, Pose(0.05 * k, 0.0, 0.0, 0.0)))
        errors.append(seen.pose.y)
    assert np.std(errors) == pytest.approx(0.1 * math.sqrt(10), rel=0.15)
    assert abs(np.mean(errors)) < 0.06


def test_odometry_drift_in_the_loop_is_measured_against_the_true_pose():
    nominal = run_episode(validate(EASY), 0)
    rec = run_episode(make_cfg(perturb={"odometry": {"xy_per_m": 0.05, "yaw_per_m": 0.05}}), 0)
    m = rec.metrics
    assert 0.05 < m["odometry_error_final"] <= m["odometry_error_max"] < 1.0  # measured 0.24 m over ~4 m
    assert not np.array_equal(rec.arrays["executed"][-1], nominal.arrays["executed"][-1])
    # the logged reference is mapped into the world when it takes over: tracking error stays the controller's
    # (1 cm), far below the 0.24 m the odometry drifted over the episode
    assert m["track_rmse_pos"] < 0.2 * m["odometry_error_max"]


def test_image_noise_has_the_configured_std_and_is_seeded():
    scene = scenes.make(validate({"scene": {"type": "empty"}}).scene, 0)
    try:
        robot = robots.make(validate({}).robot, scene)
        _box(scene.client, (2.0, 0.0, 0.5))  # something ahead, so views in different directions differ
        clean = scene.render(robot.rig, Pose())[0].rgb.astype(float)
        cfg = PerturbationConfig(image_noise_std=20.0)
        a = Perturbations(cfg, 5, 0.02).render(scene, robot.rig, Pose())[0]
        b = Perturbations(cfg, 5, 0.02).render(scene, robot.rig, Pose())[0]
        assert np.array_equal(a.rgb, b.rgb)
        inside = (clean > 60) & (clean < 195)  # pixels the clip at 0 / 255 leaves alone
        assert np.std(a.rgb.astype(float)[inside] - clean[inside]) == pytest.approx(20.0, rel=0.05)
        # extrinsic error: frames from the offset rig, here 90 deg to the left
        turned = Perturbations(PerturbationConfig(camera={"azimuth_deg": 90}), 5, 0.02)
        left = scene.render(robot.rig, Pose(yaw=math.pi / 2))[0].rgb
        assert np.array_equal(turned.render(scene, robot.rig, Pose())[0].rgb, left)
        assert not np.array_equal(left, clean.astype(np.uint8))
    finally:
        scene.close()


def _box(client: int, centre: tuple[float, float, float], half=(0.2, 1.0, 0.5)) -> None:
    import pybullet as p

    col = p.createCollisionShape(p.GEOM_BOX, halfExtents=half, physicsClientId=client)
    vis = p.createVisualShape(p.GEOM_BOX, halfExtents=half, rgbaColor=[0.8, 0.1, 0.1, 1], physicsClientId=client)
    p.createMultiBody(0, col, vis, basePosition=list(centre), physicsClientId=client)


def test_mass_mismatch_slows_the_wheeled_base_and_sinks_the_uav():
    def speed_after(scale: float) -> float:
        scene = scenes.make(validate({"scene": {"type": "empty"}}).scene, 0)
        try:
            robot = robots.make(validate({}).robot, scene)
            robot.scale_mass(scale)
            robot.reset(Pose())
            for _ in range(5):  # 0.1 s of full forward command: torque-limited acceleration ~ 1 / mass
                robot.apply(TwistCommand(2.0))
                robot.advance(0.02)
            return robot.state().speed
        finally:
            scene.close()

    assert speed_after(1.0) > 1.8 * speed_after(3.0) > 0

    def drop_after(scale: float) -> float:
        cfg = validate({"scene": {"type": "empty"}, "robot": {"type": "uav"}})
        scene = scenes.make(cfg.scene, 0)
        try:
            robot = robots.make(cfg.robot, scene)
            robot.scale_mass(scale)
            robot.reset(Pose(z=3.0))  # rotors at the nominal hover thrust
            robot.advance(0.5)
            return 3.0 - robot.state().pose.z
        finally:
            scene.close()

    assert abs(drop_after(1.0)) < 1e-3
    # twice the mass on the nominal hover thrust: net g / 2 down, 0.5 (g / 2) t^2 = 0.613 m in 0.5 s
    assert drop_after(2.0) == pytest.approx(0.5 * 9.81 / 2 * 0.25, abs=0.02)


def test_mass_mismatch_is_refused_where_the_body_has_no_mass():
    from lab.config import ConfigError

    with pytest.raises(ConfigError, match="mass_scale"):
        validate({"robot": {"type": "quadruped"}, "perturb": {"mass_scale": 2.0}})
