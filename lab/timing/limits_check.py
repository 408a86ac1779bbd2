"""Measuring a reference against the limits, sampling a speed profile, and slowing it down when it overshoots.

Every producer in :mod:`lab.timing` ends here: what is returned is checked on the very arrays returned, never
on the solver's view of them.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, replace
from typing import NamedTuple

import numpy as np

from lab.timing.path import GeometricPath
from lab.timing.reference import TimedReference
from lab.types import Limits

TOL = 1e-9  # relative slack on a limit that counts as within it (floating point only)
MAX_SAMPLES = 20_000  # a reference longer than this many samples gets a coarser dt (tiny limits, long paths)
MAX_ITER = 8  # time-scaling rounds; one normally suffices, the rest absorb resampling at new instants
START_KEPT = 0.99  # a start speed cut below this fraction of the robot's own is flagged "start_velocity_clipped"


class Ratios(NamedTuple):
    """Worst ``|value| / limit`` over samples and dims; 1.0 means exactly at a limit, NaN counts as inf."""

    velocity: float
    acceleration: float

    @property
    def within(self) -> bool:
        return self.velocity <= 1.0 + TOL and self.acceleration <= 1.0 + TOL


def limit_ratio(ref: TimedReference, limits: Limits) -> Ratios:
    """Worst heading-frame velocity and acceleration ratios of ``ref`` to ``limits`` (see :class:`Ratios`)."""
    v, a = ref.heading_frame_rates()
    with np.errstate(invalid="ignore"):
        rv = float(np.max(np.abs(v) / limits.velocity_vector()))
        ra = float(np.max(np.abs(a) / limits.acceleration_vector()))
    return Ratios(rv if math.isfinite(rv) else math.inf, ra if math.isfinite(ra) else math.inf)


@dataclass(frozen=True)
class SpeedProfile:
    """Path speed ``sd`` [m/s of s] on grid ``s`` [m] with constant ``sdd`` per stage (toppra's
    ``ParametrizeConstAccel`` model), evaluated in closed form and vectorised."""

    s: np.ndarray  # (N+1,) [m]
    sd: np.ndarray  # (N+1,) [m/s]
    ts: np.ndarray  # (N+1,) [s] time at each grid point
    u: np.ndarray  # (N,) [m/s^2] sdd on each stage

    @classmethod
    def from_grid(cls, s: np.ndarray, sd: np.ndarray) -> SpeedProfile | None:
        """The profile of ``sd`` on ``s``, or None when its times are not finite (a stage at zero speed)."""
        sd = np.maximum(np.asarray(sd, dtype=float), 0.0)
        ds = np.diff(s)
        with np.errstate(divide="ignore", invalid="ignore"):
            dt = 2.0 * ds / (sd[:-1] + sd[1:])
        if not (np.isfinite(dt).all() and np.isfinite(sd).all()):
            return None
        u = (sd[1:] ** 2 - sd[:-1] ** 2) / (2.0 * ds)
        return cls(np.asarray(s, dtype=float), sd, np.concatenate([[0.0], np.cumsum(dt)]), u)

    @property
    def duration(self) -> float:
        return float(self.ts[-1])

    def evaluate(self, t: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``(s, sd, sdd)`` at times ``t`` [s] in ``[0, duration]``."""
        i = np.clip(np.searchsorted(self.ts, t, side="right") - 1, 0, len(self.u) - 1)
        h = t - self.ts[i]
        u = self.u[i]
        sd = np.maximum(self.sd[i] + u * h, 0.0)
        s = np.clip(self.s[i] + self.sd[i] * h + 0.5 * u * h**2, self.s[0], self.s[-1])
        return s, sd, u


def time_grid(duration: float, dt: float) -> tuple[np.ndarray, float]:
    """Uniform sample times [s] from 0 through ``duration`` (the last one at ``duration`` exactly) and the step.

    ``dt`` grows when more than :data:`MAX_SAMPLES` would be needed.
    """
    dt = max(dt, duration / (MAX_SAMPLES - 1))
    n = math.ceil(duration / dt - 1e-9) + 1
    return np.minimum(np.arange(n) * dt, duration), dt


def sample_profile(
    path: GeometricPath, profile: SpeedProfile, t0: float, dt: float, k: float, status: str, flags: tuple[str, ...]
) -> TimedReference:
    """Sample ``q(t / k)`` of ``path`` timed by ``profile``, slowed by ``k >= 1``: ``qd / k``, ``qdd / k^2``."""
    t, dt = time_grid(profile.duration * k, dt)
    s, sd, sdd = profile.evaluate(t / k)
    d1, d2 = path(s, 1), path(s, 2)
    qd = d1 * (sd / k)[:, None]
    qdd = (d1 * sdd[:, None] + d2 * (sd**2)[:, None]) / k**2
    return TimedReference(t0, dt, path(s), qd, qdd, status=status, flags=flags, time_scale=k)


def fit_to_limits(build: Callable[[float], TimedReference], limits: Limits) -> TimedReference | None:
    """Build with ``k = 1``, measure, and slow down uniformly until the sampled arrays are within the limits.

    ``k`` grows by ``max(ratio_v, sqrt(ratio_a))``: velocity scales with ``1/k``, acceleration with ``1/k^2``.
    Returns None when the arrays are not finite; after :data:`MAX_ITER` rounds the last one, flagged
    ``"limits_exceeded"``.
    """
    k = 1.0
    first: Ratios | None = None
    for i in range(MAX_ITER):
        ref = build(k)
        if not (np.isfinite(ref.q).all() and np.isfinite(ref.qd).all() and np.isfinite(ref.qdd).all()):
            return None
        r = limit_ratio(ref, limits)
        first = first or r
        if r.within:
            break
        # Resampled at new instants the arrays can show a peak the old samples missed (coarse dt, sharp bends):
        # a slack growing 4x per round bounds the number of rounds.
        k *= max(r.velocity, math.sqrt(r.acceleration), 1.0) * (1.0 + 1e-4 * 4**i)
    else:
        ref = replace(ref, flags=(*ref.flags, "limits_exceeded"))
    ref.meta.update(ratios_unscaled=tuple(first), ratios=tuple(r))
    return ref
