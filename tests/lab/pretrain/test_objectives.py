"""Pretraining objectives, tokenizer and augmentation on hand-made inputs."""

from __future__ import annotations

import math

import numpy as np
import pytest
import torch
from torch.nn import functional as fn

from lab.pretrain.augment import crop_flip, draw, jitter
from lab.pretrain.captions import WORDS
from lab.pretrain.config import AugmentSection
from lab.pretrain.labels import CATEGORIES, COLOURS
from lab.pretrain.objectives import (
    PooledHeads,
    caption_targets,
    category_balance,
    cell_fractions,
    dense_losses,
    dino_loss,
    grid_pool_tokens,
    instance_tokens,
    majority,
    patch_targets,
    pooled_losses,
    sigmoid_loss,
)
from lab.pretrain.text import SPECIALS, WordTokenizer, swap_sides


def test_sigmoid_loss_counts_identical_captions_as_positives():
    captions = ["a red chair ahead", "an empty road", "a red chair ahead"]
    targets = caption_targets(captions)
    assert targets.tolist() == [[1, -1, 1], [-1, 1, -1], [1, -1, 1]]
    e1, e2 = torch.eye(3)[0], torch.eye(3)[1]
    img = torch.stack([e1, e2, e1])
    txt = torch.stack([e1, e2, e1])
    # logits = 10 * cos - 5: +5 on the same-caption pairs (cos 1), -5 elsewhere (cos 0); every pair is right,
    # so each of the 9 terms is -log sigmoid(5) = log(1 + e^-5)
    loss = sigmoid_loss(img, txt, torch.tensor(math.log(10.0)), torch.tensor(-5.0), targets)
    assert float(loss) == pytest.approx(math.log1p(math.exp(-5.0)), rel=1e-6)
    # with diagonal-only labels the two off-diagonal "a red chair ahead" pairs would be wrong: log(1 + e^5) each
    diag = torch.eye(3) * 2 - 1
    loss_diag = sigmoid_loss(img, txt, torch.tensor(math.log(10.0)), torch.tensor(-5.0), diag)
    expected = (7 * math.log1p(math.exp(-5.0)) + 2 * math.log1p(math.exp(5.0))) / 9
    assert float(loss_diag) == pytest.approx(expected, rel=1e-6)


def test_sigmoid_loss_is_the_mean_over_all_pairs():
    g = torch.Generator().manual_seed(0)
    img = fn.normalize(torch.randn(4, 8, generator=g), dim=-1)
    txt = fn.normalize(torch.randn(4, 8, generator=g), dim=-1)
    targets = caption_targets(["x", "y", "x", "z"])
    t, b = 1.3, -2.0
    total = 0.0
    for i in range(4):
        for j in range(4):
            logit = math.exp(t) * float(img[i] @ txt[j]) + b
            total += math.log1p(math.exp(-float(targets[i, j]) * logit))
    assert float(sigmoid_loss(img, txt, torch.tensor(t), torch.tensor(b), targets)) == pytest.approx(total / 16)


def test_tokenizer_round_trip_and_padding(tmp_path):
    tok = WordTokenizer(max_length=40)
    assert tok.vocab == [*SPECIALS, *WORDS] and tok.vocab_size == 3 + len(WORDS)
    text = "A large red sofa on the left, a blue tv stand ahead and a lamp on the right, in the living room"
    ids = tok.encode(text)
    assert ids[-1] == tok.eos_id and tok.unk_id not in ids
    assert tok.decode(ids) == " ".join(WordTokenizer.split(text)) == text.lower().replace(",", "")
    batch, mask = tok([text, "an empty road"])
    assert batch.shape == mask.shape == (2, 40)
    assert mask[1].tolist() == [1, 1, 1, 1] + [0] * 36 and batch[1, 4:].tolist() == [tok.pad_id] * 36
    assert tok.decode(batch[1]) == "an empty road"
    assert tok.encode("a zebra") == [tok.index["a"], tok.unk_id, tok.eos_id]
    short = WordTokenizer(max_length=4)
    assert short.encode(text) == [short.index[w] for w in ("a", "large", "red")] + [short.eos_id]
    again = WordTokenizer.load(tok.save(tmp_path))
    assert again.vocab == tok.vocab and again.max_length == 40 and again.encode(text) == ids


def test_flipped_captions_swap_sides():
    assert swap_sides("a red chair on the left and a lamp on the right") == (
        "a red chair on the right and a lamp on the left"
    )
    assert swap_sides("a bookshelf ahead") == "a bookshelf ahead"


def test_patch_targets_take_each_patch_majority_and_mean_log_depth():
    cat = torch.zeros(1, 16, 16, dtype=torch.long)
    cat[0, :5, :8] = 3  # 40 of the top-left patch's 64 pixels
    cat[0, :4, 8:] = 2  # a 32 / 32 tie in the top-right patch: the lower label (0) wins
    col = torch.zeros_like(cat)
    col[0, 8:, 8:] = 5
    depth = torch.ones(1, 16, 16)
    depth[0, 8:, :8] = math.e**2
    t = patch_targets(cat, col, depth, 8)
    assert t["category"].tolist() == [[3, 0, 0, 0]]  # row-major patch order, as the tower's tokens
    assert t["colour"].tolist() == [[0, 0, 0, 5]]
    assert t["log_depth"][0].tolist() == pytest.approx([0.0, 0.0, 2.0, 0.0])
    assert majority(torch.tensor([[[1, 1], [2, 0]]]), 2, 3).tolist() == [[[1]]]


def test_cell_fractions_and_pooling_match_navfoms_grid():
    from lab.navfom.vision import VisionEncoder

    labels = torch.zeros(1, 16, dtype=torch.long)  # a 4 x 4 patch grid
    labels[0, 0] = 2  # top-left cell: one of four patches
    labels[0, 10] = labels[0, 11] = labels[0, 15] = 1  # bottom-right cell: three of four
    frac = cell_fractions(labels, 3, side=4, grid=2)
    assert frac.shape == (1, 4, 3)
    assert frac[0, 0].tolist() == [0.75, 0.0, 0.25]
    assert frac[0, 3].tolist() == [0.25, 0.75, 0.0]
    assert frac[0, 1].tolist() == [1.0, 0.0, 0.0]
    tokens = torch.arange(16 * 2, dtype=torch.float32).view(1, 16, 2)
    maps = tokens.transpose(1, 2).reshape(1, 2, 4, 4)
    assert torch.equal(grid_pool_tokens(tokens, 4, 2), VisionEncoder.grid_pool(maps, 2))


def test_pooled_losses_reward_heads_that_name_the_cells_objects():
    side, dim = 4, len(CATEGORIES) + len(COLOURS)
    category = torch.zeros(2, side * side, dtype=torch.long)
    category[0, :] = 3  # view 0: category 3 everywhere; view 1: structure only
    colour = torch.zeros_like(category)
    colour[0, :] = 2
    target = {"category": category, "colour": colour}
    heads = PooledHeads(dim)
    with torch.no_grad():  # a token that one-hot encodes category 3 and colour 2 (patch tokens of view 0)
        for lin in (heads.present, heads.category, heads.colour):
            lin.weight.zero_()
            lin.bias.zero_()
        heads.present.bias.fill_(-20.0)
        heads.present.weight[2, 2] = 40.0  # category 3 is class index 2 among the object classes
        heads.category.weight[2, 2] = 40.0
        heads.colour.weight[1, len(CATEGORIES) + 1] = 40.0
    patches = torch.zeros(2, side * side, dim)
    patches[0, :, 2] = 1.0
    patches[0, :, len(CATEGORIES) + 1] = 1.0
    heads.requires_grad_(False)  # scores only: no graph
    good = pooled_losses(heads, patches, target, grids=[1, 2], object_weight=5.0)
    assert set(good) == {"present", "category", "colour"}
    assert all(float(v) < 1e-6 for v in good.values())
    # the same heads on tokens that carry nothing: presence at chance is worse, the main-class losses are log K
    blank = pooled_losses(heads, torch.zeros_like(patches), target, grids=[1, 2], object_weight=5.0)
    assert float(blank["category"]) == pytest.approx(math.log(len(CATEGORIES)), rel=1e-5)
    assert float(blank["colour"]) == pytest.approx(math.log(len(COLOURS)), rel=1e-5)
    # structure-only views count in presence (all negative) but not in the main-class terms
    only_structure = {"category": category[1:], "colour": colour[1:]}
    empty = pooled_losses(heads, patches[1:], only_structure, grids=[2])
    assert float(empty["category"]) == 0.0 and float(empty["colour"]) == 0.0
    assert float(empty["present"]) < 1e-6


def test_category_balance_weights_rare_categories_up_with_a_count_weighted_mean_of_one():
    k = len(CATEGORIES)
    counts = torch.zeros(k + 1)
    counts[0] = 1e6  # structure: left out
    counts[1], counts[2] = 300.0, 100.0  # two categories seen; the rest unseen
    assert category_balance(counts, 0.0) is None
    w = category_balance(counts, 1.0)
    assert w.shape == (k,)
    # inverse frequency: 3x the weight for the 3x rarer category; count-weighted mean over the seen ones 1
    assert float(w[1] / w[0]) == pytest.approx(3.0)
    assert float((w[:2] * counts[1:3]).sum() / counts[1:3].sum()) == pytest.approx(1.0)
    assert torch.all(w[2:] == 1.0)
    half = category_balance(counts, 0.5)
    assert float(half[1] / half[0]) == pytest.approx(math.sqrt(3.0))


def test_dense_losses_weight_each_category_by_its_balance():
    # three patches: structure, category 1 (index 0 of CATEGORIES), category 2; all predicted wrong the same way
    target = {"category": torch.tensor([[0, 1, 2]]), "colour": torch.zeros(1, 3, dtype=torch.long)}
    target["log_depth"] = torch.zeros(1, 3)
    logits = torch.zeros(1, 3, len(CATEGORIES) + 1)
    logits[0, 1, 2] = logits[0, 2, 1] = 4.0  # the two object patches swapped
    pred = {"category": logits, "colour": torch.zeros(1, 3, len(COLOURS) + 1), "log_depth": torch.zeros(1, 3)}
    ce = fn.cross_entropy(logits[0], target["category"][0], reduction="none")
    weights = torch.ones(len(CATEGORIES))
    weights[1] = 3.0
    plain = dense_losses(pred, target, object_weight=2.0)["category"]
    assert float(plain) == pytest.approx(float((ce[0] + 2 * ce[1] + 2 * ce[2]) / 5))
    balanced = dense_losses(pred, target, object_weight=2.0, category_weights=weights)["category"]
    assert float(balanced) == pytest.approx(float((ce[0] + 2 * ce[1] + 6 * ce[2]) / 9))


def test_instance_tokens_pool_each_object_over_its_pixels():
    # a 4 x 4 image of 2 x 2 patches (4 patches): object 1 fills patch 0 and half of patch 1, object 2 one pixel
    inst = torch.zeros(1, 4, 4, dtype=torch.long)
    inst[0, :2, :2] = 1
    inst[0, :2, 2] = 1
    inst[0, 3, 3] = 2
    category = torch.where(inst == 1, 3, torch.where(inst == 2, 5, 0))  # CATEGORIES[2] and [4]
    colour = torch.where(inst == 1, 2, 0)  # object 2 has no colour
    patches = torch.arange(4, dtype=torch.float32).view(1, 4, 1) * torch.tensor([1.0, 10.0])
    tokens, cat, col = instance_tokens(patches, inst, category, colour, patch=2, min_pixels=1)
    # object 1: 4 pixels in patch 0, 2 in patch 1 -> (4 * 0 + 2 * 1) / 6; object 2: patch 3
    assert tokens.flatten().tolist() == pytest.approx([1 / 3, 10 / 3, 3.0, 30.0])
    assert cat.tolist() == [2, 4] and col.tolist() == [1, -1]
    small = instance_tokens(patches, inst, category, colour, patch=2, min_pixels=2)
    assert small[1].tolist() == [2]  # the one-pixel object is left out


def test_dino_loss_by_hand():
    student = torch.tensor([[[1.0, 0.0]], [[0.0, 1.0]]])  # (V=2, B=1, K=2)
    teacher = torch.tensor([[[0.0, 2.0]], [[2.0, 0.0]]])
    center = torch.tensor([0.5, 0.5])
    ts, tt = 0.5, 1.0
    p = [fn.softmax((teacher[v, 0] - center) / tt, -1) for v in range(2)]
    logq = [fn.log_softmax(student[v, 0] / ts, -1) for v in range(2)]
    expected = 0.5 * (-(p[0] * logq[1]).sum() - (p[1] * logq[0]).sum())
    assert float(dino_loss(student, teacher, center, ts, tt)) == pytest.approx(float(expected))


def test_crop_and_flip_move_labels_with_the_image():
    aug = AugmentSection(crop_scale=(0.5, 0.5), crop_ratio=(1.0, 1.0), flip=True, brightness=0, contrast=0)
    aug = aug.model_copy(update={"saturation": 0.0})
    d = draw(np.random.default_rng(3), 8, aug)
    assert d.flip.any() and not d.flip.all()
    labels = torch.arange(32 * 32, dtype=torch.float32).view(1, 1, 32, 32).expand(8, 3, 32, 32).contiguous()
    out = crop_flip(labels, d, mode="nearest")
    assert set(out.unique().tolist()) <= set(labels.unique().tolist())  # nearest: labels stay labels
    cols = out[:, 0, 0, :] % 32  # the column index of each output pixel in the source
    for i in range(8):
        step = torch.diff(cols[i])
        assert (step <= 0).all() if d.flip[i] else (step >= 0).all()
    again = draw(np.random.default_rng(3), 8, aug)
    assert torch.equal(again.theta, d.theta)  # stateless: the same generator seed, the same views
    x = torch.rand(8, 3, 32, 32)
    assert torch.allclose(jitter(x, d), x, atol=1e-6)  # no jitter configured
