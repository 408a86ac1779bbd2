"""The tasks' config sections, one per ``type``."""

from __future__ import annotations

from typing import Annotated, ClassVar, Literal

from pydantic import Field, model_validator

from lab.config.fields import NonNegFloat, PositiveFloat, bounded
from lab.config.strict import Section


class PointGoalTaskConfig(Section):
    """Reach a point (``lab.tasks.point_goal``)."""

    # the scene and robot types it runs with (the first of each: its conformance test's)
    scenes: ClassVar[tuple[str, ...]] = ("indoor", "empty", "outdoor")
    bodies: ClassVar[tuple[str, ...]] = ("wheeled", "quadruped", "uav")

    type: Literal["point_goal"] = "point_goal"
    success_radius: bounded(0.0, 50.0, open_lo=True) = Field(1.0, description="distance to the goal point [m]")
    min_distance: bounded(0.0, 1000.0) = Field(3.0, description="minimum geodesic start-goal distance [m]")
    max_distance: bounded(0.0, 1000.0, open_lo=True) = Field(
        30.0, description="maximum geodesic start-goal distance [m]"
    )
    require_stop: bool = Field(True, description="success needs the policy's stop plan inside the radius")
    altitude: tuple[bounded(0.0, 200.0), bounded(0.0, 200.0)] | None = Field(
        None, description="flying bodies: start and goal altitude band [m]; null: 1 m to min(ceiling - 0.6, 10) m"
    )

    @model_validator(mode="after")
    def _distances(self) -> PointGoalTaskConfig:
        if self.max_distance <= self.min_distance:
            raise ValueError(f"max_distance must exceed min_distance ({self.min_distance})")
        if self.altitude is not None and self.altitude[1] < self.altitude[0]:
            raise ValueError(f"altitude: max {self.altitude[1]} is below min {self.altitude[0]}")
        return self


class ObjectGoalTaskConfig(Section):
    """Go to a named object, e.g. "go to the red chair" (``lab.tasks.object_goal``)."""

    scenes: ClassVar[tuple[str, ...]] = ("indoor",)
    bodies: ClassVar[tuple[str, ...]] = ("wheeled", "quadruped")

    type: Literal["object_goal"] = "object_goal"
    target: str | None = Field(None, description='e.g. "red chair" or "chair"; null: a random object')
    success_radius: bounded(0.0, 10.0, open_lo=True) = Field(1.0, description="distance to the object's footprint [m]")
    min_distance: bounded(0.0, 100.0) = Field(2.0, description="minimum geodesic start-goal distance [m]")
    require_stop: bool = True
    expert_view: Literal["map", "cameras"] = Field(
        "map",
        description='what the expert knows: "map" (where the object is, from the start) or "cameras" (ground '
        "bodies: it explores frontiers until a camera sees the object, then goes to it; demonstrations a "
        "policy that sees only its frames can imitate)",
    )
    view_range: float = Field(6.0, gt=0.5, le=30.0, description='"cameras": farthest the object counts as seen [m]')
    search: Literal["look_around", "frontier"] = Field(
        "look_around",
        description='"cameras": "look_around" first turns left on the spot for a full circle (a rule a policy can '
        'learn from its current frame), then explores frontiers if it saw nothing; "frontier": frontiers at once',
    )


class DrivingTaskConfig(Section):
    """Drive a highway-env scenario for its duration without collision or leaving the road (``lab.tasks.driving``).

    Success is the scene's ``duration`` driven without either; the episode record adds open-loop L2 and
    collision rates of the plans against the expert, and a PDM-style closed-loop score (``lab.metrics.driving``).
    """

    scenes: ClassVar[tuple[str, ...]] = ("driving",)
    bodies: ClassVar[tuple[str, ...]] = ("car",)

    type: Literal["driving"] = "driving"
    progress_window: PositiveFloat = Field(4.0, le=4.0, description="window of the ego-progress ratio [s]")
    comfort_warmup: NonNegFloat = Field(
        2.0, le=10.0, description="first seconds left out of comfort (highway-env's start state settling) [s]"
    )


class VLNTaskConfig(Section):
    """Follow a route instruction through the apartment, R2R / VLN-CE style (``lab.tasks.vln``)."""

    scenes: ClassVar[tuple[str, ...]] = ("indoor",)
    bodies: ClassVar[tuple[str, ...]] = ("wheeled", "quadruped")

    type: Literal["vln"] = "vln"
    success_radius: bounded(0.0, 20.0, open_lo=True) = Field(
        3.0, description="geodesic distance to the route's end [m] (VLN-CE: 3)"
    )
    min_length: bounded(0.0, 200.0, open_lo=True) = Field(5.0, description="shortest route [m]")
    max_length: bounded(0.0, 200.0, open_lo=True) = Field(20.0, description="longest route [m]")
    rooms: tuple[Annotated[int, Field(ge=2, le=8)], Annotated[int, Field(ge=2, le=8)]] = Field(
        (2, 4), description="rooms a route runs through: min, max"
    )
    landmark_probability: float = Field(0.7, ge=0, le=1, description="chance a room passed adds a landmark")
    require_stop: bool = True

    @model_validator(mode="after")
    def _ranges(self) -> VLNTaskConfig:
        if self.max_length <= self.min_length:
            raise ValueError(f"max_length must exceed min_length ({self.min_length})")
        if self.rooms[1] < self.rooms[0]:
            raise ValueError(f"rooms: max {self.rooms[1]} is below min {self.rooms[0]}")
        return self


class ObjectSearchTaskConfig(Section):
    """Find an object named in open vocabulary, out of sight at the start (``lab.tasks.object_search``)."""

    scenes: ClassVar[tuple[str, ...]] = ("indoor",)
    bodies: ClassVar[tuple[str, ...]] = ("wheeled", "quadruped")

    type: Literal["object_search"] = "object_search"
    target: str | None = Field(None, description='e.g. "blue couch", "large bookcase"; null: a random object')
    success_radius: bounded(0.0, 10.0, open_lo=True) = Field(1.0, description="distance to the object's footprint [m]")
    min_distance: bounded(0.0, 100.0) = Field(3.0, description="minimum geodesic start-goal distance [m]")
    view_range: float = Field(5.0, gt=0.5, le=30.0, description="farthest an object counts as seen [m]")
    hidden_start: bool = Field(True, description="no matching object in view from the start")
    color_probability: float = Field(0.8, ge=0, le=1, description="chance a random target is named with colour")
    require_stop: bool = True


class TrackingTaskConfig(Section):
    """Follow a walking person, among look-alike distractors (``lab.tasks.tracking``)."""

    scenes: ClassVar[tuple[str, ...]] = ("indoor",)
    bodies: ClassVar[tuple[str, ...]] = ("wheeled", "quadruped")

    type: Literal["tracking"] = "tracking"
    shirt: str | None = Field(None, description='the target\'s shirt colour, e.g. "blue"; null: random')
    distractors: int = Field(2, ge=0, le=6, description="other people walking about")
    hard: bool = Field(False, description="distractors wear the target's shirt colour")
    speed: tuple[bounded(0.05, 2.5), bounded(0.05, 2.5)] = Field(
        (0.4, 0.5), description="walking speed range [m/s] (a slow walk about a flat; a 0.7 m/s base needs margin)"
    )
    band: tuple[bounded(0.0, 20.0), bounded(0.0, 20.0, open_lo=True)] = Field(
        (1.0, 3.0), description="following distance band [m]"
    )
    follow_distance: bounded(0.0, 20.0, open_lo=True) = Field(
        1.3, description="distance the expert keeps behind the target [m]"
    )
    view_range: float = Field(6.0, gt=0.5, le=30.0, description="farthest the target counts as in view [m]")

    @model_validator(mode="after")
    def _bands(self) -> TrackingTaskConfig:
        if self.band[1] <= self.band[0]:
            raise ValueError(f"band: max {self.band[1]} must exceed min {self.band[0]}")
        if self.speed[1] < self.speed[0]:
            raise ValueError(f"speed: max {self.speed[1]} is below min {self.speed[0]}")
        if not self.band[0] <= self.follow_distance <= self.band[1]:
            raise ValueError(f"follow_distance must lie in the band {self.band}")
        return self


class UavVlnTaskConfig(Section):
    """Fly to a landmark of the city named in an instruction and land on it (``lab.tasks.uav_vln``)."""

    scenes: ClassVar[tuple[str, ...]] = ("outdoor",)
    bodies: ClassVar[tuple[str, ...]] = ("uav",)

    type: Literal["uav_vln"] = "uav_vln"
    target: str | None = Field(None, description='e.g. "red tower"; null: a random landmark')
    success_radius: bounded(0.0, 50.0, open_lo=True) = Field(
        5.0, description="3-D geodesic distance to the landing point [m]"
    )
    min_distance: bounded(0.0, 1000.0) = Field(20.0, description="minimum geodesic start-goal distance [m]")
    max_distance: bounded(0.0, 1000.0, open_lo=True) = Field(
        150.0, description="maximum geodesic start-goal distance [m]"
    )
    altitude: tuple[bounded(0.0, 200.0), bounded(0.0, 200.0)] = Field((2.0, 8.0), description="start altitude band [m]")
    hover: float = Field(2.5, gt=0.5, le=10.0, description="landing point above the landmark's top [m]")
    landmark_probability: float = Field(0.5, ge=0, le=1, description="chance the route passes another landmark")
    require_stop: bool = True

    @model_validator(mode="after")
    def _distances(self) -> UavVlnTaskConfig:
        if self.max_distance <= self.min_distance:
            raise ValueError(f"max_distance must exceed min_distance ({self.min_distance})")
        if self.altitude[1] < self.altitude[0]:
            raise ValueError(f"altitude: max {self.altitude[1]} is below min {self.altitude[0]}")
        return self


class ProtocolTaskConfig(Section):
    """The task a protocol case records (``lab.tasks.protocol``): VLN, object search or person tracking, with the
    case's start, targets, people and instruction (the scene must be ``type: protocol``)."""

    scenes: ClassVar[tuple[str, ...]] = ("protocol",)
    bodies: ClassVar[tuple[str, ...]] = ("wheeled", "quadruped", "uav")

    type: Literal["protocol"] = "protocol"
    success_radius: bounded(0.0, 5.0, open_lo=True) = Field(
        1.0, description="vln / search: distance to the goal object's footprint [m]"
    )
    view_range: float = Field(5.0, gt=0.5, le=30.0, description="search / tracking: farthest in view [m]")
    band: tuple[bounded(0.0, 20.0), bounded(0.0, 20.0, open_lo=True)] = Field(
        (1.0, 3.0), description="tracking: following distance band [m]"
    )
    follow_distance: bounded(0.0, 20.0, open_lo=True) = Field(
        1.3, description="tracking: distance the expert keeps behind the person [m]"
    )
    require_stop: bool = Field(True, description="vln / search: success needs the stop plan in the goal region")
    altitude: bounded(0.3, 2.2) = Field(
        1.2, description="flying bodies: the altitude they start and fly at [m]; goals are measured in (x, y)"
    )
    hold_altitude: bool = Field(
        False,
        description="flying bodies: every plan is flown at `altitude` (its heights replaced, as in a drone's "
        "altitude-hold mode; lab.policies.altitude_hold); the policy's x, y and yaw are flown as planned",
    )

    @model_validator(mode="after")
    def _band(self) -> ProtocolTaskConfig:
        if self.band[1] <= self.band[0]:
            raise ValueError(f"band: max {self.band[1]} must exceed min {self.band[0]}")
        if not self.band[0] <= self.follow_distance <= self.band[1]:
            raise ValueError(f"follow_distance must lie in the band {self.band}")
        return self
