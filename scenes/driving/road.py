"""Road geometry from a highway-env road network: lane coordinates, the drivable area, markings, routes.

Vectorised versions of highway-env's ``local_coordinates`` for its straight, sine and circular lanes (other
lane types fall back to highway-env's own per-point method), so drivable-area tests over many points (the
ego's corners every step, a grid) stay cheap. Coordinates are highway-env's, read as the world frame (z up).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

STRIPE_SPACING = 4.33  # [m] highway-env's LaneGraphics: period of a striped line
STRIPE_LENGTH = 3.0  # [m] painted part of each period
LINE_WIDTH = 0.3  # [m] highway-env's STRIPE_WIDTH
CURVE_STEP = 1.0  # [m] sampling step along curved lanes
ON_ROAD_SLACK = 0.05  # [m] a point this close to a lane's edge or end still counts as on it (float slack)
JUNCTION_REACH = 12.0  # [m] of each of two lanes meeting at an angle that their junction's paved hull spans
JUNCTION_FLARE = 1.0  # [m] the junction's pavement reaches this far beyond the two lanes' edges


def lane_coordinates(lane, xy: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Longitudinal ``s`` and lateral ``r`` coordinates [m] of points ``(K, 2)`` on ``lane``, as highway-env's
    ``lane.local_coordinates``, vectorised."""
    from highway_env.road.lane import CircularLane, SineLane, StraightLane

    xy = np.asarray(xy, dtype=float).reshape(-1, 2)
    if isinstance(lane, StraightLane):  # SineLane derives from it
        d = xy - lane.start
        s = d @ lane.direction
        r = d @ lane.direction_lateral
        if isinstance(lane, SineLane):
            r = r - lane.amplitude * np.sin(lane.pulsation * s + lane.phase)
        return s, r
    if isinstance(lane, CircularLane):
        d = xy - lane.center
        phi = np.arctan2(d[:, 1], d[:, 0])
        phi = lane.start_phase + (phi - lane.start_phase + math.pi) % (2 * math.pi) - math.pi
        return lane.direction * (phi - lane.start_phase) * lane.radius, lane.direction * (
            lane.radius - np.hypot(d[:, 0], d[:, 1])
        )
    coords = np.array([lane.local_coordinates(p) for p in xy], dtype=float).reshape(-1, 2)
    return coords[:, 0], coords[:, 1]


def lanes_of(network) -> list:
    """Every lane of a highway-env ``RoadNetwork``, in the network's (deterministic) order."""
    return [lane for to_dict in network.graph.values() for lanes in to_dict.values() for lane in lanes]


def junction_hulls(
    network, reach: float = JUNCTION_REACH, flare: float = JUNCTION_FLARE, min_angle: float = 0.05
) -> list[np.ndarray]:
    """Paved junction areas ``[(K, 2), ...]`` [m]: where a lane ends at the start of another at an angle (by more
    than ``min_angle`` [rad]), the convex hull of the last and first ``reach`` metres of their two strips, each
    widened by ``flare`` on both sides.

    highway-env joins its roundabout and intersection lanes with kinks of up to 66 degrees and leaves the wedge
    between the two strips undrawn; a real junction is paved there and flared, so that a 5 m car turning from
    one lane into the next, which sweeps its corners across the kink, stays on the road.
    """
    from scipy.spatial import ConvexHull

    hulls = []
    for to_dict in network.graph.values():
        for b, lanes_ab in to_dict.items():
            for lanes_bc in network.graph.get(b, {}).values():
                for la in lanes_ab:
                    end, h_end = la.position(la.length, 0.0), la.heading_at(la.length)
                    for lb in lanes_bc:
                        if np.linalg.norm(lb.position(0.0, 0.0) - end) > 0.5:
                            continue
                        turn = abs((lb.heading_at(0.0) - h_end + math.pi) % (2 * math.pi) - math.pi)
                        if turn < min_angle:
                            continue
                        pts = []
                        ends = ((la, max(la.length - reach, 0.0), la.length), (lb, 0.0, min(reach, lb.length)))
                        for lane, s0, s1 in ends:
                            w = lane.width_at(0.0) / 2 + flare
                            s = sample_s(lane, s0, s1)
                            pts += [lane_points(lane, s, -w), lane_points(lane, s, w)]
                        pts = np.vstack(pts)
                        hulls.append(pts[ConvexHull(pts).vertices])
    return hulls


def in_polygons(polygons: list[np.ndarray], xy: np.ndarray) -> np.ndarray:
    """True for points ``(..., 2)`` inside any of the convex ``polygons``."""
    from matplotlib.path import Path

    xy = np.asarray(xy, dtype=float)
    flat = xy.reshape(-1, 2)
    inside = np.zeros(len(flat), dtype=bool)
    for poly in polygons:
        lo, hi = poly.min(axis=0), poly.max(axis=0)
        near = np.all((flat >= lo) & (flat <= hi), axis=1)
        if near.any():
            inside[near] |= Path(poly).contains_points(flat[near], radius=1e-9)
    return inside.reshape(xy.shape[:-1])


def on_lanes(lanes: list, xy: np.ndarray, slack: float = ON_ROAD_SLACK) -> np.ndarray:
    """True for points ``(..., 2)`` inside some lane's strip: ``|r| <= width / 2`` and ``0 <= s <= length``."""
    xy = np.asarray(xy, dtype=float)
    flat = xy.reshape(-1, 2)
    inside = np.zeros(len(flat), dtype=bool)
    for lane in lanes:
        s, r = lane_coordinates(lane, flat)
        inside |= (np.abs(r) <= lane.width_at(0.0) / 2 + slack) & (s >= -slack) & (s <= lane.length + slack)
    return inside.reshape(xy.shape[:-1])


def sample_s(lane, s0: float = 0.0, s1: float | None = None) -> np.ndarray:
    """Longitudinal samples [m] along ``lane`` from ``s0`` to ``s1``: the ends only for straight lanes."""
    from highway_env.road.lane import SineLane, StraightLane

    s1 = lane.length if s1 is None else s1
    if s1 <= s0:
        return np.array([s0, s0])
    if isinstance(lane, StraightLane) and not isinstance(lane, SineLane):
        return np.array([s0, s1])
    n = max(2, math.ceil((s1 - s0) / CURVE_STEP) + 1)
    return np.linspace(s0, s1, n)


def lane_points(lane, s: np.ndarray, lateral: float) -> np.ndarray:
    """World points ``(K, 2)`` of ``lane`` at longitudinal ``s`` and one ``lateral`` offset [m]."""
    return np.array([lane.position(float(si), lateral) for si in s], dtype=float)


def clip_interval(lane, box: tuple[float, float, float, float]) -> tuple[float, float] | None:
    """The part ``(s0, s1)`` of ``lane`` whose centre line lies inside ``box = (xmin, xmax, ymin, ymax)``, or
    None. Straight lanes are cut exactly (long highways); others are kept whole when any sample is inside."""
    from highway_env.road.lane import SineLane, StraightLane

    x0, x1, y0, y1 = box
    if isinstance(lane, StraightLane) and not isinstance(lane, SineLane):
        lo, hi = 0.0, float(lane.length)
        for k, (a, b) in enumerate(((x0, x1), (y0, y1))):
            p, d = lane.start[k], lane.direction[k]
            if abs(d) < 1e-12:
                if not a <= p <= b:
                    return None
                continue
            t0, t1 = sorted(((a - p) / d, (b - p) / d))
            lo, hi = max(lo, t0), min(hi, t1)
        return (lo, hi) if hi > lo else None
    pts = lane_points(lane, sample_s(lane), 0.0)
    inside = (pts[:, 0] >= x0) & (pts[:, 0] <= x1) & (pts[:, 1] >= y0) & (pts[:, 1] <= y1)
    return (0.0, float(lane.length)) if inside.any() else None


@dataclass(frozen=True)
class Strip:
    """A band along a lane: left and right edge points ``(K, 2)`` [m], a colour role and a height [m]."""

    left: np.ndarray
    right: np.ndarray
    kind: str  # "surface" or "marking"


def lane_strips(lane, interval: tuple[float, float]) -> list[Strip]:
    """The lane's surface and its side markings within ``interval`` (highway-env's line types: striped,
    continuous; ``side`` 0 is at lateral ``-width / 2``, as highway-env draws them)."""
    from highway_env.road.lane import LineType

    s0, s1 = interval
    w = lane.width_at(s0)
    s = sample_s(lane, s0, s1)
    strips = [Strip(lane_points(lane, s, -w / 2), lane_points(lane, s, w / 2), "surface")]
    for side in (0, 1):
        kind = lane.line_types[side]
        offset = (side - 0.5) * w
        half = LINE_WIDTH / 2
        if kind in (LineType.CONTINUOUS, LineType.CONTINUOUS_LINE):
            strips.append(Strip(lane_points(lane, s, offset - half), lane_points(lane, s, offset + half), "marking"))
        elif kind == LineType.STRIPED:
            first = math.ceil(s0 / STRIPE_SPACING) * STRIPE_SPACING
            for a in np.arange(first, s1, STRIPE_SPACING):
                b = min(a + STRIPE_LENGTH, s1)
                ss = sample_s(lane, float(a), float(b))
                strips.append(
                    Strip(lane_points(lane, ss, offset - half), lane_points(lane, ss, offset + half), "marking")
                )
    return strips


def rasterize_drivable(
    lanes: list, hulls: list[np.ndarray], box: tuple[float, float, float, float], resolution: float
) -> np.ndarray:
    """Boolean grid ``(H, W)`` over ``box``, True where a cell centre lies on a lane strip or a junction hull."""
    x0, x1, y0, y1 = box
    w, h = max(1, math.ceil((x1 - x0) / resolution)), max(1, math.ceil((y1 - y0) / resolution))
    xs = x0 + (np.arange(w) + 0.5) * resolution
    ys = y0 + (np.arange(h) + 0.5) * resolution
    grid = np.zeros((h, w), dtype=bool)
    areas = []  # (test, bounding points) of every lane strip and hull
    for lane in lanes:
        interval = clip_interval(lane, box)
        if interval is not None:
            s = sample_s(lane, *interval)
            half = lane.width_at(0) / 2
            pts = np.vstack([lane_points(lane, s, r) for r in (-half, half)])
            areas.append((lambda q, lane=lane: on_lanes([lane], q, slack=0.0), pts))
    areas += [(lambda q, poly=poly: in_polygons([poly], q), poly) for poly in hulls]
    for test, pts in areas:  # only the cells around each area's bounding box are tested
        (ax, ay), (bx, by) = pts.min(axis=0) - resolution, pts.max(axis=0) + resolution
        j0, j1 = np.searchsorted(xs, ax), np.searchsorted(xs, bx)
        i0, i1 = np.searchsorted(ys, ay), np.searchsorted(ys, by)
        if j0 >= j1 or i0 >= i1:
            continue
        gx, gy = np.meshgrid(xs[j0:j1], ys[i0:i1])
        grid[i0:i1, j0:j1] |= test(np.stack([gx, gy], axis=-1))
    return grid


def route_polyline(network, route: list[tuple[str, str, int | None]]) -> np.ndarray:
    """Centre line ``(K, 2)`` [m] of a route (lane indices). Where the index leaves the lane open (None), the
    lane of that road starting nearest the previous lane's end is taken, so the line runs on without jumps
    (an entry joining a roundabout's outer lane stays on the outer lane)."""
    pts: list[np.ndarray] = []
    for _from, _to, _id in route:
        lanes = network.graph[_from][_to]
        if _id is not None:
            lane = lanes[_id]
        elif pts:
            lane = min(lanes, key=lambda ln: float(np.linalg.norm(ln.position(0.0, 0.0) - pts[-1][-1])))
        else:
            lane = lanes[0]
        p = lane_points(lane, sample_s(lane), 0.0)
        pts.append(p if not pts else p[1:] if np.allclose(p[0], pts[-1][-1], atol=0.5) else p)
    out = np.vstack(pts)
    keep = np.concatenate([[True], np.linalg.norm(np.diff(out, axis=0), axis=1) > 1e-6])
    return out[keep]


def project_on_polyline(polyline: np.ndarray, xy: np.ndarray) -> np.ndarray:
    """Arc length [m] along ``polyline`` ``(K, 2)`` of the nearest point to each of ``xy`` ``(..., 2)``."""
    xy = np.asarray(xy, dtype=float)
    flat = xy.reshape(-1, 2)
    a, b = polyline[:-1], polyline[1:]
    ab = b - a
    seg_len = np.linalg.norm(ab, axis=1)
    s_start = np.concatenate([[0.0], np.cumsum(seg_len)])[:-1]
    out = np.empty(len(flat))
    for start in range(0, len(flat), 256):  # chunks bound the (points x segments) arrays
        p = flat[start : start + 256, None, :]
        u = np.clip(np.sum((p - a) * ab, axis=-1) / np.maximum(seg_len**2, 1e-12), 0.0, 1.0)
        d = np.linalg.norm(a + u[..., None] * ab - p, axis=-1)
        k = np.argmin(d, axis=1)
        rows = np.arange(len(k))
        out[start : start + 256] = s_start[k] + u[rows, k] * seg_len[k]
    return out.reshape(xy.shape[:-1])
