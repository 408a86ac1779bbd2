"""What a body's cameras see at the start of an episode, as one tiled PNG (the README's camera picture).

``python -m lab.report.camera_tiles EXPERIMENT OUT.png [EPISODE]``: builds episode ``EPISODE`` (default 0) of the
experiment's scene, body and task, renders every camera of the body's rig from the start pose, and writes the
frames side by side (in rig order), each labelled with its azimuth.
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np


def camera_tiles(experiment: str | Path, out: str | Path, episode: int = 0) -> Path:
    """Write the tiled start frames of ``experiment``'s episode ``episode`` to ``out``; returns ``out``."""
    from PIL import Image, ImageDraw

    import robots
    import scenes
    from lab import tasks
    from lab.config import load_experiment
    from lab.runner.episode import episode_seed
    from lab.tasks.base import BodySpec

    cfg = load_experiment(experiment)
    seed = episode_seed(cfg.seed, episode)
    scene = scenes.make(cfg.scene, seed)
    try:
        robot = robots.make(cfg.robot, scene)
        task = tasks.make(cfg.task, scene, BodySpec.of(robot), np.random.default_rng([seed, 1]))
        robot.reset(task.start)
        frames = scene.render(robot.rig, robot.state().pose)
    finally:
        scene.close()
    tiles = []
    for cam, frame in zip(robot.rig.cameras, frames, strict=True):
        img = Image.fromarray(frame.rgb)
        ImageDraw.Draw(img).text((3, 2), f"{math.degrees(cam.phi):+.0f} deg", fill=(0, 0, 0))
        tiles.append(np.asarray(img))
        tiles.append(np.full((img.height, 3, 3), 255, dtype=np.uint8))  # a white gap between cameras
    out = Path(out)
    Image.fromarray(np.concatenate(tiles[:-1], axis=1)).save(out)
    return out


if __name__ == "__main__":
    args = sys.argv[1:]
    print(camera_tiles(args[0], args[1], int(args[2]) if len(args) > 2 else 0))
