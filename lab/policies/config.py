"""The policies' config sections (``expert``, ``constant_velocity``, ``random``, ``remote``, ``replay``)."""

from __future__ import annotations

from pathlib import Path
from typing import Literal

from pydantic import Field, field_validator

from lab.config.fields import NonNegFloat, PositiveFloat, bounded
from lab.config.strict import Section
from lab.navfom.policy_config import NavFoMPolicyConfig


class ExpertPolicyConfig(Section):
    """Shortest path on the occupancy grid with clearance (``lab.policies.expert``)."""

    type: Literal["expert"] = "expert"
    spacing: bounded(0.0, 20.0, open_lo=True) | None = Field(
        None, description="waypoint spacing [m]; null: the family's"
    )
    turn_in_place_deg: float = Field(60.0, gt=0, le=180, description="turn on the spot above this error")
    stop_margin: bounded(0.0, 25.0) | None = Field(
        None,
        description="stop this far inside the success radius [m], at most half of it; null: the task's (0.3 m "
        "for point and object goals)",
    )


class ConstantVelocityPolicyConfig(Section):
    """Keeps going straight ahead at a constant speed (``lab.policies.constant_velocity``)."""

    type: Literal["constant_velocity"] = "constant_velocity"
    spacing: bounded(0.0, 20.0, open_lo=True) | None = Field(
        None, description="waypoint spacing [m]; null: the family's"
    )
    yaw_step_deg: float = Field(0.0, ge=-45, le=45, description="yaw change per waypoint")


class RandomPolicyConfig(Section):
    """Uniform random normalised waypoints times the family scale (``lab.policies.random``)."""

    type: Literal["random"] = "random"
    forward_only: bool = True


class RemotePolicyConfig(Section):
    """A NavFoM policy server (``navlab serve``) over HTTP, as the paper deploys NavFoM (``lab.policies.remote``).

    Each episode is one server-side session (history and BATS live there). Frames travel as JPEG (the paper's
    "compressed observations") or lossless PNG. Without ``url`` the policy serves ``local`` on loopback in
    this process, so the whole HTTP path runs on one machine.
    """

    type: Literal["remote"] = "remote"
    url: str | None = Field(None, description="server base URL, e.g. http://gpu-box:8000; null: serve `local`")
    token_env: str = Field("NAVLAB_TOKEN", min_length=1, description="environment variable holding the bearer token")
    token_file: str | None = Field(None, description="file holding the bearer token (wins over token_env)")
    timeout_s: PositiveFloat = Field(10.0, le=600, description="per attempt: connect and read [s]")
    retries: int = Field(3, ge=0, le=10, description="retries after a refused or timed-out attempt")
    backoff_s: NonNegFloat = Field(0.25, le=60, description="wait before the first retry, doubling after [s]")
    encoding: Literal["jpeg", "png"] = Field("jpeg", description="frame codec: jpeg (lossy) or png (lossless)")
    jpeg_quality: int = Field(90, ge=1, le=100)
    local: NavFoMPolicyConfig = Field(default_factory=NavFoMPolicyConfig, description="the model served when no url")

    @field_validator("url")
    @classmethod
    def _http_url(cls, value: str | None) -> str | None:
        if value is not None and not value.startswith(("http://", "https://")):
            raise ValueError(f"must start with http:// or https://, got {value!r}")
        return value.rstrip("/") if value else value

    @field_validator("token_file")
    @classmethod
    def _token_file_exists(cls, value: str | None) -> str | None:
        if value is not None and not Path(value).is_file():
            raise ValueError(f"no such token file {value!r}")
        return value


class ReplayPolicyConfig(Section):
    """Plays back a recorded sequence of plans, one per planning tick (``lab.policies.replay``).

    The file is an ``.npz`` written by ``lab.policies.replay.write_replay``: ``plans`` ``(K, 8, 4)`` in the body
    frame of each plan's observation, ``t`` ``(K,)`` [s], ``valid`` ``(4,)`` and ``family``. After the last plan
    the policy answers the stop plan.
    """

    type: Literal["replay"] = "replay"
    file: str = Field(..., min_length=1, description="recorded plans (.npz, see lab.policies.replay)")
    scale: Literal["metric", "alpha"] = Field(
        "metric",
        description="metric: play the metres as recorded; alpha: rescale by alpha_task(body) / alpha_task(source)",
    )

    on_end: Literal["stop", "finish"] = Field(
        "stop", description="after the last plan: stop, or finish the last plan (its waypoints ahead) first"
    )
    finish_tolerance: bounded(0.0, 5.0, open_lo=True) = Field(
        0.15, description="finish: the last waypoint counts as reached within [m]"
    )
    finish_ticks: int = Field(20, ge=1, le=1000, description="finish: planning ticks allowed before stopping anyway")

    @field_validator("file")
    @classmethod
    def _file_exists(cls, value: str) -> str:
        if not Path(value).is_file():
            raise ValueError(f"no such replay file {value[:80]!r}")
        from lab.policies.replay import read_replay  # here: the module imports this schema

        read_replay(value)  # a file that is not a replay fails now, with its reason, not at run time
        return value
