"""Small lab datasets for tests and examples: a few short expert episodes in 2-room flats.

Library code for tests that need collected data (the collector is what is under test elsewhere; here it is
only the quickest honest way to get real samples).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import yaml

TINY_EXPERIMENT: dict[str, Any] = {
    "name": "tiny_flat",
    "seed": 0,
    "episodes": 2,
    "scene": {"type": "indoor", "rooms": 2, "size": [6.0, 5.0], "furniture_per_room": 2},
    "robot": {"type": "wheeled"},
    "policy": {"type": "expert"},
    "task": {"type": "object_goal", "success_radius": 1.0, "min_distance": 1.5},
    "runner": {"policy_hz": 2, "max_time_s": 20},
}


def write_collection(tmp: Path, episodes: int = 3, shard_episodes: int = 1, **extra: Any) -> Path:
    """Write an experiment and a collection file under ``tmp``; returns the collection file's path."""
    tmp.mkdir(parents=True, exist_ok=True)
    (tmp / "flat.yaml").write_text(yaml.safe_dump(TINY_EXPERIMENT))
    cfg = {
        "name": "tiny",
        "out": str(tmp / "data"),
        "sources": [{"name": "flat", "experiment": "flat.yaml", "episodes": episodes, "seed": 1000}],
        "rig": {"cameras": [1, 3], "size": [64, 64]},
        "qa": {"image_per_episode": 2, "video_per_episode": 1, "video_frames": 4},
        "noise": {"probability": 0.3},
        "shard_episodes": shard_episodes,
        **extra,
    }
    path = tmp / "collect.yaml"
    path.write_text(yaml.safe_dump(cfg))
    return path


def collect_tiny(tmp: Path, episodes: int = 3, **extra: Any) -> Path:
    """Collect the tiny dataset under ``tmp``; returns the dataset directory."""
    from lab.data.collect import collect
    from lab.data.config import load_collect_config

    cfg, base = load_collect_config(str(write_collection(tmp, episodes, **extra)))
    collect(cfg, base, quiet=True)
    return Path(cfg.out)
