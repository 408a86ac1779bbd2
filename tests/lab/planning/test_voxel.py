"""3-D voxel free space, geodesic fields, path smoothing and the UAV goal oracle, on hand-made height maps."""

from __future__ import annotations

import itertools
import math
import time

import numpy as np
import pytest

import scenes
from lab.planning.voxel import VoxelField, VoxelGrid, segment_free, smooth_path
from lab.planning.voxel_oracle import VoxelGoalOracle
from lab.types import OccupancyGrid
from scenes.indoor.config import IndoorSceneConfig
from scenes.outdoor.config import OutdoorSceneConfig

RES = 0.5  # [m] fine grid


def _grid(hm: np.ndarray, ceiling: float = 12.0, **kw: float) -> VoxelGrid:
    occ = OccupancyGrid(hm > 0, (0.0, 0.0), RES)
    args = {"cell": 1.0, "z_step": 1.0, "radius": 0.3, "margin": 0.2, "min_altitude": 0.5} | kw
    return VoxelGrid(occ, hm.astype(np.float32), ceiling, **args)


def _length(path: np.ndarray) -> float:
    return float(np.linalg.norm(np.diff(path, axis=0), axis=1).sum())


def test_free_space_follows_heights_radius_ceiling_and_floor() -> None:
    hm = np.zeros((40, 40), dtype=np.float32)
    hm[10:20, 10:20] = 4.2  # a 5 m x 5 m block, x and y in [5, 10] m
    g = _grid(hm, ceiling=12.0, radius=0.3, margin=0.2)
    assert g.shape == (12, 20, 20) and g.factor == 2 and g.cell == 1.0
    assert np.allclose(g.z_centres, np.arange(12) + 0.5)
    col = g.free[:, 7, 7]  # over the block: free above 4.2 + 0.5, below 12 - 0.3
    assert np.array_equal(col, (g.z_centres > 4.7) & (g.z_centres <= 11.7))
    assert not g.free[0].any()  # under the minimum altitude
    assert g.free[1:12, 2, 2].all()  # open column: 1.5 m .. 11.5 m
    # Column (iy, ix) = (7, 10) is centred 0.5 m east of the block's face: within radius + margin = 0.5 m
    # (just), so blocked at low altitude; the next column east is free.
    assert not g.free[2, 7, 10] and g.free[2, 7, 11]
    assert g.column_height[7, 10] == pytest.approx(4.2) and g.column_height[7, 11] == 0.0
    assert g.is_free(np.array([[15.0, 15.0, 3.0], [7.5, 7.5, 3.0], [7.5, 7.5, 6.0], [-1.0, 0.0, 3.0]])).tolist() == [
        True,
        False,
        True,
        False,
    ]
    with pytest.raises(ValueError, match="multiple"):
        _grid(hm, cell=0.75)


def test_voxel_round_trip() -> None:
    g = _grid(np.zeros((20, 30), dtype=np.float32))
    cells = np.array([[0, 0, 0], [3, 9, 14], [11, 5, 2]])
    assert np.array_equal(g.to_voxel(g.to_world(cells)), cells)
    assert np.allclose(g.to_world(np.array([3, 9, 14])), [14.5, 9.5, 3.5])


def test_open_space_distances_are_near_euclidean() -> None:
    g = _grid(np.zeros((60, 60), dtype=np.float32), ceiling=30.0, min_altitude=0.0, margin=0.0)
    src = np.array([15, 15, 15])
    field = VoxelField(g, None, src[None], None)
    d = field.distance
    assert d[tuple(src)] == pytest.approx(0.0, abs=1e-6)
    assert d[15, 15, 25] == pytest.approx(10.0)  # along an axis
    assert d[15, 25, 25] == pytest.approx(10 * math.sqrt(2))  # face diagonal
    assert d[25, 25, 25] == pytest.approx(10 * math.sqrt(3))  # body diagonal
    cells = np.argwhere(g.free)
    cells = cells[np.linalg.norm(cells - src, axis=1) >= 8]
    ratio = d[tuple(cells.T)] / np.linalg.norm(cells - src, axis=1)
    assert ratio.min() >= 1 - 1e-9 and ratio.max() <= 1.13  # the 26-neighbourhood's worst case is 12.8 %
    assert ratio.mean() <= 1.085
    plane = cells[cells[:, 0] == 15]
    plane_ratio = d[tuple(plane.T)] / np.linalg.norm(plane - src, axis=1)
    assert plane_ratio.max() <= 1.083  # octile in a horizontal plane
    # Shortcutting brings a path back to the straight line.
    start = g.to_world(np.array([27, 3, 28]))
    path = field.path(start)
    smooth = smooth_path(path, g)
    assert np.allclose(smooth[0], start) and np.allclose(smooth[-1], path[-1]) and len(smooth) <= 3
    assert _length(smooth) == pytest.approx(float(np.linalg.norm(start - path[-1])), rel=1e-6)


def test_a_wall_forces_a_climb_or_a_detour() -> None:
    hm = np.zeros((40, 60), dtype=np.float32)
    hm[:, 28:32] = 8.0  # a wall 8 m high across the whole width, x in [14, 16] m
    g = _grid(hm, ceiling=15.0)
    goal, start = np.array([25.5, 10.5, 2.5]), np.array([4.5, 10.5, 2.5])
    field = VoxelField(g, None, g.to_voxel(goal)[None], None)
    path = field.path(start)
    assert path[:, 2].max() > 8.5  # over the wall top plus radius and margin
    assert g.is_free(path[1:]).all()
    # Blocked below 9.5 m over the columns centred 13.5 .. 16.5 m: the best line climbs 7 m over 9 m and back.
    lower = 2 * math.hypot(9.0, 7.0) + 3.0
    assert lower - 1e-6 <= field.distance_at(start) <= 1.1 * lower
    # A wall up to the ceiling with a gap at y in [16, 20] m: around it, never over.
    hm2 = hm.copy()
    hm2[:, 28:32] = 20.0
    hm2[32:, 28:32] = 0.0
    g2 = _grid(hm2, ceiling=15.0)
    field2 = VoxelField(g2, None, g2.to_voxel(goal)[None], None)
    path2 = field2.path(start)
    assert g2.is_free(path2[1:]).all() and path2[:, 1].max() >= 16.0
    crossing = path2[np.argmin(np.abs(path2[:, 0] - 15.0)), 1]
    assert 16.0 <= crossing <= 20.0
    for a, b in itertools.pairwise(path2[1:]):  # consecutive voxels: every move is a free one
        assert segment_free(g2, a, b)
    smooth = smooth_path(path2, g2)
    assert g2.is_free(smooth[1:]).all() and _length(smooth) < _length(path2)
    assert all(segment_free(g2, a, b) for a, b in itertools.pairwise(smooth[1:]))


def test_no_corner_cutting_between_diagonal_blocks() -> None:
    hm = np.zeros((20, 20), dtype=np.float32)
    g = _grid(hm, ceiling=3.0, margin=0.0, radius=0.2, min_altitude=0.0)
    free = g.free.copy()
    free[:, 4, 5] = False  # two blocked columns touching at a corner
    free[:, 5, 4] = False
    field = VoxelField(g, free, np.array([[1, 5, 5]]), None)
    # (4, 4) -> (5, 5) would squeeze between the two columns. Going round one of them, no move may touch a
    # blocked voxel's unit box either, so the detour is six straight moves.
    assert field.distance[1, 4, 4] == pytest.approx(6.0)
    assert VoxelField(g, None, np.array([[1, 5, 5]]), None).distance[1, 4, 4] == pytest.approx(math.sqrt(2))


def test_unreachable_is_inf() -> None:
    hm = np.zeros((40, 40), dtype=np.float32)
    hm[10:30, 10:30] = 30.0  # solid above the ceiling
    hm[16:24, 16:24] = 0.0  # a courtyard, closed to the sky by the ceiling
    g = _grid(hm, ceiling=10.0)
    field = VoxelField(g, None, np.array([[3, 10, 10]]), None)  # inside the courtyard
    assert field.reachable and np.isfinite(field.distance[3, 10, 10])
    assert np.isinf(field.distance[3, 2, 2]) and np.isinf(field.distance_at(np.array([2.5, 2.5, 3.5])))
    oracle = VoxelGoalOracle(g, np.array([10.0, 10.0, 3.5]), success_radius=1.0)
    assert oracle.reachable and np.isinf(oracle.distance(np.array([2.5, 2.5, 3.5])))
    buried = VoxelGoalOracle(g, np.array([6.0, 6.0, 3.0]), success_radius=1.0)  # inside the solid block
    assert not buried.reachable and np.isinf(buried.distance(np.array([2.5, 2.5, 3.5])))
    assert len(buried.path(np.array([2.5, 2.5, 3.5]))) == 1  # just the start


def test_goal_oracle_interface_and_a_goal_on_a_roof() -> None:
    hm = np.zeros((60, 60), dtype=np.float32)
    hm[20:40, 20:40] = 10.0  # a building 10 m square and 10 m high, x and y in [10, 20] m
    g = _grid(hm, ceiling=20.0)
    roof = np.array([15.0, 15.0, 10.0])  # on the roof itself: its voxel is blocked, those above are free
    oracle = VoxelGoalOracle(g, roof, success_radius=2.0)
    assert oracle.reachable and oracle.goal_radius == pytest.approx(1.7)
    start = np.array([2.5, 2.5, 1.5])
    d = oracle.distance(start)
    # Over the roof's edge (10.5 m up at x = y = 10 m, plus the margin): about 21.5 m as the crow flies.
    crow = np.linalg.norm([7.5, 7.5, 9.5]) + np.linalg.norm([5.0, 5.0, 1.5])
    assert crow < d < 1.13 * crow
    assert oracle.in_goal(np.array([15.5, 15.5, 11.5])) and not oracle.in_goal(start)
    path = oracle.path(start)
    assert np.allclose(path[0], start) and g.is_free(path[1:]).all()
    assert oracle.at_goal(path[-1]) and not any(oracle.at_goal(q) for q in path[:-1])
    assert oracle.shortest_path_length(start) == pytest.approx(d)  # SPL's l: to the goal point itself
    assert oracle.distance(np.array([15.0, 15.0])) <= 2.0  # a ground point: the best altitude above it
    # A goal in free space: the shortest path ends on it; a start at ground level snaps to the air above.
    free_goal = VoxelGoalOracle(g, np.array([45.0, 45.0, 5.0]), success_radius=1.5)
    sp = free_goal.shortest_path(np.array([3.0, 40.0, 0.0]))
    assert np.allclose(sp[-1], [45.0, 45.0, 5.0]) and sp[1, 2] >= 1.0
    assert free_goal.distance(np.array([3.0, 40.0, 0.0])) == pytest.approx(
        free_goal.distance(np.array([3.0, 40.0, 1.5])), abs=1.1
    )


def test_moving_average_smoothing_keeps_ends() -> None:
    pts = np.array([[0, 0, 1], [1, 1, 1], [2, 0, 1], [3, 1, 1], [4, 0, 1]], dtype=float)
    out = smooth_path(pts, window=3)
    assert out.shape == pts.shape and np.allclose(out[[0, -1]], pts[[0, -1]])
    assert np.allclose(out[2], [2, 2 / 3, 1]) and _length(out) < _length(pts)


def test_performance_on_the_scenes_is_printed() -> None:
    for cfg, kw in (
        (OutdoorSceneConfig(), {"cell": 1.0, "z_step": 1.0, "radius": 0.3, "margin": 0.5}),
        (IndoorSceneConfig(), {"cell": 0.2, "z_step": 0.2, "radius": 0.2, "margin": 0.1}),
    ):
        scene = scenes.make(cfg, 0)
        try:
            goal = np.array([*scene.sample_free_point(np.random.default_rng(1), 0.6), 1.5])
            t0 = time.perf_counter()
            grid = VoxelGrid.from_scene(scene, **kw)
            oracle = VoxelGoalOracle(grid, goal, success_radius=1.0)
            dt = time.perf_counter() - t0
            start = np.array([*scene.sample_free_point(np.random.default_rng(2), 0.6), 1.5])
            path = oracle.path(start)
            assert oracle.reachable and np.isfinite(oracle.distance(start)) and grid.is_free(path[1:]).all()
            print(f"voxel {cfg.type} {grid.shape}: build + solve {dt:.3f} s, {grid.free.mean():.0%} free")
        finally:
            scene.close()


def test_source_costs_offset_the_field_and_duplicates_keep_the_cheapest() -> None:
    g = _grid(np.zeros((40, 40), dtype=np.float32), ceiling=5.0)
    src = np.array([[2, 5, 5], [2, 5, 5], [2, 5, 15], [-1, 0, 0]])  # a repeat and one outside the grid
    field = VoxelField(g, None, src, np.array([3.0, 1.0, 0.5, 0.0]))
    assert field.distance[2, 5, 5] == pytest.approx(1.0) and field.distance[2, 5, 15] == pytest.approx(0.5)
    assert field.distance[2, 5, 10] == pytest.approx(5.5)  # 5 m from the cheaper-by-0.5 source
    assert np.array_equal(field.path_cells(g.to_world(np.array([2, 5, 7])))[-1], [2, 5, 5])
