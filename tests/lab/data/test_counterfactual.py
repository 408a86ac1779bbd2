"""Counterfactual instructions: the same frames labelled by the camera-view expert for another object."""

from __future__ import annotations

import math

import numpy as np
import pytest
import yaml

import scenes
from lab import tasks
from lab.data.counterfactual import CounterfactualLabeler, other_labels
from lab.policies.config import ExpertPolicyConfig
from lab.policies.expert import ExpertPolicy
from lab.tasks.base import BodySpec
from lab.tasks.config import ObjectGoalTaskConfig
from lab.tasks.visibility import DEFAULT_RIG
from lab.training.samples import held_out
from lab.types import Family, Observation, Pose
from scenes.indoor.config import IndoorSceneConfig

pytestmark = pytest.mark.episodes  # runs whole episodes, sweeps or studies


@pytest.fixture(scope="module")
def studio():
    s = scenes.make(IndoorSceneConfig(seed=3, rooms=1, size=(6.0, 5.0), furniture_per_room=4), 0)
    yield s
    s.close()


def _episode(studio):
    body = BodySpec(0.25, rig=DEFAULT_RIG)
    task = tasks.make(ObjectGoalTaskConfig(expert_view="cameras"), studio, body, np.random.default_rng(0))
    expert = ExpertPolicy(ExpertPolicyConfig(), Family.INDOOR, 0)
    return task, expert


def test_other_labels_exclude_the_target_and_are_seeded(studio):
    task, _ = _episode(studio)
    labels = other_labels(studio, task.label, 2, np.random.default_rng(1))
    assert len(labels) == 2 and task.label not in labels and len(set(labels)) == 2
    assert labels == other_labels(studio, task.label, 2, np.random.default_rng(1))
    assert other_labels(studio, task.label, 0, np.random.default_rng(1)) == []


def test_labeler_turns_left_until_its_object_is_in_view_then_heads_for_it(studio):
    task, expert = _episode(studio)
    label = other_labels(studio, task.label, 1, np.random.default_rng(0))[0]
    lab = CounterfactualLabeler(studio, task.search, expert, label, task.start, DEFAULT_RIG)
    assert lab.instruction == f"go to the {label}" and lab.search.look_around
    target = studio.find_objects(label)[0]
    # Facing away from the object (and not seeing it): the left turn on the spot.
    away = math.atan2(task.start.y - target.position[1], task.start.x - target.position[0])
    pose = Pose(task.start.x, task.start.y, task.start.z, away)
    if not lab.search.in_view(pose) and lab.search.approach is None:
        plan = lab.label(Observation(0.5, (), lab.instruction, DEFAULT_RIG, pose))
        assert np.allclose(plan.points[:, :3], 0.0) and plan.points[0, 3] > 0
    # Facing it from a free cell with it in view: the plan moves towards it, not on the spot.
    facing = None
    for r in np.linspace(2.4, 3.6, 7):
        for a in np.linspace(0, 2 * math.pi, 24, endpoint=False):
            xy = np.asarray(target.position[:2]) + r * np.array([math.cos(a), math.sin(a)])
            yaw = math.atan2(target.position[1] - xy[1], target.position[0] - xy[0])
            p = Pose(float(xy[0]), float(xy[1]), task.start.z, yaw)
            if lab.search.free[tuple(studio.occupancy.to_cell(xy))] and lab.search.in_view(p):
                facing = p
                break
        if facing is not None:
            break
    assert facing is not None
    plan = lab.label(Observation(1.0, (), lab.instruction, DEFAULT_RIG, facing))
    end = facing.to_world(plan.points[-1:])[0]
    assert np.linalg.norm(plan.points[-1, :2]) > 0.3  # it drives
    closer = float(target.footprint_distance(end[None, :2])[0])
    assert closer < float(target.footprint_distance(facing.xy[None])[0]) - 0.2
    assert len(lab.plans) in (1, 2)
    # The episode's own oracle is untouched: it still searches for the episode's object.
    assert task.search.targets != lab.search.targets


def test_collection_stores_copies_with_the_same_frames_and_other_labels(tmp_path):
    from lab.data.collect import collect
    from lab.data.config import load_collect_config
    from lab.data.shards import read_table
    from lab.testing.datasets import TINY_EXPERIMENT

    exp = {**TINY_EXPERIMENT, "scene": {"type": "indoor", "rooms": 1, "size": [6.0, 5.0], "furniture_per_room": 4}}
    exp["task"] = {**exp["task"], "expert_view": "cameras"}
    (tmp_path / "studio.yaml").write_text(yaml.safe_dump(exp))
    cfg = {
        "name": "cf",
        "out": str(tmp_path / "data"),
        "sources": [{"name": "studio", "experiment": "studio.yaml", "episodes": 1, "seed": 1000}],
        "rig": {"cameras": [1, 1], "size": [64, 64]},
        "qa": {"image_per_episode": 0, "video_per_episode": 0},
        "counterfactual": {"instructions": 1},
    }
    (tmp_path / "c.yaml").write_text(yaml.safe_dump(cfg))
    collect(*load_collect_config(str(tmp_path / "c.yaml")), quiet=True)
    steps = read_table(tmp_path / "data", "steps").to_pylist()
    own = [s for s in steps if s["episode"] == "studio/0"]
    copy = [s for s in steps if s["episode"] == "studio/0~1"]
    assert len(own) == len(copy) > 2 and len(steps) == 2 * len(own)
    assert [s["images"] for s in own] == [s["images"] for s in copy]  # the same frames
    assert [s["pose"] for s in own] == [s["pose"] for s in copy]
    assert own[0]["instruction"] != copy[0]["instruction"] and copy[0]["instruction"].startswith("go to the ")
    assert np.allclose(own[-1]["waypoints"], 0.0)  # the episode ends with its expert's stop
    assert any(not np.allclose(a["waypoints"], b["waypoints"]) for a, b in zip(own, copy, strict=True))
    eps = read_table(tmp_path / "data", "episodes").to_pylist()
    assert [e["episode"] for e in eps] == ["studio/0"] and eps[0]["steps"] == len(steps)


def test_copies_share_their_episodes_split():
    keys = [f"src/{i}" for i in range(200)]
    assert all(held_out(k + "~2", 0.3) == held_out(k, 0.3) for k in keys)
    assert 20 < sum(held_out(k, 0.3) for k in keys) < 100
