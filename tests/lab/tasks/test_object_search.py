"""Object search: open-vocabulary naming, hidden starts, the explored map and frontiers, the success rule."""

from __future__ import annotations

import math

import numpy as np
import pytest

import scenes
from lab import tasks
from lab.config import validate
from lab.runner.episode import run_episode
from lab.tasks.base import BodySpec, TaskSetupError
from lab.tasks.config import ObjectSearchTaskConfig
from lab.tasks.targets import footprint_distance
from lab.tasks.visibility import DEFAULT_RIG, view_fan
from lab.tasks.vocabulary import CATEGORY_WORDS, object_phrase, resolve
from lab.types import Outcome, Pose, RobotState
from scenes.indoor.config import IndoorSceneConfig
from scenes.indoor.query import parse

pytestmark = pytest.mark.episodes  # runs whole episodes, sweeps or studies

BODY = BodySpec(0.25, rig=DEFAULT_RIG)


@pytest.fixture(scope="module")
def scene():
    s = scenes.make(IndoorSceneConfig(rooms=5, size=(10.0, 8.0), furniture_per_room=3), 1)
    yield s
    s.close()


def test_every_category_word_reads_back_to_its_category():
    for category, words in CATEGORY_WORDS.items():
        for w in words:
            assert parse(w).category == category, w


def test_generated_phrases_name_their_object(scene):
    rng = np.random.default_rng(0)
    for _ in range(5):
        for obj in scene.objects:
            phrase = object_phrase(obj, scene.objects, rng)
            found = resolve(phrase, scene.objects)
            assert obj in found, phrase
            assert len(found) == 1  # colour (and size) pick one object: palettes do not repeat per category


def test_synonyms_colours_and_sizes(scene):
    sofas = [o for o in scene.objects if o.category == "sofa"]
    assert resolve("couch", scene.objects) == resolve("sofa", scene.objects) == sofas
    o = scene.objects[0]
    assert resolve(f"the {o.color} {o.category}s", scene.objects) == [o]
    assert resolve("purple unicorn", scene.objects) == [] and resolve("large", scene.objects) == []
    plants = [o for o in scene.objects if o.category == "plant"]
    area = [4 * p.half_extents[0] * p.half_extents[1] for p in plants]
    assert resolve("big plant", scene.objects) == [plants[int(np.argmax(area))]]
    assert resolve("little houseplant", scene.objects) == [plants[int(np.argmin(area))]]


def test_object_regions_do_not_leak_through_walls(scene):
    # A piece against a wall is not "next to" the floor of the room behind that wall: along the floor, cells
    # there lie farther than the 1 m success radius although they are within 0.5 m as the crow flies.
    grid = scene.occupancy
    xs, ys = grid.cell_centres()
    pts = np.stack([xs, ys], axis=-1)
    behind_walls = 0
    for obj in scene.objects:
        along = footprint_distance(grid, [obj])
        straight = obj.footprint_distance(pts)
        assert (along >= straight - 1e-9).all()
        for c in np.argwhere((straight < 0.5) & ~grid.occupied)[::7]:
            room = scene.room_at(grid.to_world(c))
            if room is not None and room.name != obj.room:  # round a wall or through a doorway, never straight
                assert along[c[0], c[1]] > straight[c[0], c[1]] + 0.1
                behind_walls += int(along[c[0], c[1]] > 1.0)
    assert behind_walls > 0  # the scene has pieces flush against walls, out of reach from the next room


def test_start_is_out_of_sight_and_far_enough(scene):
    for seed in range(4):
        t = tasks.make(ObjectSearchTaskConfig(), scene, BODY, np.random.default_rng(seed))
        assert t.distance_to_goal(t.start.xy) >= 3.0
        assert not t.search.in_view(t.start)
        assert t.targets and all(o in resolve(t.phrase, scene.objects) for o in t.targets)
        assert t.phrase in t.instruction


def test_same_seed_same_episode(scene):
    a = tasks.make(ObjectSearchTaskConfig(), scene, BODY, np.random.default_rng(5))
    b = tasks.make(ObjectSearchTaskConfig(), scene, BODY, np.random.default_rng(5))
    assert a.instruction == b.instruction and a.start == b.start


def test_view_fan_sees_the_cone_and_stops_at_walls(scene):
    t = tasks.make(ObjectSearchTaskConfig(), scene, BODY, np.random.default_rng(2))
    pose = t.start
    seen = view_fan(scene.occupancy, scene.height_map, DEFAULT_RIG, pose, 5.0)
    xs, ys = scene.occupancy.cell_centres()
    dx, dy = xs - pose.x, ys - pose.y
    bearing = np.abs(np.remainder(np.arctan2(dy, dx) - pose.yaw + np.pi, 2 * np.pi) - np.pi)
    rng_ = np.hypot(dx, dy)
    # nothing outside the 90 degree cone or beyond 5 m (a cell's half diagonal of slack)
    assert not (seen & ((bearing > np.pi / 4 + 0.05) & (rng_ > 0.2))).any()
    assert not (seen & (rng_ > 5.0 + 0.05)).any()
    # and not the far side of the apartment's outer wall
    assert not (seen & (np.abs(xs) > 5.2)).any()
    assert seen.sum() > 100


def test_oracle_explores_frontiers_until_the_object_is_seen(scene):
    t = tasks.make(ObjectSearchTaskConfig(), scene, BODY, np.random.default_rng(3))
    o = t.search
    assert not o.seen and o.approach is None
    front = o.frontiers()
    assert front.any()
    path = o.path(t.start.xy)
    end = scene.occupancy.to_cell(path[-1])
    assert front[end[0], end[1]]  # it leads to a frontier cell
    assert not o.at_goal(t.start.xy)
    before = o.explored_fraction
    # look from the far end of that path: more is seen, and the frontier target moves on
    o.observe(Pose(*path[-1], 0.0, float(np.arctan2(*(path[-1] - path[-2])[::-1]))))
    assert o.explored_fraction > before


def test_success_needs_the_object_in_view(scene):
    t = tasks.make(ObjectSearchTaskConfig(), scene, BODY, np.random.default_rng(1))
    obj = t.targets[0]
    cx, cy = obj.position[:2]
    grid = scene.occupancy
    cells = np.argwhere(t._goal.target.distance <= 0.8)
    facing = away = None
    for c in cells[np.random.default_rng(0).permutation(len(cells))]:
        x, y = grid.to_world(c)
        yaw = math.atan2(cy - y, cx - x)
        pose = Pose(float(x), float(y), 0.0, yaw)
        if t.search.in_view(pose):
            facing, away = pose, Pose(float(x), float(y), 0.0, yaw + math.pi)
            break
    assert facing is not None
    assert t.verdict(RobotState(10.0, facing), "stop")[0] == Outcome.SUCCESS
    assert t.verdict(RobotState(10.0, away), "stop") == (
        Outcome.STOPPED_OUTSIDE,
        f"stopped next to the {t.phrase} without it in view",
    )
    assert t.verdict(RobotState(10.0, t.start), "stop")[0] == Outcome.STOPPED_OUTSIDE
    assert t.verdict(RobotState(10.0, facing), "time_up") is None


def test_unknown_target_is_a_setup_error(scene):
    with pytest.raises(TaskSetupError, match="no 'golden unicorn'"):
        tasks.make(ObjectSearchTaskConfig(target="golden unicorn"), scene, BODY, np.random.default_rng(0))


def test_expert_explores_then_finds_the_object():
    cfg = validate(
        {
            "seed": 2,
            "scene": {"type": "indoor", "rooms": 4, "size": [9.0, 7.0], "furniture_per_room": 2},
            "task": {"type": "object_search"},
            "runner": {"max_time_s": 120},
        }
    )
    rec = run_episode(cfg, 0)
    assert rec.outcome == Outcome.SUCCESS, rec.reason
    assert rec.metrics["goal_seen"] == 1.0 and rec.metrics["explored_fraction"] > 0.05
    assert rec.metrics["navigation_error"] <= 1.0
