"""Height maps and ceilings of every scene kind, and the obstacle_height query flying bodies make at 100 Hz."""

from __future__ import annotations

import numpy as np
import pytest

import scenes
from lab.types import OccupancyGrid
from scenes.empty.config import EmptySceneConfig
from scenes.indoor import IndoorScene
from scenes.indoor.config import IndoorSceneConfig
from scenes.world import DEFAULT_CEILING, PyBulletScene


@pytest.fixture(scope="module")
def indoor() -> IndoorScene:
    s = scenes.make(IndoorSceneConfig(), 0)
    yield s
    s.close()


def _brute_obstacle_height(scene: PyBulletScene, xy: np.ndarray, radius: float) -> float:
    """Max height over every cell whose square comes within ``radius`` of ``xy`` (the whole grid, no window)."""
    grid = scene.occupancy
    xs, ys = grid.cell_centres()
    h = grid.resolution / 2
    gx = np.maximum(np.abs(xs - xy[0]) - h, 0.0)
    gy = np.maximum(np.abs(ys - xy[1]) - h, 0.0)
    near = gx**2 + gy**2 <= radius**2
    return float(scene.height_map[near].max()) if near.any() else 0.0


def test_indoor_walls_furniture_and_floor(indoor: IndoorScene) -> None:
    cfg, hm, grid = indoor.cfg, indoor.height_map, indoor.occupancy
    assert indoor.ceiling == cfg.wall_height == 2.5
    assert hm.dtype == np.float32 and hm.shape == grid.occupied.shape
    assert np.array_equal(hm > 0, grid.occupied)  # every occupied cell has a height, every free one none
    for wall in indoor.layout.walls:
        iy, ix = grid.to_cell(np.array(wall.centre))
        assert hm[iy, ix] == pytest.approx(cfg.wall_height)
    for o in indoor.objects:
        iy, ix = grid.to_cell(np.array(o.position[:2]))
        assert hm[iy, ix] == pytest.approx(o.position[2] + o.half_extents[2], abs=1e-5), o.name
        assert 0.3 < hm[iy, ix] < cfg.wall_height
    free_floor = ~grid.occupied
    assert free_floor.mean() > 0.4 and hm[free_floor].max() == 0.0
    assert hm[0, 0] == cfg.wall_height  # outside the apartment: no way over the exterior walls


def test_indoor_obstacle_height(indoor: IndoorScene) -> None:
    o = indoor.objects[0]
    top = o.position[2] + o.half_extents[2]
    assert indoor.obstacle_height(np.array(o.position[:2]), 0.05) == pytest.approx(top, abs=1e-5)
    wall = indoor.layout.walls[0]
    assert indoor.obstacle_height(np.array(wall.centre), 0.2) == pytest.approx(indoor.cfg.wall_height)
    rng = np.random.default_rng(0)
    pt = indoor.sample_free_point(rng, 0.4)
    assert indoor.obstacle_height(pt, 0.3) == 0.0
    for _ in range(200):  # the windowed query agrees with a brute-force scan of the whole grid
        xy, r = rng.uniform(-5.5, 5.5, size=2), float(rng.uniform(0.0, 0.6))
        assert indoor.obstacle_height(xy, r) == _brute_obstacle_height(indoor, xy, r)


def test_empty_scene_is_flat() -> None:
    s = scenes.make(EmptySceneConfig(size=10.0), 0)
    try:
        assert s.ceiling == DEFAULT_CEILING and s.height_map.shape == s.occupancy.occupied.shape
        assert s.height_map.max() == 0.0 and s.obstacle_height(np.array([0.0, 0.0]), 2.0) == 0.0
    finally:
        s.close()


def test_base_default_is_occupied_at_the_ceiling_and_setter_checks_shape() -> None:
    s = PyBulletScene(0)
    try:
        occ = np.zeros((10, 10), dtype=bool)
        occ[2:4, 5:8] = True
        s.occupancy = OccupancyGrid(occ, (0.0, 0.0), 0.5)
        assert np.array_equal(s.height_map, occ * np.float32(DEFAULT_CEILING))
        assert s.obstacle_height(np.array([3.0, 1.5]), 0.0) == DEFAULT_CEILING  # cell (3, 6)
        assert s.obstacle_height(np.array([3.0, 2.6]), 0.5) == 0.0  # 0.6 m above the block's top edge
        assert s.obstacle_height(np.array([3.0, 2.4]), 0.5) == DEFAULT_CEILING
        assert s.obstacle_height(np.array([-9.0, -9.0]), 1.0) == 0.0  # outside the grid
        with pytest.raises(ValueError, match="shape"):
            s.height_map = np.zeros((3, 3))
        s.height_map = occ * 4.0
        assert s.height_map.dtype == np.float32 and s.obstacle_height(np.array([3.0, 1.5]), 0.1) == 4.0
    finally:
        s.close()
