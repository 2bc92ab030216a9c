"""The bridge service (port 8003): bags into the EKG, plans onto the simulated robot.

`POST /bridge/replays` replays a ROS 1 or ROS 2 bag into the EKG as observations.
`POST /bridge/executions` has the validator check a plan, then runs it in PyBullet
under the runtime monitor; `POST /bridge/executions/{id}/obstacles` puts an obstacle
in its way; `WS /bridge/telemetry` streams the robot's state and the monitor's events.
Replays and executions live in the process that runs them. `python -m services serve bridge`.
"""

from __future__ import annotations

import asyncio
import contextlib
import sys
from collections.abc import AsyncIterator
from typing import Annotated, Any

import structlog
from fastapi import APIRouter, Depends, FastAPI, Path, Request, WebSocket, WebSocketDisconnect

from services.bridge.execution import (
    Execution,
)
from services.bridge.replay import Replay
from services.bridge.service import FINAL_EVENTS, Bridge
from services.bridge.sim import pybullet_version
from services.contracts.bridge import (
    BridgeHealth,
    ExecutionRequest,
    ExecutionStarted,
    ExecutionStatus,
    ObstacleAdded,
    ObstacleRequest,
    ReplayRequest,
    ReplayStarted,
    ReplayStatus,
)
from services.contracts.errors import (
    NotFound,
    SafeplanError,
)
from services.http.app import build_app
from services.http.auth import require_token, token_ok, websocket_token
from services.http.errors import error_responses
from services.http.probes import not_ready_reason, probe_answer, supervision
from services.settings import BridgeSettings, settings_of

log = structlog.get_logger(__name__)
SERVICE = "bridge"
ExecutionId = Annotated[str, Path(min_length=1, max_length=64, pattern=r"^[A-Za-z0-9_\-]+$")]
health_router = APIRouter(tags=["health"])
router = APIRouter(prefix="/bridge", tags=["bridge"], dependencies=[Depends(require_token)])


def get_bridge(request: Request) -> Bridge:
    bridge: Bridge = request.app.state.bridge
    return bridge


BridgeDep = Annotated[Bridge, Depends(get_bridge)]


@health_router.get(
    "/healthz",
    response_model=BridgeHealth,
    responses={503: {"model": BridgeHealth, "description": "the EKG or the validator is down"}},
)
async def healthz(request: Request) -> Any:
    bridge: Bridge = request.app.state.bridge
    ekg, validator, planner = await asyncio.gather(
        bridge.ekg.health(), _validator_health(bridge), _planner_health(bridge)
    )
    errors = [f"ekg: {ekg.error}"] if ekg.status != "ok" else []
    if validator != "ok":
        errors.append(f"validator: {validator}")
    if not bridge.events_connected:
        errors.append("events: not hearing the EKG's change events")
    body = BridgeHealth(
        status="ok" if not errors else "unavailable",
        ekg=ekg.status,
        validator="ok" if validator == "ok" else "unavailable",
        planner=planner,
        events="ok" if bridge.events_connected else "unavailable",
        simulator=pybullet_version(),
        error="; ".join(errors) or None,
        supervisor=supervision(request.app.state.settings),
    )
    return probe_answer(body)


async def readiness(request: Request) -> dict[str, str]:
    """Ready when the EKG and the validator are and the EKG's change events are heard
    (no execution starts without them); the planner is optional (plans by id)."""
    bridge: Bridge = request.app.state.bridge
    ekg, validator = await asyncio.gather(bridge.ekg.ready(), bridge.validator.ready())
    return {
        "ekg": not_ready_reason(ekg),
        "validator": not_ready_reason(validator),
        "events": "ok" if bridge.events_connected else "not hearing the EKG's change events",
    }


async def _validator_health(bridge: Bridge) -> str:
    try:
        health = await bridge.validator.health()
    except SafeplanError as exc:
        return exc.message
    return "ok" if health.status == "ok" else (health.error or health.status)


async def _planner_health(bridge: Bridge) -> str:
    try:
        health = await bridge.planner.health()
    except SafeplanError:
        return "unavailable"
    return health.status


@router.post(
    "/replays",
    status_code=202,
    response_model=ReplayStarted,
    responses=error_responses(401, 422, 503),
)
async def start_replay(bridge: BridgeDep, body: ReplayRequest) -> ReplayStarted:
    """Replay a bag into the EKG; 422 when the path is missing or is not a bag."""
    replay = await bridge.replays.start(body)
    return ReplayStarted(replay_id=replay.id)


def _replay(bridge: Bridge, replay_id: str) -> Replay:
    replay = bridge.replays.by_id.get(replay_id)
    if replay is None:
        raise NotFound(f"no replay {replay_id}")
    return replay


@router.get(
    "/replays/{replay_id}", response_model=ReplayStatus, responses=error_responses(401, 404, 422)
)
async def replay_status(bridge: BridgeDep, replay_id: ExecutionId) -> ReplayStatus:
    return _replay(bridge, replay_id).status()


@router.delete(
    "/replays/{replay_id}", response_model=ReplayStatus, responses=error_responses(401, 404, 422)
)
async def cancel_replay(bridge: BridgeDep, replay_id: ExecutionId) -> ReplayStatus:
    """Stop a replay; what it sent stays in the EKG."""
    replay = _replay(bridge, replay_id)
    await bridge.replays.cancel(replay)
    return replay.status()


@router.post(
    "/executions",
    status_code=202,
    response_model=ExecutionStarted,
    responses=error_responses(401, 404, 409, 422, 429, 503),
)
async def start_execution(bridge: BridgeDep, body: ExecutionRequest) -> ExecutionStarted:
    """Validate the plan (always), then run it: approved as is, corrected as corrected.
    Rejected or needing clarification is refused with 409; the error's `detail` holds
    the verdict and the whole validation report."""
    started = await bridge.start(body)
    return ExecutionStarted(
        execution_id=started.id, verdict=started.report.verdict, plan_id=started.plan.plan_id
    )


def _execution(bridge: Bridge, execution_id: str) -> Execution:
    ex = bridge.executions.get(execution_id)
    if ex is None:
        raise NotFound(f"no execution {execution_id}")
    return ex


@router.get(
    "/executions/{execution_id}",
    response_model=ExecutionStatus,
    responses=error_responses(401, 404, 422),
)
async def execution_status(bridge: BridgeDep, execution_id: ExecutionId) -> ExecutionStatus:
    return _execution(bridge, execution_id).status()


@router.delete(
    "/executions/{execution_id}",
    response_model=ExecutionStatus,
    responses=error_responses(401, 404, 422),
)
async def cancel_execution(bridge: BridgeDep, execution_id: ExecutionId) -> ExecutionStatus:
    """Stop the robot where it is: the execution aborts with the reason `cancelled`."""
    ex = _execution(bridge, execution_id)
    if not ex.finished:
        ex.inbox.put("cancel")
        if ex.thread is not None:
            await asyncio.to_thread(ex.thread.join, 5.0)
    return ex.status()


@router.post(
    "/executions/{execution_id}/obstacles",
    response_model=ObstacleAdded,
    responses=error_responses(401, 404, 409, 422),
)
async def add_obstacle(
    bridge: BridgeDep, execution_id: ExecutionId, body: ObstacleRequest
) -> ObstacleAdded:
    """Put an obstacle into the running simulation (the robot's perception sees it at
    the next control step) and report it to the EKG as an obstacle observation."""
    return await bridge.add_obstacle(_execution(bridge, execution_id), body)


async def telemetry_socket(websocket: WebSocket) -> None:
    """`WS /bridge/telemetry[?execution_id=...][&token=...]`: the robot's state at 10 Hz
    of simulated time and every monitor event, as JSON. With an execution id, the events
    it had before the client connected come first, and the socket closes (1000) after
    its last event (done or abort); an unknown id closes with 4404."""
    app = websocket.app
    await websocket.accept()
    if not token_ok(app.state.settings, websocket_token(websocket)):
        await websocket.close(code=4401, reason="a valid bearer token is required")
        return
    bridge: Bridge = app.state.bridge
    execution_id = websocket.query_params.get("execution_id") or None
    ex = bridge.executions.get(execution_id) if execution_id else None
    if execution_id and ex is None:
        await websocket.close(code=4404, reason=f"no execution {execution_id}")
        return

    async def watch_close() -> None:
        with contextlib.suppress(WebSocketDisconnect):
            while True:
                await websocket.receive_text()

    closer = asyncio.create_task(watch_close())
    try:
        with bridge.hub.subscribe(execution_id) as sub:
            # a late subscriber first gets what it missed: every event so far
            past = list(bridge.hub.history.get(execution_id, [])) if execution_id else []
            for message in past:
                await websocket.send_json(message.model_dump(mode="json"))
                if message.type in FINAL_EVENTS:
                    await websocket.close(code=1000)
                    return
            sent = {id(m) for m in past}
            while not closer.done():
                getter = asyncio.ensure_future(sub.queue.get())
                done, _ = await asyncio.wait({getter, closer}, return_when=asyncio.FIRST_COMPLETED)
                if getter not in done:
                    getter.cancel()
                    break
                message = getter.result()
                if id(message) in sent:
                    continue
                await websocket.send_json(message.model_dump(mode="json"))
                if execution_id and message.type in FINAL_EVENTS:
                    await websocket.close(code=1000)
                    break
    except WebSocketDisconnect:
        pass
    finally:
        closer.cancel()
        with contextlib.suppress(asyncio.CancelledError, WebSocketDisconnect):
            await closer


@contextlib.asynccontextmanager
async def lifespan(app: FastAPI) -> AsyncIterator[None]:
    # simulation threads hold the GIL in long C calls; hand it over more often so the
    # event loop (an obstacle report) and a halted robot's route request wait less
    sys.setswitchinterval(0.001)
    bridge = Bridge(app.state.settings, asyncio.get_running_loop())
    if app.state.settings.ablate:
        log.warning("ablated: evaluation only", parts=app.state.settings.ablate)
    bridge.following = asyncio.create_task(bridge.follow_events(), name="ekg-events")
    app.state.bridge = bridge
    try:
        yield
    finally:
        await bridge.close()


def create_app(settings: BridgeSettings | None = None) -> FastAPI:
    return build_app(
        service=SERVICE,
        title="safeplan bridge",
        summary="Bag replay into the EKG; plans run in PyBullet under a runtime safety monitor",
        settings=settings or settings_of(BridgeSettings),
        lifespan=lifespan,
        routers=[health_router, router],
        readiness=readiness,
        websockets={"/bridge/telemetry": telemetry_socket},
    )


app = create_app()
