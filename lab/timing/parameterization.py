"""``parameterize``: a policy's waypoints to a timed reference within a body's limits. Never raises.

Pipeline: repair the points (:mod:`lab.timing.path`), spline them from the current pose, time the path with
toppra under heading-frame limits (:mod:`lab.timing.constraints`), fall back to a trapezoidal profile when
toppra fails (:mod:`lab.timing.fallback`), sample, measure and slow down if needed
(:mod:`lab.timing.limits_check`). toppra (and the matplotlib it imports) loads on the first call only.
"""

from __future__ import annotations

import logging
import math
from functools import cache

import numpy as np

from lab.config.schema import TimingConfig
from lab.timing.fallback import stop_reference, trapezoid_profile
from lab.timing.limits_check import START_KEPT, SpeedProfile, fit_to_limits, sample_profile
from lab.timing.path import (
    GeometricPath,
    build_path,
    default_reach,
    heading_dims,
    is_short,
    path_speed,
    prepare_points,
    start_vector,
)
from lab.timing.reference import TimedReference
from lab.timing.timed import timed_reference
from lab.types import Limits, RobotState, Waypoints

# toppra sees the acceleration limits this much tighter: between its sub-samples the sampled acceleration
# still bulges (median 0.1 %, p99 0.8 % with 6 sub-samples per stage), and a result over a limit is slowed down
# as a whole, which would also cut the start velocity. Velocity limits are exact at grid points and bulge
# far less in between (p99 3e-5): a margin that small does not cut a start at exactly the limit noticeably.
ACC_MARGIN = 0.99
VEL_MARGIN = 0.9999
SLOW_FACTOR = 20.0  # a toppra result slower than this times the plain bound is checked against the trapezoid
_DEFAULT_CFG = TimingConfig()


@cache
def _toppra() -> tuple[type, tuple[type[BaseException], ...]]:
    """A TOPPRA class that keeps its controllable sets, and the exceptions a solve can raise (imported once)."""
    from toppra.algorithm import TOPPRA, ParameterizationAlgorithm
    from toppra.exceptions import ToppraError
    from toppra.solverwrapper import seidelWrapper

    class KeptSetsTOPPRA(TOPPRA):
        """TOPPRA on the seidel solver that computes its controllable sets once: the start speed is clipped into
        them and the forward pass runs without recomputing them (``compute_parameterization`` always would).

        ``__init__`` is the seidel branch of toppra's own, minus the solver-availability probe (two
        ``importlib`` look-ups per call, ~0.15 ms of a 2 ms solve).
        """

        _K: np.ndarray | None = None

        def __init__(self, constraints: list, path: GeometricPath, gridpoints: np.ndarray) -> None:
            ParameterizationAlgorithm.__init__(
                self, constraints, path, gridpoints=gridpoints, parametrizer="ParametrizeConstAccel"
            )
            self.solver_wrapper = seidelWrapper(self.constraints, self.path, self.gridpoints, solve_lp1d=True)

        def compute_controllable_sets(self, sdmin: float, sdmax: float) -> np.ndarray:
            if self._K is None:
                self._K = super().compute_controllable_sets(sdmin, sdmax)
            return self._K.copy()

    # Failures come back as statuses and flags; toppra's own warnings would repeat them on stderr every replan.
    log = logging.getLogger("toppra")
    if log.level == logging.NOTSET:
        log.setLevel(logging.ERROR)
    # ValueError: bad grid or spline; AssertionError: toppra validates its inputs with asserts; ToppraError:
    # bad velocities; ArithmeticError and LinAlgError: numerics; RuntimeError: the Cython solver.
    errors = (ValueError, AssertionError, ArithmeticError, RuntimeError, np.linalg.LinAlgError, ToppraError)
    return KeptSetsTOPPRA, errors


def toppra_profile(
    path: GeometricPath, dims: np.ndarray, limits: Limits, sd_start: float, grid_points: int
) -> tuple[SpeedProfile | None, str]:
    """Time-optimal speed profile from toppra, or None and the reason it failed.

    ``sd_start`` [m/s] is clipped into the controllable set at ``s = 0`` (a start speed the limits or a path
    that curves too soon cannot keep). ``ParametrizeConstAccel`` is named for the record; its model (constant
    ``sdd`` per stage) is evaluated by :class:`lab.timing.limits_check.SpeedProfile`, vectorised, because
    toppra's own evaluator loops in Python per sample.
    """
    algorithm, errors = _toppra()
    from lab.timing.constraints import heading_constraints

    grid = np.linspace(0.0, path.length, grid_points)
    try:
        cons = heading_constraints(
            path, dims, VEL_MARGIN * limits.velocity_vector(), ACC_MARGIN * limits.acceleration_vector()
        )
        inst = algorithm(cons, path, grid)
        K = inst.compute_controllable_sets(0.0, 0.0)
        if not np.isfinite(K).all():
            return None, "uncontrollable"
        sd_start = math.sqrt(min(max(sd_start**2, K[0, 0]), K[0, 1]))
        _, sd, _ = inst.compute_parameterization(sd_start, 0.0)
    except errors as exc:
        return None, type(exc).__name__
    if sd is None or not np.isfinite(sd).all():
        return None, "forward_pass"
    profile = SpeedProfile.from_grid(grid, sd)
    return (profile, "") if profile is not None else (None, "stall")


def parameterize(
    waypoints: Waypoints,
    state: RobotState,
    limits: Limits,
    cfg: TimingConfig | None = None,
    *,
    max_reach: float | None = None,
    waypoint_dt: float | None = None,
) -> TimedReference:
    """Time a plan from the robot's current state to rest at its last waypoint, within ``limits``.

    Args:
        waypoints: the plan, body frame of ``waypoints.origin`` (the pose at the observation).
        state: the robot now; the reference starts at ``state.pose`` with ``state.velocity`` at ``state.t``.
        limits: heading-frame limits (forward, lateral, up, yaw) of the body.
        cfg: grid size, yaw length [m/rad], reach [m] and sample step [s]; defaults when None.
        max_reach: [m] waypoints farther from the robot are pulled in; overrides ``cfg.max_reach``. When both
            are None, :func:`lab.timing.path.default_reach` (loosest family matching ``waypoints.valid``).
        waypoint_dt: [s] when given, the waypoints are poses at ``t_obs + k * waypoint_dt`` (driving data, see
            ``lab.types.WAYPOINT_DT``) and the reference passes them at those instants
            (:func:`lab.timing.timed.timed_reference`, status ``"timed"``) instead of toppra's time-optimal timing.

    Returns:
        A :class:`TimedReference` with status ``"toppra"``, ``"fallback:<reason>"`` or ``"stop"``, and flags
        for every repair (``nonfinite``, ``duplicates``, ``clipped``, ``too_short``, ``start_velocity_clipped``,
        ``nonfinite_state``, ``limits_exceeded``). Its sampled heading-frame velocity and acceleration are within
        ``limits`` (slowed down uniformly by ``time_scale`` when toppra overshoots between grid points).
    """
    cfg = cfg or _DEFAULT_CFG
    valid = np.asarray(waypoints.valid, dtype=bool)
    pose, vel, repaired = start_vector(state, valid)
    flags: tuple[str, ...] = ("nonfinite_state",) if repaired else ()
    t0, dt = (state.t if math.isfinite(state.t) else 0.0), cfg.sample_dt
    if waypoints.is_stop():
        return stop_reference(pose, vel, limits, t0, dt, flags)
    reach = max_reach or cfg.max_reach
    if reach is None or not reach > 0:  # also a NaN or negative reach from a buggy caller
        reach = default_reach(waypoints.valid)
    if waypoint_dt is not None:
        return timed_reference(waypoints, state, limits, cfg, waypoint_dt, reach)
    points, repairs = prepare_points(waypoints, pose, reach, cfg.yaw_length)
    flags += repairs
    if is_short(points, cfg.yaw_length):
        return stop_reference(pose, vel, limits, t0, dt, (*flags, "too_short"))
    try:
        path = build_path(points, vel, valid, cfg.yaw_length)
    except ValueError:  # scipy rejects the knots; cannot happen after the repairs, kept as a last guard
        return stop_reference(pose, vel, limits, t0, dt, (*flags, "path_failed"))
    sd_want = path_speed(path, vel, cfg.yaw_length)
    dims = heading_dims(valid)
    profile, reason = toppra_profile(path, dims, limits, sd_want, cfg.grid_points)
    ref = _finish(path, profile, sd_want, "toppra", flags, limits, t0, dt) if profile is not None else None
    slow = ref is not None and ref.duration > SLOW_FACTOR * _duration_bound(path.length, limits, dims)
    if ref is None or slow:
        # toppra failed, or crawled: on jagged paths its grid can pin the speed near zero over whole
        # stretches (hours for a 40 m plan); the trapezoid along the same path is then far better.
        status = "fallback:toppra_slow" if slow else f"fallback:{reason or 'nonfinite'}"
        v_lim, a_lim = limits.velocity_vector(), limits.acceleration_vector()
        profile = trapezoid_profile(path, sd_want, v_lim, a_lim, dims, 4 * cfg.grid_points)
        alt = _finish(path, profile, sd_want, status, flags, limits, t0, dt) if profile is not None else None
        if alt is not None and (ref is None or alt.duration < ref.duration):
            ref = alt
    return ref or stop_reference(pose, vel, limits, t0, dt, (*flags, "unsolvable"))


def _duration_bound(length: float, limits: Limits, dims: np.ndarray) -> float:
    """A generous time [s] to cover ``length`` [m] of path: at the slowest used speed limit, plus a stop-start."""
    v = float(np.min(limits.velocity_vector()[dims]))
    a = float(np.min(limits.acceleration_vector()[dims]))
    return length / v + 2.0 * v / a


def _finish(
    path: GeometricPath,
    profile: SpeedProfile,
    sd_want: float,
    status: str,
    flags: tuple[str, ...],
    limits: Limits,
    t0: float,
    dt: float,
) -> TimedReference | None:
    """Sample ``profile`` along ``path``, flag a cut start speed, and fit the result to the limits."""
    if profile.sd[0] < START_KEPT * sd_want - 1e-9:
        flags = (*flags, "start_velocity_clipped")
    ref = fit_to_limits(lambda k: sample_profile(path, profile, t0, dt, k, status, flags), limits)
    if ref is not None:
        ref.meta.update(sd_start=float(profile.sd[0]), sd_requested=sd_want, path_length=path.length)
    return ref
