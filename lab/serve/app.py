"""The policy server's FastAPI application (protocol ``navlab.v1``).

Endpoints:

- ``GET /health``: ``{"status": "ok", "protocol": "navlab.v1"}``. No token, so probes need no secret; it
  tells nothing else.
- ``GET /v1/metadata``: the model (source, config), BATS settings, families, waypoint layout, limits.
- ``POST /v1/act``: one observation (:class:`lab.serve.protocol.ActRequest`) in, its plan
  (:class:`lab.serve.protocol.ActResponse`) out.
- ``DELETE /v1/sessions/{session_id}``: end a session early (204; 404 when unknown).

Every ``/v1`` request needs ``Authorization: Bearer <token>``. Errors are JSON ``{"detail": one line,
"code": ...}``: 401 ``unauthorized``, 413 ``too_large`` (body or image pixels), 422 ``invalid`` (schema,
malformed JSON, too many cameras, image size not as declared), 400 ``bad_image``, 404 ``unknown_session``,
409 ``session_conflict``, 503 ``session_limit``, 500 ``model_error`` / ``internal_error``. A bad request
never disturbs the other sessions.
"""

from __future__ import annotations

import json
import logging
import time
from dataclasses import asdict, dataclass
from typing import Any

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse, Response

from lab.policies.base import PolicyError
from lab.serve import PROTOCOL, codec
from lab.serve.auth import bearer_ok
from lab.serve.protocol import ActRequest, ActResponse, CameraIn
from lab.serve.sessions import SessionError, SessionStore
from lab.types import ALPHA_TASK, NUM_WAYPOINTS, VALID_DIMS, Camera, Family, Frame, Observation, Pose, Rig

log = logging.getLogger("lab.serve")


@dataclass(frozen=True)
class ServerLimits:
    """What one request and the server as a whole may ask for."""

    max_body_bytes: int = 8 * 2**20  # [B] a request body (9 cameras of 1 MP JPEG fit)
    max_pixels: int = 2048 * 2048  # [px] one image, checked from its header before decoding
    max_cameras: int = 9  # the paper trains with a front camera plus up to 8 others
    max_sessions: int = 256
    session_ttl_s: float = 300.0  # [s] idle time after which a session is dropped


class ApiError(Exception):
    """An error answered as ``{"detail", "code"}`` with an HTTP status."""

    def __init__(self, status: int, code: str, detail: str) -> None:
        super().__init__(detail)
        self.status, self.code, self.detail = status, code, detail


def _error(status: int, code: str, detail: str, headers: dict[str, str] | None = None) -> JSONResponse:
    return JSONResponse({"detail": detail, "code": code}, status_code=status, headers=headers)


class Guard:
    """ASGI middleware in front of the app: the bearer token, then the body size, before any parsing.

    The token is checked before a byte of the body is read, and the body is counted while it streams in, so
    neither an unauthenticated client nor a chunked upload without ``Content-Length`` can make the server
    buffer more than ``max_body`` bytes.
    """

    def __init__(self, app: Any, token: str, max_body: int) -> None:
        self.app, self.token, self.max_body = app, token.encode(), max_body

    async def __call__(self, scope: dict, receive: Any, send: Any) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        headers = dict(scope["headers"])
        if scope["path"].startswith("/v1/") and not bearer_ok(headers.get(b"authorization"), self.token):
            await _send(send, 401, "unauthorized", "missing or wrong bearer token", [(b"www-authenticate", b"Bearer")])
            return
        length = headers.get(b"content-length")
        if length is not None and (not length.isdigit() or int(length) > self.max_body):
            await _send(send, 413, "too_large", f"request body over the limit of {self.max_body} bytes")
            return
        body = bytearray()
        while True:
            message = await receive()
            if message["type"] == "http.disconnect":
                return
            body += message.get("body", b"")
            if len(body) > self.max_body:
                await _send(send, 413, "too_large", f"request body over the limit of {self.max_body} bytes")
                return
            if not message.get("more_body", False):
                break
        replayed = False

        async def replay() -> dict:
            nonlocal replayed
            if replayed:
                return await receive()
            replayed = True
            return {"type": "http.request", "body": bytes(body), "more_body": False}

        await self.app(scope, replay, send)


async def _send(send: Any, status: int, code: str, detail: str, extra: list | None = None) -> None:
    payload = json.dumps({"detail": detail, "code": code}).encode()
    headers = [(b"content-type", b"application/json"), (b"content-length", str(len(payload)).encode())]
    # Connection: close: the client may still be sending a body the server will not read.
    await send({"type": "http.response.start", "status": status, "headers": [*headers, *(extra or []),
                (b"connection", b"close")]})  # fmt: skip
    await send({"type": "http.response.body", "body": payload})


def _validation_message(exc: RequestValidationError) -> str:
    """The first schema error as ``path: reason`` (``cameras.0.phi: Input should be a finite number``)."""
    errors = exc.errors()
    if not errors:
        return "invalid request"
    first = errors[0]
    loc = [str(p) for p in first.get("loc", ())]
    if loc and loc[0] == "body":
        loc = loc[1:]
    if first.get("type") == "json_invalid":
        where = "body"
        reason = f"malformed JSON ({first.get('ctx', {}).get('error', 'cannot parse')})"
    else:
        where, reason = ".".join(loc) or "body", first.get("msg", "invalid")
    more = f" (+{len(errors) - 1} more)" if len(errors) > 1 else ""
    return f"{where}: {reason}{more}"


def _frames(cameras: list[CameraIn], limits: ServerLimits) -> tuple[tuple[Frame, ...], Rig]:
    """Decode every camera's image and build the rig (the lab's Camera checks its own ranges)."""
    if len(cameras) > limits.max_cameras:
        raise ApiError(422, "invalid", f"cameras: {len(cameras)} given, at most {limits.max_cameras}")
    frames, rig = [], []
    for i, cam in enumerate(cameras):
        try:
            rgb = codec.decode(codec.from_base64(cam.image.data), cam.image.format, limits.max_pixels)
        except codec.ImageTooLargeError as exc:
            raise ApiError(413, "too_large", f"cameras.{i}.image: {exc}") from None
        except codec.ImageError as exc:
            raise ApiError(400, "bad_image", f"cameras.{i}.image: {exc}") from None
        h, w = rgb.shape[:2]
        if (cam.width is not None and cam.width != w) or (cam.height_px is not None and cam.height_px != h):
            raise ApiError(422, "invalid", f"cameras.{i}: image is {w}x{h}, declared {cam.width}x{cam.height_px}")
        frames.append(Frame(rgb))
        rig.append(Camera(phi=cam.phi, height=cam.height, pitch=cam.pitch, hfov=cam.hfov, width=w, height_px=h))
    return tuple(frames), Rig(tuple(rig))


def create_app(store: SessionStore, token: str, limits: ServerLimits, model_info: dict[str, Any]) -> Any:
    """The ASGI application: the FastAPI app behind its :class:`Guard`.

    Args:
        store: the sessions, holding the loaded model.
        token: the bearer token every ``/v1`` request must carry.
        limits: request and server limits.
        model_info: what ``/v1/metadata`` says of the model's origin (preset and seed, or checkpoint).
    """
    app = FastAPI(title="NavFoM policy server", docs_url=None, redoc_url=None, openapi_url=None)

    @app.exception_handler(RequestValidationError)
    async def _invalid(request: Request, exc: RequestValidationError) -> JSONResponse:
        return _error(422, "invalid", _validation_message(exc))

    @app.exception_handler(ApiError)
    async def _api(request: Request, exc: ApiError) -> JSONResponse:
        return _error(exc.status, exc.code, exc.detail)

    @app.exception_handler(SessionError)
    async def _session(request: Request, exc: SessionError) -> JSONResponse:
        return _error(exc.status, exc.code, str(exc), {"retry-after": "1"} if exc.status == 503 else None)

    @app.exception_handler(PolicyError)
    async def _model(request: Request, exc: PolicyError) -> JSONResponse:
        return _error(500, "model_error", str(exc))

    @app.get("/health")
    def health() -> dict[str, str]:
        return {"status": "ok", "protocol": PROTOCOL}

    @app.get("/v1/metadata")
    def metadata() -> dict[str, Any]:
        cfg = store.policy_cfg
        return {
            "protocol": PROTOCOL,
            "model": {**model_info, "config": store.model.config.model_dump(mode="json")},
            "policy": {
                "budget": cfg.budget if cfg.budget is not None else store.model.config.budget,  # what BATS uses
                "eps": cfg.eps,
                "bats_mode": cfg.bats_mode,
            },
            "families": [f.value for f in Family],
            "num_waypoints": NUM_WAYPOINTS,
            "waypoint_columns": ["x", "y", "z", "yaw"],
            "valid_dims": {f.value: list(VALID_DIMS[f]) for f in Family},
            # the served model's own scales: a checkpoint trained with `alpha_task: fit` has the data's, not the paper's
            "alpha_task": {f.value: list(store.model.config.alpha_task.get(f.value, ALPHA_TASK[f])) for f in Family},
            "encodings": ["jpeg", "png"],
            "limits": asdict(limits),
            "sessions": len(store),
        }

    @app.post("/v1/act")
    def act(req: ActRequest) -> JSONResponse:  # a plain def: FastAPI runs it in its thread pool
        try:
            return _act(req)
        except (ApiError, SessionError, PolicyError):
            raise
        except Exception as exc:  # a bug or a model failure on odd input: this request fails, the server goes on
            log.exception("internal error on /v1/act")  # the trace goes to the server log only
            first = str(exc).splitlines()[0] if str(exc) else ""
            raise ApiError(500, "internal_error", f"{type(exc).__name__}: {first}") from None

    def _act(req: ActRequest) -> JSONResponse:
        t0 = time.perf_counter()
        frames, rig = _frames(req.cameras, limits)
        session = store.open(req.session_id, req.reset, req.instruction, rig, req.family, req.seed)
        obs = Observation(req.t_obs, frames, req.instruction, rig, Pose(), req.family)
        result, cached = store.act(session, req.step, obs)
        server_ms = 1e3 * (time.perf_counter() - t0)
        out = ActResponse(
            session_id=req.session_id,
            step=result.step,
            t_obs=result.t_obs,
            waypoints=result.points.tolist(),
            valid=list(result.valid),
            inference_ms=result.inference_ms,
            server_ms=server_ms,
            history=result.history,
            tokens=result.tokens,
            session_created=req.reset,
            cached=cached,
        )
        timing = f"inference;dur={result.inference_ms:.3f}, total;dur={server_ms:.3f}"
        return JSONResponse(out.model_dump(), headers={"server-timing": timing})

    @app.delete("/v1/sessions/{session_id}", status_code=204)
    def end_session(session_id: str) -> Response:
        if not store.close(session_id):
            raise ApiError(404, "unknown_session", f"unknown session {session_id!r}")
        return Response(status_code=204)

    return Guard(app, token, limits.max_body_bytes)
