"""The empty floor: occupancy, clearance, metric depth, contacts, close."""

from __future__ import annotations

import math

import numpy as np
import pybullet as p
import pytest

import scenes
from lab.protocols import Scene
from lab.types import Camera, Pose, Rig
from scenes.empty import EmptyScene
from scenes.empty.config import EmptySceneConfig


@pytest.fixture(scope="module")
def scene() -> EmptyScene:
    s = scenes.make(EmptySceneConfig(), 0)
    yield s
    s.close()


def test_registered_and_conforms(scene: EmptyScene) -> None:
    assert scenes.SCENES.get("empty") is EmptyScene
    assert isinstance(scene, Scene)
    assert scene.objects == () and scene.rooms == ()


def test_occupancy_is_free_and_clearance_is_distance_to_edge(scene: EmptyScene) -> None:
    grid = scene.occupancy
    assert grid.shape == (400, 400) and grid.origin == (-10.0, -10.0) and grid.resolution == 0.05
    assert not grid.occupied.any()
    assert scene.clearance(np.array([0.0, 0.0])) == pytest.approx(9.975, abs=1e-9)  # cell centre 0.025 off
    assert scene.clearance(np.array([9.0, 2.0])) == pytest.approx(0.975, abs=1e-9)
    assert scene.is_free(np.array([0.0, 0.0]), 1.0)
    assert not scene.is_free(np.array([9.9, 0.0]), 0.3)
    assert not scene.is_free(np.array([12.0, 0.0]), 0.1)


def test_depth_of_the_floor_is_metric(scene: EmptyScene) -> None:
    pitch = math.radians(-60.0)
    (frame,) = scene.render(Rig((Camera(height=0.5, pitch=pitch),)), Pose(1.0, -2.0, 0.0, 0.4))
    assert frame.rgb.shape == (128, 128, 3) and frame.rgb.dtype == np.uint8
    centre = float(np.median(frame.depth[62:66, 62:66]))
    assert centre == pytest.approx(0.5 / math.sin(-pitch), abs=0.02)  # 0.577 m along the optical axis


def test_level_camera_sees_floor_below_and_nothing_above(scene: EmptyScene) -> None:
    cam = Camera(height=0.5)
    (frame,) = scene.render(Rig((cam,)), Pose())
    assert 0.45 < float(frame.depth[-1, 64]) < 0.6  # bottom row looks about 45 deg down: floor ~0.5 m ahead
    assert float(frame.depth[0, 64]) > 0.99 * cam.far  # sky: the far plane


def _box(client: int, xyz: tuple[float, float, float], half: float = 0.1) -> int:
    col = p.createCollisionShape(p.GEOM_BOX, halfExtents=[half] * 3, physicsClientId=client)
    return p.createMultiBody(1.0, col, -1, basePosition=list(xyz), physicsClientId=client)


def test_contacts_ignore_the_floor_only(scene: EmptyScene) -> None:
    a = _box(scene.client, (0.0, 0.0, 0.099))
    b = _box(scene.client, (0.15, 0.0, 0.099))  # overlaps a by 5 cm
    c = _box(scene.client, (3.0, 0.0, 0.099))
    p.performCollisionDetection(physicsClientId=scene.client)
    try:
        assert scene.in_collision(a) and scene.in_collision(b)
        assert not scene.in_collision(c)
    finally:
        for body in (a, b, c):
            p.removeBody(body, physicsClientId=scene.client)


def test_close_disconnects() -> None:
    s = scenes.make(EmptySceneConfig(size=4.0), 0)
    cid = s.client
    s.close()
    assert s.client == -1 and p.getConnectionInfo(physicsClientId=cid)["isConnected"] == 0
