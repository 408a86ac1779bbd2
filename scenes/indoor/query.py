"""Matching how an instruction names furniture ("the red couches") to catalogue categories and colours."""

from __future__ import annotations

import re
from typing import NamedTuple

from scenes.indoor.furniture import CATALOGUE, PALETTE

# Words and phrases an instruction may use for a category, mapped to the catalogue name.
SYNONYMS: dict[str, str] = {
    "couch": "sofa",
    "settee": "sofa",
    "seat": "chair",
    "stool": "chair",
    "potted plant": "plant",
    "houseplant": "plant",
    "house plant": "plant",
    "flower pot": "plant",
    "tv": "tv stand",
    "television": "tv stand",
    "tv unit": "tv stand",
    "tv stand": "tv stand",
    "bookcase": "bookshelf",
    "book shelf": "bookshelf",
    "shelf": "bookshelf",
    "wardrobe": "cabinet",
    "cupboard": "cabinet",
    "dresser": "cabinet",
    "closet": "cabinet",
    "floor lamp": "lamp",
    "light": "lamp",
    "dining table": "table",
    "coffee table": "table",
    "writing desk": "desk",
    "wc": "toilet",
    "basin": "sink",
    "washbasin": "sink",
    "easy chair": "armchair",
    "arm chair": "armchair",
}
COLOR_SYNONYMS: dict[str, str] = {"gray": "grey", "violet": "purple", "dark": "black"}

_VOCAB = {w for phrase in (*CATALOGUE, *SYNONYMS, *PALETTE, *COLOR_SYNONYMS) for w in phrase.split()}


def _singular(word: str) -> str:
    """Naive English singular, tried only for words the vocabulary does not know ("chairs", "couches")."""
    if word in _VOCAB:
        return word
    for suffix, repl in (("ves", "f"), ("ies", "y"), ("es", ""), ("s", "")):
        if word.endswith(suffix) and word[: -len(suffix)] + repl in _VOCAB:
            return word[: -len(suffix)] + repl
    return word


# Words that name no particular thing: "the red one" is a colour alone, "the red unicorn" is not.
FILLER = frozenset({"the", "a", "an", "one", "ones", "thing", "things", "object", "objects", "some", "any", "all"})
_PHRASES = sorted({*CATALOGUE, *SYNONYMS}, key=lambda s: (-len(s), s))  # longest first: "tv stand" over "tv"


class Query(NamedTuple):
    """What a phrase names: ``color`` and ``category`` (None when absent) and the ``rest`` of its words."""

    color: str | None
    category: str | None
    rest: tuple[str, ...]


def parse(query: str) -> Query:
    """Colour and category a phrase names: ``"Red couches"`` -> ``Query("red", "sofa", ())``."""
    words = [_singular(w) for w in re.findall(r"[a-z]+", query.lower())]
    color = next((COLOR_SYNONYMS.get(w, w) for w in words if w in PALETTE or w in COLOR_SYNONYMS), None)
    text = " " + " ".join(w for w in words if w not in PALETTE and w not in COLOR_SYNONYMS) + " "
    category = next((SYNONYMS.get(ph, ph) for ph in _PHRASES if f" {ph} " in text), None)
    for ph in _PHRASES:
        text = text.replace(f" {ph} ", " ")
    rest = tuple(w for w in text.split() if w not in FILLER)
    return Query(color, category, rest)
