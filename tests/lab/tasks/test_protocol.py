"""Protocol tasks: every shipped case builds for every ground body, each kind's task follows its case, and the
expert completes a case of each kind in closed loop."""

from __future__ import annotations

import math

import numpy as np
import pytest

import scenes
from lab import tasks
from lab.config import ConfigError, load_experiment, validate
from lab.runner.episode import run_episode
from lab.tasks.base import BodySpec, TaskSetupError
from lab.tasks.config import ProtocolTaskConfig
from lab.tasks.protocol import ProtocolSearchTask, ProtocolTrackingTask, ProtocolVLNTask
from lab.tasks.visibility import DEFAULT_RIG
from lab.types import Outcome
from robots.quadruped.robot import RADIUS as QUADRUPED_RADIUS
from scenes.indoor.config import IndoorSceneConfig
from scenes.protocol.cases import load_cases
from scenes.protocol.config import ProtocolSceneConfig


def _task(kind: str, index: int, radius: float = QUADRUPED_RADIUS):
    scene = scenes.make(ProtocolSceneConfig(cases=kind), 0, index)
    task = tasks.make(ProtocolTaskConfig(), scene, BodySpec(radius, rig=DEFAULT_RIG), np.random.default_rng(0))
    return scene, task


@pytest.mark.parametrize("kind", ["vln", "search", "tracking"])
def test_every_shipped_case_builds_for_the_widest_ground_body(kind):
    for i in range(len(load_cases(kind).cases)):
        scene, task = _task(kind, i)
        scene.close()
        assert task.instruction == load_cases(kind).cases[i].instruction


def test_each_kind_of_task_follows_its_case():
    scene, vln = _task("vln", 4)
    case = scene.case
    assert isinstance(vln, ProtocolVLNTask)
    assert (vln.start.x, vln.start.y, vln.start.yaw) == pytest.approx(case.start)
    route = vln.reference_path()
    assert route[0] == pytest.approx(case.route[0], abs=0.06) and route[-1] == pytest.approx(case.route[-1])
    beside = np.asarray(case.route[1])
    assert np.min(np.linalg.norm(route - beside, axis=1)) < 0.05  # the route passes the landmark's point
    assert vln.in_goal(np.asarray(case.route[-1])) and not vln.in_goal(np.asarray(case.route[0]))
    assert vln.target.label == case.obstacles[case.target].label
    scene.close()

    scene, search = _task("search", 2)
    case = scene.case
    assert isinstance(search, ProtocolSearchTask)
    assert [o.label for o in search.targets] == [case.obstacles[case.target].label]
    assert not search.search.in_view(search.start)  # out of sight at the start, as drawn
    assert math.isfinite(search.distance_to_goal(search.start.xy))
    scene.close()

    scene, track = _task("tracking", 1)
    case = scene.case
    assert isinstance(track, ProtocolTrackingTask)
    assert track.shirt == case.person.shirt and len(track.distractors) == len(case.distractors)
    assert track.target.position == pytest.approx(case.person.start)
    assert track.target.speed == pytest.approx(case.person.speed)
    ends = {tuple(np.round(w.path[-1], 3)) for w in (track.target, *track.distractors)}
    assert ends <= {tuple(p) for p in case.walk_points}  # everyone walks to one of the case's points
    scene.close()


def test_the_task_needs_a_protocol_scene_and_a_ground_body():
    scene = scenes.make(IndoorSceneConfig(rooms=1, size=(5.0, 5.0), seed=1), 0)
    try:
        with pytest.raises(TaskSetupError, match="needs scene type protocol"):
            tasks.make(ProtocolTaskConfig(), scene, BodySpec(0.3), np.random.default_rng(0))
    finally:
        scene.close()
    with pytest.raises(ConfigError):
        validate({"scene": {"type": "protocol", "cases": "no/such.yaml"}, "task": {"type": "protocol"}})
    with pytest.raises(ConfigError, match="follow_distance"):
        validate({"scene": {"type": "protocol"}, "task": {"type": "protocol", "follow_distance": 4.0}})


def test_a_flying_body_starts_at_the_altitude_and_is_measured_on_the_floor_plan():
    from lab.types import Family

    scene = scenes.make(ProtocolSceneConfig(cases="vln"), 0, 2)
    try:
        body = BodySpec(0.25, Family.UAV, DEFAULT_RIG)
        task = tasks.make(ProtocolTaskConfig(altitude=1.4), scene, body, np.random.default_rng(0))
        assert task.start.z == pytest.approx(1.4) and task.dims == 2
        assert task.where(task.start).shape == (2,)
    finally:
        scene.close()


@pytest.mark.episodes
@pytest.mark.parametrize("kind", ["vln", "search", "tracking"])
def test_the_expert_completes_a_case_of_each_kind(kind):
    cfg = load_experiment(f"experiments/protocol/{kind}_wheeled.yaml")
    rec = run_episode(cfg, 0)
    assert rec.outcome == Outcome.SUCCESS, rec.reason
    assert rec.instruction == load_cases(kind).cases[0].instruction
    if kind == "vln":
        assert rec.metrics["ndtw"] > 0.6
    if kind == "tracking":
        assert rec.metrics["tracking_rate"] > 0.5
    assert rec.metrics["collided"] == 0.0
    again = run_episode(cfg, 0)  # a case is a fixed episode
    assert again.outcome == rec.outcome and again.metrics["path_length"] == rec.metrics["path_length"]


def test_only_a_flying_body_holds_an_altitude():
    from lab.types import Family

    scene = scenes.make(ProtocolSceneConfig(cases="vln"), 0, 2)
    try:
        cfg = ProtocolTaskConfig(altitude=1.4, hold_altitude=True)
        task = tasks.make(cfg, scene, BodySpec(0.25, Family.UAV, DEFAULT_RIG), np.random.default_rng(0))
        assert task.hold_altitude == pytest.approx(1.4)
        assert (
            tasks.make(
                ProtocolTaskConfig(), scene, BodySpec(0.25, Family.UAV, DEFAULT_RIG), np.random.default_rng(0)
            ).hold_altitude
            is None
        )
        with pytest.raises(TaskSetupError, match="only a flying body holds an altitude"):
            tasks.make(cfg, scene, BodySpec(QUADRUPED_RADIUS, rig=DEFAULT_RIG), np.random.default_rng(0))
    finally:
        scene.close()


def test_a_ground_body_with_hold_altitude_is_a_config_error():
    with pytest.raises(ConfigError, match=r"task.hold_altitude: only a flying body .* robot.type is wheeled"):
        load_experiment("experiments/protocol/vln_wheeled.yaml", ["task.hold_altitude=true"])


@pytest.mark.episodes
def test_the_uav_expert_flies_a_case_at_the_held_altitude():
    cfg = load_experiment("experiments/protocol/vln_uav.yaml", ["task.hold_altitude=true"])
    rec = run_episode(cfg, 0)
    assert rec.outcome == Outcome.SUCCESS, rec.reason
    assert rec.metrics["altitude_hold_max_dz"] < 0.1  # the expert already flies level: the hold barely moves it
