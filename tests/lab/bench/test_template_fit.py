"""The template fit: the response model, the averaging, and recovery of known parameters."""

from __future__ import annotations

import numpy as np
import pytest

from lab.bench.template_fit import (
    FITTED,
    StepResponse,
    _moving_mean,
    fit,
    oscillation,
    params_of,
    template_response,
    velocity_rmse,
)
from robots.quadruped.config import QuadrupedRobotConfig

CFG = QuadrupedRobotConfig()
T = np.arange(151) / 50.0  # [s] 3 s at 50 Hz, as the fit samples


def test_template_response_is_first_order_with_rate_limit():
    params = {"tau_v": 0.2, "tau_w": 0.1, "accel_f": 100.0, "accel_l": 100.0, "yaw_acc_max": 100.0}
    v = template_response(params, CFG, np.array([0.5, 0.0, 0.0]), T)
    k = np.searchsorted(T, 0.2)  # one time constant: 1 - 1/e of the step
    assert v[k, 0] == pytest.approx(0.5 * (1 - np.exp(-1)), abs=0.005)
    assert v[-1, 0] == pytest.approx(0.5, abs=1e-4) and np.all(v[:, 1:] == 0)
    limited = dict(params, accel_f=1.0)
    v = template_response(limited, CFG, np.array([0.5, 0.0, 0.0]), T)
    assert v[np.searchsorted(T, 0.2), 0] == pytest.approx(0.2, abs=0.002)  # slope 1 m/s^2 while the error is big


def test_template_response_clips_to_the_speed_caps():
    v = template_response(params_of(CFG), CFG, np.array([5.0, 0.0, 9.0]), T)
    assert v[-1, 0] == pytest.approx(CFG.speed_max[0], abs=1e-3)
    assert v[-1, 2] == pytest.approx(CFG.yaw_rate_max, abs=1e-3)


def test_moving_mean_removes_a_gait_oscillation():
    t = np.arange(300) / 50.0
    x = 0.5 + 0.1 * np.sin(2 * np.pi * 2.5 * t)  # 2.5 Hz: 20 samples a period
    m = _moving_mean(x[:, None], 20)[:, 0]
    assert np.abs(m[20:-20] - 0.5).max() < 1e-9  # a full period averages a sinusoid away exactly
    assert _moving_mean(x[:, None], 1)[:, 0] == pytest.approx(x)


def _synthetic(params: dict[str, float]) -> list[StepResponse]:
    steps = {"f": (0.5, 0.0, 0.0), "f8": (0.8, 0.0, 0.0), "l": (0.0, 0.4, 0.0), "w": (0.0, 0.0, 1.0)}
    out = []
    for name, u in steps.items():
        v = template_response(params, CFG, np.array(u), T)
        out.append(StepResponse(name, np.array(u), T, v, np.full(len(T), 0.28), np.zeros(len(T)), False, 1.0))
    return out


def test_fit_recovers_the_parameters_that_made_the_responses():
    truth = {"tau_v": 0.31, "tau_w": 0.17, "accel_f": 1.2, "accel_l": 0.9, "yaw_acc_max": 3.0}
    got = fit(_synthetic(truth), CFG)
    for k in FITTED:
        assert got[k] == pytest.approx(truth[k], rel=0.05), k
    assert all(velocity_rmse(got, CFG, r) < 1e-3 for r in _synthetic(truth))


def test_fit_ignores_falls_and_refuses_when_all_fell():
    truth = params_of(CFG)
    responses = _synthetic(truth)
    fell = StepResponse(
        "x", np.array([0.5, 0, 0]), T, np.zeros((len(T), 3)), np.zeros(len(T)), np.zeros(len(T)), True, 1
    )
    got = fit([*responses, fell], CFG)
    assert got["tau_v"] == pytest.approx(truth["tau_v"], rel=0.05)
    with pytest.raises(RuntimeError, match="fell"):
        fit([fell], CFG)


def test_oscillation_amplitudes():
    t = T
    z = 0.28 + 0.01 * np.sin(2 * np.pi * 5.0 * t)  # bob at twice a 2.5 Hz gait... the fit's gait period
    y = 0.02 * np.sin(2 * np.pi * t / CFG.multibody.gait_period)
    r = StepResponse("f", np.array([0.5, 0, 0]), t, np.zeros((len(t), 3)), z, y, False, 1.0)
    bob, sway = oscillation(r, CFG)
    assert bob == pytest.approx(0.01, rel=0.15) and sway == pytest.approx(0.02, rel=0.15)


def test_closed_form_matches_the_drake_template():
    from lab.testing import make_robot
    from lab.types import Pose, TwistCommand

    robot = make_robot("quadruped")
    try:
        robot.reset(Pose())
        u = np.array([0.8, 0.3, -1.0])
        robot.apply(TwistCommand(*u))
        got = []
        for _ in range(len(T)):
            got.append((*robot.state().body_velocity()[:2], robot.state().yaw_rate))
            robot.advance(0.02)
    finally:
        robot.scene.close()
    want = template_response(params_of(CFG), CFG, u, T)
    assert np.abs(np.asarray(got) - want).max() < 2e-3  # RK3 at 100 Hz against the exact solution


def test_schema_defaults_are_the_fit_to_the_multibody_a1():
    """The template's defaults still describe the multibody body (rerun `navlab bench template-fit` if not)."""
    from lab.bench.template_fit import run

    out = run(QuadrupedRobotConfig())
    assert not any(r.fell for r in out["responses"])
    for k in FITTED:
        assert out["fitted"][k] == pytest.approx(out["default"][k], rel=0.25), k
    for name, err in out["rmse_default"].items():
        bound = 0.1 if name.startswith("turn") else 0.05  # [rad/s] / [m/s]: yaw rate wobbles with the gait
        assert err < bound, name
