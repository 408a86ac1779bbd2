"""Navigation metrics against hand-computed values, including edge cases.

References: SPL (Anderson et al. 2018, "On Evaluation of Embodied Navigation Agents"), nDTW (Ilharco et al.
2019, "General Evaluation for Instruction Conditioned Navigation using Dynamic Time Warping"), OS and NE as
VLN-CE reports them.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.ndimage import distance_transform_edt

from lab.metrics.navigation import (
    NDTW_THRESHOLD,
    dtw,
    navigation_error,
    ndtw,
    oracle_success,
    path_length,
    resample,
    spl,
)
from lab.planning import GoalOracle
from lab.types import OccupancyGrid


def test_path_length():
    assert path_length(np.array([[0, 0], [3, 4], [3, 5]])) == pytest.approx(6.0)
    assert path_length(np.zeros((1, 2))) == 0.0
    assert path_length(np.zeros((0, 2))) == 0.0


def test_spl_values_and_edge_cases():
    assert spl(True, 5.0, 10.0) == pytest.approx(0.5)  # S * l / max(p, l) = 5 / 10
    assert spl(True, 5.0, 4.0) == pytest.approx(1.0)  # stopped inside the radius before the goal: capped at 1
    assert spl(False, 5.0, 5.0) == 0.0
    assert spl(True, 0.0, 0.0) == 1.0  # zero-length shortest path, never moved: SPL = S
    assert spl(False, 0.0, 0.0) == 0.0
    assert spl(True, 0.0, 2.0) == 0.0  # started at the goal and wandered: l / max(p, l) = 0
    assert spl(False, 3.0, 0.0) == 0.0  # never moved, failed


def test_spl_over_episodes_is_the_mean_of_the_terms():
    # Anderson et al.'s example shape: SPL = 1/N sum S_i l_i / max(p_i, l_i)
    eps = [(True, 4.0, 5.0), (False, 3.0, 9.0), (True, 2.0, 2.0)]
    assert np.mean([spl(*e) for e in eps]) == pytest.approx((0.8 + 0.0 + 1.0) / 3)


def test_dtw_hand_computed():
    r = np.array([[0.0, 0.0], [1.0, 0.0], [2.0, 0.0]])
    q = np.array([[0.0, 1.0], [1.0, 1.0], [2.0, 1.0]])
    assert dtw(r, q) == pytest.approx(3.0)  # parallel paths 1 m apart, one-to-one alignment
    assert dtw(r, r) == 0.0
    # Warping: Q = (0, 2) against R = (0, 1, 2) on a line. Cost matrix |r - q| rows r: [0 2], [1 1], [2 0];
    # the cheapest monotone alignment (0-0, 1-0, 2-2) costs 0 + 1 + 0 = 1.
    line = lambda *xs: np.array([[x, 0.0] for x in xs])  # noqa: E731
    assert dtw(line(0, 1, 2), line(0, 2)) == pytest.approx(1.0)
    assert dtw(line(0, 1, 2), line(0, 0, 1, 2)) == pytest.approx(0.0)  # a repeated point aligns for free


def test_ndtw_formula_on_raw_points():
    line = lambda *xs: np.array([[x, 0.0] for x in xs])  # noqa: E731
    assert NDTW_THRESHOLD == 3.0  # d_th of Ilharco et al. for VLN
    # exp(-DTW / (|R| d_th)) = exp(-1 / (3 * 3))
    assert ndtw(line(0, 1, 2), line(0, 2), spacing=None) == pytest.approx(math.exp(-1.0 / 9.0))
    assert ndtw(line(0, 1, 2), line(0, 2), d_th=1.0, spacing=None) == pytest.approx(math.exp(-1.0 / 3.0))


def test_ndtw_identical_is_one_and_offset_decays():
    ref = np.array([[0.0, 0.0], [4.0, 0.0]])
    assert ndtw(ref, ref) == pytest.approx(1.0)
    off = ref + np.array([0.0, 1.0])
    # every resampled point is 1 m away: DTW = n * 1, so nDTW = exp(-1 / 3)
    assert ndtw(ref, off) == pytest.approx(math.exp(-1.0 / 3.0), rel=1e-6)


def test_ndtw_does_not_depend_on_logging_density():
    ref = np.array([[0.0, 0.0], [3.0, 0.0], [3.0, 2.0]])
    sparse = ref + np.array([0.0, 0.3])
    dense = np.vstack([np.linspace(sparse[0], sparse[1], 200), np.linspace(sparse[1], sparse[2], 150)])
    assert ndtw(ref, dense) == pytest.approx(ndtw(ref, sparse), abs=1e-6)


def test_ndtw_agent_never_moves():
    ref = np.array([[0.0, 0.0], [2.0, 0.0]])
    still = np.zeros((50, 2))
    r = resample(ref)
    expected = math.exp(-np.linalg.norm(r, axis=1).sum() / (len(r) * 3.0))
    assert ndtw(ref, still) == pytest.approx(expected, rel=1e-9)


def test_ndtw_zero_length_reference():
    # R is one point: every executed point aligns with it. Q runs 1 m in 0.2 m steps: DTW = 0+.2+.4+.6+.8+1 = 3
    ref = np.array([[0.0, 0.0], [0.0, 0.0]])
    q = np.array([[0.0, 0.0], [1.0, 0.0]])
    assert ndtw(ref, q) == pytest.approx(math.exp(-3.0 / (1 * 3.0)))
    assert ndtw(ref, ref) == pytest.approx(1.0)
    assert ndtw(np.zeros((0, 2)), q) == 0.0


def test_resample_spacing():
    pts = resample(np.array([[0.0, 0.0], [1.0, 0.0]]), 0.25)
    assert len(pts) == 5
    assert np.allclose(np.diff(pts[:, 0]), 0.25)


def test_oracle_success_hand_computed():
    assert oracle_success(np.array([5.0, 3.0, 0.9, 2.0]), 1.0) == 1.0  # passed within 1 m, then left
    assert oracle_success(np.array([5.0, 3.0, 2.0]), 1.0) == 0.0
    assert oracle_success(np.array([3.0, 1.0]), 1.0) == 1.0  # on the radius counts
    assert oracle_success(np.full(100, 4.0), 3.0) == 0.0  # never moved, 4 m away
    assert oracle_success(np.array([]), 3.0) == 0.0


def _walled_oracle() -> tuple[GoalOracle, OccupancyGrid]:
    """4 m x 4 m at 0.1 m, a wall along x = 2 m from y = 0 to 3 m; the goal at (3.05, 0.55)."""
    occ = np.zeros((40, 40), dtype=bool)
    occ[0:30, 20] = True
    grid = OccupancyGrid(occ, (0.0, 0.0), 0.1)
    clearance = distance_transform_edt(~occ) * grid.resolution
    goal = grid.to_cell(np.array([3.05, 0.55]))[None, :]
    return GoalOracle(grid, clearance, 0.0, goal, np.zeros(1), success_radius=3.0), grid


def test_navigation_error_is_geodesic_and_spl_length_goes_to_the_point():
    oracle, _ = _walled_oracle()
    final = np.array([1.05, 0.55])  # 2 m from the goal as the crow flies, but the wall is in the way
    ne = navigation_error(np.array([[0.55, 0.55], final]), oracle.distance)
    # Round the wall's top end on the 8-connected grid, cells (iy, ix): (5, 10) -> (30, 19) is 9 diagonal and
    # 16 straight steps; no corner cutting past the wall's end, so (30, 19) -> (30, 20) -> (30, 21) straight;
    # then (30, 21) -> (5, 30) the mirror of the first leg: 34 + 18 sqrt(2) cells of 0.1 m.
    assert ne == pytest.approx(0.1 * (34 + 18 * math.sqrt(2)), abs=1e-6)
    assert ne == pytest.approx(oracle.distance(final))
    assert navigation_error(np.array([[3.05, 0.55]]), oracle.distance) == pytest.approx(0.0, abs=1e-6)
    # SPL's l for a point goal is the distance to the point itself, not to the edge of the 3 m success region
    assert oracle.shortest_path_length(final) == pytest.approx(ne)
    euclid = lambda p: float(np.hypot(*(np.asarray(p) - (0.0, 0.0))))  # noqa: E731
    assert navigation_error(np.array([[1.0, 1.0], [3.0, 4.0]]), euclid) == pytest.approx(5.0)
    with pytest.raises(ValueError):
        navigation_error(np.zeros((0, 2)), euclid)
