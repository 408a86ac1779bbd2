"""Test-case files of the real-world protocol: what every case records, and reading them (pure python + yaml).

A case file (``experiments/protocol/cases/<kind>.yaml``) holds one kind of case (``vln``, ``search`` or
``tracking``) in a walled ``room`` of 5 x 5 m (the paper's test space), centred on the world origin. Each case
records every position the episode depends on: the furniture (category, colour, footprint centre, yaw, half
extents), the robot's start pose, and per kind the target object, the route's waypoints (VLN: start, past the
landmark, next to the goal) or the people (tracking: the target's and each distractor's start, heading, shirt
and walking speed, and the points everyone walks between). The instruction is stored as text. Nothing is drawn
at run time except the walkers' choice among those points, from the case's own ``seed``.
"""

from __future__ import annotations

import hashlib
from functools import lru_cache
from pathlib import Path
from typing import Annotated, Literal

from pydantic import Field, model_validator

from lab.config.fields import Seed, bounded
from lab.config.strict import Strict
from scenes.indoor.furniture import CATALOGUE, PALETTE

Kind = Literal["vln", "search", "tracking"]
KINDS: tuple[Kind, ...] = ("vln", "search", "tracking")
# Where the shipped case files live: `cases: vln` names experiments/protocol/cases/vln.yaml of this checkout.
SHIPPED_DIR = Path(__file__).resolve().parents[2] / "experiments" / "protocol" / "cases"
Coord = Annotated[float, Field(ge=-50.0, le=50.0)]
Angle = Annotated[float, Field(ge=-7.0, le=7.0)]  # [rad]
Category = Literal[tuple(sorted(CATALOGUE))]  # type: ignore[valid-type]
Colour = Literal[tuple(sorted(PALETTE))]  # type: ignore[valid-type]


class Obstacle(Strict):
    """A piece of furniture: category, colour, footprint centre ``(x, y)`` [m], yaw [rad] (its front faces the
    yaw direction) and bounding-box half extents ``(hx, hy, hz)`` [m]."""

    category: Category
    color: Colour
    centre: tuple[Coord, Coord]
    yaw: Angle = 0.0
    half: tuple[bounded(0.05, 2.0), bounded(0.05, 2.0), bounded(0.05, 2.0)]

    @property
    def label(self) -> str:
        return f"{self.color} {self.category}"


class Person(Strict):
    """A person: start ``(x, y)`` [m], heading [rad], shirt colour and walking speed [m/s]."""

    start: tuple[Coord, Coord]
    heading: Angle = 0.0
    shirt: Colour
    speed: bounded(0.05, 2.5) = 0.45


class Case(Strict):
    """One reproducible test case (module docstring). ``target`` and ``via`` index ``obstacles``."""

    id: str = Field(..., pattern=r"^[a-z]+-([0-9]{3}|s[0-9]+-[0-9]{4,})$")  # test: vln-007; training: vln-s31000-0007
    kind: Kind
    seed: Seed = 0
    instruction: str = Field(..., min_length=1, max_length=300)
    start: tuple[Coord, Coord, Angle]  # robot x, y [m], yaw [rad]
    obstacles: list[Obstacle] = Field(..., min_length=1, max_length=12)
    target: int | None = Field(None, ge=0, description="vln / search: the goal object")
    via: int | None = Field(None, ge=0, description="vln: the landmark the route passes")
    route: list[tuple[Coord, Coord]] = Field(default_factory=list, description="vln: waypoints, start to goal")
    person: Person | None = Field(None, description="tracking: the person to follow")
    distractors: list[Person] = Field(default_factory=list, max_length=6)
    walk_points: list[tuple[Coord, Coord]] = Field(default_factory=list, description="tracking: where people walk")

    @model_validator(mode="after")
    def _fields_of_kind(self) -> Case:
        n = len(self.obstacles)
        for name in ("target", "via"):
            value = getattr(self, name)
            if value is not None and value >= n:
                raise ValueError(f"{name} {value} names no obstacle (the case has {n})")
        if self.kind in ("vln", "search") and self.target is None:
            raise ValueError(f"a {self.kind} case needs a target")
        if self.kind == "vln" and (self.via is None or len(self.route) < 3):
            raise ValueError("a vln case needs via and a route of 3 or more waypoints")
        if self.kind == "tracking" and (self.person is None or len(self.walk_points) < 2):
            raise ValueError("a tracking case needs a person and 2 or more walk_points")
        return self


class CaseFile(Strict):
    """A file of cases of one kind in one room."""

    kind: Kind
    room: tuple[bounded(3.0, 20.0), bounded(3.0, 20.0)] = (5.0, 5.0)
    cases: list[Case] = Field(..., min_length=1, max_length=1000)

    @model_validator(mode="after")
    def _one_kind(self) -> CaseFile:
        other = next((c.id for c in self.cases if c.kind != self.kind), None)
        if other is not None:
            raise ValueError(f"case {other} is not a {self.kind} case")
        ids = [c.id for c in self.cases]
        if len(set(ids)) != len(ids):
            raise ValueError("case ids must be unique")
        return self


def case_path(name: str) -> Path:
    """A shipped case set's name (``vln``, ``search``, ``tracking``) -> its file; any other value is a path."""
    return SHIPPED_DIR / f"{name}.yaml" if name in KINDS else Path(name)


def load_cases(name: str) -> CaseFile:
    """Read and validate a case file (a shipped name or a path); cached by path and content."""
    path = case_path(name)
    data = path.read_bytes()
    return _parse(str(path), hashlib.sha256(data).hexdigest())


@lru_cache(maxsize=16)
def _parse(path: str, digest: str) -> CaseFile:
    from lab.config.loader import ConfigError, load_yaml_model

    try:
        return load_yaml_model(path, CaseFile, "protocol cases")
    except ConfigError as exc:
        raise ConfigError(f"{Path(path).name}: {exc}") from None


def cases_fingerprint(name: str) -> str | None:
    """A short content hash of a case file (results key on it: edited cases are a new experiment)."""
    path = case_path(name)
    if not path.is_file():
        return None
    return hashlib.sha256(path.read_bytes()).hexdigest()[:16]
