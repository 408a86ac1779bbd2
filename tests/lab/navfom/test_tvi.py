"""TVI tokens: the paper's three properties (viewpoint-awareness, time-awareness, separability)."""

from __future__ import annotations

import math

import pytest
import torch

from lab.navfom.tvi import TVI, angle_freqs, angle_pe, sinusoidal, time_pe

C = 64


def make(seed: int = 0) -> TVI:
    torch.manual_seed(seed)
    return TVI(C, time_dim=32, angle_dim=32)


def nav(tvi: TVI, t: float, phi: float) -> torch.Tensor:
    return tvi.tokens("nav", [t], [phi])[0]


def test_shapes_and_kinds() -> None:
    tvi = make()
    assert tvi.tokens("nav", [0.0, 1.0, 2.5], [0.0, 1.0, 2.0]).shape == (3, C)
    assert tvi.tokens("video", [0.0, 1.0], [0.0, 0.0]).shape == (2, C)
    assert tvi.tokens("image", [0.0], [0.0]).shape == (1, C)
    with pytest.raises(ValueError, match="kind"):
        tvi.tokens("audio", [0.0], [0.0])  # type: ignore[arg-type]


@pytest.mark.parametrize("seed", range(3))
def test_circular_continuity(seed: int) -> None:
    tvi = make(seed)
    with torch.no_grad():
        for t in (0.0, 7.0):
            torch.testing.assert_close(nav(tvi, t, 0.0), nav(tvi, t, 2 * math.pi), atol=1e-5, rtol=0)
            torch.testing.assert_close(nav(tvi, t, -math.pi), nav(tvi, t, math.pi), atol=1e-5, rtol=0)
            torch.testing.assert_close(nav(tvi, t, 1.0), nav(tvi, t, 1.0 + 4 * math.pi), atol=1e-5, rtol=0)


@pytest.mark.parametrize("seed", range(5))
def test_angle_distance_reflects_geometry(seed: int) -> None:
    tvi = make(seed)
    with torch.no_grad():
        ref = nav(tvi, 3.0, 0.0)
        d_small = (nav(tvi, 3.0, 0.1) - ref).norm()
        d_half = (nav(tvi, 3.0, math.pi / 2) - ref).norm()
        d_opposite = (nav(tvi, 3.0, math.pi) - ref).norm()
        d_small_neg = (nav(tvi, 3.0, -0.1) - ref).norm()
    assert 0 < d_small < d_opposite
    assert d_small < d_half
    assert 0 < d_small_neg < d_opposite  # continuity on both sides of 0


def test_angle_pe_distance_strictly_grows_with_angle() -> None:
    # The raw AnglePE never wraps (largest phase gap pi), so its distance to phi = 0 grows strictly on [0, pi].
    phis = torch.linspace(0, math.pi, 181)
    d = (angle_pe(phis, 32) - angle_pe(torch.zeros(1), 32)).norm(dim=-1)
    assert torch.all(d[1:] > d[:-1])
    assert float(angle_freqs(32).max()) * 2 < math.pi  # no component wraps on [-1, 1]


def test_angle_pe_layout() -> None:
    phi = torch.tensor([0.3, -2.0])
    w = angle_freqs(32)
    pe = angle_pe(phi, 32)
    assert pe.shape == (2, 32)
    torch.testing.assert_close(pe[:, :16], sinusoidal(phi.double().cos(), w).float())
    torch.testing.assert_close(pe[:, 16:], sinusoidal(phi.double().sin(), w).float())


def test_time_pe_is_unique_over_long_episodes() -> None:
    t = torch.arange(0, 2000, dtype=torch.float64)
    pe = time_pe(t, 32)
    d = torch.cdist(pe, pe)
    d.fill_diagonal_(float("inf"))
    assert float(d.min()) > 0.1  # no two frame indices of a 2000-step episode share a code


def test_time_tokens_identify_irregular_times() -> None:
    tvi = make()
    times = [0.0, 0.5, 1.0, 3.0, 3.5, 10.0, 57.0, 200.0]  # BATS keeps irregularly spaced frames
    with torch.no_grad():
        tok = tvi.tokens("nav", times, [0.7] * len(times))
        d = torch.cdist(tok, tok)
        d.fill_diagonal_(float("inf"))
        assert float(d.min()) > 1e-3
        # decode: each shuffled token's nearest reference token is its own time -> the order is recoverable
        perm = torch.randperm(len(times), generator=torch.Generator().manual_seed(0))
        shuffled = tok[perm]
        decoded = torch.cdist(shuffled, tok).argmin(dim=1)
        assert torch.equal(decoded, perm)
        # and against a dense grid of candidate times every kept time is recovered exactly
        grid = torch.arange(0, 250.5, 0.5).tolist()
        cand = tvi.tokens("nav", grid, [0.7] * len(grid))
        assert [grid[i] for i in torch.cdist(tok, cand).argmin(dim=1)] == times


def test_separability() -> None:
    tvi = make()
    t, phi = [2.0, 9.0], [0.4, -1.3]
    with torch.no_grad():
        n = tvi.tokens("nav", t, phi)
        v = tvi.tokens("video", t, phi)
        i = tvi.tokens("image", t, phi)
        # image QA: just E_base, whatever t and phi are
        torch.testing.assert_close(i, tvi.e_base.expand(2, -1))
        # video QA adds the time term only: independent of phi, dependent on t
        torch.testing.assert_close(v, tvi.tokens("video", t, [0.0, 3.0]))
        torch.testing.assert_close(v - i, tvi.p_time(time_pe(torch.tensor(t), 32)))
        assert (v[0] - v[1]).norm() > 1e-3
        # navigation adds the angle term on top
        torch.testing.assert_close(n - v, tvi.p_angle(angle_pe(torch.tensor(phi), 32)), atol=1e-6, rtol=1e-5)
        assert (n - v).norm(dim=-1).min() > 1e-3
        # the same (t, phi) gives the same token; changing either changes it
        torch.testing.assert_close(tvi.tokens("nav", [2.0], [0.4])[0], n[0])
        assert (tvi.tokens("nav", [2.0], [0.5])[0] - n[0]).norm() > 1e-4
        assert (tvi.tokens("nav", [2.5], [0.4])[0] - n[0]).norm() > 1e-4
