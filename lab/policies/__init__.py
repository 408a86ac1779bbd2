"""Policies: observation in, 8 waypoints in the body frame out. Registry keyed by the config's ``type``."""

from __future__ import annotations

from typing import Any

from lab.protocols import Policy
from lab.registry import Registry
from lab.types import Family

POLICIES: Registry[Any] = Registry("policy")
POLICIES.register_lazy("expert", "lab.policies.expert:ExpertPolicy")
POLICIES.register_lazy("constant_velocity", "lab.policies.baselines:ConstantVelocityPolicy")
POLICIES.register_lazy("random", "lab.policies.baselines:RandomPolicy")
POLICIES.register_lazy("navfom", "lab.navfom.policy:NavFoMPolicy")
POLICIES.register_lazy("remote", "lab.policies.remote:RemotePolicy")
POLICIES.register_lazy("replay", "lab.policies.replay:ReplayPolicy")


def make(cfg: Any, family: Family, seed: int) -> Policy:
    """Build the policy of config section ``cfg`` for a body of ``family``, seeded with ``seed``."""
    return POLICIES.get(cfg.type)(cfg, family, seed)
