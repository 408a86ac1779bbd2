"""Target tracking: the person's motion, look-alike distractors, the following test behind TR, the task's
verdict, and a closed-loop follow."""

from __future__ import annotations

import math

import numpy as np
import pybullet as p
import pytest

import scenes
from lab import tasks
from lab.config import ConfigError, validate
from lab.metrics.following import following, tracking_rate
from lab.runner.episode import run_episode
from lab.tasks.base import BodySpec, TaskSetupError
from lab.tasks.config import TrackingTaskConfig
from lab.tasks.visibility import DEFAULT_RIG
from lab.types import Outcome, Pose, RobotState
from scenes.indoor.config import IndoorSceneConfig
from scenes.indoor.furniture import PALETTE

pytestmark = pytest.mark.episodes  # runs whole episodes, sweeps or studies

BODY = BodySpec(0.25, rig=DEFAULT_RIG)
SCENE = IndoorSceneConfig(rooms=3, size=(12.0, 9.0), door_width=1.4, furniture_per_room=2)
DT = 0.02  # [s] the runner's control step at 50 Hz


def _task(seed: int, **cfg):
    scene = scenes.make(SCENE, seed)
    return scene, tasks.make(TrackingTaskConfig(**cfg), scene, BODY, np.random.default_rng(seed))


def _shirt_rgba(client: int, body: int) -> tuple[float, ...]:
    """The torso's colour (the third part of a person: two legs, then the torso)."""
    return tuple(round(v, 3) for v in p.getVisualShapeData(body, physicsClientId=client)[2][7])


def test_person_walks_free_at_a_steady_pace_and_the_body_follows_the_walker():
    scene, task = _task(0, distractors=0, speed=(0.5, 0.5))
    try:
        w = task.target
        robot = RobotState(0.0, Pose(-100.0, -100.0))  # out of everyone's way
        prev, walked, steps = w.position.copy(), 0.0, 500
        for k in range(1, steps + 1):
            task.update(RobotState(k * DT, robot.pose))
            step = float(np.linalg.norm(w.position - prev))
            assert step <= 0.5 * DT + 1e-9  # never faster than its speed
            cell = scene.occupancy.to_cell(w.position)
            assert task.walk_free[cell[0], cell[1]]  # always where the follower fits too
            walked, prev = walked + step, w.position.copy()
        assert walked == pytest.approx(0.5 * steps * DT, rel=0.05)  # a steady pace, no dawdling
        pos, _ = p.getBasePositionAndOrientation(task.body_ids[0], physicsClientId=scene.client)
        assert np.allclose(pos[:2], w.position, atol=1e-9) and pos[2] == 0.0
        # the trail records the walk every 5 cm, from the follower's start
        trail = np.array(task.trail)
        assert np.allclose(trail[0], task.start.xy)
        assert np.linalg.norm(np.diff(trail[1:], axis=0), axis=1).max() < 0.05 + 0.5 * DT + 1e-9
    finally:
        scene.close()


def test_motion_is_seeded():
    runs = []
    for _ in range(2):
        scene, task = _task(3, distractors=1)
        for k in range(1, 200):
            task.update(RobotState(k * DT, task.start))
        runs.append((task.target.position.copy(), task.distractors[0].position.copy(), task.instruction))
        scene.close()
    assert np.array_equal(runs[0][0], runs[1][0]) and np.array_equal(runs[0][1], runs[1][1])
    assert runs[0][2] == runs[1][2]


def test_people_keep_their_distance_from_the_robot():
    scene, task = _task(1, distractors=2)
    try:
        # a robot standing right in the target's way: the person walks round it or waits, never into it
        ahead = task.target.path[min(len(task.target.path) - 1, 30)]
        robot = Pose(float(ahead[0]), float(ahead[1]))
        closest = math.inf
        for k in range(1, 800):
            task.update(RobotState(k * DT, robot))
            for w in [task.target, *task.distractors]:
                closest = min(closest, float(np.linalg.norm(w.position - robot.xy)))
        assert closest > BODY.radius + 0.24  # never touching (person radius 0.24 m)
    finally:
        scene.close()


def test_distractors_look_alike_only_in_hard_mode():
    scene, task = _task(2, distractors=3, shirt="blue")
    try:
        target = _shirt_rgba(scene.client, task.body_ids[0])
        assert target == tuple(round(v, 3) for v in PALETTE["blue"])
        others = {_shirt_rgba(scene.client, b) for b in task.body_ids[1:]}
        assert len(others) == 3 and target not in others
        assert "blue shirt" in task.instruction or "in blue" in task.instruction or "blue top" in task.instruction
    finally:
        scene.close()
    scene, task = _task(2, distractors=3, shirt="blue", hard=True)
    try:
        assert {_shirt_rgba(scene.client, b) for b in task.body_ids} == {tuple(round(v, 3) for v in PALETTE["blue"])}
    finally:
        scene.close()


def test_start_sees_the_target_in_the_band():
    for seed in range(3):
        scene, task = _task(seed)
        try:
            assert task.target_in_view(task.start)
            assert 1.0 <= task.distance_to_goal(task.start.xy) <= 3.0
            # facing away, it is out of view
            away = Pose(task.start.x, task.start.y, 0.0, task.start.yaw + math.pi)
            assert not task.target_in_view(away)
        finally:
            scene.close()


def test_tracking_rate_is_the_following_share_and_the_verdict_judges_the_end():
    scene, task = _task(4, distractors=0)
    try:
        for k in range(1, 300):  # the robot stands still: the person walks out of the band
            task.update(RobotState(k * DT, task.start))
        m = task.episode_metrics(np.zeros(1), np.zeros((1, 4)), [])
        follow = following(np.array(task.distance_log), np.array(task.visible_log), 1.0, 3.0)
        assert m["tracking_rate"] == pytest.approx(tracking_rate(follow))
        assert 0.0 < m["tracking_rate"] < 1.0  # followed at first (in view, in the band), then lost
        state = RobotState(300 * DT, task.start)
        assert task.verdict(state, "stop") is None  # a stop plan is waiting, not the end
        outcome, reason = task.verdict(state, "time_up")
        assert outcome == (Outcome.SUCCESS if task.following_now() else Outcome.LOST_TARGET), reason
        # the same end state with the target in the band and in view is a success
        task.distance_log[-1], task.visible_log[-1] = 2.0, True
        assert task.verdict(state, "time_up")[0] == Outcome.SUCCESS
        task.visible_log[-1] = False
        assert task.verdict(state, "time_up")[0] == Outcome.LOST_TARGET
    finally:
        scene.close()


def test_bad_config():
    with pytest.raises(ConfigError, match="follow_distance must lie in the band"):
        validate({"task": {"type": "tracking", "band": [1.0, 3.0], "follow_distance": 4.0}})
    with pytest.raises(ConfigError, match=r"task\.distractors"):
        validate({"task": {"type": "tracking", "distractors": -1}})
    scene = scenes.make(SCENE, 0)
    try:
        with pytest.raises(TaskSetupError, match="shirt colour 'mauve'"):
            tasks.make(TrackingTaskConfig(shirt="mauve"), scene, BODY, np.random.default_rng(0))
    finally:
        scene.close()


def test_expert_follows_with_distractors():
    cfg = validate(
        {
            "seed": 0,
            "scene": SCENE.model_dump(),
            "task": {"type": "tracking", "distractors": 2, "speed": [0.4, 0.5], "follow_distance": 1.3},
            "runner": {"max_time_s": 30, "stuck_time_s": 30},
        }
    )
    rec = run_episode(cfg, 0)
    assert rec.outcome in (Outcome.SUCCESS, Outcome.LOST_TARGET), rec.reason
    assert rec.metrics["sim_time"] == pytest.approx(30.0, abs=0.05)  # it ran the full time
    assert rec.metrics["tracking_rate"] >= 0.7
    assert rec.metrics["collided"] == 0.0
    assert rec.metrics["target_walked"] > 0.4 * 30 * 0.8
