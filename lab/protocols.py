"""The component protocols: Scene, Embodiment, Controller, Policy, Task, and the Oracle an expert plans on.

A protocol is the whole contract: every method the runner calls is declared here. Optional methods have
no-op defaults, which a component gets by subclassing its protocol (``class WheeledRobot(Embodiment)``), so the
loop calls them unconditionally and never probes with ``hasattr``. Like :mod:`lab.types`, this module depends
on nothing of ours but the types, so scenes, robots and controllers may import it without depending on each
other.
"""

from __future__ import annotations

from typing import Any, ClassVar, Protocol, runtime_checkable

import numpy as np

from lab.types import (
    Command,
    Family,
    Frame,
    Limits,
    Observation,
    OccupancyGrid,
    Outcome,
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


class RoadDriver(Protocol):
    """What drives a driving scene's ego vehicle (the car body): the scene's ``attach_driver(driver)`` hands it
    the ego, and from then on the driver steps the world (``scene.drive``) at the scene's control rate."""

    judges_road: bool  # leaving the lanes is the body's failure

    def step(self, acceleration: float, steering: float, dt: float) -> None:
        """One control step with these commands [m/s^2, rad] over ``dt`` [s]."""
        ...

    def sync(self) -> None:
        """Bring the ego's mirror up to date after a step."""
        ...


@runtime_checkable
class Embodiment(Protocol):
    """A body: its dynamics backend, its limits, and its cameras."""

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

    def failure(self) -> tuple[Outcome, str] | None:
        """The body's own verdict after a control step, e.g. ``(Outcome.CRASHED, "tilt 85 deg")``; None: fine."""
        return None

    def scale_mass(self, scale: float) -> None:
        """Make the true mass and inertia ``scale`` times the nominal ones the planner and controller assume
        (``perturb.mass_scale``); called before :meth:`reset`.

        Raises:
            ValueError: for a body without a mass to scale (the default).
        """
        raise ValueError(f"perturb.mass_scale: {type(self).__name__} has no mass to scale")


@runtime_checkable
class Controller(Protocol):
    """A tracking controller: a timed reference sample in, a body command out, at ``rate_hz``."""

    rate_hz: float

    def reset(self) -> None: ...

    def command(self, state: RobotState, reference: ReferenceSample) -> Command: ...

    def bind(self, robot: Any) -> None:
        """Once, before the episode: read the body's model parameters (mass, inertia, rotor limits)."""
        return None

    def set_reference(self, reference: Any) -> None:
        """After each new :class:`lab.timing.TimedReference`, for controllers that plan over the whole reference
        (time-varying LQR, the car's trackers)."""
        return None


@runtime_checkable
class Oracle(Protocol):
    """Privileged shortest-path knowledge of an episode's goal, for experts and metrics."""

    def distance(self, xy: np.ndarray) -> float:
        """Geodesic distance [m] from ``xy`` to the goal region (inf when unreachable)."""
        ...

    def at_goal(self, xy: np.ndarray) -> bool:
        """True where an expert should stop."""
        ...

    def path(self, xy: np.ndarray) -> np.ndarray:
        """Shortest path ``(K, 2)`` [m] from ``xy`` into the goal region."""
        ...

    def shortest_path(self, xy: np.ndarray) -> np.ndarray:
        """The path the metrics compare against (SPL, nDTW, plots) from ``xy``."""
        ...

    def shortest_path_length(self, xy: np.ndarray) -> float:
        """Length [m] of :meth:`shortest_path`."""
        ...

    def aim(self, stop_margin: float) -> None:
        """Make ``at_goal`` and ``path`` lead ``stop_margin`` [m] inside the success radius (the expert's);
        success and ``distance`` do not change.

        Raises:
            ValueError: for an oracle that sets its own stop (the default: following, driving, routes).
        """
        raise ValueError(f"stop_margin: this task's oracle ({type(self).__name__}) sets its own stop")

    def expert_waypoints(self, t: float) -> np.ndarray | None:
        """World-frame waypoints ``(8, 4)`` of an oracle that plans itself at time ``t`` [s] (driving: IDM +
        MOBIL); None (the default): the expert follows :meth:`path`."""
        return None

    def distance_field(self) -> np.ndarray | None:
        """The 2-D geodesic distance field [m] over the occupancy grid, for plots; None where there is none."""
        return None


@runtime_checkable
class Policy(Protocol):
    """Sees observations, returns 8 waypoints in the body frame. Stateful over an episode."""

    # True when ``act`` reads only its observation (a remote call): async execution may run it in a worker thread
    concurrent: ClassVar[bool] = False

    def reset(self, instruction: str, rig: Rig, oracle: Oracle | None = None) -> None: ...

    def act(self, observation: Observation) -> Waypoints: ...

    def episode_stats(self) -> dict[str, float]:
        """Figures of the policy itself over the episode (requests, latency), joining its metrics."""
        return {}

    def close(self) -> None:
        """Release what the policy holds (a server session, a local server); called once after the episode."""
        return None


@runtime_checkable
class Task(Protocol):
    """Start, goal, instruction and success rule of an episode.

    ``where(pose)`` is the part of a pose the task measures (``(x, y)``; ``(x, y, z)`` for a flying body, ``dims``
    values); ``in_goal`` and ``distance_to_goal`` take such points.
    """

    instruction: str
    start: Pose
    success_radius: float  # [m]
    require_stop: bool  # success needs the policy's stop plan inside the goal region
    dims: int  # 2 or 3
    min_distance_seen: float  # [m] closest approach so far (oracle success)

    def oracle(self) -> Oracle:
        """Shortest-path oracle to this task's goal region."""
        ...

    def where(self, pose: Pose) -> np.ndarray:
        """The measured part of ``pose``."""
        ...

    def distance_to_goal(self, xy: np.ndarray) -> float:
        """Geodesic distance [m] to the goal region."""
        ...

    def in_goal(self, xy: np.ndarray) -> bool:
        """True inside the goal region."""
        ...

    def goal_points(self) -> np.ndarray:
        """Points ``(K, 2)`` [m] marking the goal, for plots."""
        ...

    def update(self, state: RobotState) -> None:
        """Per control step, with the true state (closest approach, per-step records)."""
        return None

    def verdict(self, state: RobotState, event: str) -> tuple[Outcome, str] | None:
        """How the episode ends at ``event``: ``"stop"`` (the policy sent the stop plan) or ``"time_up"``
        (``runner.max_time_s`` ran out).

        Default: on a stop, success inside the goal region, else stopped outside; at time up, None (the runner's
        timeout). A task returning None on a stop lets the episode go on, the body braking and holding (a
        follower waiting for its target); at time up it may call the end a success (following to the end).
        """
        if event != "stop":
            return None
        if self.in_goal(self.where(state.pose)):
            return Outcome.SUCCESS, "stop plan inside the goal"
        return Outcome.STOPPED_OUTSIDE, "stop plan outside the goal"

    def reference_path(self) -> np.ndarray | None:
        """The path ``(K, dims)`` [m] nDTW compares the executed path against (a VLN instruction's route);
        None: the oracle's shortest path from the start."""
        return None

    def episode_metrics(
        self, t: np.ndarray, executed: np.ndarray, plans: list[np.ndarray], plan_t: list[float]
    ) -> dict[str, float]:
        """Task figures beyond reaching a goal (tracking ratios, driving scores), after the episode: the body's
        clock ``t`` (K,) [s], executed poses (K, 4) ``(x, y, z, yaw)``, every plan's world-frame waypoints (8, 4)
        and each plan's observation time [s]."""
        return {}
