"""Instruction relabelling: the same walk, labelled for another object (counterfactual demonstrations).

In a one-room studio a policy can imitate the camera-view expert without reading the instruction at all: turn
left, then drive to the first large object that comes into view, and it is right whenever that object is the
one named. A copy of the episode under another object's instruction, whose every step is labelled by an
expert searching for *that* object along the same frames, gives the same frame two labels that differ only by
the instruction: the shortcut then costs loss, reading the colour and category does not.

A :class:`CounterfactualLabeler` holds its own :class:`lab.tasks.exploration.SearchOracle` for the other
object, fed the body's poses as the episode runs (what has been seen of *that* object along this trajectory),
and a copy of the episode's expert policy that plans from it. Its plans are labels only; the body executes
the episode's own plans.
"""

from __future__ import annotations

import copy
from typing import Any

import numpy as np

from lab.types import Observation, Waypoints


class CounterfactualLabeler:
    """The camera-view expert's plans for ``label`` along an episode driven for another object.

    Args:
        scene: the episode's scene.
        search: the episode's own search oracle (its body radius, rig, view range and search mode are reused).
        expert: the episode's expert policy (copied; the copy plans from this labeller's oracle).
        label: the other object's label, e.g. "blue lamp".
        start: the body's start pose (what the cameras see first).
        rig: the body's cameras.
    """

    def __init__(self, scene: Any, search: Any, expert: Any, label: str, start: Any, rig: Any) -> None:
        from lab.tasks.exploration import SearchOracle
        from lab.tasks.targets import object_goal_oracle

        objects = list(scene.find_objects(label))
        if not objects:
            raise ValueError(f"counterfactual: no '{label}' in the scene")
        goal = object_goal_oracle(scene, objects, search.radius, search.success_radius)
        self.search = SearchOracle(
            scene, search.radius, search.rig, goal, objects, search.view_range, look_around=search.look_around
        )
        self.instruction = f"go to the {label}"
        self.expert = copy.copy(expert)
        self.expert.reset(self.instruction, rig, self.search)
        self.search.follow(start, 0.0)
        self.plans: list[Waypoints] = []

    def label(self, observation: Observation) -> Waypoints:
        """The plan [body frame] the expert would send at ``observation`` if the instruction named this object."""
        self.search.follow(observation.pose, float(observation.t))
        plan = self.expert.act(observation)
        self.plans.append(plan)
        return plan


def other_labels(scene: Any, label: str, n: int, rng: np.random.Generator) -> list[str]:
    """Up to ``n`` distinct object labels of ``scene`` other than ``label`` (and not sharing its objects)."""
    mine = {id(o) for o in scene.find_objects(label)}
    options = sorted({o.label for o in scene.objects if id(o) not in mine and o.label != label})
    if not options or n <= 0:
        return []
    pick = rng.permutation(len(options))[:n]
    return [options[int(i)] for i in sorted(pick)]
