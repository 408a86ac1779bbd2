"""The NavFoM policy adapter: frame cache, BATS per step, any rig, the family's scale and valid dims."""

from __future__ import annotations

import math

import numpy as np
import pytest

from lab import policies
from lab.navfom.policy_config import NavFoMPolicyConfig
from lab.types import ALPHA_TASK, Camera, Family, Frame, Observation, Pose, Rig, Waypoints


def _rig(azimuths_deg, size=64) -> Rig:
    return Rig(tuple(Camera(phi=math.radians(a), width=size, height_px=size) for a in azimuths_deg))


def _obs(rig: Rig, t: float, family=Family.INDOOR, seed=0) -> Observation:
    rng = np.random.default_rng(seed)
    frames = tuple(Frame(rng.integers(0, 256, (c.height_px, c.width, 3), dtype=np.uint8)) for c in rig.cameras)
    return Observation(t, frames, "go to the red chair", rig, Pose(1.0, 0.0, 0.0, 0.3), family)


def _policy(family=Family.INDOOR, **cfg):
    return policies.make(NavFoMPolicyConfig(**cfg), family, seed=0)


@pytest.fixture(scope="module")
def counted_policy():
    pol = _policy()
    calls = []
    encode = pol.model.encode_images

    def counting(images):
        calls.append(len(images))
        return encode(images)

    pol.model.encode_images = counting
    return pol, calls


def test_each_frame_is_encoded_once(counted_policy):
    pol, calls = counted_policy
    rig = _rig([0, 90, 180, 270])
    pol.reset("go to the red chair", rig)
    for step in range(6):
        wp = pol.act(_obs(rig, 0.5 * step, seed=step))
        assert isinstance(wp, Waypoints)
    assert calls == [4] * 6  # only the current four cameras, never the history
    assert pol.history_length == 6


def test_output_scaled_by_family_and_masked_to_valid_dims():
    rig = _rig([0])
    for family in (Family.INDOOR, Family.UAV, Family.CAR):
        pol = _policy(family)
        pol.reset("go", rig)
        wp = pol.act(_obs(rig, 0.0, family))
        alpha = np.asarray(ALPHA_TASK[family])
        assert np.all(np.abs(wp.points) <= alpha + 1e-6)
        if family is Family.UAV:
            assert np.any(wp.points[:, 2] != 0)
        else:
            assert np.all(wp.points[:, 2] == 0)
        assert wp.origin == Pose(1.0, 0.0, 0.0, 0.3)


def test_bats_keeps_tokens_within_budget_at_long_horizons():
    rig = _rig([0, 120, 240])
    pol = _policy(budget=600)
    pol.reset("go", rig)
    obs = _obs(rig, 0.0)
    for horizon in (0, 5, 20, 150, 400):
        pol.prefill_history(obs, horizon)
        pol.act(obs)
        assert pol.last_tokens <= 600
    keep_all = _policy(budget=1_000_000)
    keep_all.reset("go", rig)
    keep_all.prefill_history(obs, 150)
    keep_all.act(obs)
    assert keep_all.last_tokens == 3 * (65 + 5 * 150)


def test_mixed_resolutions_and_arbitrary_azimuths():
    rig = Rig((Camera(phi=0.0, width=64, height_px=48), Camera(phi=2.0, width=32, height_px=32), Camera(phi=-0.7)))
    pol = _policy()
    pol.reset("go", rig)
    wp = pol.act(_obs(rig, 0.0))
    assert wp.points.shape == (8, 4) and np.isfinite(wp.points).all()


def test_same_seed_same_plans():
    rig = _rig([0, 180])
    a, b = _policy(), _policy()
    a.reset("go", rig)
    b.reset("go", rig)
    for step in range(3):
        obs = _obs(rig, 0.5 * step, seed=step)
        assert np.array_equal(a.act(obs).points, b.act(obs).points)


def test_frames_must_match_the_rig():
    from lab.policies.base import PolicyError

    pol = _policy()
    pol.reset("go", _rig([0, 90]))
    with pytest.raises(PolicyError, match="1 frames for a rig of 2"):
        obs = _obs(_rig([0]), 0.0)
        pol.act(Observation(0.0, obs.frames, "go", _rig([0, 90]), Pose(), Family.INDOOR))


def test_checkpoint_directory_drives_the_same_plans_as_the_model_it_saved(tmp_path):
    from lab.navfom.model import NavFoM

    NavFoM.from_preset("tiny", seed=3).save_pretrained(tmp_path / "ckpt")
    rig = _rig([0, 90])
    from_dir = _policy(checkpoint=str(tmp_path / "ckpt"))
    from_preset = _policy(checkpoint=None, init_seed=3)
    for pol in (from_dir, from_preset):
        pol.reset("go", rig)
    obs = _obs(rig, 0.0)
    assert np.array_equal(from_dir.act(obs).points, from_preset.act(obs).points)


def test_missing_checkpoint_is_a_config_error(tmp_path):
    from lab.config import ConfigError, validate

    with pytest.raises(ConfigError, match=r"policy\.checkpoint: no NavFoM checkpoint"):
        validate({"policy": {"type": "navfom", "checkpoint": str(tmp_path)}})


def test_near_zero_plans_are_stop_but_turns_on_the_spot_are_not():
    pol = _policy(stop_distance=0.15, stop_yaw_deg=10.0)
    ground = (True, True, False, True)
    still = np.zeros((8, 4))
    still[:, 0] = np.linspace(0.01, 0.1, 8)
    assert pol._is_stop(still, ground)
    turn = still.copy()
    turn[:, 3] = np.linspace(0.1, 0.8, 8)  # the expert's turn in place: positions ~0, yaw up to 46 deg
    assert not pol._is_stop(turn, ground)
    far = still.copy()
    far[-1, 0] = 0.3
    assert not pol._is_stop(far, ground)
    assert not _policy(stop_distance=0.0)._is_stop(still, ground)


def test_shipped_checkpoint_is_the_default_and_loads():
    from lab.navfom.shipped import CHECKPOINTS

    pol = _policy(checkpoint="navfom-tiny")
    assert (CHECKPOINTS / "navfom-tiny" / "model.safetensors").stat().st_size < 10_000_000
    assert pol.budget == pol.model.config.budget  # the training budget travels with the checkpoint
    rig = _rig([0])
    pol.reset("go to the red chair", rig)
    assert pol.act(_obs(rig, 0.0)).points.shape == (8, 4)
