"""The procedurally generated apartment: determinism, navigability, geometry, rendering, queries, contacts."""

from __future__ import annotations

import math

import numpy as np
import pybullet as p
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy import ndimage

import scenes
from lab.protocols import Scene
from lab.types import Camera, OccupancyGrid, Pose, Rig
from scenes.indoor import IndoorScene
from scenes.indoor.config import IndoorSceneConfig
from scenes.indoor.furniture import CATALOGUE, PALETTE, parts
from scenes.indoor.layout import generate_layout
from scenes.indoor.placement import overlap
from scenes.indoor.plan import JUNCTION_CLEARANCE, MIN_ROOM_SIDE, WALL_THICKNESS
from scenes.indoor.query import parse

ROBOT_RADIUS = 0.3  # [m]
REACH = 0.8  # [m]
# A few shapes of apartment, from the default to a crowded one, used by the navigability tests.
CONFIGS = [
    IndoorSceneConfig(),
    IndoorSceneConfig(rooms=6, furniture_per_room=5, size=(10.0, 8.0)),
    IndoorSceneConfig(rooms=2, furniture_per_room=8, size=(6.0, 5.0), door_width=0.7),
    IndoorSceneConfig(rooms=1, furniture_per_room=4, size=(6.0, 5.0)),  # the navfom-tiny studio
]


@pytest.fixture(scope="module")
def scene() -> IndoorScene:
    s = scenes.make(IndoorSceneConfig(), 0)
    yield s
    s.close()


@pytest.fixture(scope="module")
def bare() -> IndoorScene:
    """An unfurnished apartment: rooms, walls and doors only."""
    s = scenes.make(IndoorSceneConfig(furniture_per_room=0), 4)
    yield s
    s.close()


def _built(cfg: IndoorSceneConfig, seed: int):
    s = scenes.make(cfg, seed)
    try:
        return s.objects, s.rooms, s.doors, s.occupancy.occupied.copy(), s.occupancy.origin
    finally:
        s.close()


# ------------------------------------------------------------------------------------------ determinism


def test_same_seed_gives_identical_scene() -> None:
    a, b = _built(IndoorSceneConfig(), 3), _built(IndoorSceneConfig(), 3)
    assert a[0] == b[0] and len(a[0]) >= 8  # names, categories, colours, poses, extents, body ids
    assert a[1] == b[1] and a[2] == b[2] and a[4] == b[4]
    assert np.array_equal(a[3], b[3])


def test_config_seed_overrides_episode_seed() -> None:
    a, b = _built(IndoorSceneConfig(seed=5), 1), _built(IndoorSceneConfig(), 5)
    assert a[0] == b[0] and np.array_equal(a[3], b[3])


def test_different_seeds_differ() -> None:
    a, b = _built(IndoorSceneConfig(), 0), _built(IndoorSceneConfig(), 1)
    assert a[1] != b[1] and a[0] != b[0]
    assert np.count_nonzero(a[3] != b[3]) > 500  # cells


def test_registered_and_conforms(scene: IndoorScene) -> None:
    assert scenes.SCENES.get("indoor") is IndoorScene
    assert isinstance(scene, Scene)


# ------------------------------------------------------------------------------------------ layout


@settings(max_examples=40, deadline=None)
@given(
    seed=st.integers(0, 2**31),
    n=st.integers(2, 8),
    w=st.floats(6.0, 14.0),
    d=st.floats(5.0, 12.0),
    dw=st.floats(0.7, 1.2),
)
def test_layout_tiles_apartment_and_doors_join_all_rooms(seed: int, n: int, w: float, d: float, dw: float) -> None:
    lay = generate_layout(np.random.default_rng(seed), (w, d), n, dw)
    assert 2 <= len(lay.rooms) <= n
    assert math.isclose(sum(r.area for r in lay.rooms), w * d, rel_tol=1e-9)
    for r in lay.rooms:
        x0, y0, x1, y1 = r.bounds
        assert min(x1 - x0, y1 - y0) >= MIN_ROOM_SIDE - 1e-9
    names = [r.name for r in lay.rooms]
    assert len(set(names)) == len(names)
    # Doors form a connected graph over the rooms.
    adj = {nm: set() for nm in names}
    for door in lay.doors:
        a, b = door.rooms
        adj[a].add(b)
        adj[b].add(a)
    seen, todo = {names[0]}, [names[0]]
    while todo:
        for m in adj[todo.pop()] - seen:
            seen.add(m)
            todo.append(m)
    assert seen == set(names)
    # A doorway's edges keep JUNCTION_CLEARANCE from the face of every wall crossing its wall line.
    for door in lay.doors:
        k = 0 if door.along == "x" else 1  # coordinate along the door's wall
        for wall in lay.walls:
            if wall.half[k] > WALL_THICKNESS / 2 + 1e-9:
                continue  # runs parallel to the door's wall
            lo, hi = wall.centre[1 - k] - wall.half[1 - k], wall.centre[1 - k] + wall.half[1 - k]
            if lo - 1e-9 <= door.centre[1 - k] <= hi + 1e-9:
                gap = abs(wall.centre[k] - door.centre[k]) - WALL_THICKNESS / 2 - dw / 2
                assert gap >= JUNCTION_CLEARANCE - 1e-9


def test_room_names_unique_with_numbered_repeats() -> None:
    lay = generate_layout(np.random.default_rng(0), (12.0, 10.0), 8, 1.0)
    kinds = [r.kind for r in lay.rooms]
    assert len(lay.rooms) == 8 and kinds.count("bedroom") >= 2
    bedrooms = sorted(r.name for r in lay.rooms if r.kind == "bedroom")
    assert bedrooms[:2] == ["bedroom", "bedroom 2"]


def test_one_room_is_a_studio_with_four_walls_and_no_door() -> None:
    lay = generate_layout(np.random.default_rng(3), (6.0, 5.0), 1, 1.0)
    assert [r.name for r in lay.rooms] == ["living room"] and lay.doors == ()
    assert lay.rooms[0].bounds == (-3.0, -2.5, 3.0, 2.5)
    assert len(lay.walls) == 4
    # The walls enclose the studio: total length = perimeter + the four corner overlaps of one thickness.
    length = sum(2 * max(w.half) for w in lay.walls)
    assert length == pytest.approx(2 * (6.0 + 5.0) + 4 * WALL_THICKNESS)


def test_room_at(scene: IndoorScene) -> None:
    for room in scene.rooms:
        assert scene.room_at(np.array(room.centre)) == room
    assert scene.room_at(np.array([100.0, 0.0])) is None


# ------------------------------------------------------------------------------------------ navigability


def _reachable(occupied: np.ndarray, res: float, radius: float) -> tuple[np.ndarray, int]:
    free = ndimage.distance_transform_edt(~occupied) * res > radius
    return ndimage.label(free)


@pytest.mark.parametrize("cfg", CONFIGS, ids=["default", "crowded", "small", "studio"])
@pytest.mark.parametrize("seed", [0, 1, 2])
def test_all_rooms_connected_and_objects_reachable(cfg: IndoorSceneConfig, seed: int) -> None:
    s = scenes.make(cfg, seed)
    try:
        grid = s.occupancy
        labels, _ = _reachable(grid.occupied, grid.resolution, ROBOT_RADIUS)
        xs, ys = grid.cell_centres()
        common = None
        for room in s.rooms:
            x0, y0, x1, y1 = room.interior
            inside = labels[(xs > x0) & (xs < x1) & (ys > y0) & (ys < y1)]
            present = set(np.unique(inside[inside > 0]).tolist())
            common = present if common is None else common & present
        assert common, "some room cannot be reached by a 0.3 m disc"
        main = labels == min(common)
        pts = np.stack([xs, ys], axis=-1)
        for o in s.objects:
            assert np.any(main & (o.footprint_distance(pts) <= REACH)), o.name
        # At least 80 % of the requested pieces survive placement.
        assert len(s.objects) >= 0.8 * cfg.furniture_per_room * len(s.rooms)
    finally:
        s.close()


@pytest.mark.parametrize("seed", [0, 1, 2, 3])
def test_doorways_and_their_approaches_are_free(seed: int) -> None:
    s = scenes.make(IndoorSceneConfig(furniture_per_room=6), seed)
    try:
        grid = s.occupancy
        xs, ys = grid.cell_centres()
        for door in s.doors:
            along = door.width / 2 - grid.resolution
            across = WALL_THICKNESS / 2 + 1.0
            ha, hb = (along, across) if door.along == "x" else (across, along)
            zone = (np.abs(xs - door.centre[0]) < ha) & (np.abs(ys - door.centre[1]) < hb)
            assert zone.sum() > 200 and not grid.occupied[zone].any()
            assert s.clearance(np.array(door.centre)) >= door.width / 2 - 0.03
    finally:
        s.close()


def test_objects_do_not_overlap_and_stay_in_their_room(scene: IndoorScene) -> None:
    rects = [(o.position[:2], o.half_extents[:2], o.yaw) for o in scene.objects]
    for i in range(len(rects)):
        for j in range(i + 1, len(rects)):
            assert not overlap(rects[i], rects[j])
    for o in scene.objects:
        assert scene.room_at(np.array(o.position[:2])).name == o.room
        assert o.name.startswith(o.category.replace(" ", "_") + "_")
        assert o.color in PALETTE and math.isclose(o.position[2], o.half_extents[2])
        assert -math.pi <= o.yaw < math.pi


# ------------------------------------------------------------------------------------------ geometry


@pytest.mark.parametrize("category", sorted(CATALOGUE))
def test_parts_fill_their_bounding_box(category: str) -> None:
    half = tuple(v / 2 for v in CATALOGUE[category].size)
    lo, hi = np.full(3, np.inf), np.full(3, -np.inf)
    for part in parts(category, half):
        ext = np.array(part.half) if part.shape == "box" else np.array([part.radius, part.radius, part.radius])
        if part.shape == "cylinder":
            ext[2] = part.length / 2
        lo, hi = np.minimum(lo, np.array(part.pos) - ext), np.maximum(hi, np.array(part.pos) + ext)
    assert np.allclose(hi, half, atol=0.03) and np.allclose(lo, -np.array(half), atol=0.03)
    assert np.all(hi <= np.array(half) + 1e-9) and np.all(lo >= -np.array(half) - 1e-9)


def _occupied(grid: OccupancyGrid, x: float, y: float) -> bool:
    return bool(grid.occupied[tuple(grid.to_cell(np.array([x, y])))])


def test_occupancy_marks_walls_outside_and_furniture(scene: IndoorScene, bare: IndoorScene) -> None:
    for s in (scene, bare):
        grid = s.occupancy
        w, d = s.cfg.size
        assert grid.shape == (round((d + 1.0) / 0.05), round((w + 1.0) / 0.05))
        assert grid.origin == (-w / 2 - 0.5, -d / 2 - 0.5)
        assert _occupied(grid, 0.0, -d / 2) and _occupied(grid, w / 2, 0.0)  # exterior walls
        assert _occupied(grid, -w / 2 - 0.3, 0.0) and _occupied(grid, 0.0, d / 2 + 0.3)  # outside
        for wall in s.layout.walls:
            assert _occupied(grid, *wall.centre)
    for room in bare.rooms:
        assert not bare.occupancy.occupied[tuple(bare.occupancy.to_cell(np.array(room.centre)))]
        assert bare.clearance(np.array(room.centre)) >= 0.9
    for o in scene.objects:
        assert scene.occupancy.occupied[tuple(scene.occupancy.to_cell(np.array(o.position[:2])))]
    # Wall cells: a 0.1 m interior wall is two 0.05 m cells thick.
    _, d = bare.cfg.size
    wall = max((wb for wb in bare.layout.walls if abs(abs(wb.centre[1]) - d / 2) > 1e-6), key=lambda wb: wb.half[0])
    assert wall.half[0] > wall.half[1]  # it runs along x
    x, y = wall.centre
    col = bare.occupancy.occupied[:, bare.occupancy.to_cell(np.array([x, y]))[1]]
    iy = bare.occupancy.to_cell(np.array([x, y]))[0]
    assert col[iy - 2 : iy + 3].sum() == 2


# ------------------------------------------------------------------------------------------ rendering


def test_render_rgb_and_depth(scene: IndoorScene) -> None:
    xy = scene.sample_free_point(np.random.default_rng(0), 0.4)
    (frame,) = scene.render(Rig((Camera(),)), Pose(xy[0], xy[1], 0.0, 0.7))
    assert frame.rgb.shape == (128, 128, 3) and frame.rgb.dtype == np.uint8
    assert frame.depth.shape == (128, 128) and frame.depth.dtype == np.float32
    assert frame.rgb.std() > 10
    assert np.all(np.isfinite(frame.depth)) and frame.depth.min() > 0.05
    floor = frame.depth[-1, 64]  # bottom row looks down at 45 deg: the floor about 0.5 m ahead
    assert 0.4 < floor < 0.6


@pytest.mark.parametrize("distance", [1.0, 2.0])
def test_depth_to_a_wall_is_metric(bare: IndoorScene, distance: float) -> None:
    w, _ = bare.cfg.size
    room = max(bare.rooms, key=lambda r: r.bounds[2])  # a room on the east exterior wall
    face = w / 2 - WALL_THICKNESS / 2
    pose = Pose(face - distance, room.centre[1], 0.0, 0.0)  # facing +x, the wall
    (frame,) = bare.render(Rig((Camera(height=0.5),)), pose)
    centre = float(np.median(frame.depth[60:68, 60:68]))
    assert abs(centre - distance) < 0.05


def test_four_camera_rig_gives_four_different_frames(scene: IndoorScene) -> None:
    rig = Rig(tuple(Camera(phi=k * math.pi / 2) for k in range(4)))
    xy = scene.sample_free_point(np.random.default_rng(3), 0.4)
    frames = scene.render(rig, Pose(xy[0], xy[1], 0.0, 0.0))
    assert len(frames) == 4
    for i in range(4):
        for j in range(i + 1, 4):
            diff = np.abs(frames[i].rgb.astype(int) - frames[j].rgb.astype(int)).mean()
            assert diff > 5.0


# ------------------------------------------------------------------------------------------ queries


def test_find_objects_by_label_category_and_plural(scene: IndoorScene) -> None:
    for o in scene.objects:
        assert o in scene.find_objects(o.label)
        assert all(m.category == o.category and m.color == o.color for m in scene.find_objects(o.label))
        same = [m for m in scene.objects if m.category == o.category]
        assert scene.find_objects(f"The {o.category.upper()}s") == same
    assert scene.find_objects("purple unicorn") == [] and scene.find_objects("") == []
    color = scene.objects[0].color
    assert scene.find_objects(f"the {color} one") == [o for o in scene.objects if o.color == color]


def test_query_synonyms() -> None:
    assert parse("the couch")[:2] == (None, "sofa")
    assert parse("Red Seats")[:2] == ("red", "chair")
    assert parse("potted plants") == (None, "plant", ())
    assert parse("TV")[:2] == (None, "tv stand") and parse("television")[:2] == (None, "tv stand")
    assert parse("gray bookcase")[:2] == ("grey", "bookshelf")
    assert parse("the black tv stand in the kitchen") == ("black", "tv stand", ("in", "kitchen"))


def test_labels(scene: IndoorScene) -> None:
    labels = scene.labels()
    assert labels == sorted({o.label for o in scene.objects})
    assert len(labels) == len(scene.objects)  # colours are drawn unused-first per category: labels unique
    for label in labels:
        color, _, category = label.partition(" ")
        assert color in PALETTE and category in CATALOGUE


def test_sample_free_point(scene: IndoorScene) -> None:
    rng = np.random.default_rng(7)
    pts = np.array([scene.sample_free_point(rng, 0.45) for _ in range(100)])
    assert np.all(scene.clearance(pts) > 0.45)
    assert all(scene.room_at(q) is not None for q in pts)
    pts = np.array([scene.sample_free_point(rng, ROBOT_RADIUS) for _ in range(200)])
    assert np.all(scene.clearance(pts) > ROBOT_RADIUS)
    assert all(scene.room_at(q) is not None for q in pts)
    assert len({scene.room_at(q).name for q in pts}) == len(scene.rooms)


# ------------------------------------------------------------------------------------------ contacts


def _box(client: int, xyz: tuple[float, float, float], half: float = 0.1) -> int:
    col = p.createCollisionShape(p.GEOM_BOX, halfExtents=[half] * 3, physicsClientId=client)
    return p.createMultiBody(1.0, col, -1, basePosition=list(xyz), physicsClientId=client)


def test_in_collision_with_wall_not_with_floor(bare: IndoorScene) -> None:
    _, d = bare.cfg.size
    room = bare.rooms[0]
    in_wall = _box(bare.client, (room.centre[0], -d / 2, 0.5))
    on_floor = _box(bare.client, (room.centre[0], room.centre[1], 0.099))  # 1 mm into the floor
    p.performCollisionDetection(physicsClientId=bare.client)
    try:
        assert bare.in_collision(in_wall)
        assert not bare.in_collision(on_floor)
        assert len(p.getContactPoints(bodyA=on_floor, physicsClientId=bare.client)) > 0  # it does touch the floor
    finally:
        p.removeBody(in_wall, physicsClientId=bare.client)
        p.removeBody(on_floor, physicsClientId=bare.client)


def test_in_collision_with_furniture(scene: IndoorScene) -> None:
    o = scene.objects[0]
    box = _box(scene.client, (o.position[0], o.position[1], o.position[2]), 0.05)
    p.performCollisionDetection(physicsClientId=scene.client)
    try:
        assert scene.in_collision(box)
    finally:
        p.removeBody(box, physicsClientId=scene.client)


def test_close_disconnects() -> None:
    s = scenes.make(IndoorSceneConfig(furniture_per_room=1), 0)
    cid = s.client
    assert p.getConnectionInfo(physicsClientId=cid)["isConnected"] == 1
    s.close()
    s.close()  # idempotent
    assert s.client == -1 and p.getConnectionInfo(physicsClientId=cid)["isConnected"] == 0
