"""HTTP client of the policy server: keep-alive connection, bearer token, retries with exponential backoff.

A refused connection, a reset or a timeout is retried ``retries`` times, waiting ``backoff_s``, ``2 *
backoff_s``, ... between attempts, and so is a 503 (the server's session table is full); then the call fails
with :class:`ServerUnreachableError` (transport) or :class:`ServerRejectedError` (an HTTP error). Retrying ``/v1/act``
is safe: the server answers a repeated step from its cache instead of adding the frame twice.
"""

from __future__ import annotations

import contextlib
import json
import socket
import time
from typing import Any


class ServerUnreachableError(ConnectionError):
    """No answer from the server after every attempt (refused, reset, timed out)."""


class ServerRejectedError(RuntimeError):
    """The server answered with an HTTP error: ``status``, its ``code`` and one-line ``detail``."""

    def __init__(self, status: int, code: str, detail: str) -> None:
        super().__init__(f"HTTP {status} {code}: {detail}")
        self.status, self.code, self.detail = status, code, detail


class UnknownSessionError(ServerRejectedError):
    """The server does not know the session (restarted, expired): resend the observation with ``reset``."""


class PolicyClient:
    """A connection to one policy server.

    Args:
        url: base URL, e.g. ``http://127.0.0.1:8000``.
        token: the bearer token.
        timeout_s: per attempt, for connecting and for each read [s].
        retries: attempts after the first one that failed in transport or with 503.
        backoff_s: wait before the first retry [s]; doubles for each further one.
    """

    def __init__(self, url: str, token: str, timeout_s: float = 10.0, retries: int = 3, backoff_s: float = 0.25):
        import httpx

        self.url, self.retries, self.backoff_s, self.timeout_s = url.rstrip("/"), retries, backoff_s, timeout_s
        # trust_env=False: a robot talks to its server directly; an HTTP(S)_PROXY set for the internet must not
        # capture loopback or LAN traffic.
        # TCP_NODELAY: httpx writes headers and body separately; with Nagle's algorithm the body waits for the
        # server's delayed ACK of the headers, adding ~40 ms to every request on Linux.
        nodelay = [(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)]
        self._http = httpx.Client(
            base_url=self.url,
            transport=httpx.HTTPTransport(socket_options=nodelay),
            headers={"authorization": f"Bearer {token}"},
            timeout=httpx.Timeout(timeout_s),
            trust_env=False,
        )
        self.retries_used = 0  # over the client's life, for the episode's metrics

    def close(self) -> None:
        self._http.close()

    def health(self) -> dict[str, Any]:
        return self._checked(self._request("GET", "/health"))

    def metadata(self) -> dict[str, Any]:
        return self._checked(self._request("GET", "/v1/metadata"))

    def act(self, payload: dict[str, Any]) -> dict[str, Any]:
        """``POST /v1/act``; the decoded :class:`lab.serve.protocol.ActResponse`.

        Raises:
            ServerUnreachableError: no answer after the retries.
            UnknownSessionError: 404 ``unknown_session``.
            ServerRejectedError: any other HTTP error.
        """
        body = json.dumps(payload, separators=(",", ":")).encode()
        return self._checked(self._request("POST", "/v1/act", body))

    def end_session(self, session_id: str) -> None:
        """Best effort ``DELETE /v1/sessions/{id}``: one short attempt, every failure ignored (the TTL cleans up)."""
        import httpx

        with contextlib.suppress(httpx.HTTPError):
            self._http.delete(f"/v1/sessions/{session_id}", timeout=min(self.timeout_s, 1.0))

    def _request(self, method: str, path: str, body: bytes | None = None) -> Any:
        import httpx

        headers = {"content-type": "application/json"} if body is not None else None
        last = ""
        for attempt in range(self.retries + 1):
            if attempt:
                self.retries_used += 1
                time.sleep(self.backoff_s * 2 ** (attempt - 1))
            try:
                response = self._http.request(method, path, content=body, headers=headers)
            except httpx.TimeoutException:
                last = f"no answer within {self.timeout_s:g} s"
                continue
            except httpx.TransportError as exc:  # refused, reset, DNS: the server is not there (now)
                last = _transport_reason(exc)
                continue
            if response.status_code == 503 and attempt < self.retries:
                last = "HTTP 503"
                continue
            return response
        raise ServerUnreachableError(f"policy server {self.url} unreachable: {last} ({self.retries + 1} attempts)")

    @staticmethod
    def _checked(response: Any) -> dict[str, Any]:
        if response.status_code < 400:
            return response.json()
        try:
            err = response.json()
            code, detail = str(err.get("code", "error")), str(err.get("detail", ""))
        except ValueError:
            code, detail = "error", response.text[:200]
        cls = UnknownSessionError if response.status_code == 404 and code == "unknown_session" else ServerRejectedError
        raise cls(response.status_code, code, detail)


def _transport_reason(exc: Exception) -> str:
    text = str(exc) or type(exc).__name__
    if "refused" in text.lower():
        return "connection refused"
    return text.splitlines()[0]
