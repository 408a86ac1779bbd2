"""The policy server over real HTTP on loopback: token, limits, validation, sessions, and staying up."""

from __future__ import annotations

import json
import time

import httpx
import numpy as np
import pytest

from lab.serve import PROTOCOL, codec
from lab.serve.app import ServerLimits
from tests.lab.serve.helpers import TOKEN, one_torch_thread, start_server

LIMITS = ServerLimits(max_body_bytes=256 * 1024, max_pixels=128 * 128, max_cameras=4, max_sessions=6)
AUTH = {"authorization": f"Bearer {TOKEN}"}


@pytest.fixture(scope="module")
def server():
    with one_torch_thread():
        srv, store = start_server(LIMITS)
        yield srv, store
        srv.stop()


@pytest.fixture
def http(server):
    with httpx.Client(base_url=server[0].url, trust_env=False, timeout=30) as client:
        yield client


def _camera(size=32, fmt="jpeg", seed=0, **extra):
    img = np.random.default_rng(seed).integers(0, 256, (size, size, 3), dtype=np.uint8)
    return {"phi": 0.0, "image": {"format": fmt, "data": codec.to_base64(codec.encode(img, fmt))}, **extra}


def _act(session="s", step=0, reset=True, cameras=None, **extra):
    body = {"session_id": session, "step": step, "reset": reset, "t_obs": 0.5 * step, "instruction": "go"}
    return {**body, "cameras": cameras if cameras is not None else [_camera()], **extra}


def test_health_needs_no_token_and_says_nothing_else(http):
    r = http.get("/health")
    assert r.status_code == 200 and r.json() == {"status": "ok", "protocol": PROTOCOL}


@pytest.mark.parametrize(
    "headers", [{}, {"authorization": "Bearer wrong-token-0123456789"}, {"authorization": TOKEN}], ids=str
)
def test_v1_needs_the_bearer_token(http, headers):
    for r in (http.get("/v1/metadata", headers=headers), http.post("/v1/act", json=_act(), headers=headers)):
        assert r.status_code == 401
        assert r.json()["code"] == "unauthorized" and r.headers["www-authenticate"] == "Bearer"


def test_metadata_describes_model_and_limits(http):
    meta = http.get("/v1/metadata", headers=AUTH).json()
    assert meta["protocol"] == PROTOCOL and meta["num_waypoints"] == 8
    assert meta["model"]["config"]["llm"]["hidden_size"] == 128  # the tiny preset
    assert meta["policy"] == {"budget": 2048, "eps": 0.1, "bats_mode": "deterministic"}
    assert meta["limits"]["max_cameras"] == 4 and set(meta["families"]) == {"indoor", "uav", "car"}


def test_metadata_reports_the_served_models_own_alpha_task(server, http):
    store = server[1]
    paper = store.model.config
    assert http.get("/v1/metadata", headers=AUTH).json()["alpha_task"]["uav"] == [7.93, 3.19, 7.85, 1.04]
    fitted = {**paper.alpha_task, "uav": (2.21, 1.78, 0.1, 2.35)}  # a checkpoint trained with `alpha_task: fit`
    store.model.config = paper.model_copy(update={"alpha_task": fitted})
    try:
        meta = http.get("/v1/metadata", headers=AUTH).json()
    finally:
        store.model.config = paper  # the model is shared by every server test
    assert meta["alpha_task"]["uav"] == [2.21, 1.78, 0.1, 2.35] and meta["alpha_task"]["car"] == [50.8, 14.9, 1.0, 1.52]


def test_act_answers_eight_waypoints_for_the_observation(http):
    r = http.post("/v1/act", json=_act("plain", cameras=[_camera(), _camera(seed=1)]), headers=AUTH)
    assert r.status_code == 200, r.text
    out = r.json()
    wp = np.asarray(out["waypoints"])
    assert wp.shape == (8, 4) and np.isfinite(wp).all() and np.all(wp[:, 2] == 0.0)  # indoor: z unused
    assert out["t_obs"] == 0.0 and out["step"] == 0 and out["session_created"] and out["history"] == 0
    assert 0 < out["inference_ms"] <= out["server_ms"]
    assert "inference;dur=" in r.headers["server-timing"]


def test_oversized_bodies_are_413(http):
    big = _act(cameras=[_camera(), {"phi": 0.0, "image": {"format": "jpeg", "data": "A" * 300_000}}])
    r = http.post("/v1/act", json=big, headers=AUTH)
    assert r.status_code == 413 and r.json()["code"] == "too_large"

    def chunks():  # no Content-Length: the limit is counted while the body streams in
        yield b'{"session_id": "s", "pad": "'
        for _ in range(40):
            yield b"x" * 8192

    r = http.post("/v1/act", content=chunks(), headers={**AUTH, "content-type": "application/json"})
    assert r.status_code == 413


def test_too_many_pixels_is_413_and_too_many_cameras_422(http):
    r = http.post("/v1/act", json=_act(cameras=[_camera(size=160)]), headers=AUTH)
    assert r.status_code == 413 and "25600 pixels" in r.json()["detail"]
    r = http.post("/v1/act", json=_act(cameras=[_camera()] * 5), headers=AUTH)
    assert r.status_code == 422 and r.json()["detail"] == "cameras: 5 given, at most 4"


def test_a_decompression_bomb_header_is_413(http):
    from tests.lab.serve.test_codec import png_header_only

    bomb = {"phi": 0.0, "image": {"format": "png", "data": codec.to_base64(png_header_only(20000, 20000))}}
    r = http.post("/v1/act", json=_act(cameras=[bomb]), headers=AUTH)
    assert r.status_code == 413 and r.json()["code"] == "too_large"
    assert r.json()["detail"].startswith("cameras.0.image:")


@pytest.mark.parametrize(
    ("body", "where"),
    [
        (b"{not json", "body: malformed JSON"),
        (json.dumps({"step": 0}).encode(), "session_id: Field required"),
        (json.dumps(_act(t_obs="soon")).encode(), "t_obs:"),
        (b'{"session_id": "s", "t_obs": NaN, "instruction": "go", "cameras": []}', "t_obs:"),
        (json.dumps(_act(session="../../etc")).encode(), "session_id:"),
        (json.dumps(_act(family="boat")).encode(), "family:"),
        (json.dumps(_act(cameras=[_camera(hfov=4.0)])).encode(), "cameras.0.hfov:"),
        (json.dumps(_act(cameras=[_camera(width=99)])).encode(), "cameras.0: image is 32x32, declared 99xNone"),
        (json.dumps(_act(extra=1)).encode(), "extra: Extra inputs are not permitted"),
    ],
)
def test_malformed_requests_are_422_with_the_field(http, body, where):
    r = http.post("/v1/act", content=body, headers={**AUTH, "content-type": "application/json"})
    assert r.status_code == 422, r.text
    err = r.json()
    assert err["code"] == "invalid" and err["detail"].startswith(where) and "\n" not in err["detail"]


@pytest.mark.parametrize("data", ["not*base64!", codec.to_base64(b"GIF89a not a jpeg"), codec.to_base64(b"")])
def test_undecodable_images_are_400(http, data):
    r = http.post("/v1/act", json=_act(cameras=[{"phi": 0.0, "image": {"format": "jpeg", "data": data or "AA=="}}]),
                  headers=AUTH)  # fmt: skip
    assert r.status_code == 400 and r.json()["code"] == "bad_image"


def test_garbage_does_not_disturb_another_session(http):
    first = http.post("/v1/act", json=_act("steady", 0), headers=AUTH)
    for junk in (b"\x00\xff" * 100, b"[]", b'{"cameras": 7}'):
        assert http.post("/v1/act", content=junk, headers=AUTH).status_code == 422
    http.post("/v1/act", json=_act("steady", 1, reset=False, cameras=[{"phi": 0, "image": {"data": "@@"}}]),
              headers=AUTH)  # fmt: skip
    second = http.post("/v1/act", json=_act("steady", 1, reset=False), headers=AUTH)
    assert first.status_code == second.status_code == 200
    assert second.json()["history"] == 1  # the bad step 1 added nothing


def test_step_order_retries_and_conflicts(http):
    assert http.post("/v1/act", json=_act("order", 0), headers=AUTH).status_code == 200
    one = http.post("/v1/act", json=_act("order", 1, reset=False), headers=AUTH).json()
    again = http.post("/v1/act", json=_act("order", 1, reset=False), headers=AUTH).json()  # a retry
    assert again["cached"] and again["waypoints"] == one["waypoints"] and again["history"] == one["history"] == 1
    skip = http.post("/v1/act", json=_act("order", 5, reset=False), headers=AUTH)
    assert skip.status_code == 409 and "expects 2" in skip.json()["detail"]
    other = http.post("/v1/act", json=_act("order", 2, reset=False, instruction="turn back"), headers=AUTH)
    assert other.status_code == 409 and other.json()["code"] == "session_conflict"


def test_unknown_session_is_404_and_delete_ends_one(http):
    r = http.post("/v1/act", json=_act("never-started", 3, reset=False), headers=AUTH)
    assert r.status_code == 404 and r.json()["code"] == "unknown_session"
    assert http.post("/v1/act", json=_act("bye", 0), headers=AUTH).status_code == 200
    assert http.delete("/v1/sessions/bye", headers=AUTH).status_code == 204
    assert http.post("/v1/act", json=_act("bye", 1, reset=False), headers=AUTH).status_code == 404
    assert http.delete("/v1/sessions/bye", headers=AUTH).status_code == 404


def test_session_limit_is_503_and_frees_with_delete(server, http):
    store = server[1]
    for sid in list(store._sessions):
        store.close(sid)
    for k in range(LIMITS.max_sessions):
        assert http.post("/v1/act", json=_act(f"full-{k}"), headers=AUTH).status_code == 200
    r = http.post("/v1/act", json=_act("one-too-many"), headers=AUTH)
    assert r.status_code == 503 and r.json()["code"] == "session_limit" and r.headers["retry-after"] == "1"
    assert http.post("/v1/act", json=_act("full-0"), headers=AUTH).status_code == 200  # a reset is no new one
    http.delete("/v1/sessions/full-1", headers=AUTH)
    assert http.post("/v1/act", json=_act("one-too-many"), headers=AUTH).status_code == 200


def test_idle_sessions_expire():
    with one_torch_thread():
        srv, store = start_server(ServerLimits(session_ttl_s=0.3))
    try:
        with httpx.Client(base_url=srv.url, trust_env=False, headers=AUTH) as http:
            assert http.post("/v1/act", json=_act("idle", 0)).status_code == 200
            assert http.post("/v1/act", json=_act("idle", 1, reset=False)).status_code == 200  # within the TTL
            time.sleep(0.45)
            r = http.post("/v1/act", json=_act("idle", 2, reset=False))
            assert r.status_code == 404 and len(store) == 0
    finally:
        srv.stop()
