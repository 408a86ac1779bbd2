"""Target-following metrics of active visual tracking (EVT-Bench, as used by NavFoM): TR, SR, CR.

Definitions:
  * following: at one step, the target is within the following-distance band ``[d_min, d_max]`` [m] of the
    agent and in its camera view.
  * TR, tracking rate: the fraction of the episode's steps at which the agent is following.
  * SR: 1 when the agent is following at the end of the episode (and the episode ran to its end).
  * CR, collision rate: the fraction of episodes in which the agent touched anything (scene or people); per
    episode that is the 0/1 flag ``collided``, whose mean over episodes is CR.
"""

from __future__ import annotations

import numpy as np


def in_band(distance: np.ndarray | float, d_min: float, d_max: float) -> np.ndarray:
    """True where a distance [m] lies within the following band ``[d_min, d_max]`` [m] (ends included)."""
    if not 0.0 <= d_min <= d_max:
        raise ValueError(f"need 0 <= d_min <= d_max, got {d_min}, {d_max}")
    d = np.asarray(distance, dtype=float)
    return (d >= d_min) & (d <= d_max)


def following(distance: np.ndarray, visible: np.ndarray, d_min: float, d_max: float) -> np.ndarray:
    """Per step: in the band and in view. ``distance`` [m] and ``visible`` have one entry per step."""
    d, v = np.asarray(distance, dtype=float), np.asarray(visible, dtype=bool)
    if d.shape != v.shape:
        raise ValueError(f"distance and visible differ in shape: {d.shape} vs {v.shape}")
    return in_band(d, d_min, d_max) & v


def tracking_rate(follow: np.ndarray) -> float:
    """TR: the fraction of steps at which the agent was following (0.0 for an empty episode)."""
    f = np.asarray(follow, dtype=bool).reshape(-1)
    return float(f.mean()) if len(f) else 0.0


def collision_rate(collided: np.ndarray) -> float:
    """CR: the fraction of episodes with a collision, from one 0/1 flag (or contact count) per episode."""
    c = np.asarray(collided, dtype=float).reshape(-1)
    return float((c > 0).mean()) if len(c) else 0.0
