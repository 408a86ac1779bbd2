"""``navlab bench template-fit``: fit the quadruped template to step responses of the multibody A1.

The template (``robots.quadruped.template``) models what the locomotion controller does with a twist
command: a first-order response (``tau_v``, ``tau_w``) with rate limits (``accel_max``, ``yaw_acc_max``) and
speed caps, plus the trot's bob and sway. Here the multibody A1 (Drake MultibodyPlant + trot controller) is
given velocity steps from rest, one axis at a time; its body-frame velocities are averaged over one gait
period (the template's state is the gait-averaged body), and the template's parameters are fitted to those
responses by least squares. The report gives the parameters (schema default and fit) and the velocity
error of the template against the multibody body on every step, with the default and the fitted values.

The fitted values are what ``QuadrupedRobotConfig``'s defaults hold; rerunning this checks they still match
the multibody model after a change to either.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numpy as np

from lab.types import Pose, TwistCommand
from robots.quadruped.config import QuadrupedRobotConfig

SAMPLE_HZ = 50.0  # [Hz] the rate commands arrive at in the lab, and the rate responses are sampled at
HOLD_S = 3.0  # [s] each step is held this long from rest: ~10 time constants
# name -> (vx, vy, wz) [m/s, m/s, rad/s], body frame, held from rest
STEPS: dict[str, tuple[float, float, float]] = {
    "forward 0.3": (0.3, 0.0, 0.0),
    "forward 0.5": (0.5, 0.0, 0.0),
    "forward 0.8": (0.8, 0.0, 0.0),
    "lateral 0.2": (0.0, 0.2, 0.0),
    "lateral 0.4": (0.0, 0.4, 0.0),
    "turn 0.5": (0.0, 0.0, 0.5),
    "turn 1.0": (0.0, 0.0, 1.0),
}
FITTED = ("tau_v", "tau_w", "accel_f", "accel_l", "yaw_acc_max")


@dataclass(frozen=True)
class StepResponse:
    """One step: command ``u`` (3,), sample times ``t`` (K,) [s], gait-averaged body-frame velocities ``v``
    (K, 3) [m/s, m/s, rad/s], trunk heights ``z`` (K,) [m] and body-frame lateral offsets ``lateral`` (K,) [m]
    from the straight line the body would follow, and whether the body fell."""

    name: str
    u: np.ndarray
    t: np.ndarray
    v: np.ndarray
    z: np.ndarray
    lateral: np.ndarray
    fell: bool
    wall_s: float


def _moving_mean(x: np.ndarray, window: int) -> np.ndarray:
    """Centred moving mean of the rows of ``x`` over ``window`` samples (shrinking at the ends)."""
    if window <= 1:
        return x.copy()
    c = np.cumsum(np.concatenate([np.zeros((1, *x.shape[1:])), x], axis=0), axis=0)
    k = np.arange(len(x))
    lo = np.clip(k - window // 2, 0, len(x))
    hi = np.clip(k + window - window // 2, 0, len(x))
    return (c[hi] - c[lo]) / (hi - lo).reshape((-1,) + (1,) * (x.ndim - 1))


def measure(robot, name: str, u: tuple[float, float, float], gait_period: float) -> StepResponse:
    """Hold ``u`` for ``HOLD_S`` on ``robot`` from rest at the origin and record its gait-averaged response."""
    robot.reset(Pose())
    robot.apply(TwistCommand(*u))
    dt = 1.0 / SAMPLE_HZ
    rows, heights, poses = [], [], []
    wall = time.perf_counter()
    for _ in range(round(HOLD_S * SAMPLE_HZ) + 1):
        s = robot.state()
        c, sn = math.cos(s.pose.yaw), math.sin(s.pose.yaw)
        vx, vy = s.velocity[0], s.velocity[1]
        rows.append((c * vx + sn * vy, -sn * vx + c * vy, s.yaw_rate))
        heights.append(robot.base_height())
        poses.append((s.pose.x, s.pose.y, s.pose.yaw))
        robot.advance(dt)
    wall = time.perf_counter() - wall
    window = max(1, round(gait_period * SAMPLE_HZ))
    p = np.asarray(poses)
    # Lateral offset from the start heading's line (the sway of a forward walk).
    lateral = -np.sin(p[0, 2]) * (p[:, 0] - p[0, 0]) + np.cos(p[0, 2]) * (p[:, 1] - p[0, 1])
    fell = robot.failure() is not None
    t = np.arange(len(rows)) * dt
    return StepResponse(
        name, np.asarray(u), t, _moving_mean(np.asarray(rows), window), np.asarray(heights), lateral, fell, wall
    )


def _axis_step(target: float, tau: float, a_max: float, t: np.ndarray) -> np.ndarray:
    """Closed-form response from rest of ``v' = clip((target - v) / tau, +-a_max)`` at times ``t`` [s].

    While the error is large the rate limit binds and ``v`` ramps at ``a_max``; from ``t1``, where the error
    has shrunk to ``a_max tau``, the response is the first-order exponential.
    """
    m, sign = abs(target), math.copysign(1.0, target)
    if m <= a_max * tau:
        return target * (1.0 - np.exp(-t / tau))
    t1 = (m - a_max * tau) / a_max
    ramp = a_max * t
    tail = m - a_max * tau * np.exp(-(t - t1) / tau)
    return sign * np.where(t <= t1, ramp, tail)


def template_response(params: dict[str, float], cfg: QuadrupedRobotConfig, u: np.ndarray, t: np.ndarray) -> np.ndarray:
    """The template's body-frame velocities (K, 3) at times ``t`` [s] under step ``u`` from rest.

    The velocity model of ``robots.quadruped.template`` (each axis on its own: the commanded twist clipped to
    the speed caps, a first-order response, its rate clipped), solved in closed form.
    """
    tau = (params["tau_v"], params["tau_v"], params["tau_w"])
    a_max = (params["accel_f"], params["accel_l"], params["yaw_acc_max"])
    caps = (cfg.speed_max[0], cfg.speed_max[1], cfg.yaw_rate_max)
    target = np.clip(u, -np.asarray(caps), np.asarray(caps))
    return np.column_stack([_axis_step(float(target[k]), tau[k], a_max[k], t) for k in range(3)])


def params_of(cfg: QuadrupedRobotConfig) -> dict[str, float]:
    """The fitted parameters as the config holds them."""
    return {
        "tau_v": cfg.tau_v,
        "tau_w": cfg.tau_w,
        "accel_f": cfg.accel_max[0],
        "accel_l": cfg.accel_max[1],
        "yaw_acc_max": cfg.yaw_acc_max,
    }


def velocity_rmse(params: dict[str, float], cfg: QuadrupedRobotConfig, r: StepResponse) -> float:
    """RMSE [m/s or rad/s] of the template against the multibody response on the stepped axis."""
    axis = int(np.argmax(np.abs(r.u)))
    model = template_response(params, cfg, r.u, r.t)
    return float(np.sqrt(np.mean((model[:, axis] - r.v[:, axis]) ** 2)))


def fit(responses: list[StepResponse], cfg: QuadrupedRobotConfig) -> dict[str, float]:
    """Least-squares fit of ``FITTED`` to the stepped axes of ``responses`` (each normalised by its command).

    Only steps where the body did not fall count. Bounds keep the parameters physical: the rate limits stay
    within the locomotion controller's own command rate limits.
    """
    from scipy.optimize import least_squares

    good = [r for r in responses if not r.fell]
    if not good:
        raise RuntimeError("every step response fell: nothing to fit")
    x0 = np.array([params_of(cfg)[k] for k in FITTED])

    def residuals(x: np.ndarray) -> np.ndarray:
        params = dict(zip(FITTED, x, strict=True))
        out = []
        for r in good:
            axis = int(np.argmax(np.abs(r.u)))
            model = template_response(params, cfg, r.u, r.t)
            out.append((model[:, axis] - r.v[:, axis]) / abs(r.u[axis]))
        return np.concatenate(out)

    # The locomotion controller rate-limits its command (``multibody.cmd_accel``, ``cmd_yaw_acc``): on average
    # over a gait cycle the body cannot speed up faster than that, so those are the limits' upper bounds.
    mb = cfg.multibody
    bounds = ([0.02, 0.02, 0.2, 0.2, 0.2], [2.0, 2.0, mb.cmd_accel[0], mb.cmd_accel[1], mb.cmd_yaw_acc])
    # A rate limit that never binds has zero gradient, so a start with loose limits can stay stuck there;
    # starts with tight limits (all binding) reach the fit from the other side. The best wins.
    # The time constants trade against the limits, so start from a spread of them as well.
    starts = [np.clip(x0, bounds[0], bounds[1])]
    starts += [np.array([tv, tw, 0.3, 0.3, 0.5]) for tv in (0.1, 0.3, 0.6) for tw in (0.1, 0.3, 0.6)]
    best = min((least_squares(residuals, s, bounds=bounds) for s in starts), key=lambda sol: sol.cost)
    return dict(zip(FITTED, best.x.tolist(), strict=True))


def oscillation(r: StepResponse, cfg: QuadrupedRobotConfig) -> tuple[float, float]:
    """Bob and sway amplitudes [m] of a steady walk: sqrt(2) x the standard deviation of the trunk height
    and of the lateral offset about their gait-period means, over the second half of the step."""
    half = len(r.t) // 2
    window = max(1, round(cfg.multibody.gait_period * SAMPLE_HZ))
    z = r.z - _moving_mean(r.z, window)
    y = r.lateral - _moving_mean(r.lateral, window)
    return math.sqrt(2) * float(np.std(z[half:])), math.sqrt(2) * float(np.std(y[half:]))


def run(cfg: QuadrupedRobotConfig | None = None) -> dict:
    """Measure every step on the multibody A1, fit the template, and return the figures."""
    import scenes
    from robots.quadruped.multibody import MultibodyQuadruped
    from scenes.empty.config import EmptySceneConfig

    cfg = cfg if cfg is not None else QuadrupedRobotConfig()
    scene = scenes.make(EmptySceneConfig(size=20.0), 0)
    try:
        body = MultibodyQuadruped(cfg.model_copy(update={"fidelity": "multibody"}), scene)
        responses = [measure(body, name, u, cfg.multibody.gait_period) for name, u in STEPS.items()]
    finally:
        scene.close()
    fitted = fit(responses, cfg)
    default = params_of(cfg)
    walk = next(r for r in responses if r.name == "forward 0.5")
    bob, sway = oscillation(walk, cfg)
    steady = {r.name: r.v[len(r.t) // 2 :, int(np.argmax(np.abs(r.u)))].mean() for r in responses}
    return {
        "responses": responses,
        "default": default,
        "fitted": fitted,
        "bob": bob,
        "sway": sway,
        "steady": steady,
        "rmse_default": {r.name: velocity_rmse(default, cfg, r) for r in responses},
        "rmse_fitted": {r.name: velocity_rmse(fitted, cfg, r) for r in responses},
        "rtf": sum(r.t[-1] for r in responses) / sum(r.wall_s for r in responses),
    }


def main() -> None:
    """Print the fit: parameters, oscillation, and per-step errors with the default and fitted values."""
    from rich.console import Console
    from rich.table import Table

    cfg = QuadrupedRobotConfig()
    out = run(cfg)
    console = Console() if Console().is_terminal else Console(width=120)
    params = Table(title="quadruped template fitted to the multibody A1's step responses")
    for col in ("parameter", "default", "fitted"):
        params.add_column(col, justify="right")
    for k in FITTED:
        params.add_row(k, f"{out['default'][k]:.3f}", f"{out['fitted'][k]:.3f}")
    params.add_row("bob [m]", f"{cfg.bob:.3f}", f"{out['bob']:.3f}")
    params.add_row("sway [m]", f"{cfg.sway:.3f}", f"{out['sway']:.3f}")
    params.caption = f"multibody real-time factor during the steps: {out['rtf']:.2f}x"
    console.print(params)
    steps = Table(title="template vs multibody, gait-averaged velocity on the stepped axis")
    for col in ("step", "command", "steady state", "RMSE default", "RMSE fitted", "fell"):
        steps.add_column(col, justify="right")
    for r in out["responses"]:
        axis = int(np.argmax(np.abs(r.u)))
        steps.add_row(
            r.name,
            f"{r.u[axis]:.2f}",
            f"{out['steady'][r.name]:.3f}",
            f"{out['rmse_default'][r.name]:.4f}",
            f"{out['rmse_fitted'][r.name]:.4f}",
            "yes" if r.fell else "no",
        )
    console.print(steps)
