"""The follower's oracle: the target's trail up to a point ``follow_distance`` behind it.

Following the trail, not the straight line to the person, keeps the follower where the person found free floor
(round furniture and through doorways, as a person-following robot does); where a free straight line reaches
further along the trail it cuts the corner, which keeps the person in front of the camera. The oracle is
stateful: its progress along the trail only moves forward (to the nearest trail point not behind it).

What it hands the expert, in order of priority (each plan):

1. the person waits for the body to clear their way: a path that steps aside, out of their next metres;
2. the body is at the follow point, or within ``CLOSE`` of the band's near edge: hold (``at_goal``), first
   turning to face the person if they are off to the side, until the person is ``RESUME`` ahead again;
3. the path to the follow point, cut where it comes within ``CLOSE`` of the band's near edge round the person
   (a person who turned back towards the body is not driven into); round anyone else in its first metre.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from lab.planning import GeodesicField
from lab.protocols import Oracle
from lab.tasks.route import arc_length, leg, wall_cost
from lab.tasks.visibility import DEFAULT_RIG
from scenes import people

BEHIND = 0.5  # [m] of trail behind the progress searched for the body's nearest point (and all of it ahead)
CUT_AHEAD = 1.5  # [m] of path checked for coming too close to the person
LEAD = 0.2  # [m] the path starts this far ahead of the nearest trail point
ARRIVED = 0.3  # [m] of path left that counts as at the follow point
RESUME = 0.8  # [m] of path the person must open up again before a waiting follower drives on
CLOSE = 0.1  # [m] above the band's near edge the follower stops closing in
FACING_MARGIN = math.radians(12.0)  # the person must be this far inside the camera's half FoV to count as faced
LOOK_AHEAD = 1.0  # [m] of path checked for someone standing in the way
BLOCK_MARGIN = 0.2  # [m] beyond touching that counts as in the way
YIELD_AFTER = 0.3  # [s] of the person waiting for the body before it steps aside
YIELD_REACH = 2.5  # [m] farthest the body goes to step aside
YIELD_CLEAR = 1.5  # [m] the person walks on before the body stops stepping aside
SHORTCUT_STRIDE = 4  # trail points skipped between the shortcut tests (every 0.2 m)


class FollowOracle(Oracle):
    """Oracle interface over a :class:`lab.tasks.tracking.TrackingTask`'s target trail (see the module doc)."""

    def __init__(self, task: Any) -> None:
        self.task = task
        self.success_radius = task.success_radius
        self.progress = 0.0  # [m] along the trail
        cams = (task.rig or DEFAULT_RIG).cameras
        self.half_fov = min(c.hfov for c in cams) / 2 - FACING_MARGIN
        clearance = task.scene.clearance_map
        self.body_free = clearance > task.body_radius
        self.body_cost = wall_cost(clearance, task.body_radius)
        self._cache: tuple[tuple, tuple[bool, np.ndarray]] | None = None
        self._aside_goal: tuple[int, int] | None = None  # where it steps aside to
        self._aside_since: tuple[np.ndarray, float] = (np.zeros((1, 2)), 0.0)  # the person's leg and progress then
        self.waiting = False  # holding at the follow point

    # -- the decision
    def _decide(self, xy: np.ndarray) -> tuple[bool, np.ndarray]:
        """``(hold, path)`` for a body at ``xy`` now (cached per position and time: path and at_goal agree)."""
        here = np.asarray(xy, dtype=float)[:2]
        key = (*np.round(here, 6), self.task._t)
        if self._cache is None or self._cache[0] != key:
            self._cache = (key, self._plan(here))
        return self._cache[1]

    def _plan(self, here: np.ndarray) -> tuple[bool, np.ndarray]:
        task, cfg = self.task, self.task.cfg
        person = task.target.position
        d = float(np.linalg.norm(person - here))
        if self._yielding(here):
            aside = self._yield_path(here)
            if aside is not None and float(arc_length(aside)[-1]) > ARRIVED:
                return False, aside
            if aside is not None:  # stepped aside: watch them pass
                return self._hold_facing(here, d)
        path = self._trail_path(here)
        left = float(arc_length(path)[-1])
        # Wait at the follow point until the person is RESUME ahead again: no creeping after every step they take.
        self.waiting = d <= cfg.band[0] + CLOSE or left <= (RESUME if self.waiting else ARRIVED)
        if self.waiting:
            return self._hold_facing(here, d)
        if self._blocked(path):
            detour = self._detour(path)
            return (True, here[None, :]) if detour is None else (False, detour)
        return False, path

    def _yielding(self, here: np.ndarray) -> bool:
        """Whether to step aside: from when the person has waited ``YIELD_AFTER`` for the body until they are
        walking again at ``band[0] + CLOSE`` or more from it, or walked ``YIELD_CLEAR`` on."""
        w = self.task.target
        if self._aside_goal is None and w.waited <= YIELD_AFTER:
            return False
        if self._aside_goal is None:
            self._aside_since = (w.path, w.along)
            return True
        same_leg = self._aside_since[0] is w.path
        walked = w.along - self._aside_since[1] if same_leg else YIELD_CLEAR
        far = float(np.linalg.norm(w.position - here)) >= self.task.cfg.band[0] + CLOSE
        if w.waited == 0.0 and (walked >= YIELD_CLEAR or (far and walked > 0.3)):
            self._aside_goal = None
            return False
        return True

    def _hold_facing(self, here: np.ndarray, d: float) -> tuple[bool, np.ndarray]:
        """Hold where the body is, once it faces the person; until then a step that turns it to them."""
        if abs(self.task.bearing(self.task._pose)) <= self.half_fov:
            return True, here[None, :]
        d_vec = self.task.target.position - here
        return False, np.vstack([here, here + 0.05 * d_vec / max(d, 1e-9)])

    def _trail_path(self, here: np.ndarray) -> np.ndarray:
        """``here``, then where to go: straight towards the person, to ``follow_distance`` from them, where a
        free line leads there; else the trail from just past the body's progress to the follow point (corners
        cut where a free line reaches), stopping where its next metres come close to the person."""
        cfg = self.task.cfg
        pts = np.array(self.task.trail)
        s = arc_length(pts)
        # The nearest trail point not behind the progress: after a shortcut that may lie well ahead of it.
        window = np.flatnonzero(s >= self.progress - BEHIND)
        k = int(window[np.argmin(np.linalg.norm(pts[window] - here, axis=1))])
        self.progress = max(self.progress, float(s[k]))
        s_follow = float(s[-1]) - cfg.follow_distance
        person = self.task.target.position
        gap = float(np.linalg.norm(person - here))
        if self._free_line(here, person, self.task.walk_free):  # in the open: straight at them, camera on them
            if gap <= cfg.follow_distance:
                return here[None, :]
            return np.vstack([here, person - cfg.follow_distance * (person - here) / gap])
        end = np.array([np.interp(s_follow, s, pts[:, i]) for i in range(2)])
        ahead = np.flatnonzero((s > self.progress + LEAD) & (s < s_follow))
        if self._free_line(here, end, self.task.walk_free):
            ahead = ahead[:0]
        else:
            for j in ahead[::-SHORTCUT_STRIDE]:
                if self._free_line(here, pts[j], self.task.walk_free):
                    ahead = ahead[ahead >= j]
                    break
        path = np.vstack([here, pts[ahead], end]) if s_follow > self.progress else here[None, :]
        # Cut where the next metres come close to the person (who may have turned back towards the body).
        soon = arc_length(path)[1:] <= CUT_AHEAD
        near = soon & (np.linalg.norm(path[1:] - self.task.target.position, axis=1) < cfg.band[0] + CLOSE)
        return path[: int(np.argmax(near)) + 1] if near.any() else path

    def _face(self, here: np.ndarray) -> np.ndarray:
        """A 5 cm step towards the person: the expert turns on the spot (or nearly) to face them."""
        d = self.task.target.position - here
        return np.vstack([here, here + 0.05 * d / max(float(np.linalg.norm(d)), 1e-9)])

    def _free_line(self, a: np.ndarray, b: np.ndarray, free: np.ndarray) -> bool:
        """True when the straight line ``a -> b`` [m] runs through ``free`` cells, sampled every half cell."""
        grid = self.task.scene.occupancy
        n = max(2, math.ceil(float(np.linalg.norm(b - a)) / (0.5 * grid.resolution)) + 1)
        cells = grid.to_cell(a[None, :] + np.linspace(0.0, 1.0, n)[:, None] * (b - a)[None, :])
        return bool(free[cells[:, 0], cells[:, 1]].all())

    def _people_free(self, people_xy: list[np.ndarray], margin: float = BLOCK_MARGIN) -> np.ndarray:
        """The body's free cells minus discs round ``people_xy`` it must not touch, ``margin`` beyond touching."""
        xs, ys = self.task.scene.occupancy.cell_centres()
        free = self.body_free.copy()
        reach = self.task.body_radius + people.RADIUS + margin
        for p in people_xy:
            free &= np.hypot(xs - p[0], ys - p[1]) > reach
        return free

    def _blocked(self, path: np.ndarray) -> bool:
        """True when a distractor stands within reach of the path's first ``LOOK_AHEAD`` metres."""
        near = path[arc_length(path) <= LOOK_AHEAD]
        reach = self.task.body_radius + people.RADIUS + BLOCK_MARGIN
        return any(float(np.min(np.linalg.norm(near - w.position, axis=1))) < reach for w in self.task.distractors)

    def _detour(self, path: np.ndarray) -> np.ndarray | None:
        """``path`` re-planned round the distractors, to its last point clear of them; None when they close the
        way. Where the body already stands within the margin of someone, only touching them is ruled out."""
        grid, here = self.task.scene.occupancy, path[0]
        others = [w.position for w in self.task.distractors]
        for margin in (BLOCK_MARGIN, 0.05):
            free = self._people_free(others, margin)
            cell = grid.to_cell(here)
            if not free[cell[0], cell[1]]:
                continue
            cells = grid.to_cell(path[1:])
            clear = np.flatnonzero(free[cells[:, 0], cells[:, 1]])
            if len(clear) == 0:
                return None
            return leg(grid, free, self.body_cost, here, path[1 + int(clear[-1])])
        return None

    def _yield_path(self, here: np.ndarray) -> np.ndarray | None:
        """A path out of the person's way, round them: to the free cell within ``YIELD_REACH`` [m] (along the
        floor) that keeps farthest from the next metres of their leg, preferring near ones; the choice is kept
        until the person walks on. None when no such cell is free."""
        task, grid = self.task, self.task.scene.occupancy
        w = task.target
        free = self._people_free([w.position])
        cell = grid.to_cell(here)
        if not free[cell[0], cell[1]]:
            return None
        field = GeodesicField(grid, free, cell[None, :], cell_cost=self.body_cost)
        if self._aside_goal is None or not np.isfinite(field.distance[self._aside_goal]):
            xs, ys = grid.cell_centres()
            away = np.hypot(xs - w.position[0], ys - w.position[1]) >= task.cfg.band[0] + CLOSE
            upcoming = w.path[(w.s >= w.along) & (w.s <= w.along + 3.0)]
            cand = np.argwhere((field.distance >= 0.5) & (field.distance <= YIELD_REACH) & away)
            if len(cand) == 0 or len(upcoming) == 0:
                return None
            pts = grid.to_world(cand)
            gap = np.min(np.linalg.norm(pts[:, None, :] - upcoming[None, ::4, :], axis=-1), axis=1)
            score = np.minimum(gap, 1.5) - 0.2 * field.distance[cand[:, 0], cand[:, 1]]
            self._aside_goal = tuple(int(v) for v in cand[int(np.argmax(score))])
        cells = field.path_cells(grid.to_world(np.array(self._aside_goal)))[::-1]
        return np.vstack([here, grid.to_world(cells)])

    # -- the oracle interface
    def path(self, xy: np.ndarray) -> np.ndarray:
        """The trail ``(K, 2)`` [m] from ``xy`` to the follow point (just ``xy`` while holding)."""
        return self._decide(xy)[1]

    def at_goal(self, xy: np.ndarray) -> bool:
        """True where the expert should hold (the stop plan, which the task lets the body wait with)."""
        return self._decide(xy)[0]

    def distance(self, xy: np.ndarray) -> float:
        """Planar distance [m] to the target."""
        return self.task.distance_to_goal(xy)

    def in_goal(self, xy: np.ndarray) -> bool:
        return self.task.in_goal(xy)

    def shortest_path(self, xy: np.ndarray) -> np.ndarray:
        """The target's trail (what the follower should drive)."""
        return np.array(self.task.trail)

    def shortest_path_length(self, xy: np.ndarray) -> float:
        """SPL's ``l`` [m] for a follower: the trail's length up to the follow point, what a perfect follower
        drives."""
        return max(float(arc_length(np.array(self.task.trail))[-1]) - self.task.cfg.follow_distance, 0.0)
