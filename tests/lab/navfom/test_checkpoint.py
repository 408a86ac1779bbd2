"""Checkpoints: exact save / load round trip, tied weights, and offline loading of local HF sub-models."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import torch
from transformers import (
    Dinov2Config,
    Dinov2Model,
    Qwen2Config,
    Qwen2ForCausalLM,
    SiglipVisionConfig,
    SiglipVisionModel,
)

from lab.navfom.checkpoint import CONFIG_FILE, WEIGHTS_FILE, resolved_config
from lab.navfom.config import NavFoMConfig
from lab.navfom.model import FrameTokens, NavFoM
from lab.navfom.tokenizer import build_tiny_tokenizer

INSTR = "go to the blue chair in the kitchen"
IMGS = np.random.default_rng(0).integers(0, 256, (2, 72, 96, 3), dtype=np.uint8)


def outputs(model: NavFoM) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor, str]:
    """Everything a caller sees: encoded tokens, a normalised plan, and a generated answer."""
    with torch.no_grad():
        fine, coarse = model.encode_images(IMGS)
        hist = [FrameTokens(0.0, 0.0, coarse[0]), FrameTokens(0.0, 1.5, coarse[1])]
        cur = [FrameTokens(1.0, 0.0, fine[0]), FrameTokens(1.0, 1.5, fine[1])]
        seq = model.build_nav_sequence(INSTR, hist, cur)[None]
        plan = model.plan(seq, torch.ones(seq.shape[:2], dtype=torch.long))
    answer = model.generate_answer("what is in the image ?", cur[:1], "image", max_new_tokens=3)
    return fine, coarse, plan, answer


def assert_same_weights(a: torch.nn.Module, b: torch.nn.Module) -> None:
    sa, sb = a.state_dict(), b.state_dict()
    assert sa.keys() == sb.keys()
    for k in sa:
        assert torch.equal(sa[k], sb[k]), k


@pytest.fixture(autouse=True)
def offline(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("HF_HUB_OFFLINE", "1")
    monkeypatch.setenv("TRANSFORMERS_OFFLINE", "1")


def test_round_trip_is_exact(tmp_path: Path) -> None:
    model = NavFoM.from_preset("tiny", seed=3).eval()
    with torch.no_grad():
        model.head[0].bias.add_(0.5)  # trained-looking weights, not the seed's
        model.tvi.e_base.mul_(3.0)
    model.save_pretrained(tmp_path)
    assert {CONFIG_FILE, WEIGHTS_FILE, "tokenizer.json"} <= {p.name for p in tmp_path.iterdir()}
    loaded = NavFoM.from_pretrained(tmp_path)
    # the stored config is the resolved one (sub-configs read from the built modules); saving again is a no-op
    assert loaded.config == resolved_config(model) == resolved_config(loaded)
    assert loaded.config.model_dump(exclude={"dinov2", "siglip", "llm"}) == model.config.model_dump(
        exclude={"dinov2", "siglip", "llm"}
    )
    assert_same_weights(model, loaded)
    for a, b in zip(outputs(model), outputs(loaded), strict=True):
        assert torch.equal(a, b) if isinstance(a, torch.Tensor) else a == b
    assert loaded.tokenizer.get_vocab() == model.tokenizer.get_vocab()


def test_tied_embeddings_stay_tied(tmp_path: Path) -> None:
    model = NavFoM.from_preset("tiny", seed=4)
    assert model.llm.config.tie_word_embeddings
    model.save_pretrained(tmp_path)
    loaded = NavFoM.from_pretrained(tmp_path)
    emb, head = loaded.llm.get_input_embeddings().weight, loaded.llm.lm_head.weight
    assert emb.data_ptr() == head.data_ptr()
    assert torch.equal(head, model.llm.lm_head.weight)


def test_not_a_checkpoint(tmp_path: Path) -> None:
    with pytest.raises(FileNotFoundError, match=CONFIG_FILE):
        NavFoM.from_pretrained(tmp_path)


def test_loads_local_hf_sub_models_offline(tmp_path: Path) -> None:
    torch.manual_seed(7)
    tiny = NavFoMConfig.preset("tiny")
    llm_cfg = {**tiny.llm, "tie_word_embeddings": False}  # untied, like Qwen2-7B
    dino = Dinov2Model(Dinov2Config(**tiny.dinov2))
    siglip = SiglipVisionModel(SiglipVisionConfig(**tiny.siglip))
    llm = Qwen2ForCausalLM(Qwen2Config(**llm_cfg))
    for name, m in (("dino", dino), ("siglip", siglip), ("llm", llm)):
        m.save_pretrained(tmp_path / name)
    build_tiny_tokenizer().save_pretrained(tmp_path / "llm")  # the tokenizer travels with the LLM weights

    cfg = NavFoMConfig.preset(
        "tiny",
        dinov2=None,
        siglip=None,
        llm=None,
        dinov2_path=str(tmp_path / "dino"),
        siglip_path=str(tmp_path / "siglip"),
        llm_path=str(tmp_path / "llm"),
    )
    model = NavFoM(cfg).eval()
    assert_same_weights(model.vision.dino, dino)
    assert_same_weights(model.vision.siglip, siglip)
    assert_same_weights(model.llm, llm)
    assert not model.llm.config.tie_word_embeddings
    assert len(model.tokenizer) == tiny.llm["vocab_size"]

    # a checkpoint of it is self-contained: resolved sub-configs, no paths
    model.save_pretrained(tmp_path / "ckpt")
    saved = json.loads((tmp_path / "ckpt" / CONFIG_FILE).read_text())
    assert saved["llm_path"] is None and saved["llm"]["hidden_size"] == 128
    assert saved["llm"]["tie_word_embeddings"] is False
    for name in ("dino", "siglip", "llm"):
        for f in (tmp_path / name).iterdir():
            f.unlink()
    loaded = NavFoM.from_pretrained(tmp_path / "ckpt")
    assert_same_weights(model, loaded)
    for a, b in zip(outputs(model), outputs(loaded), strict=True):
        assert torch.equal(a, b) if isinstance(a, torch.Tensor) else a == b


def test_missing_local_dir_fails_without_download(tmp_path: Path) -> None:
    cfg = NavFoMConfig.preset("tiny", dinov2=None, dinov2_path=str(tmp_path / "nowhere"))
    with pytest.raises(OSError):
        NavFoM(cfg)
