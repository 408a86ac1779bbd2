"""A small, easy experiment the closed-loop tests share."""

from __future__ import annotations

import pytest

from lab.config import validate

EASY = {
    "name": "easy",
    "seed": 3,
    "episodes": 1,
    "scene": {"type": "indoor", "rooms": 2, "size": [6.0, 4.5], "furniture_per_room": 1, "seed": 11},
    "robot": {"type": "wheeled"},
    "policy": {"type": "expert"},
    "task": {"type": "point_goal", "min_distance": 2.5, "max_distance": 6.0},
    "runner": {"max_time_s": 40},
}


@pytest.fixture
def easy_cfg():
    return validate(EASY)


def make_cfg(**changes):
    raw = {k: (dict(v) if isinstance(v, dict) else v) for k, v in EASY.items()}
    for path, value in changes.items():
        node = raw
        *parents, leaf = path.split("__")
        for p in parents:
            node = node[p]
        node[leaf] = value
    return validate(raw)
