"""Geodesic fields and the goal oracle on small hand-made grids."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.ndimage import distance_transform_edt

from lab.planning import GeodesicField, GoalOracle
from lab.types import OccupancyGrid


def _grid(occupied: np.ndarray, res: float = 0.1) -> OccupancyGrid:
    return OccupancyGrid(occupied, (0.0, 0.0), res)


def test_open_field_distances_are_octile():
    occ = np.zeros((21, 21), dtype=bool)
    grid = _grid(occ)
    field = GeodesicField(grid, ~occ, np.array([[10, 10]]))
    assert field.distance[10, 10] == pytest.approx(0.0, abs=1e-6)
    assert field.distance[10, 20] == pytest.approx(1.0, abs=1e-6)  # 10 straight cells
    assert field.distance[20, 20] == pytest.approx(10 * 0.1 * np.sqrt(2), abs=1e-6)  # 10 diagonal cells


def test_wall_forces_a_detour_and_path_follows_it():
    occ = np.zeros((30, 30), dtype=bool)
    occ[0:25, 15] = True  # wall with a gap at the top
    grid = _grid(occ)
    field = GeodesicField(grid, ~occ, np.array([[5, 25]]))
    straight = 2.0
    assert field.distance[5, 5] > straight + 2.5  # must go round the wall end (y >= 2.5 m)
    path = field.path(grid.to_world(np.array([5, 5])))
    cells = grid.to_cell(path)
    assert not occ[cells[:, 0], cells[:, 1]].any()
    assert path[:, 1].max() >= 2.5
    assert np.allclose(path[-1], grid.to_world(np.array([5, 25])))


def test_source_cost_offsets_the_field():
    occ = np.zeros((5, 5), dtype=bool)
    field = GeodesicField(_grid(occ), ~occ, np.array([[2, 2]]), np.array([0.7]))
    assert field.distance[2, 2] == pytest.approx(0.7, abs=1e-6)
    assert field.distance[2, 4] == pytest.approx(0.9, abs=1e-6)


def test_unreachable_is_inf():
    occ = np.zeros((10, 10), dtype=bool)
    occ[:, 5] = True
    field = GeodesicField(_grid(occ), ~occ, np.array([[5, 1]]))
    assert np.isinf(field.distance[5, 8])
    assert np.isinf(field.distance[0, 5])


def test_oracle_success_region_and_shortest_length():
    occ = np.zeros((40, 40), dtype=bool)
    occ[0, :] = occ[-1, :] = occ[:, 0] = occ[:, -1] = True
    grid = _grid(occ)
    clearance = distance_transform_edt(~occ) * grid.resolution
    goal = np.array([[20, 30]])
    oracle = GoalOracle(grid, clearance, 0.2, goal, np.zeros(1), success_radius=1.0)
    start = grid.to_world(np.array([20, 5]))
    assert oracle.distance(start) == pytest.approx(2.5, abs=1e-6)
    assert oracle.shortest_path_length(start) == pytest.approx(2.5, abs=1e-6)  # a point goal: to the point
    region = GoalOracle(grid, clearance, 0.2, goal, np.zeros(1), success_radius=1.0, spl_to_region=True)
    assert region.shortest_path_length(start) == pytest.approx(1.5, abs=1e-6)  # an object goal: to the region
    assert region.shortest_path_length(grid.to_world(np.array([20, 29]))) == 0.0
    assert oracle.in_goal(grid.to_world(np.array([20, 21])))
    assert not oracle.in_goal(start)
    assert oracle.at_goal(grid.to_world(np.array([20, 28])))
    path = oracle.path(start)
    assert oracle.at_goal(path[-1])


def test_aim_moves_only_the_experts_stop():
    occ = np.zeros((40, 40), dtype=bool)
    occ[0, :] = occ[-1, :] = occ[:, 0] = occ[:, -1] = True
    grid = _grid(occ)
    clearance = distance_transform_edt(~occ) * grid.resolution
    oracle = GoalOracle(grid, clearance, 0.2, np.array([[20, 30]]), np.zeros(1), success_radius=1.0)
    start = grid.to_world(np.array([20, 5]))
    end = np.linalg.norm(oracle.path(start)[-1] - grid.to_world(np.array([20, 30])))
    assert 0.55 < end <= 0.7  # the default margin: 0.3 m inside the 1 m radius (one cell into the region)
    oracle.aim(0.5)
    assert oracle.goal_radius == pytest.approx(0.5)
    end = np.linalg.norm(oracle.path(start)[-1] - grid.to_world(np.array([20, 30])))
    assert 0.35 < end <= 0.5
    probe = grid.to_world(np.array([20, 24]))  # 0.6 m from the goal: inside success, no longer the stop
    assert oracle.in_goal(probe) and not oracle.at_goal(probe)
    assert oracle.distance(start) == pytest.approx(2.5, abs=1e-6)
    oracle.aim(0.9)  # never deeper than half the radius
    assert oracle.goal_radius == pytest.approx(0.5)
