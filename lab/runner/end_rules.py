"""How an episode ends: a list of rules, each looking at the step just taken (Drake's monitor idea).

After every control step the loop asks the rules in order; the first that returns ``(Outcome, reason)`` ends
the episode with it. :func:`diverged` is asked before anything else sees the new state (a NaN pose must not
reach the task's geodesic lookups); the rules of :func:`end_rules` after the step is recorded. The two other
ends are events the task judges itself (:meth:`lab.protocols.Task.verdict`): the policy's stop plan and
``runner.max_time_s`` running out.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from lab.runner.steplog import StepLog
from lab.types import Outcome, RobotState

Verdict = tuple[Outcome, str]


@dataclass
class StepView:
    """What a rule sees after control step ``index``: the true state, contact, the log and the episode's parts."""

    index: int
    state: RobotState
    touching: bool
    log: StepLog
    task: Any
    robot: Any
    unreachable: tuple[str, float] | None = None  # (why, time to end) once a remote policy cannot be reached


EndRule = Callable[[StepView], Verdict | None]


def diverged(robot: Any, state: RobotState) -> Verdict | None:
    """The physics diverged (a non-finite wind, a blown-up contact): the body's own verdict if it has one, else
    crashed. Nothing downstream can judge a NaN pose, so the episode ends on its last finite state."""
    values = (state.t, *state.pose.as_array(), *state.velocity, state.yaw_rate)
    if all(math.isfinite(float(v)) for v in values):
        return None
    return robot.failure() or (Outcome.CRASHED, f"non-finite body state at t = {state.t:.2f} s")


def body_failure(view: StepView) -> Verdict | None:
    """The body's own verdict: crashed (UAV tilt), fell (legged), off the road (car)."""
    return view.robot.failure()


def collision(view: StepView) -> Verdict | None:
    """Touching anything but the floor (with ``runner.end_on_collision``)."""
    return (Outcome.COLLISION, f"collision at t = {view.state.t:.2f} s") if view.touching else None


def entered_goal(view: StepView) -> Verdict | None:
    """Inside the goal region, for tasks that need no stop plan."""
    task = view.task
    if not task.require_stop and task.in_goal(task.where(view.state.pose)):
        return Outcome.SUCCESS, "entered the goal region"
    return None


def unreachable_settled(view: StepView) -> Verdict | None:
    """The policy's server could not be reached: once braked and held, end saying why."""
    if view.unreachable is not None and view.state.t >= view.unreachable[1]:
        return Outcome.POLICY_UNREACHABLE, f"{view.unreachable[0]}; stopped safely"
    return None


def stuck(stuck_steps: int, steps_per_plan: int, stuck_distance: float, stuck_time_s: float) -> EndRule:
    """Stuck: the body stayed near where it was a window ago all through the window (checked once a plan).

    Not the net displacement alone, which a body exploring into a dead end and back (or round a loop) also
    zeroes.
    """

    def rule(view: StepView) -> Verdict | None:
        log = view.log
        if len(log.executed) <= stuck_steps or (view.index + 1) % steps_per_plan:
            return None
        window = np.asarray(log.executed[-1 - stuck_steps :])[:, : view.task.dims]
        moved = float(np.max(np.linalg.norm(window - window[0], axis=1)))
        if moved < stuck_distance:
            return Outcome.STUCK, f"stayed within {moved:.2f} m for the last {stuck_time_s:g} s"
        return None

    return rule


def end_rules(runner: Any, dt: float, steps_per_plan: int) -> list[EndRule]:
    """The rules of the ``runner`` section, in the order they are asked."""
    rules: list[EndRule] = [body_failure]
    if runner.end_on_collision:
        rules.append(collision)
    rules += [entered_goal, unreachable_settled]
    rules.append(stuck(round(runner.stuck_time_s / dt), steps_per_plan, runner.stuck_distance, runner.stuck_time_s))
    return rules


def first_verdict(rules: list[EndRule], view: StepView) -> Verdict | None:
    """The first rule's verdict, or None when every rule lets the episode go on."""
    for rule in rules:
        verdict = rule(view)
        if verdict is not None:
            return verdict
    return None
