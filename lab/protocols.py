"""The component protocols: Scene, Embodiment, Controller, Policy, Task, and the Oracle an expert plans on.

Like :mod:`lab.types`, this module depends on nothing of ours but the types, so scenes, robots and
controllers may import it without depending on each other.
"""

from __future__ import annotations

from typing import Any, Protocol, runtime_checkable

import numpy as np

from lab.types import (
    Command,
    Family,
    Frame,
    Limits,
    Observation,
    OccupancyGrid,
    Pose,
    ReferenceSample,
    Rig,
    RobotState,
    SceneObject,
    Waypoints,
)


@runtime_checkable
class Scene(Protocol):
    """A world built from a seed. Bodies are added to its PyBullet client ``client``."""

    client: int  # PyBullet physics client id
    seed: int
    objects: tuple[SceneObject, ...]
    occupancy: OccupancyGrid
    rooms: tuple[Any, ...]  # room descriptions (name, bounds); empty for scenes without rooms
    height_map: np.ndarray  # [m] top of whatever occupies each occupancy cell (0: open floor)
    ceiling: float  # [m] highest altitude that may be flown

    def render(self, rig: Rig, pose: Pose) -> tuple[Frame, ...]:
        """One RGB-D frame per rig camera, seen from a body at ``pose``."""
        ...

    def clearance(self, xy: np.ndarray) -> np.ndarray:
        """Distance [m] from points ``(..., 2)`` to the nearest obstacle footprint."""
        ...

    def obstacle_height(self, xy: np.ndarray, radius: float) -> float:
        """Highest obstacle top [m] within ``radius`` [m] of ``xy`` (0 over open floor)."""
        ...

    def is_free(self, xy: np.ndarray, radius: float) -> bool:
        """True when a disc of ``radius`` [m] at ``xy`` touches no obstacle and lies inside the scene."""
        ...

    def sample_free_point(self, rng: np.random.Generator, radius: float) -> np.ndarray:
        """A random point ``(2,)`` [m] where a disc of ``radius`` fits."""
        ...

    def find_objects(self, query: str) -> list[SceneObject]:
        """Objects matching a description such as ``"red chair"``."""
        ...

    def in_collision(self, body_id: int) -> bool:
        """True when body ``body_id`` touches anything but the floor."""
        ...

    def step_world(self, t: float) -> None:
        """Advance scene-driven things (moving targets, traffic) to time ``t`` [s]; no-op for static scenes."""
        ...

    def close(self) -> None:
        """Release the physics client."""
        ...


@runtime_checkable
class Embodiment(Protocol):
    """A body: its dynamics backend, its limits, and its cameras.

    Optional hook (the runner calls it when present): ``failure() -> tuple[Outcome, str] | None``, the body's
    own verdict after each control step, e.g. ``(Outcome.CRASHED, "tilt 85 deg")`` for a UAV.
    """

    family: Family
    limits: Limits
    rig: Rig
    radius: float  # [m] radius of a disc covering the footprint (planning clearance)
    body_id: int  # PyBullet id of the body (or its mirror) in the scene
    default_controller: str  # registry key of the controller that drives it by default
    physics_dt: float  # [s] internal integration step

    def reset(self, pose: Pose) -> None:
        """Place the body at rest at ``pose``."""
        ...

    def apply(self, command: Command) -> None:
        """Hold ``command`` until the next call."""
        ...

    def advance(self, dt: float) -> None:
        """Integrate the dynamics by ``dt`` [s] (in substeps of ``physics_dt``)."""
        ...

    def state(self) -> RobotState:
        """The measured state now."""
        ...


@runtime_checkable
class Controller(Protocol):
    """A tracking controller: a timed reference sample in, a body command out, at ``rate_hz``.

    Optional hooks (the runner and ``lab.testing.track`` call them when present): ``bind(robot)`` once, for
    controllers that need the body's model parameters (mass, inertia, rotor limits); ``set_reference(ref)``
    after each new :class:`lab.timing.TimedReference`, for controllers that plan over the whole reference
    (time-varying LQR).
    """

    rate_hz: float

    def reset(self) -> None: ...

    def command(self, state: RobotState, reference: ReferenceSample) -> Command: ...


@runtime_checkable
class Oracle(Protocol):
    """Privileged shortest-path knowledge of an episode's goal, for experts and metrics.

    Optional hook ``aim(stop_margin)``: the expert's ``stop_margin`` [m], how far inside the success radius
    ``at_goal`` and ``path`` lead (goal oracles offer it; success and ``distance`` do not change).
    """

    def distance(self, xy: np.ndarray) -> float:
        """Geodesic distance [m] from ``xy`` to the goal region (inf when unreachable)."""
        ...

    def at_goal(self, xy: np.ndarray) -> bool:
        """True where an expert should stop."""
        ...

    def path(self, xy: np.ndarray) -> np.ndarray:
        """Shortest path ``(K, 2)`` [m] from ``xy`` into the goal region."""
        ...


@runtime_checkable
class Policy(Protocol):
    """Sees observations, returns 8 waypoints in the body frame. Stateful over an episode."""

    def reset(self, instruction: str, rig: Rig, oracle: Oracle | None = None) -> None: ...

    def act(self, observation: Observation) -> Waypoints: ...


@runtime_checkable
class Task(Protocol):
    """Start, goal, instruction and success rule of an episode.

    Optional hook (the runner calls it when present, after the episode):
    ``episode_metrics(t, executed, plans, plan_t) -> dict[str, float]`` with the body's clock ``t`` (K,) [s],
    executed poses ``executed`` (K, 4) ``(x, y, z, yaw)``, every plan's world-frame waypoints (8, 4) and the
    observation time [s] of each plan ``plan_t`` (what open-loop scores compare at); its figures
    join the episode's metrics (what the task measures beyond reaching a goal: tracking ratios, driving
    scores). A task that needs per-step data records it in ``update(state)``.

    Optional hook ``reference_path() -> np.ndarray`` ``(K, dims)`` [m]: the path nDTW compares the executed
    path against (a VLN instruction's route), called after the episode; without it nDTW uses the oracle's
    shortest path from the start.

    Optional hook ``verdict(state, event) -> tuple[Outcome, str] | None``: the task's own judgement of how the
    episode ends, replacing the runner's default rule. ``event`` is ``"stop"`` when the policy sends the stop
    plan (default: success inside the goal region, else stopped outside; returning None lets the episode go on,
    the body braking and holding, e.g. a follower waiting for its target) or ``"time_up"`` when
    ``runner.max_time_s`` ran out (default: timeout, which None keeps; e.g. following the target to the end is
    a success).
    """

    instruction: str
    start: Pose
    success_radius: float  # [m]

    def oracle(self) -> Oracle:
        """Shortest-path oracle to this task's goal region."""
        ...

    def distance_to_goal(self, xy: np.ndarray) -> float:
        """Geodesic distance [m] to the goal region."""
        ...

    def goal_points(self) -> np.ndarray:
        """Points ``(K, 2)`` [m] marking the goal, for plots."""
        ...
