"""3-D shortest paths for UAVs: a voxel grid over a scene's 2.5-D height map, geodesic fields on it, a goal oracle.

Geometry. A :class:`VoxelGrid` coarsens the scene's 2-D grid by an integer factor (cells of ``cell`` [m]) and
stacks ``z_step`` [m] layers whose centres sit at ``(k + 0.5) * z_step`` above the floor. Voxels are indexed
``(iz, iy, ix)``; ``iy, ix`` follow :class:`lab.types.OccupancyGrid` (``iy`` along world y). A voxel is free when
a sphere of ``radius + margin`` at its centre clears everything the height map holds (the obstacle columns
within that distance horizontally, their tops below it vertically), it stays ``radius`` under the ceiling and
at least ``min_altitude`` above the floor. The world is 2.5-D: nothing can be flown under (a tree canopy, a
crane's jib), which is conservative.

Search. 26-connected moves, none cutting a corner: a move is allowed only when every voxel of the unit box it
spans is free. Straight-line distances come out exact along axes and diagonals, at most 8.2 % long for
in-plane directions and 12.8 % in the worst 3-D direction; :func:`smooth_path` shortcuts paths back to
near-straight lines. One Dijkstra run (scipy's C code, on free voxels only) per field, from a virtual node
linked to every source with that source's start cost, as in :class:`lab.planning.geodesic.GeodesicField`.
"""

from __future__ import annotations

import itertools
import math
from typing import Any

import numpy as np
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra

from lab.types import OccupancyGrid

# The 13 offsets (dz, dy, dx) whose first nonzero component is positive; the other 13 are these reversed.
_HALF_26 = [d for d in itertools.product((-1, 0, 1), repeat=3) if d > (0, 0, 0)]


def _shifted(n: int, d: int, s: int) -> slice:
    """Along an axis of ``n`` voxels: the sources of moves by ``d``, shifted by ``s`` (0 or ``d``)."""
    return slice(max(0, -d) + s, n - max(0, d) + s)


class VoxelGrid:
    """Free space for a flying body of ``radius`` [m] over a height map.

    Args:
        occupancy: the scene's 2-D grid (its geometry only: origin [m], resolution [m]).
        height_map: top height [m] of whatever covers each cell of ``occupancy`` (0 for open floor).
        ceiling: highest altitude [m] that may be flown.
        cell: horizontal voxel size [m], an integer multiple of the grid resolution.
        z_step: vertical voxel size [m].
        radius: body radius [m].
        margin: extra clearance [m] kept from obstacles (not from the ceiling).
        min_altitude: lowest voxel centre [m] that counts as free.
    """

    def __init__(
        self,
        occupancy: OccupancyGrid,
        height_map: np.ndarray,
        ceiling: float,
        cell: float = 1.0,
        z_step: float = 1.0,
        radius: float = 0.3,
        margin: float = 0.2,
        min_altitude: float = 0.5,
    ) -> None:
        res = occupancy.resolution
        f = round(cell / res)
        if f < 1 or abs(f * res - cell) > 1e-6 * max(cell, 1.0):
            raise ValueError(f"cell {cell} m is not an integer multiple of the grid resolution {res} m")
        self.factor, self.cell, self.z_step = f, f * res, float(z_step)
        self.origin = occupancy.origin
        self.ceiling, self.radius, self.margin = float(ceiling), float(radius), float(margin)
        self.column_height = self._dilated_columns(np.asarray(height_map, dtype=np.float32), res, radius + margin)
        nz = max(1, math.ceil(ceiling / z_step - 1e-9))
        self.z_centres = (np.arange(nz) + 0.5) * z_step
        z = self.z_centres[:, None, None]
        self.free = (z > self.column_height[None] + radius + margin) & (z <= ceiling - radius) & (z >= min_altitude)

    def _dilated_columns(self, hm: np.ndarray, res: float, clear: float) -> np.ndarray:
        """Per coarse column, the highest top [m] of the fine cells whose squares come within ``clear`` [m] of
        the column's centre line; one strided max per offset of a fixed stencil, so no loop over columns."""
        f, (h, w) = self.factor, hm.shape
        ny, nx = -(-h // f), -(-w // f)
        k = math.ceil(clear / res)
        padded = np.zeros((ny * f + 2 * k, nx * f + 2 * k), dtype=np.float32)  # beyond the grid is open floor
        padded[k : k + h, k : k + w] = hm
        o = np.arange(-k, f + k)  # fine-cell offsets from a coarse cell's first fine cell
        gap = np.maximum(np.maximum(o - f / 2, f / 2 - (o + 1)), 0.0) * res  # cell square to the centre line
        stencil = gap[:, None] ** 2 + gap[None, :] ** 2 <= clear**2 + 1e-12
        out = np.zeros((ny, nx), dtype=np.float32)
        for a, b in np.argwhere(stencil):
            np.maximum(out, padded[a : a + ny * f : f, b : b + nx * f : f], out=out)
        return out

    @classmethod
    def from_scene(cls, scene: Any, **kwargs: float) -> VoxelGrid:
        """The grid of a scene with ``occupancy``, ``height_map`` and ``ceiling`` (keyword args as above)."""
        return cls(scene.occupancy, scene.height_map, scene.ceiling, **kwargs)

    @property
    def shape(self) -> tuple[int, int, int]:
        """``(nz, ny, nx)``."""
        return self.free.shape  # type: ignore[return-value]

    def to_voxel(self, xyz: np.ndarray) -> np.ndarray:
        """World points ``(..., 3)`` [m] to voxels ``(..., 3)`` as ``(iz, iy, ix)``, clipped to the grid (a
        non-finite coordinate maps to the grid's first voxel on that axis, never to an invalid index)."""
        xyz = np.nan_to_num(np.asarray(xyz, dtype=float), nan=-1.0, posinf=-1.0, neginf=-1.0)
        nz, ny, nx = self.shape
        ix = np.clip(np.floor((xyz[..., 0] - self.origin[0]) / self.cell), 0, nx - 1)
        iy = np.clip(np.floor((xyz[..., 1] - self.origin[1]) / self.cell), 0, ny - 1)
        iz = np.clip(np.floor(xyz[..., 2] / self.z_step), 0, nz - 1)
        return np.stack([iz, iy, ix], axis=-1).astype(int)

    def to_world(self, cells: np.ndarray) -> np.ndarray:
        """Voxels ``(..., 3)`` as ``(iz, iy, ix)`` to the world points [m] of their centres."""
        c = np.asarray(cells)
        x = self.origin[0] + (c[..., 2] + 0.5) * self.cell
        y = self.origin[1] + (c[..., 1] + 0.5) * self.cell
        return np.stack([x, y, (c[..., 0] + 0.5) * self.z_step], axis=-1)

    def contains(self, xyz: np.ndarray) -> np.ndarray:
        """True for points ``(..., 3)`` [m] inside the grid's box (floor to the top layer)."""
        xyz = np.asarray(xyz, dtype=float)
        nz, ny, nx = self.shape
        x, y = (xyz[..., 0] - self.origin[0]) / self.cell, (xyz[..., 1] - self.origin[1]) / self.cell
        return (x >= 0) & (x < nx) & (y >= 0) & (y < ny) & (xyz[..., 2] >= 0) & (xyz[..., 2] < nz * self.z_step)

    def is_free(self, xyz: np.ndarray, free: np.ndarray | None = None) -> np.ndarray:
        """True for points ``(..., 3)`` [m] in a free voxel (of ``free``, default this grid's mask)."""
        v = self.to_voxel(xyz)
        mask = self.free if free is None else free
        return self.contains(xyz) & mask[v[..., 0], v[..., 1], v[..., 2]]


class VoxelField:
    """Geodesic distance [m] from every free voxel to the nearest source (plus that source's start cost).

    Args:
        grid: the voxel grid (geometry).
        free: traversable voxels; None takes ``grid.free``.
        sources: ``(K, 3)`` voxels ``(iz, iy, ix)``; blocked ones are dropped.
        source_cost: ``(K,)`` start distance [m] of each source; None means zeros.
    """

    def __init__(
        self, grid: VoxelGrid, free: np.ndarray | None, sources: np.ndarray, source_cost: np.ndarray | None = None
    ) -> None:
        self.grid = grid
        self.free = grid.free if free is None else free
        shape = self.free.shape
        node = np.full(shape, -1, dtype=np.int32)
        n = int(self.free.sum())
        node[self.free] = np.arange(n, dtype=np.int32)
        # Row i of nbr lists node i's neighbours along the 13 half offsets (-1: none). Laid out row by row, that
        # table is already a CSR matrix, so no sort is needed (a COO build costs five times more).
        nbr = np.full((n, len(_HALF_26)), -1, dtype=np.int32)
        lengths = np.empty(len(_HALF_26))
        for k, d in enumerate(_HALF_26):
            ok = np.ones([s - abs(di) for s, di in zip(shape, d, strict=True)], dtype=bool)
            for s in itertools.product(*[(0, di) if di else (0,) for di in d]):  # the unit box of the move
                ok &= self.free[tuple(_shifted(shape[a], d[a], s[a]) for a in range(3))]
            a_ids = node[tuple(_shifted(shape[a], d[a], 0) for a in range(3))][ok]
            nbr[a_ids, k] = node[tuple(_shifted(shape[a], d[a], d[a]) for a in range(3))][ok]
            lengths[k] = math.hypot(d[0] * grid.z_step, d[1] * grid.cell, d[2] * grid.cell)
        src, cost = self._sources(node, sources, source_cost)
        has = nbr >= 0
        indptr = np.zeros(n + 2, dtype=np.int64)
        np.cumsum(has.sum(axis=1), out=indptr[1 : n + 1])
        indptr[n + 1] = indptr[n] + len(src)
        # The virtual node n (the last row) links to every source: one run of Dijkstra serves all of them.
        indices = np.concatenate([nbr[has], src])
        data = np.concatenate([np.broadcast_to(lengths, nbr.shape)[has], cost + 1e-9])  # csgraph: 0 = no edge
        graph = csr_matrix((data, indices, indptr), shape=(n + 1, n + 1))
        # Undirected: each move is stored once and searched both ways.
        dist, pred = dijkstra(graph, directed=False, indices=n, return_predecessors=True)
        self.distance = np.full(shape, np.inf)
        self.distance[self.free] = dist[:n]
        self._node, self._pred, self._virtual = node, pred, n
        self._cells = np.argwhere(self.free)  # node id -> voxel
        self._tree: Any = None

    def _sources(
        self, node: np.ndarray, sources: np.ndarray, source_cost: np.ndarray | None
    ) -> tuple[np.ndarray, np.ndarray]:
        """Node ids of the free, in-grid sources and their start costs [m], one (the cheapest) per node."""
        src = np.asarray(sources, dtype=int).reshape(-1, 3)
        cost = np.zeros(len(src)) if source_cost is None else np.asarray(source_cost, dtype=float).reshape(-1)
        inside = np.all((src >= 0) & (src < np.array(node.shape)), axis=1)
        ids, cost = node[tuple(src[inside].T)], cost[inside]
        best = np.full(node.max() + 2, np.inf)
        np.minimum.at(best, ids[ids >= 0], cost[ids >= 0])
        keep = np.flatnonzero(np.isfinite(best))
        return keep.astype(np.int32), best[keep]

    @property
    def reachable(self) -> bool:
        """True when some voxel reaches a source."""
        return bool(np.isfinite(self.distance).any())

    def nearest_free(self, xyz: np.ndarray, window: int = 2) -> np.ndarray | None:
        """The voxel ``(3,)`` a query at ``xyz`` [m] starts from: its own voxel when free, else the free voxel
        whose centre is nearest (a start inside a margin, under the minimum altitude, outside the grid)."""
        xyz = np.asarray(xyz, dtype=float)
        v = self.grid.to_voxel(xyz)
        if self.free[tuple(v)] and self.grid.contains(xyz):
            return v
        lo = np.maximum(v - window, 0)  # a small window first: the common case is a start just inside a margin
        box = self.free[lo[0] : v[0] + window + 1, lo[1] : v[1] + window + 1, lo[2] : v[2] + window + 1]
        cand = np.argwhere(box) + lo
        if len(cand) == 0:
            if len(self._cells) == 0:
                return None
            if self._tree is None:
                from scipy.spatial import cKDTree

                self._tree = cKDTree(self.grid.to_world(self._cells))
            return self._cells[self._tree.query(xyz)[1]]
        return cand[np.argmin(np.linalg.norm(self.grid.to_world(cand) - xyz, axis=1))]

    def distance_at(self, xyz: np.ndarray, snap: bool = False) -> float:
        """Field value [m] at a point ``(3,)``: inf in a blocked or unreachable voxel. With ``snap``, a point in
        a blocked voxel answers from the nearest free voxel, plus the straight distance to its centre."""
        xyz = np.asarray(xyz, dtype=float)
        if not snap:
            return float(self.distance[tuple(self.grid.to_voxel(xyz))]) if self.grid.contains(xyz) else math.inf
        v = self.nearest_free(xyz)
        if v is None or not np.isfinite(self.distance[tuple(v)]):
            return math.inf
        return float(self.distance[tuple(v)] + np.linalg.norm(self.grid.to_world(v) - xyz))

    def path_cells(self, xyz: np.ndarray) -> np.ndarray:
        """Voxels ``(K, 3)`` from the free voxel nearest ``xyz`` to a source (empty when it reaches none)."""
        start = self.nearest_free(xyz)
        if start is None or not np.isfinite(self.distance[tuple(start)]):
            return np.zeros((0, 3), dtype=int)
        out, node = [], int(self._node[tuple(start)])
        while 0 <= node != self._virtual:
            out.append(node)
            node = int(self._pred[node])
        return self._cells[np.array(out, dtype=int)]

    def path(self, xyz: np.ndarray) -> np.ndarray:
        """World points ``(K, 3)`` [m]: ``xyz`` itself, then free voxel centres down the field to a source."""
        cells = self.path_cells(xyz)
        return np.vstack([np.asarray(xyz, dtype=float)[None, :3], self.grid.to_world(cells).reshape(-1, 3)])


def segment_free(grid: VoxelGrid, a: np.ndarray, b: np.ndarray, free: np.ndarray | None = None) -> bool:
    """True when points every half voxel along the segment ``a -> b`` [m] all lie in free voxels."""
    step = 0.5 * min(grid.cell, grid.z_step)
    n = max(2, math.ceil(float(np.linalg.norm(b - a)) / step) + 1)
    pts = a[None, :] + np.linspace(0.0, 1.0, n)[:, None] * (b - a)[None, :]
    return bool(np.all(grid.is_free(pts, free)))


def smooth_path(
    points: np.ndarray, grid: VoxelGrid | None = None, free: np.ndarray | None = None, window: int = 3
) -> np.ndarray:
    """A shorter, straighter version of a path ``(K, 3)`` [m], keeping both ends.

    With ``grid``: greedy shortcutting, each kept point joined to the farthest later point of an unbroken run
    of points it sees along free voxels (so the result never leaves free space where the input did not).
    Without: a centred moving average over ``window`` points (may cut corners; for display and toy paths).
    """
    pts = np.asarray(points, dtype=float)
    if len(pts) <= 2:
        return pts.copy()
    if grid is None:
        kernel = np.ones(window) / window
        padded = np.vstack([np.repeat(pts[:1], window // 2, 0), pts, np.repeat(pts[-1:], window // 2, 0)])
        out = np.stack([np.convolve(padded[:, k], kernel, mode="valid") for k in range(pts.shape[1])], axis=1)
        out[0], out[-1] = pts[0], pts[-1]
        return out
    keep, i = [0], 0
    while i < len(pts) - 1:
        j = i + 1
        while j + 1 < len(pts) and segment_free(grid, pts[i], pts[j + 1], free):
            j += 1
        keep.append(j)
        i = j
    return pts[keep]
