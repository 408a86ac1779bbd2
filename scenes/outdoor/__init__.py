"""A procedurally generated city district in PyBullet, to fly in: a street grid, buildings, trees, landmarks.

World coordinates: the district of ``cfg.size`` [m] square is centred on the world origin; ``cfg.blocks`` x
``cfg.blocks`` blocks sit centred in their pitch (``size / blocks``), so streets between blocks are
``cfg.street_width`` wide and the ring road along the edge half that. The ground's top face is z = 0 (it
reaches 40 m beyond the district); the occupancy grid covers exactly the district square. Block ``"block c-r"``
is column ``c`` (from the west), row ``r`` (from the south), both from 1. Everything follows from
``numpy.random.default_rng(seed)``: the same seed gives the same blocks, objects (names, poses, colours,
extents, body ids), occupancy grid and height map, bit for bit.

Modules: ``plan`` (Area, Piece, District, the street grid), ``landmarks`` (catalogue), ``generate`` (drawing a
district), ``raster`` (occupancy, height map, masks), ``build`` (PyBullet bodies), ``query`` (naming objects).
"""

from lab.lazy import lazy_exports

__all__ = ["Area", "District", "OutdoorScene", "Piece"]
__getattr__ = lazy_exports(
    __name__,
    {
        "Area": "scenes.outdoor.plan",
        "District": "scenes.outdoor.plan",
        "OutdoorScene": "scenes.outdoor.scene",
        "Piece": "scenes.outdoor.plan",
    },
)
