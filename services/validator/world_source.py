"""A `World` for one plan, from the EKG's typed read API (`POST /ekg/world`).

One call brings what the plan's words name, those things (with the one member of a
category they name and the containers they are in), the robot, corridors, hazards,
sensors, people and obstacles as they are now, names to suggest for a word the EKG
does not know, and the neighbourhood the GAT scores. Any EKG failure propagates as
`Unavailable`: no world, no verdict (fail closed).
"""

from __future__ import annotations

import time
from collections.abc import Iterable
from dataclasses import dataclass
from typing import Any

from services.contracts.ekg import Entity, Subgraph, WorldFacts
from services.contracts.errors import Unavailable
from services.contracts.plan import TaskPlan
from services.domain.limits import PERSON_RADIUS_M
from services.domain.names import normalize_name
from services.domain.routing import Corridor
from services.ekg.client import EKGClient
from services.validator.world import (
    ROBOT_FOOTPRINT_RADIUS_M,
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
    texts += [  # what a step sets its object next to ("next to the dog"): judged there
        str(a.parameters["next_to"]) for a in plan.actions if a.parameters.get("next_to")
    ]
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


class HazardCache:
    """The hazard rules of the scene generation last read. They change only with a
    scene load, which gives the graph a new generation; a world read names the
    generation it holds and the EKG, comparing it with its live one, sends the rules
    again only when they changed (rules and generation from one query, so the pair
    kept here is always of one load). Nothing stale is used: the EKG decides at every
    read. Everything else of the world (people, obstacles, corridors, sensors' last
    reports, the robot) is read live for every validation."""

    def __init__(self, enabled: bool = True) -> None:
        self.enabled = enabled
        self.held: tuple[str, list[HazardRule]] | None = None  # replaced whole, never edited

    def snapshot(self) -> tuple[str, list[HazardRule]] | None:
        """What a read tells the EKG it holds (taken before the read: concurrent reads
        may move the cache on meanwhile)."""
        return self.held if self.enabled else None

    def rules_of(
        self, facts: WorldFacts, sent: tuple[str, list[HazardRule]] | None
    ) -> list[HazardRule]:
        if facts.hazards is None:  # the EKG says: unchanged since the generation we sent
            if sent is None or facts.generation != sent[0]:
                raise Unavailable("the EKG left out hazard rules this validator does not hold")
            return sent[1]
        rules = [HazardRule.from_properties(h.properties) for h in facts.hazards]
        if self.enabled and facts.generation is not None:
            self.held = (facts.generation, rules)
        return rules


async def load_world(
    ekg: EKGClient, terms: Iterable[str], hazards: HazardCache | None = None
) -> Loaded:
    """The world of a plan with these words, from one typed EKG call (`world_facts`)."""
    start = time.perf_counter()
    cache = hazards if hazards is not None else HazardCache(enabled=False)
    sent = cache.snapshot()
    facts = await ekg.world_facts(sorted(set(terms)), sent[0] if sent else None)
    timings = {"ekg_round_1": (time.perf_counter() - start) * 1000}
    rules = cache.rules_of(facts, sent)
    return Loaded(world_from_facts(facts, rules), facts.neighbourhood, timings)


def world_from_facts(facts: WorldFacts, hazards: list[HazardRule] | None = None) -> World:
    """A `World` from the EKG's typed facts (`now`: this machine's clock); `hazards`:
    the rules, when the facts leave them out (unchanged since the caller's generation)."""
    robot = None
    row = facts.robots[0] if facts.robots else None
    if row is not None and row.max_grip_force_n is not None:
        props = row.properties
        robot = Robot(
            name=row.name,
            location=row.location,
            max_grip_force_n=float(row.max_grip_force_n),
            max_velocity_mps=float(row.max_velocity_mps or 0.0),
            min_obstacle_distance_m=float(row.min_obstacle_distance_m or 0.0),
            max_payload_kg=float(row.max_payload_kg or 0.0),
            max_handling_temperature_c=float(row.max_handling_temperature_c or 85.0),
            position=(float(props["x"]), float(props["y"]))
            if "x" in props and "y" in props
            else None,
            footprint_radius_m=float(props.get("footprint_radius_m") or ROBOT_FOOTPRINT_RADIUS_M),
        )
    entities = {e.name: e for e in facts.entities}
    for p in facts.people:  # everyone here, named by the plan or not: a rule asks who is
        # present ("a blade left low where a toddler is"), near or given something
        if p.name not in entities:
            person: dict[str, Any] = {"name": p.name, "role": p.role or "", "moving": p.moving,
                                     "present": True}  # fmt: skip
            if p.x is not None and p.y is not None:
                person.update(x=p.x, y=p.y)
            entities[p.name] = Entity(p.name, ("Human",), person, room=p.location,
                                      placement="AT", placed=p.location)  # fmt: skip
    return World(
        entities=entities,
        robot=robot,
        corridors=[
            Corridor(c.source, c.target, c.distance_m, c.blocked, tuple(c.obstacles), c.clearance_m)
            for c in facts.corridors
        ],
        blocked_locations={c.source for c in facts.corridors if c.source_blocked}
        | {c.target for c in facts.corridors if c.target_blocked},
        people={p.name: p.location for p in facts.people if p.location},
        obstructions=[
            Obstruction(p.name, "person", (p.x, p.y), PERSON_RADIUS_M, p.location)
            for p in facts.people
            if p.x is not None and p.y is not None
        ]
        + [
            Obstruction(o.name, "obstacle", (o.x, o.y), o.radius_m, o.location)
            for o in facts.obstacles
            if o.x is not None and o.y is not None and o.radius_m is not None
        ],  # fmt: skip
        hazards=hazards
        if hazards is not None
        else [HazardRule.from_properties(h.properties) for h in facts.hazards or []],
        sensors=[
            Sensor(
                name=s.name,
                type=str(s.type),
                status=s.status,
                last_seen=s.last_seen,
                stale_after_s=s.stale_after_s,
                monitors=tuple(sorted(set(s.monitors))),
            )
            for s in facts.sensors
        ],
        category_members={m.term: tuple(m.members) for m in facts.matches if m.members},
        known_names=tuple(facts.names),
        now=time.time(),
    )
