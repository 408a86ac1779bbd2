"""Reference baselines: keep going straight, and random normalised plans."""

from __future__ import annotations

import numpy as np

from lab.policies.base import default_spacing
from lab.policies.config import ConstantVelocityPolicyConfig, RandomPolicyConfig
from lab.protocols import Policy
from lab.types import ALPHA_TASK, NUM_WAYPOINTS, VALID_DIMS, Family, Observation, Rig, Waypoints


class ConstantVelocityPolicy(Policy):
    """Waypoints evenly spaced straight ahead (optionally on an arc): what a blind model would repeat."""

    def __init__(self, cfg: ConstantVelocityPolicyConfig, family: Family, seed: int) -> None:
        self.family = family
        spacing = cfg.spacing or default_spacing(family)
        i = np.arange(1, NUM_WAYPOINTS + 1, dtype=float)
        yaw = i * np.radians(cfg.yaw_step_deg)
        # Integrate the arc so positions follow the yaw.
        heading = np.concatenate([[0.0], yaw[:-1]])
        x, y = np.cumsum(spacing * np.cos(heading)), np.cumsum(spacing * np.sin(heading))
        self._plan = np.stack([x, y, np.zeros_like(x), yaw], axis=1)

    def reset(self, instruction: str, rig: Rig, oracle=None) -> None:
        """Nothing to remember."""

    def act(self, observation: Observation) -> Waypoints:
        return Waypoints(self._plan, VALID_DIMS[self.family], observation.pose, observation.t)


class RandomPolicy(Policy):
    """Uniform normalised waypoints in ``[-1, 1]`` (x in ``[0, 1]`` when forward-only) times ``alpha_task``,
    sorted by x so each plan is a path, not a scatter."""

    def __init__(self, cfg: RandomPolicyConfig, family: Family, seed: int) -> None:
        self.family = family
        self.forward_only = cfg.forward_only
        self.seed = seed
        self.rng = np.random.default_rng(seed)

    def reset(self, instruction: str, rig: Rig, oracle=None) -> None:
        self.rng = np.random.default_rng(self.seed)

    def act(self, observation: Observation) -> Waypoints:
        u = self.rng.uniform(-1.0, 1.0, size=(NUM_WAYPOINTS, 4))
        if self.forward_only:
            u[:, 0] = np.abs(u[:, 0])
        u = u[np.argsort(u[:, 0])]
        return Waypoints(
            u * np.asarray(ALPHA_TASK[self.family]), VALID_DIMS[self.family], observation.pose, observation.t
        )
