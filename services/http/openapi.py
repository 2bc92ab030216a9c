"""The OpenAPI document a service serves: honest about auth for the running deployment."""

from __future__ import annotations

from typing import Any

from fastapi import FastAPI

from services.settings import ServiceSettings

ERROR_BODY_REF = {"$ref": "#/components/schemas/ErrorBody"}
GUARD_RESPONSES = {
    "413": "The request body is larger than the service takes (nothing was parsed)",
    "422": "The input is invalid: each error names its field and the reason; nothing changed",
}


def install_openapi(app: FastAPI, settings: ServiceSettings, websockets: dict[str, str]) -> None:
    """Mark bearer auth optional when no token is configured, list the WebSockets, and
    document the request guard's answers.

    FastAPI declares a security scheme as required; without SAFEPLAN_TOKEN the service
    accepts anonymous requests, so the served document says `security: [{}, bearer]`.
    WebSocket routes are not part of OpenAPI 3.1; they are listed under `x-websockets`.
    Every operation with a body may get 413 (too large) and 422 (not strict JSON) from
    the guard (`services.http.body`) before its route sees it.
    """
    base_openapi = app.openapi

    def openapi() -> dict[str, Any]:
        if app.openapi_schema is not None:
            return app.openapi_schema
        schema = base_openapi()
        for methods in schema.get("paths", {}).values():
            for operation in methods.values():
                if isinstance(operation, dict) and "requestBody" in operation:
                    responses = operation.setdefault("responses", {})
                    for status, description in GUARD_RESPONSES.items():
                        responses.setdefault(
                            status,
                            {
                                "description": description,
                                "content": {"application/json": {"schema": ERROR_BODY_REF}},
                            },
                        )
        if settings.token is None:
            for methods in schema.get("paths", {}).values():
                for operation in methods.values():
                    if isinstance(operation, dict) and operation.get("security"):
                        operation["security"] = [{}, *operation["security"]]
        schema["x-websockets"] = websockets
        app.openapi_schema = schema
        return schema

    app.openapi = openapi  # type: ignore[method-assign]
