"""The tasks of the real-world protocol's cases (``scenes.protocol``): each case's VLN, object search or person
tracking episode, with the start, targets, people and instruction the case records.

- VLN ("go past the sofa and stop next to the red chair"): the reference route runs through the case's
  waypoints (start, beside the landmark, next to the goal) along clearance-aware legs; the expert follows it
  (:class:`lab.tasks.route.RouteOracle`); success is the stop plan within ``success_radius`` of the goal
  object's footprint; nDTW compares the executed path with the route.
- Object search: :class:`lab.tasks.object_search.ObjectSearchTask` from the case's start (the generator chose it
  out of sight of the target) for the case's target.
- Tracking: :class:`lab.tasks.tracking.TrackingTask` with the case's people walking between its points.
"""

from __future__ import annotations

import dataclasses
import itertools
import math

import numpy as np

from lab.tasks.base import BodySpec, GoalTask, TaskSetupError
from lab.tasks.config import ObjectSearchTaskConfig, ProtocolTaskConfig, TrackingTaskConfig
from lab.tasks.object_search import ObjectSearchTask
from lab.tasks.route import RouteOracle, join, leg, wall_cost
from lab.tasks.targets import object_goal_oracle
from lab.tasks.tracking import TrackingTask
from lab.types import Family, Pose
from scenes.protocol.cases import Case, Person


def protocol_task(cfg: ProtocolTaskConfig, scene, body: BodySpec, rng: np.random.Generator):
    """The task of ``scene``'s case (a :class:`scenes.protocol.scene.ProtocolScene`)."""
    case: Case | None = getattr(scene, "case", None)  # a config check cannot see the scene: say what is wrong
    if case is None:
        raise TaskSetupError("task protocol needs scene type protocol")
    flying = body.dims == 3
    if flying:  # measured on the floor plan (x, y) as a ground body's, flown at the configured altitude
        body = dataclasses.replace(body, family=Family.INDOOR)
    kinds = {"vln": ProtocolVLNTask, "search": ProtocolSearchTask, "tracking": ProtocolTrackingTask}
    task = kinds[case.kind](cfg, scene, body, case)
    if cfg.hold_altitude and not flying:
        raise TaskSetupError("task.hold_altitude: only a flying body holds an altitude")
    if flying:
        task.start = Pose(task.start.x, task.start.y, cfg.altitude, task.start.yaw)
    task.hold_altitude = cfg.altitude if cfg.hold_altitude else None  # read by the episode runner
    return task


def _start(case: Case) -> Pose:
    x, y, yaw = case.start
    return Pose(float(x), float(y), 0.0, float(yaw))


class ProtocolVLNTask(GoalTask):
    """Follow the case's route past its landmark; success with the stop plan next to its goal object.

    Attributes:
        route: the reference route ``(K, 2)`` [m]. target / via: the goal object and the landmark.
    """

    def __init__(self, cfg: ProtocolTaskConfig, scene, body: BodySpec, case: Case) -> None:
        super().__init__(cfg.success_radius, cfg.require_stop)
        self.target, self.via = scene.objects[case.target], scene.objects[case.via]
        goal = object_goal_oracle(scene, [self.target], body.radius, cfg.success_radius)
        if not goal.reachable:
            raise TaskSetupError(f"case {case.id}: the {self.target.label} is not reachable")
        grid, clearance = scene.occupancy, scene.clearance_map
        free, cost = clearance > body.radius, wall_cost(clearance, body.radius)
        points = [np.asarray(p, dtype=float) for p in case.route]
        legs = [leg(grid, free, cost, a, b) for a, b in itertools.pairwise(points)]
        if any(lg is None for lg in legs):
            raise TaskSetupError(f"case {case.id}: the route is blocked for a body of radius {body.radius:.2f} m")
        self.route = join(legs)
        self._oracle = RouteOracle(self.route, goal)  # type: ignore[assignment]
        self.start = _start(case)
        self.instruction = case.instruction

    def reference_path(self) -> np.ndarray:
        """The case's route ``(K, 2)`` [m] (nDTW's reference)."""
        return self.route

    def goal_points(self) -> np.ndarray:
        return np.array([self.target.position[:2]], dtype=float)


class ProtocolSearchTask(ObjectSearchTask):
    """Object search for the case's target from the case's start."""

    def __init__(self, cfg: ProtocolTaskConfig, scene, body: BodySpec, case: Case) -> None:
        self.case = case
        target = scene.objects[case.target]
        search = ObjectSearchTaskConfig(
            target=target.label,
            success_radius=cfg.success_radius,
            min_distance=0.0,
            view_range=cfg.view_range,
            hidden_start=False,
            require_stop=cfg.require_stop,
        )
        super().__init__(search, scene, body, np.random.default_rng(case.seed))
        self.instruction = case.instruction

    def _hidden_start(self, scene, radius: float, rng: np.random.Generator) -> Pose:
        """The case's start (the generator drew it out of sight of the target)."""
        start = _start(self.case)
        if not math.isfinite(self._goal.distance(start.xy)):
            raise TaskSetupError(f"case {self.case.id}: the {self.phrase} is not reachable from the start")
        return start


class ProtocolTrackingTask(TrackingTask):
    """Follow the case's person among its distractors; everyone walks between the case's points."""

    def __init__(self, cfg: ProtocolTaskConfig, scene, body: BodySpec, case: Case) -> None:
        assert case.person is not None  # a tracking case has one (scenes.protocol.cases)
        track = TrackingTaskConfig(
            shirt=case.person.shirt,
            distractors=len(case.distractors),
            band=cfg.band,
            follow_distance=cfg.follow_distance,
            view_range=cfg.view_range,
        )
        self._common(track, scene, body)
        self.shirt = case.person.shirt
        goals = [np.array([p], dtype=float) for p in case.walk_points]  # one group per point: leg to leg
        rng = np.random.default_rng(case.seed)

        def walker(person: Person):
            child = np.random.default_rng(rng.integers(2**63))
            w = self._walker(goals, child, person.speed, person.start, person.heading)
            if not w.plan():
                raise TaskSetupError(f"case {case.id}: a person at {person.start} has nowhere to walk")
            return w

        self.start = _start(case)
        self.target = walker(case.person)
        self.distractors = [walker(d) for d in case.distractors]
        self._add_people([d.shirt for d in case.distractors])
        self.instruction = case.instruction
