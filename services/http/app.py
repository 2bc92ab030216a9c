"""One way to assemble a safeplan service: errors, metrics, health, routers, OpenAPI."""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from contextlib import AbstractAsyncContextManager
from typing import Any

from fastapi import APIRouter, FastAPI

from services.http.body import RequestGuard
from services.http.errors import UnexpectedErrors, install_error_handlers
from services.http.logging import configure_logging
from services.http.metrics import MetricsMiddleware, metrics_router
from services.http.openapi import install_openapi
from services.http.probes import ReadinessChecks, readiness_router
from services.settings import ServiceSettings

VERSION = "0.1.0"


def build_app(
    *,
    service: str,
    title: str,
    summary: str,
    settings: ServiceSettings,
    lifespan: Callable[[FastAPI], AbstractAsyncContextManager[None]],
    routers: Sequence[APIRouter],
    readiness: ReadinessChecks,
    websockets: Mapping[str, Callable[..., Any]] | None = None,
    body_limits: Mapping[str, int] | None = None,
) -> FastAPI:
    """A FastAPI app with the project's error answers, `/metrics`, request metrics,
    the given routers and WebSocket routes, and an OpenAPI document honest about auth.

    Every request passes the `RequestGuard` first (body size, strict JSON: see
    `services.http.body`); `body_limits` gives paths a larger body limit than
    `SAFEPLAN_MAX_BODY_BYTES`. `readiness` answers `GET /readyz` (`services.http.probes`)."""
    configure_logging(settings.log_level)
    app = FastAPI(title=title, version=VERSION, summary=summary, lifespan=lifespan)
    app.state.settings = settings
    install_error_handlers(app)
    # added innermost first: metrics see every answer, the guard's refusals included
    app.add_middleware(UnexpectedErrors)
    app.add_middleware(
        RequestGuard, limit_bytes=settings.max_body_bytes, path_limits=body_limits or {}
    )
    app.add_middleware(MetricsMiddleware, service=service)
    for router in routers:
        app.include_router(router)
    app.include_router(readiness_router(readiness))
    app.include_router(metrics_router())
    for path, endpoint in (websockets or {}).items():
        app.add_api_websocket_route(path, endpoint)
    install_openapi(app, settings, {p: e.__doc__ or "" for p, e in (websockets or {}).items()})
    return app
