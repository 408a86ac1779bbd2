"""How instructions name things: objects by colour, size and category (or a synonym), rooms by kind.

Open vocabulary: an object is named by any of several words for its category ("couch" or "settee" for a
sofa, "bookcase" for a bookshelf), optionally with its colour (the palette's words and their synonyms) and,
when it is the biggest or smallest of its kind in the scene, a size word. :func:`resolve` reads such a phrase
back into the scene's objects, so a generated phrase always names the object it was made for (the tests
check the round trip). Every category word here must parse to its category with
:func:`scenes.indoor.query.parse`.
"""

from __future__ import annotations

import re

import numpy as np

from lab.types import SceneObject
from scenes.indoor.query import parse

# Words for each catalogue category, the category's own name first. A subset of the scene's synonyms: the ones
# a person would say for this piece ("wc" and "stool" parse, but sound wrong for a generated instruction).
CATEGORY_WORDS: dict[str, tuple[str, ...]] = {
    "chair": ("chair", "seat"),
    "armchair": ("armchair", "easy chair"),
    "table": ("table",),
    "sofa": ("sofa", "couch", "settee"),
    "bed": ("bed",),
    "cabinet": ("cabinet", "cupboard", "wardrobe"),
    "bookshelf": ("bookshelf", "bookcase", "shelf"),
    "plant": ("plant", "potted plant", "houseplant"),
    "lamp": ("lamp", "floor lamp"),
    "tv stand": ("tv stand", "tv", "television"),
    "desk": ("desk", "writing desk"),
    "toilet": ("toilet",),
    "sink": ("sink", "washbasin", "basin"),
}
COLOR_WORDS: dict[str, tuple[str, ...]] = {"grey": ("grey", "gray"), "purple": ("purple", "violet")}
SIZE_WORDS: dict[str, tuple[str, ...]] = {"large": ("large", "big"), "small": ("small", "little")}
_SIZE_OF = {w: size for size, words in SIZE_WORDS.items() for w in words}
SIZE_MARGIN = 1.08  # an object is "large" only when its footprint is this much bigger than the next one's
ROOM_WORDS: dict[str, tuple[str, ...]] = {
    "living room": ("living room", "lounge"),
    "hallway": ("hallway", "corridor", "hall"),
    "office": ("office", "study"),
    "bathroom": ("bathroom", "washroom"),
}


def footprint_area(obj: SceneObject) -> float:
    """Footprint area [m^2] of an object's bounding box."""
    return 4.0 * obj.half_extents[0] * obj.half_extents[1]


def size_of(obj: SceneObject, objects: tuple[SceneObject, ...] | list[SceneObject]) -> str | None:
    """``"large"`` or ``"small"`` when ``obj`` is clearly the biggest or smallest of its category among
    ``objects`` (by ``SIZE_MARGIN``), else None (also when it is the only one)."""
    others = [footprint_area(o) for o in objects if o.category == obj.category and o.name != obj.name]
    if not others:
        return None
    a = footprint_area(obj)
    if a >= SIZE_MARGIN * max(others):
        return "large"
    if a * SIZE_MARGIN <= min(others):
        return "small"
    return None


def _pick(rng: np.random.Generator, words: tuple[str, ...]) -> str:
    return words[int(rng.integers(len(words)))]


def object_phrase(
    obj: SceneObject,
    objects: tuple[SceneObject, ...] | list[SceneObject],
    rng: np.random.Generator,
    color: bool = True,
    size: bool = True,
) -> str:
    """A phrase naming ``obj``: ``"blue couch"``, ``"large grey bookcase"``, ``"plant"``.

    Args:
        obj: the object.
        objects: the scene's objects (for the size word).
        rng: draws the synonyms.
        color: name the colour.
        size: add a size word where one applies.
    """
    words = [_pick(rng, CATEGORY_WORDS.get(obj.category, (obj.category,)))]
    if color:
        words.insert(0, _pick(rng, COLOR_WORDS.get(obj.color, (obj.color,))))
    big = size_of(obj, objects) if size else None
    if big is not None:
        words.insert(0, _pick(rng, SIZE_WORDS[big]))
    return " ".join(words)


def resolve(phrase: str, objects: tuple[SceneObject, ...] | list[SceneObject]) -> list[SceneObject]:
    """The objects a phrase names: colour and category (or synonym) as the scene reads them, then a size word
    keeps the biggest or smallest of those. An unknown word or no category names nothing."""
    words = re.findall(r"[a-z]+", phrase.lower())
    sizes = {_SIZE_OF[w] for w in words if w in _SIZE_OF}
    color, category, rest = parse(" ".join(w for w in words if w not in _SIZE_OF))
    if category is None or rest or len(sizes) > 1:
        return []
    out = [o for o in objects if o.category == category and (color is None or o.color == color)]
    if sizes and len(out) > 1:
        pick = max if sizes == {"large"} else min
        out = [pick(out, key=footprint_area)]
    return out


def room_phrase(room, rooms: tuple, objects: tuple[SceneObject, ...], rng: np.random.Generator) -> str:
    """How an instruction names a room: by kind ("the kitchen", "the corridor") when that kind is unique in
    the apartment, else by kind and a piece in it ("the bedroom with the blue bed")."""
    kind_word = _pick(rng, ROOM_WORDS.get(room.kind, (room.kind,)))
    if sum(r.kind == room.kind for r in rooms) == 1:
        return f"the {kind_word}"
    inside = [o for o in objects if o.room == room.name]
    if not inside:
        return f"the {kind_word}"
    # The room's biggest piece reads best ("the bedroom with the blue bed", not "... with the red lamp").
    big = max(inside, key=footprint_area)
    return f"the {kind_word} with the {object_phrase(big, objects, rng, size=False)}"
