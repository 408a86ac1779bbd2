"""Wind acting on a multirotor: a constant mean wind, Ornstein-Uhlenbeck gusts, and linear drag.

The force on the body is ``F = -drag * (v - w(t))`` [N], world frame, with ``v`` the body's velocity and
``w = mean + gust`` the local wind [m/s]. Without drag the wind exerts no force (the rotor model has no
aerodynamics of its own). Gusts follow ``dg = -g / tau dt + std sqrt(2 / tau) dW`` per axis, sampled exactly
(``g_{k+1} = g_k e^{-h/tau} + std sqrt(1 - e^{-2h/tau}) n_k``), so their statistics do not depend on the step.
"""

from __future__ import annotations

import math

import numpy as np

from robots.uav.config import WindConfig

GUST_SALT = 0x57A9D  # mixed into the scene seed so gusts do not repeat any other seeded stream


class Wind:
    """The wind field of one episode (uniform in space), seeded from the scene.

    Args:
        cfg: Mean wind [m/s], gust standard deviation [m/s] and correlation time [s], drag [N s/m].
        seed: The scene's seed; ``reset`` restarts the same gust sequence.
    """

    def __init__(self, cfg: WindConfig, seed: int) -> None:
        self.cfg = cfg
        self.seed = seed
        self.mean = np.asarray(cfg.velocity, dtype=float)
        self.reset()

    def reset(self) -> None:
        """Restart the gusts from zero with the episode's own random stream."""
        self._rng = np.random.default_rng([GUST_SALT, self.seed])
        self.gust = np.zeros(3)  # [m/s]

    @property
    def active(self) -> bool:
        """False when the wind can exert no force at all (no drag), so callers may skip it."""
        return self.cfg.drag > 0.0

    def step(self, h: float) -> None:
        """Advance the gusts by ``h`` [s]."""
        if self.cfg.gust_std <= 0.0 or h <= 0.0:
            return
        decay = math.exp(-h / self.cfg.gust_tau)
        std = self.cfg.gust_std * math.sqrt(1.0 - decay * decay)
        self.gust = decay * self.gust + std * self._rng.standard_normal(3)

    def velocity(self) -> np.ndarray:
        """The wind now [m/s], world frame."""
        return self.mean + self.gust

    def force(self, body_velocity: np.ndarray) -> np.ndarray:
        """Drag force [N] on a body moving at ``body_velocity`` [m/s] (world frame) through the wind now."""
        return -self.cfg.drag * (np.asarray(body_velocity, dtype=float) - self.velocity())
