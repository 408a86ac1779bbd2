"""The bearer token: where it comes from, and checking it in constant time."""

from __future__ import annotations

import hmac
import os
from pathlib import Path

MIN_TOKEN_CHARS = 16  # a guessable token is no protection; `secrets.token_urlsafe(32)` gives 43


class TokenError(ValueError):
    """No usable token (missing file, unset variable, too short); the message is one line."""


def read_token(token_file: str | Path | None, env: str) -> str:
    """The token from ``token_file`` (surrounding whitespace stripped) when given, else from variable ``env``.

    Raises:
        TokenError: the file cannot be read, the variable is unset, or the token is shorter than 16 characters.
    """
    if token_file is not None:
        try:
            token = Path(token_file).read_text().strip()
        except OSError as exc:
            raise TokenError(f"cannot read token file {token_file}: {exc.strerror or exc}") from None
        where = f"token file {token_file}"
    else:
        token = os.environ.get(env, "").strip()
        if not token:
            raise TokenError(f"no token: set the environment variable {env} or give a token file")
        where = f"${env}"
    if len(token) < MIN_TOKEN_CHARS:
        raise TokenError(
            f"{where}: token has {len(token)} characters, at least {MIN_TOKEN_CHARS} needed "
            "(e.g. python -c 'import secrets; print(secrets.token_urlsafe(32))')"
        )
    if any(c.isspace() or not c.isprintable() for c in token):
        raise TokenError(f"{where}: token must be printable without whitespace")
    return token


def bearer_ok(header: bytes | None, token: bytes) -> bool:
    """True when an ``Authorization`` header value is ``Bearer <token>``; the comparison takes the same time
    whichever character differs (``hmac.compare_digest``), so the token cannot be guessed byte by byte."""
    if not header or header[:7].lower() != b"bearer ":
        return False
    return hmac.compare_digest(header[7:].strip(), token)
