"""Config sections every body shares: kinematic limits and cameras."""

from __future__ import annotations

from typing import Any, ClassVar

from pydantic import Field, model_validator

from lab.config.fields import bounded
from lab.config.strict import Section


class LimitsConfig(Section):
    """Kinematic limits, heading frame (forward, lateral, vertical) and yaw."""

    v_max: tuple[bounded(0, 100, open_lo=True), bounded(0, 100, open_lo=True), bounded(0, 100, open_lo=True)] = Field(
        ..., description="[m/s]"
    )
    a_max: tuple[bounded(0, 100, open_lo=True), bounded(0, 100, open_lo=True), bounded(0, 100, open_lo=True)] = Field(
        ..., description="[m/s^2]"
    )
    yaw_rate_max: bounded(0, 50, open_lo=True) = Field(..., description="[rad/s]")
    yaw_acc_max: bounded(0, 500, open_lo=True) = Field(..., description="[rad/s^2]")


class CameraConfig(Section):
    """One camera of a rig; angles in degrees here for readability, radians in the code."""

    azimuth_deg: float = Field(0.0, ge=-360, le=360, description="0 forward, CCW positive")
    height: float = Field(0.5, gt=0, le=5.0, description="mount height [m]")
    pitch_deg: float = Field(0.0, ge=-89, le=89)
    hfov_deg: float = Field(90.0, gt=10, lt=170)
    width: int = Field(128, ge=8, le=2048)
    height_px: int = Field(128, ge=8, le=2048)


class ProfiledSection(Section):
    """A body's config section with named hardware profiles: ``PROFILES[name]`` fills every key the file leaves
    out when it says ``profile: name`` (the file's own values win)."""

    PROFILES: ClassVar[dict[str, dict[str, Any]]] = {}

    @model_validator(mode="before")
    @classmethod
    def _apply_profile(cls, raw: object) -> object:
        if isinstance(raw, dict) and raw.get("profile") in cls.PROFILES:
            return _fill(cls.PROFILES[raw["profile"]], raw)
        return raw


def _fill(profile: dict[str, Any], raw: dict[str, Any]) -> dict[str, Any]:
    """``raw`` with the keys it leaves out taken from ``profile``, one subsection deep (a file that sets
    ``multibody.kp`` keeps the profile's other ``multibody`` keys)."""
    out = {**profile, **raw}
    for key, value in profile.items():
        if isinstance(value, dict) and isinstance(raw.get(key), dict):
            out[key] = {**value, **raw[key]}
    return out
