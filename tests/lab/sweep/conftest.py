"""A fast sweep the sweep, report and export tests share: an empty floor, short point goals, the expert."""

from __future__ import annotations

import copy
from typing import Any

import pytest

# Each episode is 3-6 s simulated, about 0.5 s of wall time on one core.
FAST: dict[str, Any] = {
    "name": "fast",
    "seed": 3,
    "episodes": 2,
    "scene": {"type": "empty"},
    "robot": {"type": "wheeled"},
    "policy": {"type": "expert"},
    "task": {"type": "point_goal", "min_distance": 2.0, "max_distance": 4.0},
    "runner": {"max_time_s": 15},
    "sweep": {"robot.mass": [6.0, 12.0]},
}


def fast_raw(**changes: Any) -> dict[str, Any]:
    """A deep copy of :data:`FAST` with top-level keys replaced."""
    raw = copy.deepcopy(FAST)
    raw.update(changes)
    return raw


@pytest.fixture(scope="module")
def serial_sweep(tmp_path_factory):
    """The FAST sweep run serially once per test module (2 cells x 2 episodes)."""
    from lab.sweep.execute import run_sweep

    return run_sweep(fast_raw(), tmp_path_factory.mktemp("serial"), executor="serial", quiet=True)
