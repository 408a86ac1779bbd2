"""Instantiating a district in a PyBullet client, with few bodies so TinyRenderer frames stay cheap.

* the ground: one static box (street asphalt) reaching ``GROUND_BEYOND`` [m] past the district, so a camera
  looking outwards sees ground, not void;
* kerbs, park lawns and plaza paving: flat visual-only boxes, ``MAX_SHAPES`` per body (nothing collides with
  them: the ground is what a body lands on);
* the buildings of a block: ONE static compound body (up to 4 buildings of 2 boxes each), shared by their
  scene objects' ``body_id``;
* trees: compounds of 8 trees (trunk and canopy each); each landmark: one body of its parts.

A default district is about 25 bodies.
"""

from __future__ import annotations

import pybullet as p

from lab.types import SceneObject, wrap_angle
from scenes.indoor.build import MAX_SHAPES
from scenes.indoor.build import _compound as compound  # the furniture compound builder, reused as is
from scenes.indoor.furniture import PALETTE, RGBA, Part
from scenes.outdoor.plan import District, Piece
from scenes.world import add_floor

STREET_RGBA: RGBA = (0.33, 0.33, 0.35, 1.0)
KERB_RGBA: RGBA = (0.72, 0.71, 0.68, 1.0)  # sidewalk concrete
LAWN_RGBA: RGBA = (0.36, 0.62, 0.28, 1.0)
PAVING_RGBA: RGBA = (0.8, 0.74, 0.62, 1.0)
GROUND_BEYOND = 40.0  # [m]
KERB_HEIGHT = 0.05  # [m] top of a sidewalk pad; lawns and paving sit 1 cm higher


def _world_part(piece: Piece, part: Part) -> Part:
    """A part of an axis-aligned piece in world coordinates (for compounds whose base is the world origin)."""
    x, y, z = part.pos
    pos = (piece.centre[0] + x, piece.centre[1] + y, piece.half[2] + z)
    return Part(part.shape, pos, part.half, part.radius, part.length, part.rgba or PALETTE[piece.color])


def _static(client: int, shapes: list[Part], rgba: RGBA) -> int:
    col, vis = compound(client, shapes, rgba)
    return p.createMultiBody(0, col, vis, basePosition=[0, 0, 0], physicsClientId=client)


def build_ground(client: int, district: District) -> int:
    """The ground and the flat area pads; returns the ground's body id (the scene's floor)."""
    floor = add_floor(client, district.size / 2 + GROUND_BEYOND, STREET_RGBA)
    pads: list[tuple[tuple[float, float, float], tuple[float, float, float], RGBA]] = []
    for a in district.areas:
        x0, y0, x1, y1 = a.bounds
        pads.append(
            (
                ((x0 + x1) / 2, (y0 + y1) / 2, KERB_HEIGHT / 2),
                ((x1 - x0) / 2, (y1 - y0) / 2, KERB_HEIGHT / 2),
                KERB_RGBA,
            )
        )
        if a.kind in ("park", "plaza"):
            x0, y0, x1, y1 = a.inset(1.0)
            top = KERB_HEIGHT + 0.01
            rgba = LAWN_RGBA if a.kind == "park" else PAVING_RGBA
            pads.append((((x0 + x1) / 2, (y0 + y1) / 2, top / 2), ((x1 - x0) / 2, (y1 - y0) / 2, top / 2), rgba))
    for k in range(0, len(pads), MAX_SHAPES):
        chunk = pads[k : k + MAX_SHAPES]
        vis = p.createVisualShapeArray(
            [p.GEOM_BOX] * len(chunk),
            halfExtents=[list(h) for _, h, _ in chunk],
            visualFramePositions=[list(c) for c, _, _ in chunk],
            rgbaColors=[list(c) for _, _, c in chunk],
            physicsClientId=client,
        )
        p.createMultiBody(0, -1, vis, basePosition=[0, 0, 0], physicsClientId=client)
    return floor


def _objects(pieces: list[Piece], body: int) -> list[SceneObject]:
    return [
        SceneObject(
            pc.name, pc.category, pc.color, pc.area, (*pc.centre, pc.half[2]), float(wrap_angle(pc.yaw)), pc.half, body
        )
        for pc in pieces
    ]


def build_pieces(client: int, district: District) -> tuple[SceneObject, ...]:
    """Bodies for every piece (grouped as the module docstring says); returns the scene objects, buildings
    first (block by block), then landmarks, then trees."""
    by_area: dict[str, list[Piece]] = {}
    for pc in district.pieces:
        if pc.category == "building":
            by_area.setdefault(pc.area, []).append(pc)
    out: list[SceneObject] = []
    for group in by_area.values():
        out += _objects(group, _static(client, [_world_part(pc, pt) for pc in group for pt in pc.parts], KERB_RGBA))
    for pc in district.pieces:
        if pc.category not in ("building", "tree"):
            col, vis = compound(client, list(pc.parts), PALETTE[pc.color])
            orn = p.getQuaternionFromEuler([0, 0, pc.yaw])
            pos = [pc.centre[0], pc.centre[1], pc.half[2]]
            out += _objects([pc], p.createMultiBody(0, col, vis, pos, orn, physicsClientId=client))
    trees = [pc for pc in district.pieces if pc.category == "tree"]
    per_body = MAX_SHAPES // 2
    for k in range(0, len(trees), per_body):
        group = trees[k : k + per_body]
        out += _objects(group, _static(client, [_world_part(pc, pt) for pc in group for pt in pc.parts], KERB_RGBA))
    return tuple(out)
