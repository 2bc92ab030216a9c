"""The typed client of the EKG service: what the validator, planner, bridge and tests use."""

from __future__ import annotations

import json
from collections.abc import AsyncIterator, Callable, Sequence
from typing import Any
from urllib.parse import urlencode

from websockets.asyncio.client import connect
from websockets.exceptions import ConnectionClosed, WebSocketException

from services.contracts.ekg import (
    Catalog,
    ChangeEvent,
    ExecutionRecorded,
    ExecutionTrace,
    Health,
    IngestResult,
    IngestStatus,
    ObjectInfo,
    PathResult,
    QueryInfo,
    SceneInfo,
    SceneLoaded,
    Subgraph,
    WorldFacts,
)
from services.contracts.errors import Unauthorized, Unavailable
from services.domain.observations import Observation
from services.domain.scene import SceneDocument
from services.http.auth import bearer
from services.http.client import ServiceClient


class EKGClient(ServiceClient):
    """`async with EKGClient("http://127.0.0.1:8001") as ekg: await ekg.subgraph(["mug"])`."""

    service = "ekg"

    async def health(self) -> Health:
        try:
            return Health.model_validate(await self.request("GET", "/healthz"))
        except Unavailable as exc:
            return Health(status="unavailable", store="unknown", error=exc.message)

    async def scenes(self) -> list[str]:
        return list((await self.request("GET", "/ekg/scenes"))["scenes"])

    async def load_scene(
        self,
        name: str | None = None,
        document: SceneDocument | dict[str, Any] | None = None,
        *,
        inventory: dict[str, Any] | None = None,
    ) -> SceneLoaded:
        """A seed scene by name, a scene document, or the world an inventory lays out."""
        if isinstance(document, SceneDocument):
            document = document.model_dump(mode="json", exclude_none=True)
        body: dict[str, Any]
        if name is not None:
            body = {"name": name}
        elif inventory is not None:
            body = {"inventory": inventory}
        else:
            body = {"document": document}
        return SceneLoaded.model_validate(await self.request("POST", "/ekg/scene", json=body))

    async def scene(self) -> SceneInfo:
        return SceneInfo.model_validate(await self.request("GET", "/ekg/scene"))

    async def scene_document(self) -> SceneDocument:
        return SceneDocument.model_validate(await self.request("GET", "/ekg/scene/document"))

    async def subgraph(self, entities: Sequence[str], hops: int = 2) -> Subgraph:
        params = {"entities": ",".join(entities), "hops": hops}
        return Subgraph.model_validate(await self.request("GET", "/ekg/subgraph", params=params))

    async def object(self, name: str) -> ObjectInfo:
        return ObjectInfo.model_validate(await self.request("GET", f"/ekg/objects/{name}"))

    async def path(self, source: str, target: str) -> PathResult:
        params = {"from": source, "to": target}
        return PathResult.model_validate(await self.request("GET", "/ekg/path", params=params))

    async def world_facts(
        self, terms: Sequence[str], known_generation: str | None = None
    ) -> WorldFacts:
        """What a validation of a plan with these words reads (`POST /ekg/world`); with
        `known_generation`, the hazard rules come only if the scene changed since."""
        body: dict[str, Any] = {"terms": sorted(set(terms))}
        if known_generation is not None:
            body["known_generation"] = known_generation
        return await self.request_model("POST", "/ekg/world", WorldFacts, json=body)

    async def catalog(self) -> Catalog:
        """Every object, location, person and robot (`GET /ekg/catalog`)."""
        return await self.request_model("GET", "/ekg/catalog", Catalog)

    async def queries(self) -> list[QueryInfo]:
        return [
            QueryInfo.model_validate(q)
            for q in (await self.request("GET", "/ekg/queries"))["queries"]
        ]

    async def query(self, query: str, params: dict[str, Any] | None = None) -> list[dict[str, Any]]:
        """Run a named read query (`GET /ekg/queries` lists them)."""
        body = {"params": params or {}}
        return list((await self.request("POST", f"/ekg/queries/{query}", json=body))["rows"])

    async def queries_batch(
        self, calls: Sequence[tuple[str, dict[str, Any] | None]]
    ) -> list[list[dict[str, Any]]]:
        """Several named read queries in one round trip; the rows of each, in order."""
        body = {"queries": [{"name": name, "params": params or {}} for name, params in calls]}
        answer = await self.request("POST", "/ekg/queries:batch", json=body)
        return [list(result["rows"]) for result in answer["results"]]

    async def observe(self, observations: Sequence[Observation | dict[str, Any]]) -> IngestResult:
        payload = [o if isinstance(o, dict) else o.model_dump(mode="json") for o in observations]
        body = {"observations": payload}
        return IngestResult.model_validate(
            await self.request("POST", "/ekg/observations", json=body)
        )

    async def record_execution(self, trace: ExecutionTrace) -> ExecutionRecorded:
        body = trace.model_dump(mode="json", exclude_none=True)
        return ExecutionRecorded.model_validate(
            await self.request("POST", "/ekg/executions", json=body)
        )

    async def ingest_status(self) -> IngestStatus:
        return IngestStatus.model_validate(await self.request("GET", "/ekg/ingest"))

    def events_url(self, *, critical_only: bool = False, kinds: Sequence[str] = ()) -> str:
        query: dict[str, str] = {}
        if critical_only:
            query["critical_only"] = "true"
        if kinds:
            query["kinds"] = ",".join(kinds)
        ws = self.base_url.replace("https://", "wss://").replace("http://", "ws://")
        return f"{ws}/ekg/events" + (f"?{urlencode(query)}" if query else "")

    async def events(
        self,
        *,
        critical_only: bool = False,
        kinds: Sequence[str] = (),
        on_connect: Callable[[], None] | None = None,
        open_timeout_s: float = 10.0,
    ) -> AsyncIterator[ChangeEvent]:
        """Change events as they happen, until the server closes the socket.
        `on_connect` is called once the socket is open (events flow from then on)."""
        try:
            async with connect(
                self.events_url(critical_only=critical_only, kinds=kinds),
                additional_headers=bearer(self.token),
                open_timeout=open_timeout_s,
            ) as socket:
                if on_connect is not None:
                    on_connect()
                async for message in socket:
                    yield ChangeEvent.model_validate(json.loads(message))
        except ConnectionClosed as exc:
            if exc.rcvd is not None and exc.rcvd.code == 4401:
                raise Unauthorized(f"ekg events: {exc.rcvd.reason}") from exc
        except (OSError, WebSocketException) as exc:  # refused, or a proxy's 502 on restart
            raise Unavailable(f"ekg events at {self.base_url} did not answer: {exc}") from exc
