"""Budget-aware temporal sampling (BATS): which history frames the LLM sees under a token budget.

Token accounting (the one place it is defined, :func:`visual_tokens`): a step with ``N`` cameras that keeps
``n_kept`` of its ``T`` history frames (frames before the current one) feeds the LLM
``N * ((fine + 1) + (coarse + 1) * n_kept)`` visual tokens: every camera's current frame as ``fine`` = 64
tokens, every kept history frame as ``coarse`` = 4 tokens, each frame with one TVI token (the ``+ 1``). This is
the paper's ``((4 + 1) E + (64 + 1)) N <= B``, so at most ``E_max = (B - (fine + 1) N) / ((coarse + 1) N)``
history frames fit.

Forgetting curve over history index ``t = 1 .. T`` (``t = T`` the most recent history frame):
``P(t) = (1 - eps) exp(k (t - T) / T) + eps``, expected kept ``E(k) = (1 - eps) (1 - exp(-k)) / k T + eps T``
(the paper's integral; ``E -> T`` as ``k -> 0`` and ``E -> eps T`` as ``k -> inf``). Per ``T`` the status is

* ``keep_all`` while ``T <= E_max``: everything fits, ``P = 1``;
* ``solved`` while ``eps T < E_max < T``: ``k > 0`` solves ``E(k) = E_max`` (Brent's method);
* ``unsolvable`` when ``eps T >= E_max``: ``P`` takes its ``k -> inf`` limit (1 for the most recent frame,
  ``eps`` for the others) over the window of the ``W = floor(E_max / eps)`` most recent frames, and the
  older frames are dropped (``P = 0``; the paper "simply removes the oldest frames"). ``eps W <= E_max``, so
  even eps-sampling fits in expectation under the paper's accounting. ``W = 0`` (no history fits) keeps none.

The discrete sum of ``P`` exceeds the integral ``E`` by less than ``1 - eps`` frames (a left Riemann sum of a
monotone curve with ``P(T) = 1``), so Bernoulli sampling meets the budget in expectation to within one frame,
as in the paper. ``deterministic`` mode instead guarantees ``tokens <= B`` at every step.
"""

from __future__ import annotations

import functools
import math
from enum import StrEnum

import numpy as np
from scipy.optimize import brentq

FINE_TOKENS = 64  # tokens of a current frame per camera (the paper's fine grid)
COARSE_TOKENS = 4  # tokens of a history frame per camera (the paper's coarse grid)
_REL_TOL = 1e-12  # relative slack of the boundary tests, so eps * T == E_max in floats is not "solvable"


class BatsStatus(StrEnum):
    """How the forgetting curve of one horizon ``T`` is determined."""

    KEEP_ALL = "keep_all"
    SOLVED = "solved"
    UNSOLVABLE = "unsolvable"


def visual_tokens(n_kept: int, n_cameras: int, fine: int = FINE_TOKENS, coarse: int = COARSE_TOKENS) -> int:
    """Visual tokens of one LLM step: ``N * ((fine + 1) + (coarse + 1) * n_kept)`` (``+ 1``: the TVI token)."""
    return n_cameras * ((fine + 1) + (coarse + 1) * n_kept)


def e_max(budget: int, n_cameras: int, fine: int = FINE_TOKENS, coarse: int = COARSE_TOKENS) -> float:
    """History frames the budget admits (real-valued, may be negative): ``(B - (fine+1) N) / ((coarse+1) N)``."""
    return (budget - (fine + 1) * n_cameras) / ((coarse + 1) * n_cameras)


def max_history(budget: int, n_cameras: int, fine: int = FINE_TOKENS, coarse: int = COARSE_TOKENS) -> int:
    """Most history frames that fit in ``budget`` tokens, ``max(0, floor(E_max))`` (exact integer arithmetic)."""
    return max(0, (budget - (fine + 1) * n_cameras) // ((coarse + 1) * n_cameras))


def expected_kept(k: float | np.ndarray, T: int | np.ndarray, eps: float = 0.1) -> float | np.ndarray:
    """The paper's closed-form expected kept frames ``E(k)``; ``k = 0`` gives ``T``, ``k = inf`` gives ``eps T``."""
    k = np.asarray(k, dtype=float)
    with np.errstate(divide="ignore", invalid="ignore"):
        # -expm1(-k) / k keeps full precision for small k, where 1 - exp(-k) would cancel
        ratio = np.where(k > 0, -np.expm1(-k) / np.where(k > 0, k, 1.0), 1.0)
    ratio = np.where(np.isinf(k), 0.0, ratio)
    out = (1 - eps) * ratio * T + eps * np.asarray(T, dtype=float)
    return float(out) if out.ndim == 0 else out


def _solve_k(T: int, target: float, eps: float) -> float:
    """``k > 0`` with ``E(k) = target`` for ``eps T < target < T``."""

    def f(k: float) -> float:
        return (1 - eps) * (-math.expm1(-k) / k) * T + eps * T - target

    # E(k) <= (1 - eps) T / k + eps T, so f(k) <= -(target - eps T) / 2 < 0 at this k_hi (the factor 2 keeps
    # the sign clear of rounding where exp(-k) underflows); f(0+) = T - target > 0
    k_hi = 2 * (1 - eps) * T / (target - eps * T)
    k_lo = min(1e-9, k_hi / 2)
    return brentq(f, k_lo, k_hi, xtol=1e-14, rtol=4 * np.finfo(float).eps, maxiter=200)


class BatsTable:
    """Per-horizon ``k(T)``, status and window for one ``(B, N, eps, fine, coarse)``; grows lazily.

    ``k`` is ``0`` for keep-all and ``inf`` for unsolvable horizons; ``window[T]`` is how many of the most
    recent history frames may be kept (``T`` unless unsolvable).
    """

    def __init__(
        self,
        budget: int,
        n_cameras: int,
        eps: float = 0.1,
        fine: int = FINE_TOKENS,
        coarse: int = COARSE_TOKENS,
        t_max: int = 256,
    ) -> None:
        if n_cameras < 1:
            raise ValueError(f"n_cameras must be >= 1, got {n_cameras}")
        if not 0 < eps < 1:
            raise ValueError(f"eps must be in (0, 1), got {eps}")
        self.budget, self.n_cameras, self.eps, self.fine, self.coarse = budget, n_cameras, eps, fine, coarse
        self.e_max = e_max(budget, n_cameras, fine, coarse)
        self.k = np.zeros(0)
        self.status: list[BatsStatus] = []
        self.window = np.zeros(0, dtype=int)
        self.ensure(t_max)

    @property
    def t_max(self) -> int:
        return len(self.status) - 1

    def ensure(self, T: int) -> None:
        """Make rows ``0 .. T`` available; grows geometrically so a rising horizon costs amortised O(1)."""
        if self.t_max >= T:
            return
        lo, hi = self.t_max + 1, max(T, 2 * self.t_max + 1)
        Ts = np.arange(lo, hi + 1)
        fine1, coarse1 = (self.fine + 1) * self.n_cameras, (self.coarse + 1) * self.n_cameras
        keep = fine1 + coarse1 * Ts <= self.budget  # T <= E_max, in exact integer arithmetic
        unsolv = ~keep & (self.eps * Ts * (1 + _REL_TOL) >= self.e_max)
        # window W = floor(E_max / eps); the slack keeps e.g. 89.4 / 0.1 at 894 rather than 893.999...
        w_unsolv = max(0, math.floor(self.e_max / self.eps * (1 + _REL_TOL))) if self.e_max > 0 else 0
        k = np.zeros(len(Ts))
        k[unsolv] = np.inf
        for i in np.flatnonzero(~keep & ~unsolv):  # only solvable rows need Brent; a bounded band of T
            k[i] = _solve_k(int(Ts[i]), self.e_max, self.eps)
        status = np.where(keep, 0, np.where(unsolv, 2, 1))
        codes = (BatsStatus.KEEP_ALL, BatsStatus.SOLVED, BatsStatus.UNSOLVABLE)
        self.k = np.concatenate([self.k, k])
        self.status.extend(codes[s] for s in status)
        self.window = np.concatenate([self.window, np.where(unsolv, np.minimum(Ts, w_unsolv), Ts)])
        if lo == 0:
            self.status[0] = BatsStatus.KEEP_ALL  # no history: nothing to sample, whatever the budget
            self.k[0] = 0.0

    def probabilities(self, T: int) -> np.ndarray:
        """Keep probability of each of the ``T`` history frames (index ``i`` is ``t = i + 1``), shape ``(T,)``."""
        self.ensure(T)
        status, k, w = self.status[T], self.k[T], int(self.window[T])
        if status is BatsStatus.KEEP_ALL:
            return np.ones(T)
        p = np.zeros(T)
        if status is BatsStatus.SOLVED:
            t = np.arange(1, T + 1)
            p[:] = (1 - self.eps) * np.exp(k * (t - T) / T) + self.eps
        elif w > 0:  # unsolvable: the k -> inf limit over the window of the w most recent frames
            p[T - w :] = self.eps
            p[-1] = 1.0
        return p


@functools.lru_cache(maxsize=64)
def bats_table(budget: int, n_cameras: int, eps: float = 0.1, fine: int = FINE_TOKENS, coarse: int = COARSE_TOKENS):
    """A shared :class:`BatsTable` per configuration (the paper precomputes ``P(t, T)`` offline per ``B``)."""
    return BatsTable(budget, n_cameras, eps, fine, coarse)


class BatsSampler:
    """Chooses the kept history frames of each step.

    Args:
        budget: token budget ``B`` (visual tokens, see :func:`visual_tokens`).
        n_cameras: cameras ``N`` of the rig.
        eps: probability floor of the forgetting curve.
        mode: ``"bernoulli"`` (the paper's: keep frame ``t`` independently with probability ``P(t)``; meets
            ``B`` in expectation) or ``"deterministic"`` (never exceeds ``B``; the same set for the same ``T``).
        fine, coarse: tokens per current and per history frame and camera.
        seed: seed of the sampler's own generator (used when :meth:`select` gets no ``rng``).
    """

    def __init__(
        self,
        budget: int,
        n_cameras: int,
        eps: float = 0.1,
        mode: str = "deterministic",
        fine: int = FINE_TOKENS,
        coarse: int = COARSE_TOKENS,
        seed: int | None = 0,
    ) -> None:
        if mode not in ("deterministic", "bernoulli"):
            raise ValueError(f"mode must be 'deterministic' or 'bernoulli', got {mode!r}")
        self.mode = mode
        self.table = bats_table(int(budget), int(n_cameras), float(eps), int(fine), int(coarse))
        self._rng = np.random.default_rng(seed)

    @property
    def max_history(self) -> int:
        """Most history frames deterministic mode keeps, ``max(0, floor(E_max))``."""
        t = self.table
        return max_history(t.budget, t.n_cameras, t.fine, t.coarse)

    def status(self, T: int) -> BatsStatus:
        self.table.ensure(T)
        return self.table.status[T]

    def select(self, T: int, rng: np.random.Generator | None = None) -> np.ndarray:
        """Kept history indices (0-based into the ``T`` history frames, ascending, int64)."""
        if T < 0:
            raise ValueError(f"T must be >= 0, got {T}")
        p = self.table.probabilities(T)
        if self.mode == "bernoulli":
            gen = self._rng if rng is None else rng
            return np.flatnonzero(gen.random(T) < p)  # P(T) = 1 > random(): the latest frame is always kept
        return deterministic_select(p, min(T, self.max_history))

    def tokens(self, T: int, kept: np.ndarray) -> int:
        """Visual tokens of a step that keeps ``kept`` of ``T`` history frames."""
        kept = np.asarray(kept)
        if kept.size and (kept.min() < 0 or kept.max() >= T or np.unique(kept).size != kept.size):
            raise ValueError(f"kept must be distinct indices in [0, {T}), got {kept}")
        t = self.table
        return visual_tokens(int(kept.size), t.n_cameras, t.fine, t.coarse)


def deterministic_select(p: np.ndarray, n: int) -> np.ndarray:
    """``n`` distinct indices spread by the weights ``p`` (non-decreasing), always the last one.

    Rule: with ``C`` the cumulative sum of ``p`` and ``S = C[-1]``, index ``m = 1 .. n`` takes the frame whose
    interval ``(C[t-1], C[t]]`` holds the quantile ``S m / n`` (``m = n`` is the latest frame); collisions are
    pushed apart; then the gaps between kept frames are sorted so they never grow toward the present (density
    non-decreasing with recency; the oldest and latest kept frames and the gap total stay as they were).
    """
    T = len(p)
    if n <= 0 or T == 0:
        return np.zeros(0, dtype=np.int64)
    if n >= T:
        return np.arange(T, dtype=np.int64)
    c = np.cumsum(p)
    q = c[-1] * (np.arange(1, n + 1) / n)
    idx = np.minimum(np.searchsorted(c, q, side="left"), T - 1)
    idx[-1] = T - 1
    # make unique: push forward, then pull back below the top (n <= T so both fit)
    idx = np.maximum(idx, np.maximum.accumulate(idx - np.arange(n)) + np.arange(n))
    idx = np.minimum(idx, T - n + np.arange(n))
    gaps = np.sort(np.diff(idx))[::-1]  # largest gaps oldest
    return (idx[0] + np.concatenate([[0], np.cumsum(gaps)])).astype(np.int64)
