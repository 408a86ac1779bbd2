"""Frontier exploration for object search: a stateful oracle that explores until the goal object is seen.

The oracle keeps what the body's cameras have seen of the floor (:func:`lab.tasks.visibility.view_fan`) and
whether a goal object has been in view (PyBullet rays, :func:`lab.tasks.visibility.visible`). Until then its
path leads to the nearest frontier (Yamauchi 1997: a traversable seen cell next to unseen floor), weighing
geodesic distance with how far the body must turn; once the object has been seen it leads to that object,
and at the end turns the body until the object is in view.

With ``look_around`` the search starts with a full turn to the left on the spot: every start then begins the
same way, and "turn left until the object is in view, then go to it" is a rule a policy that sees only its
current frame can imitate (a frontier's choice depends on a map of everything seen so far). Only a full turn
that saw nothing hands over to the frontiers. The task feeds it every control step
(:meth:`SearchOracle.observe`), so the expert (:mod:`lab.policies.expert`) needs nothing beyond the oracle
interface.
"""

from __future__ import annotations

import math

import numpy as np
from scipy import ndimage

from lab.planning import GeodesicField, GoalOracle
from lab.protocols import Oracle
from lab.tasks.route import wall_cost
from lab.tasks.targets import object_goal_oracle
from lab.tasks.visibility import box_points, view_fan, visible
from lab.types import Pose, Rig, SceneObject, wrap_angle

MIN_FRONTIER = 6  # cells: smaller frontier clusters are gaps between rays, not unseen floor
TURN_WEIGHT = 0.6  # [m/rad] a frontier behind the body costs as much as one this much farther ahead per radian
MIN_DISTANCE = 1.0  # [m] nearer frontier cells (the edges of the view cone at the body's side) are chosen last
REACHED = 0.35  # [m] a frontier target this close is reached; if it is still a frontier, it is given up
SNAP = 6  # cells: a body off the free space plans from the nearest free cell within this many
OBSERVE_MOVE = 0.1  # [m] the oracle looks again after the body moved this far
OBSERVE_TURN = math.radians(5.0)  # [rad] or turned this much
OBSERVE_PERIOD = 0.5  # [s] or this long after the last look
LOOK_AROUND = 2 * math.pi  # [rad] the look-around turn: a full circle
# [m] the look-around's path point, 90 deg to the body's left: past the expert's turn-in-place threshold (60 deg
# by default), so the expert turns on the spot towards it rather than driving there
LOOK_AHEAD = 0.5


class SearchOracle(Oracle):
    """Explore-then-approach oracle of one object search episode.

    Args:
        scene: the scene (occupancy, clearance, height map, PyBullet client).
        radius: body radius [m].
        rig: the body's cameras (None: the default front camera).
        goal: the goal oracle over every object that matches the description (distances and success).
        targets: those objects.
        view_range: farthest an object or floor cell counts as seen [m].
        look_around: begin with a full turn to the left on the spot before going to frontiers.
    """

    def __init__(
        self,
        scene,
        radius: float,
        rig: Rig | None,
        goal: GoalOracle,
        targets: list[SceneObject],
        view_range: float,
        look_around: bool = False,
    ) -> None:
        self.scene, self.radius, self.rig, self.goal = scene, radius, rig, goal
        self.targets, self.view_range = targets, view_range
        self.grid = scene.occupancy
        self.success_radius = goal.success_radius
        self.free = goal.free
        self.cost = wall_cost(scene.clearance_map, radius)
        self.known = np.zeros(self.grid.shape, dtype=bool)  # cells some camera has seen
        self.seen: list[SceneObject] = []
        self.approach: GoalOracle | None = None  # to the seen objects, once there are any
        self.pose: Pose | None = None
        self.given_up = np.zeros(self.grid.shape, dtype=bool)
        self._target: tuple[int, int] | None = None
        self._last_look: tuple[Pose, float] | None = None  # pose and time [s] of the last observe()
        self.look_around = look_around
        self.turned = 0.0 if look_around else LOOK_AROUND  # [rad] of the look-around turn done so far
        self._last_yaw: float | None = None
        self.stop_margin: float | None = None  # the expert's, once it set one (:meth:`aim`)

    def aim(self, stop_margin: float) -> None:
        """Let the expert aim ``stop_margin`` [m] inside the success radius, at the goal and at seen objects."""
        self.stop_margin = stop_margin
        self.goal.aim(stop_margin)
        if self.approach is not None:
            self.approach.aim(stop_margin)

    # -- observation
    def observe(self, pose: Pose) -> None:
        """What the cameras see from ``pose``: floor cells, and any goal object in view."""
        self.pose = pose
        self.known |= view_fan(self.grid, self.scene.height_map, self.rig, pose, self.view_range)
        # The floor the body stands on is known too (it stands there), seen or not: no frontier at its feet.
        iy, ix = self.grid.to_cell(pose.xy)
        r = int(np.ceil((self.radius + 0.2) / self.grid.resolution))
        ys, xs = np.ogrid[-r : r + 1, -r : r + 1]
        disc = ys**2 + xs**2 <= r * r
        y0, x0 = iy - r, ix - r
        win = self.known[max(y0, 0) : iy + r + 1, max(x0, 0) : ix + r + 1]
        win |= disc[max(-y0, 0) : max(-y0, 0) + win.shape[0], max(-x0, 0) : max(-x0, 0) + win.shape[1]]
        new = [o for o in self.targets if o not in self.seen and self._sees(pose, o)]
        if new:
            self.seen += new
            self.approach = self._approach_oracle(self.seen)

    def follow(self, pose: Pose, t: float) -> None:
        """Per control step at time ``t`` [s]: look again (:meth:`observe`) once the body moved, turned, or a
        while passed since the last look; in between only the pose "is it in view now" asks about moves (rays
        and view fans are too costly for every step)."""
        if self._last_yaw is not None and self.turned < LOOK_AROUND:
            self.turned += max(math.remainder(pose.yaw - self._last_yaw, 2 * math.pi), 0.0)  # left turns count
        self._last_yaw = pose.yaw
        if self._last_look is not None:
            last, t_last = self._last_look
            moved = math.hypot(pose.x - last.x, pose.y - last.y) >= OBSERVE_MOVE
            turned = abs(math.remainder(pose.yaw - last.yaw, 2 * math.pi)) >= OBSERVE_TURN
            if not (moved or turned or t - t_last >= OBSERVE_PERIOD):
                self.pose = pose
                return
        self.observe(pose)
        self._last_look = (pose, t)

    def _sees(self, pose: Pose, obj: SceneObject) -> bool:
        points = box_points(obj.position, obj.yaw, obj.half_extents)
        return visible(self.scene.client, self.rig, pose, points, obj.body_id, self.view_range)

    def in_view(self, pose: Pose) -> bool:
        """True when some goal object is in a camera's view from ``pose`` (within the view range)."""
        return any(self._sees(pose, o) for o in self.targets)

    def _approach_oracle(self, objects: list[SceneObject]) -> GoalOracle:
        oracle = object_goal_oracle(self.scene, objects, self.radius, self.success_radius)
        if self.stop_margin is not None:
            oracle.aim(self.stop_margin)
        return oracle

    @property
    def target(self):
        """The goal oracle's field to the target (the plots draw its success contour; 2-D goals only)."""
        return self.goal.target

    def distance_field(self) -> np.ndarray | None:
        """The goal oracle's field [m] (2-D goals only)."""
        return self.goal.distance_field()

    @property
    def looking_around(self) -> bool:
        """True while the look-around turn is under way and no goal object has been seen."""
        return self.approach is None and self.turned < LOOK_AROUND

    @property
    def explored_fraction(self) -> float:
        """Share of the traversable cells that some camera has seen."""
        return float((self.known & self.free).sum() / max(int(self.free.sum()), 1))

    # -- the oracle interface
    def distance(self, xy: np.ndarray) -> float:
        """Geodesic distance [m] to the nearest goal object's footprint."""
        return self.goal.distance(xy)

    def in_goal(self, xy: np.ndarray) -> bool:
        return self.goal.in_goal(xy)

    def at_goal(self, xy: np.ndarray) -> bool:
        """True next to a seen goal object with one in view: where the expert stops."""
        if self.approach is None or not self.approach.at_goal(xy):
            return False
        return self.pose is not None and self.in_view(self.pose)

    def path(self, xy: np.ndarray) -> np.ndarray:
        """A point to the body's left during the look-around (the expert turns on the spot towards it); to the
        nearest frontier while no goal object has been seen; then to the seen object; at it, a short step
        towards it (the expert turns on the spot to face it)."""
        here = np.asarray(xy, dtype=float)[:2]
        if self.looking_around and self.pose is not None:
            left = self.pose.yaw + math.pi / 2
            return np.vstack([here, here + LOOK_AHEAD * np.array([math.cos(left), math.sin(left)])])
        if self.approach is None:
            return self._frontier_path(here)
        if self.approach.at_goal(here):
            obj = min(self.seen, key=lambda o: float(o.footprint_distance(here)))
            d = np.asarray(obj.position[:2]) - here
            return np.vstack([here, here + 0.05 * d / max(float(np.linalg.norm(d)), 1e-9)])
        return self.approach.path(here)

    def shortest_path(self, xy: np.ndarray) -> np.ndarray:
        return self.goal.shortest_path(xy)

    def shortest_path_length(self, xy: np.ndarray) -> float:
        return self.goal.shortest_path_length(xy)

    # -- frontiers
    def frontiers(self) -> np.ndarray:
        """Mask of frontier cells: traversable, seen, next to unseen floor, in clusters of ``MIN_FRONTIER``."""
        unseen_floor = ~self.known & ~self.grid.occupied
        mask = self.free & self.known & ndimage.binary_dilation(unseen_floor, structure=np.ones((3, 3), bool))
        mask &= ~self.given_up
        labels, n = ndimage.label(mask, structure=np.ones((3, 3), bool))
        if n == 0:
            return mask
        sizes = np.bincount(labels.ravel(), minlength=n + 1)
        return mask & (sizes[labels] >= MIN_FRONTIER)

    def _source(self, here: np.ndarray) -> np.ndarray | None:
        """The body's cell, or the nearest free one within ``SNAP`` cells."""
        iy, ix = self.grid.to_cell(here)
        if self.free[iy, ix]:
            return np.array([[iy, ix]])
        lo_y, lo_x = max(iy - SNAP, 0), max(ix - SNAP, 0)
        window = np.argwhere(self.free[lo_y : iy + SNAP + 1, lo_x : ix + SNAP + 1]) + np.array([lo_y, lo_x])
        if len(window) == 0:
            return None
        return window[np.argmin(np.hypot(window[:, 0] - iy, window[:, 1] - ix))][None, :]

    def _frontier_path(self, here: np.ndarray) -> np.ndarray:
        """The path ``(K, 2)`` [m] to the chosen frontier; just ``here`` when none is left."""
        source = self._source(here)
        if source is None:
            return here[None, :]
        field = GeodesicField(self.grid, self.free, source, cell_cost=self.cost)
        front = self.frontiers() & np.isfinite(field.distance)
        if self._target is not None:
            t = self._target
            reached = np.linalg.norm(self.grid.to_world(np.array(t)) - here) <= REACHED
            if reached and front[t]:  # arrived and it is still unseen beyond: nothing to see from here
                self.given_up[max(t[0] - 3, 0) : t[0] + 4, max(t[1] - 3, 0) : t[1] + 4] = True
                front &= ~self.given_up
            if reached or not front[t]:
                self._target = None
        if self._target is None:
            cells = np.argwhere(front)
            if len(cells) == 0:
                return here[None, :]
            pts = self.grid.to_world(cells)
            yaw = self.pose.yaw if self.pose is not None else 0.0
            bearing = np.arctan2(pts[:, 1] - here[1], pts[:, 0] - here[0])
            d = field.distance[cells[:, 0], cells[:, 1]]
            score = d + TURN_WEIGHT * np.abs(wrap_angle(bearing - yaw)) + 100.0 * (d < MIN_DISTANCE)
            k = int(np.argmin(score))
            self._target = (int(cells[k, 0]), int(cells[k, 1]))
        cells = field.path_cells(self.grid.to_world(np.array(self._target)))[::-1]
        return np.vstack([here[None, :], self.grid.to_world(cells)])
