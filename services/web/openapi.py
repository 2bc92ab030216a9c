"""The OpenAPI document a service serves: honest about auth for the running deployment."""

from __future__ import annotations

from typing import Any

from fastapi import FastAPI

from services.core.settings import Settings


def install_openapi(app: FastAPI, settings: Settings, websockets: dict[str, str]) -> None:
    """Mark bearer auth optional when no token is configured, and list the WebSockets.

    FastAPI declares a security scheme as required; without SAFEPLAN_TOKEN the service
    accepts anonymous requests, so the served document says `security: [{}, bearer]`.
    WebSocket routes are not part of OpenAPI 3.1; they are listed under `x-websockets`.
    """
    base_openapi = app.openapi

    def openapi() -> dict[str, Any]:
        if app.openapi_schema is not None:
            return app.openapi_schema
        schema = base_openapi()
        if settings.token is None:
            for methods in schema.get("paths", {}).values():
                for operation in methods.values():
                    if isinstance(operation, dict) and operation.get("security"):
                        operation["security"] = [{}, *operation["security"]]
        schema["x-websockets"] = websockets
        app.openapi_schema = schema
        return schema

    app.openapi = openapi  # type: ignore[method-assign]
