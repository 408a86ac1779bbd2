"""Geodesic distance fields on a 2-D grid (8-connected, Dijkstra in scipy's C implementation).

A field is computed once per goal: the distance [m] from every free cell to a set of source cells, each
source starting at its own offset (how far the cell itself is from the true target). Paths follow the
predecessor tree back to the sources, so each path query is a walk, not a search.
"""

from __future__ import annotations

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import dijkstra

from lab.types import OccupancyGrid

# 8-neighbour offsets (dy, dx); the opposite of offset i is i + 4.
_OFFSETS = ((0, 1), (1, 1), (1, 0), (1, -1), (0, -1), (-1, -1), (-1, 0), (-1, 1))


def free_space(clearance: np.ndarray, radius: float) -> np.ndarray:
    """Cells where a disc of ``radius`` [m] fits, given a clearance map [m]."""
    return clearance > radius


class GeodesicField:
    """Distance [m] from every free cell to the nearest source, along 8-connected free cells.

    Args:
        grid: the occupancy grid (for geometry).
        free: boolean mask of traversable cells.
        sources: ``(S, 2)`` integer cells ``(iy, ix)``; they must be free.
        source_cost: ``(S,)`` start distance of each source [m] (e.g. its distance to the target).
        cell_cost: optional multiplier >= 1 per cell (e.g. a penalty near walls); None means geometric.
    """

    def __init__(
        self,
        grid: OccupancyGrid,
        free: np.ndarray,
        sources: np.ndarray,
        source_cost: np.ndarray | None = None,
        cell_cost: np.ndarray | None = None,
    ) -> None:
        self.grid = grid
        self.free = free
        h, w = free.shape
        n = h * w
        idx = np.arange(n).reshape(h, w)
        rows, cols, weights = [], [], []
        for dy, dx in _OFFSETS[:4]:  # the other four offsets are these edges reversed
            a = idx[max(0, -dy) : h - max(0, dy), max(0, -dx) : w - max(0, dx)]
            fa = free[max(0, -dy) : h - max(0, dy), max(0, -dx) : w - max(0, dx)]
            fb = free[max(0, dy) : h + min(0, dy), max(0, dx) : w + min(0, dx)]
            b = idx[max(0, dy) : h + min(0, dy), max(0, dx) : w + min(0, dx)]
            ok = fa & fb
            if dx != 0 and dy != 0:  # no corner cutting through diagonal gaps
                ok &= free[max(0, dy) : h + min(0, dy), max(0, -dx) : w - max(0, dx)]
                ok &= free[max(0, -dy) : h - max(0, dy), max(0, dx) : w + min(0, dx)]
            length = grid.resolution * (np.sqrt(2.0) if dx and dy else 1.0)
            wgt = np.full(ok.sum(), length)
            if cell_cost is not None:
                ca = cell_cost[max(0, -dy) : h - max(0, dy), max(0, -dx) : w - max(0, dx)][ok]
                cb = cell_cost[max(0, dy) : h + min(0, dy), max(0, dx) : w + min(0, dx)][ok]
                wgt = wgt * 0.5 * (ca + cb)
            rows += [a[ok], b[ok]]  # both directions: the search below runs on a directed graph
            cols += [b[ok], a[ok]]
            weights += [wgt, wgt]
        sources = np.asarray(sources, dtype=int).reshape(-1, 2)
        cost = np.zeros(len(sources)) if source_cost is None else np.asarray(source_cost, dtype=float)
        # A virtual node n links to every source with its start cost: one Dijkstra run serves them all.
        src = sources[:, 0] * w + sources[:, 1]
        rows += [src, np.full(len(src), n)]
        cols += [np.full(len(src), n), src]
        weights += [cost + 1e-9, cost + 1e-9]  # csgraph treats explicit zeros as missing edges
        r, c, v = np.concatenate(rows), np.concatenate(cols), np.concatenate(weights)
        graph = coo_matrix((v, (r, c)), shape=(n + 1, n + 1)).tocsr()
        dist, pred = dijkstra(graph, directed=True, indices=n, return_predecessors=True)
        self.distance = dist[:n].reshape(h, w)
        self.distance[~free] = np.inf
        self._pred = pred[:n]
        self._virtual = n

    def at(self, xy: np.ndarray) -> np.ndarray:
        """Field value [m] at points ``(..., 2)`` (inf outside free space or where unreachable)."""
        cells = self.grid.to_cell(xy)
        return self.distance[cells[..., 0], cells[..., 1]]

    def nearest_reachable_cell(self, xy: np.ndarray) -> tuple[int, int] | None:
        """The reachable cell nearest to ``xy`` (the cell itself when reachable), or None."""
        iy, ix = self.grid.to_cell(np.asarray(xy, dtype=float))
        if np.isfinite(self.distance[iy, ix]):
            return int(iy), int(ix)
        ys, xs = np.nonzero(np.isfinite(self.distance))
        if len(ys) == 0:
            return None
        k = int(np.argmin((ys - iy) ** 2 + (xs - ix) ** 2))
        return int(ys[k]), int(xs[k])

    def path_cells(self, xy: np.ndarray) -> np.ndarray:
        """Cells ``(K, 2)`` from the reachable cell nearest ``xy`` to its source (empty when none)."""
        start = self.nearest_reachable_cell(xy)
        if start is None:
            return np.zeros((0, 2), dtype=int)
        w = self.free.shape[1]
        node = start[0] * w + start[1]
        out = []
        while node != self._virtual and node >= 0:
            out.append(node)
            node = self._pred[node]
        cells = np.array(out, dtype=int)
        return np.stack([cells // w, cells % w], axis=1)

    def path(self, xy: np.ndarray) -> np.ndarray:
        """World points ``(K, 2)`` [m] from ``xy`` along the field to its source, starting at ``xy``."""
        cells = self.path_cells(xy)
        pts = self.grid.to_world(cells) if len(cells) else np.zeros((0, 2))
        return np.vstack([np.asarray(xy, dtype=float)[None, :2], pts])
