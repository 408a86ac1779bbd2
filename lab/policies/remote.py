"""The ``remote`` policy: NavFoM on a policy server (``navlab serve``) over HTTP, as the paper deploys it.

Each episode is one server-side session: the server keeps the frame history and runs BATS, the robot sends
only the current frames (JPEG, or lossless PNG), the instruction and the observation time, and gets back 8
waypoints for that time. The policy itself is synchronous; ``lab.runner.execution`` calls it from a
background thread so the body keeps moving while a request is in flight.

Failures: a server that cannot be reached after the client's retries raises
:class:`lab.policies.base.PolicyUnreachableError` (the runner brakes to rest and ends the episode as
``policy_unreachable``); a server that answers with an error raises :class:`PolicyError`. A server that no
longer knows the session (it restarted, or the session idled past its TTL) gets the same observation again
with ``reset``: the session starts over from that frame, its earlier history lost, and the episode goes on
(``remote_sessions_recreated`` counts it).
"""

from __future__ import annotations

import math
import secrets
import uuid
import weakref
from typing import Any

import numpy as np

from lab.policies.base import PolicyError, PolicyUnreachableError
from lab.policies.config import RemotePolicyConfig
from lab.protocols import Policy
from lab.types import NUM_WAYPOINTS, VALID_DIMS, Family, Observation, Rig, Waypoints


class RemotePolicy(Policy):
    """Plans by asking a policy server; without ``cfg.url`` it first serves ``cfg.local`` on loopback.

    Args:
        cfg: the policy's config section.
        family: the body's family (each observation says it again; the server scales by it).
        seed: the episode seed, sent on each session's reset (it seeds BATS's Bernoulli draws server-side).
    """

    # act() reads only its observation and its session: the asynchronous planner may run it in a background
    # thread while the world moves on (lab.runner.execution).
    concurrent = True

    def __init__(self, cfg: RemotePolicyConfig, family: Family, seed: int) -> None:
        from lab.serve.auth import TokenError, read_token
        from lab.serve.client import PolicyClient

        self.cfg, self.family, self.seed = cfg, family, seed
        local = None
        if cfg.url is None:
            token = secrets.token_urlsafe(32)
            local = _start_local(cfg, token)
            url = local.url
        else:
            try:
                token = read_token(cfg.token_file, cfg.token_env)
            except TokenError as exc:
                raise PolicyError(str(exc)) from None
            url = cfg.url
        self.url = url
        self.client = PolicyClient(url, token, cfg.timeout_s, cfg.retries, cfg.backoff_s)
        # Release the connection and any loopback server even when nobody calls close().
        self._release = weakref.finalize(self, _release, self.client, local)
        self._session: str | None = None
        self._instruction = ""
        self._step = 0  # next step index of the session
        self._retries0 = 0
        self.sessions_recreated = 0
        self.inference_ms: list[float] = []  # server-reported model time of every answer [ms]
        self.server_ms: list[float] = []  # server-reported handler time (decode, queue, model) [ms]

    def reset(self, instruction: str, rig: Rig, oracle: Any = None) -> None:
        """Start a new session for a new episode (the server creates it with the first observation)."""
        if self._session is not None:
            self.client.end_session(self._session)
        self._session = f"navlab-{uuid.uuid4().hex}"  # unique across robots sharing a server
        self._instruction = instruction
        self._step = 0
        self._retries0 = self.client.retries_used
        self.sessions_recreated = 0
        self.inference_ms = []
        self.server_ms = []

    def act(self, observation: Observation) -> Waypoints:
        """Send the observation, return the server's plan for it (body frame at ``observation.pose``)."""
        from lab.serve.client import ServerRejectedError, ServerUnreachableError, UnknownSessionError

        if self._session is None:
            raise PolicyError("reset() must be called before act()")
        if len(observation.frames) != len(observation.rig):
            raise PolicyError(f"{len(observation.frames)} frames for a rig of {len(observation.rig)} cameras")
        cameras = self._cameras(observation)  # encoded once, reused if the session must start over
        try:
            try:
                out = self.client.act(self._payload(observation, cameras))
            except UnknownSessionError:
                self.sessions_recreated += 1
                self._step = 0
                out = self.client.act(self._payload(observation, cameras))
        except ServerUnreachableError as exc:
            raise PolicyUnreachableError(str(exc)) from None
        except ServerRejectedError as exc:
            raise PolicyError(f"policy server: {exc}") from None
        points = _points(out, observation.t)
        self._step += 1
        self.inference_ms.append(float(out.get("inference_ms", math.nan)))
        self.server_ms.append(float(out.get("server_ms", math.nan)))
        return Waypoints(points, VALID_DIMS[observation.family], observation.pose, observation.t)

    def episode_stats(self) -> dict[str, float]:
        """Figures of this episode's session for the episode record."""
        ms = np.asarray(self.inference_ms, dtype=float)
        return {
            "remote_inference_ms_p50": float(np.median(ms)) if len(ms) else 0.0,
            "remote_retries": float(self.client.retries_used - self._retries0),
            "remote_sessions_recreated": float(self.sessions_recreated),
        }

    def close(self) -> None:
        """End the session, close the connection, stop the loopback server if this policy started one."""
        if self._session is not None:
            self.client.end_session(self._session)
            self._session = None
        self._release()

    def _cameras(self, obs: Observation) -> list[dict[str, Any]]:
        from lab.serve import codec

        out = []
        for cam, frame in zip(obs.rig.cameras, obs.frames, strict=True):
            data = codec.encode(frame.rgb, self.cfg.encoding, self.cfg.jpeg_quality)
            out.append(
                {
                    "phi": cam.phi, "height": cam.height, "pitch": cam.pitch, "hfov": cam.hfov,
                    "width": int(frame.rgb.shape[1]), "height_px": int(frame.rgb.shape[0]),
                    "image": {"format": self.cfg.encoding, "data": codec.to_base64(data)},
                }
            )  # fmt: skip
        return out

    def _payload(self, obs: Observation, cameras: list[dict[str, Any]]) -> dict[str, Any]:
        return {
            "session_id": self._session,
            "step": self._step,
            "reset": self._step == 0,
            "seed": int(self.seed) % 2**63,
            "t_obs": float(obs.t),
            "instruction": self._instruction,
            "family": obs.family.value,
            "cameras": cameras,
        }


def _points(out: dict[str, Any], t_obs: float) -> np.ndarray:
    """The answer's waypoints as a checked ``(8, 4)`` array; the answer must be for this observation."""
    if out.get("t_obs") != float(t_obs):
        raise PolicyError(f"policy server answered t_obs {out.get('t_obs')} for an observation at {t_obs}")
    try:
        points = np.asarray(out["waypoints"], dtype=float)
    except (KeyError, TypeError, ValueError):
        raise PolicyError("policy server answer has no usable waypoints") from None
    if points.shape != (NUM_WAYPOINTS, 4) or not np.isfinite(points).all():
        raise PolicyError(f"policy server sent waypoints of shape {points.shape}, or non-finite ones")
    return points


def _start_local(cfg: RemotePolicyConfig, token: str) -> Any:
    """A loopback server with ``cfg.local``'s model, in a thread of this process."""
    from lab.serve.server import LoopbackServer, ServeError, build_app

    try:
        app, _ = build_app(cfg.local, token)
        return LoopbackServer(app).start()
    except ServeError as exc:
        raise PolicyError(str(exc)) from None


def _release(client: Any, local: Any) -> None:
    client.close()
    if local is not None:
        local.stop()
