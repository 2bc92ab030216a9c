"""Bearer-token authentication: on for every endpoint but /healthz when SAFEPLAN_TOKEN is set."""

from __future__ import annotations

import secrets
from typing import Annotated

from fastapi import Depends, Request, WebSocket
from fastapi.security import HTTPAuthorizationCredentials, HTTPBearer

from services.contracts.errors import Unauthorized
from services.settings import ServiceSettings

_bearer = HTTPBearer(auto_error=False, description="SAFEPLAN_TOKEN, when the service has one")


def bearer(token: str | None) -> dict[str, str]:
    """The header a client sends its token in; none without a token."""
    return {"Authorization": f"Bearer {token}"} if token else {}


def token_ok(settings: ServiceSettings, presented: str | None) -> bool:
    expected = settings.token
    if expected is None:
        return True
    return presented is not None and secrets.compare_digest(
        presented.encode(), expected.get_secret_value().encode()
    )


async def require_token(
    request: Request,
    credentials: Annotated[HTTPAuthorizationCredentials | None, Depends(_bearer)],
) -> None:
    settings: ServiceSettings = request.app.state.settings
    if not token_ok(settings, credentials.credentials if credentials else None):
        raise Unauthorized(
            "a valid bearer token is required: Authorization: Bearer <SAFEPLAN_TOKEN>"
        )


def websocket_token(websocket: WebSocket) -> str | None:
    """A WebSocket's token: the Authorization header, or `?token=` (browsers send no headers)."""
    header = websocket.headers.get("authorization", "")
    if header.lower().startswith("bearer "):
        return header[7:].strip()
    return websocket.query_params.get("token")
