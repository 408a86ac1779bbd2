"""The pretraining corpus: shards are functions of their spec, labels follow the maps, eval scenes are held out."""

from __future__ import annotations

import numpy as np

from lab.pretrain.captions import WORDS
from lab.pretrain.corpus import ShardSpec, check_held_out, load_shard, render_shard, scene_seeds, write_shard
from lab.pretrain.labels import CATEGORIES, COLOURS, shard_labels, view_labels


def test_a_shard_is_a_function_of_its_spec(tmp_path):
    spec = ShardSpec("train", 0, 3, ("studio",), 1, 4, 64)
    a = load_shard(write_shard(spec, tmp_path))
    b = render_shard(spec)
    assert set(a) == set(b)
    for key in a:
        assert np.array_equal(a[key], b[key]), key
    assert a["rgb"].shape == (4, 64, 64, 3) and a["rgb"].dtype == np.uint8
    assert a["depth"].dtype == np.float16 and float(a["depth"].max()) <= 60.0
    assert a["category"].max() <= len(CATEGORIES) and a["colour"].max() <= len(COLOURS)
    assert not list(tmp_path.glob(".*.tmp"))  # the temporary file was renamed


def test_labels_follow_the_maps_and_captions_use_the_vocabulary():
    shard = render_shard(ShardSpec("train", 1, 3, ("studio", "district"), 1, 6, 128))
    labels = shard_labels(shard)
    assert labels["present"].shape == (12, len(CATEGORIES))
    seen = labels["main_category"] >= 0
    assert seen.sum() >= 6  # views are aimed at objects more often than not
    for i in np.nonzero(seen)[0]:
        assert shard["category"][i].ravel().tolist().count(labels["main_category"][i] + 1) >= 24
    words = {w for c in shard["caption"] for w in c.replace(",", " ").split()}
    assert words <= set(WORDS), words - set(WORDS)


def test_view_labels_on_a_hand_made_view():
    cat = np.zeros((12, 12), np.uint8)
    col = np.zeros((12, 12), np.uint8)
    inst = np.zeros((12, 12), np.uint8)
    depth = np.full((12, 12), 5.0, np.float32)
    cat[:, 0:3], col[:, 0:3], inst[:, 0:3], depth[:, 0:3] = 1, 1, 1, 1.5  # a red chair on the left, near
    cat[:, 6:12], col[:, 6:12], inst[:, 6:12], depth[:, 6:12] = 4, 3, 2, 3.0  # a bigger blue sofa right, far
    lab = view_labels(cat, col, inst, depth)
    assert lab.main_category == CATEGORIES.index("sofa")
    assert lab.nearest_colour == COLOURS.index("red") and lab.nearest_side == 0
    assert lab.depth_bin == 2  # median 3.0 m: the 2-4 m bin (bins < 1, 1-2, 2-4, 4-8, >= 8 m)


def test_eval_scenes_are_held_out():
    specs = [ShardSpec("train", i, 0, ("studio", "apartment"), 6, 1, 64) for i in range(8)]
    specs.append(ShardSpec("eval", 0, 0, ("studio", "apartment"), 6, 1, 64))
    check_held_out(specs)
    train = {s for sp in specs[:-1] for s in scene_seeds(sp)}
    assert not train & set(scene_seeds(specs[-1]))


def test_closeups_frame_one_object_in_training_shards_only():
    plain = render_shard(ShardSpec("train", 0, 5, ("studio",), 1, 8, 64))
    close = render_shard(ShardSpec("train", 0, 5, ("studio",), 1, 8, 64, closeup=1.0))
    held = render_shard(ShardSpec("eval", 0, 5, ("studio",), 1, 8, 64, closeup=1.0))
    assert np.array_equal(held["rgb"], render_shard(ShardSpec("eval", 0, 5, ("studio",), 1, 8, 64))["rgb"])

    def largest_object_share(shard):  # the share of a view's pixels its largest object covers
        return np.array([np.bincount(inst.ravel())[1:].max(initial=0) / inst.size for inst in shard["instance"]])

    assert np.degrees(close["hfov"]).max() <= 75.0 + 1e-3 < np.degrees(plain["hfov"]).min()
    assert np.median(largest_object_share(close)) > 1.5 * np.median(largest_object_share(plain))
    assert (largest_object_share(close) > 0.05).all()  # every close-up has an object in it; plain views may not
