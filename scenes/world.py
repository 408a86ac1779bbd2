"""The PyBullet world every scene builds on: a DIRECT client, gravity, a floor, and shared queries."""

from __future__ import annotations

import math

import numpy as np
import pybullet as p

from lab.types import Frame, OccupancyGrid, Pose, Rig, SceneObject
from scenes.rendering import RigRenderer

GRAVITY = 9.81  # [m/s^2]
DEFAULT_CEILING = 10.0  # [m] highest altitude of a scene that sets none (the empty floor)


def new_client(timestep: float = 1.0 / 240.0) -> int:
    """A fresh headless PyBullet client with gravity and a fixed time step [s].

    Each episode gets its own client so results do not depend on what ran before (seeded determinism and
    resumable runs rely on that).
    """
    cid = p.connect(p.DIRECT)
    p.resetSimulation(physicsClientId=cid)
    p.setGravity(0, 0, -GRAVITY, physicsClientId=cid)
    p.setTimeStep(timestep, physicsClientId=cid)
    p.setPhysicsEngineParameter(deterministicOverlappingPairs=1, physicsClientId=cid)
    return cid


def add_floor(client: int, half_size: float, rgba: tuple[float, float, float, float]) -> int:
    """A static box floor of ``2 * half_size`` [m] square whose top face is at z = 0; returns its body id."""
    half = [half_size, half_size, 0.05]
    col = p.createCollisionShape(p.GEOM_BOX, halfExtents=half, physicsClientId=client)
    vis = p.createVisualShape(p.GEOM_BOX, halfExtents=half, rgbaColor=rgba, physicsClientId=client)
    body = p.createMultiBody(0, col, vis, basePosition=[0, 0, -0.05], physicsClientId=client)
    p.changeDynamics(body, -1, lateralFriction=0.9, physicsClientId=client)
    return body


class PyBulletScene:
    """Shared behaviour of PyBullet scenes: rendering, clearance from the occupancy grid, contact tests.

    Subclasses fill ``objects``, ``occupancy``, ``rooms`` and ``floor_id`` while building, and may set
    ``ceiling`` [m] (the highest altitude that may be flown or planned) and ``height_map`` (float32, the
    occupancy grid's shape: the top height [m] of whatever covers each cell, 0 for open floor). A scene that
    sets no height map gets its occupied cells at ``ceiling``: unknown obstacles cannot be flown over.
    """

    def __init__(self, seed: int, use_egl: bool = False) -> None:
        self.seed = seed
        self.client = new_client()
        self.objects: tuple[SceneObject, ...] = ()
        self.rooms: tuple = ()
        self.floor_id = -1
        self.occupancy: OccupancyGrid
        self._clearance: np.ndarray | None = None
        self.ceiling = DEFAULT_CEILING
        self._height_map: np.ndarray | None = None
        self._renderer = RigRenderer(self.client, use_egl)

    # -- rendering
    def render(self, rig: Rig, pose: Pose) -> tuple[Frame, ...]:
        """One RGB-D frame per rig camera from a body at ``pose``."""
        return self._renderer.render(rig, pose)

    # -- occupancy queries
    @property
    def clearance_map(self) -> np.ndarray:
        """Distance [m] from each cell centre to the nearest occupied cell (computed once)."""
        if self._clearance is None:
            from scipy.ndimage import distance_transform_edt

            grid = self.occupancy
            self._clearance = distance_transform_edt(~grid.occupied) * grid.resolution
        return self._clearance

    def clearance(self, xy: np.ndarray) -> np.ndarray:
        """Distance [m] from points ``(..., 2)`` to the nearest obstacle (grid resolution)."""
        cells = self.occupancy.to_cell(np.asarray(xy, dtype=float))
        return self.clearance_map[cells[..., 0], cells[..., 1]]

    def is_free(self, xy: np.ndarray, radius: float) -> bool:
        """True when a disc of ``radius`` [m] at ``xy`` is clear of obstacles and inside the grid."""
        xy = np.asarray(xy, dtype=float)
        x0, x1, y0, y1 = self.occupancy.extent
        if not (x0 + radius <= xy[0] <= x1 - radius and y0 + radius <= xy[1] <= y1 - radius):
            return False
        return bool(self.clearance(xy) > radius)

    def sample_free_point(self, rng: np.random.Generator, radius: float) -> np.ndarray:
        """A uniformly drawn cell centre [m] with clearance above ``radius`` [m]."""
        free = np.argwhere(self.clearance_map > radius)
        if len(free) == 0:
            raise ValueError(f"no free cell with clearance > {radius} m")
        return self.occupancy.to_world(free[int(rng.integers(len(free)))])

    # -- heights (flying bodies)
    @property
    def height_map(self) -> np.ndarray:
        """Top height [m] of whatever covers each occupancy cell (float32, ``occupancy.occupied``'s shape)."""
        if self._height_map is None:
            self._height_map = (self.occupancy.occupied * np.float32(self.ceiling)).astype(np.float32)
        return self._height_map

    @height_map.setter
    def height_map(self, value: np.ndarray) -> None:
        value = np.asarray(value, dtype=np.float32)
        if value.shape != self.occupancy.occupied.shape:
            raise ValueError(f"height_map shape {value.shape} != occupancy shape {self.occupancy.occupied.shape}")
        value.setflags(write=False)
        self._height_map = value

    def obstacle_height(self, xy: np.ndarray, radius: float) -> float:
        """Highest top [m] of the cells whose squares come within ``radius`` [m] of ``xy`` (0 over open floor
        and outside the grid). A window of a few cells, no allocation beyond it: cheap at 100 Hz."""
        grid, hm = self.occupancy, self.height_map
        res, (ox, oy), (h, w) = grid.resolution, grid.origin, hm.shape
        fx, fy, r = (float(xy[0]) - ox) / res, (float(xy[1]) - oy) / res, max(float(radius), 0.0) / res
        j0, j1 = max(math.floor(fx - r), 0), min(math.floor(fx + r) + 1, w)
        i0, i1 = max(math.floor(fy - r), 0), min(math.floor(fy + r) + 1, h)
        if j0 >= j1 or i0 >= i1:
            return 0.0
        j, i = np.arange(j0, j1), np.arange(i0, i1)
        gx = np.maximum(np.maximum(j - fx, fx - j - 1), 0.0)  # point to cell square, in cells
        gy = np.maximum(np.maximum(i - fy, fy - i - 1), 0.0)
        near = gy[:, None] ** 2 + gx[None, :] ** 2 <= r * r
        return float(hm[i0:i1, j0:j1][near].max()) if near.any() else 0.0

    def find_objects(self, query: str) -> list[SceneObject]:
        """Objects whose label or category equals ``query`` (scenes with a vocabulary override this)."""
        q = query.strip().lower()
        return [o for o in self.objects if q in (o.label, o.category)]

    # -- contacts
    def in_collision(self, body_id: int) -> bool:
        """True when ``body_id`` touches any body other than the floor."""
        for c in p.getContactPoints(bodyA=body_id, physicsClientId=self.client):
            if c[2] != self.floor_id and c[2] != body_id:
                return True
        return False

    def step_world(self, t: float) -> None:
        """Static scenes have nothing to advance."""

    def close(self) -> None:
        """Disconnect the PyBullet client (idempotent)."""
        if self.client >= 0:
            try:
                p.disconnect(physicsClientId=self.client)
            finally:
                self.client = -1

    def __enter__(self) -> PyBulletScene:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


class GeneratedScene(PyBulletScene):
    """A scene generated from a seed by ``_build(cfg, rng)``; ``cfg.seed``, when set, overrides the episode's
    seed. A build that fails closes the physics client before the error propagates. ``episode`` (the episode's
    index) is for scenes that hold one fixed case per episode (``scenes.protocol``); generated ones ignore it."""

    def __init__(self, cfg, seed: int, episode: int = 0) -> None:
        seed = cfg.seed if cfg.seed is not None else seed
        super().__init__(seed, use_egl=cfg.renderer == "egl")
        self.cfg = cfg
        try:
            self._build(cfg, np.random.default_rng(seed))
        except BaseException:
            self.close()  # a failed build must not leak its physics client
            raise
        self._free_cells: dict[float, np.ndarray] = {}

    def _build(self, cfg, rng: np.random.Generator) -> None:
        raise NotImplementedError

    def _allowed_cells(self, radius: float) -> np.ndarray:
        """Where free points may be drawn (a boolean mask of the grid); subclasses narrow it (rooms, streets)."""
        return np.ones(self.occupancy.shape, dtype=bool)

    def sample_free_point(self, rng: np.random.Generator, radius: float) -> np.ndarray:
        """A point ``(2,)`` [m] in the allowed cells whose clearance exceeds ``radius`` [m].

        Drawn uniformly over the allowed cells of the biggest connected region of clearance above ``radius``
        (so any two samples for one radius are joined at that clearance), jittered within its cell so the
        clearance lookup of the point stays that of its cell. The region is computed once per radius.

        Raises:
            ValueError: when no such cell exists.
        """
        from scipy import ndimage

        key = round(float(radius), 6)
        if key not in self._free_cells:
            labels, n = ndimage.label(self.clearance_map > radius)
            allowed = self._allowed_cells(radius)
            if n == 0 or not np.any(allowed & (labels > 0)):
                raise ValueError(f"no free cell with clearance > {radius} m")
            biggest = int(np.argmax(np.bincount(labels[allowed].ravel(), minlength=n + 1)[1:])) + 1
            self._free_cells[key] = np.argwhere(allowed & (labels == biggest))
        cells = self._free_cells[key]
        cell = cells[int(rng.integers(len(cells)))]
        jitter = rng.uniform(-0.49, 0.49, size=2) * self.occupancy.resolution
        return self.occupancy.to_world(cell) + jitter
