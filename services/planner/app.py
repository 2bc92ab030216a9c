"""The planner service (port 8000): what a person talks to.

`POST /plan` answers with a plan (200) or the first question of a clarification
dialogue (202); the dialogue goes on over `WS /plan/sessions/{id}/dialogue` or, without
WebSockets, `POST /plan/sessions/{id}/answers`. Sessions live in Redis, so a restart
or another replica continues them. `python -m services serve planner`.
"""

from __future__ import annotations

import asyncio
import contextlib
import re
from collections.abc import AsyncIterator
from typing import Annotated, Any

import orjson
import redis.asyncio as aioredis
import structlog
from fastapi import APIRouter, Depends, FastAPI, Path, Request, WebSocket, WebSocketDisconnect
from fastapi.responses import JSONResponse
from pydantic import ValidationError
from redis.exceptions import RedisError
from starlette.websockets import WebSocketState

from services.contracts.errors import Conflict, InvalidInput, NotFound, SafeplanError, Unavailable
from services.contracts.planner import (
    AnswerRequest,
    CancelledMessage,
    Clarification,
    ClientMessage,
    ErrorMessage,
    OutcomeAck,
    OutcomeReport,
    PlanMessage,
    PlannerHealth,
    PlanRequest,
    PlanResult,
    QuestionMessage,
    ServerMessage,
    SessionView,
)
from services.ekg.client import EKGClient
from services.http.app import build_app
from services.http.auth import require_token, token_ok, websocket_token
from services.http.errors import error_responses
from services.http.probes import not_ready_reason, probe_answer, supervision
from services.planner.ercp import ERCP
from services.planner.knowledge import Knowledge, KnowledgeCache
from services.planner.policy import SuccessStore
from services.planner.service import Planner, make_backend
from services.planner.sessions import SessionStore
from services.settings import PlannerSettings, settings_of
from services.validator.client import ValidatorClient

log = structlog.get_logger(__name__)
SERVICE = "planner"
SESSION_ID = re.compile(r"[a-f0-9]{8,64}")
SessionId = Annotated[str, Path(min_length=8, max_length=64, pattern=r"^[a-f0-9]+$")]
PlanId = Annotated[str, Path(min_length=1, max_length=64, pattern=r"^[A-Za-z0-9_.:\-]+$")]


def get_planner(request: Request) -> Planner:
    return request.app.state.planner  # type: ignore[no-any-return]


PlannerDep = Annotated[Planner, Depends(get_planner)]
health_router = APIRouter(tags=["health"])
router = APIRouter(tags=["planner"], dependencies=[Depends(require_token)])


@health_router.get(
    "/healthz",
    response_model=PlannerHealth,
    responses={503: {"model": PlannerHealth, "description": "a dependency does not answer"}},
)
async def healthz(request: Request, planner: PlannerDep) -> Any:
    ekg = await planner.ekg.health()
    try:
        validator = (await planner.validator.health()).status
    except SafeplanError:
        validator = "unavailable"
    try:
        redis = "ok" if await planner.redis.ping() else "unavailable"
    except (RedisError, OSError):
        redis = "unavailable"
    llm = await planner.backend.health()
    ok = ekg.status == "ok" and validator == "ok" and redis == "ok" and llm in (None, "ok")
    down = [
        f"{name}: {state}"
        for name, state in (("ekg", ekg.status), ("validator", validator), ("redis", redis))
        if state != "ok"
    ] + ([f"llm: {llm}"] if llm not in (None, "ok") else [])
    body = PlannerHealth(
        status="ok" if ok else "unavailable",
        error="; ".join(down) or None,
        backend=planner.backend.name,
        ekg=ekg.status,
        validator=validator,
        redis=redis,
        llm=llm,
        supervisor=supervision(request.app.state.settings),
    )
    return probe_answer(body)


async def readiness(request: Request) -> dict[str, str]:
    """Ready when the EKG and the validator are, Redis answers (the dialogues live
    there) and, with the openai backend, the language model server answers."""
    planner: Planner = request.app.state.planner
    ekg, validator = await asyncio.gather(planner.ekg.ready(), planner.validator.ready())
    try:
        redis = "ok" if await planner.redis.ping() else "no PONG"
    except (RedisError, OSError) as exc:
        redis = f"Redis did not answer: {exc}"
    checks = {
        "ekg": not_ready_reason(ekg),
        "validator": not_ready_reason(validator),
        "redis": redis,
    }
    llm = await planner.backend.health()
    if llm is not None:
        checks["llm"] = llm
    return checks


@router.post(
    "/plan",
    response_model=PlanResult,
    responses={
        202: {"model": Clarification, "description": "a question must be answered first"},
        **error_responses(401, 422, 429, 503),
    },
)
async def plan(planner: PlannerDep, body: PlanRequest) -> Any:
    """A plan safe to run (200, planned or rejected), or the first question (202)."""
    session, step = await planner.ercp.start(body.instruction, body.user)
    outcome = await planner.conclude(session, step)
    if isinstance(outcome, Clarification):
        return JSONResponse(outcome.model_dump(mode="json"), status_code=202)
    return outcome


@router.post(
    "/plan/sessions/{session_id}/answers",
    response_model=QuestionMessage | PlanMessage,
    responses=error_responses(401, 404, 409, 422, 429, 503),
)
async def answer(planner: PlannerDep, session_id: SessionId, body: AnswerRequest) -> Any:
    """The REST fallback of the dialogue: the same next message as over the WebSocket."""
    return await planner.answer(session_id, body.question_id, body.text)


@router.get(
    "/plan/sessions/{session_id}",
    response_model=SessionView,
    responses=error_responses(401, 404, 422, 503),
)
async def session_view(planner: PlannerDep, session_id: SessionId) -> SessionView:
    return (await planner.store.load(session_id)).view()


@router.delete(
    "/plan/sessions/{session_id}",
    response_model=SessionView,
    responses=error_responses(401, 404, 409, 422, 503),
)
async def cancel_session(planner: PlannerDep, session_id: SessionId) -> SessionView:
    """Cancel a dialogue that waits for an answer (the REST form of `{"type":"cancel"}`);
    422 when it has already ended."""
    return await planner.cancel(session_id)


@router.get(
    "/plans/{plan_id}", response_model=PlanResult, responses=error_responses(401, 404, 422, 503)
)
async def stored_plan(planner: PlannerDep, plan_id: PlanId) -> PlanResult:
    """A plan the planner concluded, with its validation."""
    return await planner.store.load_plan(plan_id)


@router.post(
    "/plans/{plan_id}/outcomes",
    response_model=OutcomeAck,
    responses=error_responses(401, 404, 409, 422, 503),
)
async def outcomes(planner: PlannerDep, plan_id: PlanId, body: OutcomeReport) -> OutcomeAck:
    """What happened when the plan ran (from the bridge): T' = (1-α)T + αI per step."""
    stored = await planner.store.load_plan(plan_id)
    if stored.status != "planned" or stored.plan is None:
        raise Conflict(f"plan {plan_id!r} was {stored.status}: it was never meant to run")
    known = {a.id for a in stored.plan.actions}
    unknown = [o.action_id for o in body.outcomes if o.action_id not in known]
    if unknown:
        raise InvalidInput(f"plan {plan_id!r} has no action {', '.join(map(repr, unknown))}")
    try:
        knowledge: Knowledge | None = await planner.ercp.knowledge.get()
    except Unavailable:  # the EKG only supplies first guesses: keep the report anyway
        knowledge = None
    updated = await planner.success.observe(
        stored.plan, [(o.action_id, o.succeeded) for o in body.outcomes], knowledge
    )
    return OutcomeAck(updated=updated)


async def dialogue_socket(websocket: WebSocket) -> None:
    """`WS /plan/sessions/{id}/dialogue`: the pending question on connect; answers
    `{"type":"answer","question_id","text"}` get the next question or the plan (then
    the socket closes); `{"type":"cancel"}` ends the dialogue. A bad message gets
    `{"type":"error","message"}` and the session stays usable; so does a dependency
    that does not answer (try again). Unknown or expired session: close code 4404;
    bad token: 4401; Redis down on connect: 1011. Message schemas:
    `api/schemas/dialogue-{client,server}-message.schema.json`."""
    app = websocket.app
    await websocket.accept()
    if not token_ok(app.state.settings, websocket_token(websocket)):
        await websocket.close(code=4401, reason="a valid bearer token is required")
        return
    planner: Planner = app.state.planner
    session_id = websocket.path_params["session_id"]
    if not SESSION_ID.fullmatch(session_id):
        await websocket.close(code=4404, reason="not a session id")
        return
    try:
        session = await planner.store.load(session_id)
    except NotFound as exc:
        await websocket.close(code=4404, reason=exc.message[:120])
        return
    except SafeplanError as exc:
        await send(websocket, ErrorMessage(message=exc.message))
        await websocket.close(code=1011, reason="the session store does not answer")
        return
    if session.status != "needs_clarification" or session.question is None:
        await send(websocket, ErrorMessage(message=f"this dialogue is {session.status}"))
        await websocket.close(code=1000)
        return
    await send(websocket, QuestionMessage(question=session.question))
    try:
        while True:
            frame = await websocket.receive()
            if frame["type"] == "websocket.disconnect":
                return
            raw = frame.get("text")
            if raw is None:
                await send(websocket, ErrorMessage(message="bad message: send JSON text frames"))
                continue
            try:
                message = ClientMessage.model_validate_json(raw)
            except ValidationError as exc:
                await send(websocket, ErrorMessage(message=_invalid(exc)))
                continue
            try:
                if message.type == "cancel":
                    await planner.cancel(session_id)
                    await send(websocket, CancelledMessage(session_id=session_id))
                    await websocket.close(code=1000)
                    return
                if message.question_id is None or message.text is None:
                    raise InvalidInput("an answer needs question_id and text")
                reply = await planner.answer(session_id, message.question_id, message.text)
            except NotFound as exc:  # the session expired meanwhile
                await websocket.close(code=4404, reason=exc.message[:120])
                return
            except SafeplanError as exc:
                await send(websocket, ErrorMessage(message=exc.message))
                continue
            await send(websocket, reply)
            if isinstance(reply, PlanMessage):
                await websocket.close(code=1000)
                return
    except WebSocketDisconnect:
        return
    finally:
        if websocket.client_state == WebSocketState.CONNECTED:
            with contextlib.suppress(RuntimeError):
                await websocket.close()


async def send(websocket: WebSocket, message: ServerMessage) -> None:
    await websocket.send_text(orjson.dumps(message.model_dump(mode="json")).decode())


def _invalid(exc: ValidationError) -> str:
    first = exc.errors(include_url=False)[0]
    where = ".".join(str(p) for p in first["loc"]) or "message"
    return f"bad message: {where}: {first['msg']}"


@contextlib.asynccontextmanager
async def lifespan(app: FastAPI) -> AsyncIterator[None]:
    settings: PlannerSettings = app.state.settings
    token = settings.token.get_secret_value() if settings.token else None
    ekg = EKGClient(settings.ekg_url, token=token, timeout_s=settings.http_timeout_s)
    validator = ValidatorClient(
        settings.validator_url, token=token, timeout_s=settings.http_timeout_s
    )
    redis = aioredis.Redis.from_url(settings.effective_redis_url, decode_responses=True)
    prefix = f"safeplan:{settings.graph_name}:planner:"
    backend = make_backend(settings)
    success = SuccessStore(redis, f"{prefix}step_success", settings.selection_alpha)
    store = SessionStore(redis, prefix, settings.session_ttl_s, settings.plan_ttl_s)
    knowledge = KnowledgeCache(ekg, literal=settings.ablated("grounding"))
    if settings.ablate:
        log.warning("ablated: evaluation only", parts=settings.ablate)
    following = (
        asyncio.create_task(knowledge.follow(), name="knowledge-cache")
        if settings.knowledge_cache
        else None
    )
    app.state.planner = Planner(
        ERCP(backend, knowledge, validator, success, asks=not settings.ablated("ercp")),
        store,
        backend,
        redis,
        ekg,
        validator,
        success,
    )
    try:
        yield
    finally:
        if following is not None:
            following.cancel()
            with contextlib.suppress(asyncio.CancelledError):
                await following
        await backend.close()
        await ekg.aclose()
        await validator.aclose()
        await redis.aclose()


def create_app(settings: PlannerSettings | None = None) -> FastAPI:
    return build_app(
        service=SERVICE,
        title="safeplan planner",
        summary="Instructions to safe task plans: ERCP clarification, LLM backends, plan selection",
        settings=settings or settings_of(PlannerSettings),
        lifespan=lifespan,
        routers=[health_router, router],
        readiness=readiness,
        websockets={"/plan/sessions/{session_id}/dialogue": dialogue_socket},
    )


app = create_app()
