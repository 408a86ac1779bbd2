"""Point-goal and object-goal tasks on a generated apartment: goals, starts, instructions, oracles."""

from __future__ import annotations

import math

import numpy as np
import pytest

import scenes
from lab import tasks
from lab.tasks.base import BodySpec, TaskSetupError
from lab.tasks.config import ObjectGoalTaskConfig, PointGoalTaskConfig
from lab.types import Family
from scenes.indoor.config import IndoorSceneConfig

pytestmark = pytest.mark.episodes  # runs whole episodes, sweeps or studies

RADIUS = BodySpec(0.25)  # a wheeled-robot-sized disc


@pytest.fixture(scope="module")
def scene():
    s = scenes.make(IndoorSceneConfig(seed=5), 0)
    yield s
    s.close()


def test_object_goal_named_target(scene):
    label = scene.objects[0].label
    task = tasks.make(ObjectGoalTaskConfig(target=label, min_distance=2.0), scene, RADIUS, np.random.default_rng(0))
    assert task.instruction == f"go to the {label}"
    assert all(o.label == label for o in task.targets)
    d0 = task.distance_to_goal(task.start.xy)
    assert math.isfinite(d0) and d0 >= 2.0
    # the expert's path ends inside the success region, and the oracle's shortest length is d0 - radius
    end = task.oracle().path(task.start.xy)[-1]
    assert task.in_goal(end)
    assert task.oracle().shortest_path_length(task.start.xy) == pytest.approx(d0 - 1.0)
    # a point on the footprint's edge is within the radius; the start is not
    assert not task.in_goal(task.start.xy)


def test_object_goal_random_target_is_seeded(scene):
    a = tasks.make(ObjectGoalTaskConfig(), scene, RADIUS, np.random.default_rng(3))
    b = tasks.make(ObjectGoalTaskConfig(), scene, RADIUS, np.random.default_rng(3))
    assert a.instruction == b.instruction and a.start == b.start


def test_unknown_object_raises_setup_error(scene):
    with pytest.raises(TaskSetupError, match="no 'golden unicorn'"):
        tasks.make(ObjectGoalTaskConfig(target="golden unicorn"), scene, RADIUS, np.random.default_rng(0))


def test_point_goal_distance_band_and_instruction(scene):
    cfg = PointGoalTaskConfig(min_distance=3.0, max_distance=8.0)
    task = tasks.make(cfg, scene, RADIUS, np.random.default_rng(1))
    d = task.distance_to_goal(task.start.xy)
    assert 3.0 <= d <= 8.0
    assert task.distance_to_goal(task.goal) == pytest.approx(0.0, abs=0.06)
    assert task.instruction.startswith("go to the point")
    # the instruction states the goal in the start frame
    fwd, left = (float(v) for v in task.instruction.split()[4:9:4])
    c, s = math.cos(task.start.yaw), math.sin(task.start.yaw)
    gx = task.start.x + c * fwd - s * left
    gy = task.start.y + s * fwd + c * left
    assert math.hypot(gx - task.goal[0], gy - task.goal[1]) < 0.1


def _unseen_start(scene, cfg):
    """A camera-view object-goal task (front camera) whose object is out of view at the start."""
    from lab.tasks.visibility import DEFAULT_RIG

    body = BodySpec(0.25, rig=DEFAULT_RIG)
    for seed in range(6):
        task = tasks.make(cfg, scene, body, np.random.default_rng(seed))
        if not task.search.in_view(task.start):
            return task
    pytest.fail("every start sees its object")


def test_object_goal_camera_expert_explores_before_it_sees_the_object(scene):
    cfg = ObjectGoalTaskConfig(expert_view="cameras", min_distance=2.0, search="frontier")
    task = _unseen_start(scene, cfg)
    assert task.search.seen == [] and task.search.approach is None and not task.search.looking_around
    # Unseen: the path leads to a frontier of the seen floor, not along the map's shortest path to the object.
    path = task.oracle().path(task.start.xy)
    assert not task.in_goal(path[-1])
    assert task.search.frontiers()[tuple(scene.occupancy.to_cell(path[-1]))]
    # Success and SPL still measure the object itself.
    assert task.distance_to_goal(task.start.xy) >= 2.0
    assert not task.oracle().at_goal(task.start.xy)


def test_object_goal_look_around_turns_left_a_full_circle_then_explores(scene):
    from lab.policies.config import ExpertPolicyConfig
    from lab.policies.expert import TURN_STEP, ExpertPolicy
    from lab.tasks.visibility import DEFAULT_RIG
    from lab.types import Observation, Pose

    task = _unseen_start(scene, ObjectGoalTaskConfig(expert_view="cameras", min_distance=2.0))
    search = task.search
    assert search.looking_around and search.turned == 0.0
    expert = ExpertPolicy(ExpertPolicyConfig(), Family.INDOOR, 0)
    expert.reset(task.instruction, None, task.oracle())
    pose, t = task.start, 0.0
    # Unseen, the expert turns left on the spot: zero positions, yaw 15, 30, ... 90 degrees.
    plan = expert.act(Observation(t, (), task.instruction, DEFAULT_RIG, pose))
    assert np.allclose(plan.points[:, :3], 0.0)
    assert plan.points[:, 3] == pytest.approx(np.minimum(np.arange(1, 9) * TURN_STEP, math.pi / 2), abs=1e-6)
    # Right turns do not count towards the circle; left turns do, until the full circle hands over.
    left = 0.0
    for k in range(1, 200):
        if not search.looking_around:
            break
        t += 0.1
        step = math.radians(5) if k % 10 else -math.radians(20)
        left += max(step, 0.0)
        pose = Pose(pose.x, pose.y, pose.z, pose.yaw + step)
        search.follow(pose, t)
    assert search.turned == pytest.approx(left)
    if search.approach is None:  # a full circle saw nothing: the frontiers take over
        assert search.turned >= 2 * math.pi
        path = task.oracle().path(pose.xy)
        assert search.frontiers()[tuple(scene.occupancy.to_cell(path[-1]))]
    else:  # the turn brought the object into view: the path now leads to it
        assert search.turned < 2 * math.pi
        assert task.in_goal(task.oracle().path(pose.xy)[-1])


def test_object_goal_camera_expert_is_for_ground_bodies(scene):
    with pytest.raises(TaskSetupError, match="ground bodies"):
        uav = BodySpec(0.25, Family.UAV)
        tasks.make(ObjectGoalTaskConfig(expert_view="cameras"), scene, uav, np.random.default_rng(0))


def test_object_goal_camera_expert_reaches_the_object():
    from lab.config import validate
    from lab.runner.episode import run_episode
    from lab.types import Outcome

    scene_cfg = {"type": "indoor", "rooms": 1, "size": [6.0, 5.0], "furniture_per_room": 4}
    cfg = validate({"seed": 3, "scene": scene_cfg, "task": {"type": "object_goal", "expert_view": "cameras"}})
    rec = run_episode(cfg, 0)
    assert rec.outcome == Outcome.SUCCESS, rec.reason
    assert 0.3 < rec.metrics["spl"] <= 1.0


def test_object_goal_camera_expert_stop_margin_reaches_seen_objects(scene):
    from lab.policies.config import ExpertPolicyConfig
    from lab.policies.expert import ExpertPolicy

    task = _unseen_start(scene, ObjectGoalTaskConfig(expert_view="cameras", min_distance=2.0))
    ExpertPolicy(ExpertPolicyConfig(stop_margin=0.45), Family.INDOOR, 0).reset(task.instruction, None, task.oracle())
    assert task.search.goal.goal_radius == pytest.approx(0.55)
    # An object seen after the expert's reset gets an approach oracle with the expert's margin too.
    near = min(task.targets, key=lambda o: float(o.footprint_distance(task.start.xy)))
    task.search.seen = [near]
    task.search.approach = task.search._approach_oracle([near])
    assert task.search.approach.goal_radius == pytest.approx(0.55)
    assert task.distance_to_goal(task.start.xy) >= 2.0  # success still measures the 1 m radius
