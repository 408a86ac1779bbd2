"""Camera rigs: degrees in config become radians; surround rigs are evenly spaced from straight ahead."""

from __future__ import annotations

import math

import pytest

from robots.config import CameraConfig
from robots.rigs import front_rig, rig_from_config, surround_rig


def test_rig_from_config_converts_degrees_and_keeps_order():
    rig = rig_from_config(
        [CameraConfig(azimuth_deg=0.0, pitch_deg=-15.0, hfov_deg=60.0), CameraConfig(azimuth_deg=180.0, height=1.2)]
    )
    assert len(rig) == 2
    assert rig.azimuths == pytest.approx((0.0, math.pi))
    assert rig.cameras[0].pitch == pytest.approx(math.radians(-15.0))
    assert rig.cameras[0].hfov == pytest.approx(math.radians(60.0))
    assert rig.cameras[1].height == 1.2


def test_rig_from_config_needs_a_camera():
    with pytest.raises(ValueError):
        rig_from_config([])


def test_front_rig_defaults():
    (cam,) = front_rig().cameras
    assert cam.phi == 0.0 and cam.height == 0.6 and (cam.width, cam.height_px) == (128, 128)
    assert cam.pitch == pytest.approx(math.radians(-10.0)) and cam.hfov == pytest.approx(math.pi / 2)


@pytest.mark.parametrize("n", [1, 4, 6])
def test_surround_rig_is_evenly_spaced_from_zero(n):
    rig = surround_rig(n, height=0.8, hfov_deg=100.0)
    assert rig.azimuths == pytest.approx(tuple(2 * math.pi * k / n for k in range(n)))
    assert all(c.height == 0.8 and c.hfov == pytest.approx(math.radians(100.0)) for c in rig.cameras)


def test_surround_rig_rejects_zero_cameras():
    with pytest.raises(ValueError):
        surround_rig(0)
