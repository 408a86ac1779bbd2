"""People walking about a scene: random collision-free routes at a steady human pace, yielding to others.

A :class:`Walker` walks legs between random free points of the floor, each in another room than the last (so a
person goes about the flat, not round in one room), each leg a clearance-aware grid path
(:func:`lab.tasks.route.leg`) smoothed into a human-looking line, at its own speed [m/s]. It keeps its next leg
roughly in the direction it faces (no sudden about-turns), turns its body at a bounded rate, and yields: it
waits while its next step would bring it within reach of someone else (the robot, other people), and after
``WAIT_REPLAN`` seconds of waiting picks a new leg leading away from whoever blocks it. Before waiting it tries
to walk round them (the rest of its leg re-planned with a disc round them blocked), as people do.
"""

from __future__ import annotations

import math

import numpy as np

from lab.tasks.route import arc_length, leg
from lab.types import OccupancyGrid, wrap_angle

MIN_LEG = 2.0  # [m] straight-line length of a leg at least
WAIT_REPLAN = 1.5  # [s] of waiting before a blocked walker turns away
DETOUR_EVERY = 0.5  # [s] between tries at walking round someone in the way
TURN_RATE = 3.0  # [rad/s] how fast a walker turns its body
SMOOTH = 7  # grid points of the moving average that rounds a leg's corners
FORWARD = 0.0  # cos of the largest angle between a walker's heading and its next leg's first direction
LEG_TRIES = 30
LOOK = 0.3  # [m] ahead along its leg a walker looks for people in its way
RETRY = 1.0  # [s] between tries at a new leg when none was found


def smooth(path: np.ndarray, window: int = SMOOTH) -> np.ndarray:
    """Moving average of a polyline ``(K, 2)``, both ends kept: the grid staircase becomes a walkable line."""
    if len(path) <= window:
        return path
    pad = window // 2
    padded = np.pad(path, ((pad, pad), (0, 0)), mode="edge")
    kernel = np.ones(window) / window
    out = np.stack([np.convolve(padded[:, i], kernel, mode="valid") for i in range(2)], axis=1)
    out[0], out[-1] = path[0], path[-1]
    return out


class Walker:
    """One person's motion: position ``(2,)`` [m], heading [rad] and the leg being walked.

    Args:
        grid: the occupancy grid.
        free: cells a walker may stand on (clearance above its own and the follower's radius).
        cost: per-cell path cost (keeps legs off walls).
        rng: the walker's own generator.
        speed: walking speed [m/s].
        position: start ``(2,)`` [m].
        heading: start heading [rad].
        goals: where legs may end, in groups (one per room: a leg leads to another room than the last).
    """

    def __init__(
        self,
        grid: OccupancyGrid,
        free: np.ndarray,
        cost: np.ndarray,
        rng: np.random.Generator,
        speed: float,
        position: np.ndarray,
        heading: float,
        goals: list[np.ndarray],
    ) -> None:
        self.grid, self.free, self.cost, self.rng = grid, free, cost, rng
        self.goals = [g for g in goals if len(g)]
        if not self.goals:
            raise ValueError("a walker needs somewhere to walk to")
        self.speed = float(speed)
        self.position = np.asarray(position, dtype=float).copy()
        self.heading = float(heading)
        self.region = -1  # the goal group of the leg being walked
        self.path = self.position[None, :].copy()
        self.s = np.zeros(1)
        self.along = 0.0  # [m] walked along the current leg
        self.waited = 0.0  # [s] waiting for the way to clear
        self.retry = 0.0  # [s] until the next try at a new leg, after none was found
        self._next_detour = 0.0  # [s] of waiting at which to try again to walk round whoever is in the way

    def plan(self, away_from: np.ndarray | None = None) -> bool:
        """Start a new leg, to a goal of another group (another room) than the last: forward of the current
        heading, or leading away from ``away_from`` ``(2,)``.

        Returns:
            False when no leg was found (the walker stands still and tries again next step).
        """
        groups = [k for k in range(len(self.goals)) if k != self.region] or [0]
        for attempt in range(LEG_TRIES):
            region = groups[int(self.rng.integers(len(groups)))]
            goal = self.goals[region][int(self.rng.integers(len(self.goals[region])))]
            d = goal - self.position
            dist = float(np.linalg.norm(d))
            if dist < MIN_LEG:
                continue
            path = leg(self.grid, self.free, self.cost, self.position, goal)
            if path is None or len(path) < 3:
                continue
            path = smooth(path)
            first = path[min(len(path) - 1, 8)] - path[0]  # where the first 0.4 m lead
            first /= max(float(np.linalg.norm(first)), 1e-9)
            picky = attempt < LEG_TRIES // 2  # then any leg: at a dead end a person turns round
            if picky and away_from is not None:
                if float(first @ (self.position - away_from)) <= 0.0:
                    continue
            elif picky:  # onwards: neither the first steps nor the leg as a whole turn back
                ahead = np.array([math.cos(self.heading), math.sin(self.heading)])
                if float(first @ ahead) < FORWARD or float(d @ ahead) < FORWARD * dist:
                    continue
            self.path, self.s, self.along, self.waited, self.region = path, arc_length(path), 0.0, 0.0, region
            return True
        return False

    def _around(self, pos: np.ndarray, keep: float) -> bool:
        """Re-plan the rest of the leg round someone standing at ``pos`` [m], keeping ``keep`` [m] from them;
        False (the leg unchanged) when they close the way."""
        xs, ys = self.grid.cell_centres()
        free = self.free & (np.hypot(xs - pos[0], ys - pos[1]) > keep)
        cell = self.grid.to_cell(self.position)
        if not free[cell[0], cell[1]]:
            return False
        path = leg(self.grid, free, self.cost, self.position, self.path[-1])
        if path is None or len(path) < 3:
            return False
        self.path, self.along = smooth(path), 0.0
        self.s = arc_length(self.path)
        return True

    def _at(self, along: float) -> np.ndarray:
        return np.array([np.interp(along, self.s, self.path[:, i]) for i in range(2)])

    def step(self, dt: float, others: list[tuple[np.ndarray, float]]) -> None:
        """Walk ``dt`` [s] unless that brings it closer than ``keep`` [m] to some ``(position, keep)`` of
        ``others``; turn the body towards the direction of travel."""
        if self.retry > 0.0:  # no leg found lately: stand, and try again a little later (not every step)
            self.retry -= dt
            return
        if self.along >= self.s[-1] - 1e-9 and not self.plan():
            self.retry = RETRY
            return
        ahead = min(self.along + self.speed * dt, float(self.s[-1]))
        nxt = self._at(ahead)
        soon = self._at(min(self.along + LOOK, float(self.s[-1])))  # where the next steps lead, not the next cm
        for pos, keep in others:
            now, then = float(np.linalg.norm(self.position - pos)), float(np.linalg.norm(soon - pos))
            if then < keep and then < now:  # would walk towards someone already close: round them, or wait
                if self.waited >= self._next_detour:
                    self._next_detour = self.waited + DETOUR_EVERY
                    if self._around(pos, keep):
                        return
                self.waited += dt
                if self.waited >= WAIT_REPLAN:
                    self.plan(away_from=pos)
                return
        self.waited, self._next_detour = 0.0, 0.0
        move = nxt - self.position
        if float(np.linalg.norm(move)) > 1e-6:
            want = math.atan2(move[1], move[0])
            turn = float(wrap_angle(want - self.heading))
            self.heading = float(wrap_angle(self.heading + np.clip(turn, -TURN_RATE * dt, TURN_RATE * dt)))
        self.position, self.along = nxt, ahead
