"""Server-side sessions: one NavFoM history (frame cache + BATS) per session, one shared model.

A session is what :class:`lab.navfom.policy.NavFoMPolicy` keeps over an episode. All sessions share the one
loaded model, and every model call runs under one lock: a CPU or GPU runs one forward pass well, several at once
only slower, and the policy's history must not be appended to twice at once. Decoding happens before the lock,
in parallel.

Lifetime: created by a request with ``reset``; dropped after ``ttl_s`` idle, on ``DELETE``, or when a ``reset``
replaces it. At most ``max_sessions`` live at once; a new one beyond that is refused (503) rather than
evicting a live one, so one client cannot push out the others' histories.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from lab.navfom.policy_config import NavFoMPolicyConfig
from lab.types import Family, Observation, Rig


class SessionError(Exception):
    """A request the session state cannot serve; carries its HTTP status and error code."""

    status = 400
    code = "session_error"


class UnknownSessionError(SessionError):
    """No such session (never created, expired, deleted, or the server restarted): resend with ``reset``."""

    status = 404
    code = "unknown_session"


class SessionConflictError(SessionError):
    """A step out of order, or a rig, family or instruction that differs from the session's."""

    status = 409
    code = "session_conflict"


class SessionLimitError(SessionError):
    """The server holds ``max_sessions`` live sessions already."""

    status = 503
    code = "session_limit"


@dataclass
class StepResult:
    """One answered step, as cached for a repeated request."""

    step: int
    t_obs: float
    points: np.ndarray  # (8, 4) [m, rad]
    valid: tuple[bool, bool, bool, bool]
    inference_ms: float
    history: int
    tokens: int


@dataclass
class Session:
    """One client's episode: its policy state and what it was started with."""

    id: str
    policy: Any  # NavFoMPolicy sharing the server's model
    instruction: str
    family: Family
    azimuths: tuple[float, ...]
    last_used: float  # [s] monotonic clock
    steps: int = 0
    last: StepResult | None = None
    closed: bool = False  # replaced by a reset, deleted or expired while a request was on its way
    lock: threading.Lock = field(default_factory=threading.Lock)


class SessionStore:
    """The live sessions of a server.

    Args:
        model: the loaded NavFoM every session uses.
        policy_cfg: BATS settings (budget, eps, mode) of every session.
        max_sessions: live sessions allowed at once.
        ttl_s: idle time [s] after which a session is dropped.
        clock: monotonic time source [s] (tests pass a fake one).
    """

    def __init__(
        self,
        model: Any,
        policy_cfg: NavFoMPolicyConfig,
        max_sessions: int,
        ttl_s: float,
        clock: Callable[[], float] = time.monotonic,
    ) -> None:
        self.model = model
        self.policy_cfg = policy_cfg
        self.max_sessions = max_sessions
        self.ttl_s = ttl_s
        self.clock = clock
        self.model_lock = threading.Lock()
        self._lock = threading.Lock()  # guards _sessions only; never held during inference
        self._sessions: dict[str, Session] = {}

    def __len__(self) -> int:
        with self._lock:
            return len(self._sessions)

    def open(self, session_id: str, reset: bool, instruction: str, rig: Rig, family: Family, seed: int) -> Session:
        """The session a request belongs to; a ``reset`` (re)creates it.

        Raises:
            UnknownSessionError: no live session of that id and no ``reset``.
            SessionConflictError: the request's rig, family or instruction differs from the session's.
            SessionLimitError: creating it would exceed ``max_sessions``.
        """
        now = self.clock()
        with self._lock:
            self._expire(now)
            if not reset:
                session = self._sessions.get(session_id)
                if session is None:
                    raise UnknownSessionError(f"unknown session {session_id!r}: resend with reset (history is gone)")
                _check_same(session, instruction, rig, family)
                session.last_used = now
                return session
            old = self._sessions.pop(session_id, None)
            if old is not None:
                old.closed = True
            elif len(self._sessions) >= self.max_sessions:
                raise SessionLimitError(f"{self.max_sessions} sessions are live; retry later or end one with DELETE")
            session = Session(session_id, self._policy(instruction, rig, family, seed), instruction, family,
                              rig.azimuths, now)  # fmt: skip
            self._sessions[session_id] = session
            return session

    def close(self, session_id: str) -> bool:
        """Drop a session; False when there was none."""
        with self._lock:
            session = self._sessions.pop(session_id, None)
        if session is not None:
            session.closed = True
        return session is not None

    def act(self, session: Session, step: int | None, obs: Observation) -> tuple[StepResult, bool]:
        """Run the model on one observation of ``session``; returns the result and whether it came from the cache.

        Raises:
            UnknownSessionError: the session was closed while this request waited.
            SessionConflictError: ``step`` is neither the next step nor a repeat of the last one.
            PolicyError: the model produced no finite plan.
        """
        with session.lock:  # one step of a session at a time; other sessions only wait for the model
            if session.closed:
                raise UnknownSessionError(f"session {session.id!r} ended while the request waited: resend with reset")
            last = session.last
            if step is not None and last is not None and step == last.step and obs.t == last.t_obs:
                return last, True
            if step is not None and step != session.steps:
                raise SessionConflictError(
                    f"step {step} is out of order: session {session.id!r} expects {session.steps}"
                )
            history = session.policy.history_length
            with self.model_lock:
                t0 = time.perf_counter()
                wp = session.policy.act(obs)
                ms = 1e3 * (time.perf_counter() - t0)
            result = StepResult(session.steps, obs.t, wp.points, wp.valid, ms, history, session.policy.last_tokens)
            session.steps += 1
            session.last = result
            session.last_used = self.clock()
            return result, False

    def _policy(self, instruction: str, rig: Rig, family: Family, seed: int) -> Any:
        from lab.navfom.policy import NavFoMPolicy

        policy = NavFoMPolicy(self.policy_cfg, family, seed, model=self.model)
        policy.reset(instruction, rig)
        return policy

    def _expire(self, now: float) -> None:
        """Drop every session idle for longer than ``ttl_s`` (called with ``_lock`` held)."""
        stale = [sid for sid, s in self._sessions.items() if now - s.last_used > self.ttl_s]
        for sid in stale:
            self._sessions.pop(sid).closed = True


def _check_same(session: Session, instruction: str, rig: Rig, family: Family) -> None:
    if family != session.family:
        raise SessionConflictError(f"session {session.id!r} is for family {session.family.value}, not {family.value}")
    if len(rig) != len(session.azimuths) or not np.allclose(rig.azimuths, session.azimuths, atol=1e-9):
        raise SessionConflictError(f"session {session.id!r} was started with cameras at {session.azimuths} rad")
    if instruction != session.instruction:
        raise SessionConflictError(f"session {session.id!r} was started with another instruction; reset to change it")
