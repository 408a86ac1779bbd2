"""Target-following metrics (TR, CR, the following test) against hand-computed values."""

from __future__ import annotations

import numpy as np
import pytest

from lab.metrics.following import collision_rate, following, in_band, tracking_rate


def test_band_edges_are_inclusive():
    d = np.array([0.99, 1.0, 2.0, 3.0, 3.01])
    assert in_band(d, 1.0, 3.0).tolist() == [False, True, True, True, False]
    with pytest.raises(ValueError):
        in_band(d, 3.0, 1.0)


def test_following_needs_band_and_view():
    d = np.array([2.0, 2.0, 0.5, 4.0, 1.5])
    seen = np.array([True, False, True, True, True])
    assert following(d, seen, 1.0, 3.0).tolist() == [True, False, False, False, True]
    with pytest.raises(ValueError):
        following(d, seen[:3], 1.0, 3.0)


def test_tracking_rate_hand_computed():
    assert tracking_rate(np.array([True, True, False, True])) == pytest.approx(0.75)
    assert tracking_rate(np.zeros(10, dtype=bool)) == 0.0  # lost from the start (or never moved, target left)
    assert tracking_rate(np.ones(7, dtype=bool)) == 1.0
    assert tracking_rate(np.array([], dtype=bool)) == 0.0


def test_collision_rate_counts_episodes_not_contacts():
    assert collision_rate(np.array([0, 2, 0, 1])) == pytest.approx(0.5)  # 2 of 4 episodes touched something
    assert collision_rate(np.array([0.0, 0.0])) == 0.0
    assert collision_rate(np.array([])) == 0.0
