"""When an observation goes to the policy and when its plan takes over: synchronous and asynchronous planning.

The episode loop asks the planner, at every control step, whether to take an observation now
(:meth:`wants_observation`), hands it over (:meth:`submit`), and asks whether a plan is due
(:meth:`poll`). The loop then re-times a due plan from the body's state at that step, so a late plan
starts where the body is, not where it was when the observation was taken.

- :class:`SyncPlanner` (``execution.mode: sync``): the policy answers in zero simulated time, every
  ``1 / policy_hz``. This is the loop as it always was.
- :class:`AsyncPlanner` (``execution.mode: async``; docs/architecture.md): the plan is due at the first control
  step at or after ``t_obs + latency_s + U(0, jitter_s)``, in simulated time, whatever the wall clock did; until
  then the body tracks its current reference. A policy that declares ``concurrent = True`` (its ``act`` reads only the
  observation and its own state: the remote policy, whose call is network I/O) runs in a background thread
  while the loop steps physics; on reaching the due step the loop waits for the real answer if it is not
  there yet. Any other policy runs at the observation, inline, and its plan is held back until due: in
  simulated time that is the same, and an expert reading oracles that move with the world (a walking person,
  traffic) must not race the loop that moves them. Either way results do not depend on the machine, and the
  measured wall latency of each request is logged beside them. One request is in flight at a time (a robot's
  one connection; a NavFoM session's history must grow in order): a planning tick that finds one in flight
  is skipped. With probability ``loss`` a request is dropped before it reaches the policy: no plan comes of
  it and the body keeps its reference; the next tick sends a new one.

Jitter and loss are drawn from a generator seeded with ``(execution.seed, episode seed)``, two numbers per
request in a fixed order, so an episode replays exactly.
"""

from __future__ import annotations

import math
import time
from concurrent.futures import Future, ThreadPoolExecutor
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from lab.config.schema import ExecutionConfig
from lab.policies.base import PolicyError
from lab.types import VALID_DIMS, Observation, RobotState, Waypoints

STEP_TOL = 1e-9  # delays within this of a whole number of control steps land on that step, not the next
SETTLE_S = 0.5  # [s] held at rest after braking, once the policy is unreachable, before the episode ends


@dataclass(frozen=True)
class Arrival:
    """A request's answer as it reaches the loop: a plan, or the :class:`PolicyError` that replaced it."""

    step: int  # control step at which it takes effect
    t_obs: float  # [s] time of the observation it answers
    plan: Waypoints | None
    error: PolicyError | None
    latency_ms: float  # [ms] measured wall time of policy.act


@dataclass
class RequestLog:
    """One row per request: observation time, simulated arrival, measured wall latency, dropped or not."""

    t_obs: list[float] = field(default_factory=list)
    arrival_t: list[float] = field(default_factory=list)  # [s] NaN: lost, or still in flight at the end
    latency_ms: list[float] = field(default_factory=list)  # [ms] NaN: lost (never sent)
    delay_s: list[float] = field(default_factory=list)  # [s] injected latency + jitter of the request
    lost: list[bool] = field(default_factory=list)
    skipped: int = 0  # planning ticks that found a request in flight
    applied_t: list[float] = field(default_factory=list)  # [s] when each plan took over
    applied_start: list[np.ndarray] = field(default_factory=list)  # (4,) first sample of each re-timed plan

    def add(self, t_obs: float, delay: float, lost: bool) -> int:
        self.t_obs.append(t_obs)
        self.delay_s.append(delay)
        self.lost.append(lost)
        self.arrival_t.append(math.nan)
        self.latency_ms.append(math.nan)
        return len(self.t_obs) - 1

    def applied(self, t: float, reference: Any) -> None:
        """Note that a plan took over at ``t`` [s] as ``reference`` (a :class:`lab.timing.TimedReference`)."""
        self.applied_t.append(t)
        self.applied_start.append(np.asarray(reference.q[0], dtype=float))

    def arrays(self) -> dict[str, np.ndarray]:
        """Per-request and per-applied-plan arrays for the episode record."""
        return {
            "request_t_obs": np.asarray(self.t_obs, dtype=float),
            "request_arrival_t": np.asarray(self.arrival_t, dtype=float),
            "request_latency_ms": np.asarray(self.latency_ms, dtype=float),
            "request_delay_s": np.asarray(self.delay_s, dtype=float),
            "request_lost": np.asarray(self.lost, dtype=bool),
            "plan_applied_t": np.asarray(self.applied_t, dtype=float),
            "plan_applied_start": np.asarray(self.applied_start, dtype=float).reshape(-1, 4),
        }

    def metrics(self) -> dict[str, float]:
        """Request counts and the measured wall latency's mean, median and 99th percentile [ms]."""
        ms = np.asarray(self.latency_ms, dtype=float)
        ms = ms[np.isfinite(ms)]
        stats = (float(ms.mean()), *map(float, np.percentile(ms, [50, 99]))) if len(ms) else (0.0, 0.0, 0.0)
        return {
            "requests": float(len(self.t_obs)),
            "requests_lost": float(sum(self.lost)),
            "requests_skipped": float(self.skipped),
            "policy_latency_ms_mean": stats[0],
            "policy_latency_ms_p50": stats[1],
            "policy_latency_ms_p99": stats[2],
        }


def _timed_act(policy: Any, obs: Observation) -> tuple[Waypoints | None, PolicyError | None, float]:
    """``policy.act(obs)`` with its wall time [ms]; a PolicyError is returned, anything else propagates."""
    t0 = time.perf_counter()
    try:
        plan, error = policy.act(obs), None
    except PolicyError as exc:
        plan, error = None, exc
    return plan, error, 1e3 * (time.perf_counter() - t0)


class _Planner:
    """What both schedules share: the tick rule, the log, halting after an error, closing the policy."""

    def __init__(self, policy: Any, steps_per_plan: int) -> None:
        self.policy = policy
        self.steps_per_plan = steps_per_plan
        self.log = RequestLog()
        self.halted = False  # after an error no more requests are sent

    def _tick(self, step: int) -> bool:
        return not self.halted and step % self.steps_per_plan == 0

    def _deliver(self, index: int, step: int, t: float, plan, error, ms: float) -> Arrival:
        self.log.arrival_t[index] = t
        self.log.latency_ms[index] = ms
        if error is not None:
            self.halted = True
        return Arrival(step, self.log.t_obs[index], plan, error, ms)

    def metrics(self) -> dict[str, float]:
        """The request log's figures plus the policy's own (``episode_stats()``, e.g. a remote session's)."""
        out = self.log.metrics()
        out.update(self.policy.episode_stats())
        return out

    def close(self) -> None:
        """Release the policy's resources (its ``close()``: connections, a loopback server)."""
        self.policy.close()


class SyncPlanner(_Planner):
    """Plan every ``steps_per_plan`` control steps; the answer takes effect in the same step."""

    def __init__(self, policy: Any, steps_per_plan: int) -> None:
        super().__init__(policy, steps_per_plan)
        self._ready: tuple[int, Waypoints | None, PolicyError | None, float] | None = None

    def wants_observation(self, step: int) -> bool:
        return self._tick(step)

    def submit(self, step: int, obs: Observation) -> None:
        index = self.log.add(obs.t, 0.0, False)
        self._ready = (index, *_timed_act(self.policy, obs))

    def poll(self, step: int, t: float) -> Arrival | None:
        if self._ready is None:
            return None
        index, plan, error, ms = self._ready
        self._ready = None
        return self._deliver(index, step, t, plan, error, ms)


@dataclass
class _InFlight:
    index: int
    due_step: int
    future: Future


class AsyncPlanner(_Planner):
    """Plans computed in a background thread, due ``latency_s`` (+ jitter) of simulated time after their
    observation; see the module docstring.

    Args:
        policy: any lab policy; with ``concurrent = True`` its ``act`` runs in one worker thread, one call at a
            time, else inline at the observation.
        steps_per_plan: control steps between planning ticks.
        dt: control period [s].
        cfg: latency, jitter, loss and their seed.
        episode_seed: mixed into the jitter and loss draws.
    """

    def __init__(self, policy: Any, steps_per_plan: int, dt: float, cfg: ExecutionConfig, episode_seed: int) -> None:
        super().__init__(policy, steps_per_plan)
        self.dt, self.cfg = dt, cfg
        self._rng = np.random.default_rng([cfg.seed, episode_seed])
        concurrent = bool(policy.concurrent)
        self._pool = ThreadPoolExecutor(max_workers=1, thread_name_prefix="navlab-planner") if concurrent else None
        self._pending: _InFlight | None = None

    def wants_observation(self, step: int) -> bool:
        if not self._tick(step):
            return False
        if self._pending is not None:
            self.log.skipped += 1
            return False
        return True

    def submit(self, step: int, obs: Observation) -> None:
        u_loss, u_jitter = self._rng.random(2)  # both drawn every request: the stream never depends on outcomes
        delay = self.cfg.latency_s + self.cfg.jitter_s * float(u_jitter)
        lost = bool(u_loss < self.cfg.loss)
        index = self.log.add(obs.t, delay, lost)
        if lost:
            return
        due = step + max(math.ceil(delay / self.dt - STEP_TOL), 0)
        if self._pool is not None:
            future = self._pool.submit(_timed_act, self.policy, obs)
        else:  # computed now, from the world as observed; delivered when due
            future = Future()
            future.set_result(_timed_act(self.policy, obs))
        self._pending = _InFlight(index, due, future)

    def poll(self, step: int, t: float) -> Arrival | None:
        pending = self._pending
        if pending is None or step < pending.due_step:
            return None
        self._pending = None
        plan, error, ms = pending.future.result()  # waits when simulated time got there before the answer
        return self._deliver(pending.index, step, t, plan, error, ms)

    def close(self) -> None:
        """Wait for a request still in flight (its answer is discarded), stop the worker, close the policy."""
        if self._pool is not None:
            self._pool.shutdown(wait=True, cancel_futures=True)
        super().close()


def stop_here(state: RobotState, robot: Any, timing: Any) -> Any:
    """The stop plan re-timed from ``state``: brake to rest within the body's limits, then hold.

    What the body tracks before its first asynchronous plan (at rest: hold the start) and once the policy is
    unreachable (moving: the safe stop). A :class:`lab.timing.TimedReference` with status ``"stop"``.
    """
    from lab.timing import parameterize

    plan = Waypoints.stop(VALID_DIMS[robot.family], state.pose, state.t)
    return parameterize(plan, state, robot.limits, timing)


def resolve_mode(cfg: ExecutionConfig, policy_type: str) -> str:
    """``sync`` or ``async``: ``auto`` is async for a remote policy or any injected latency, jitter or loss."""
    if cfg.mode != "auto":
        return cfg.mode
    injected = cfg.latency_s > 0 or cfg.jitter_s > 0 or cfg.loss > 0
    return "async" if injected or policy_type == "remote" else "sync"


def make_planner(
    cfg: ExecutionConfig, policy_type: str, policy: Any, steps_per_plan: int, dt: float, episode_seed: int
) -> SyncPlanner | AsyncPlanner:
    """The planner ``cfg`` asks for (``policy_type`` is the policy config's ``type``, for ``auto``)."""
    if resolve_mode(cfg, policy_type) == "sync":
        return SyncPlanner(policy, steps_per_plan)
    return AsyncPlanner(policy, steps_per_plan, dt, cfg, episode_seed)
