"""Where the main-category probe fails: its held-out accuracy per scene kind and per size of the main object.

The same views and probe as ``navlab bench probe`` (4000 train views, the eval shard's views, NavFoM's coarse
2 x 2 features of both towers), random towers beside the shipped ones:

    .venv/bin/python scripts/probe_breakdown.py [CORPUS]     # default runs/pretrain/lab-towers/corpus
"""

from __future__ import annotations

import itertools
import sys
from pathlib import Path

import numpy as np

from lab.bench.probe import default_towers
from lab.pretrain.corpus import shard_paths
from lab.pretrain.features import build_vision, tiny_config, tower_feature_sets
from lab.pretrain.labels import CATEGORIES
from lab.pretrain.probe import fit_probe
from lab.pretrain.probe_views import load_views

SIZE_BINS = (24, 100, 300, 1000, 3000, 128 * 128 + 1)  # [pixels of 128 x 128] covered by the main object


def main(corpus: Path) -> None:
    train = load_views(shard_paths(corpus, "train"), 4000, 0)
    held_out = load_views(shard_paths(corpus, "eval"), 2000, 1)
    y_tr, y_ev = train.labels["main_category"], held_out.labels["main_category"]
    m_tr, m_ev = y_tr >= 0, y_ev >= 0
    # the main object's pixel count, from the held-out shards' category maps (load_views keeps only labels)
    counts = []
    for path in shard_paths(corpus, "eval"):
        with np.load(path) as z:
            counts += [np.bincount(c.ravel(), minlength=len(CATEGORIES) + 1)[1:].max() for c in z["category"]]
    if len(counts) != len(held_out):
        raise SystemExit("the eval shards hold more views than the probe reads; size bins need all of them")
    size = np.asarray(counts)[m_ev]
    kind = held_out.kind[m_ev]
    for name, towers in (("random", None), ("lab", default_towers())):
        encoder = build_vision(tiny_config(towers))
        f_tr = tower_feature_sets(encoder, train.rgb)["both"][m_tr]
        f_ev = tower_feature_sets(encoder, held_out.rgb)["both"][m_ev]
        probe = fit_probe(f_tr, y_tr[m_tr], len(CATEGORIES), groups=train.scene[m_tr])
        right = probe.predict(f_ev) == y_ev[m_ev]
        print(f"{name} towers: main category {100 * right.mean():.1f} % of {len(right)} held-out views")
        for k in np.unique(kind):
            print(f"  {k:10s} {100 * right[kind == k].mean():5.1f} % ({(kind == k).sum()} views)")
        for lo, hi in itertools.pairwise(SIZE_BINS):
            sel = (size >= lo) & (size < hi)
            print(f"  main object {lo}-{hi} px: {100 * right[sel].mean():5.1f} % ({sel.sum()} views)")


if __name__ == "__main__":
    main(Path(sys.argv[1]) if len(sys.argv) > 1 else Path("runs/pretrain/lab-towers/corpus"))
