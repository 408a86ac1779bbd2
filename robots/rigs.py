"""Camera rigs shared by every body: from config sections, a single front camera, or a surround ring."""

from __future__ import annotations

import math
from collections.abc import Sequence

from lab.types import Camera, Rig
from robots.config import CameraConfig

DEFAULT_HEIGHT = 0.6  # [m] above the body's floor point: a camera on a mast, as on an indoor base
DEFAULT_PITCH_DEG = -10.0  # looking slightly down, so the floor close ahead is in view
DEFAULT_HFOV_DEG = 90.0
DEFAULT_SIZE = 128  # [px] square images


def camera_from_config(cam: CameraConfig) -> Camera:
    """One :class:`Camera` from its config section (degrees there, radians here)."""
    return Camera(
        phi=math.radians(cam.azimuth_deg),
        height=cam.height,
        pitch=math.radians(cam.pitch_deg),
        hfov=math.radians(cam.hfov_deg),
        width=cam.width,
        height_px=cam.height_px,
    )


def rig_from_config(cameras: Sequence[CameraConfig]) -> Rig:
    """The rig of the ``cameras`` config sections, in their order."""
    if not cameras:
        raise ValueError("a rig needs at least one camera")
    return Rig(tuple(camera_from_config(c) for c in cameras))


def front_rig(
    height: float = DEFAULT_HEIGHT,
    pitch_deg: float = DEFAULT_PITCH_DEG,
    hfov_deg: float = DEFAULT_HFOV_DEG,
    width: int = DEFAULT_SIZE,
    height_px: int = DEFAULT_SIZE,
) -> Rig:
    """One forward camera at ``height`` [m], ``pitch_deg`` (negative looks down), ``hfov_deg``."""
    return surround_rig(1, height, pitch_deg, hfov_deg, width, height_px)


def surround_rig(
    n: int,
    height: float = DEFAULT_HEIGHT,
    pitch_deg: float = DEFAULT_PITCH_DEG,
    hfov_deg: float = DEFAULT_HFOV_DEG,
    width: int = DEFAULT_SIZE,
    height_px: int = DEFAULT_SIZE,
) -> Rig:
    """``n`` identical cameras at azimuths ``2 pi k / n`` [rad], ``k = 0 .. n-1`` (0 forward, CCW)."""
    if n < 1:
        raise ValueError(f"a rig needs at least one camera, got n={n}")
    cam = dict(height=height, pitch=math.radians(pitch_deg), hfov=math.radians(hfov_deg), width=width)
    return Rig(tuple(Camera(phi=2 * math.pi * k / n, height_px=height_px, **cam) for k in range(n)))
