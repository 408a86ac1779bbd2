"""VLN: routes through the apartment, the instructions generated for them, the success rule and the runner's
nDTW against the route."""

from __future__ import annotations

import numpy as np
import pytest

import scenes
from lab import tasks
from lab.config import validate
from lab.metrics.navigation import ndtw
from lab.runner.episode import run_episode
from lab.tasks.base import BodySpec, TaskSetupError
from lab.tasks.config import VLNTaskConfig
from lab.tasks.instructions import turn_word
from lab.tasks.route import arc_length
from lab.tasks.vocabulary import resolve
from lab.types import Family, Outcome
from scenes.indoor.config import IndoorSceneConfig

pytestmark = pytest.mark.episodes  # runs whole episodes, sweeps or studies

BODY = BodySpec(0.25)
SCENE = IndoorSceneConfig(rooms=5, size=(10.0, 8.0), furniture_per_room=3)


@pytest.fixture(scope="module")
def scene():
    s = scenes.make(SCENE, 3)
    yield s
    s.close()


def _task(scene, seed: int, **cfg):
    return tasks.make(VLNTaskConfig(**cfg), scene, BODY, np.random.default_rng(seed))


def test_same_seed_same_route_and_instruction(scene):
    a, b = _task(scene, 7), _task(scene, 7)
    assert a.instruction == b.instruction
    assert np.array_equal(a.route, b.route) and a.start == b.start


def test_route_spans_rooms_within_the_length_band(scene):
    for seed in range(6):
        t = _task(scene, seed)
        length = arc_length(t.route)[-1]
        assert 5.0 <= length <= 20.0
        assert len(t.plan.rooms) >= 2 and len(t.plan.doors) == len(t.plan.rooms) - 1
        # the route starts in the first room and ends in the last, through free space
        assert t.plan.rooms[0].contains(t.route[0]) and t.plan.rooms[-1].contains(t.route[-1])
        assert (scene.clearance(t.route) > BODY.radius).all()
        # every doorway crossing lies on the route, in order
        assert list(t.plan.doors) == sorted(t.plan.doors)


def test_instruction_names_landmarks_that_lie_on_the_route(scene):
    named = 0
    for seed in range(10):
        t = _task(scene, seed)
        text = t.instruction.lower()
        for m in t.mentions:
            named += 1
            assert m.phrase in text
            # what the phrase names resolves to the object ("the kitchen table": the table of that room)
            words = m.phrase.split()
            if words[0] in {r.kind.split()[0] for r in scene.rooms} and len(resolve(m.phrase, scene.objects)) == 0:
                assert m.obj.category in m.phrase and m.obj.room == t.plan.rooms[-1].name
            else:
                assert m.obj in resolve(m.phrase, scene.objects)
            # and the object stands next to the route
            assert float(np.min(m.obj.footprint_distance(t.route))) <= BODY.radius + 0.9
        # the last mention is where the route stops
        if t.plan.goal_object is not None:
            assert t.mentions[-1].obj == t.plan.goal_object
            assert float(t.plan.goal_object.footprint_distance(t.route[-1])) <= BODY.radius + 0.8
    assert named >= 10


def test_instructions_vary_between_episodes(scene):
    texts = [_task(scene, seed).instruction for seed in range(12)]
    assert len(set(texts)) == 12
    openings = {t.split()[0].lower() for t in texts}
    assert len(openings) >= 3  # "turn", "leave", "exit", "walk", "head", "go" ...
    vocabulary = {w.strip(".,;").lower() for t in texts for w in t.split()}
    assert len(vocabulary) >= 60


def test_turn_words():
    assert turn_word(0.1) is None
    assert turn_word(np.pi / 2) == "left" and turn_word(-np.pi / 2) == "right"
    assert turn_word(np.pi) == "around" and turn_word(-3.0) == "around"


def test_success_rule_is_three_metres_geodesic(scene):
    t = _task(scene, 2)
    assert t.success_radius == 3.0 and t.require_stop
    assert t.in_goal(t.goal) and t.distance_to_goal(t.goal) == pytest.approx(0.0, abs=0.1)
    # along the route, in_goal flips where the geodesic distance to the end crosses 3 m
    d = np.array([t.distance_to_goal(p) for p in t.route])
    inside = np.array([t.in_goal(p) for p in t.route])
    assert np.array_equal(inside, d <= 3.0)
    assert inside[-1] and not inside[0]
    # SPL's l is the shortest path to the goal point (VLN-CE), not the route's length
    assert t.oracle().shortest_path_length(t.start.xy) == pytest.approx(t.distance_to_goal(t.start.xy))
    assert t.oracle().shortest_path_length(t.start.xy) <= arc_length(t.route)[-1] + 0.1


def test_flying_body_and_roomless_scene_are_setup_errors(scene):
    with pytest.raises(TaskSetupError, match="uav_vln"):
        tasks.make(VLNTaskConfig(), scene, BodySpec(0.25, Family.UAV), np.random.default_rng(0))
    empty = scenes.make(validate({"scene": {"type": "empty"}}).scene, 0)
    try:
        with pytest.raises(TaskSetupError, match="rooms"):
            tasks.make(VLNTaskConfig(), empty, BODY, np.random.default_rng(0))
    finally:
        empty.close()


def test_bad_config_is_one_line_error():
    from lab.config import ConfigError

    with pytest.raises(ConfigError, match="task: max_length must exceed"):
        validate({"task": {"type": "vln", "min_length": 9, "max_length": 5}})
    with pytest.raises(ConfigError, match=r"task\.rooms"):
        validate({"task": {"type": "vln", "rooms": [1, 3]}})


def test_expert_follows_the_route_and_the_runner_scores_ndtw_against_it():
    cfg = validate(
        {
            "seed": 4,
            "scene": {"type": "indoor", "rooms": 4, "size": [9.0, 7.0], "furniture_per_room": 2},
            "task": {"type": "vln"},
            "runner": {"max_time_s": 90},
        }
    )
    rec = run_episode(cfg, 0)
    assert rec.outcome == Outcome.SUCCESS, rec.reason
    route = rec.scene_info["reference_path"]
    executed = rec.arrays["executed"][:, :2]
    assert rec.metrics["ndtw"] == pytest.approx(ndtw(route, executed))
    assert rec.metrics["ndtw"] > 0.9  # the expert follows the route, decimetres off it
    assert rec.metrics["navigation_error"] < 0.5  # it stops at the route's end, not at the 3 m edge
