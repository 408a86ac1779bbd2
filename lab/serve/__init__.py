"""The NavFoM policy server and its client: NavFoM deployed as in the paper, on a remote machine over HTTP.

- :mod:`lab.serve.codec`: frames to and from JPEG / PNG bytes and base64, with size limits.
- :mod:`lab.serve.protocol`: the request and response schemas of protocol ``navlab.v1`` (pydantic).
- :mod:`lab.serve.auth`: the bearer token (file or environment variable) and its constant-time check.
- :mod:`lab.serve.sessions`: server-side sessions (one NavFoM history each, one shared model, TTL, limits).
- :mod:`lab.serve.app`: the FastAPI application (bearer token, body limit, endpoints, one-line errors).
- :mod:`lab.serve.server`: running it: ``navlab serve`` (uvicorn) and a loopback server thread.
- :mod:`lab.serve.client`: the HTTP client with retries and backoff the ``remote`` policy uses.
- :mod:`lab.serve.cli`: the arguments and one-line errors of ``navlab serve``.

Importing this package is light; fastapi, uvicorn, httpx and torch load in the modules that need them.
"""

PROTOCOL = "navlab.v1"
TOKEN_ENV = "NAVLAB_TOKEN"  # default environment variable holding the bearer token
