"""Navigation metrics against hand-computed values, including edge cases."""

from __future__ import annotations

import math

import numpy as np
import pytest

from lab.metrics.navigation import dtw, ndtw, path_length, resample, spl


def test_path_length():
    assert path_length(np.array([[0, 0], [3, 4], [3, 5]])) == pytest.approx(6.0)
    assert path_length(np.zeros((1, 2))) == 0.0


def test_spl_values_and_edge_cases():
    assert spl(True, 5.0, 10.0) == pytest.approx(0.5)
    assert spl(True, 5.0, 4.0) == pytest.approx(1.0)  # shorter than "shortest" (stopped early inside) caps at 1
    assert spl(False, 5.0, 5.0) == 0.0
    assert spl(True, 0.0, 0.0) == 1.0  # started inside the goal and never moved
    assert spl(True, 0.0, 2.0) == 0.0  # started inside, wandered: l / max(p, l) = 0


def test_dtw_hand_computed():
    r = np.array([[0.0, 0.0], [1.0, 0.0], [2.0, 0.0]])
    q = np.array([[0.0, 1.0], [1.0, 1.0], [2.0, 1.0]])
    assert dtw(r, q) == pytest.approx(3.0)  # parallel paths 1 m apart, one-to-one alignment
    assert dtw(r, r) == 0.0


def test_ndtw_identical_is_one_and_offset_decays():
    ref = np.array([[0.0, 0.0], [4.0, 0.0]])
    assert ndtw(ref, ref) == pytest.approx(1.0)
    off = ref + np.array([0.0, 1.0])
    # every resampled point is 1 m away: DTW = n * 1, so nDTW = exp(-1 / 3)
    assert ndtw(ref, off) == pytest.approx(math.exp(-1.0 / 3.0), rel=1e-6)


def test_ndtw_agent_never_moves():
    ref = np.array([[0.0, 0.0], [2.0, 0.0]])
    still = np.zeros((50, 2))
    r = resample(ref)
    expected = math.exp(-np.linalg.norm(r, axis=1).sum() / (len(r) * 3.0))
    assert ndtw(ref, still) == pytest.approx(expected, rel=1e-9)


def test_resample_spacing():
    pts = resample(np.array([[0.0, 0.0], [1.0, 0.0]]), 0.25)
    assert len(pts) == 5
    assert np.allclose(np.diff(pts[:, 0]), 0.25)
