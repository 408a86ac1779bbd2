"""Replay: recorded plans come back exactly, from the recorder and from a run's episode file."""

from __future__ import annotations

import numpy as np
import pytest

from lab.config import validate
from lab.policies import make
from lab.policies.replay import ReplayRecorder, read_replay, recording_from_episode, write_replay
from lab.results.artifacts import save_trajectories
from lab.runner.episode import run_episode
from lab.types import ALPHA_TASK, Family, Observation, Pose, Rig
from tests.lab.runner.conftest import EASY

pytestmark = pytest.mark.episodes  # runs whole episodes, sweeps or studies


def test_replay_reproduces_the_recorded_plans_and_episode_exactly(tmp_path):
    recorder = ReplayRecorder("expert")
    source = run_episode(validate(EASY), 0, wrap_policy=recorder.wrap)
    rec = recorder.recording()
    assert len(rec.plans) == source.metrics["plans"] - 1  # the final stop plan is the episode's end, left out
    path = write_replay(tmp_path / "plans.npz", rec)
    back = read_replay(path)
    assert np.array_equal(back.plans, rec.plans) and back.family == Family.INDOOR

    policy = make(validate({"policy": {"type": "replay", "file": str(path)}}).policy, Family.INDOOR, 0)
    policy.reset("", Rig(()))
    for k in range(len(rec.plans)):
        obs = Observation(0.5 * k, (), "", Rig(()), Pose(1.0, -2.0, 0.0, 0.7))
        assert np.array_equal(policy.act(obs).points, rec.plans[k])  # bit for bit
    assert policy.act(obs).is_stop()

    # the same body in the same world replaying the expert's plans drives the expert's episode, bit for bit
    replayed = run_episode(validate({**EASY, "policy": {"type": "replay", "file": str(path)}}), 0)
    assert replayed.outcome == source.outcome
    assert np.array_equal(replayed.arrays["executed"], source.arrays["executed"])

    # and from the run's saved episode file (world-frame plans), back to body frames
    save_trajectories(source, tmp_path / "00000.npz")
    again = recording_from_episode(tmp_path / "00000.npz", "indoor")
    assert np.allclose(again.plans[: len(rec.plans)], rec.plans, atol=1e-9)


def test_alpha_scaling_maps_a_ground_recording_onto_the_uav(tmp_path):
    from lab.policies.replay import Recording

    plans = np.tile(np.array([[0.5, 0.1, 0.0, 0.2]]), (1, 8, 1))
    path = write_replay(tmp_path / "r.npz", Recording(plans, np.zeros(1), (True, True, False, True), Family.INDOOR))
    cfg = validate({"robot": {"type": "uav"}, "policy": {"type": "replay", "file": str(path), "scale": "alpha"}})
    policy = make(cfg.policy, Family.UAV, 0)
    policy.reset("", Rig(()))
    got = policy.act(Observation(0.0, (), "", Rig(()), Pose(), Family.UAV)).points[0]
    ratio = np.asarray(ALPHA_TASK[Family.UAV]) / np.asarray(ALPHA_TASK[Family.INDOOR])
    assert np.allclose(got, np.array([0.5, 0.1, 0.0, 0.2]) * ratio)  # z stays 0: the UAV holds its altitude
