"""The label vocabularies of the pretraining corpus and the per-view labels derived from its dense maps.

Dense maps (``category``, ``colour``, ``instance``, ``depth``) are what the simulator renders; the per-view labels
the probes and the caption use are functions of them, so training and evaluation can never disagree on a label.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

# Every object category of every scene kind: indoor furniture, the city's pieces, the road's vehicles.
CATEGORIES: tuple[str, ...] = (
    "chair",
    "armchair",
    "table",
    "sofa",
    "bed",
    "cabinet",
    "bookshelf",
    "plant",
    "lamp",
    "tv stand",
    "desk",
    "toilet",
    "sink",
    "building",
    "tree",
    "tower",
    "dome",
    "water tower",
    "crane",
    "chimney",
    "obelisk",
    "arch",
    "statue",
    "car",
    "obstacle",
)
COLOURS: tuple[str, ...] = ("red", "green", "blue", "yellow", "orange", "purple", "white", "black", "brown", "grey")
SIDES: tuple[str, ...] = ("left", "ahead", "right")  # thirds of the image width
DEPTH_BINS: tuple[float, ...] = (1.0, 2.0, 4.0, 8.0)  # [m] edges: < 1, 1-2, 2-4, 4-8, >= 8 (5 bins)
MIN_PIXELS = 24  # an object covering fewer pixels (of 128 x 128) is not "in view" for a label or a caption


def category_index(category: str) -> int:
    """0 for an unknown category (structure), else 1 + its index in ``CATEGORIES``."""
    return CATEGORIES.index(category) + 1 if category in CATEGORIES else 0


def colour_index(colour: str) -> int:
    """0 for no or an unknown colour, else 1 + its index in ``COLOURS``."""
    return COLOURS.index(colour) + 1 if colour in COLOURS else 0


@dataclass(frozen=True)
class ViewLabels:
    """Per-view labels; -1 where a view has no object in view.

    Attributes:
        main_category: index into ``CATEGORIES`` of the category covering the most pixels.
        present: ``(len(CATEGORIES),)`` 0/1, categories with at least ``MIN_PIXELS`` pixels.
        nearest_colour: index into ``COLOURS`` of the nearest object in view (smallest median depth).
        nearest_side: index into ``SIDES`` of that object's pixel centroid.
        depth_bin: bin of the view's median depth over all pixels (``DEPTH_BINS``).
    """

    main_category: int
    present: np.ndarray
    nearest_colour: int
    nearest_side: int
    depth_bin: int


def view_labels(category: np.ndarray, colour: np.ndarray, instance: np.ndarray, depth: np.ndarray) -> ViewLabels:
    """The labels of one view from its ``(S, S)`` maps (module docstring)."""
    counts = np.bincount(category.ravel(), minlength=len(CATEGORIES) + 1)[1:]
    present = (counts >= MIN_PIXELS).astype(np.int64)
    main = int(np.argmax(counts)) if counts.max() >= MIN_PIXELS else -1
    depth_bin = int(np.searchsorted(DEPTH_BINS, float(np.median(depth)), side="right"))
    best, best_depth = -1, np.inf
    for inst in np.unique(instance):
        if inst == 0:
            continue
        mask = instance == inst
        if mask.sum() < MIN_PIXELS:
            continue
        d = float(np.median(depth[mask]))
        if d < best_depth:
            best, best_depth = int(inst), d
    nearest_colour = nearest_side = -1
    if best > 0:
        mask = instance == best
        values = colour[mask]
        values = values[values > 0]
        if len(values):
            nearest_colour = int(np.bincount(values).argmax()) - 1
        xs = np.nonzero(mask)[1]
        nearest_side = min(int(3 * float(xs.mean()) / mask.shape[1]), 2)
    return ViewLabels(main, present, nearest_colour, nearest_side, depth_bin)


def shard_labels(shard: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
    """Labels of every view of a loaded shard: ``main_category``, ``present`` ``(N, K)``, ``nearest_colour``,
    ``nearest_side``, ``depth_bin`` (int64 arrays; -1 where undefined)."""
    rows = [
        view_labels(
            shard["category"][i], shard["colour"][i], shard["instance"][i], shard["depth"][i].astype(np.float32)
        )
        for i in range(len(shard["rgb"]))
    ]
    return {
        "main_category": np.array([r.main_category for r in rows], dtype=np.int64),
        "present": np.stack([r.present for r in rows]) if rows else np.zeros((0, len(CATEGORIES)), np.int64),
        "nearest_colour": np.array([r.nearest_colour for r in rows], dtype=np.int64),
        "nearest_side": np.array([r.nearest_side for r in rows], dtype=np.int64),
        "depth_bin": np.array([r.depth_bin for r in rows], dtype=np.int64),
    }
