"""Aerial VLN over the city: the landing point, the route, the instruction's landmarks, the 3-D success rule."""

from __future__ import annotations

import numpy as np
import pytest

import scenes
from lab import tasks
from lab.tasks.base import BodySpec, TaskSetupError
from lab.tasks.config import UavVlnTaskConfig
from lab.tasks.route import arc_length
from lab.tasks.uav_vln import NAMES, landmark_phrase
from lab.types import Family
from scenes.outdoor.config import OutdoorSceneConfig
from scenes.outdoor.query import parse

UAV = BodySpec(0.25, Family.UAV)


@pytest.fixture(scope="module")
def scene():
    s = scenes.make(OutdoorSceneConfig(size=80.0, blocks=3, trees=10, landmarks=3, ceiling=50.0), 2)
    yield s
    s.close()


@pytest.fixture(scope="module")
def task(scene):
    return tasks.make(UavVlnTaskConfig(landmark_probability=1.0), scene, UAV, np.random.default_rng(1))


def test_every_landmark_word_reads_back_to_its_category():
    for category, words in NAMES.items():
        for w in words:
            assert parse(f"red {w}").category == category, w


def test_landing_point_hovers_over_the_landmark(task):
    lm = task.landmark
    assert task.goal[:2] == pytest.approx(lm.position[:2])
    assert task.goal[2] == pytest.approx(2 * lm.half_extents[2] + 2.5)
    assert task.success_radius == 5.0 and task.dims == 3


def test_route_runs_through_free_air_from_the_start_into_the_goal(task):
    route = task.route
    assert route.shape[1] == 3
    assert np.allclose(route[0], task.start.as_array()[:3])
    assert task.grid.is_free(route[1:]).all()
    assert task.in_goal(route[-1]) and not task.in_goal(route[0])
    assert task.distance_to_goal(route[-1]) <= 1.5
    d = task.distance_to_goal(task.start.as_array()[:3])
    assert 20.0 <= d <= 150.0
    assert arc_length(route)[-1] >= d - 1.0  # a route is never shorter than the geodesic
    # SPL's l is the geodesic to the landing point itself
    assert task.oracle().shortest_path_length(task.start.as_array()[:3]) == pytest.approx(d)


def test_instruction_names_the_landmarks_on_the_route(scene, task):
    text = task.instruction.lower()
    assert "land" in text or "touch down" in text
    assert task.passed is not None  # landmark_probability 1: this route passes another landmark
    for obj in (task.landmark, task.passed):
        phrase = next(
            f"{obj.color} {w}" for w in sorted(NAMES[obj.category], key=len, reverse=True) if f"{obj.color} {w}" in text
        )
        assert obj in scene.find_objects(phrase)
    # the landmark passed lies beside the route
    r = task.route[:, :2]
    assert float(np.min(np.linalg.norm(r - np.asarray(task.passed.position[:2]), axis=1))) < 15.0


def test_seeded_and_phrases_resolve(scene):
    a = tasks.make(UavVlnTaskConfig(), scene, UAV, np.random.default_rng(4))
    b = tasks.make(UavVlnTaskConfig(), scene, UAV, np.random.default_rng(4))
    assert a.instruction == b.instruction and np.array_equal(a.route, b.route)
    rng = np.random.default_rng(0)
    for obj in (o for o in scene.objects if o.category not in ("building", "tree")):
        assert obj in scene.find_objects(landmark_phrase(obj, rng))


def test_ground_body_and_unknown_landmark_are_setup_errors(scene):
    with pytest.raises(TaskSetupError, match="ground bodies take vln"):
        tasks.make(UavVlnTaskConfig(), scene, BodySpec(0.25), np.random.default_rng(0))
    with pytest.raises(TaskSetupError, match="no landmark 'golden pagoda'"):
        tasks.make(UavVlnTaskConfig(target="golden pagoda"), scene, UAV, np.random.default_rng(0))
