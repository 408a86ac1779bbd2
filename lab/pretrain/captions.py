"""Captions of corpus views from scene metadata: the objects in view with colour, size and side, the room, the
landmarks, the road.

"a large red sofa on the left, a blue chair ahead and a lamp on the right, in the living room". Objects are named
largest first (pixel area, at most three); an object is "large" / "small" when it is clearly the biggest /
smallest of its category in the scene (footprint area, as instructions name them). Every word is in ``WORDS``.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from lab.pretrain.labels import CATEGORIES, COLOURS, MIN_PIXELS, SIDES
from lab.types import Camera, Pose, SceneObject

SIZE_MARGIN = 1.15  # footprint ratio to the next of its kind for "large" / "small"
MAX_OBJECTS = 3
ROOM_KINDS = ("living room", "kitchen", "bedroom", "bathroom", "office", "hallway", "dining room", "studio")
FILLER = ("a", "an", "the", "on", "in", "and", "of", "view", "left", "right", "ahead", "large", "small", "wall")
SCENE_WORDS = ("an", "with", "aerial", "street", "city", "road", "empty", "from", "above", "floor", "room")
WORDS: tuple[str, ...] = tuple(
    dict.fromkeys(
        w for phrase in (*CATEGORIES, *COLOURS, *ROOM_KINDS, *FILLER, *SCENE_WORDS, *SIDES) for w in phrase.split()
    )
)
SIDE_PHRASE = {"left": "on the left", "ahead": "ahead", "right": "on the right"}


def _size_word(obj: SceneObject, scene: Any) -> str:
    mine = obj.half_extents[0] * obj.half_extents[1]
    others = sorted(o.half_extents[0] * o.half_extents[1] for o in scene.objects if o.category == obj.category)
    if len(others) < 2:
        return ""
    if mine >= others[-1] and mine > SIZE_MARGIN * others[-2]:
        return "large"
    if mine <= others[0] and others[1] > SIZE_MARGIN * mine:
        return "small"
    return ""


def _phrase(obj: SceneObject, mask: np.ndarray, scene: Any, kind: str) -> str:
    xs = np.nonzero(mask)[1]
    side = SIDES[min(int(3 * float(xs.mean()) / mask.shape[1]), 2)]
    words = [w for w in (_size_word(obj, scene) if kind != "road" else "", obj.color, obj.category) if w]
    article = "an" if words[0][0] in "aeiou" else "a"
    return f"{article} {' '.join(words)} {SIDE_PHRASE[side]}"


def _join(phrases: list[str]) -> str:
    return phrases[0] if len(phrases) == 1 else ", ".join(phrases[:-1]) + " and " + phrases[-1]


def _room_kind(scene: Any, pose: Pose) -> str | None:
    room_at = getattr(scene, "room_at", None)
    room = room_at(np.array([pose.x, pose.y])) if room_at else None
    kind = getattr(room, "kind", None)
    return kind if kind in ROOM_KINDS else None


def caption(
    kind: str, scene: Any, pose: Pose, cam: Camera, seen: list[tuple[SceneObject, np.ndarray]], depth: np.ndarray
) -> str:
    """The caption of one view (module docstring); ``seen`` are the objects in view with masks, largest first."""
    named = [(o, m) for o, m in seen if m.sum() >= MIN_PIXELS and o.category in CATEGORIES][:MAX_OBJECTS]
    phrases = [_phrase(o, m, scene, kind) for o, m in named]
    if kind in ("apartment", "studio"):
        room = _room_kind(scene, pose)
        where = f"in the {room}" if room else ""
        body = _join(phrases) if phrases else ("a view of a wall" if float(np.median(depth)) < 1.0 else "an empty room")
        return f"{body} {where}".strip()
    if kind == "district":
        aerial = cam.height > 10.0 or cam.pitch < -math.radians(25.0)
        lead = "an aerial view of the city" if aerial else "a city street"
        return f"{lead} with {_join(phrases)}" if phrases else f"{lead} from above" if aerial else "an empty street"
    return f"a road with {_join(phrases)}" if phrases else "an empty road"
