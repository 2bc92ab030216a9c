"""The one place where errors become HTTP answers, and the OpenAPI entries for them."""

from __future__ import annotations

from typing import Any

import structlog
from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse
from redis.exceptions import BusyLoadingError as RedisBusyLoadingError
from redis.exceptions import ConnectionError as RedisConnectionError
from redis.exceptions import TimeoutError as RedisTimeoutError
from starlette.exceptions import HTTPException as StarletteHTTPException
from starlette.routing import Match
from starlette.types import ASGIApp, Message, Receive, Scope, Send

from services.contracts.errors import SafeplanError, Unauthorized, error_class
from services.contracts.wire import ErrorBody, field_errors

log = structlog.get_logger(__name__)


def error_body(
    status: int,
    message: str,
    errors: list[dict[str, Any]] | None = None,
    code: str | None = None,
    detail: dict[str, Any] | None = None,
) -> dict[str, Any]:
    return ErrorBody(
        error=code or error_class(None, status).code,
        message=message,
        errors=errors or [],
        detail=detail,
    ).model_dump(mode="json", exclude_none=True)


def error_responses(*statuses: int) -> dict[int | str, dict[str, Any]]:
    """OpenAPI `responses=` entries for these error statuses, all with `ErrorBody`
    (429 with its `Retry-After` header)."""
    entries: dict[int | str, dict[str, Any]] = {}
    for s in statuses:
        entries[s] = {"model": ErrorBody, "description": error_class(None, s).description}
        if s == 429:
            entries[s]["headers"] = {
                "Retry-After": {
                    "description": "seconds to wait before trying again",
                    "schema": {"type": "integer", "minimum": 0},
                }
            }
    return entries


def _allowed_methods(request: Request) -> list[str]:
    """Every method of every route on this path (Starlette's 405 names only one route's)."""
    methods: set[str] = set()
    for route in request.app.router.routes:
        match, _ = route.matches({**request.scope, "method": "GET"})
        route_methods = getattr(route, "methods", None)
        if match != Match.NONE and route_methods:
            methods |= set(route_methods)
    return sorted(methods)


def install_error_handlers(app: FastAPI) -> None:
    @app.exception_handler(SafeplanError)
    async def _safeplan(_request: Request, exc: SafeplanError) -> JSONResponse:
        headers = {"WWW-Authenticate": "Bearer"} if isinstance(exc, Unauthorized) else {}
        if exc.retry_after_s is not None:
            headers["Retry-After"] = str(max(1, round(exc.retry_after_s)))
        if exc.status >= 500:
            log.warning("request_failed", error=exc.message, code=exc.code)
        return JSONResponse(
            error_body(exc.status, exc.message, exc.errors, exc.code, exc.detail),
            exc.status,
            headers=headers,
        )

    @app.exception_handler(RequestValidationError)
    async def _validation(_request: Request, exc: RequestValidationError) -> JSONResponse:
        raw = list(exc.errors())
        for error in raw:
            if error.get("type") == "json_invalid":  # loc is (body, char position)
                position = error.get("loc", ("body", "?"))[-1]
                error["msg"] = f"{error.get('msg')} at character {position}"
                error["loc"] = ("body",)
        errors = field_errors(raw)
        message = f"{len(errors)} error(s) in the request: " + "; ".join(
            f"{e['path']}: {e['msg']}" for e in errors[:3]
        )
        return JSONResponse(error_body(422, message, errors), 422)

    @app.exception_handler(StarletteHTTPException)
    async def _http(request: Request, exc: StarletteHTTPException) -> JSONResponse:
        if exc.status_code == 400:
            # FastAPI's "error parsing the body" (undecodable bytes): bad input, like bad JSON
            return JSONResponse(error_body(422, f"the request body is invalid: {exc.detail}"), 422)
        headers = dict(exc.headers or {})
        if exc.status_code == 405:
            headers["Allow"] = ", ".join(_allowed_methods(request))
        return JSONResponse(
            error_body(exc.status_code, str(exc.detail)), exc.status_code, headers=headers
        )


# A dependency that dropped the connection mid-request: the service is fine, what it
# needs is not (the same answer as `Unavailable`).
_UNAVAILABLE = (RedisConnectionError, RedisTimeoutError, RedisBusyLoadingError, ConnectionError)


class UnexpectedErrors:
    """Pure ASGI middleware: an exception no handler took becomes an `ErrorBody` (503
    when a dependency dropped the connection, else 500), and the connection stays
    usable. Starlette's own last resort answers and then re-raises, and uvicorn closes
    the keep-alive connection after it: the client's next request is reset."""

    def __init__(self, app: ASGIApp) -> None:
        self.app = app

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        started = False

        async def tracked(message: Message) -> None:
            nonlocal started
            if message["type"] == "http.response.start":
                started = True
            await send(message)

        try:
            await self.app(scope, receive, tracked)
        except Exception as exc:
            if started:
                raise  # half an answer is out: nothing better to do than to drop it
            if isinstance(exc, _UNAVAILABLE):
                log.warning("dependency_dropped", error=repr(exc), path=scope.get("path"))
                response = JSONResponse(error_body(503, f"a dependency did not answer: {exc}"), 503)
            else:
                log.exception("unhandled_error", error=repr(exc), path=scope.get("path"))
                response = JSONResponse(
                    error_body(500, f"internal error: {type(exc).__name__}", code="internal_error"),
                    500,
                )
            await response(scope, receive, send)
