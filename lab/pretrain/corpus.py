"""Rendering the pretraining corpus: views of every scene kind with the simulator's labels (format: package doc).

Each shard is a function of ``(corpus seed, split, shard index)`` only: its scenes, camera draws, lighting and
colours come from one ``SeedSequence``, so a resumed or parallel run writes the same bytes as a straight one.
Evaluation shards draw their scene seeds from another stream than training shards, and the two sets are checked
to be disjoint.
"""

from __future__ import annotations

import colorsys
import json
import math
import os
from collections.abc import Iterator
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from lab.pretrain.captions import caption
from lab.pretrain.labels import CATEGORIES, COLOURS, category_index, colour_index
from lab.types import Camera, Pose, SceneObject

KINDS = ("apartment", "studio", "district", "road")
SPLIT_STREAM = {"train": 0, "eval": 1}


@dataclass(frozen=True)
class ShardSpec:
    """One shard to render: ``views`` views from each of ``scenes`` scenes of each kind in ``kinds``."""

    split: str
    index: int
    seed: int
    kinds: tuple[str, ...]
    scenes: int
    views: int
    image_size: int
    closeup: float = 0.0  # share of views framed on one object (training shards only; 0 draws nothing extra)

    @property
    def name(self) -> str:
        return f"{self.split}-{self.index:05d}.npz"


def scene_seeds(spec: ShardSpec) -> list[tuple[str, int]]:
    """``(kind, scene seed)`` of every scene of the shard, from the corpus seed, split and shard index."""
    ss = np.random.SeedSequence([spec.seed, SPLIT_STREAM[spec.split], spec.index])
    draws = ss.generate_state(len(spec.kinds) * spec.scenes, dtype=np.uint32)
    out, k = [], 0
    for kind in spec.kinds:
        for _ in range(spec.scenes):
            out.append((kind, int(draws[k])))
            k += 1
    return out


def scene_config(kind: str, rng: np.random.Generator) -> Any:
    """The scene section of ``kind`` with its shape drawn from ``rng``."""
    from scenes.driving.config import DrivingSceneConfig
    from scenes.indoor.config import IndoorSceneConfig
    from scenes.outdoor.config import OutdoorSceneConfig

    if kind == "apartment":
        rooms = int(rng.integers(2, 6))
        return IndoorSceneConfig(rooms=rooms, size=(8.0 + rooms, 6.0 + 0.5 * rooms), furniture_per_room=3)
    if kind == "studio":  # navfom-tiny's world: one 6 x 5 m room, four pieces
        return IndoorSceneConfig(rooms=1, size=(6.0, 5.0), furniture_per_room=int(rng.integers(3, 6)))
    if kind == "district":
        return OutdoorSceneConfig(size=80.0, blocks=3, trees=30)
    if kind == "road":
        scenario = ("highway", "merge", "roundabout", "intersection")[int(rng.integers(4))]
        return DrivingSceneConfig(scenario=scenario, mirror_margin=60.0)
    raise ValueError(f"unknown scene kind {kind!r}, expected one of {', '.join(KINDS)}")


def _aim(rng: np.random.Generator, xy: np.ndarray, objects: tuple[SceneObject, ...], p: float) -> float:
    """A heading [rad]: with probability ``p`` towards a random object (so objects fill frames at every range),
    else uniform."""
    if objects and rng.random() < p:
        o = objects[int(rng.integers(len(objects)))]
        return math.atan2(o.position[1] - xy[1], o.position[0] - xy[0]) + float(rng.normal(0.0, 0.35))
    return float(rng.uniform(-math.pi, math.pi))


def sample_view(kind: str, scene: Any, rng: np.random.Generator, size: int) -> tuple[Pose, Camera]:
    """A body pose and camera for one view of ``scene``: the heights, pitches and FoVs of the lab's bodies and
    of the paper's randomisation (ground: 0.25-1.5 m, UAV: indoors 1-1.8 m, outdoors 2-30 m, car: 1.3-2 m;
    HFoV 75-120 deg)."""
    hfov = math.radians(rng.uniform(75.0, 120.0))
    if kind in ("apartment", "studio"):
        xy = scene.sample_free_point(rng, 0.25)
        flying = rng.random() < 0.25
        height = rng.uniform(1.0, 1.8) if flying else rng.uniform(0.25, 1.5)
        pitch = math.radians(rng.uniform(-30.0, 0.0) if flying else rng.uniform(-25.0, 5.0))
        yaw = _aim(rng, xy, scene.objects, 0.6)
    elif kind == "district":
        xy = scene.sample_free_point(rng, 1.0)
        height = float(rng.uniform(2.0, 30.0))
        pitch = math.radians(rng.uniform(-45.0, 0.0))
        landmarks = tuple(o for o in scene.objects if o.category not in ("building", "tree"))
        yaw = _aim(rng, xy, landmarks, 0.5)
    else:
        ego = scene.ego
        heading = float(ego.heading)
        ahead = float(rng.uniform(0.0, 30.0))
        side = float(rng.normal(0.0, 1.5))
        xy = np.array(
            [
                ego.position[0] + ahead * math.cos(heading) - side * math.sin(heading),
                ego.position[1] + ahead * math.sin(heading) + side * math.cos(heading),
            ]
        )
        height = float(rng.uniform(1.3, 2.0))
        pitch = math.radians(rng.uniform(-10.0, 2.0))
        azimuths = (0.0, 55.0, -55.0, 110.0, -110.0, 180.0)  # a nuScenes-style six-camera rig
        yaw = heading + math.radians(azimuths[int(rng.integers(6))] + rng.normal(0.0, 8.0))
    cam = Camera(phi=0.0, height=float(height), pitch=float(pitch), hfov=hfov, width=size, height_px=size, far=60.0)
    return Pose(float(xy[0]), float(xy[1]), 0.0, float(yaw)), cam


CLOSEUP_RANGE = (0.6, 3.0)  # camera-to-footprint distance of a close-up [m]
CLOSEUP_HFOV = (25.0, 75.0)  # its horizontal FoV [deg]: narrower than any rig's, so the object gets the pixels


def closeup_view(scene: Any, rng: np.random.Generator, size: int, tries: int = 30) -> tuple[Pose, Camera] | None:
    """A camera framed on one object: a free point 0.6-3 m from its footprint with a clear line of sight to its
    centre, aimed at it, the FoV narrowed so the object spans about 60-90 % of the frame's width. None when no
    object of ``scene`` gets such a point within ``tries`` draws (the caller then samples an ordinary view).

    Why: at the rigs' 75-120 deg a chair is a few 8 px patches at 128 px, where chair and armchair or table and
    desk differ by a pixel or two; a close-up is a higher-resolution look at the same mesh, rendered, not upsampled.
    """
    import pybullet as p

    objects = [o for o in scene.objects if o.category not in ("building", "tree")]
    if not objects:
        return None
    for _ in range(tries):
        o = objects[int(rng.integers(len(objects)))]
        xy = scene.sample_free_point(rng, 0.25)
        dist = float(o.footprint_distance(xy))
        if not CLOSEUP_RANGE[0] <= dist <= CLOSEUP_RANGE[1]:
            continue
        height = float(rng.uniform(0.25, 1.8))
        centre = np.array(o.position[:2], dtype=float)
        centre_z = float(o.position[2])  # the bounding box's centre: objects stand on the ground
        eye = [float(xy[0]), float(xy[1]), height]
        hit = p.rayTest(eye, [float(centre[0]), float(centre[1]), centre_z], physicsClientId=scene.client)[0][0]
        if hit != o.body_id:
            continue  # a wall or another piece is in the way
        ground = float(np.hypot(*(centre - xy)))
        radius = float(np.hypot(o.half_extents[0], o.half_extents[1]))
        fill = rng.uniform(0.6, 0.9)
        hfov = math.degrees(2.0 * math.atan2(radius / fill, max(ground - radius, 0.2)))
        hfov = float(np.clip(hfov, *CLOSEUP_HFOV))
        yaw = math.atan2(centre[1] - xy[1], centre[0] - xy[0]) + float(rng.normal(0.0, 0.05))
        pitch = float(np.clip(math.atan2(centre_z - height, ground), math.radians(-45.0), math.radians(10.0)))
        cam = Camera(phi=0.0, height=height, pitch=pitch, hfov=math.radians(hfov), width=size, height_px=size, far=60.0)
        return Pose(float(xy[0]), float(xy[1]), 0.0, float(yaw)), cam
    return None


def randomise_structure(scene: Any, rng: np.random.Generator) -> None:
    """Recolour what is not an object (floor, walls, road, pavements) with muted random tones: the towers must
    not learn that a floor is always one grey. Objects keep their colours: those are labels."""
    import pybullet as p

    objects = {o.body_id for o in scene.objects}
    if getattr(scene, "ego_body_id", -1) >= 0:
        objects.add(scene.ego_body_id)
    for body in range(p.getNumBodies(physicsClientId=scene.client)):
        uid = p.getBodyUniqueId(body, physicsClientId=scene.client)
        if uid in objects or rng.random() < 0.3:
            continue
        h, s, v = rng.random(), rng.uniform(0.0, 0.3), rng.uniform(0.35, 0.95)
        rgb = colorsys.hsv_to_rgb(h, s, v)
        p.changeVisualShape(uid, -1, rgbaColor=[*rgb, 1.0], physicsClientId=scene.client)


def lighting(rng: np.random.Generator) -> dict[str, Any]:
    """TinyRenderer lighting drawn at random: direction, colour, ambient / diffuse / specular shares."""
    az, el = rng.uniform(0, 2 * math.pi), rng.uniform(math.radians(20), math.radians(85))
    return {
        "lightDirection": [math.cos(el) * math.cos(az), math.cos(el) * math.sin(az), math.sin(el)],
        "lightColor": list(rng.uniform(0.8, 1.0, size=3)),
        "lightAmbientCoeff": float(rng.uniform(0.4, 0.8)),
        "lightDiffuseCoeff": float(rng.uniform(0.3, 0.7)),
        "lightSpecularCoeff": float(rng.uniform(0.0, 0.2)),
        "shadow": 0,
    }


def render_view(scene: Any, pose: Pose, cam: Camera, light: dict[str, Any]) -> dict[str, np.ndarray]:
    """RGB, metric depth and the body-id segmentation of one camera (TinyRenderer, with ``light``)."""
    import pybullet as p

    from scenes.rendering import camera_eye_and_target, linearize_depth

    eye, target = camera_eye_and_target(cam, pose)
    view = p.computeViewMatrix(eye, target, [0, 0, 1])
    proj = p.computeProjectionMatrixFOV(math.degrees(cam.vfov), cam.width / cam.height_px, cam.near, cam.far)
    _, _, rgba, zbuf, seg = p.getCameraImage(
        cam.width, cam.height_px, view, proj, renderer=p.ER_TINY_RENDERER, physicsClientId=scene.client, **light
    )
    shape = (cam.height_px, cam.width)
    rgb = np.asarray(rgba, dtype=np.uint8).reshape(*shape, 4)[:, :, :3].copy()
    depth = linearize_depth(np.asarray(zbuf, dtype=np.float64).reshape(shape), cam.near, cam.far)
    return {"rgb": rgb, "depth": depth, "seg": np.asarray(seg, dtype=np.int64).reshape(shape)}


def label_maps(
    scene: Any, seg: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray, list[tuple[SceneObject, np.ndarray]]]:
    """``category``, ``colour`` and ``instance`` maps from a body-id segmentation, and the objects in view with
    their pixel masks (largest first). Bodies holding several objects (a city block's buildings) take the first."""
    by_body: dict[int, SceneObject] = {}
    for o in scene.objects:
        by_body.setdefault(o.body_id, o)
    category = np.zeros(seg.shape, np.uint8)
    colour = np.zeros(seg.shape, np.uint8)
    instance = np.zeros(seg.shape, np.uint8)
    seen = []
    ids, counts = np.unique(seg, return_counts=True)
    for body, _ in sorted(zip(ids, counts, strict=True), key=lambda t: -t[1]):
        obj = by_body.get(int(body))
        if obj is None or len(seen) >= 254:
            continue
        mask = seg == body
        category[mask] = category_index(obj.category)
        colour[mask] = colour_index(obj.color)
        instance[mask] = len(seen) + 1
        seen.append((obj, mask))
    return category, colour, instance, seen


def render_shard(spec: ShardSpec) -> dict[str, np.ndarray]:
    """Every view of one shard (module docstring: a function of the spec only)."""
    import scenes

    rows: dict[str, list] = {k: [] for k in ("rgb", "depth", "category", "colour", "instance", "caption")}
    meta: dict[str, list] = {"kind": [], "scene_seed": [], "height": [], "pitch": [], "hfov": []}
    for kind, seed in scene_seeds(spec):
        rng = np.random.default_rng([seed, 7])
        scene = scenes.make(scene_config(kind, rng), seed)
        try:
            randomise_structure(scene, rng)
            closeup = spec.closeup if spec.split == "train" and kind != "road" else 0.0
            for _ in range(spec.views):
                view = closeup_view(scene, rng, spec.image_size) if closeup and rng.random() < closeup else None
                pose, cam = view or sample_view(kind, scene, rng, spec.image_size)
                out = render_view(scene, pose, cam, lighting(rng))
                category, colour, instance, seen = label_maps(scene, out["seg"])
                rows["rgb"].append(out["rgb"])
                rows["depth"].append(np.minimum(out["depth"], cam.far).astype(np.float16))
                rows["category"].append(category)
                rows["colour"].append(colour)
                rows["instance"].append(instance)
                rows["caption"].append(caption(kind, scene, pose, cam, seen, out["depth"]))
                for key, value in zip(meta, (kind, seed, cam.height, cam.pitch, cam.hfov), strict=True):
                    meta[key].append(value)
        finally:
            scene.close()
    arrays = {k: np.stack(v) for k, v in rows.items() if k != "caption"}
    arrays["caption"] = np.asarray(rows["caption"], dtype=str)
    arrays["kind"] = np.asarray(meta["kind"], dtype=str)
    arrays["scene_seed"] = np.asarray(meta["scene_seed"], dtype=np.int64)
    for key in ("height", "pitch", "hfov"):
        arrays[key] = np.asarray(meta[key], dtype=np.float32)
    return arrays


def write_shard(spec: ShardSpec, root: Path) -> Path:
    """Render ``spec`` into ``root/spec.name`` atomically (temporary name, then rename)."""
    path = root / spec.name
    tmp = root / f".{spec.name}.{os.getpid()}.tmp"
    with tmp.open("wb") as fh:  # a file object: numpy would append .npz to the temporary name
        np.savez_compressed(fh, **render_shard(spec))
    tmp.replace(path)
    return path


def load_shard(path: str | Path) -> dict[str, np.ndarray]:
    """A shard's arrays (no pickles)."""
    with np.load(path, allow_pickle=False) as z:
        return {k: z[k] for k in z.files}


def shard_specs(cfg: Any) -> list[ShardSpec]:
    """Every shard of a corpus section (train, then eval)."""
    shape = (tuple(cfg.kinds), cfg.scenes_per_kind, cfg.views, cfg.image_size, cfg.closeup)
    return [
        ShardSpec(split, i, cfg.seed, *shape)
        for split, count in (("train", cfg.train_shards), ("eval", cfg.eval_shards))
        for i in range(count)
    ]


def check_held_out(specs: list[ShardSpec]) -> None:
    """Refuse a corpus whose evaluation scenes share a seed with its training scenes."""
    train = {s for spec in specs if spec.split == "train" for s in scene_seeds(spec)}
    held = {s for spec in specs if spec.split == "eval" for s in scene_seeds(spec)}
    if train & held:
        raise ValueError(f"{len(train & held)} evaluation scenes share a seed with training scenes")


def build_corpus(cfg: Any, root: Path, workers: int = 1) -> Iterator[Path]:
    """Render every missing shard of ``cfg`` into ``root``, yielding each path as it is finished (resumable:
    shards already there are kept; stale temporary files are removed)."""
    root.mkdir(parents=True, exist_ok=True)
    for stale in root.glob(".*.tmp"):
        stale.unlink()
    specs = shard_specs(cfg)
    check_held_out(specs)
    (root / "corpus.json").write_text(
        json.dumps(
            {
                "categories": list(CATEGORIES),
                "colours": list(COLOURS),
                "image_size": cfg.image_size,
                "train_shards": cfg.train_shards,
                "eval_shards": cfg.eval_shards,
                "kinds": list(cfg.kinds),
            },
            indent=2,
        )
    )
    todo = [s for s in specs if not (root / s.name).is_file()]
    if workers <= 1:
        for spec in todo:
            yield write_shard(spec, root)
        return
    with ProcessPoolExecutor(workers) as pool:
        yield from pool.map(write_shard, todo, [root] * len(todo))


def shard_paths(root: Path, split: str) -> list[Path]:
    """The finished shards of ``split`` in index order."""
    return sorted(root.glob(f"{split}-*.npz"))
