"""Linear probes and caption retrieval on tower features (``lab.pretrain.probe``, ``navlab bench probe``)."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
import torch

from lab.pretrain.corpus import ShardSpec, shard_paths, write_shard
from lab.pretrain.features import build_vision, tiny_config, tower_feature_sets, tower_features
from lab.pretrain.labels import CATEGORIES
from lab.pretrain.probe import TASKS, balanced_accuracy, evaluate, fit_probe, score, torch_threads
from lab.pretrain.probe_views import load_views
from lab.pretrain.retrieval import WordTokenizer, caption_retrieval, load_retrieval, retrieval_top1


@pytest.fixture(autouse=True)
def one_thread():
    with torch_threads(1):  # tiny problems: OpenMP threads only spin against the other jobs
        yield


@pytest.fixture(scope="module")
def corpus(tmp_path_factory):
    root = tmp_path_factory.mktemp("corpus")
    write_shard(ShardSpec("train", 0, 5, ("studio",), 1, 12, 128), root)
    write_shard(ShardSpec("eval", 0, 5, ("studio",), 1, 8, 128), root)
    return root


def test_features_are_navfoms_coarse_grid_per_tower(corpus):
    views = load_views(shard_paths(corpus, "eval"))
    cfg = tiny_config()
    both = tower_features(cfg, views.rgb[:3])
    assert both.shape == (3, 4 * 128) and both.dtype == np.float32
    enc = build_vision(cfg)
    _, coarse = enc.pooled_features(views.rgb[:3])
    assert np.allclose(both, coarse.reshape(3, -1).numpy(), atol=1e-5)  # the policy's own features
    dino, siglip = tower_features(enc, views.rgb[:3], "dinov2"), tower_features(enc, views.rgb[:3], "siglip")
    assert dino.shape == siglip.shape == (3, 256)
    assert np.array_equal(dino.reshape(3, 4, 64), both.reshape(3, 4, 128)[:, :, :64])
    assert np.array_equal(siglip.reshape(3, 4, 64), both.reshape(3, 4, 128)[:, :, 64:])
    assert np.array_equal(tower_features(cfg, views.rgb[:3]), both)  # random towers are seeded


def test_a_finer_grid_pools_the_same_patches(corpus):
    views = load_views(shard_paths(corpus, "eval"))
    enc = build_vision(tiny_config())
    fine, coarse = enc.pooled_features(views.rgb[:3])
    four = tower_feature_sets(enc, views.rgb[:3], grid=4)["both"].reshape(3, 4, 4, 128)
    # each coarse cell is the mean of its 2 x 2 block of 4 x 4 cells (16 x 16 patches: equal cells at every grid)
    blocks = four.reshape(3, 2, 2, 2, 2, 128).mean(axis=(2, 4)).reshape(3, 4, 128)
    assert np.allclose(blocks, coarse.numpy(), atol=1e-5)
    eight = tower_feature_sets(enc, views.rgb[:3], grid=8)["both"]
    assert np.allclose(eight, fine.reshape(3, -1).numpy(), atol=1e-5)  # grid 8: the current frame's fine tokens
    with pytest.raises(ValueError, match="patch grid"):
        tower_feature_sets(enc, views.rgb[:1], grid=17)


def test_probe_pipeline_end_to_end_with_random_towers(corpus):
    train = load_views(shard_paths(corpus, "train"))
    held_out = load_views(shard_paths(corpus, "eval"))
    assert (len(train), len(held_out)) == (12, 8)
    assert load_views(shard_paths(corpus, "train"), max_views=5).rgb.shape == (5, 128, 128, 3)
    res = evaluate(train, held_out, towers=None)  # the default probe settings
    assert res["pretrained"] is None
    for task in TASKS:
        row = res["random"][task.name]
        for tower in ("both", "dinov2", "siglip"):
            acc = row["accuracy"][tower]
            assert math.isnan(acc) or 0.0 <= acc <= 1.0, (task.name, tower, acc)
    assert not math.isnan(res["random"]["depth_bin"]["accuracy"]["both"])  # every view has a depth bin
    rec = res["retrieval"]
    assert rec["top1"] is None and rec["chance"] == pytest.approx(1.0 / len(set(held_out.caption)))


def test_a_separable_feature_set_is_probed_to_100_percent():
    rng = np.random.default_rng(0)
    centres = rng.normal(0, 1, (4, 32)) * 10.0
    y = rng.integers(0, 4, 400)
    x = centres[y] + rng.normal(0, 1, (400, 32))
    groups = np.arange(400) // 40  # ten "scenes"
    probe = fit_probe(x[:300], y[:300], 6, groups=groups[:300])  # two classes never seen: never predicted
    assert score(probe.predict(x[300:]), y[300:], False) == 1.0
    assert probe.weight.shape == (32, 6)
    # multilabel: label k is the sign of feature k
    ym = (x[:, :3] > centres[y][:, :3]).astype(np.int64)
    xm = np.concatenate([x, 5.0 * np.sign(x[:, :3] - centres[y][:, :3])], 1)
    pm = fit_probe(xm[:300], ym[:300], 3, multilabel=True)
    assert score(pm.predict(xm[300:]), ym[300:], True) > 0.99


def test_balanced_accuracy_by_hand():
    y = np.array([[1, 0, 0], [0, 0, 0], [0, 0, 1], [0, 0, 1]])
    pred = np.array([[1, 1, 0], [1, 0, 0], [0, 0, 1], [0, 0, 0]])
    # column 0: TPR 1, TNR 2/3; column 1 has no positives (skipped); column 2: TPR 1/2, TNR 1
    assert balanced_accuracy(pred, y) == pytest.approx(((1 + 2 / 3) / 2 + (0.5 + 1) / 2) / 2)


def test_retrieval_top1_on_hand_made_embeddings():
    img = np.array([[1, 0, 0], [0, 1, 0], [0, 0, 1], [0.6, 0.8, 0]])
    txt = np.array([[1, 0, 0], [0, 1, 0], [0, 0.6, 0.8]])
    # best texts: 0, 1, 2, 1 -> against targets 0, 1, 1, 1: three of four
    assert retrieval_top1(img, txt, np.array([0, 1, 1, 1])) == 0.75

    class Lookup:  # an image's "pixels" are its id; captions embed as one-hot of their first word
        def encode_images(self, images):
            return np.eye(3)[images[:, 0, 0, 0]]

        def encode_texts(self, texts):
            return np.eye(3)[[int(t.split()[0]) for t in texts]]

    images = np.zeros((4, 2, 2, 3), np.int64)
    images[:, 0, 0, 0] = [0, 1, 2, 2]
    captions = ["0 a", "1 b", "2 c", "0 d"]  # the last image's own caption loses to "2 c"
    rec = caption_retrieval(Lookup(), images, captions)
    assert rec == {"top1": 0.75, "chance": 0.25, "n_images": 4, "n_captions": 4}


def test_word_tokenizer_layout():
    tok = WordTokenizer(("<pad>", "<unk>", "<eos>", "a", "red", "chair", "on", "the", "left"), max_length=6)
    ids, mask = tok.encode(["A red chair, on the left", "a zebra"])
    assert ids.tolist() == [[3, 4, 5, 6, 7, 2], [3, 1, 2, 0, 0, 0]]
    assert mask.tolist() == [[1, 1, 1, 1, 1, 1], [1, 1, 1, 0, 0, 0]]


def test_load_retrieval_reads_the_text_tower_layout(tmp_path, corpus):
    from safetensors.torch import save_file
    from transformers import SiglipTextConfig, SiglipTextModel

    from lab.bench.probe import main

    towers = tmp_path / "towers"
    enc = build_vision(tiny_config())
    enc.dino.save_pretrained(towers / "dinov2")
    enc.siglip.save_pretrained(towers / "siglip")
    vocab = [
        "<pad>",
        "<unk>",
        "<eos>",
        *sorted({w for c in load_views(shard_paths(corpus, "eval")).caption for w in WordTokenizer.words(c)}),
    ]
    torch.manual_seed(0)
    text_cfg = SiglipTextConfig(
        vocab_size=len(vocab),
        hidden_size=32,
        intermediate_size=64,
        num_hidden_layers=1,
        num_attention_heads=2,
        max_position_embeddings=24,
    )
    SiglipTextModel(text_cfg).save_pretrained(towers / "siglip_text")
    (towers / "siglip_text" / "tokenizer.json").write_text(
        json.dumps({"vocab": vocab, "max_length": 24, "pad": 0, "unk": 1, "eos": 2})
    )
    heads = {"image_proj.weight": torch.randn(32, 64), "image_proj.bias": torch.zeros(32)}
    save_file(
        {**heads, "logit_scale": torch.tensor([2.3]), "logit_bias": torch.tensor([-10.0])},
        towers / "siglip_text" / "heads.safetensors",
    )
    model = load_retrieval(towers / "siglip_text", towers / "siglip")
    emb = model.encode_texts(["a red chair", "a blue lamp on the left"])
    assert emb.shape == (2, 32) and np.allclose(np.linalg.norm(emb, axis=1), 1.0, atol=1e-5)

    res = main(
        corpus=corpus, towers=towers, out=tmp_path / "out", max_train=10, max_eval=6, weight_decays=(1e-2,), max_iter=20
    )
    on_disk = json.loads((tmp_path / "out" / "probe.json").read_text())
    assert "| task |" in (tmp_path / "out" / "probe.md").read_text()
    assert on_disk["n_train"] == 10 and on_disk["n_eval"] == 6 and not on_disk["probe_corpus"]
    rows = {r["name"]: r for r in res["rows"]}
    assert set(rows) == {t.name for t in TASKS} | {"retrieval"}
    # the "pretrained" towers are the random ones saved: same features, same probes, same numbers
    assert rows["depth_bin"]["pretrained"] == rows["depth_bin"]["random"] and rows["depth_bin"]["diff_pts"] == 0
    assert 0.0 <= rows["retrieval"]["pretrained"] <= 1.0
    assert len(CATEGORIES) == TASKS[1].num_classes
