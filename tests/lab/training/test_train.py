"""navlab train: the co-training loop, its schedule, checkpoints and resume, and torchrun data parallelism."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import torch
import yaml

from lab.testing.datasets import collect_tiny
from lab.training.config import TrainConfig
from lab.training.loop import draw_batch, family_shares, lr_factor, train
from lab.training.samples import SampleIndex


@pytest.fixture(scope="module")
def dataset(tmp_path_factory) -> Path:
    return collect_tiny(tmp_path_factory.mktemp("train_data"), episodes=3)


def _cfg(dataset: Path, out: Path, **kw) -> TrainConfig:
    base = dict(data=[str(dataset)], out=str(out), steps=2, batch_size=4, warmup_steps=1, log_every=1, threads=1)
    base.update(val_every=1000, ckpt_every=1000, val_fraction=0.0)
    base.update(kw)
    return TrainConfig(**base)


def test_schedule_warms_up_then_decays_to_the_floor():
    assert lr_factor(0, 10, 100, 0.1) == pytest.approx(0.1)
    assert lr_factor(9, 10, 100, 0.1) == pytest.approx(1.0)
    assert lr_factor(55, 10, 100, 0.1) == pytest.approx(0.55)  # half way down the cosine
    assert lr_factor(100, 10, 100, 0.1) == pytest.approx(0.1)


def test_samples_follow_bats_and_the_episode_history(dataset):
    index = SampleIndex([dataset], budget=400, val_fraction=0.0)
    nav = index.nav["train"]
    assert len(nav) == sum(1 for _ in nav) and index.qa["train"]
    for spec in nav:
        n = len(spec.current)
        kept = len(spec.history) // n
        assert 65 * n + 5 * n * kept <= 400  # the deterministic sampler never exceeds the budget
        assert all(t < spec.current[0][1] for _, t, _ in spec.history)  # history is strictly earlier
    # late steps of a long episode drop history under a small budget
    assert any(len(s.history) // len(s.current) < s.current[0][1] for s in nav)


def test_source_sampling_weighs_every_source_the_same(dataset, tmp_path):
    index = SampleIndex([dataset, dataset], budget=400, val_fraction=0.0)
    assert index.sources == [(0, "flat"), (1, "flat")]  # a source is (dataset, source name)
    n = len(index.nav["train"])
    assert index.nav_source["train"].count(0) == index.nav_source["train"].count(1) == n // 2
    # make source 0 a single sample beside n - 1 of source 1: by step it is drawn 1 / n of the time, by source half
    index.nav_source["train"] = [0] + [1] * (n - 1)
    index._groups.clear()
    first = index.nav["train"][0]
    shares = {}
    for sampling in ("step", "source"):
        cfg = _cfg(dataset, tmp_path / sampling, batch_size=64, qa_fraction=0.0, sampling=sampling)
        drawn = [s for step in range(20) for s in draw_batch(index, cfg, step, 0)]
        shares[sampling] = sum(s is first for s in drawn) / len(drawn)
    assert shares["step"] < 0.05 and 0.4 < shares["source"] < 0.6


def test_source_weights_draw_a_family_s_sources_more_often(dataset, tmp_path):
    import dataclasses

    index = SampleIndex([dataset, dataset], budget=400, val_fraction=0.0)
    n = len(index.nav["train"])
    index.nav_source["train"] = [0] + [1] * (n - 1)  # source 0: one sample, made a car's
    index.nav["train"][0] = dataclasses.replace(index.nav["train"][0], family="car")
    index._groups.clear()
    assert index.source_families("train") == ["car", "indoor"]
    first = index.nav["train"][0]
    cfg = _cfg(dataset, tmp_path, batch_size=64, qa_fraction=0.0, sampling="source", source_weights={"car": 3})
    drawn = [s for step in range(20) for s in draw_batch(index, cfg, step, 0)]
    assert 0.70 < sum(s is first for s in drawn) / len(drawn) < 0.80  # 3 / (3 + 1)
    assert [id(s) for s in draw_batch(index, cfg, 5, 0)] == [id(s) for s in draw_batch(index, cfg, 5, 0)]
    assert family_shares(index, cfg) == {"car": 0.75, "indoor": 0.25}
    by_step = _cfg(dataset, tmp_path, sampling="step")
    assert family_shares(index, by_step) == {"car": round(1 / n, 4), "indoor": round(1 - 1 / n, 4)}
    with pytest.raises(ValueError, match="source_weights needs sampling: source"):
        _cfg(dataset, tmp_path, source_weights={"car": 3})
    with pytest.raises(ValueError):
        _cfg(dataset, tmp_path, sampling="source", source_weights={"boat": 3})
    with pytest.raises(ValueError):
        _cfg(dataset, tmp_path, sampling="source", source_weights={"car": 0})


def test_two_steps_train_and_lower_the_nav_loss_on_a_fixed_batch(dataset, tmp_path):
    cfg = _cfg(dataset, tmp_path / "run", steps=8, lr=3e-3, warmup_steps=1)
    from lab.training.batch import FrameFeatures, build_batch
    from lab.training.loop import build_model

    summary = train(cfg, quiet=True)
    assert (tmp_path / "run" / "model" / "model.safetensors").is_file()
    assert summary["steps"] == 8 and summary["samples_per_s"] > 0
    assert list((tmp_path / "run" / "tb").glob("events.out.tfevents.*"))
    # the trained model fits the first batch better than its initialisation
    from lab.navfom.model import NavFoM

    index = SampleIndex([dataset], budget=cfg.budget)
    specs = [s for s in draw_batch(index, cfg, 0, 0) if hasattr(s, "waypoints")]
    losses = []
    for model in (build_model(cfg), NavFoM.from_pretrained(tmp_path / "run" / "model")):
        feats = FrameFeatures([dataset], None, model.vision)
        with torch.no_grad():
            losses.append(float(model.loss(build_batch(model, specs, feats))["nav_loss"]))
    assert losses[1] < 0.8 * losses[0]


def test_resumed_run_ends_with_the_weights_of_a_straight_run(dataset, tmp_path):
    straight = train(_cfg(dataset, tmp_path / "a", steps=4, ckpt_every=2), quiet=True)
    interrupted = train(_cfg(dataset, tmp_path / "b", steps=4, ckpt_every=2), quiet=True, until=2)
    assert interrupted["stopped_at"] == 2 and not (tmp_path / "b" / "model").exists()
    resumed = train(_cfg(dataset, tmp_path / "b", steps=4, ckpt_every=2), quiet=True)
    from safetensors.torch import load_file

    wa = load_file(tmp_path / "a" / "model" / "model.safetensors")
    wb = load_file(tmp_path / "b" / "model" / "model.safetensors")
    assert wa.keys() == wb.keys()
    assert max(float((wa[k] - wb[k]).abs().max()) for k in wa) < 1e-5
    assert resumed["loss"] == pytest.approx(straight["loss"], rel=1e-4)


def test_feature_cache_gives_the_loss_of_encoding_images(dataset, tmp_path):
    from lab.data.features import build_cache
    from lab.training.batch import FrameFeatures, build_batch
    from lab.training.loop import build_model

    cfg = _cfg(dataset, tmp_path / "c")
    model = build_model(cfg)
    index = SampleIndex([dataset], budget=cfg.budget)
    specs = draw_batch(index, cfg, 0, 0)
    cache = build_cache(dataset, model, quiet=True)
    with torch.no_grad():
        a = model.loss(build_batch(model, specs, FrameFeatures([dataset], [cache], model.vision)))
        b = model.loss(build_batch(model, specs, FrameFeatures([dataset], None, model.vision)))
    # float16 storage of the pooled features: equal to ~1e-3 relative
    assert float(a["loss"]) == pytest.approx(float(b["loss"]), rel=5e-3)
    assert cache.fine.shape[0] == int(cache.offsets[-1])


def test_torchrun_two_cpu_processes_train_with_gloo(dataset, tmp_path):
    cfg = _cfg(dataset, tmp_path / "ddp", steps=2, threads=1)
    path = tmp_path / "train.yaml"
    path.write_text(yaml.safe_dump(cfg.model_dump(mode="json")))
    cmd = [sys.executable, "-m", "lab.cli", "train", str(path), "--nproc", "2", "--quiet"]
    res = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    assert res.returncode == 0, res.stderr[-2000:]
    summary = json.loads((tmp_path / "ddp" / "summary.json").read_text())
    assert summary["processes"] == 2 and summary["steps"] == 2
    assert np.isfinite(summary["loss"])


def test_nav_weights_are_stored_in_the_checkpoint_and_weigh_the_samples(dataset, tmp_path):
    from lab.navfom.model import NavFoM

    weights = {"indoor": (1.0, 5.0, 1.0, 2.0)}
    summary = train(_cfg(dataset, tmp_path / "w", steps=1, nav_weights=weights), quiet=True)
    model = NavFoM.from_pretrained(tmp_path / "w" / "model")
    assert model.config.nav_weights == weights and summary["nav_weights"] == {"indoor": [1.0, 5.0, 1.0, 2.0]}
    assert summary["family_shares"] == {"indoor": 1.0}
    sample = model.nav_sample(torch.zeros(1, model.llm.config.hidden_size), np.zeros((8, 4)), "indoor")
    assert sample.weight.tolist() == [1.0, 5.0, 1.0, 2.0]
    with pytest.raises(ValueError, match="nav_weights"):
        _cfg(dataset, tmp_path / "bad", nav_weights={"indoor": (1.0, -2.0, 1.0, 1.0)})


def test_fitted_alpha_task_is_stored_in_the_checkpoint_and_scales_the_targets(dataset, tmp_path):
    from lab.navfom.model import NavFoM
    from lab.training.alpha import fit_alpha_task

    summary = train(_cfg(dataset, tmp_path / "fit", steps=1, alpha_task="fit"), quiet=True)
    index = SampleIndex([dataset], budget=1024)
    expected = fit_alpha_task(
        ((s.family, s.waypoints) for s in index.nav["train"]), NavFoM.from_preset("tiny").config.alpha_task
    )
    model = NavFoM.from_pretrained(tmp_path / "fit" / "model")
    assert model.config.alpha_task == expected and summary["alpha_task"]["indoor"] == list(expected["indoor"])
    assert expected["indoor"] != (1.0, 0.433, 1.0, 2.09)  # this data's scales are not the paper's
    # the training target is the metric plan divided by the stored scales
    spec = index.nav["train"][0]
    sample = model.nav_sample(torch.zeros(1, model.llm.config.hidden_size), spec.waypoints, spec.family)
    np.testing.assert_allclose(
        sample.target.numpy() * np.asarray(expected[spec.family]), spec.waypoints, rtol=1e-5, atol=1e-6
    )
