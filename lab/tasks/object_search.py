"""Object search with open vocabulary (HM3D-OVON style): "find the large blue couch", out of sight at the start.

The target is named by attributes and any of several words for its category (:mod:`lab.tasks.vocabulary`), and
every object the phrase names is a goal. The start is drawn where no goal object is in view, so the agent must
explore. Success (OVON, Habitat ObjectNav) is the stop plan within ``success_radius`` (1 m) of a goal object's
footprint, geodesically, with that object in the body's camera view. The expert explores frontiers until a
goal object has been seen, then goes to it (:class:`lab.tasks.exploration.SearchOracle`).
"""

from __future__ import annotations

import math

import numpy as np

from lab.tasks.base import BodySpec, GoalTask, TaskSetupError
from lab.tasks.config import ObjectSearchTaskConfig
from lab.tasks.exploration import SearchOracle
from lab.tasks.targets import object_goal_oracle
from lab.tasks.vocabulary import SIZE_WORDS, object_phrase, resolve
from lab.types import Outcome, Pose, RobotState

TEMPLATES = (
    "find {a} {obj}",
    "search for {a} {obj}",
    "look for {a} {obj}",
    "go to {a} {obj}",
    "locate {a} {obj} and stop next to it",
    "there is {a} {obj} somewhere; find it",
    "find {a} {obj} and wait next to it",
)
START_TRIES = 200
START_CLEARANCE = 0.05  # [m] beyond the body radius at the start (more would shut 1 m doors to a 0.45 m body)
MAX_TARGETS = 8  # random objects tried before the episode is a setup failure


class ObjectSearchTask(GoalTask):
    """Find an object named in open vocabulary; success with the stop plan next to it and it in view.

    Attributes:
        phrase: how the instruction names the target ("big grey bookcase").
        targets: every object the phrase names (any of them is a goal).
    """

    def __init__(self, cfg: ObjectSearchTaskConfig, scene, body: BodySpec, rng: np.random.Generator) -> None:
        super().__init__(cfg.success_radius, cfg.require_stop)
        if body.dims != 2:
            raise TaskSetupError("object_search is for ground bodies")
        self.cfg = cfg
        objects = tuple(scene.objects)
        if cfg.target is not None:
            targets = resolve(cfg.target, objects)
            if not targets:
                raise TaskSetupError(f"no '{cfg.target}' in scene {scene.seed}")
            self._setup(scene, body, cfg.target, targets, rng)
        else:
            if not objects:
                raise TaskSetupError(f"scene {scene.seed} has no objects")
            # A random target: objects in random order until one can be searched for (some pieces are
            # reachable only from a pocket of the floor, or cannot be hidden from every start).
            for k in rng.permutation(len(objects))[:MAX_TARGETS]:
                obj = objects[int(k)]
                phrase = object_phrase(obj, objects, rng, color=bool(rng.random() < cfg.color_probability))
                try:
                    self._setup(scene, body, phrase, resolve(phrase, objects), rng)
                    break
                except TaskSetupError:
                    continue
            else:
                raise TaskSetupError(f"no object of scene {scene.seed} can be searched for")
        self.search.follow(self.start, 0.0)
        phrase, targets = self.phrase, self.targets
        # "the" for one object ("the large grey bookcase"), "a" where several fit ("a plant").
        unique = len(targets) == 1 or any(phrase.startswith(w) for words in SIZE_WORDS.values() for w in words)
        text = TEMPLATES[int(rng.integers(len(TEMPLATES)))]
        self.instruction = text.format(a="the" if unique else _article(phrase), obj=phrase)

    def _setup(self, scene, body: BodySpec, phrase: str, targets: list, rng: np.random.Generator) -> None:
        """Goal oracle, search oracle and start for ``targets``, named ``phrase``."""
        goal = object_goal_oracle(scene, targets, body.radius, self.cfg.success_radius)
        if not goal.reachable:
            raise TaskSetupError(f"'{phrase}' is not reachable in scene {scene.seed}")
        self.phrase, self.targets, self._goal = phrase, targets, goal
        self.search = SearchOracle(scene, body.radius, body.rig, goal, targets, self.cfg.view_range)
        self._oracle = self.search  # type: ignore[assignment]
        self.start = self._hidden_start(scene, body.radius, rng)

    def _hidden_start(self, scene, radius: float, rng: np.random.Generator) -> Pose:
        """A start pose ``min_distance`` or more from every goal object, none of them in view (when asked)."""
        reached = False
        for _ in range(START_TRIES):
            xy = scene.sample_free_point(rng, radius + START_CLEARANCE)
            d = self._goal.distance(xy)
            reached |= math.isfinite(d)
            if not (math.isfinite(d) and d >= self.cfg.min_distance and not self._goal.in_goal(xy)):
                continue
            pose = Pose(float(xy[0]), float(xy[1]), 0.0, float(rng.uniform(-math.pi, math.pi)))
            if not self.cfg.hidden_start or not self.search.in_view(pose):
                return pose
        if not reached:  # reachable only from a pocket of the floor the free-point sampler never draws from
            raise TaskSetupError(f"'{self.phrase}' is not reachable from the open floor of scene {scene.seed}")
        raise TaskSetupError(f"no start {self.cfg.min_distance} m or more out of sight of '{self.phrase}'")

    def update(self, state: RobotState) -> None:
        """Closest approach, and the oracle's view after the body moved, turned, or a while passed."""
        super().update(state)
        self.search.follow(state.pose, state.t)

    def verdict(self, state: RobotState, event: str) -> tuple[Outcome, str] | None:
        """On the stop plan: success within the radius with a goal object in view; time up keeps the timeout."""
        if event != "stop":
            return None
        if not self.in_goal(self.where(state.pose)):
            return (
                Outcome.STOPPED_OUTSIDE,
                f"stopped {self.distance_to_goal(state.pose.xy):.2f} m from the {self.phrase}",
            )
        if not self.search.in_view(state.pose):
            return Outcome.STOPPED_OUTSIDE, f"stopped next to the {self.phrase} without it in view"
        return Outcome.SUCCESS, f"stopped next to the {self.phrase} with it in view"

    def episode_metrics(
        self, t: np.ndarray, executed: np.ndarray, plans: list[np.ndarray], plan_t: list[float] | None = None
    ) -> dict[str, float]:
        """How much of the floor the cameras saw, and whether (and when) a goal object came into view."""
        return {"explored_fraction": self.search.explored_fraction, "goal_seen": float(bool(self.search.seen))}

    def goal_points(self) -> np.ndarray:
        return np.array([o.position[:2] for o in self.targets], dtype=float)


def _article(phrase: str) -> str:
    return "an" if phrase[:1] in "aeiou" else "a"
