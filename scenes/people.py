"""People: person-like PyBullet bodies (legs, a torso in a shirt colour, arms, a head) that something else moves.

Each person is ONE static multibody of primitives, like a piece of furniture (:mod:`scenes.indoor.build`): its
base frame sits on the floor under the body's centre, x forward. Being static (mass 0) it is moved by resetting
its pose, the way motion-captured or scripted pedestrians are replayed in simulators; a dynamic body that
touches it (a robot) still gets contacts, so running into a person is a collision.
"""

from __future__ import annotations

import pybullet as p

from scenes.indoor.build import _compound as compound  # the furniture compound builder, reused as is
from scenes.indoor.furniture import PALETTE, RGBA, Part

HEIGHT = 1.7  # [m] standing height
RADIUS = 0.24  # [m] disc covering the body seen from above (torso and arms)
SKIN: RGBA = (0.86, 0.69, 0.56, 1.0)
TROUSERS: RGBA = (0.16, 0.18, 0.26, 1.0)
HAIR: RGBA = (0.2, 0.13, 0.08, 1.0)
TORSO = (0.85, 1.45)  # [m] bottom and top of the shirt above the floor
VISIBLE_POINTS = ((0.0, 0.0, 1.15), (0.0, 0.0, 1.55), (0.0, 0.0, 0.55))  # torso, head, legs: where to look


def person_parts(shirt: RGBA) -> list[Part]:
    """The primitives of a standing person in its base frame (z up from the floor, x forward)."""
    legs = [Part("cylinder", (0.0, s * 0.09, 0.43), radius=0.075, length=0.86, rgba=TROUSERS) for s in (-1, 1)]
    arms = [Part("cylinder", (0.0, s * 0.215, 1.12), radius=0.045, length=0.6, rgba=shirt) for s in (-1, 1)]
    hands = [Part("sphere", (0.0, s * 0.215, 0.8), radius=0.045, rgba=SKIN) for s in (-1, 1)]
    torso = Part("cylinder", (0.0, 0.0, sum(TORSO) / 2), radius=0.17, length=TORSO[1] - TORSO[0], rgba=shirt)
    neck = Part("cylinder", (0.0, 0.0, 1.49), radius=0.05, length=0.08, rgba=SKIN)
    head = Part("sphere", (0.0, 0.0, 1.59), radius=0.11, rgba=SKIN)
    hair = Part("sphere", (-0.02, 0.0, 1.63), radius=0.095, rgba=HAIR)
    return [*legs, torso, *arms, *hands, neck, head, hair]


def add_person(client: int, shirt: str, x: float = 0.0, y: float = 0.0, yaw: float = 0.0) -> int:
    """A person in a ``shirt`` of a palette colour ("blue") standing at ``(x, y)`` [m] facing ``yaw`` [rad];
    returns its body id."""
    col, vis = compound(client, person_parts(PALETTE[shirt]), PALETTE[shirt])
    orn = p.getQuaternionFromEuler([0.0, 0.0, yaw])
    return p.createMultiBody(0, col, vis, basePosition=[x, y, 0.0], baseOrientation=orn, physicsClientId=client)


def move_person(client: int, body: int, x: float, y: float, yaw: float) -> None:
    """Stand person ``body`` at ``(x, y)`` [m] facing ``yaw`` [rad]."""
    orn = p.getQuaternionFromEuler([0.0, 0.0, yaw])
    p.resetBasePositionAndOrientation(body, [x, y, 0.0], orn, physicsClientId=client)
