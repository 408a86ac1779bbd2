"""Question-answer pairs from scene metadata, for NavFoM's QA branch (image QA and video QA).

Image QA asks about what ONE camera image at a pose shows ("what colour is the chair in front of you?" ->
"red"); video QA asks about a clip of the trajectory ("which room was first?" -> "kitchen"). Answers come from
the scene's object metadata (category, colour, room) and the lab's visibility test
(:func:`lab.tasks.visibility.look`: the pinhole frustum and PyBullet rays), so an answer is true of the rendered
frames, not merely of the map. Only *clear* objects are asked about; a *glimpsed* but unclear object makes a
question ambiguous, so questions it could confuse are not asked; "no" answers need the thing not even glimpsed.

Every word of every question and answer is in the tiny tokenizer's vocabulary
(:func:`lab.navfom.tokenizer.vocabulary`), so the tiny model never sees ``<unk>``: categories the vocabulary
lacks are renamed (``bookshelf`` -> "shelf", ``tv stand`` -> "tv") or, where no word fits (``armchair``,
most landmarks), never asked about, though they still count as confusers of the categories they resemble.

Scenes: indoor (furniture, rooms; the protocol's room too), outdoor (buildings, trees, the red tower), driving
(other cars) get image QA; video QA needs rooms (indoor only). A scene without named objects gets none; every
function returns ``[]`` when nothing can be asked.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from functools import cache
from typing import Literal

import numpy as np

from lab.tasks.visibility import Seen, look
from lab.types import Camera, Pose, Rig

MAX_RANGE_INDOOR = 6.0  # [m] farthest clear object indoors (a 0.45 m chair still spans ~6 px at 128 px, 90 deg)
MAX_RANGE_OUTDOOR = 30.0  # [m] outdoors and on roads: buildings and cars are metres wide
ROOM_MARGIN = 0.2  # [m] a pose counts as in a room this far inside its wall centre lines (doorways flicker)

# Catalogue names the vocabulary lacks, renamed to the word an instruction would use (scenes.indoor.query
# reads "shelf" and "tv" back to these categories).
CATEGORY_WORDS: dict[str, str] = {"bookshelf": "shelf", "tv stand": "tv"}
# Categories that look like one another in a 128 px frame: an armchair is a small sofa (same builder) and a
# kind of chair; a desk is a table with sides; a water tower is a tower on legs.
CONFUSERS: dict[str, tuple[str, ...]] = {
    "chair": ("armchair",),
    "sofa": ("armchair",),
    "armchair": ("chair", "sofa"),
    "table": ("desk",),
    "desk": ("table",),
    "tower": ("water tower",),
    "water tower": ("tower",),
}
# What "is there a ... ?" may ask about with the answer "no", per scene type, besides the scene's own
# categories: things of that world that may be absent.
NEGATIVES: dict[str, tuple[str, ...]] = {
    "indoor": ("chair", "table", "sofa", "bed", "cabinet", "bookshelf", "plant", "lamp", "tv stand", "desk", "toilet"),
    "outdoor": ("building", "tree", "tower"),
    "driving": ("car", "truck", "bus", "bicycle"),
}
# Colours counted in "how many red objects ...": not green (plant foliage), black (screens, feet, roofs),
# white (bed linen), grey (lamp poles, handles) or brown (tree trunks), which uncounted parts also show.
COUNT_COLOURS = ("red", "blue", "yellow", "orange", "purple")
NUMBERS = ("zero", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten")

_TOKEN = re.compile(r"\w+|[^\w\s]")


@dataclass(frozen=True)
class QAPair:
    """One question about an episode's recorded frames and its short answer.

    Attributes:
        kind: "image" (one frame of one camera) or "video" (a clip of front-camera frames).
        question: the question, lower-case, ending in "?".
        answer: one to three words.
        frames: indices of the episode's recorded steps the question is about: one step for image QA, the
            clip's steps in time order for video QA.
        camera: image QA: which camera of the rig (index into ``rig.cameras``); video QA: 0, the front one.
    """

    kind: Literal["image", "video"]
    question: str
    answer: str
    frames: tuple[int, ...]
    camera: int = 0

    def __post_init__(self) -> None:
        if self.kind not in ("image", "video"):
            raise ValueError(f"QAPair.kind must be 'image' or 'video', got {self.kind!r}")
        if not self.frames or (self.kind == "image" and len(self.frames) != 1):
            raise ValueError(f"QAPair.frames: image QA needs one step, video QA at least one, got {self.frames}")
        if not 1 <= len(self.answer.split()) <= 3:
            raise ValueError(f"QAPair.answer must be one to three words, got {self.answer!r}")


def words(text: str) -> list[str]:
    """The tiny tokenizer's pre-tokens of ``text``: lower-cased words and punctuation marks."""
    return _TOKEN.findall(text.lower())


@cache
def _vocab() -> frozenset[str]:
    from lab.navfom.tokenizer import vocabulary  # pure python: no torch

    return frozenset(vocabulary())


def category_word(category: str) -> str | None:
    """The words a question uses for ``category`` ("bookshelf" -> "shelf"), or None when the vocabulary has
    none for it ("armchair")."""
    name = CATEGORY_WORDS.get(category, category)
    return name if all(w in _vocab() for w in words(name)) else None


# Scene types asked about like another: the protocol's 5 x 5 m room is an indoor room with indoor furniture.
QA_AS: dict[str, str] = {"protocol": "indoor"}


def _scene_type(scene) -> str:
    """The scene's config ``type`` as QA treats it ("indoor", "outdoor", "driving", "empty"; the protocol room is
    "indoor"; "" when it has no config)."""
    kind = str(getattr(getattr(scene, "cfg", None), "type", ""))
    return QA_AS.get(kind, kind)


# -- image QA -----------------------------------------------------------------------------------------------


def _group(category: str) -> set[str]:
    return {category, *CONFUSERS.get(category, ())}


def _colour_question(view: list[Seen], rng: np.random.Generator) -> tuple[str, str] | None:
    """ "what colour is the chair ...?": a category with exactly one glimpsed member of its look-alike group,
    and that one clear."""
    options = []
    for cat in sorted({s.obj.category for s in view if s.clear}):
        word = category_word(cat)
        group = [s for s in view if s.glimpsed and s.obj.category in _group(cat)]
        if word and len(group) == 1 and group[0].clear and group[0].obj.color in _vocab():
            options.append((word, group[0].obj.color))
    if not options:
        return None
    word, colour = options[int(rng.integers(len(options)))]
    template = ("what colour is the {} in front of you?", "what color is the {} in the image?")[int(rng.integers(2))]
    return template.format(word), colour


def _exists_question(view: list[Seen], negatives: Sequence[str], rng: np.random.Generator) -> tuple[str, str] | None:
    """ "is there a sofa in front of you?": asked only when both a "yes" (a clear one) and a "no" (a category
    not even glimpsed, nor any look-alike) exist, then the answer is a fair coin, so yes and no balance."""
    glimpsed = {s.obj.category for s in view if s.glimpsed}
    yes = sorted({w for s in view if s.clear and (w := category_word(s.obj.category))})
    pool = sorted({*negatives, *(s.obj.category for s in view)})
    no = sorted({w for c in pool if not (_group(c) & glimpsed) and (w := category_word(c))} - set(yes))
    if not yes or not no:
        return None
    answer = "yes" if rng.random() < 0.5 else "no"
    options = yes if answer == "yes" else no
    word = options[int(rng.integers(len(options)))]
    article = "an" if word[0] in "aeiou" else "a"
    template = ("is there {} {} in front of you?", "is there {} {} in the image?")[int(rng.integers(2))]
    return template.format(article, word), answer


def _count_question(view: list[Seen], rng: np.random.Generator) -> tuple[str, str] | None:
    """ "how many red objects are in front of you?": a colour whose glimpsed objects are all clear (none cut
    off or half hidden, which would make the count ambiguous), one to ten of them."""
    options = []
    for colour in COUNT_COLOURS:
        seen = [s for s in view if s.glimpsed and s.obj.color == colour]
        if seen and all(s.clear for s in seen) and len(seen) < len(NUMBERS):
            options.append((colour, NUMBERS[len(seen)]))
    if not options:
        return None
    colour, number = options[int(rng.integers(len(options)))]
    template = ("how many {} objects are in front of you?", "how many {} objects are there?")[int(rng.integers(2))]
    return template.format(colour), number


def image_qa(
    scene,
    pose: Pose,
    rig: Rig,
    step: int,
    rng: np.random.Generator,
    max_pairs: int = 2,
    *,
    max_range: float | None = None,
) -> list[QAPair]:
    """Up to ``max_pairs`` questions answerable from one camera image of ``rig`` at ``pose``.

    Cameras are tried in a random order; per camera the question kinds (colour, yes/no existence, colour
    count) in a random order; one pair per kind and camera, no question twice.

    Args:
        scene: a built scene (its ``objects``, ``client`` and ``cfg.type`` are read).
        pose: the body's pose when the step's frames were rendered (world frame, [m, rad]).
        rig: the body's cameras; ``QAPair.camera`` indexes ``rig.cameras``.
        step: index of the episode's recorded step the frames belong to.
        rng: the only source of randomness (same state, same pairs).
        max_pairs: most pairs returned.
        max_range: farthest clear object [m]; default ``MAX_RANGE_INDOOR`` indoors, ``MAX_RANGE_OUTDOOR``
            elsewhere.

    Returns:
        The pairs; ``[]`` when the scene has no named objects or none is clearly in view.
    """
    kind = _scene_type(scene)
    if max_pairs <= 0 or not scene.objects or kind not in NEGATIVES:
        return []
    rng_max = max_range if max_range is not None else (MAX_RANGE_INDOOR if kind == "indoor" else MAX_RANGE_OUTDOOR)
    builders: dict[str, Callable[[list[Seen]], tuple[str, str] | None]] = {
        "colour": lambda v: _colour_question(v, rng),
        "exists": lambda v: _exists_question(v, NEGATIVES[kind], rng),
        "count": lambda v: _count_question(v, rng),
    }
    pairs: list[QAPair] = []
    for ci in rng.permutation(len(rig.cameras)):
        view = look(scene, rig.cameras[int(ci)], pose, rng_max)
        if not any(s.clear for s in view):
            continue
        for name in rng.permutation(sorted(builders)):
            qa = builders[str(name)](view)
            if qa is not None and all(qa[0] != p.question for p in pairs):
                pairs.append(QAPair("image", qa[0], qa[1], (int(step),), int(ci)))
                if len(pairs) == max_pairs:
                    return pairs
    return pairs


# -- video QA -----------------------------------------------------------------------------------------------


def room_sequence(scene, poses: Sequence[Pose]) -> list[tuple[str, str]]:
    """The rooms ``(name, kind)`` a trajectory passes through, in order, each stay once.

    A pose counts only ``ROOM_MARGIN`` [m] or more inside a room's wall centre lines: a body standing in a
    doorway is in neither room, so the boundary cannot make a room appear twice.
    """
    seq: list[tuple[str, str]] = []
    for pose in poses:
        for room in scene.rooms:
            x0, y0, x1, y1 = room.bounds
            m = ROOM_MARGIN
            if x0 + m <= pose.x <= x1 - m and y0 + m <= pose.y <= y1 - m:
                if not seq or seq[-1][0] != room.name:
                    seq.append((room.name, room.kind))
                break
    return seq


def _room_questions(seq: list[tuple[str, str]], rng: np.random.Generator) -> list[tuple[str, str]]:
    """Candidate (question, answer) pairs about the order of the rooms passed."""
    kinds = [k for _, k in seq]
    if not kinds:  # every pose in a doorway or outside the rooms: no room to ask about
        return []
    if any(not all(w in _vocab() for w in words(k)) for k in kinds):
        return []
    if len(seq) == 1:
        return [("which room was this?", kinds[0])]
    out = [("which room was first?", kinds[0]), ("which room was last?", kinds[-1])]
    if len(seq) >= 3:
        out.append(("which room was second?", kinds[1]))
    once = [k for k in dict.fromkeys(kinds) if kinds.count(k) == 1]
    if len(once) >= 2:
        i, j = sorted(rng.choice(len(once), size=2, replace=False))
        a, b = once[i], once[j]  # a was passed before b
        if rng.random() < 0.5:
            a, b = b, a  # ask the false order half the time: "yes" and "no" balance
            answer = "no"
        else:
            answer = "yes"
        relation = ("was the {} before the {}?", "was the {1} after the {0}?")[int(rng.integers(2))]
        out.append((relation.format(a, b), answer))
    return out


def _first_object_question(scene, poses: Sequence[Pose], cam: Camera) -> tuple[str, str] | None:
    """ "what object was visible first?": the first object clearly in view of the front camera, asked only
    when it was alone at that step and nothing else was glimpsed up to then."""
    earlier: set[str] = set()
    for pose in poses:
        view = look(scene, cam, pose, MAX_RANGE_INDOOR)
        clear = [s.obj for s in view if s.clear]
        if clear:
            first = clear[0]
            word = category_word(first.category)
            if len(clear) > 1 or earlier - {first.name} or word is None or first.color not in _vocab():
                return None
            others = {s.obj.name for s in view if s.glimpsed} - {first.name}
            return None if others else ("what object was visible first?", f"{first.color} {word}")
        earlier |= {s.obj.name for s in view if s.glimpsed}
    return None


def video_qa(
    scene,
    poses: Sequence[Pose],
    steps: Sequence[int],
    rng: np.random.Generator,
    max_pairs: int = 1,
    *,
    rig: Rig | None = None,
) -> list[QAPair]:
    """Up to ``max_pairs`` questions about a clip of the trajectory: the rooms it passed, in order ("which room
    was first?", "was the kitchen before the bedroom?"), and, given the ``rig``, the first object its front
    camera saw.

    Args:
        scene: a built scene with rooms (indoor); any other scene gets ``[]``.
        poses: the body's pose at each step of the clip, in time order (world frame, [m, rad]).
        steps: the episode's recorded step index of each pose (``QAPair.frames``).
        rng: the only source of randomness (same state, same pairs).
        max_pairs: most pairs returned.
        rig: the body's cameras; when given, camera 0 (the front one) is used for the object question.

    Returns:
        The pairs, all with ``frames == tuple(steps)``; ``[]`` when the scene has no rooms or nothing can be
        asked.
    """
    if len(poses) != len(steps):
        raise ValueError(f"video_qa: {len(poses)} poses but {len(steps)} steps")
    if max_pairs <= 0 or not poses or _scene_type(scene) != "indoor" or not getattr(scene, "rooms", ()):
        return []
    candidates = _room_questions(room_sequence(scene, poses), rng)
    if rig is not None and rig.cameras:
        first = _first_object_question(scene, poses, rig.cameras[0])
        if first is not None:
            candidates.append(first)
    frames = tuple(int(s) for s in steps)
    order = rng.permutation(len(candidates)) if candidates else []
    return [QAPair("video", *candidates[int(i)], frames, 0) for i in order[:max_pairs]]
