"""Request and response schemas of protocol ``navlab.v1`` (pydantic v2; unknown keys are errors).

``POST /v1/act`` carries one observation of one session; the answer is the plan for it. Angles [rad],
times [s], sizes [px]. Waypoints are rows ``(x, y, z, yaw)`` in the body frame at the observation, scaled by
the family's ``alpha_task`` and zero in the columns the family does not use.
"""

from __future__ import annotations

import math
from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, Field

from lab.types import Family

Finite = Annotated[float, Field(allow_inf_nan=False)]
SESSION_ID = r"^[A-Za-z0-9_.:-]{1,128}$"


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid")


class ImageIn(_Strict):
    """One compressed camera image."""

    format: Literal["jpeg", "png"] = "jpeg"
    data: str = Field(min_length=1, description="standard base64 of the JPEG or PNG bytes")


class CameraIn(_Strict):
    """One camera of the rig, in rig order, with its image (intrinsics and extrinsics as :class:`lab.types.Camera`)."""

    phi: Finite = Field(description="azimuth on the body [rad], 0 forward, counter-clockwise positive")
    height: Finite = Field(0.5, description="mount height above the body origin [m]")
    pitch: float = Field(0.0, ge=-math.pi / 2, le=math.pi / 2, description="[rad], negative looks down")
    hfov: float = Field(math.pi / 2, gt=0.0, lt=math.pi, description="horizontal field of view [rad]")
    width: int | None = Field(None, ge=1, description="[px]; when given, must match the image")
    height_px: int | None = Field(None, ge=1, description="[px]; when given, must match the image")
    image: ImageIn


class ActRequest(_Strict):
    """One observation of a session.

    ``reset`` starts the session (again) with this observation as its first step: a new episode, or a client
    whose session the server no longer knows (restart, expiry). ``step`` numbers the observations of a session
    from 0; the server answers a repeated last step from its cache (a retry whose answer was lost) and refuses
    any other out-of-order step, so the history never holds a frame twice. ``seed`` seeds the session's BATS
    draws (Bernoulli mode) and is read on reset only.
    """

    session_id: str = Field(pattern=SESSION_ID)
    step: int | None = Field(None, ge=0, description="index of this observation in the session; null: unchecked")
    reset: bool = False
    seed: int = Field(0, ge=0, le=2**63 - 1)
    t_obs: Finite = Field(description="time of the observation on the robot's clock [s]")
    instruction: str = Field(max_length=4000)
    family: Family = Family.INDOOR
    cameras: list[CameraIn] = Field(min_length=1)


class ActResponse(_Strict):
    """The plan answering one observation."""

    session_id: str
    step: int = Field(description="index of the answered observation in the session")
    t_obs: float = Field(description="the answered observation's time [s], echoed")
    waypoints: list[list[float]] = Field(description="8 rows (x, y, z, yaw) [m, rad], body frame at t_obs")
    valid: list[bool] = Field(description="which of (x, y, z, yaw) the family uses")
    inference_ms: float = Field(description="model time of this step (encode, BATS, LLM, head) [ms]")
    server_ms: float = Field(description="handler time: decode, queueing for the model, inference [ms]")
    history: int = Field(description="history frames the session held before this step")
    tokens: int = Field(description="tokens of this step's sequence")
    session_created: bool = Field(description="this request (re)started the session")
    cached: bool = Field(False, description="a repeated step answered from the cache")


class ErrorOut(_Strict):
    """Every error: one line of text and a stable code."""

    detail: str
    code: str
