"""The procedurally generated city district: determinism, street grid, objects, heights, queries, rendering."""

from __future__ import annotations

import math
import time

import numpy as np
import pybullet as p
import pytest

import scenes
from lab.protocols import Scene
from lab.types import Camera, Pose, Rig
from scenes.outdoor import OutdoorScene
from scenes.outdoor.config import OutdoorSceneConfig
from scenes.outdoor.plan import SETBACK, SIDEWALK
from scenes.outdoor.query import parse
from scenes.outdoor.raster import MARGIN

CFG = OutdoorSceneConfig()
LANDMARK_LABELS = {"red tower", "white dome", "blue water tower", "yellow crane"}


@pytest.fixture(scope="module")
def scene() -> OutdoorScene:
    s = scenes.make(CFG, 0)
    yield s
    s.close()


def _built(cfg: OutdoorSceneConfig, seed: int):
    s = scenes.make(cfg, seed)
    try:
        return s.objects, s.rooms, s.occupancy.occupied.copy(), s.height_map.copy()
    finally:
        s.close()


def _buildings(scene: OutdoorScene):
    return [o for o in scene.objects if o.category == "building"]


# ------------------------------------------------------------------------------------------ determinism


def test_same_seed_gives_identical_district() -> None:
    a, b = _built(CFG, 7), _built(CFG, 7)
    assert a[0] == b[0] and len(a[0]) >= 40  # names, categories, colours, poses, extents, body ids
    assert a[1] == b[1]
    assert np.array_equal(a[2], b[2]) and np.array_equal(a[3], b[3])


def test_config_seed_overrides_episode_seed() -> None:
    a, b = _built(OutdoorSceneConfig(seed=5), 1), _built(CFG, 5)
    assert a[0] == b[0] and np.array_equal(a[3], b[3])


def test_different_seeds_differ() -> None:
    a, b = _built(CFG, 0), _built(CFG, 1)
    assert a[0] != b[0] and a[1] != b[1]
    assert np.count_nonzero(a[2] != b[2]) > 1000  # cells of 0.5 m
    assert np.count_nonzero(a[3] != b[3]) > 1000


def test_registered_and_conforms(scene: OutdoorScene) -> None:
    assert scenes.SCENES.get("outdoor") is OutdoorScene
    assert isinstance(scene, Scene)
    assert scene.occupancy.occupied.shape == (200, 200) and scene.occupancy.origin == (-50.0, -50.0)
    assert scene.height_map.shape == (200, 200) and scene.height_map.dtype == np.float32
    assert scene.ceiling == CFG.ceiling
    assert p.getNumBodies(physicsClientId=scene.client) <= 30  # merged compounds keep rendering cheap


def test_blocks_too_small_for_the_streets_are_refused() -> None:
    with pytest.raises(ValueError, match="blocks"):
        OutdoorScene(OutdoorSceneConfig(blocks=8), 0)


# ------------------------------------------------------------------------------------------ layout


def test_block_grid_kinds_and_names(scene: OutdoorScene) -> None:
    assert len(scene.rooms) == CFG.blocks**2
    assert len({a.name for a in scene.rooms}) == len(scene.rooms)
    kinds = [a.kind for a in scene.rooms]
    assert kinds.count("plaza") == CFG.landmarks and kinds.count("park") == 1
    pitch = CFG.size / CFG.blocks
    for a in scene.rooms:
        x0, y0, x1, y1 = a.bounds
        assert x1 - x0 == pytest.approx(pitch - CFG.street_width) and y1 - y0 == pytest.approx(x1 - x0)
        c, r = (int(v) for v in a.name.split()[1].split("-"))
        assert a.centre == pytest.approx((-50 + (c - 0.5) * pitch, -50 + (r - 0.5) * pitch))
    assert scene.area_at(np.array([0.0, 0.0])) is None  # a crossing
    assert scene.area_at(np.array(scene.rooms[5].centre)) is scene.rooms[5]


def test_streets_are_free_and_flat(scene: OutdoorScene) -> None:
    grid, streets = scene.occupancy, scene.streets
    side = CFG.size / CFG.blocks - CFG.street_width
    assert streets.mean() == pytest.approx(1 - (CFG.blocks * side / CFG.size) ** 2, abs=0.01)
    assert scene.height_map[streets].max() == 0.0  # nothing stands on or overhangs a street
    # Beyond the occupancy margin of the kerbside trees, every street cell is free.
    kerbside = np.zeros_like(streets)
    xs, ys = grid.cell_centres()
    for a in scene.rooms:
        x0, y0, x1, y1 = a.bounds
        d = MARGIN + grid.resolution
        kerbside |= (xs > x0 - d) & (xs < x1 + d) & (ys > y0 - d) & (ys < y1 + d)
    assert not grid.occupied[streets & ~kerbside].any()
    assert (streets & ~kerbside).sum() > 0.8 * streets.sum()
    # The centre lines of the streets (x or y at a multiple of the pitch) are open for their whole length.
    for k in range(CFG.blocks + 1):
        v = -50 + k * CFG.size / CFG.blocks + (0.25 if k == 0 else -0.25 if k == CFG.blocks else 0.0)
        line = np.stack([np.full(199, v), np.linspace(-49.7, 49.7, 199)], axis=1)
        assert scene.clearance(line).min() >= 2.5 and scene.clearance(line[:, ::-1]).min() >= 2.5


def test_objects_stand_where_they_belong(scene: OutdoorScene) -> None:
    areas = {a.name: a for a in scene.rooms}
    for o in scene.objects:
        a = areas[o.room]
        x0, y0, x1, y1 = a.bounds
        hx, hy = (o.half_extents[1], o.half_extents[0]) if abs(math.sin(o.yaw)) > 0.5 else o.half_extents[:2]
        x, y = o.position[:2]
        inset = {"building": SIDEWALK + SETBACK, "tree": 0.0}.get(o.category, SIDEWALK - 0.6)
        assert x0 + inset - 1e-6 <= x - hx and x + hx <= x1 - inset + 1e-6, o
        assert y0 + inset - 1e-6 <= y - hy and y + hy <= y1 - inset + 1e-6, o
        assert o.position[2] == pytest.approx(o.half_extents[2])  # bounding-box centre, standing on z = 0
        kind = {"building": "block", "tree": a.kind}.get(o.category, "plaza")
        assert a.kind == kind, o


def test_buildings_trees_and_landmarks(scene: OutdoorScene) -> None:
    lo, hi = CFG.building_height
    by_block: dict[str, int] = {}
    for o in _buildings(scene):
        assert lo - 1e-6 <= 2 * o.half_extents[2] <= hi + 1e-6
        assert min(o.half_extents[:2]) >= 1.5 - 1e-6  # at least 3 m a side
        by_block[o.room] = by_block.get(o.room, 0) + 1
    assert set(by_block) == {a.name for a in scene.rooms if a.kind == "block"}
    assert all(1 <= n <= 4 for n in by_block.values()) and max(by_block.values()) >= 2
    trees = [o for o in scene.objects if o.category == "tree"]
    assert len(trees) == CFG.trees and {o.color for o in trees} == {"green"}
    landmarks = [o for o in scene.objects if o.category not in ("building", "tree")]
    assert {o.label for o in landmarks} == LANDMARK_LABELS
    tower = next(o for o in landmarks if o.category == "tower")
    assert 35.0 <= 2 * tower.half_extents[2] <= 40.0 and max(tower.half_extents[:2]) <= 2.5
    assert len({o.name for o in scene.objects}) == len(scene.objects)


def test_more_landmarks_than_plazas_keep_distinct_labels() -> None:
    s = OutdoorScene(OutdoorSceneConfig(blocks=2, street_width=10.0, landmarks=10, trees=5), 3)
    try:
        landmarks = [o for o in s.objects if o.category not in ("building", "tree")]
        assert len(landmarks) == 10 and len({o.label for o in landmarks}) == 10
        assert {a.kind for a in s.rooms} == {"plaza"}
    finally:
        s.close()


# ------------------------------------------------------------------------------------------ heights


def test_height_map_holds_the_tops(scene: OutdoorScene) -> None:
    hm, grid = scene.height_map, scene.occupancy
    assert 35.0 <= hm.max() <= 40.0  # the red tower
    tops = [o.position[2] + o.half_extents[2] for o in scene.objects]
    assert hm.max() == pytest.approx(max(tops), abs=1e-4)
    for o in _buildings(scene):
        iy, ix = grid.to_cell(np.array(o.position[:2]))
        assert hm[iy, ix] == pytest.approx(2 * o.half_extents[2], abs=1e-4)
    assert not (hm > 0)[~grid.occupied].any()  # everything tall is inside the (grown) occupancy


def test_obstacle_height_next_to_a_building(scene: OutdoorScene) -> None:
    o = max(_buildings(scene), key=lambda b: b.half_extents[2])
    face = np.array([o.position[0] + o.half_extents[0] + 0.3, o.position[1]])  # 0.3 m east of its east face
    assert scene.obstacle_height(face, 0.6) == pytest.approx(2 * o.half_extents[2], abs=1e-4)
    assert scene.obstacle_height(face, 0.1) < 2 * o.half_extents[2]
    assert scene.obstacle_height(np.array([0.0, 0.0]), 3.0) == 0.0  # a crossing
    assert scene.obstacle_height(np.array([500.0, 0.0]), 3.0) == 0.0  # far outside the district


# ------------------------------------------------------------------------------------------ queries


def test_every_object_is_found_by_its_label(scene: OutdoorScene) -> None:
    for o in scene.objects:
        assert o in scene.find_objects(o.label)
    for label in LANDMARK_LABELS:
        (hit,) = scene.find_objects(label)
        assert hit.label == label
        assert scene.find_objects(f"the {label.upper()}s") == [hit]


def test_queries_with_categories_sizes_and_synonyms(scene: OutdoorScene) -> None:
    buildings = _buildings(scene)
    assert [o.label for o in scene.find_objects("tower")] == ["red tower"]  # not the water tower
    assert [o.label for o in scene.find_objects("water tank")] == ["blue water tower"]
    assert [o.label for o in scene.find_objects("dome")] == ["white dome"]
    assert len(scene.find_objects("trees")) == CFG.trees
    assert scene.find_objects("buildings") == buildings
    lo, hi = CFG.building_height
    tall = scene.find_objects("tall building")
    assert tall and tall == [o for o in buildings if 2 * o.half_extents[2] >= hi - (hi - lo) / 3]
    assert scene.find_objects("skyscrapers") == tall and scene.find_objects("high-rise") == tall
    short = scene.find_objects("low buildings")
    assert short and all(2 * o.half_extents[2] <= lo + (hi - lo) / 3 for o in short)
    assert scene.find_objects("tallest building") == [max(buildings, key=lambda o: o.half_extents[2])]
    assert {o.label for o in scene.find_objects("landmarks")} == LANDMARK_LABELS
    red = scene.find_objects("red")
    assert red and {o.color for o in red} == {"red"}
    assert scene.find_objects("purple unicorn") == [] and scene.find_objects("") == []
    assert parse("the tall grey buildings") == ("grey", "tall", "building", ())


# ------------------------------------------------------------------------------------------ sampling


def test_sampled_points_are_on_open_ground(scene: OutdoorScene) -> None:
    rng = np.random.default_rng(0)
    kinds = set()
    for _ in range(100):
        pt = scene.sample_free_point(rng, 1.0)
        assert scene.is_free(pt, 1.0) and scene.obstacle_height(pt, 1.0) == 0.0
        area = scene.area_at(pt)
        kinds.add("street" if area is None else area.kind)
        assert area is None or area.kind != "block"
    assert "street" in kinds
    with pytest.raises(ValueError):
        scene.sample_free_point(rng, 30.0)


# ------------------------------------------------------------------------------------------ rendering, contacts


def test_render_depth_matches_the_distance_to_a_building(scene: OutdoorScene) -> None:
    areas = {a.name: a for a in scene.rooms}
    cam = Camera(height=0.5, pitch=0.0, width=128, height_px=128, far=80.0)
    checked = 0
    for o in sorted(_buildings(scene), key=lambda b: -b.half_extents[2]):
        x_face = o.position[0] + o.half_extents[0]
        eye_x = areas[o.room].bounds[2] + CFG.street_width / 2  # mid-street, east of the block
        ray = np.stack([np.linspace(x_face + 0.3, eye_x, 50), np.full(50, o.position[1])], axis=1)
        cells = scene.occupancy.to_cell(ray)
        if 2 * o.half_extents[2] < 14.0 or scene.height_map[cells[:, 0], cells[:, 1]].max() > 8.0:
            continue  # too low to fill the view at 10 m, or something stands in between
        (frame,) = scene.render(Rig((cam,)), Pose(eye_x, o.position[1], 9.5, yaw=math.pi))
        assert frame.rgb.shape == (128, 128, 3) and frame.rgb.dtype == np.uint8
        assert frame.depth is not None and frame.depth.dtype == np.float32
        depth = float(np.median(frame.depth[62:66, 62:66]))
        assert depth == pytest.approx(eye_x - x_face, rel=0.1)
        checked += 1
    assert checked >= 1


def test_render_time_is_printed(scene: OutdoorScene) -> None:
    rig = Rig((Camera(width=128, height_px=128, pitch=-0.3, far=80.0),))
    scene.render(rig, Pose(0, 0, 9.5))
    times = []
    for k in range(5):
        t0 = time.perf_counter()
        (frame,) = scene.render(rig, Pose(0, 0, 9.5, yaw=0.5 * k))
        times.append(time.perf_counter() - t0)
        assert frame.rgb.std() > 10  # not a blank frame
    print(f"outdoor render 128x128 at 10 m: median {1e3 * np.median(times):.1f} ms")


def test_collisions_with_buildings_not_with_the_ground(scene: OutdoorScene) -> None:
    o = _buildings(scene)[0]
    shape = p.createCollisionShape(p.GEOM_SPHERE, radius=0.3, physicsClientId=scene.client)
    probe = p.createMultiBody(0.1, shape, basePosition=[0, 0, 0.29], physicsClientId=scene.client)
    try:
        p.performCollisionDetection(physicsClientId=scene.client)
        assert not scene.in_collision(probe)  # resting on the street
        p.resetBasePositionAndOrientation(probe, [*o.position[:2], 1.0], [0, 0, 0, 1], physicsClientId=scene.client)
        p.performCollisionDetection(physicsClientId=scene.client)
        assert scene.in_collision(probe)
    finally:
        p.removeBody(probe, physicsClientId=scene.client)


def test_build_time_is_printed() -> None:
    t0 = time.perf_counter()
    s = OutdoorScene(CFG, 11)
    dt = time.perf_counter() - t0
    s.close()
    print(f"outdoor build: {dt:.3f} s")
