"""The validator service (port 8002): is this plan safe to run in the world the EKG
describes, and why. `python -m services serve validator`.

The lifespan owns the EKG client and the GAT (loaded once from the committed weights;
torch is imported then, not per request).
"""

from __future__ import annotations

import asyncio
import contextlib
from collections.abc import AsyncIterator
from typing import Annotated, Any

import structlog
from fastapi import APIRouter, Depends, FastAPI, Request
from prometheus_client import Counter

from services.contracts.errors import SafeplanError
from services.contracts.validator import (
    AttentionRequest,
    AttentionResponse,
    RouteReport,
    RouteRequest,
    ValidateRequest,
    ValidationReport,
    ValidatorHealth,
)
from services.ekg.client import EKGClient
from services.http.app import build_app
from services.http.auth import require_token
from services.http.errors import error_responses
from services.http.probes import not_ready_reason, probe_answer, supervision
from services.settings import ValidatorSettings, settings_of
from services.validator.service import Scorer, Validator

log = structlog.get_logger(__name__)
SERVICE = "validator"
VERDICTS = Counter("safeplan_validator_verdicts_total", "Validation verdicts", ["verdict"])


def get_validator(request: Request) -> Validator:
    return request.app.state.validator  # type: ignore[no-any-return]


ValidatorDep = Annotated[Validator, Depends(get_validator)]
health_router = APIRouter(tags=["health"])
router = APIRouter(tags=["validator"], dependencies=[Depends(require_token)])


@health_router.get(
    "/healthz",
    response_model=ValidatorHealth,
    responses={503: {"model": ValidatorHealth, "description": "the EKG does not answer"}},
)
async def healthz(request: Request, validator: ValidatorDep) -> Any:
    model = validator.scorer.version if validator.scorer else None
    health = await validator.ekg.health()
    supervisor = supervision(request.app.state.settings)
    ok = health.status == "ok"
    return probe_answer(
        ValidatorHealth(
            status="ok" if ok else "unavailable",
            ekg=health.status,
            model=model,
            error=None if ok else health.error,
            supervisor=supervisor,
        )
    )


async def readiness(request: Request) -> dict[str, str]:
    """Ready when the EKG is (its store answers and its scene is loaded)."""
    validator: Validator = request.app.state.validator
    return {"ekg": not_ready_reason(await validator.ekg.ready())}


@router.post(
    "/validate", response_model=ValidationReport, responses=error_responses(401, 422, 429, 503)
)
async def validate(validator: ValidatorDep, body: ValidateRequest) -> ValidationReport:
    """The validation report of a plan: approved, corrected (with the corrected plan),
    rejected (with reasons) or needs_clarification (with questions)."""
    report = await validator.validate(body.plan)
    VERDICTS.labels(report.verdict).inc()
    return report


@router.post("/route", response_model=RouteReport, responses=error_responses(401, 422, 429, 503))
async def route(validator: ValidatorDep, body: RouteRequest) -> RouteReport:
    """The cheapest order to visit the stops (Held-Karp up to 15 stops, OR-tools above)."""
    return await validator.route(body)


@router.post(
    "/attention",
    response_model=AttentionResponse,
    responses=error_responses(401, 404, 422, 429, 503),
)
async def attention(validator: ValidatorDep, body: AttentionRequest) -> AttentionResponse:
    """GAT criticality of the nodes of the entities' (or the plan's) subgraph."""
    return await validator.attention(body.entities, body.plan)


def load_scorer() -> Scorer | None:
    try:
        from services.validator.attention.model import AttentionModel

        return AttentionModel()
    except (ImportError, FileNotFoundError, ValueError) as exc:
        log.error("attention_model_unavailable", error=str(exc))
        return None


@contextlib.asynccontextmanager
async def lifespan(app: FastAPI) -> AsyncIterator[None]:
    settings: ValidatorSettings = app.state.settings
    token = settings.token.get_secret_value() if settings.token else None
    ekg = EKGClient(settings.ekg_url, token=token, timeout_s=settings.http_timeout_s)
    scorer = await asyncio.to_thread(load_scorer)
    validator = Validator(
        ekg,
        scorer,
        threads=settings.validator_threads,
        max_pending=settings.validator_max_pending,
        world_cache=settings.world_cache,
        checks=not settings.ablated("validation"),
        attention="uniform" if settings.ablated("attention") else "gat",
    )
    if settings.ablate:
        log.warning("ablated: evaluation only", parts=settings.ablate)
    app.state.validator = validator
    try:
        yield
    finally:
        validator.close()
        await ekg.aclose()


def create_app(settings: ValidatorSettings | None = None) -> FastAPI:
    return build_app(
        service=SERVICE,
        title="safeplan validator",
        summary="Task-plan checks against the EKG, GAT attention, Hamiltonian routes",
        settings=settings or settings_of(ValidatorSettings),
        lifespan=lifespan,
        routers=[health_router, router],
        readiness=readiness,
    )


app = create_app()

__all__ = ["SafeplanError", "app", "create_app"]
