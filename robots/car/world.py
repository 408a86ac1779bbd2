"""Where a car drives: the ego of a driving scene, or a private highway-env road in any other scene.

Both give the car a highway-env ``Vehicle`` to drive and a way to step it; the car itself never imports a
scene (robots depend on ``lab.types`` and their simulator only) and reads a driving scene by duck typing
(``scene.ego``, ``scene.drive``).
"""

from __future__ import annotations

import math

import numpy as np
import pybullet as p

from lab.protocols import RoadDriver
from robots.car.model import CarGeometry

BODY_RGBA = (50 / 255, 200 / 255, 0.0, 1.0)  # highway-env's ego green


class SceneWorld(RoadDriver):
    """The ego vehicle of a driving scene, stepped through the scene at its control rate.

    The scene's ``ContinuousAction`` ranges are set to the car's command limits, so a command is normalised
    by them and highway-env maps it back (and clips it) exactly as for any continuous-action agent.
    """

    judges_road = True  # leaving the lanes is a failure

    def __init__(self, scene, geometry: CarGeometry) -> None:
        self.scene = scene
        self.ego = scene.ego
        self.control_dt = 1.0 / scene.control_hz
        self.sim_dt = 1.0 / scene.simulation_hz
        self.body_id = scene.ego_body_id
        self.start_speed = scene.start_speed
        self._g = geometry
        action_type = scene.env.action_type
        action_type.acceleration_range = (-geometry.acceleration_max, geometry.acceleration_max)
        action_type.steering_range = (-geometry.steering_max, geometry.steering_max)
        scene.attach_driver(self)

    def step(self, acceleration: float, steering: float, dt: float) -> None:
        """One control step (``dt`` is always ``control_dt`` here)."""
        self.scene.drive(np.array([acceleration / self._g.acceleration_max, steering / self._g.steering_max]))

    def sync(self) -> None:
        """The scene keeps its mirror (the ego's box included) up to date in ``step_world``."""


class StandaloneWorld(RoadDriver):
    """A private highway-env road for a car in a scene without one (controller tests on an empty floor).

    One straight lane along +x through the origin, no traffic; the lanes are not judged (the whole floor may be
    driven) and the car steps at any ``dt`` in substeps of at most ``1 / simulation_hz``. The body is a visual
    box in the scene's PyBullet client, moved after every step.
    """

    judges_road = False

    def __init__(self, client: int, geometry: CarGeometry, simulation_hz: float = 20.0) -> None:
        from highway_env.road.road import Road, RoadNetwork
        from highway_env.vehicle.kinematics import Vehicle

        self.client = client
        self.control_dt = None  # any step
        self.sim_dt = 1.0 / simulation_hz
        self.start_speed = 0.0
        net = RoadNetwork.straight_road_network(1, start=-1e4, length=2e4)
        self.road = Road(net, np_random=np.random.RandomState(0))
        self.ego = Vehicle(self.road, [0.0, 0.0], 0.0, 0.0)
        self.road.vehicles.append(self.ego)
        self._g = geometry
        half = [geometry.length / 2, geometry.width / 2, geometry.height / 2]
        vis = p.createVisualShape(p.GEOM_BOX, halfExtents=half, rgbaColor=BODY_RGBA, physicsClientId=client)
        self.body_id = p.createMultiBody(0, -1, vis, physicsClientId=client)
        self.sync()

    def step(self, acceleration: float, steering: float, dt: float) -> None:
        """``dt`` [s] of highway-env's vehicle dynamics with the command held."""
        self.ego.act({"acceleration": acceleration, "steering": steering})
        n = max(1, math.ceil(dt / self.sim_dt - 1e-9))
        for _ in range(n):
            self.road.act()
            self.road.step(dt / n)
        self.sync()

    def sync(self) -> None:
        e = self.ego
        quat = (0.0, 0.0, math.sin(e.heading / 2), math.cos(e.heading / 2))
        pos = (float(e.position[0]), float(e.position[1]), self._g.height / 2)
        p.resetBasePositionAndOrientation(self.body_id, pos, quat, physicsClientId=self.client)
