"""The base of policy wrappers (Gymnasium's ``Wrapper`` idea): a policy around a policy.

A wrapper forwards the whole :class:`lab.protocols.Policy` contract to the policy inside and overrides what it
adds; anything else it is asked for is the inner policy's. The predicted-collision probe, the demonstration
recorder and the replay recorder are wrappers; the episode loop sees only a policy.
"""

from __future__ import annotations

from typing import Any

from lab.protocols import Policy
from lab.types import Observation, Rig, Waypoints


class PolicyWrapper(Policy):
    """Forwards every protocol method to ``policy``.

    Args:
        policy: the wrapped policy (None until set, for wrappers built before the policy is).
    """

    def __init__(self, policy: Any = None) -> None:
        self.policy = policy

    @property
    def concurrent(self) -> bool:  # type: ignore[override]  (the inner policy's)
        return bool(self.policy.concurrent)

    def reset(self, instruction: str, rig: Rig, oracle: Any = None) -> None:
        self.policy.reset(instruction, rig, oracle=oracle)

    def act(self, observation: Observation) -> Waypoints:
        return self.policy.act(observation)

    def episode_stats(self) -> dict[str, float]:
        return self.policy.episode_stats()

    def close(self) -> None:
        self.policy.close()

    def __getattr__(self, name: str) -> Any:  # what the protocol does not declare: the inner policy's
        return getattr(self.__dict__["policy"], name)
