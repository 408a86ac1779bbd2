"""The shipped multi-body checkpoint ``navfom-multi``: it loads by name with the car's fitted scales and drives
the highway car from its six cameras."""

from __future__ import annotations

from pathlib import Path

import pytest

from lab.navfom.shipped import SHIPPED, checkpoint_fingerprint, resolve_checkpoint

ROOT = Path(__file__).resolve().parents[3]


def test_navfom_multi_resolves_and_carries_the_recipe_s_scales_and_weights():
    from lab.navfom.model import NavFoM

    assert "navfom-multi" in SHIPPED
    model = NavFoM.from_pretrained(resolve_checkpoint("navfom-multi"))
    # the planning head's scales fitted to the mixture (stage 3's alpha_task: fit): the car's plans reach 96.7 m
    assert model.config.alpha_task["car"] == pytest.approx((96.668, 13.537, 1.0, 0.456))
    assert model.config.nav_weights == {"car": (1.0, 10.0, 1.0, 10.0)}
    assert checkpoint_fingerprint("navfom-multi") != checkpoint_fingerprint("navfom-tiny-towers")
    # the vision towers stay frozen through the recipe: they are the shipped lab towers
    lab = NavFoM.from_preset("tiny", dinov2_path="lab-dinov2", siglip_path="lab-siglip")
    assert model.vision.encoder_fingerprint() == lab.vision.encoder_fingerprint()


@pytest.mark.episodes
def test_navfom_multi_drives_ten_seconds_of_highway_at_speed_on_the_road():
    from lab.config import load_experiment
    from lab.runner.episode import run_episode
    from lab.types import Outcome

    overrides = ["policy.type=navfom", "policy.checkpoint=navfom-multi", "policy.threads=1", "scene.duration=10"]
    cfg = load_experiment(ROOT / "experiments" / "driving_highway.yaml", [*overrides, "output.plot=false", "seed=1"])
    rec = run_episode(cfg, 0)
    assert rec.outcome == Outcome.SUCCESS, rec.reason
    assert rec.metrics["plans"] == 20  # every 0.5 s plan came from the model: 10 s at 2 Hz
    assert rec.metrics["dac"] == 1.0 and rec.metrics["nc"] == 1.0
    assert rec.metrics["mean_speed"] > 15.0  # highway speed (the expert drives about 22 m/s)
    assert rec.metrics["pdms"] > 0.9
