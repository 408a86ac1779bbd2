"""A timed reference: world-frame ``(x, y, z, yaw)`` with its first two derivatives on a uniform time grid.

Every producer (toppra, the fallbacks, the standard test references of :mod:`lab.testing`) fills the same
arrays, so controllers, metrics and storage see one type. Sampling is linear interpolation on the grid and
holds the last sample after the end (a finished plan means: stay there, at rest).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from lab.types import ReferenceSample


@dataclass(frozen=True)
class TimedReference:
    """``q[k] = (x, y, z, yaw)`` [m, rad] at ``t0 + k * dt``; ``qd`` [m/s, rad/s], ``qdd`` [m/s^2, rad/s^2].

    ``t0`` is the absolute start time [s] (episode clock). ``status`` says how it was produced (``"toppra"``,
    ``"fallback:<reason>"``, ``"stop"``, ``"analytic"``) and ``flags`` lists what was repaired on the way in.
    ``qddd`` (jerk) is optional; zeros when absent.
    """

    t0: float
    dt: float
    q: np.ndarray
    qd: np.ndarray
    qdd: np.ndarray
    status: str = "toppra"
    flags: tuple[str, ...] = ()
    time_scale: float = 1.0  # >1 when the result was slowed down to honour the limits exactly
    qddd: np.ndarray | None = None
    meta: dict = field(default_factory=dict, compare=False)

    def __post_init__(self) -> None:
        n = len(self.q)
        if n < 1 or self.q.shape != (n, 4) or self.qd.shape != (n, 4) or self.qdd.shape != (n, 4):
            raise ValueError("TimedReference arrays must all have shape (K, 4) with K >= 1")
        if not self.dt > 0:
            raise ValueError(f"TimedReference.dt must be > 0, got {self.dt}")

    @property
    def duration(self) -> float:
        """Length [s] of the defined part."""
        return (len(self.q) - 1) * self.dt

    @property
    def t_end(self) -> float:
        return self.t0 + self.duration

    @property
    def times(self) -> np.ndarray:
        """Absolute sample times [s]."""
        return self.t0 + self.dt * np.arange(len(self.q))

    @property
    def is_fallback(self) -> bool:
        return self.status.startswith("fallback")

    def sample(self, t: float) -> ReferenceSample:
        """The reference at absolute time ``t`` [s]; before ``t0`` the first sample, after the end at rest."""
        u = (t - self.t0) / self.dt
        last = len(self.q) - 1
        if u >= last:
            q, qd, qdd, jerk = self.q[last], np.zeros(4), np.zeros(4), np.zeros(4)
        else:
            u = max(u, 0.0)
            k = int(u)
            w = u - k
            k1 = min(k + 1, last)
            q = (1 - w) * self.q[k] + w * self.q[k1]
            qd = (1 - w) * self.qd[k] + w * self.qd[k1]
            qdd = (1 - w) * self.qdd[k] + w * self.qdd[k1]
            jerk = self.qddd[k] if self.qddd is not None else np.zeros(4)
        return ReferenceSample(
            t=t,
            position=(float(q[0]), float(q[1]), float(q[2])),
            velocity=(float(qd[0]), float(qd[1]), float(qd[2])),
            acceleration=(float(qdd[0]), float(qdd[1]), float(qdd[2])),
            yaw=float(q[3]),
            yaw_rate=float(qd[3]),
            yaw_acc=float(qdd[3]),
            jerk=(float(jerk[0]), float(jerk[1]), float(jerk[2])),
        )

    def heading_frame_rates(self) -> tuple[np.ndarray, np.ndarray]:
        """Velocity and acceleration ``(K, 4)`` in the heading frame (forward, lateral, up, yaw), the frame
        :class:`lab.types.Limits` is expressed in."""
        c, s = np.cos(self.q[:, 3]), np.sin(self.q[:, 3])

        def rotate(v: np.ndarray) -> np.ndarray:
            return np.stack([c * v[:, 0] + s * v[:, 1], -s * v[:, 0] + c * v[:, 1], v[:, 2], v[:, 3]], axis=1)

        return rotate(self.qd), rotate(self.qdd)
