"""Instantiating a floor plan and its furniture in a PyBullet client.

The walls form one static multibody per ``MAX_SHAPES`` pieces (a compound of boxes; one or two bodies in all)
and each piece of furniture is ONE static multibody of its primitives: a default apartment is about 15 bodies,
which keeps TinyRenderer frames and contact queries cheap.
"""

from __future__ import annotations

import pybullet as p

from lab.types import SceneObject, wrap_angle
from scenes.indoor.furniture import PALETTE, RGBA, Part, parts
from scenes.indoor.layout import Layout
from scenes.indoor.placement import Placement

WALL_RGBA: RGBA = (0.62, 0.72, 0.8, 1.0)  # pale blue-grey: distinct from the floor and from every palette colour
FLOOR_RGBA: RGBA = (0.86, 0.83, 0.76, 1.0)  # light warm beige

MAX_SHAPES = 16  # PyBullet's MAX_COMPOUND_COLLISION_SHAPES: a longer shape array crashes the client
_SHAPES = {"box": p.GEOM_BOX, "cylinder": p.GEOM_CYLINDER, "sphere": p.GEOM_SPHERE}


def _compound(client: int, shapes: list[Part], rgba: RGBA) -> tuple[int, int]:
    """Collision and visual shape ids of a compound of ``shapes`` (parts without a colour take ``rgba``)."""
    if not 0 < len(shapes) <= MAX_SHAPES:
        raise ValueError(f"a compound holds 1 to {MAX_SHAPES} shapes, got {len(shapes)}")
    kinds = [_SHAPES[s.shape] for s in shapes]
    halves = [list(s.half) for s in shapes]
    radii = [s.radius for s in shapes]
    lengths = [s.length for s in shapes]
    frames = [list(s.pos) for s in shapes]
    col = p.createCollisionShapeArray(
        kinds, radii=radii, halfExtents=halves, lengths=lengths, collisionFramePositions=frames, physicsClientId=client
    )
    vis = p.createVisualShapeArray(
        kinds,
        radii=radii,
        halfExtents=halves,
        lengths=lengths,
        visualFramePositions=frames,
        rgbaColors=[list(s.rgba or rgba) for s in shapes],
        physicsClientId=client,
    )
    return col, vis


def build_walls(client: int, layout: Layout, height: float) -> tuple[int, ...]:
    """Static bodies holding every wall piece, ``height`` [m] tall from the floor, ``MAX_SHAPES`` pieces per
    body (one body for a default apartment); returns their ids."""
    shapes = [
        Part("box", (w.centre[0], w.centre[1], height / 2), (w.half[0], w.half[1], height / 2)) for w in layout.walls
    ]
    ids = []
    for k in range(0, len(shapes), MAX_SHAPES):
        col, vis = _compound(client, shapes[k : k + MAX_SHAPES], WALL_RGBA)
        ids.append(p.createMultiBody(0, col, vis, basePosition=[0, 0, 0], physicsClientId=client))
    return tuple(ids)


def build_furniture(client: int, placements: list[Placement]) -> tuple[SceneObject, ...]:
    """One static body per placement, its base at the centre of its bounding box; returns the scene objects."""
    out = []
    for pl in placements:
        col, vis = _compound(client, parts(pl.category, pl.half), PALETTE[pl.color])
        pos = (float(pl.centre[0]), float(pl.centre[1]), float(pl.half[2]))
        orn = p.getQuaternionFromEuler([0, 0, pl.yaw])
        body = p.createMultiBody(0, col, vis, basePosition=pos, baseOrientation=orn, physicsClientId=client)
        yaw = float(wrap_angle(pl.yaw))
        out.append(SceneObject(pl.name, pl.category, pl.color, pl.room, pos, yaw, pl.half, body))
    return tuple(out)
