"""A `World` for one plan, read from the EKG service in two rounds of parallel queries.

One batch (`POST /ekg/queries:batch`): what the plan's words name (`plan_entities`),
the details of those nodes (`objects_detail`: room, categories, container), the
robot, corridors, hazards, sensors and people. A second batch only when the plan
needs it: the one member of a category it named, the containers its objects are in,
names to suggest for a word the EKG does not know. The batch also brings the
neighbourhood the GAT scores: the plan's entities and everything one hop away.
Any EKG failure propagates as `Unavailable`: no world, no verdict (fail closed).
"""

from __future__ import annotations

import time
from collections.abc import Iterable
from dataclasses import dataclass
from typing import Any

from services.contracts.ekg import Edge, Node, Subgraph
from services.contracts.plan import TaskPlan
from services.domain.limits import PERSON_RADIUS_M
from services.domain.names import normalize_name
from services.domain.routing import Corridor
from services.ekg.client import EKGClient
from services.validator.world import (
    ROBOT_FOOTPRINT_RADIUS_M,
    Entity,
    HazardRule,
    Obstruction,
    Robot,
    Sensor,
    World,
)


@dataclass
class Loaded:
    world: World
    neighbourhood: Subgraph
    timings_ms: dict[str, float]


def plan_terms(plan: TaskPlan) -> list[str]:
    """Every name a plan uses, as written and normalized."""
    texts: list[str] = [arg for action in plan.actions for arg in action.args]
    spatial = plan.spatial_relationships or {}
    if isinstance(spatial.get("object"), str):
        texts.append(spatial["object"])
    for part in ("source", "destination"):
        where = spatial.get(part)
        if isinstance(where, dict):
            texts += [
                v
                for k, v in where.items()
                if k in ("location", "container_or_surface") and isinstance(v, str)
            ]
    return sorted({t for text in texts for t in (text, normalize_name(text)) if t})


def _entity(row: dict[str, Any]) -> Entity:
    return Entity(
        name=row["id"],
        labels=tuple(row["labels"]),
        props=row["properties"] or {},
        room=row.get("location"),
        categories=tuple(row.get("categories") or ()),
        holder=row.get("holder"),
    )


async def load_world(ekg: EKGClient, terms: Iterable[str]) -> Loaded:
    """One batch of read queries (a second only for category members, containers and
    name suggestions, when the plan needs them)."""
    timings: dict[str, float] = {}
    start = time.perf_counter()
    terms = sorted(set(terms))
    batch = await ekg.queries_batch(
        [
            ("plan_entities", {"terms": terms}),
            ("objects_detail", {"names": terms}),
            ("robots", None),
            ("corridors", None),
            ("hazards", None),
            ("sensors", None),
            ("people", None),
            ("obstacles", None),
            ("neighbours", {"names": terms, "known": terms}),
        ]
    )
    matched, details, robots, corridors, hazards, sensors, people, obstacles, around = batch
    timings["ekg_round_1"] = (time.perf_counter() - start) * 1000
    # categories are not things: a plan naming one is asking which of its members
    entities = {row["id"]: _entity(row) for row in details if "Category" not in row["labels"]}
    members: dict[str, tuple[str, ...]] = {}
    for row in matched:
        if row["members"]:
            members[row["term"]] = tuple(sorted(row["members"]))
    found = {normalize_name(row["term"]) for row in matched if row["name"] or row["members"]}
    missing_detail = {m for ms in members.values() if len(ms) == 1 for m in ms} - entities.keys()
    holders = {e.holder for e in entities.values() if e.holder and e.holder not in entities}
    suggest = any(normalize_name(row["term"]) not in found for row in matched)
    if missing_detail or holders or suggest:
        start = time.perf_counter()
        calls: list[tuple[str, dict[str, Any] | None]] = []
        if missing_detail or holders:
            calls.append(("objects_detail", {"names": sorted(missing_detail | holders)}))
        if suggest:
            calls.append(("entity_names", None))
        answers = await ekg.queries_batch(calls)
        if missing_detail or holders:
            entities.update((row["id"], _entity(row)) for row in answers.pop(0))
        # a holder inside another closed container: one more level is enough for homes
        deeper = {e.holder for e in entities.values() if e.holder and e.holder not in entities}
        if deeper:
            extra = await ekg.query("objects_detail", {"names": sorted(deeper)})
            entities.update((row["id"], _entity(row)) for row in extra)
        known = tuple(r["name"] for r in answers[0]) if suggest else ()
        timings["ekg_round_2"] = (time.perf_counter() - start) * 1000
    else:
        known = ()
    robot_row = robots[0] if robots else None
    robot = None
    if robot_row is not None and robot_row["max_grip_force_n"] is not None:
        props = robot_row["properties"]
        robot = Robot(
            name=robot_row["name"],
            location=robot_row["location"],
            max_grip_force_n=float(robot_row["max_grip_force_n"]),
            max_velocity_mps=float(robot_row["max_velocity_mps"]),
            min_obstacle_distance_m=float(robot_row["min_obstacle_distance_m"]),
            max_payload_kg=float(robot_row["max_payload_kg"]),
            max_handling_temperature_c=float(robot_row["max_handling_temperature_c"] or 85.0),
            position=(float(props["x"]), float(props["y"]))
            if "x" in props and "y" in props
            else None,
            footprint_radius_m=float(props.get("footprint_radius_m") or ROBOT_FOOTPRINT_RADIUS_M),
        )
    world = World(
        entities=entities,
        robot=robot,
        corridors=[Corridor.from_row(r) for r in corridors],
        blocked_locations={r["source"] for r in corridors if r["source_blocked"]}
        | {r["target"] for r in corridors if r["target_blocked"]},
        people={p["name"]: p["location"] for p in people if p["location"]},
        obstructions=[
            Obstruction(
                p["name"], "person", (float(p["x"]), float(p["y"])), PERSON_RADIUS_M, p["location"]
            )
            for p in people
            if p["x"] is not None and p["y"] is not None
        ]
        + [
            Obstruction(
                o["name"],
                "obstacle",
                (float(o["x"]), float(o["y"])),
                float(o["radius_m"]),
                o["location"],
            )
            for o in obstacles
            if o["x"] is not None and o["y"] is not None and o["radius_m"] is not None
        ],  # fmt: skip
        hazards=[HazardRule.from_properties(h["properties"]) for h in hazards],
        sensors=[
            Sensor(
                name=s["name"],
                type=str(s["type"]),
                status=str(s["status"]),
                last_seen=s["last_seen"],
                stale_after_s=float(s["stale_after_s"]),
                monitors=tuple(sorted(set(s["monitors"]))),
            )
            for s in sensors
        ],
        category_members=members,
        known_names=known,
        now=time.time(),
    )
    return Loaded(world, _neighbourhood(details, around), timings)


def _neighbourhood(details: list[dict[str, Any]], around: list[dict[str, Any]]) -> Subgraph:
    """The plan's entities and everything one relationship away: what the GAT scores."""
    nodes = {
        row["id"]: Node(id=row["id"], labels=row["labels"], properties=row["properties"] or {})
        for row in details
    }
    edges: dict[tuple[str, str, str], Edge] = {}
    for row in around:
        if row["node_properties"] is not None and row["id"] not in nodes:
            nodes[row["id"]] = Node(
                id=row["id"], labels=row["labels"], properties=row["node_properties"]
            )
        key = (row["type"], row["source"], row["target"])
        edges.setdefault(
            key,
            Edge(
                type=row["type"],
                source=row["source"],
                target=row["target"],
                properties=row["properties"] or {},
            ),
        )
    kept = [e for e in edges.values() if e.source in nodes and e.target in nodes]
    return Subgraph(nodes=list(nodes.values()), edges=kept)
