"""The PyBullet mirror of a highway-env road: lane surfaces, markings, a ground plane and one box per vehicle.

Only what cameras see is built (visual shapes, no collision shapes: highway-env judges collisions). The road
is two static meshes (surfaces, markings) built once; vehicles are boxes of their highway-env length and
width in highway-env's display colours, moved to their highway-env poses by :meth:`Mirror.sync` after every
step. Boxes of vehicles that leave the road (the intersection removes them) are parked below the ground and
reused for the next arrival, so bodies are never created or destroyed in the loop.
"""

from __future__ import annotations

import math

import numpy as np
import pybullet as p

from scenes.driving.road import Strip, clip_interval, lane_strips

GROUND_RGBA = (0.36, 0.55, 0.30, 1.0)  # grass
ROAD_RGBA = (0.32, 0.32, 0.34, 1.0)  # asphalt
MARKING_RGBA = (0.95, 0.95, 0.95, 1.0)
OBSTACLE_RGBA = (0.55, 0.55, 0.55, 1.0)
ROAD_Z = 0.01  # [m] lane surfaces above the ground plane (no z-fighting with it)
MARKING_Z = 0.03  # [m] markings above the surfaces
GROUND_MARGIN = 300.0  # [m] ground plane beyond the mirrored road, out to the horizon
MESH_CHUNK = 30_000  # vertices per mesh body
PARKED_Z = -50.0  # [m] where unused vehicle boxes wait


def _strip_mesh(strips: list[Strip], z: float) -> tuple[np.ndarray, np.ndarray]:
    """Vertices ``(V, 3)`` and triangle indices ``(3T,)`` of ``strips``, every triangle facing up."""
    verts, tris, base = [], [], 0
    for st in strips:
        n = len(st.left)
        if n < 2:
            continue
        v = np.empty((2 * n, 3))
        v[0::2, :2], v[1::2, :2], v[:, 2] = st.left, st.right, z
        i = base + 2 * np.arange(n - 1)
        tri = np.concatenate([np.stack([i, i + 1, i + 2], 1), np.stack([i + 1, i + 3, i + 2], 1)])
        verts.append(v)
        tris.append(tri)
        base += 2 * n
    if not verts:
        return np.zeros((0, 3)), np.zeros(0, dtype=int)
    vv, tt = np.vstack(verts), np.vstack(tris)
    a, b, c = vv[tt[:, 0], :2], vv[tt[:, 1], :2], vv[tt[:, 2], :2]
    clockwise = (b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0]) < 0
    tt[clockwise] = tt[clockwise][:, [0, 2, 1]]  # counter-clockwise seen from above: the face points up
    return vv, tt.ravel()


class Mirror:
    """Road and vehicles of a highway-env scene in PyBullet client ``client``.

    Args:
        client: PyBullet physics client id.
        lanes: highway-env lanes to build.
        box: ``(xmin, xmax, ymin, ymax)`` [m]: lanes are mirrored where their centre line lies inside it.
        vehicle_height: [m] height of every vehicle box.
        hulls: paved junction polygons ``(K, 2)`` (``road.junction_hulls``), drawn as road surface.
    """

    def __init__(
        self,
        client: int,
        lanes: list,
        box: tuple[float, float, float, float],
        vehicle_height: float,
        hulls: list[np.ndarray] | None = None,
    ) -> None:
        self.client = client
        self.vehicle_height = vehicle_height
        x0, x1, y0, y1 = box
        half = [(x1 - x0) / 2 + GROUND_MARGIN, (y1 - y0) / 2 + GROUND_MARGIN, 0.05]
        vis = p.createVisualShape(p.GEOM_BOX, halfExtents=half, rgbaColor=GROUND_RGBA, physicsClientId=client)
        centre = [(x0 + x1) / 2, (y0 + y1) / 2, -0.05]
        self.ground_id = p.createMultiBody(0, -1, vis, basePosition=centre, physicsClientId=client)
        surfaces, markings = [], []
        for lane in lanes:
            interval = clip_interval(lane, box)
            if interval is None:
                continue
            for st in lane_strips(lane, interval):
                (surfaces if st.kind == "surface" else markings).append(st)
        for poly in hulls or []:  # a convex polygon as a fan: its centroid against its closed outline
            ring = np.vstack([poly, poly[:1]])
            surfaces.append(Strip(np.tile(poly.mean(axis=0), (len(ring), 1)), ring, "surface"))
        self.road_ids = self._meshes(surfaces, ROAD_Z, ROAD_RGBA) + self._meshes(markings, MARKING_Z, MARKING_RGBA)
        self.triangles = 0  # of the road meshes
        for strips in (surfaces, markings):
            self.triangles += sum(2 * (len(s.left) - 1) for s in strips)
        self._bodies: dict[int, int] = {}  # id(vehicle) -> body id
        self._colours: dict[int, tuple[float, ...]] = {}  # body id -> rgba shown
        self._free: list[int] = []

    def _meshes(self, strips: list[Strip], z: float, rgba: tuple[float, ...]) -> list[int]:
        """Static visual meshes of ``strips``, split so no body holds more than :data:`MESH_CHUNK` vertices."""
        ids, chunk, count = [], [], 0
        for st in [*strips, None]:
            if st is not None and count + 2 * len(st.left) <= MESH_CHUNK:
                chunk.append(st)
                count += 2 * len(st.left)
                continue
            verts, idx = _strip_mesh(chunk, z)
            if len(idx):
                normals = np.tile([0.0, 0.0, 1.0], (len(verts), 1))
                vis = p.createVisualShape(
                    p.GEOM_MESH,
                    vertices=verts.tolist(),
                    indices=idx.tolist(),
                    normals=normals.tolist(),
                    rgbaColor=rgba,
                    physicsClientId=self.client,
                )
                ids.append(p.createMultiBody(0, -1, vis, physicsClientId=self.client))
            chunk, count = ([st], 2 * len(st.left)) if st is not None else ([], 0)
        return ids

    def body_of(self, obj) -> int:
        """PyBullet body id of highway-env vehicle or object ``obj`` (a box is made or reused on first sight)."""
        key = id(obj)
        if key not in self._bodies:
            if self._free:
                body = self._free.pop()
            else:
                half = [obj.LENGTH / 2, obj.WIDTH / 2, self.vehicle_height / 2]
                vis = p.createVisualShape(
                    p.GEOM_BOX, halfExtents=half, rgbaColor=[1, 1, 1, 1], physicsClientId=self.client
                )
                body = p.createMultiBody(0, -1, vis, basePosition=[0, 0, PARKED_Z], physicsClientId=self.client)
            self._bodies[key] = body
        return self._bodies[key]

    def sync(self, objects: list, colours: list[tuple[float, float, float]]) -> None:
        """Move the boxes of ``objects`` (vehicles and obstacles) to their poses in ``colours``; park the rest."""
        seen = set()
        for obj, rgb in zip(objects, colours, strict=True):
            body = self.body_of(obj)
            seen.add(id(obj))
            rgba = (*rgb, 1.0)
            if self._colours.get(body) != rgba:
                p.changeVisualShape(body, -1, rgbaColor=rgba, physicsClientId=self.client)
                self._colours[body] = rgba
            quat = (0.0, 0.0, math.sin(obj.heading / 2), math.cos(obj.heading / 2))
            pos = (float(obj.position[0]), float(obj.position[1]), self.vehicle_height / 2)
            p.resetBasePositionAndOrientation(body, pos, quat, physicsClientId=self.client)
        for key in [k for k in self._bodies if k not in seen]:
            body = self._bodies.pop(key)
            p.resetBasePositionAndOrientation(body, (0, 0, PARKED_Z), (0, 0, 0, 1), physicsClientId=self.client)
            self._free.append(body)
