"""The driving expert: the ego's future under highway-env's own IDM (speed) and MOBIL (lane change) models.

At each call the ego is cloned as a highway-env ``IDMVehicle`` following its route at the cruise speed, next
to shallow copies of the traffic near it, on a fresh road of the scene's road class (a ``RegulatedRoad`` at
the intersection, its priority rules enforced for the clone's pairs); the copy is stepped with ``road.act`` /
``road.step`` and the clone's poses are read at the requested times. The scene's own traffic is untouched.

What the clone does beyond highway-env's IDM vehicle, as a careful driver would:

* comfortable IDM accelerations (within nuPlan's comfort bounds: +2 / -3 m/s^2 instead of highway-env's
  +3 / -5);
* lateral control by pure pursuit on the lane centre lines ahead (see ``LOOK_*``),
  through lane junctions along its route, instead of highway-env's lane-local heading loop: a lane change
  (MOBIL moves the target lane) takes 3 to 4 s at highway speed instead of about 1, and a turn into the next
  lane starts before the current lane ends;
* a speed limit from the route's curvature: highway-env joins roundabout and intersection lanes at angles,
  which a car at cruise speed could only take far outside the lanes or its steering;
* at a roundabout entry it gives way: while a vehicle on the ring would meet it within 3 s (highway-env's
  constant-speed conflict test of ``RegulatedRoad``), a virtual stop line at the end of the entry lane holds
  it (IDM stops smoothly behind it).

The lane the clone aims for and its MOBIL timer are carried from one call to the next (read at the first
requested time), so a lane change begun in one plan is continued by the next instead of being re-decided
from a half-changed position.
"""

from __future__ import annotations

import copy
import functools
import math
from collections import deque

import numpy as np

NEAR = 100.0  # [m] traffic farther from the ego than this is left out of the rollout (4 s at 25 m/s)
# The clone's pure-pursuit look-ahead [m]: max(LOOK_MIN, LOOK_TIME v, v^2 / LOOK_ACC). Short at roundabout
# speeds (5 m at 6.5 m/s: it follows the S of an entry lane), long at highway speeds (62 m at 25 m/s): aiming at
# the next lane from l metres back starts a lane change of y metres at about 2 y v^2 / l^2, which this keeps
# near 2 y LOOK_ACC^2 / v^2 (1.3 m/s^2 for 4 m at 25 m/s), within nuPlan's comfort bounds.
LOOK_MIN = 4.0
LOOK_TIME = 0.8  # [s]
LOOK_ACC = 10.0  # [m/s^2]
ACC_MAX = 2.0  # [m/s^2] the clone's IDM comfortable acceleration (highway-env: 3)
ACC_MIN = -3.0  # [m/s^2] and comfortable deceleration (highway-env: -5)
BRAKE_MAX = 5.0  # [m/s^2] IDM's clip on the clone's |acceleration| (highway-env: 6; ContinuousAction: 5)
A_LAT = 2.5  # [m/s^2] lateral acceleration the clone plans curves for
BRAKE = 1.5  # [m/s^2] deceleration the curve speed limit is approached with
CURVE_WINDOW = 4.0  # [m] half-window of the route's smoothed curvature
ENTRY_SPEED = 5.0  # [m/s] speed the clone's roundabout entry is tested for conflicts at (even when waiting)
YIELD_EVERY = 0.5  # [s] how often the give-way decision is revisited in the rollout
STOP_GAP = 1.0  # [m] the virtual stop line stands this far before the entry lane's end


def curve_speed_limit(route_line: np.ndarray, cruise: float) -> tuple[np.ndarray, np.ndarray]:
    """Arc length ``s`` [m] along the route and the speed [m/s] allowed there: ``sqrt(A_LAT / kappa)`` of the
    curvature smoothed over +-``CURVE_WINDOW``, no faster than ``cruise``, reached braking at ``BRAKE``."""
    seg = np.linalg.norm(np.diff(route_line, axis=0), axis=1)
    s_pts = np.concatenate([[0.0], np.cumsum(seg)])
    s = np.arange(0.0, s_pts[-1] + 1.0, 1.0)
    x, y = np.interp(s, s_pts, route_line[:, 0]), np.interp(s, s_pts, route_line[:, 1])
    heading = np.unwrap(np.arctan2(np.gradient(y), np.gradient(x)))
    w = round(CURVE_WINDOW)
    ahead, behind = np.clip(np.arange(len(s)) + w, 0, len(s) - 1), np.clip(np.arange(len(s)) - w, 0, len(s) - 1)
    kappa = np.abs(heading[ahead] - heading[behind]) / np.maximum(s[ahead] - s[behind], 1e-6)
    v = np.minimum(cruise, np.sqrt(A_LAT / np.maximum(kappa, 1e-9)))
    # able to brake at BRAKE for every slower point ahead: v(s) <= sqrt(v(s')^2 + 2 BRAKE (s' - s))
    v2 = np.minimum.accumulate((v**2 + 2 * BRAKE * s)[::-1])[::-1] - 2 * BRAKE * s
    return s, np.sqrt(np.maximum(v2, 0.0))


class ExpertPlanner:
    """Future ego poses from an IDM + MOBIL rollout (see the module docstring).

    Args:
        scene: the driving scene (``road``, ``ego``, ``route``, ``route_line``, ``control_hz``,
            ``priority_roads``: the ``(from, to)`` roads whose traffic has the right of way, e.g. a ring).
        cruise_speed: the clone's IDM target speed [m/s] (highway-env caps it at each lane's speed limit).
    """

    def __init__(self, scene, cruise_speed: float) -> None:
        self.scene = scene
        self.cruise_speed = cruise_speed
        self.dt = 1.0 / scene.control_hz
        self.speed_s, self.speed_v = curve_speed_limit(scene.route_line, cruise_speed)
        self.priority_roads = frozenset(getattr(scene, "priority_roads", ()))
        self._target_lane: tuple | None = None
        self._timer: float | None = None

    def reset(self) -> None:
        """Forget the carried lane decision (a new episode)."""
        self._target_lane, self._timer = None, None

    def plan(self, times: np.ndarray) -> np.ndarray:
        """World poses ``(len(times), 4)`` ``(x, y, 0, heading)`` [m, rad] of the expert ``times`` [s] ahead."""
        times = np.asarray(times, dtype=float)
        road, clone = self._rollout_world()
        steps = max(1, round(float(times.max()) / self.dt))
        poses = np.zeros((steps + 1, 4))
        poses[0] = (*clone.position, 0.0, clone.heading)
        memory_step = max(1, round(float(times.min()) / self.dt))
        yield_steps = max(1, round(YIELD_EVERY / self.dt))
        stop: list = []  # the virtual stop line, when the clone gives way
        for k in range(1, steps + 1):
            if self.priority_roads and (k - 1) % yield_steps == 0:
                self._give_way(road, clone, stop)
            if not getattr(clone, "is_yielding", False):  # a RegulatedRoad's yield (target 0) stands
                s = float(self.scene.route_progress(clone.position))
                clone.target_speed = float(np.interp(s, self.speed_s, self.speed_v))
            road.act()
            road.step(self.dt)
            poses[k] = (*clone.position, 0.0, clone.heading)
            if k == memory_step:
                self._target_lane, self._timer = clone.target_lane_index, clone.timer
        grid = self.dt * np.arange(steps + 1)
        poses[:, 3] = np.unwrap(poses[:, 3])
        return np.stack([np.interp(times, grid, poses[:, i]) for i in range(4)], axis=1)

    def _rollout_world(self):
        """A fresh road of the scene's class with copies of the nearby traffic and the ego's IDM clone."""
        scene, ego = self.scene, self.scene.ego
        road_class = _ego_regulated_road_class() if _is_regulated(scene.road) else type(scene.road)
        road = road_class(scene.road.network, [], list(scene.road.objects), np.random.RandomState(0))
        for v in scene.road.vehicles:
            if v is not ego and np.linalg.norm(v.position - ego.position) < NEAR:
                road.vehicles.append(_clone(v, road))
        clone = _expert_vehicle_class()(road, ego.position.copy(), heading=float(ego.heading), speed=float(ego.speed))
        clone.target_speed = self.cruise_speed
        clone.COMFORT_ACC_MAX, clone.COMFORT_ACC_MIN = ACC_MAX, ACC_MIN
        clone.ACC_MAX = BRAKE_MAX  # IDM's emergency bound: what the car's continuous action can do
        clone.route = self._route_from(clone.lane_index)
        if self._target_lane is not None and self._target_lane[:2] == clone.lane_index[:2]:
            clone.target_lane_index = self._target_lane
        else:
            clone.target_lane_index = clone.lane_index
        if self._timer is not None:
            clone.timer = self._timer
        road.vehicles.insert(0, clone)
        return road, clone

    def _give_way(self, road, clone, stop: list) -> None:
        """Hold the clone at the end of a road into a priority road while priority traffic would meet it."""
        from highway_env.vehicle.objects import Obstacle

        on = clone.lane_index[:2]
        lane = road.network.get_lane(clone.lane_index)
        s_lane = lane.local_coordinates(clone.position)[0]
        to_line = lane.length - STOP_GAP - s_lane
        entering = on not in self.priority_roads and any(r[0] == on[1] for r in self.priority_roads)
        # committed: past the line, or too close to stop at it comfortably
        committed = to_line < 0 or (clone.speed > 1.0 and to_line < clone.speed**2 / (2 * -ACC_MIN))
        conflict = False
        if entering and not committed:
            mine = _along_route(clone, road.network, max(clone.speed, ENTRY_SPEED))  # if it went now
            conflict = any(
                _meet(mine, _along_route(v, road.network, v.speed))
                for v in road.vehicles
                if v is not clone and v.lane_index[:2] in self.priority_roads
            )
        if conflict and not stop:
            line = Obstacle(road, lane.position(lane.length - STOP_GAP, 0.0), heading=lane.heading_at(lane.length))
            line.collidable = False  # seen by IDM as a stopped leader, never hit
            road.objects.append(line)
            stop.append(line)
        elif not conflict and stop:
            road.objects.remove(stop.pop())

    def _route_from(self, lane_index: tuple) -> list:
        """The scene's route from the road of ``lane_index`` on, any lane of each road (MOBIL decides)."""
        route = self.scene.route
        for k, step in enumerate(route):
            if step[:2] == lane_index[:2]:
                return [(*s[:2], None) for s in route[k:]]
        return [(*lane_index[:2], None)]  # off the route: follow the road


def _is_regulated(road) -> bool:
    from highway_env.road.regulation import RegulatedRoad

    return isinstance(road, RegulatedRoad)


@functools.cache
def _ego_regulated_road_class() -> type:
    """highway-env's ``RegulatedRoad`` whose priority rules are enforced for the pairs with the ego's clone only
    (the first vehicle): what the expert's plan depends on, at O(N) instead of O(N^2) conflict tests; the other
    copies keep the yields they had on the scene's road, which enforces its rules between them itself."""
    from highway_env.road.regulation import RegulatedRoad
    from highway_env.vehicle.controller import ControlledVehicle, MDPVehicle

    class EgoRegulatedRoad(RegulatedRoad):
        def enforce_road_rules(self) -> None:
            for v in self.vehicles:  # unfreeze yields that have lasted long enough (RegulatedRoad's rule)
                if getattr(v, "is_yielding", False):
                    if v.yield_timer >= self.YIELD_DURATION * self.REGULATION_FREQUENCY:
                        v.target_speed = v.lane.speed_limit
                        v.is_yielding = False
                    else:
                        v.yield_timer += 1
            ego = self.vehicles[0]
            for other in self.vehicles[1:]:
                if self.is_conflict_possible(ego, other):
                    yielding = self.respect_priorities(ego, other)
                    if isinstance(yielding, ControlledVehicle) and not isinstance(yielding, MDPVehicle):
                        yielding.target_speed = 0
                        yielding.is_yielding = True
                        yielding.yield_timer = 0

    return EgoRegulatedRoad


@functools.cache
def _expert_vehicle_class() -> type:
    """highway-env's ``IDMVehicle`` steering by pure pursuit on the lane centre lines ahead (see the module
    docstring); built on first use so that importing this module imports no highway-env."""
    from highway_env.vehicle.behavior import IDMVehicle

    class ExpertVehicle(IDMVehicle):
        def steering_control(self, target_lane_index) -> float:
            """Front-wheel angle [rad] aiming the rear axle at the point a look-ahead distance ahead along the
            target lane and the lanes of the route after it."""
            network = self.road.network
            index, lane = target_lane_index, network.get_lane(target_lane_index)
            v = max(self.speed, 0.0)
            d = lane.local_coordinates(self.position)[0] + max(LOOK_MIN, LOOK_TIME * v, v * v / LOOK_ACC)
            route = list(self.route or [])
            for _ in range(8):  # into the next lanes along the route
                if d <= lane.length:
                    break
                nxt = network.next_lane(index, route=route, position=lane.position(lane.length, 0.0))
                if nxt == index:  # the end of the network: aim along the last lane's end
                    break
                d -= lane.length
                index, lane = nxt, network.get_lane(nxt)
            target = lane.position(d, 0.0)
            rear = self.position - self.LENGTH / 2 * self.direction
            dx, dy = target - rear
            c, s = math.cos(self.heading), math.sin(self.heading)
            local_y = -s * dx + c * dy
            steering = math.atan(2.0 * self.LENGTH * local_y / max(dx * dx + dy * dy, 1e-6))
            return float(np.clip(steering, -self.MAX_STEERING_ANGLE, self.MAX_STEERING_ANGLE))

    return ExpertVehicle


CONFLICT_TIMES = np.arange(0.25, 3.0, 0.25)  # [s] as highway-env's RegulatedRoad.is_conflict_possible


def _along_route(vehicle, network, speed: float) -> list[tuple[np.ndarray, float]]:
    """Centre-line poses of ``vehicle`` at ``CONFLICT_TIMES`` at constant ``speed`` [m/s] along its lane and
    route (highway-env's ``predict_trajectory_constant_speed``, robust to routes into roads with fewer lanes)."""
    lane_index = vehicle.lane_index
    lanes = [network.get_lane(lane_index)]
    route = list(getattr(vehicle, "route", None) or [])
    here = next((i for i, r in enumerate(route) if r[:2] == lane_index[:2]), None)
    for _from, _to, _id in route[here + 1 :] if here is not None else []:
        count = len(network.graph[_from][_to])
        lanes.append(network.get_lane((_from, _to, min(_id if _id is not None else lane_index[2], count - 1))))
    s0 = lanes[0].local_coordinates(vehicle.position)[0]
    poses = []
    for t in CONFLICT_TIMES:
        d, j = s0 + speed * t, 0
        while j < len(lanes) - 1 and d > lanes[j].length:
            d -= lanes[j].length
            j += 1
        poses.append((lanes[j].position(d, 0.0), lanes[j].heading_at(d)))
    return poses


def _meet(a: list, b: list, length: float = 5.0, width: float = 2.0) -> bool:
    """True when two predictions come within a 1.5 x length by 0.9 x width box of each other at some instant
    (``RegulatedRoad.is_conflict_possible``'s test)."""
    from highway_env import utils

    for (pa, ha), (pb, hb) in zip(a, b, strict=True):
        if np.linalg.norm(pb - pa) > length:
            continue
        if utils.rotated_rectangles_intersect((pa, 1.5 * length, 0.9 * width, ha), (pb, 1.5 * length, 0.9 * width, hb)):
            return True
    return False


def _clone(vehicle, road):
    """A shallow copy of a highway-env vehicle on ``road``, with its own mutable state."""
    v = copy.copy(vehicle)
    v.road = road
    v.position = vehicle.position.copy()
    v.action = dict(vehicle.action)
    v.history = deque(maxlen=1)
    v.log = []
    if getattr(vehicle, "route", None):
        v.route = list(vehicle.route)
    return v
