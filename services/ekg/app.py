"""The EKG service (port 8001): the Embodied Knowledge Graph over HTTP and WebSocket.

`python -m services serve ekg` or `uvicorn services.ekg.app:app`. The lifespan owns the
graph store, the Redis client, the event fan-out and the ingest consumer; when the
configured FalkorDB does not answer it starts the embedded one.
"""

from __future__ import annotations

import asyncio
import contextlib
from collections.abc import AsyncIterator
from typing import Annotated, Any

import redis.asyncio as aioredis
import structlog
from fastapi import (
    APIRouter,
    Body,
    Depends,
    FastAPI,
    Path,
    Query,
    Request,
    WebSocket,
    WebSocketDisconnect,
)
from starlette.websockets import WebSocketState

from services.contracts.ekg import (
    Catalog,
    ExecutionRecorded,
    ExecutionTrace,
    Health,
    IngestResult,
    IngestStatus,
    KindInfo,
    KnowledgeInfo,
    ObjectInfo,
    ObservationBatch,
    PathResult,
    QueryBatch,
    QueryBatchResult,
    QueryList,
    QueryRequest,
    QueryResult,
    RuleInfo,
    SceneInfo,
    SceneList,
    SceneLoaded,
    SceneRequest,
    Subgraph,
    WorldFacts,
    WorldRequest,
)
from services.contracts.errors import NotFound, SafeplanError, Unavailable
from services.contracts.wire import NAME_PATTERN
from services.domain.knowledge import HAZARD_FAMILIES, knowledge
from services.domain.knowledge.inventory import scene_from_inventory
from services.domain.scene import SceneDocument, parse_document, seed_document, seed_scene_names
from services.ekg.events import EventBus
from services.ekg.ingest import Ingestor
from services.ekg.service import EKG
from services.ekg.store import open_store
from services.ekg.store.embedded import EmbeddedFalkorDB, ping, port_of
from services.http.app import build_app
from services.http.auth import require_token, token_ok, websocket_token
from services.http.errors import error_responses
from services.http.probes import probe_answer, supervision
from services.http.responses import FastJSONResponse
from services.settings import EKGSettings, settings_of

log = structlog.get_logger(__name__)

SERVICE = "ekg"


def get_ekg(request: Request) -> EKG:
    return request.app.state.ekg  # type: ignore[no-any-return]


def get_ingestor(request: Request) -> Ingestor:
    return request.app.state.ingestor  # type: ignore[no-any-return]


EKGDep = Annotated[EKG, Depends(get_ekg)]
IngestorDep = Annotated[Ingestor, Depends(get_ingestor)]

health_router = APIRouter(tags=["health"])
router = APIRouter(prefix="/ekg", tags=["ekg"], dependencies=[Depends(require_token)])


@health_router.get(
    "/healthz",
    response_model=Health,
    responses={503: {"model": Health, "description": "the graph store does not answer"}},
)
async def healthz(request: Request) -> Any:
    ekg: EKG = request.app.state.ekg
    supervisor = supervision(request.app.state.settings)
    try:
        await ekg.store.ping()
        scene = await ekg.scene_name()
    except SafeplanError as exc:
        return probe_answer(
            Health(
                status="unavailable",
                store=ekg.store.backend,
                error=exc.message,
                supervisor=supervisor,
            )
        )
    return Health(status="ok", store=ekg.store.backend, scene=scene, supervisor=supervisor)


async def readiness(request: Request) -> dict[str, str]:
    """Ready when the store answers and the configured scene (SAFEPLAN_SCENE) is loaded."""
    ekg: EKG = request.app.state.ekg
    checks: dict[str, str] = {}
    try:
        await ekg.store.ping()
        checks["store"] = "ok"
    except SafeplanError as exc:
        checks["store"] = exc.message
    configured: str | None = request.app.state.settings.scene
    if configured is not None:
        loader: SceneLoader = request.app.state.scene_loader
        checks["scene"] = "ok" if loader.done else loader.status
    return checks


class SceneLoader:
    """Loads SAFEPLAN_SCENE at start (into an empty graph, or replacing it with
    SAFEPLAN_SCENE_ON_START=replace), retrying while the store does not answer:
    `/readyz` waits for it, so nobody reads the graph before the world is in it."""

    RETRY_S = 1.0

    def __init__(self, ekg: EKG, scene: str, replace: bool) -> None:
        self.ekg = ekg
        self.scene = scene
        self.replace = replace
        self.done = False
        self.status = f"loading scene {scene}"

    async def attempt(self) -> bool:
        try:
            if self.replace or await self.ekg.scene_name() is None:
                await self.ekg.load_scene(seed_document(self.scene))
                log.info("scene_loaded_at_start", scene=self.scene, replaced=self.replace)
        except Unavailable as exc:
            self.status = f"scene {self.scene} not loaded yet: {exc.message}"
            log.warning("scene_not_loaded_at_start", scene=self.scene, error=exc.message)
            return False
        self.done = True
        return True

    async def run(self) -> None:
        while not await self.attempt():
            await asyncio.sleep(self.RETRY_S)


@router.get("/scenes", response_model=SceneList, responses=error_responses(401))
async def list_scenes() -> SceneList:
    return SceneList(scenes=seed_scene_names())


@router.post("/scene", response_model=SceneLoaded, responses=error_responses(401, 404, 422, 503))
async def load_scene(ekg: EKGDep, body: SceneRequest) -> SceneLoaded:
    """Replace the graph by a seed scene (`name`), the given scene `document`, or the
    world an `inventory` lays out (an unknown kind is a 422 naming the nearest ones)."""
    if body.name is not None:
        doc = seed_document(body.name)
    elif body.inventory is not None:
        doc = scene_from_inventory(body.inventory, prefix=("body", "inventory"))
    else:
        assert body.document is not None  # the model admits exactly one
        doc = parse_document(body.document.model_dump())
    return await ekg.load_scene(doc)


@router.get("/scene", response_model=SceneInfo, responses=error_responses(401, 503))
async def scene_info(ekg: EKGDep) -> SceneInfo:
    return await ekg.scene_info()


@router.get("/scene/document", response_model=SceneDocument, responses=error_responses(401, 503))
async def scene_document(ekg: EKGDep) -> SceneDocument:
    """The current graph as a scene document: loading it again gives the same graph."""
    return await ekg.export()


@router.get("/knowledge", response_model=KnowledgeInfo, responses=error_responses(401, 503))
async def knowledge_info(ekg: EKGDep) -> KnowledgeInfo:
    """The household knowledge base's size and the hazard rules loaded with the scene."""
    kb = knowledge()
    rows = await ekg.store.run("hazards")
    rules = [
        RuleInfo(
            name=r["name"],
            severity=r["severity"],
            family=r["properties"].get("family"),
            when=r["properties"].get("when") or "step",
            description=r["properties"].get("description") or "",
            advice=r["properties"].get("advice"),
            source=r["properties"].get("source") or "scene",
        )
        for r in rows
    ]
    return KnowledgeInfo(
        kinds=len(kb.kinds),
        categories=len(kb.categories),
        families=list(HAZARD_FAMILIES),
        rules=rules,
    )


@router.get(
    "/knowledge/kinds/{name}", response_model=KindInfo, responses=error_responses(401, 404, 422)
)
async def kind_info(name: Annotated[str, Path(max_length=128)]) -> KindInfo:
    """A kind by any name people use ("trash can", "GarbageCan", "mugs")."""
    kb = knowledge()
    kind = kb.kind(name)
    if kind is None:
        near = kb.suggest(name)
        raise NotFound(
            f"no kind {name!r} in the knowledge base"
            + (f"; the nearest: {', '.join(near)}" if near else "")
        )
    return KindInfo(
        name=kind.name,
        categories=list(kind.categories),
        synonyms=list(kind.synonyms),
        tags=sorted(kind.tags),
        affords=sorted(kind.affords),
        states=sorted(kind.states),
        properties=dict(kind.properties),
    )


@router.get("/subgraph", response_model=Subgraph, responses=error_responses(401, 404, 422, 503))
async def subgraph(
    ekg: EKGDep,
    entities: Annotated[
        str,
        Query(
            min_length=1,
            max_length=8_000,
            pattern=r"^[A-Za-z0-9_.:,\- ]+$",
            description="comma-separated node names",
            examples=["mug,dining_table"],
        ),
    ],
    hops: Annotated[int, Query(ge=0, le=4, description="how far to expand (0-4)")] = 2,
) -> Any:
    names = [n.strip() for n in entities.split(",") if n.strip()]
    return FastJSONResponse(await ekg.subgraph(names, hops))


NameInPath = Annotated[str, Path(min_length=1, max_length=128, pattern=NAME_PATTERN)]


@router.get(
    "/objects/{name}", response_model=ObjectInfo, responses=error_responses(401, 404, 422, 503)
)
async def object_info(ekg: EKGDep, name: NameInPath) -> ObjectInfo:
    return await ekg.object_info(name)


@router.get("/path", response_model=PathResult, responses=error_responses(401, 404, 422, 503))
async def path(
    ekg: EKGDep,
    source: Annotated[str, Query(alias="from", min_length=1, max_length=128, pattern=NAME_PATTERN)],
    target: Annotated[str, Query(alias="to", min_length=1, max_length=128, pattern=NAME_PATTERN)],
) -> PathResult:
    """Shortest route by distance, never through a blocked corridor or location."""
    return await ekg.path(source, target)


@router.post("/world", response_model=WorldFacts, responses=error_responses(401, 422, 503))
async def world_facts(ekg: EKGDep, body: WorldRequest) -> Any:
    """Everything a validation of a plan with these words reads, typed, in one request:
    what the words name, those things, the robot, corridors, hazard rules, sensors,
    people and obstacles as they are now, and the neighbourhood the GAT scores."""
    return FastJSONResponse(await ekg.world_facts(body.terms, body.known_generation))


@router.get("/catalog", response_model=Catalog, responses=error_responses(401, 503))
async def catalog(ekg: EKGDep) -> Any:
    """Every object, location, person and robot, typed: what the planner grounds on."""
    return FastJSONResponse(await ekg.catalog())


@router.get("/queries", response_model=QueryList, responses=error_responses(401))
async def list_queries(ekg: EKGDep) -> QueryList:
    return QueryList(queries=ekg.queries())


@router.post(
    "/queries:batch",
    response_model=QueryBatchResult,
    responses=error_responses(401, 404, 422, 503),
)
async def run_queries(ekg: EKGDep, body: QueryBatch) -> QueryBatchResult:
    """Several named read queries in one request (the validator's world in one call)."""
    rows = await ekg.run_queries([(q.name, q.params) for q in body.queries])
    return QueryBatchResult(results=[QueryResult(rows=r) for r in rows])


@router.post(
    "/queries/{name}", response_model=QueryResult, responses=error_responses(401, 404, 422, 503)
)
async def run_query(
    ekg: EKGDep, name: NameInPath, body: Annotated[QueryRequest | None, Body()] = None
) -> QueryResult:
    """Run a named read query; parameters must match its declaration exactly."""
    params = body.params if body is not None else {}
    return QueryResult(rows=await ekg.run_query(name, params))


@router.post("/observations", response_model=IngestResult, responses=error_responses(401, 422, 503))
async def observations(ingestor: IngestorDep, body: ObservationBatch) -> IngestResult:
    """Apply critical observations now and queue the rest; a bad one refuses the batch."""
    return await ingestor.submit(body.observations)


@router.post(
    "/executions", response_model=ExecutionRecorded, responses=error_responses(401, 422, 503)
)
async def record_execution(ekg: EKGDep, body: ExecutionTrace) -> ExecutionRecorded:
    """Keep what the bridge ran as an `Execution` trace (read it back with the named
    query `execution_trace`); sending the same execution id again updates it."""
    return await ekg.record_execution(body)


@router.get("/ingest", response_model=IngestStatus, responses=error_responses(401, 503))
async def ingest_status(ingestor: IngestorDep) -> IngestStatus:
    return await ingestor.status()


async def events_socket(websocket: WebSocket) -> None:
    """`WS /ekg/events[?critical_only=true&kinds=obstacle,human][&token=...]`: one JSON
    message a change. Closes with 4401 on a bad token, 1013 when the client lags."""
    app = websocket.app
    if not token_ok(app.state.settings, websocket_token(websocket)):
        # accept first, so the client gets a close code and a reason, not a bare 403
        await websocket.accept()
        await websocket.close(code=4401, reason="a valid bearer token is required")
        return
    critical_only = websocket.query_params.get("critical_only", "false").lower() in ("1", "true")
    kinds_param = websocket.query_params.get("kinds")
    kinds = {k for k in kinds_param.split(",") if k} if kinds_param else None
    await websocket.accept()
    bus: EventBus = app.state.events

    async def watch_close() -> None:
        with contextlib.suppress(WebSocketDisconnect):
            while True:
                await websocket.receive_text()  # clients have nothing to say; wait for close

    closer = asyncio.create_task(watch_close())
    try:
        async with bus.subscribe() as sub:
            while not closer.done():
                getter = asyncio.ensure_future(sub.queue.get())
                done, _ = await asyncio.wait({getter, closer}, return_when=asyncio.FIRST_COMPLETED)
                if getter not in done:
                    getter.cancel()
                    break
                event = getter.result()
                if sub.lagged:
                    await websocket.close(code=1013, reason="too slow: events were dropped")
                    return
                if critical_only and not event["critical"]:
                    continue
                if kinds is not None and event["kind"] not in kinds:
                    continue
                await websocket.send_json(event)
    except WebSocketDisconnect:
        pass
    finally:
        closer.cancel()
        if websocket.client_state == WebSocketState.CONNECTED:
            with contextlib.suppress(RuntimeError):
                await websocket.close()


@contextlib.asynccontextmanager
async def lifespan(app: FastAPI) -> AsyncIterator[None]:
    settings: EKGSettings = app.state.settings
    embedded: EmbeddedFalkorDB | None = None
    needs_falkordb = settings.graph_backend == "falkordb" or settings.redis_url is None
    if (
        needs_falkordb
        and settings.embedded_db
        and not await asyncio.to_thread(ping, settings.falkordb_url)
    ):
        embedded = EmbeddedFalkorDB(port_of(settings.falkordb_url), settings.data_dir)
        await asyncio.to_thread(embedded.start)
        log.info("embedded_falkordb_started", url=embedded.url, data_dir=str(embedded.data_dir))
    store = open_store(settings)
    redis = aioredis.Redis.from_url(settings.effective_redis_url, decode_responses=True)
    prefix = f"safeplan:{settings.graph_name}:"
    events = EventBus(redis, prefix, settings.events_maxlen)
    ekg = EKG(store, events, settings)
    ingestor = Ingestor(store, redis, events, settings, prefix)
    app.state.ekg, app.state.events, app.state.ingestor = ekg, events, ingestor
    tasks = [asyncio.create_task(events.run()), asyncio.create_task(ingestor.consume_forever())]
    try:
        await store.ensure_schema()
    except Unavailable as exc:
        log.error("graph_store_unavailable_at_start", error=exc.message)  # healthz says 503
    if settings.scene is not None:
        # a name that is no seed scene fails the start: a typo must not serve an empty world
        seed_document(settings.scene)
        loader = SceneLoader(ekg, settings.scene, settings.scene_on_start == "replace")
        app.state.scene_loader = loader
        if not await loader.attempt():
            tasks.append(asyncio.create_task(loader.run()))
    try:
        yield
    finally:
        for task in tasks:
            task.cancel()
        await asyncio.gather(*tasks, return_exceptions=True)
        await store.close()
        await redis.aclose()
        if embedded is not None:
            await asyncio.to_thread(embedded.stop)


def create_app(settings: EKGSettings | None = None) -> FastAPI:
    settings = settings or settings_of(EKGSettings)
    return build_app(
        service=SERVICE,
        title="safeplan EKG",
        summary="The Embodied Knowledge Graph of the robot's world",
        settings=settings,
        lifespan=lifespan,
        routers=[health_router, router],
        readiness=readiness,
        websockets={"/ekg/events": events_socket},
        body_limits={
            "/ekg/scene": settings.max_bulk_body_bytes,
            "/ekg/observations": settings.max_bulk_body_bytes,
        },
    )


app = create_app()
