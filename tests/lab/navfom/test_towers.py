"""The vision towers pretrained on lab renders: shipped as transformers directories, loaded as real weights are."""

from __future__ import annotations

import pytest
import torch
from transformers import Dinov2Model, SiglipVisionModel

from lab.config import validate
from lab.navfom import NavFoM
from lab.navfom.config import NavFoMConfig
from lab.navfom.shipped import TOWERS, resolve_tower
from lab.runner.episode import run_episode
from lab.types import Outcome

pytestmark = pytest.mark.episodes  # runs whole episodes, sweeps or studies

MAX_BYTES = 40 * 2**20  # both towers together, as shipped


def test_shipped_towers_load_with_transformers_own_classes():
    dino = Dinov2Model.from_pretrained(TOWERS / "dinov2", local_files_only=True)
    siglip = SiglipVisionModel.from_pretrained(TOWERS / "siglip", local_files_only=True)
    tiny = NavFoMConfig.preset("tiny")
    assert dino.config.hidden_size == tiny.dinov2["hidden_size"] and dino.config.patch_size == 8
    assert siglip.config.hidden_size == tiny.siglip["hidden_size"] and siglip.config.patch_size == 16
    size = sum(p.stat().st_size for d in ("dinov2", "siglip") for p in (TOWERS / d).iterdir())
    assert size <= MAX_BYTES
    # NavFoM's own path (dinov2_path / siglip_path, by name) holds exactly these weights
    model = NavFoM.from_preset("tiny", dinov2_path="lab-dinov2", siglip_path="lab-siglip")
    for ours, theirs in ((model.vision.dino, dino), (model.vision.siglip, siglip)):
        for (name, a), (_, b) in zip(ours.state_dict().items(), theirs.state_dict().items(), strict=True):
            assert torch.equal(a, b), name
    assert resolve_tower("lab-dinov2") == str(TOWERS / "dinov2")


def test_the_candidate_tower_loads_as_the_shipped_one_does():
    # the 18000-step DINOv2 tower (docs/navfom.md, "What the tower calls furniture"), kept for the next closed loop
    path = TOWERS / "candidates" / "dinov2-steps18k"
    dino = Dinov2Model.from_pretrained(path, local_files_only=True)
    shipped = Dinov2Model.from_pretrained(TOWERS / "dinov2", local_files_only=True)
    assert dino.config.to_dict() | {"_name_or_path": ""} == shipped.config.to_dict() | {"_name_or_path": ""}
    model = NavFoM.from_preset("tiny", dinov2_path=str(path), siglip_path="lab-siglip")
    a, b = model.vision.dino.state_dict(), dino.state_dict()
    assert a.keys() == b.keys() and all(torch.equal(a[k], b[k]) for k in a)
    assert not torch.equal(
        a["embeddings.patch_embeddings.projection.weight"],
        shipped.state_dict()["embeddings.patch_embeddings.projection.weight"],
    )


def test_the_shipped_lab_tower_checkpoint_carries_the_shipped_towers():
    from lab.navfom.shipped import resolve_checkpoint

    model = NavFoM.from_pretrained(resolve_checkpoint("navfom-tiny-towers"))
    lab = NavFoM.from_preset("tiny", dinov2_path="lab-dinov2", siglip_path="lab-siglip")
    random = NavFoM.from_pretrained(resolve_checkpoint("navfom-tiny"))
    assert model.vision.encoder_fingerprint() == lab.vision.encoder_fingerprint()
    assert random.vision.encoder_fingerprint() != lab.vision.encoder_fingerprint()


def test_the_feature_cache_fingerprint_follows_the_tower_weights():
    random = NavFoM.from_preset("tiny").vision.encoder_fingerprint()
    lab = NavFoM.from_preset("tiny", dinov2_path="lab-dinov2", siglip_path="lab-siglip").vision.encoder_fingerprint()
    assert random != lab


def test_one_episode_with_navfom_configured_through_the_tower_paths():
    cfg = validate(
        {
            "seed": 2,
            "scene": {"type": "indoor", "rooms": 1, "size": [6.0, 5.0], "furniture_per_room": 4, "seed": 5},
            "robot": {"type": "wheeled"},
            "policy": {"type": "navfom", "checkpoint": None, "dinov2_path": "lab-dinov2", "siglip_path": "lab-siglip"},
            "task": {"type": "object_goal", "min_distance": 1.0},
            "runner": {"max_time_s": 3},
        }
    )
    rec = run_episode(cfg, 0)
    assert rec.outcome in set(Outcome) and rec.outcome != Outcome.POLICY_ERROR, rec.reason
    assert rec.metrics["plans"] >= 1


def test_bench_policy_times_both_towers_on_the_same_inputs():
    from lab.bench.policy import tower_costs

    costs = tower_costs(repeats=1, images=2)
    assert set(costs) == {"random towers", "lab towers"}  # same shapes, so the same cost up to noise
    for row in costs.values():
        assert 0.0 < row["encode_ms_per_image"] < 1e3 and 0.0 < row["step_4cam_ms"] < 1e4
