"""Baseline policies: shapes, scales, determinism."""

from __future__ import annotations

import numpy as np
import pytest

from lab import policies
from lab.policies.config import ConstantVelocityPolicyConfig, RandomPolicyConfig
from lab.protocols import Oracle
from lab.types import ALPHA_TASK, Camera, Family, Observation, Pose, Rig

RIG = Rig((Camera(),))


def _obs(t: float = 0.0) -> Observation:
    return Observation(t, (), "go", RIG, Pose(1.0, 2.0, 0.0, 0.5), Family.INDOOR)


def test_constant_velocity_spacing_is_the_atomic_step():
    pol = policies.make(ConstantVelocityPolicyConfig(), Family.INDOOR, 0)
    pol.reset("go", RIG)
    wp = pol.act(_obs())
    assert np.allclose(wp.points[:, 0], 0.125 * np.arange(1, 9))
    assert np.allclose(wp.points[:, 1:], 0.0)
    assert wp.origin == _obs().pose


def test_random_is_seeded_scaled_and_sorted():
    a = policies.make(RandomPolicyConfig(), Family.UAV, 7)
    b = policies.make(RandomPolicyConfig(), Family.UAV, 7)
    a.reset("go", RIG)
    b.reset("go", RIG)
    pa, pb = a.act(_obs()).points, b.act(_obs()).points
    assert np.array_equal(pa, pb)
    assert np.all(np.abs(pa) <= np.asarray(ALPHA_TASK[Family.UAV]) + 1e-12)
    assert np.all(pa[:, 0] >= 0) and np.all(np.diff(pa[:, 0]) >= 0)
    c = policies.make(RandomPolicyConfig(), Family.UAV, 8)
    c.reset("go", RIG)
    assert not np.array_equal(pa, c.act(_obs()).points)


def test_expert_needs_an_oracle():
    from lab.policies.base import PolicyError
    from lab.policies.config import ExpertPolicyConfig

    pol = policies.make(ExpertPolicyConfig(), Family.INDOOR, 0)
    with pytest.raises(PolicyError):
        pol.reset("go", RIG, oracle=None)


def test_expert_stop_margin_aims_the_oracle_and_none_keeps_the_tasks():
    from scipy.ndimage import distance_transform_edt

    from lab.planning import GoalOracle
    from lab.policies.base import PolicyError
    from lab.policies.config import ExpertPolicyConfig
    from lab.types import OccupancyGrid

    occ = np.zeros((40, 40), dtype=bool)
    grid = OccupancyGrid(occ, (0.0, 0.0), 0.1)
    clearance = distance_transform_edt(~occ) * 0.1

    def oracle():
        return GoalOracle(grid, clearance, 0.2, np.array([[20, 30]]), np.zeros(1), success_radius=1.0)

    task_default = oracle()
    policies.make(ExpertPolicyConfig(), Family.INDOOR, 0).reset("go", RIG, oracle=task_default)
    assert task_default.goal_radius == pytest.approx(0.7)
    deeper = oracle()
    policies.make(ExpertPolicyConfig(stop_margin=0.45), Family.INDOOR, 0).reset("go", RIG, oracle=deeper)
    assert deeper.goal_radius == pytest.approx(0.55)

    class NoAim(Oracle):
        def distance(self, xy):
            return 0.0

    with pytest.raises(PolicyError, match="stop_margin"):
        policies.make(ExpertPolicyConfig(stop_margin=0.45), Family.INDOOR, 0).reset("go", RIG, oracle=NoAim())
