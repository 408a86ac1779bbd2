"""Policies: observation in, 8 waypoints in the body frame out. Registry keyed by the config's ``type``.

A policy is a module with its class, its section (``lab/policies/config.py`` or beside the class) and one
``POLICIES.add`` line below.
"""

from __future__ import annotations

from typing import Any

from lab.protocols import Policy
from lab.registry import Registry
from lab.types import Family

POLICIES: Registry[Any] = Registry("policy", default="expert")
POLICIES.add("expert", config="lab.policies.config:ExpertPolicyConfig", factory="lab.policies.expert:ExpertPolicy")
POLICIES.add(
    "constant_velocity",
    config="lab.policies.config:ConstantVelocityPolicyConfig",
    factory="lab.policies.baselines:ConstantVelocityPolicy",
)
POLICIES.add("random", config="lab.policies.config:RandomPolicyConfig", factory="lab.policies.baselines:RandomPolicy")
POLICIES.add("navfom", config="lab.navfom.policy_config:NavFoMPolicyConfig", factory="lab.navfom.policy:NavFoMPolicy")
POLICIES.add("remote", config="lab.policies.config:RemotePolicyConfig", factory="lab.policies.remote:RemotePolicy")
POLICIES.add("replay", config="lab.policies.config:ReplayPolicyConfig", factory="lab.policies.replay:ReplayPolicy")


def make(cfg: Any, family: Family, seed: int) -> Policy:
    """Build the policy of config section ``cfg`` for a body of ``family``, seeded with ``seed``."""
    return POLICIES.get(cfg.type)(cfg, family, seed)
