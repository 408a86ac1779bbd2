"""Active visual tracking (EVT-Bench style): "follow the person in the blue shirt" through the apartment.

A person-like body (:mod:`scenes.people`) walks random collision-free routes at an indoor walking pace
(:mod:`lab.tasks.walker`), among optional look-alike distractors (other shirt colours, or the same one in
hard mode). The task moves everyone in :meth:`TrackingTask.update`, at every control step, on the body's
clock. There is no goal to enter: the episode runs for ``runner.max_time_s`` and the task judges its end
(:meth:`TrackingTask.verdict`): success when the body is following at the end, i.e. the target lies within
the following band and in its camera view (:mod:`lab.metrics.following`). TR is the share of steps spent
following; CR is the runner's ``collided`` flag averaged over episodes.

The expert follows the target's trail, the path the person walked, up to ``follow_distance`` behind them
(:class:`FollowOracle`), waits there facing the person, and waits too while someone else stands in its way.
"""

from __future__ import annotations

import math

import numpy as np

from lab.metrics.following import following, in_band, tracking_rate
from lab.protocols import Task
from lab.tasks.base import BodySpec, TaskSetupError
from lab.tasks.config import TrackingTaskConfig
from lab.tasks.follow_oracle import FollowOracle
from lab.tasks.route import arc_length, wall_cost
from lab.tasks.visibility import visible
from lab.tasks.walker import Walker
from lab.types import Outcome, Pose, RobotState, wrap_angle
from scenes import people
from scenes.indoor.furniture import PALETTE

TEMPLATES = (
    "follow the person in the {c} shirt",
    "follow the person wearing the {c} shirt",
    "keep following the person in {c}",
    "stay behind the person in the {c} shirt and follow them",
    "track the person wearing a {c} top",
    "go after the person in the {c} shirt and keep them in sight",
)
TRAIL_STEP = 0.05  # [m] between recorded points of the target's trail
START_GAP = (1.6, 2.2)  # [m] the body starts this far from the target, facing it
GAP_MARGIN = 0.15  # [m] people keep this much more than touching distance from each other
PERSONAL_SPACE = 1.05  # [m] people keep from the robot (the near edge of Hall's personal distance, ~1.2 m)
SETUP_TRIES = 200
ROOM_INSET = 0.6  # [m] people walk to points at least this far inside a room's walls


class TrackingTask(Task):
    """Follow a walking person for the episode; success when following at the end.

    Attributes:
        shirt: the target's shirt colour.
        target: the target's walker; ``distractors`` the others'.
        body_ids: PyBullet ids of the target, then the distractors.
        trail: the target's walked path, every ``TRAIL_STEP`` [m] (starting at the body's start).
    """

    def __init__(self, cfg: TrackingTaskConfig, scene, body: BodySpec, rng: np.random.Generator) -> None:
        if cfg.shirt is not None and cfg.shirt not in PALETTE:
            raise TaskSetupError(f"unknown shirt colour '{cfg.shirt}' (known: {', '.join(sorted(PALETTE))})")
        self._common(cfg, scene, body)
        palette = sorted(PALETTE)
        self.shirt = cfg.shirt or palette[int(rng.integers(len(palette)))]
        grid, free = scene.occupancy, self.walk_free
        goals = _room_goals(scene, free)

        def walker(position: np.ndarray, heading: float) -> Walker:
            speed = float(rng.uniform(*cfg.speed))
            return self._walker(goals, np.random.default_rng(rng.integers(2**63)), speed, position, heading)

        self.start, self.target = self._place(scene, rng, grid, free, walker)
        self.distractors: list[Walker] = []
        for _ in range(cfg.distractors):
            for _ in range(SETUP_TRIES):
                xy = scene.sample_free_point(rng, self.walk_radius)
                others = [self.target.position, self.start.xy, *(d.position for d in self.distractors)]
                if min(float(np.linalg.norm(xy - o)) for o in others) > 1.5:
                    break
            w = walker(xy, float(rng.uniform(-math.pi, math.pi)))
            w.plan()
            self.distractors.append(w)
        others = [c for c in palette if c != self.shirt]
        shirts = [self.shirt if cfg.hard else others[int(k) % len(others)] for k in rng.permutation(len(others))]
        self._add_people(shirts)
        self.instruction = TEMPLATES[int(rng.integers(len(TEMPLATES)))].format(c=self.shirt)

    def _common(self, cfg: TrackingTaskConfig, scene, body: BodySpec) -> None:
        """What every tracking episode sets up before placing people: the body, the band, the walkable floor."""
        if body.dims != 2:
            raise TaskSetupError("tracking is for ground bodies")
        self.cfg, self.scene, self.rig = cfg, scene, body.rig
        self.body_radius = body.radius
        self.dims, self.require_stop = 2, True
        self.success_radius = cfg.band[1]
        self.min_distance_seen = math.inf
        # People walk where the follower fits too: its trail must be drivable.
        self.walk_radius = max(people.RADIUS, body.radius) + 0.05
        clearance = scene.clearance_map
        self.walk_free = clearance > self.walk_radius
        self.walk_cost = wall_cost(clearance, self.walk_radius)

    def _walker(self, goals: list[np.ndarray], rng: np.random.Generator, speed: float, position, heading) -> Walker:
        """A person walking between ``goals`` (groups of points [m]) at ``speed`` [m/s] from ``position``."""
        return Walker(self.scene.occupancy, self.walk_free, self.walk_cost, rng, speed, position, heading, goals)

    def _add_people(self, shirts: list[str]) -> None:
        """The people's bodies (the target in ``self.shirt``, the distractors in ``shirts``), the trail, the
        oracle and the logs, once ``start``, ``target`` and ``distractors`` are set."""
        scene = self.scene
        self.body_ids = [people.add_person(scene.client, self.shirt, *self.target.position, self.target.heading)]
        for w, shirt in zip(self.distractors, shirts, strict=False):
            self.body_ids.append(people.add_person(scene.client, shirt, *w.position, w.heading))
        self.trail = [self.start.xy, self.target.position.copy()]
        self._oracle = FollowOracle(self)
        self._t = 0.0
        self._pose = self.start
        self.distance_log: list[float] = []
        self.visible_log: list[bool] = []

    def _place(self, scene, rng, grid, free, walker) -> tuple[Pose, Walker]:
        """The target somewhere free, its first leg away from the body, which stands behind it facing it."""
        for _ in range(SETUP_TRIES):
            xy = scene.sample_free_point(rng, self.walk_radius)
            heading = float(rng.uniform(-math.pi, math.pi))
            gap = float(rng.uniform(*START_GAP))
            behind = xy - gap * np.array([math.cos(heading), math.sin(heading)])
            line = behind[None, :] + np.linspace(0, 1, 20)[:, None] * (xy - behind)[None, :]
            cells = grid.to_cell(line)
            if not free[cells[:, 0], cells[:, 1]].all():
                continue
            target = walker(xy, heading)
            if not target.plan():
                continue
            lead = target.path[min(len(target.path) - 1, 10)] - xy  # the first half metre leads away from the body
            if float(lead @ (math.cos(heading), math.sin(heading))) < 0.7 * float(np.linalg.norm(lead)):
                continue
            yaw = heading + float(rng.uniform(-0.2, 0.2))  # roughly facing the person
            return Pose(float(behind[0]), float(behind[1]), 0.0, yaw), target
        raise TaskSetupError(f"no free start behind a person in scene {self.scene.seed}")

    # -- per step
    def update(self, state: RobotState) -> None:
        """Move everyone to the body's time ``state.t``, extend the trail, log distance and visibility."""
        dt, self._t, self._pose = state.t - self._t, state.t, state.pose
        me = (state.pose.xy, max(self.body_radius + people.RADIUS + GAP_MARGIN, PERSONAL_SPACE))
        keep = 2 * people.RADIUS + GAP_MARGIN
        if dt > 0:
            self.target.step(dt, [me])
            for w in self.distractors:
                w.step(
                    dt,
                    [me, (self.target.position, keep), *((o.position, keep) for o in self.distractors if o is not w)],
                )
            for body, w in zip(self.body_ids, [self.target, *self.distractors], strict=True):
                people.move_person(self.scene.client, body, *w.position, w.heading)
        if float(np.linalg.norm(self.target.position - self.trail[-1])) >= TRAIL_STEP:
            self.trail.append(self.target.position.copy())
        d = self.distance_to_goal(state.pose.xy)
        self.min_distance_seen = min(self.min_distance_seen, d)
        self.distance_log.append(d)
        self.visible_log.append(self.target_in_view(state.pose))

    def target_in_view(self, pose: Pose) -> bool:
        """The target in a camera's view from ``pose``: in the frustum within the view range, a ray reaching it."""
        pts = np.array([[*self.target.position, 0.0]]) + np.array(people.VISIBLE_POINTS)
        return visible(self.scene.client, self.rig, pose, pts, self.body_ids[0], self.cfg.view_range)

    def following_now(self) -> bool:
        """Following at the last logged step: in the band and in view."""
        if not self.distance_log:
            return False
        return bool(in_band(self.distance_log[-1], *self.cfg.band) and self.visible_log[-1])

    # -- the task interface
    def oracle(self) -> FollowOracle:
        return self._oracle

    def where(self, pose: Pose) -> np.ndarray:
        return pose.as_array()[:2]

    def distance_to_goal(self, xy: np.ndarray) -> float:
        """Planar distance [m] from ``xy`` to the target."""
        return float(np.linalg.norm(np.asarray(xy, dtype=float)[:2] - self.target.position))

    def in_goal(self, xy: np.ndarray) -> bool:
        """Within the following band of the target (distance only)."""
        return bool(in_band(self.distance_to_goal(xy), *self.cfg.band))

    def verdict(self, state: RobotState, event: str) -> tuple[Outcome, str] | None:
        """A stop plan is waiting, not the end; at the end, success when following the target."""
        if event == "stop":
            return None
        d = self.distance_to_goal(state.pose.xy)
        if self.following_now():
            return Outcome.SUCCESS, f"following the person in the {self.shirt} shirt at {d:.1f} m at the end"
        why = "out of view" if self.distance_log and not self.visible_log[-1] else "outside the following band"
        return Outcome.LOST_TARGET, f"target {why} at the end ({d:.1f} m away)"

    def episode_metrics(
        self, t: np.ndarray, executed: np.ndarray, plans: list[np.ndarray], plan_t: list[float] | None = None
    ) -> dict[str, float]:
        """TR, whether following at the end, and the distance and visibility behind them."""
        follow = following(np.array(self.distance_log), np.array(self.visible_log), *self.cfg.band)
        return {
            "tracking_rate": tracking_rate(follow),
            "following_end": float(self.following_now()),
            "target_distance_mean": float(np.mean(self.distance_log)),
            "target_visible": float(np.mean(self.visible_log)),
            "target_walked": float(arc_length(np.array(self.trail))[-1]),
        }

    def reference_path(self) -> np.ndarray:
        """The target's trail ``(K, 2)`` [m] from the body's start: what a perfect follower drives (nDTW)."""
        return np.array(self.trail)

    def goal_points(self) -> np.ndarray:
        return self.target.position[None, :].copy()

    def bearing(self, pose: Pose) -> float:
        """Direction [rad] of the target from ``pose`` relative to its heading."""
        d = self.target.position - pose.xy
        return float(wrap_angle(math.atan2(d[1], d[0]) - pose.yaw))


def _room_goals(scene, free: np.ndarray) -> list[np.ndarray]:
    """Where people walk to: free points in the middle of each room (``ROOM_INSET`` in from its walls), one
    group per room; the whole free floor as one group for a scene without rooms."""
    grid = scene.occupancy
    xs, ys = grid.cell_centres()
    groups = []
    for room in getattr(scene, "rooms", ()):
        x0, y0, x1, y1 = room.bounds
        inside = (xs > x0 + ROOM_INSET) & (xs < x1 - ROOM_INSET) & (ys > y0 + ROOM_INSET) & (ys < y1 - ROOM_INSET)
        cells = np.argwhere(free & inside)
        if len(cells):
            groups.append(grid.to_world(cells))
    return groups or [grid.to_world(np.argwhere(free))]
