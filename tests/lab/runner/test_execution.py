"""Synchronous and asynchronous planning: latency in simulated time, waiting for late answers, loss, jitter."""

from __future__ import annotations

import time

import numpy as np
import pytest

from lab.config import ConfigError, validate
from lab.config.schema import ExecutionConfig
from lab.policies.base import PolicyError
from lab.protocols import Policy
from lab.runner.episode import run_episode
from lab.runner.execution import AsyncPlanner, SyncPlanner, make_planner, resolve_mode
from lab.types import Family, Observation, Outcome, Pose, Rig, Waypoints
from tests.lab.runner.conftest import EASY

pytestmark = pytest.mark.episodes  # runs whole episodes, sweeps or studies

DT = 0.02  # [s] the wheeled robot's unicycle controller runs at 50 Hz


def _cfg(**execution):
    return validate({**EASY, "execution": execution})


class _Stub(Policy):
    """A policy that answers its call count (x = calls) after ``sleep`` seconds of wall time."""

    concurrent = True  # run in the planner's background thread, as the remote policy does

    def __init__(self, sleep: float = 0.0, fail_at: int | None = None) -> None:
        self.sleep, self.fail_at, self.calls = sleep, fail_at, 0

    def act(self, obs: Observation) -> Waypoints:
        self.calls += 1
        time.sleep(self.sleep)
        if self.calls == self.fail_at:
            raise PolicyError("model failed")
        return Waypoints(np.full((8, 4), float(self.calls)), origin=obs.pose, t_obs=obs.t)


def _obs(t: float) -> Observation:
    return Observation(t, (), "go", Rig(()), Pose(), Family.INDOOR)


def test_async_with_zero_latency_is_the_sync_loop(easy_cfg):
    sync, asyn = run_episode(easy_cfg, 0), run_episode(_cfg(mode="async"), 0)
    assert sync.outcome == asyn.outcome == Outcome.SUCCESS
    assert np.array_equal(sync.arrays["executed"], asyn.arrays["executed"])
    assert np.array_equal(sync.arrays["reference"], asyn.arrays["reference"])
    assert all(np.array_equal(a, b) for a, b in zip(sync.plans, asyn.plans, strict=True))


def test_plan_takes_over_at_t_obs_plus_latency_from_the_state_then():
    latency = 0.2  # ten control steps
    rec = run_episode(_cfg(latency_s=latency), 0)
    a = rec.arrays
    done = np.isfinite(a["request_arrival_t"])
    np.testing.assert_allclose(a["request_arrival_t"][done] - a["request_t_obs"][done], latency, atol=1e-9)
    np.testing.assert_allclose(a["plan_applied_t"], a["request_arrival_t"][done][: len(a["plan_applied_t"])])
    # Each plan is re-timed from the body's state when it arrives, not from where the observation was taken.
    t, ex = a["t"], a["executed"]
    moved_since_obs = []
    for t_obs, t_on, start in zip(a["request_t_obs"][done], a["plan_applied_t"], a["plan_applied_start"], strict=False):
        k = int(np.argmin(np.abs(t - t_on)))
        assert abs(t[k] - t_on) < 1e-9
        np.testing.assert_allclose(start[:2], ex[k, :2], atol=1e-9)
        moved_since_obs.append(np.linalg.norm(ex[k, :2] - ex[int(np.argmin(np.abs(t - t_obs))), :2]))
    assert max(moved_since_obs) > 0.05  # the body did move during the latency: the re-timing mattered
    # Before the first plan arrives the body holds its start.
    assert np.abs(ex[t < latency - 1e-9] - ex[0]).max() < 1e-3  # [m, rad] (settling on the wheels: 1e-5)
    assert rec.outcome == Outcome.SUCCESS, rec.reason  # 0.2 s of latency is still a working robot


def test_planner_switches_exactly_at_the_due_step_and_waits_for_a_late_answer():
    stub = _Stub(sleep=0.15)
    planner = AsyncPlanner(stub, steps_per_plan=25, dt=DT, cfg=ExecutionConfig(latency_s=0.1), episode_seed=0)
    assert planner.wants_observation(0)
    planner.submit(0, _obs(0.0))
    t0 = time.perf_counter()
    for step in range(5):  # physics goes on meanwhile: polls before the due step return at once
        assert planner.poll(step, step * DT) is None
    assert time.perf_counter() - t0 < 0.1
    assert not planner.wants_observation(0)  # one request in flight
    arrival = planner.poll(5, 0.1)  # due: 0.1 s / 0.02 s = step 5; waits for the real answer
    assert arrival is not None and arrival.step == 5 and arrival.t_obs == 0.0
    assert arrival.latency_ms >= 150 and arrival.plan.points[0, 0] == 1.0
    assert planner.log.arrival_t == [0.1] and planner.poll(6, 0.12) is None
    planner.close()


def test_a_policy_that_is_not_concurrent_plans_at_the_observation():
    """The expert reads oracles that move with the world: it plans inline, and its plan waits until due."""
    stub = _Stub()
    stub.concurrent = False
    planner = AsyncPlanner(stub, steps_per_plan=25, dt=DT, cfg=ExecutionConfig(latency_s=0.06), episode_seed=0)
    planner.submit(0, _obs(0.0))
    assert stub.calls == 1  # computed from the world as observed
    assert [planner.poll(k, k * DT) is None for k in range(3)] == [True] * 3
    arrival = planner.poll(3, 3 * DT)
    assert arrival is not None and arrival.step == 3 and arrival.plan.points[0, 0] == 1.0
    planner.close()


def test_loss_drops_requests_deterministically_and_keeps_the_reference():
    def losses(seed: int) -> tuple[list[bool], int]:
        stub = _Stub()
        planner = AsyncPlanner(stub, 1, DT, ExecutionConfig(loss=0.4, seed=seed), episode_seed=7)
        got = []
        for step in range(40):
            if planner.wants_observation(step):
                planner.submit(step, _obs(step * DT))
            arrival = planner.poll(step, step * DT)
            got.append(arrival is not None)
        planner.close()
        assert got == [not lost for lost in planner.log.lost]  # a lost request brings no plan at all
        return planner.log.lost, stub.calls

    lost, calls = losses(0)
    assert 8 < sum(lost) < 24 and calls == 40 - sum(lost)  # lost requests never reach the policy
    assert losses(0)[0] == lost and losses(1)[0] != lost


def test_total_loss_leaves_the_body_holding_its_start():
    rec = run_episode(_cfg(loss=1.0), 0)
    assert rec.plans == [] and rec.metrics["requests_lost"] == rec.metrics["requests"] > 0
    assert rec.outcome in (Outcome.STUCK, Outcome.TIMEOUT)
    assert np.abs(rec.arrays["executed"] - rec.arrays["executed"][0]).max() < 1e-3  # [m, rad]


def test_partial_loss_replays_exactly_and_applies_only_delivered_plans():
    a, b = run_episode(_cfg(latency_s=0.1, loss=0.3, seed=4), 0), run_episode(_cfg(latency_s=0.1, loss=0.3, seed=4), 0)
    assert np.array_equal(a.arrays["executed"], b.arrays["executed"])
    lost = a.arrays["request_lost"]
    assert 0 < lost.sum() < len(lost)
    assert np.all(np.isnan(a.arrays["request_arrival_t"][lost]))
    delivered = a.arrays["request_arrival_t"][~lost]
    assert set(np.round(a.arrays["plan_applied_t"], 9)) <= set(np.round(delivered, 9))


def test_a_tick_with_a_request_in_flight_is_skipped():
    rec = run_episode(_cfg(latency_s=0.7), 0)  # longer than the 0.5 s planning period
    t_obs = rec.arrays["request_t_obs"]
    np.testing.assert_allclose(np.diff(t_obs), 1.0, atol=1e-9)  # every other tick
    assert rec.metrics["requests_skipped"] >= len(t_obs) - 1


def test_jitter_is_bounded_and_seeded():
    def delays(seed: int) -> np.ndarray:
        return run_episode(_cfg(latency_s=0.05, jitter_s=0.2, seed=seed), 0).arrays["request_delay_s"]

    d = delays(0)
    assert np.all((d >= 0.05) & (d <= 0.25)) and d.std() > 0.02
    assert np.array_equal(d, delays(0)) and not np.array_equal(d[:5], delays(1)[:5])


def test_policy_error_in_flight_ends_the_episode_like_sync():
    for planner in (SyncPlanner(_Stub(fail_at=2), 1), AsyncPlanner(_Stub(fail_at=2), 1, DT, ExecutionConfig(), 0)):
        arrivals = []
        for step in range(4):
            if planner.wants_observation(step):
                planner.submit(step, _obs(step * DT))
            arrivals.append(planner.poll(step, step * DT))
        assert arrivals[0].plan is not None and isinstance(arrivals[1].error, PolicyError)
        assert arrivals[2:] == [None, None] and planner.halted  # nothing is sent after an error
        planner.close()


def test_modes():
    assert resolve_mode(ExecutionConfig(), "expert") == "sync"
    assert resolve_mode(ExecutionConfig(), "remote") == "async"
    assert resolve_mode(ExecutionConfig(latency_s=0.1), "navfom") == "async"
    assert resolve_mode(ExecutionConfig(mode="sync"), "remote") == "sync"
    assert isinstance(make_planner(ExecutionConfig(), "expert", _Stub(), 1, DT, 0), SyncPlanner)
    with pytest.raises(ConfigError, match="execution"):
        _cfg(mode="sync", latency_s=0.1)
