"""`GET /readyz` for every service, and what the stack's supervisor says in `/healthz`.

Two probes, for two questions. `/healthz` (each service's own) says whether the
service and what it needs answer now, and reports the stack's supervision when it runs
under `python -m services.stack up`. `/readyz` says whether it can do its work: for the
EKG, the store answers and the configured scene is loaded; for the others, the services
they need are ready themselves. Orchestrators probe `/readyz` before sending traffic
(compose `service_healthy`, a Kubernetes readinessProbe); neither probe needs a token.
"""

from __future__ import annotations

import json
from collections.abc import Awaitable, Callable
from typing import Any

from fastapi import APIRouter, Request
from fastapi.responses import JSONResponse
from pydantic import BaseModel, ValidationError

from services.contracts.wire import Readiness, Supervision
from services.settings import ServiceSettings

ReadinessChecks = Callable[[Request], Awaitable[dict[str, str]]]
"""A service's readiness: each dependency it needs -> "ok", or what is wrong."""


def readiness_router(checks: ReadinessChecks) -> APIRouter:
    router = APIRouter(tags=["health"])

    @router.get(
        "/readyz",
        response_model=Readiness,
        responses={503: {"model": Readiness, "description": "not ready: the checks say why"}},
    )
    async def readyz(request: Request) -> Any:
        """Ready to work: what this service needs is there (probe this one)."""
        results = await checks(request)
        ready = all(v == "ok" for v in results.values())
        return probe_answer(Readiness(status="ready" if ready else "not_ready", checks=results))

    return router


def probe_answer(body: BaseModel) -> Any:
    """A probe's answer: the body itself when its `status` is "ok" or "ready", else the
    same body with 503 (what load balancers and orchestrators act on)."""
    if getattr(body, "status", None) in ("ok", "ready"):
        return body
    return JSONResponse(body.model_dump(), status_code=503)


def not_ready_reason(readiness: Readiness) -> str:
    """ "ok", or why a dependency is not ready, in one line (for a readiness check)."""
    if readiness.status == "ready":
        return "ok"
    return "; ".join(f"{k}: {v}" for k, v in readiness.checks.items() if v != "ok") or "not ready"


def supervision(settings: ServiceSettings) -> Supervision | None:
    """The stack's supervision state, when this service runs under it."""
    path = settings.supervisor_state
    if path is None:
        return None
    try:
        return Supervision.model_validate(json.loads(path.read_text(encoding="utf-8")))
    except (OSError, ValueError, ValidationError):
        return None  # being rewritten, or the stack is gone: say nothing rather than guess
