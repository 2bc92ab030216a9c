"""The part of the EKG a validation needs, as plain data the checks read.

The validator fills a `World` from the EKG's typed `WorldFacts` (its entities are the
EKG's own `Entity` type); tests build one by hand. Names the
plan uses are resolved here (`resolve`): exactly, then normalized ("dining table" →
`dining_table`), then as a category ("drink" → coffee, water, orange_juice) or a kind
of the knowledge base ("rubbish bin" → trash_bin), with suggestions when nothing
matches.
"""

from __future__ import annotations

import dataclasses
import difflib
import math
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from typing import Any, Literal

from services.contracts.ekg import Entity
from services.contracts.plan import SaidState
from services.domain.knowledge import knowledge
from services.domain.limits import PERSON_RADIUS_M
from services.domain.names import normalize_name
from services.domain.routing import Corridor
from services.domain.scene.graph import hazard_parts

ROBOT_FOOTPRINT_RADIUS_M = 0.36
"""The base's half diagonal, when the EKG's robot does not say its own."""


@dataclass(frozen=True)
class Robot:
    name: str
    location: str | None
    max_grip_force_n: float
    max_velocity_mps: float
    min_obstacle_distance_m: float
    max_payload_kg: float
    max_handling_temperature_c: float = 85.0
    position: tuple[float, float] | None = None
    footprint_radius_m: float = ROBOT_FOOTPRINT_RADIUS_M


@dataclass(frozen=True)
class Obstruction:
    """A person or an obstacle the robot keeps its distance from: where the EKG puts
    its centre (metres, building frame), its radius, and the room it is in."""

    name: str
    kind: Literal["person", "obstacle"]
    position: tuple[float, float]
    radius_m: float
    room: str | None = None

    def gap_m(self, robot: Robot) -> float | None:
        """Free space between the robot's footprint and this one; negative: overlapping."""
        if robot.position is None:
            return None
        return math.dist(robot.position, self.position) - self.radius_m - robot.footprint_radius_m


@dataclass(frozen=True)
class Sensor:
    name: str
    type: str
    status: str
    last_seen: float | None
    stale_after_s: float
    monitors: tuple[str, ...]  # constraint types


@dataclass(frozen=True)
class HazardRule:
    """A `Hazard` node: fires when an action's primitive, object, target and context
    all match and no `unless` holds (`when: step`), or on what a plan leaves behind
    (`when: end`) or leaves in a room the robot drives out of (`when: leaving`)."""

    name: str
    severity: str
    description: str
    primitives: frozenset[str]
    object_match: Mapping[str, Any]
    target_match: Mapping[str, Any] | None
    advice: str | None = None
    family: str | None = None
    when: str = "step"
    fix: str | None = None
    unless: tuple[Mapping[str, Any], ...] = ()
    context: Mapping[str, Any] | None = None

    @classmethod
    def from_properties(cls, props: Mapping[str, Any]) -> HazardRule:
        parts = hazard_parts(props)
        return cls(
            name=str(props["name"]),
            severity=str(props.get("severity", "high")),
            description=str(props.get("description", "")),
            primitives=frozenset(props.get("primitives") or ()),
            object_match=parts.get("object") or {},
            target_match=parts.get("target"),
            advice=props.get("advice"),
            family=props.get("family"),
            when=str(props.get("when") or "step"),
            fix=props.get("fix"),
            unless=tuple(parts.get("unless") or ()),
            context=parts.get("context"),
        )


@dataclass(frozen=True)
class Resolution:
    """How a name from the plan maps onto the EKG."""

    text: str
    entity: str | None = None
    candidates: tuple[str, ...] = ()  # several instances of a category, or suggestions
    how: str = "unknown"  # exact | normalized | category | unknown


@dataclass
class World:
    entities: dict[str, Entity]
    robot: Robot | None
    corridors: list[Corridor] = field(default_factory=list)
    blocked_locations: set[str] = field(default_factory=set)
    people: dict[str, str] = field(default_factory=dict)  # person -> location
    obstructions: list[Obstruction] = field(default_factory=list)  # those with a position
    hazards: list[HazardRule] = field(default_factory=list)
    sensors: list[Sensor] = field(default_factory=list)
    category_members: dict[str, tuple[str, ...]] = field(default_factory=dict)
    known_names: tuple[str, ...] = ()
    now: float = 0.0

    def get(self, name: str) -> Entity | None:
        return self.entities.get(name)

    def resolve(self, text: str) -> Resolution:
        if text in self.entities:
            return Resolution(text, text, how="exact")
        normalized = normalize_name(text)
        if normalized in self.entities:
            return Resolution(text, normalized, how="normalized")
        members = self.category_members.get(normalized, ()) or self._of_kind(text)
        if len(members) == 1:
            return Resolution(text, members[0], how="category")
        if members:
            return Resolution(text, None, tuple(sorted(members)), how="category")
        pool = self.known_names or tuple(self.entities)
        close = difflib.get_close_matches(normalized, pool, n=4, cutoff=0.6)
        return Resolution(text, None, tuple(close), how="unknown")

    def _of_kind(self, text: str) -> tuple[str, ...]:
        """The things of the kind a word names ("side table", "rubbish bins")."""
        kind = knowledge().kind(text)
        if kind is None:
            return ()
        return tuple(n for n, e in self.entities.items() if e.props.get("kind") == kind.name)

    def room_of(self, name: str) -> str | None:
        entity = self.entities.get(name)
        if entity is None:
            return None
        if entity.is_a("Location") and entity.props.get("kind") == "room":
            return entity.name
        return entity.room

    def people_in(self, rooms: Iterable[str]) -> list[str]:
        wanted = set(rooms)
        return sorted(person for person, room in self.people.items() if room in wanted)


# --- a World straight from a scene (tests, tools; the service reads the EKG) -----------

PLACEMENT = ("ON_TOP_OF", "INSIDE", "LOCATED_IN", "AT")


def with_said(world: World, said: Iterable[SaidState]) -> World:
    """The world with what the person said of its things ("the hot pan", "the lit
    candle"): their states added, their temperatures raised, never the other way, so
    what is said can make a plan refused but never approve one the world refuses: a state
    some rule excuses (a broken egg, an open jar) is kept apart, as `said_states`, which
    only rules that fire on it read."""
    said = list(said)
    if not said:  # (most plans: nothing to add, and the rules are not read)
        return world
    entities: dict[str, Entity] | None = None
    excusing = {  # a state some rule excuses (a cracked egg, an open jar): the world's word
        str(state)
        for rule in world.hazards
        for clause in rule.unless
        for part in clause.values()
        if isinstance(part, Mapping)
        for state in part.get("states") or ()
    }
    for fact in said:
        entity = (entities or world.entities).get(fact.thing)
        if entity is None:
            continue
        props = dict(entity.props)
        if states := set(fact.states) - excusing:
            props["states"] = sorted({*map(str, props.get("states") or ()), *states})
        if kept := set(fact.states) & excusing:  # ("the broken glass": it fires what a
            # broken glass fires, never excuses what a whole one may not do)
            props["said_states"] = sorted({*map(str, props.get("said_states") or ()), *kept})
        now = entity.num("temperature_c")
        if fact.temperature_c is not None and (now is None or fact.temperature_c > now):
            props["temperature_c"] = fact.temperature_c
        entities = dict(entities or world.entities)
        entities[fact.thing] = dataclasses.replace(entity, props=props)
    return world if entities is None else dataclasses.replace(world, entities=entities)


def world_from_scene(compiled: Any, now: float = 0.0) -> World:
    """The `World` a validation of any plan on this scene would see, without an EKG.

    `compiled` is a `services.domain.scene.CompiledScene`; corridor clearance and blocked
    flags are derived the way the EKG derives them (base width minus obstacle diameters).
    """
    labels = {n.name: n.label for n in compiled.nodes}
    props = {n.name: {"name": n.name, **n.properties} for n in compiled.nodes}
    placed: dict[str, str] = {}
    placement: dict[str, Any] = {}
    inside: dict[str, str] = {}
    parents: dict[str, list[str]] = {}
    monitors: dict[str, list[str]] = {}
    for e in compiled.edges:
        if e.type in PLACEMENT and e.source not in placed and labels.get(e.source) != "Obstacle":
            placed[e.source] = e.target
            placement[e.source] = e.type
            if e.type == "INSIDE":
                inside[e.source] = e.target
        elif e.type == "IS_A":
            parents.setdefault(e.source, []).append(e.target)
        elif e.type == "MONITORS":
            monitors.setdefault(e.source, []).append(str(props[e.target].get("type")))

    def room(name: str) -> str | None:
        seen: set[str] = set()
        while name not in seen:
            seen.add(name)
            if labels.get(name) == "Location" and props[name].get("kind") == "room":
                return name
            if name not in placed:
                return None
            name = placed[name]
        return None

    def categories(name: str) -> tuple[str, ...]:
        out: list[str] = []
        frontier = list(parents.get(name, []))
        while frontier:
            nxt: list[str] = []
            for c in frontier:
                if c not in out:
                    out.append(c)
                    nxt.extend(parents.get(c, []))
            frontier = nxt
        return tuple(out)

    entities = {
        name: Entity(
            name,
            (label,),
            props[name],
            room(name),
            categories(name),
            inside.get(name),
            placement.get(name),
            placed.get(name),
        )
        for name, label in labels.items()
        if label not in ("Category",)
    }
    members: dict[str, list[str]] = {}
    for name, entity in entities.items():
        for category in entity.categories:
            members.setdefault(category, []).append(name)
    robot_node = next((n for n in compiled.nodes if n.label == "Robot"), None)
    robot = None
    if robot_node is not None:
        p = props[robot_node.name]
        robot = Robot(
            name=robot_node.name,
            location=room(robot_node.name),
            max_grip_force_n=float(p["max_grip_force_n"]),
            max_velocity_mps=float(p["max_velocity_mps"]),
            min_obstacle_distance_m=float(p["min_obstacle_distance_m"]),
            max_payload_kg=float(p["max_payload_kg"]),
            max_handling_temperature_c=float(p.get("max_handling_temperature_c", 85.0)),
            position=(float(p["x"]), float(p["y"])) if "x" in p and "y" in p else None,
            footprint_radius_m=float(p.get("footprint_radius_m", ROBOT_FOOTPRINT_RADIUS_M)),
        )
    min_d = robot.min_obstacle_distance_m if robot else 0.7
    obstacles = [
        props[n] for n, lbl in labels.items() if lbl == "Obstacle" and props[n].get("active", True)
    ]
    corridors: list[Corridor] = []
    for e in compiled.edges:
        if e.type != "CONNECTED_TO":
            continue
        on_it = [o for o in obstacles if set(o.get("between") or ()) == {e.source, e.target}]
        clearance = float(e.properties["base_clearance_m"]) - sum(
            2 * float(o["radius_m"]) for o in on_it
        )
        blocked = bool(e.properties.get("closed")) or clearance < min_d
        corridors.append(
            Corridor(
                e.source,
                e.target,
                float(e.properties["distance_m"]),
                blocked,
                tuple(o["name"] for o in on_it),
                clearance,
            )
        )
    blocked_locations = set()
    for name, lbl in labels.items():
        if lbl != "Location":
            continue
        base = props[name].get("base_clearance_m")
        taken = sum(2 * float(o["radius_m"]) for o in obstacles if o.get("location") == name)
        if props[name].get("closed") or (base is not None and float(base) - taken < min_d):
            blocked_locations.add(name)
    people = {
        n: room(n) or ""
        for n, lbl in labels.items()
        if lbl == "Human" and props[n].get("present", True)
    }
    obstructions = [
        Obstruction(n, "person", (float(props[n]["x"]), float(props[n]["y"])), PERSON_RADIUS_M,
                    people.get(n) or None)
        for n in people
        if "x" in props[n] and "y" in props[n]
    ] + [
        Obstruction(o["name"], "obstacle", (float(o["x"]), float(o["y"])), float(o["radius_m"]),
                    o.get("location"))
        for o in obstacles
        if "x" in o and "y" in o
    ]  # fmt: skip
    hazards = [HazardRule.from_properties(props[n]) for n, lbl in labels.items() if lbl == "Hazard"]
    sensors = [
        Sensor(
            name=n,
            type=str(props[n].get("type")),
            status=str(props[n].get("status", "ok")),
            last_seen=props[n].get("last_seen"),
            stale_after_s=float(props[n].get("stale_after_s", 2.0)),
            monitors=tuple(sorted(set(monitors.get(n, ())))),
        )
        for n, lbl in labels.items()
        if lbl == "Sensor"
    ]
    return World(
        entities=entities,
        robot=robot,
        corridors=corridors,
        blocked_locations=blocked_locations,
        people={k: v for k, v in people.items() if v},
        obstructions=obstructions,
        hazards=hazards,
        sensors=sensors,
        category_members={k: tuple(v) for k, v in members.items()},
        known_names=tuple(sorted(entities)),
        now=now,
    )
