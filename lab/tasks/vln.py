"""Vision-and-language navigation (R2R / VLN-CE style) in a generated apartment.

An episode is a route through several rooms, 5 to 20 m long, and an instruction that describes it
(:mod:`lab.tasks.instructions`): it leaves the start room, runs through doorways (passing a landmark in some
rooms) and stops next to an object in the last room. As in VLN-CE, success is a stop within
``success_radius`` (3 m) of the route's end, geodesically; nDTW compares the executed path with the route
(the task's :meth:`VLNTask.reference_path`), and SPL measures the shortest path to the goal point. The expert
follows the route (:class:`lab.tasks.route.RouteOracle`), not the shortest path.
"""

from __future__ import annotations

import itertools
import math

import numpy as np

from lab.planning import GoalOracle
from lab.tasks.base import BodySpec, GoalTask, TaskSetupError
from lab.tasks.config import VLNTaskConfig
from lab.tasks.instructions import RoutePlan, describe_route
from lab.tasks.point_goal import _disc_cells
from lab.tasks.route import RouteOracle, arc_length, join, leg, wall_cost
from lab.types import Pose, SceneObject

START_CLEARANCE = 0.1  # [m] beyond the body's radius, at the start and at every via point
DOOR_AWAY = 1.0  # [m] the start and the goal keep at least this far from the doorway they leave or enter by
NEXT_TO = (0.15, 0.8)  # [m] the goal's distance band to the goal object's footprint, beyond the body radius
PASS_BY = (0.15, 0.7)  # [m] the same for the via point next to a landmark passed
TRIES = 40
MAX_DETOUR = 1.5  # a route at most this much longer than the shortest path: R2R's routes are shortest paths,
# ours bend past landmarks, but not round a loop of rooms back to the room next door


def _room_cells(scene, room, mask: np.ndarray) -> np.ndarray:
    """Cells ``(K, 2)`` of ``mask`` whose centres lie inside the room's walls."""
    xs, ys = scene.occupancy.cell_centres()
    x0, y0, x1, y1 = room.interior if hasattr(room, "interior") else room.bounds
    return np.argwhere(mask & (xs > x0) & (xs < x1) & (ys > y0) & (ys < y1))


def _near_object(scene, obj: SceneObject, cells: np.ndarray, radius: float, band: tuple[float, float]) -> np.ndarray:
    """The cells of ``cells`` whose centres lie ``radius + band`` [m] from the object's footprint."""
    if len(cells) == 0:
        return cells
    d = obj.footprint_distance(scene.occupancy.to_world(cells))
    return cells[(d >= radius + band[0]) & (d <= radius + band[1])]


class _Sampler:
    """Draws route plans in one scene for one body: rooms by a random walk through doorways, then waypoints."""

    def __init__(self, scene, radius: float, cfg: VLNTaskConfig, rng: np.random.Generator) -> None:
        self.scene, self.radius, self.cfg, self.rng = scene, radius, cfg, rng
        self.grid = scene.occupancy
        clearance = scene.clearance_map
        self.free = clearance > radius
        self.roomy = clearance > radius + START_CLEARANCE
        self.cost = wall_cost(clearance, radius)
        self.rooms = {r.name: r for r in scene.rooms}
        self.links: dict[str, list] = {name: [] for name in self.rooms}
        for door in getattr(scene, "doors", ()):
            a, b = door.rooms
            self.links[a].append((door, b))
            self.links[b].append((door, a))

    def _walk(self, n: int) -> tuple[list[str], list] | None:
        """A random simple walk of ``n`` rooms and the doors between them (None when it gets stuck)."""
        names = list(self.rooms)
        rooms = [names[int(self.rng.integers(len(names)))]]
        doors = []
        while len(rooms) < n:
            options = [(d, r) for d, r in self.links[rooms[-1]] if r not in rooms]
            if not options:
                return None
            d, r = options[int(self.rng.integers(len(options)))]
            rooms.append(r)
            doors.append(d)
        return rooms, doors

    def _cell(self, cells: np.ndarray) -> np.ndarray | None:
        return self.grid.to_world(cells[int(self.rng.integers(len(cells)))]) if len(cells) else None

    def _away(self, cells: np.ndarray, door) -> np.ndarray:
        pts = self.grid.to_world(cells) if len(cells) else np.zeros((0, 2))
        return cells[np.linalg.norm(pts - np.asarray(door.centre), axis=1) >= DOOR_AWAY]

    def _via(self, room, entry: np.ndarray, exit_: np.ndarray) -> tuple[SceneObject, np.ndarray] | None:
        """A landmark of ``room`` and a point next to it, the one that lengthens entry -> exit least."""
        objects = [o for o in self.scene.objects if o.room == room.name]
        if not objects:
            return None
        obj = objects[int(self.rng.integers(len(objects)))]
        cells = _near_object(self.scene, obj, _room_cells(self.scene, room, self.roomy), self.radius, PASS_BY)
        if len(cells) == 0:
            return None
        pts = self.grid.to_world(cells)
        detour = np.linalg.norm(pts - entry, axis=1) + np.linalg.norm(pts - exit_, axis=1)
        return obj, pts[int(np.argmin(detour))]

    def sample(self, start_yaw: float) -> RoutePlan | None:
        """One plan, or None when this draw does not work out (the caller retries)."""
        cfg = self.cfg
        walk = self._walk(int(self.rng.integers(cfg.rooms[0], cfg.rooms[1] + 1)))
        if walk is None:
            return None
        names, doors = walk
        rooms = [self.rooms[n] for n in names]
        start = self._cell(self._away(_room_cells(self.scene, rooms[0], self.roomy), doors[0]))
        last = rooms[-1]
        goal_cells = self._away(_room_cells(self.scene, last, self.roomy), doors[-1])
        candidates = [o for o in self.scene.objects if o.room == last.name]
        goal_obj = candidates[int(self.rng.integers(len(candidates)))] if candidates else None
        if goal_obj is not None:
            goal_cells = _near_object(self.scene, goal_obj, goal_cells, self.radius, NEXT_TO)
        goal = self._cell(goal_cells)
        if start is None or goal is None:
            return None
        # Waypoints: start, each doorway, a via point next to a landmark in some rooms after the first, goal.
        points: list[np.ndarray] = [start]
        kinds: list[str] = ["start"]
        passes: list[tuple[SceneObject, int]] = []
        for k in range(1, len(rooms)):
            door = np.asarray(doors[k - 1].centre, dtype=float)
            points.append(door)
            kinds.append("door")
            exit_ = np.asarray(doors[k].centre, dtype=float) if k < len(rooms) - 1 else goal
            if self.rng.random() < cfg.landmark_probability:
                via = self._via(rooms[k], door, exit_)
                if via is not None and (goal_obj is None or via[0].name != goal_obj.name):
                    passes.append((via[0], k))
                    points.append(via[1])
                    kinds.append("via")
        points.append(goal)
        kinds.append("goal")
        crow = sum(float(np.linalg.norm(b - a)) for a, b in itertools.pairwise(points))
        if crow > cfg.max_length:  # the route is at least this long: no need to plan it
            return None
        legs = []
        for a, b in itertools.pairwise(points):
            lg = leg(self.grid, self.free, self.cost, a, b)
            if lg is None:
                return None
            legs.append(lg)
        route = join(legs)
        s = arc_length(route)
        if not cfg.min_length <= s[-1] <= cfg.max_length:
            return None
        direct = leg(self.grid, self.free, self.cost, start, goal)
        if direct is None or s[-1] > MAX_DETOUR * arc_length(direct)[-1]:
            return None
        # A simple walk crosses each doorway once: its crossing is the route point nearest its centre.
        door_s = tuple(
            float(s[int(np.argmin(np.linalg.norm(route - p, axis=1)))])
            for p, kind in zip(points, kinds, strict=True)
            if kind == "door"
        )
        return RoutePlan(route, tuple(rooms), door_s, tuple(passes), goal_obj, start_yaw)


class VLNTask(GoalTask):
    """Follow a generated route instruction through the apartment; success within ``success_radius`` of its end.

    Attributes:
        plan: the route plan (route, rooms, doorways, landmarks, goal object).
        route: the route ``(K, 2)`` [m], the reference path of nDTW.
        goal: the route's end ``(2,)`` [m].
        mentions: the objects the instruction names.
    """

    def __init__(self, cfg: VLNTaskConfig, scene, body: BodySpec, rng: np.random.Generator) -> None:
        super().__init__(cfg.success_radius, cfg.require_stop)
        if body.dims != 2:
            raise TaskSetupError("vln is for ground bodies; flying bodies take uav_vln")
        if len(getattr(scene, "rooms", ())) < 2 or not getattr(scene, "doors", ()):
            raise TaskSetupError(f"vln needs a scene with rooms joined by doorways (scene {scene.seed} has none)")
        sampler = _Sampler(scene, body.radius, cfg, rng)
        for _ in range(TRIES):
            plan = sampler.sample(float(rng.uniform(-math.pi, math.pi)))
            if plan is not None:
                break
        else:
            raise TaskSetupError(
                f"no route of {cfg.rooms[0]}-{cfg.rooms[1]} rooms, {cfg.min_length}-{cfg.max_length} m in "
                f"scene {scene.seed}"
            )
        self.plan = plan
        self.route = plan.route
        self.goal = plan.route[-1].copy()
        grid = scene.occupancy
        cells = _disc_cells(grid, self.goal, 2.0 * grid.resolution)
        cost = np.linalg.norm(grid.to_world(cells) - self.goal, axis=1)
        target = GoalOracle(grid, scene.clearance_map, body.radius, cells, cost, cfg.success_radius)
        self._oracle = RouteOracle(self.route, target)  # type: ignore[assignment]
        self.start = Pose(float(self.route[0, 0]), float(self.route[0, 1]), 0.0, plan.start_yaw)
        text = describe_route(plan, tuple(scene.rooms), tuple(scene.objects), rng)
        self.instruction = text.text
        self.mentions = text.mentions

    def reference_path(self) -> np.ndarray:
        """The instruction's route ``(K, 2)`` [m] (nDTW's reference)."""
        return self.route

    def goal_points(self) -> np.ndarray:
        return self.goal[None, :]
