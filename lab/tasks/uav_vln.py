"""Aerial vision-and-language navigation (OpenUAV / AerialVLN style) over the city district.

"Take off, fly past the white dome and land on top of the red tower": the goal is a landing point
``hover`` [m] above a landmark's highest part, the route a 3-D shortest path through free voxels, optionally
bending past another landmark first. The stop plan at the landing point stands for the landing command: the
UAV's crash model counts touching a roof as an obstacle strike, so the episode ends in the hover above it.

Success radius. OpenUAV counts success within 20 m of the goal, in scenes hundreds of metres across whose
trajectories run to hundreds of metres. The district here is 100 m across, routes run 20-150 m and the
landmarks' tops are 1-14 m wide: 20 m would accept a stop over the next block. ``success_radius`` defaults to
5 m, about the same share of a route as OpenUAV's 20 m of its longer ones, and still "at the landmark": within
a landmark's footprint plus a street's half width.
"""

from __future__ import annotations

import math

import numpy as np

from lab.planning.voxel import smooth_path
from lab.planning.voxel_oracle import VoxelGoalOracle
from lab.tasks.aerial import voxel_grid
from lab.tasks.base import BodySpec, GoalTask, TaskSetupError
from lab.tasks.config import UavVlnTaskConfig
from lab.tasks.instructions import side_of, turn_word
from lab.tasks.route import RouteOracle, arc_length
from lab.types import Pose, SceneObject

NOT_LANDMARKS = ("building", "tree")
# Words for each landmark category; each must read back to it through the scene's own parser.
NAMES: dict[str, tuple[str, ...]] = {
    "tower": ("tower", "spire"),
    "dome": ("dome", "cupola", "rotunda"),
    "water tower": ("water tower", "water tank"),
    "crane": ("crane", "tower crane"),
    "chimney": ("chimney", "smokestack"),
    "obelisk": ("obelisk", "monument"),
    "arch": ("arch", "archway"),
    "statue": ("statue", "sculpture"),
}
START = ("take off", "climb away", "lift off", "rise from where you are")
PASS = ("fly past the {obj}", "pass the {obj} on your {side}", "head past the {obj}", "keep the {obj} on your {side}")
GOAL = (
    "fly to the {obj}{where} and land on top of it",
    "land on the top of the {obj}{where}",
    "head for the {obj}{where} and touch down on it",
    "go to the {obj}{where} and land on its top",
    "make your way to the {obj}{where}, then land on it",
)
WHERE = {"ahead": " ahead of you", "left": " on your left", "right": " on your right", "around": " behind you"}
PASS_CLEARANCE = 5.0  # [m] a via point passes a landmark this far outside its footprint
END_TOLERANCE = 1.0  # [m] from the route's end at which the UAV counts as arrived (decimetre hover errors)
TRIES = 30


def landmark_phrase(obj: SceneObject, rng: np.random.Generator) -> str:
    """``"red tower"``, ``"white cupola"``: colour and one of the category's words."""
    words = NAMES.get(obj.category, (obj.category,))
    return f"{obj.color} {words[int(rng.integers(len(words)))]}"


def landing_point(obj: SceneObject, hover: float) -> np.ndarray:
    """``(3,)`` [m]: ``hover`` above the landmark's bounding box, over its centre."""
    return np.array([obj.position[0], obj.position[1], 2.0 * obj.half_extents[2] + hover])


class UavVlnTask(GoalTask):
    """Fly the instruction's route to a landmark and land on it; success within ``success_radius`` [m] (3-D).

    Attributes:
        landmark: the landmark to land on; ``passed`` the one flown past (or None).
        route: the reference path ``(K, 3)`` [m].
        goal: the landing point ``(3,)`` [m].
    """

    def __init__(self, cfg: UavVlnTaskConfig, scene, body: BodySpec, rng: np.random.Generator) -> None:
        super().__init__(cfg.success_radius, cfg.require_stop, dims=3)
        if body.dims != 3:
            raise TaskSetupError("uav_vln is for flying bodies; ground bodies take vln")
        landmarks = [o for o in scene.objects if o.category not in NOT_LANDMARKS]
        if cfg.target is not None:
            landmarks = [o for o in scene.find_objects(cfg.target) if o.category not in NOT_LANDMARKS]
            if not landmarks:
                raise TaskSetupError(f"no landmark '{cfg.target}' in scene {scene.seed}")
        if not landmarks:
            raise TaskSetupError(f"scene {scene.seed} has no landmarks")
        self.grid = voxel_grid(scene, body)
        self.landmark = landmarks[int(rng.integers(len(landmarks)))]
        self.goal = landing_point(self.landmark, cfg.hover)
        if self.goal[2] > scene.ceiling - body.radius:
            raise TaskSetupError(
                f"the {self.landmark.label} reaches {self.goal[2] - cfg.hover:.0f} m: no room to land under the "
                f"{scene.ceiling:.0f} m ceiling"
            )
        target = VoxelGoalOracle(self.grid, self.goal, cfg.success_radius, stop_margin=END_TOLERANCE)
        if not target.reachable:
            raise TaskSetupError(f"the top of the {self.landmark.label} is not reachable in scene {scene.seed}")
        start = self._start(scene, target, cfg, rng)
        others = [o for o in scene.objects if o.category not in NOT_LANDMARKS and o.name != self.landmark.name]
        self.passed: SceneObject | None = None
        route = target.shortest_path(start)
        if others and rng.random() < cfg.landmark_probability:
            via = self._via(others[int(rng.integers(len(others)))], start, target, rng)
            if via is not None:
                self.passed, route = via
        self.route = smooth_path(route, self.grid)
        self._oracle = RouteOracle(self.route, target, end_tolerance=END_TOLERANCE)  # type: ignore[assignment]
        self.start = Pose(float(start[0]), float(start[1]), float(start[2]), float(rng.uniform(-math.pi, math.pi)))
        self.instruction = self._describe(rng)

    def _start(self, scene, target: VoxelGoalOracle, cfg: UavVlnTaskConfig, rng: np.random.Generator) -> np.ndarray:
        """A free voxel over a street in the altitude band, ``min..max_distance`` from the landing point."""
        g = self.grid
        band = (g.z_centres >= cfg.altitude[0]) & (g.z_centres <= cfg.altitude[1])
        free = np.argwhere(g.free & band[:, None, None])
        if hasattr(scene, "streets"):  # drones take off from the street, not from inside a park's trees
            xy = g.to_world(free)[:, :2]
            cells = scene.occupancy.to_cell(xy)
            free = free[scene.streets[cells[:, 0], cells[:, 1]]]
        for _ in range(200 if len(free) else 0):
            p = g.to_world(free[int(rng.integers(len(free)))])
            d = target.distance(p)
            if math.isfinite(d) and cfg.min_distance <= d <= cfg.max_distance:
                return p
        raise TaskSetupError(f"no start {cfg.min_distance}-{cfg.max_distance} m from the {self.landmark.label}")

    def _via(
        self, obj: SceneObject, start: np.ndarray, target: VoxelGoalOracle, rng: np.random.Generator
    ) -> tuple[SceneObject, np.ndarray] | None:
        """The route start -> a point beside ``obj`` -> the landing point, or None when that point is not free or
        the detour more than doubles the flight."""
        half = max(obj.half_extents[0], obj.half_extents[1]) + PASS_CLEARANCE
        towards = start[:2] - np.asarray(obj.position[:2])
        ang = math.atan2(towards[1], towards[0]) + float(rng.uniform(-1.2, 1.2))  # the side facing the start
        z = float(np.clip(start[2], 2.0, 2.0 * obj.half_extents[2]))
        via = np.array([obj.position[0] + half * math.cos(ang), obj.position[1] + half * math.sin(ang), z])
        if not self.grid.is_free(via):
            return None
        first = VoxelGoalOracle(self.grid, via, 1.0).shortest_path(start)
        if len(first) < 2 or not np.allclose(first[-1], via):
            return None
        rest = target.shortest_path(via)
        route = np.vstack([first, rest[1:]])
        if arc_length(route)[-1] > 2.0 * max(target.distance(start), 1.0):
            return None
        return obj, route

    def _describe(self, rng: np.random.Generator) -> str:
        """The instruction: take off, the landmark passed (and on which side), where the goal lies, landing."""
        parts = [START[int(rng.integers(len(START)))]] if rng.random() < 0.6 else []
        if self.passed is not None:
            side, _ = side_of(self.route[:, :2], arc_length(self.route[:, :2]), np.asarray(self.passed.position))
            template = PASS[int(rng.integers(len(PASS)))]
            parts.append(template.format(obj=landmark_phrase(self.passed, rng), side=side))
        d = self.goal[:2] - self.start.xy
        turn = turn_word(math.atan2(d[1], d[0]) - self.start.yaw) or "ahead"
        where = WHERE[turn] if self.passed is None and rng.random() < 0.7 else ""
        parts.append(GOAL[int(rng.integers(len(GOAL)))].format(obj=landmark_phrase(self.landmark, rng), where=where))
        joint = ", then " if " and " in parts[-1] else " and "  # no "... and fly to X and land"
        text = ", ".join(parts[:-1]) + (joint if len(parts) > 1 else "") + parts[-1]
        return text[:1].upper() + text[1:] + "."

    def reference_path(self) -> np.ndarray:
        """The instruction's route ``(K, 3)`` [m] (nDTW's reference)."""
        return self.route

    def goal_points(self) -> np.ndarray:
        return self.goal[None, :]
