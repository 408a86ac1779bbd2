"""Matching how an instruction names a structure of the city ("the tall red building", "water tank") to objects.

A phrase is read as an optional colour, an optional size word and a category (or a synonym of one); plurals are
singularised. "tall" keeps the buildings of the upper third of the height range, "short" the lower third;
"tallest" / "shortest" keep the one extreme object of the category. "landmark" names every landmark.
"""

from __future__ import annotations

import re
from typing import NamedTuple

from lab.types import SceneObject
from scenes.indoor.furniture import PALETTE
from scenes.indoor.query import COLOR_SYNONYMS, FILLER
from scenes.outdoor.landmarks import LANDMARKS

CATEGORIES = ("building", "tree", *(k.category for k in LANDMARKS))
LANDMARK = "landmark"  # pseudo-category: every structure that is not a building or a tree
SYNONYMS: dict[str, str] = {
    "house": "building",
    "office": "building",
    "block of flats": "building",
    "apartment block": "building",
    "skyscraper": "building",
    "high rise": "building",
    "highrise": "building",
    "watertower": "water tower",
    "water tank": "water tower",
    "tank": "water tower",
    "smokestack": "chimney",
    "smoke stack": "chimney",
    "stack": "chimney",
    "spire": "tower",
    "monument": "obelisk",
    "pillar": "obelisk",
    "needle": "obelisk",
    "archway": "arch",
    "gate": "arch",
    "sculpture": "statue",
    "cupola": "dome",
    "rotunda": "dome",
    "tower crane": "crane",
    "structure": LANDMARK,
    "landmark": LANDMARK,
}
TALL_WORDS = {"skyscraper": "tall", "high rise": "tall", "highrise": "tall"}  # synonyms that imply a size
SIZES: dict[str, str] = {
    "tall": "tall",
    "high": "tall",
    "big": "tall",
    "large": "tall",
    "short": "short",
    "low": "short",
    "small": "short",
    "little": "short",
    "tallest": "tallest",
    "highest": "tallest",
    "biggest": "tallest",
    "shortest": "shortest",
    "lowest": "shortest",
    "smallest": "shortest",
}
_PHRASES = sorted({*CATEGORIES, *SYNONYMS}, key=lambda s: (-len(s), s))  # longest first: "water tower" first
_VOCAB = {w for ph in (*_PHRASES, *PALETTE, *COLOR_SYNONYMS, *SIZES) for w in ph.split()}


def _singular(word: str) -> str:
    """Naive singular, tried only for words the vocabulary does not know ("towers", "trees", "buildings")."""
    if word in _VOCAB:
        return word
    for suffix, repl in (("ies", "y"), ("es", ""), ("s", "")):
        if word.endswith(suffix) and word[: -len(suffix)] + repl in _VOCAB:
            return word[: -len(suffix)] + repl
    return word


class Query(NamedTuple):
    """What a phrase names: colour, size word, category (each None when absent) and the leftover words."""

    color: str | None
    size: str | None
    category: str | None
    rest: tuple[str, ...]


def parse(query: str) -> Query:
    """``"the tall red buildings"`` -> ``Query("red", "tall", "building", ())``."""
    words = [_singular(w) for w in re.findall(r"[a-z]+", query.lower().replace("-", " "))]
    color = next((COLOR_SYNONYMS.get(w, w) for w in words if w in PALETTE or w in COLOR_SYNONYMS), None)
    text = " " + " ".join(w for w in words if w not in PALETTE and w not in COLOR_SYNONYMS) + " "
    # Categories before size words: "high rise" is a building, not "high" + "rise".
    phrase = next((ph for ph in _PHRASES if f" {ph} " in text), None)
    for ph in _PHRASES:
        text = text.replace(f" {ph} ", " ")
    left = text.split()
    size = next((SIZES[w] for w in left if w in SIZES), TALL_WORDS.get(phrase or ""))
    rest = tuple(w for w in left if w not in SIZES and w not in FILLER)
    return Query(color, size, SYNONYMS.get(phrase, phrase) if phrase else None, rest)


def match(objects: tuple[SceneObject, ...], query: str, height_range: tuple[float, float]) -> list[SceneObject]:
    """Objects a phrase names (see the module docstring); an unknown thing or an empty phrase names none.

    Args:
        objects: the scene's objects.
        query: the phrase.
        height_range: (min, max) building height [m] of the scene, for "tall" and "short".
    """
    q = parse(query)
    if q.category is None and (q.color is None or q.rest):
        return []
    out = [
        o
        for o in objects
        if (
            q.category is None
            or o.category == q.category
            or (q.category == LANDMARK and o.category not in ("building", "tree"))
        )
        and (q.color is None or o.color == q.color)
    ]
    if q.size in ("tall", "short") and out:
        lo, hi = height_range
        third = (hi - lo) / 3
        height = {o.name: 2 * o.half_extents[2] for o in out}
        if q.category == "building":
            keep = (lambda h: h >= hi - third) if q.size == "tall" else (lambda h: h <= lo + third)
        else:  # relative to the matches themselves: the tall trees are the upper third of the trees
            a, b = min(height.values()), max(height.values())
            keep = (lambda h: h >= b - (b - a) / 3) if q.size == "tall" else (lambda h: h <= a + (b - a) / 3)
        out = [o for o in out if keep(height[o.name])]
    elif q.size in ("tallest", "shortest") and out:
        pick = max if q.size == "tallest" else min
        out = [pick(out, key=lambda o: o.half_extents[2])]
    return out
