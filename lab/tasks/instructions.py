"""Instructions generated from a scene and a route: "Turn around and leave the bedroom, walk past the blue
couch and stop next to the kitchen table."

R2R-style instructions name where to go in the order it happens: leave the start room, the rooms passed
through, landmarks passed (and on which side), the turns at doorways, the room entered last and what to stop
next to. Every part has several templates and every thing several names (:mod:`lab.tasks.vocabulary`), and
sentences are joined in varying ways, so two episodes rarely read alike while each still says exactly what
the route does. Everything is drawn from the rng given, so a seed fixes the text.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from lab.tasks.route import arc_length
from lab.tasks.vocabulary import object_phrase, room_phrase
from lab.types import SceneObject, wrap_angle

LEAVE = ("leave {room}", "exit {room}", "walk out of {room}", "head out of {room}", "go out of {room}")
THROUGH = ("go through {room}", "walk across {room}", "pass through {room}", "cross {room}", "continue through {room}")
PASS = ("walk past the {obj}", "go past the {obj}", "pass the {obj}")
PASS_SIDE = ("pass the {obj} on your {side}", "keep the {obj} on your {side}", "walk past the {obj} on your {side}")
ENTER = ("enter {room}", "go into {room}", "walk into {room}", "step into {room}")
ENTER_TURN = ("turn {turn} into {room}", "take a {turn} into {room}", "go {turn} into {room}")
STOP_AT = (
    "stop next to the {obj}",
    "stop beside the {obj}",
    "wait by the {obj}",
    "stop near the {obj}",
    "come to a stop by the {obj}",
    "halt next to the {obj}",
)
STOP_IN = ("stop in {room}", "wait in {room}", "stop once you are in {room}")
JOIN = (", then ", " and ", ". Then ", ", ", ". ", "; after that ")


@dataclass(frozen=True)
class Mention:
    """An object an instruction names, and the phrase it uses."""

    phrase: str
    obj: SceneObject


@dataclass(frozen=True)
class Instruction:
    """The text, the objects it names, and the names of the rooms it describes (start to end)."""

    text: str
    mentions: tuple[Mention, ...]
    rooms: tuple[str, ...]


@dataclass(frozen=True)
class RoutePlan:
    """What an instruction describes.

    Attributes:
        route: the path ``(K, 2)`` [m] from the start to the goal.
        rooms: the rooms it runs through, in order (at least two).
        doors: arc length [m] along the route of each doorway crossing (``len(rooms) - 1`` of them).
        passes: landmarks passed on the way, each with the index in ``rooms`` of the room it stands in.
        goal_object: what the route stops next to (None: it stops in the last room).
        start_yaw: the body's heading at the start [rad].
    """

    route: np.ndarray
    rooms: tuple
    doors: tuple[float, ...]
    passes: tuple[tuple[SceneObject, int], ...]
    goal_object: SceneObject | None
    start_yaw: float


def turn_word(angle: float) -> str | None:
    """A heading change [rad] (CCW positive) as an instruction says it; None for roughly straight on."""
    a = math.degrees(float(wrap_angle(angle)))
    if abs(a) < 35.0:
        return None
    if abs(a) > 140.0:
        return "around"
    return "left" if a > 0 else "right"


def heading(route: np.ndarray, s: np.ndarray, a: float, b: float) -> float:
    """Direction [rad] of the chord from arc length ``a`` to ``b`` [m] along ``route`` (clipped to its ends)."""
    pa = np.array([np.interp(np.clip(a, 0, s[-1]), s, route[:, i]) for i in range(2)])
    pb = np.array([np.interp(np.clip(b, 0, s[-1]), s, route[:, i]) for i in range(2)])
    d = pb - pa
    return math.atan2(d[1], d[0])


def side_of(route: np.ndarray, s: np.ndarray, point: np.ndarray) -> tuple[str, float]:
    """On which side (``"left"`` / ``"right"``) of the route ``point`` lies where the route passes closest,
    and that point's arc length [m]."""
    k = int(np.argmin(np.linalg.norm(route - point[:2], axis=1)))
    h = heading(route, s, s[k] - 0.5, s[k] + 0.5)
    v = point[:2] - route[k]
    return ("left" if math.cos(h) * v[1] - math.sin(h) * v[0] > 0 else "right"), float(s[k])


def _pick(rng: np.random.Generator, options: tuple[str, ...]) -> str:
    return options[int(rng.integers(len(options)))]


def _goal_phrase(obj: SceneObject, objects: tuple[SceneObject, ...], room, rng: np.random.Generator) -> str:
    """The goal object named by colour ("the green table") or, when it is the only one of its category in its
    room, by the room ("the kitchen table")."""
    alone = sum(o.category == obj.category and o.room == obj.room for o in objects) == 1
    if alone and room.kind != obj.category and rng.random() < 0.4:
        return f"{room.kind} {obj.category}"
    return object_phrase(obj, objects, rng)


def describe_route(
    plan: RoutePlan, all_rooms: tuple, objects: tuple[SceneObject, ...], rng: np.random.Generator
) -> Instruction:
    """The instruction for ``plan`` in a scene with rooms ``all_rooms`` and ``objects``.

    Raises:
        ValueError: when the plan crosses no doorway (an instruction needs at least two rooms).
    """
    if len(plan.rooms) < 2 or len(plan.doors) != len(plan.rooms) - 1:
        raise ValueError("a route plan needs at least two rooms and one doorway between each pair")
    route, s = plan.route, arc_length(plan.route)
    names = [room_phrase(r, all_rooms, objects, rng) for r in plan.rooms]
    mentions: list[Mention] = []
    clauses: list[str] = []

    first = _pick(rng, LEAVE).format(room=names[0])
    turn = turn_word(heading(route, s, 0.0, 0.8) - plan.start_yaw)
    clauses.append(f"turn {turn} and {first}" if turn else first)

    for k in range(1, len(plan.rooms)):
        s_door = plan.doors[k - 1]
        turn = turn_word(heading(route, s, s_door + 0.2, s_door + 1.2) - heading(route, s, s_door - 1.2, s_door - 0.2))
        last = k == len(plan.rooms) - 1
        if turn in ("left", "right") and (last or rng.random() < 0.5):
            clauses.append(_pick(rng, ENTER_TURN).format(turn=turn, room=names[k]))
        elif last:
            clauses.append(_pick(rng, ENTER).format(room=names[k]))
        else:
            clauses.append(_pick(rng, THROUGH).format(room=names[k]))
        for obj, room_index in plan.passes:
            if room_index != k:
                continue
            phrase = object_phrase(obj, objects, rng)
            side, _ = side_of(route, s, np.asarray(obj.position))
            template = _pick(rng, PASS_SIDE) if rng.random() < 0.5 else _pick(rng, PASS)
            clauses.append(template.format(obj=phrase, side=side))
            mentions.append(Mention(phrase, obj))

    if plan.goal_object is not None:
        phrase = _goal_phrase(plan.goal_object, objects, plan.rooms[-1], rng)
        clauses.append(_pick(rng, STOP_AT).format(obj=phrase))
        mentions.append(Mention(phrase, plan.goal_object))
    else:
        clauses.append(_pick(rng, STOP_IN).format(room=names[-1]))
    return Instruction(_join(clauses, rng), tuple(mentions), tuple(r.name for r in plan.rooms))


def _join(clauses: list[str], rng: np.random.Generator) -> str:
    """Clauses joined by varying connectors; the last one by "and" or ", then" or a new sentence; sentences
    capitalised and the text ending in a full stop."""
    text = clauses[0]
    for k, c in enumerate(clauses[1:], start=1):
        options = JOIN if k < len(clauses) - 1 else (" and ", ", then ", ". Finally, ", ". ")
        if " and " in clauses[k - 1]:  # "turn left and leave the study, then ..." rather than "... and ... and"
            options = tuple(o for o in options if o != " and ")
        text += _pick(rng, options) + c
    sentences = [t.strip() for t in text.split(". ")]
    return ". ".join(t[:1].upper() + t[1:] for t in sentences if t) + "."
