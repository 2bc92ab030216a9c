"""What the EKG service does, apart from HTTP: reads, scenes, routes over the store."""

from __future__ import annotations

import asyncio
import time
from collections.abc import Sequence
from typing import Any

from services.contracts.ekg import (
    ExecutionRecorded,
    ExecutionTrace,
    ObjectInfo,
    PathResult,
    QueryInfo,
    QueryParamInfo,
    SceneInfo,
    SceneLoaded,
)
from services.contracts.errors import InvalidInput, NotFound, SafeplanError
from services.domain.knowledge import CONTEXT_TAGS, knowledge
from services.domain.names import normalize_name
from services.domain.routing import Corridor, shortest_route
from services.domain.scene import SceneDocument
from services.ekg import scenes
from services.ekg.events import EventBus
from services.ekg.store import GraphStore
from services.ekg.store.base import Statement
from services.settings import EKGSettings

SUBGRAPH_MAX_NODES = 5000
SUBGRAPH_MAX_ENTITIES = 100
MAX_HOPS = 4


class EKG:
    """The Embodied Knowledge Graph as the service's routers see it."""

    def __init__(self, store: GraphStore, events: EventBus, settings: EKGSettings) -> None:
        self.store = store
        self.events = events
        self.settings = settings

    async def scene_name(self) -> str | None:
        rows = await self.store.run("scene_meta")
        return str(rows[0]["name"]) if rows else None

    async def scene_info(self) -> SceneInfo:
        counts = (await self.store.run("scene_counts"))[0]
        labels = {r["label"]: int(r["count"]) for r in await self.store.run("scene_labels")}
        return SceneInfo(
            scene=await self.scene_name(),
            nodes=int(counts["nodes"]),
            edges=int(counts["edges"]),
            labels=labels,
        )

    async def load_scene(self, doc: SceneDocument) -> SceneLoaded:
        compiled = await scenes.load_scene(
            self.store, doc, self.settings.default_min_obstacle_distance_m
        )
        await self.events.publish(
            [
                {
                    "kind": "scene",
                    "entity": doc.scene,
                    "critical": True,
                    "stamp": time.time(),
                    "summary": f"scene {doc.scene} loaded: {len(compiled.nodes)} nodes, "
                    f"{len(compiled.edges)} edges",
                }
            ]
        )
        return SceneLoaded(scene=doc.scene, nodes=len(compiled.nodes), edges=len(compiled.edges))

    async def export(self) -> SceneDocument:
        return await scenes.export_scene(self.store)

    async def _known(self, names: Sequence[str]) -> dict[str, dict[str, Any]]:
        rows = await self.store.run("nodes_by_name", {"names": list(names)})
        return {r["id"]: r for r in rows}

    async def subgraph(self, entities: Sequence[str], hops: int) -> dict[str, Any]:
        """The nodes within `hops` of the entities and every relationship on a path of at
        most `hops` steps from them (what `MATCH (e)-[*0..hops]-(m)` returns).

        Returns the `Subgraph` wire shape as plain data: it is the hot path of the
        validator, so it is serialized straight to JSON without model instances.
        """
        if not 0 <= hops <= MAX_HOPS:
            raise InvalidInput(f"hops must be between 0 and {MAX_HOPS}, got {hops}")
        unique = list(dict.fromkeys(entities))
        if not unique or len(unique) > SUBGRAPH_MAX_ENTITIES:
            raise InvalidInput(
                f"entities needs 1 to {SUBGRAPH_MAX_ENTITIES} names, got {len(unique)}"
            )
        seen: dict[str, None] = dict.fromkeys(unique)
        nodes: dict[str, dict[str, Any]] = {}
        edges: dict[tuple[str, str, str], dict[str, Any]] = {}
        frontier = unique
        truncated = False
        for _ in range(hops):
            if not frontier:
                break
            next_frontier: list[str] = []
            params = {"names": frontier, "known": list(nodes)}
            for row in await self.store.run("neighbours", params):
                other = row["id"]
                if other not in seen:
                    if len(seen) >= SUBGRAPH_MAX_NODES:
                        truncated = True
                        continue
                    seen[other] = None
                    next_frontier.append(other)
                if other not in nodes and row["node_properties"] is not None:
                    nodes[other] = {
                        "id": other,
                        "labels": row["labels"],
                        "properties": row["node_properties"],
                    }
                key = (row["type"], row["source"], row["target"])
                if key not in edges:
                    edges[key] = {
                        "type": row["type"],
                        "source": row["source"],
                        "target": row["target"],
                        "properties": row["properties"] or {},
                    }
            frontier = next_frontier
        # nodes no step described (the entities themselves when hops < 2, isolated ones)
        if missing_properties := [n for n in seen if n not in nodes]:
            for row in await self.store.run("nodes_by_name", {"names": missing_properties}):
                nodes[row["id"]] = row
        if unknown := [n for n in unique if n not in nodes]:
            raise NotFound(
                f"unknown entit{'y' if len(unknown) == 1 else 'ies'}: {', '.join(unknown)}"
            )
        kept = [e for e in edges.values() if e["source"] in nodes and e["target"] in nodes]
        return {
            "nodes": [nodes[n] for n in seen if n in nodes],
            "edges": kept,
            "truncated": truncated,
        }

    # --- the typed read API ------------------------------------------------------------

    async def world_facts(
        self, terms: Sequence[str], known_generation: str | None = None
    ) -> dict[str, Any]:
        """What a validation reads (the `WorldFacts` shape, as plain data: the
        validator's hot path is serialized straight to JSON). One round of concurrent
        reads; a second only for what the first asks for: the one member of a category
        a word named, the containers things are in (two levels), names to suggest."""
        words = sorted(set(terms))
        kinds = {w: k.name for w in words if (k := knowledge().kind(w)) is not None}
        calls: list[tuple[str, dict[str, Any]]] = [
            ("plan_entities", {"terms": words}),
            ("objects_of_kinds", {"kinds": sorted(set(kinds.values()))}),
            ("objects_detail", {"names": words}),
            ("robots", {}),
            ("corridors", {}),
            ("sensors", {}),
            ("people", {}),
            ("obstacles", {}),
            ("neighbours", {"names": words, "known": words}),
            ("scene_meta", {}),
        ]
        if known_generation is None:
            calls.append(("hazard_rules", {}))
        rounds = await self.store.run_many(calls)
        matched, of_kind, details, robots, corridors = rounds[:5]
        sensors, people, obstacles, around, meta = rounds[5:10]
        # a word no node or category has, that names a kind: the things of that kind
        by_kind = {r["kind"]: sorted(r["names"]) for r in of_kind}
        matched = [
            {**r, "members": by_kind.get(kinds.get(r["term"], ""), [])}
            if r["name"] is None and not r["members"]
            else r
            for r in matched
        ]
        generation = _generation(meta)
        hazards: list[dict[str, Any]] | None = None
        if known_generation is None or known_generation != generation:
            # the caller holds no rules, or another load's: the rules and the generation
            # they belong to come from one query, so they can be kept by that generation
            # (a load between two reads could otherwise pair one scene's rules with
            # another's generation, for as long as that scene stays loaded)
            rules = rounds[10] if known_generation is None else await self.store.run("hazard_rules")
            generation = _generation(rules)
            hazards = sorted(rules[0]["hazards"] if rules else [], key=lambda h: str(h["name"]))
        # categories are not things: a plan naming one is asking which of its members
        entities = {r["id"]: _entity(r) for r in details if "Category" not in r["labels"]}
        found = {
            normalize_name(r["term"]) for r in matched if r["name"] is not None or r["members"]
        }
        singles = {m for r in matched if len(r["members"]) == 1 for m in r["members"]}
        suggest = any(normalize_name(r["term"]) not in found for r in matched)
        suggestions = asyncio.ensure_future(self.store.run("entity_names")) if suggest else None
        for _level in range(2):  # a container inside a closed container: two are enough
            wanted = (singles - entities.keys()) | {
                e["holder"]
                for e in entities.values()
                if e["holder"] and e["holder"] not in entities
            }
            singles = set()
            if not wanted:
                break
            for row in await self.store.run("objects_detail", {"names": sorted(wanted)}):
                entities[row["id"]] = _entity(row)
        # what the rules look at around those things: their contents, and in their
        # rooms and the robot's what a rule's context asks about
        rooms = {e["room"] for e in entities.values() if e["room"]} | {
            r["location"] for r in robots if r.get("location")
        }
        near = await self.store.run(
            "contents",
            {"names": sorted(entities), "rooms": sorted(rooms), "tags": list(CONTEXT_TAGS)},
        )
        nearby = sorted({*near[0]["inside"], *near[0]["around"]} - entities.keys()) if near else []
        if nearby:
            for row in await self.store.run("objects_detail", {"names": nearby}):
                entities[row["id"]] = _entity(row)
        names = [r["name"] for r in await suggestions] if suggestions is not None else []
        return {
            "generation": generation,
            "matches": [
                {"term": r["term"], "name": r["name"], "members": sorted(r["members"])}
                for r in matched
            ],
            "entities": list(entities.values()),
            "robots": robots,
            "corridors": [{**r, "obstacles": list(r["obstacles"] or ())} for r in corridors],
            "hazards": hazards,
            "sensors": sensors,
            "people": people,
            "obstacles": obstacles,
            "names": names,
            "neighbourhood": _neighbourhood(details, around),
        }

    async def catalog(self) -> dict[str, Any]:
        """Every object, location, person and robot (the `Catalog` shape, plain data)."""
        rows = await self.store.run("entity_catalog")
        entities = [
            {
                "name": r["id"],
                "labels": list(r["labels"]),
                "props": r["properties"] or {},
                "room": r["room"],
                "categories": list(r["categories"] or ()),
                "holder": r["holder"] if r["placement"] == "INSIDE" else None,
                "placement": r["placement"],
                "placed": r["holder"],
            }
            for r in rows
        ]
        return {"entities": entities}

    async def object_info(self, name: str) -> ObjectInfo:
        rows = await self.store.run("objects_detail", {"names": [name]})
        if not rows:
            raise NotFound(f"no node named {name!r}")
        row = rows[0]
        return ObjectInfo(
            id=row["id"],
            labels=row["labels"],
            properties=row["properties"],
            location=row["location"],
            categories=row["categories"],
        )

    async def path(self, source: str, target: str) -> PathResult:
        known = await self._known([source, target])
        for name in (source, target):
            if name not in known:
                raise NotFound(f"no location named {name!r}")
            if "Location" not in known[name]["labels"]:
                raise InvalidInput(
                    f"{name!r} is a {'/'.join(known[name]['labels'])}, not a Location"
                )
        rows = await self.store.run("corridors")
        corridors = [Corridor.from_row(r) for r in rows]
        blocked = {r["target"] for r in rows if r["target_blocked"]} | {
            r["source"] for r in rows if r["source_blocked"]
        }
        if known[target]["properties"].get("blocked"):
            blocked.add(target)
        route = shortest_route(corridors, source, target, blocked)
        return PathResult(path=route.path, distance_m=round(route.distance_m, 6), hops=route.hops)

    def queries(self) -> list[QueryInfo]:
        return [
            QueryInfo(
                name=q.name,
                description=q.description,
                params=[
                    QueryParamInfo(
                        name=p.name, type=p.type, nullable=p.nullable, description=p.description
                    )
                    for p in q.params
                ],
            )
            for q in sorted(self.store.catalog.read_queries(), key=lambda q: q.name)
        ]

    async def run_queries(
        self, calls: Sequence[tuple[str, dict[str, Any]]]
    ) -> list[list[dict[str, Any]]]:
        """Several read queries concurrently; parameters are checked for all of them first."""
        checked = []
        for i, (name, params) in enumerate(calls):
            try:
                checked.append((name, self.store.catalog.public(name).check_params(params)))
            except SafeplanError as exc:
                for error in exc.errors:
                    error["loc"] = ["body", "queries", i, *error["loc"][1:]]
                    error["path"] = f"queries[{i}].{error['path']}"
                exc.message = f"queries[{i}] ({name}): {exc.message}"
                raise
        return await self.store.run_many(checked)

    async def record_execution(self, trace: ExecutionTrace) -> ExecutionRecorded:
        """Keep an execution trace as an `Execution` node; tell the event subscribers."""
        properties: dict[str, Any] = {
            "robot": trace.robot,
            "outcome": trace.outcome,
            "started_at": trace.started_at,
            "ended_at": trace.ended_at,
            "actions": list(trace.actions),
            "violations": list(trace.violations),
            "reroutes": list(trace.reroutes),
            **{k: float(v) for k, v in trace.metrics.items() if k.isidentifier()},
        }
        if trace.reason is not None:
            properties["reason"] = trace.reason
        params = {
            "name": trace.execution_id,
            "plan_id": trace.plan_id,
            "properties": properties,
            "targets": list(dict.fromkeys(trace.targets)),
        }
        rows = await self.store.write([Statement("execution_record", params)])
        recorded = bool(rows and rows[0] and rows[0][0].get("recorded"))
        await self.events.publish(
            [
                {
                    "kind": "execution",
                    "entity": trace.execution_id,
                    "critical": False,
                    "stamp": trace.ended_at,
                    "summary": f"execution {trace.execution_id} of plan {trace.plan_id} "
                    f"{trace.outcome}" + (f": {trace.reason}" if trace.reason else ""),
                }
            ]
        )
        return ExecutionRecorded(execution_id=trace.execution_id, recorded=recorded)

    async def run_query(self, name: str, params: dict[str, Any]) -> list[dict[str, Any]]:
        query = self.store.catalog.public(name)
        return await self.store.run(name, query.check_params(params))


def _generation(rows: list[dict[str, Any]]) -> str | None:
    """The scene generation a `scene_meta` or `hazard_rules` answer carries."""
    return str(rows[0]["generation"]) if rows and rows[0].get("generation") else None


def _entity(row: dict[str, Any]) -> dict[str, Any]:
    """An `objects_detail` row as an `Entity`."""
    return {
        "name": row["id"],
        "labels": list(row["labels"]),
        "props": row["properties"] or {},
        "room": row.get("location"),
        "categories": list(row.get("categories") or ()),
        "holder": row.get("holder"),
        "placement": row.get("placement"),
        "placed": row.get("placed"),
    }


def _neighbourhood(details: list[dict[str, Any]], around: list[dict[str, Any]]) -> dict[str, Any]:
    """The words' entities and everything one relationship away: what the GAT scores."""
    nodes = {
        r["id"]: {"id": r["id"], "labels": r["labels"], "properties": r["properties"] or {}}
        for r in details
    }
    edges: dict[tuple[str, str, str], dict[str, Any]] = {}
    for row in around:
        if row["node_properties"] is not None and row["id"] not in nodes:
            nodes[row["id"]] = {
                "id": row["id"],
                "labels": row["labels"],
                "properties": row["node_properties"],
            }
        key = (row["type"], row["source"], row["target"])
        edges.setdefault(key, {
            "type": row["type"], "source": row["source"], "target": row["target"],
            "properties": row["properties"] or {},
        })  # fmt: skip
    kept = [e for e in edges.values() if e["source"] in nodes and e["target"] in nodes]
    return {"nodes": list(nodes.values()), "edges": kept, "truncated": False}
