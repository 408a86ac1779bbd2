"""A procedurally generated apartment in PyBullet: rooms, walls with doorways, and named furniture.

World coordinates: the apartment of ``cfg.size = (W, D)`` [m] is centred on the world origin and spans
``[-W/2, W/2] x [-D/2, D/2]``; the exterior walls are centred on that rectangle's edges, the floor's top face is
z = 0, and the occupancy grid covers the apartment plus 0.5 m on every side (outside the walls counts as
occupied). Everything follows from ``numpy.random.default_rng(seed)``: the same seed gives the same plan,
furniture (names, poses, colours), body ids and occupancy grid, bit for bit.

Modules: ``plan`` (Room, Door, WallBox, Layout), ``layout`` (generating a plan), ``furniture`` (catalogue),
``placement`` (furnishing with reachability checks), ``occupancy`` (rasterising), ``build`` (PyBullet bodies),
``query`` (naming objects).
"""

from lab.lazy import lazy_exports

__all__ = ["Door", "IndoorScene", "Layout", "Room"]
__getattr__ = lazy_exports(
    __name__,
    {
        "Door": "scenes.indoor.layout",
        "IndoorScene": "scenes.indoor.scene",
        "Layout": "scenes.indoor.layout",
        "Room": "scenes.indoor.layout",
    },
)
