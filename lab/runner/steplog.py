"""What an episode's loop accumulates: per control step (time, executed and reference poses, contact) and per
plan (timing status, planning time, observation time)."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from lab.types import RobotState


@dataclass
class StepLog:
    """The loop's running record; the measures (:mod:`lab.runner.measures`) turn it into metrics."""

    t: list[float] = field(default_factory=list)
    executed: list[np.ndarray] = field(default_factory=list)
    reference: list[np.ndarray] = field(default_factory=list)
    contact: list[bool] = field(default_factory=list)
    collisions: int = 0  # contact episodes (rising edges), not steps
    fallbacks: int = 0
    start_clipped: int = 0
    plan_ms: list[float] = field(default_factory=list)
    plan_t: list[float] = field(default_factory=list)  # [s] observation time of every plan
    render_s: float = 0.0
    status: dict[str, int] = field(default_factory=dict)
    stopped: bool = False
    plan_status: list[str] = field(default_factory=list)  # timing status of every timed plan, in order
    plan_flags: list[str] = field(default_factory=list)  # its flags, comma-joined ("start_velocity_clipped", ...)

    def record(self, state: RobotState, reference: np.ndarray, touching: bool) -> None:
        """One control step: the true state, the reference row ``(x, y, z, yaw)`` and whether the body touches."""
        self.collisions += int(touching and not (self.contact and self.contact[-1]))
        self.t.append(state.t)
        self.executed.append(state.pose.as_array())
        self.reference.append(reference)
        self.contact.append(touching)

    def count_plan(self, reference, ms: float) -> None:
        """One timed plan: its :class:`lab.timing.TimedReference` and the time [ms] timing it took."""
        self.plan_ms.append(ms)
        self.status[reference.status] = self.status.get(reference.status, 0) + 1
        self.fallbacks += int(reference.is_fallback)
        self.start_clipped += int("start_velocity_clipped" in reference.flags)
        self.plan_status.append(str(reference.status))
        self.plan_flags.append(",".join(reference.flags))
