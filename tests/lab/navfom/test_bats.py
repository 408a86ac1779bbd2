"""BATS: the paper's statements, the budget, recency, the solved k, and reproducibility."""

from __future__ import annotations

import time

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from lab.navfom.bats import (
    BatsSampler,
    BatsStatus,
    BatsTable,
    deterministic_select,
    e_max,
    expected_kept,
    max_history,
    visual_tokens,
)


def test_token_accounting_matches_the_paper():
    # ((4 + 1) E + (64 + 1)) N
    assert visual_tokens(0, 4) == 260
    assert visual_tokens(89, 4) == 4 * (65 + 5 * 89) == 2040
    assert e_max(2048, 4) == pytest.approx(89.4)
    assert max_history(2048, 4) == 89
    assert max_history(1600, 1) == 307
    assert max_history(100, 4) == 0  # below one current frame set: no history


def test_paper_everything_fits_up_to_t89_with_four_cameras():
    table = BatsTable(2048, 4)
    assert table.status[89] is BatsStatus.KEEP_ALL
    assert table.status[90] is BatsStatus.SOLVED
    assert BatsSampler(2048, 4).select(89).tolist() == list(range(89))


def test_paper_t1120_is_unsolvable():
    table = BatsTable(2048, 4, t_max=1200)
    assert table.status[1120] is BatsStatus.UNSOLVABLE
    # eps T >= E_max from T = 894 (0.1 * 894 = 89.4): the last solvable horizon is 893
    assert table.status[893] is BatsStatus.SOLVED
    assert table.status[894] is BatsStatus.UNSOLVABLE
    assert np.isinf(table.k[1120])
    # the oldest frames are dropped: only the W = floor(89.4 / 0.1) = 894 most recent remain
    assert table.window[1120] == 894
    p = table.probabilities(1120)
    assert np.all(p[: 1120 - 894] == 0) and np.all(p[1120 - 894 : -1] == 0.1) and p[-1] == 1.0
    assert table.e_max + 1e-9 >= 0.1 * 894


@pytest.mark.parametrize(("budget", "n_cam"), [(2048, 4), (1600, 1), (2048, 1), (600, 3), (16384, 8)])
def test_solved_k_satisfies_the_budget_equation(budget, n_cam):
    table = BatsTable(budget, n_cam, t_max=3000)
    solved = [T for T, s in enumerate(table.status) if s is BatsStatus.SOLVED]
    assert solved, "every configuration here has a solvable band"
    for T in solved:
        assert table.k[T] > 0
        assert abs(expected_kept(table.k[T], T) - table.e_max) < 1e-9
    assert expected_kept(0.0, 50) == 50.0 and expected_kept(1e-12, 50) == pytest.approx(50.0)


def test_table_builds_fast():
    t0 = time.perf_counter()
    BatsTable(1600, 1, t_max=2000)  # ~1700 solvable rows: the worst case of these configs
    assert time.perf_counter() - t0 < 0.5


def test_table_grows_lazily_and_agrees_with_a_full_build():
    small = BatsTable(2048, 2, t_max=10)
    small.probabilities(1500)
    full = BatsTable(2048, 2, t_max=1500)
    assert small.t_max >= 1500
    np.testing.assert_array_equal(small.k[:1501], full.k[:1501])
    assert small.status[:1501] == full.status[:1501]


@pytest.mark.parametrize("n_cam", range(1, 9))
@pytest.mark.parametrize("budget", [66, 300, 1600, 2048, 4096])
def test_deterministic_never_exceeds_the_budget(budget, n_cam):
    sampler = BatsSampler(budget, n_cam)
    n_max = max_history(budget, n_cam)
    for T in range(3001):
        kept = sampler.select(T)
        assert len(kept) == min(T, n_max)
        if visual_tokens(0, n_cam) > budget:
            assert len(kept) == 0  # documented: the current frames alone overflow, keep no history
        else:
            assert sampler.tokens(T, kept) <= budget
        if len(kept):
            assert kept[-1] == T - 1  # the latest history frame is always kept
            assert np.all(np.diff(kept) > 0) and kept[0] >= 0


def test_deterministic_density_grows_with_recency():
    for budget, n_cam in [(2048, 4), (1600, 1), (600, 3)]:
        sampler = BatsSampler(budget, n_cam)
        for T in range(0, 3000, 7):
            gaps = np.diff(sampler.select(T))
            assert np.all(np.diff(gaps) <= 0), (budget, n_cam, T)  # gaps never grow toward the present
    kept = BatsSampler(2048, 4).select(400)
    newer, older = np.sum(kept >= 200), np.sum(kept < 200)
    assert newer > 2 * older  # solved curve at T = 400 (k ~ 5.4): strongly recency-biased


def test_deterministic_select_is_exact_on_hand_cases():
    assert deterministic_select(np.ones(5), 5).tolist() == [0, 1, 2, 3, 4]
    assert deterministic_select(np.ones(10), 2).tolist() == [4, 9]  # quantiles 5 and 10 of uniform weights
    assert deterministic_select(np.ones(10), 0).tolist() == []
    # all weight on the last frame: collisions are pushed apart below it
    assert deterministic_select(np.array([0, 0, 0, 0, 1.0]), 3).tolist() == [2, 3, 4]


def test_bernoulli_keep_frequency_is_monotone_and_matches_p():
    sampler = BatsSampler(2048, 4, mode="bernoulli", seed=3)
    T, draws = 300, 8000
    counts = np.zeros(T)
    for _ in range(draws):
        counts[sampler.select(T)] += 1
    freq = counts / draws
    p = sampler.table.probabilities(T)
    assert np.all(np.diff(p) >= 0)
    sigma = np.sqrt(p * (1 - p) / draws)
    assert np.all(np.abs(freq - p) <= 5 * sigma + 1e-12)
    assert freq[-1] == 1.0
    # monotone up to noise, and strictly so in blocks of 30 frames
    assert np.all(np.diff(freq) >= -5 * np.sqrt(2) * sigma[1:])
    assert np.all(np.diff(freq.reshape(10, 30).mean(axis=1)) > 0)


@pytest.mark.parametrize(("budget", "n_cam", "T"), [(2048, 4, 120), (2048, 4, 400), (2048, 4, 850), (1600, 1, 900)])
def test_bernoulli_mean_kept_matches_expectation(budget, n_cam, T):
    sampler = BatsSampler(budget, n_cam, mode="bernoulli", seed=11)
    assert sampler.status(T) is BatsStatus.SOLVED
    rng = np.random.default_rng(5)
    mean = np.mean([len(sampler.select(T, rng)) for _ in range(3000)])
    e = expected_kept(sampler.table.k[T], T)
    assert abs(mean - e) / e < 0.03
    # the discrete sum overshoots the paper's integral by under 1 - eps frames
    assert e <= sampler.table.probabilities(T).sum() <= e + 0.9


def test_bernoulli_unsolvable_stays_in_the_window():
    sampler = BatsSampler(2048, 4, mode="bernoulli", seed=0)
    kept = [sampler.select(3000) for _ in range(500)]
    assert all(k[0] >= 3000 - 894 and k[-1] == 2999 for k in kept)
    assert np.mean([len(k) for k in kept]) == pytest.approx(1 + 0.1 * 893, rel=0.03)


def test_same_seed_same_selection():
    a = BatsSampler(1600, 2, mode="bernoulli", seed=42)
    b = BatsSampler(1600, 2, mode="bernoulli", seed=42)
    for T in range(0, 1500, 13):
        assert np.array_equal(a.select(T), b.select(T))
    c, d = BatsSampler(1600, 2, mode="bernoulli"), BatsSampler(1600, 2, mode="bernoulli")
    assert np.array_equal(c.select(500, np.random.default_rng(1)), d.select(500, np.random.default_rng(1)))
    det = BatsSampler(1600, 2)
    assert np.array_equal(det.select(700), det.select(700))


def test_bad_arguments_raise():
    with pytest.raises(ValueError, match="mode"):
        BatsSampler(2048, 4, mode="uniform")
    with pytest.raises(ValueError, match="eps"):
        BatsTable(2048, 4, eps=0.0)
    with pytest.raises(ValueError, match="n_cameras"):
        BatsTable(2048, 0)
    with pytest.raises(ValueError, match="distinct"):
        BatsSampler(2048, 4).tokens(5, np.array([5]))


@settings(max_examples=200, deadline=None)
@given(
    T=st.integers(0, 5000),
    n_cam=st.integers(1, 8),
    budget=st.integers(1, 20000),
    eps=st.sampled_from([0.05, 0.1, 0.3]),
    seed=st.integers(0, 2**16),
)
def test_property_selection_is_valid(T, n_cam, budget, eps, seed):
    det = BatsSampler(budget, n_cam, eps=eps)
    kept = det.select(T)
    n_max = max_history(budget, n_cam)
    assert len(kept) == min(T, n_max)
    assert len(kept) == 0 or det.tokens(T, kept) <= budget
    assert np.all(np.diff(kept) > 0) and np.all(np.diff(np.diff(kept)) <= 0)
    if T >= 1 and n_max >= 1:
        assert kept[-1] == T - 1
    p = det.table.probabilities(T)
    assert np.all((p >= 0) & (p <= 1)) and np.all(np.diff(p) >= 0)
    bern = BatsSampler(budget, n_cam, eps=eps, mode="bernoulli", seed=seed).select(T)
    assert np.all(np.diff(bern) > 0) and np.all(p[bern] > 0)
    if T >= 1 and p[-1] > 0:
        assert bern[-1] == T - 1
    status = det.status(T)
    if status is BatsStatus.SOLVED:
        assert abs(expected_kept(det.table.k[T], T, eps) - det.table.e_max) < 1e-9
    elif status is BatsStatus.UNSOLVABLE:
        w = det.table.window[T]
        assert w == 0 or eps * w <= det.table.e_max + 1e-9
        assert w == max(0, min(T, int(np.floor(det.table.e_max / eps + 1e-9)))) or det.table.e_max <= 0
