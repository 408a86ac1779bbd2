"""Camera-rig randomisation of the paper's data recipe: a fixed front camera plus random others.

Ground bodies get 1 to 8 cameras: camera 0 looks forward; the others sit at distinct random azimuths (drawn
on a 45-degree lattice with a random offset, so no two cameras of a rig coincide). UAVs keep the paper's
front / left / right / rear rig. One mount height, pitch and HFoV are drawn per rig (the cameras of a real
rig are usually identical units on one mast).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from lab.data.config import RigRandomization


def random_rig(spec: RigRandomization, family: str, rng: np.random.Generator) -> list[dict[str, Any]]:
    """Camera config sections (``robot.cameras``) of one randomised rig.

    Args:
        spec: the ranges to draw from.
        family: the body's family (``indoor``, ``uav``, ``car``); UAVs get the fixed 4-camera layout.
        rng: the episode's generator.

    Returns:
        Dicts with ``azimuth_deg``, ``height`` [m], ``pitch_deg``, ``hfov_deg``, ``width``, ``height_px``.
    """
    height = float(rng.uniform(*spec.height))
    pitch = float(rng.uniform(*spec.pitch_deg))
    hfov = float(rng.uniform(*spec.hfov_deg))
    if family == "uav" and spec.uav_fixed:
        azimuths = [0.0, 90.0, 180.0, 270.0]
    else:
        n = int(rng.integers(spec.cameras[0], spec.cameras[1] + 1))
        # Seven lattice slots besides forward; a shared offset keeps the others off the exact compass points.
        offset = float(rng.uniform(-20.0, 20.0)) if n < 8 else 0.0
        slots = rng.choice(np.arange(1, 8), size=n - 1, replace=False) if n > 1 else np.array([], dtype=int)
        azimuths = [0.0, *sorted(float(45.0 * k + offset) for k in slots)]
    w, h = spec.size
    return [
        {
            "azimuth_deg": round(az, 3),
            "height": round(height, 3),
            "pitch_deg": round(pitch, 3),
            "hfov_deg": round(hfov, 3),
            "width": int(w),
            "height_px": int(h),
        }
        for az in azimuths
    ]
