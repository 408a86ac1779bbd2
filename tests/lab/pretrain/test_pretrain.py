"""navlab pretrain: the config, a tiny end-to-end run whose towers NavFoM loads, resume equality, the CLI."""

from __future__ import annotations

import argparse
import json
import shutil
from pathlib import Path

import pytest
import torch
import yaml
from safetensors.torch import load_file

from lab.config import ConfigError
from lab.navfom.config import NavFoMConfig
from lab.pretrain.config import PretrainConfig, load_pretrain_config
from lab.pretrain.corpus import build_corpus
from lab.pretrain.train import pretrain

TINY = {
    "corpus": {"kinds": ["studio"], "scenes_per_kind": 1, "views": 4, "train_shards": 1, "eval_shards": 1},
    "siglip": {"steps": 3, "batch_size": 4, "warmup_steps": 1},
    "dinov2": {"steps": 3, "batch_size": 4, "warmup_steps": 1},
    "threads": 1,
    "log_every": 1,
    "eval_every": 2,
    "ckpt_every": 2,
}


def _cfg(out: Path, steps: int = 3) -> PretrainConfig:
    raw = json.loads(json.dumps(TINY))
    raw["out"] = str(out)
    for stage in ("siglip", "dinov2"):
        raw[stage]["steps"] = steps
    return PretrainConfig.model_validate(raw)


@pytest.fixture(scope="module")
def corpus(tmp_path_factory) -> Path:
    root = tmp_path_factory.mktemp("pretrain_corpus")
    list(build_corpus(_cfg(root).corpus, root))
    return root


def _run_dir(tmp: Path, corpus: Path, name: str) -> Path:
    out = tmp / name
    shutil.copytree(corpus, out / "corpus")
    return out


def _weights(out: Path) -> dict[str, torch.Tensor]:
    files = {
        "dinov2": out / "towers/dinov2/model.safetensors",
        "siglip": out / "towers/siglip/model.safetensors",
        "text": out / "towers/siglip_text/model.safetensors",
        "heads": out / "towers/siglip_text/heads.safetensors",
    }
    return {f"{k}.{n}": t for k, f in files.items() for n, t in load_file(str(f)).items()}


def test_defaults_are_the_tiny_towers_and_the_shipped_file():
    cfg = PretrainConfig()
    tiny = NavFoMConfig.preset("tiny")
    assert cfg.dinov2.tower == tiny.dinov2 and cfg.siglip.tower == tiny.siglip
    assert cfg.siglip.init_logit_bias == -10.0 and cfg.siglip.init_logit_scale == pytest.approx(2.302585)
    shipped = load_pretrain_config("experiments/pretrain/lab_towers.yaml")
    assert shipped.model_dump() == cfg.model_dump()
    # the close-up ablation is the shipped recipe with corpus.closeup alone changed
    closeup = load_pretrain_config("experiments/pretrain/lab_towers_closeup.yaml")
    assert closeup.corpus.closeup == 0.3
    same = closeup.model_copy(update={"name": cfg.name, "out": cfg.out, "corpus": shipped.corpus})
    assert same.model_dump() == cfg.model_dump()
    with pytest.raises(ConfigError, match=r"dinov2\.objectives"):
        load_pretrain_config("experiments/pretrain/lab_towers.yaml", ["dinov2.objectives=[mae]"])
    with pytest.raises(ConfigError, match=r"siglip\.lr_typo: unknown key"):
        load_pretrain_config("experiments/pretrain/lab_towers.yaml", ["siglip.lr_typo=1"])


def test_tiny_pretrain_writes_towers_navfom_loads(tmp_path, corpus):
    from transformers import Dinov2Model, SiglipTextModel, SiglipVisionModel

    from lab.navfom.vision import VisionEncoder
    from lab.pretrain.siglip_stage import load_siglip_text

    out = _run_dir(tmp_path, corpus, "run")
    summary = pretrain(_cfg(out), quiet=True)
    for stage in ("siglip", "dinov2"):
        assert summary[stage]["steps"] == 3 and summary[stage]["train_loss"] > 0
        assert (out / "checkpoints" / stage / "step-0000003").is_dir()
    assert summary["siglip"]["eval_i2t_top1"] >= 0 and "eval_student_object_category_acc" in summary["dinov2"]
    assert json.loads((out / "summary.json").read_text())["dinov2"]["towers"]["dinov2"].endswith("dinov2")
    assert list((out / "tb").glob("events.out.tfevents.*"))
    dino = Dinov2Model.from_pretrained(str(out / "towers/dinov2"), local_files_only=True)
    siglip = SiglipVisionModel.from_pretrained(str(out / "towers/siglip"), local_files_only=True)
    assert dino.config.patch_size == 8 and siglip.config.patch_size == 16
    text, tok, heads = load_siglip_text(out / "towers/siglip_text")
    assert isinstance(text, SiglipTextModel) and text.config.vocab_size == tok.vocab_size
    assert heads.image_proj.in_features == siglip.config.hidden_size
    # NavFoM's vision encoder reads the towers through its *_path fields
    config = NavFoMConfig.preset("tiny", dinov2_path=str(out / "towers/dinov2"), siglip_path=str(out / "towers/siglip"))
    enc = VisionEncoder(config, out_dim=8)
    feats = enc.features(torch.zeros(2, 128, 128, 3, dtype=torch.uint8))
    assert feats.shape == (2, 128, 16, 16)
    # a rerun of a finished run trains nothing and keeps the towers
    before = _weights(out)
    again = pretrain(_cfg(out), quiet=True, stage="dinov2")
    assert again["dinov2"]["train_loss"] == summary["dinov2"]["train_loss"]  # kept from the run that trained
    assert all(torch.equal(before[k], v) for k, v in _weights(out).items())
    # a corpus section that does not match the rendered corpus is refused
    other = _cfg(out).model_copy(update={"corpus": _cfg(out).corpus.model_copy(update={"seed": 5})})
    with pytest.raises(ConfigError, match=r"corpus\.seed: .* rendered with 0, the config says 5"):
        pretrain(other, quiet=True, stage="siglip")


def test_a_resumed_run_equals_a_straight_one(tmp_path, corpus):
    straight = _run_dir(tmp_path, corpus, "straight")
    pretrain(_cfg(straight, steps=4), quiet=True)
    resumed = _run_dir(tmp_path, corpus, "resumed")
    part = pretrain(_cfg(resumed, steps=4), quiet=True, until=2)
    assert part["siglip"]["stopped_at"] == 2 and part["dinov2"]["stopped_at"] == 2
    assert not (resumed / "towers").exists()
    pretrain(_cfg(resumed, steps=4), quiet=True)
    a, b = _weights(straight), _weights(resumed)
    assert a.keys() == b.keys()
    for key in a:
        assert torch.equal(a[key], b[key]), key


def test_cli_runs_a_stage_and_reports_bad_configs(tmp_path, capsys):
    from lab.pretrain import cli

    good = tmp_path / "tiny.yaml"
    good.write_text(yaml.safe_dump({**TINY, "out": str(tmp_path / "cli")}))
    assert cli.main([str(good), "--stage", "corpus", "--quiet"]) == 0
    assert sorted(p.name for p in (tmp_path / "cli/corpus").glob("*.npz")) == ["eval-00000.npz", "train-00000.npz"]
    bad = tmp_path / "bad.yaml"
    bad.write_text("dinov2:\n  steps: 0\n")
    p = argparse.ArgumentParser()
    cli.add_parser(p.add_subparsers(dest="command"))
    assert cli.run(p.parse_args(["pretrain", str(bad)])) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err == ["error: dinov2.steps: must be >= 1, got 0"]
    missing = tmp_path / "nocorpus.yaml"
    missing.write_text(yaml.safe_dump({**TINY, "out": str(tmp_path / "empty")}))
    assert cli.main([str(missing), "--stage", "siglip", "--quiet"]) == 2
    assert "corpus: 1 train shard(s) missing" in capsys.readouterr().err


def test_a_corpus_from_before_closeups_reads_as_closeup_zero(tmp_path):
    from lab.pretrain.train import CORPUS_SPEC, check_corpus, corpus_spec

    cfg = _cfg(tmp_path)
    old = corpus_spec(cfg)
    del old["closeup"]  # written before the field existed: rendered without close-ups
    (tmp_path / CORPUS_SPEC).write_text(json.dumps(old))
    check_corpus(cfg, tmp_path)
    closer = cfg.model_copy(update={"corpus": cfg.corpus.model_copy(update={"closeup": 0.3})})
    with pytest.raises(ConfigError, match=r"corpus\.closeup: .* rendered with 0\.0, the config says 0\.3"):
        check_corpus(closer, tmp_path)


def test_instance_heads_and_category_balance_train_and_report_held_out_accuracy(tmp_path, corpus):
    from transformers import Dinov2Model

    out = _run_dir(tmp_path, corpus, "instance")
    cfg = _cfg(out)
    dinov2 = cfg.dinov2.model_copy(update={"objectives": ["dense", "instance"], "category_balance": 0.5})
    summary = pretrain(cfg.model_copy(update={"dinov2": dinov2}), quiet=True, stage="dinov2")["dinov2"]
    assert summary["exported"] == "student" and summary["train_instance_category"] > 0
    for key in ("eval_student_instance_category_acc", "eval_student_instance_colour_acc"):
        assert 0.0 <= summary[key] <= 1.0
    dino = Dinov2Model.from_pretrained(str(out / "towers/dinov2"), local_files_only=True)
    assert dino.config.hidden_size == cfg.dinov2.tower["hidden_size"]
