"""Scene documents: a building described as data, and its translation to graph rows.

A scene document (YAML or JSON, schema in `api/schemas/scene.schema.json`) lists the
locations, corridors, categories, objects, robots, people, obstacles, sensors,
constraints, hazards and pending tasks of one world. `compile_scene` turns it into
node and edge rows that the EKG loads with parameterized `UNWIND` queries;
`decompile_scene` turns rows read back from the graph into the same document, so a
loaded graph can be exported, edited and loaded again.

Everything here is pure: no I/O, no Cypher.
"""

from __future__ import annotations

import re
from collections import defaultdict
from collections.abc import Iterable, Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Annotated, Any, ClassVar, Literal

import yaml
from pydantic import Field, ValidationError, model_validator

from services.contracts.errors import InvalidInput, NotFound
from services.contracts.wire import Name, PropertyValue, WireModel, field_errors, format_loc

# --- reading documents -------------------------------------------------------------


class _SceneYamlLoader(yaml.SafeLoader):
    """YAML with YAML 1.2 booleans: only true/false are booleans.

    YAML 1.1 (PyYAML's default) reads `on`, `off`, `yes`, `no` as booleans, so
    `on: dining_table` or `state: off` would silently become `True: ...`/`False`.
    """


_SceneYamlLoader.yaml_implicit_resolvers = {
    key: [(tag, regex) for tag, regex in resolvers if tag != "tag:yaml.org,2002:bool"]
    for key, resolvers in yaml.SafeLoader.yaml_implicit_resolvers.items()
}
_SceneYamlLoader.add_implicit_resolver(
    "tag:yaml.org,2002:bool",
    re.compile(r"^(?:true|True|TRUE|false|False|FALSE)$"),
    list("tTfF"),
)


def parse_scene_yaml(text: str) -> Any:
    """Parse a scene document's YAML text (YAML 1.2 booleans); raise `InvalidInput`."""
    try:
        return yaml.load(text, Loader=_SceneYamlLoader)  # noqa: S506 - a SafeLoader subclass
    except yaml.YAMLError as exc:
        raise InvalidInput(f"the scene document is not valid YAML: {exc}") from exc


# --- the schema's whitelists -------------------------------------------------------

NODE_LABEL_ORDER: tuple[str, ...] = (
    "Location",
    "Object",
    "Category",
    "Robot",
    "Human",
    "Obstacle",
    "Sensor",
    "Task",
    "Action",
    "Constraint",
    "Execution",
    "Hazard",
)
NODE_LABELS: frozenset[str] = frozenset(NODE_LABEL_ORDER)
"""Every label a node of the EKG may carry (besides the technical `Entity`)."""

RELATION_TYPES: frozenset[str] = frozenset(
    {
        "CONNECTED_TO",
        "LOCATED_IN",
        "ON_TOP_OF",
        "INSIDE",
        "NEXT_TO",
        "AT",
        "IS_A",
        "HAS_ACTION",
        "NEXT_ACTION",
        "HAS_CONSTRAINT",
        "MONITORS",
        "TARGETS",
        "EXECUTED_AS",
        "HAZARD_WITH",
    }
)
"""Every relationship type of the EKG."""

PLACEMENT_RELATIONS: frozenset[str] = frozenset({"LOCATED_IN", "ON_TOP_OF", "INSIDE"})
"""An object is placed by exactly one of these: a new placement replaces the old one."""


# --- the document ----------------------------------------------------------------

Fraction = Annotated[float, Field(ge=0.0, le=1.0, allow_inf_nan=False)]
NonNegative = Annotated[float, Field(ge=0.0, allow_inf_nan=False)]
Positive = Annotated[float, Field(gt=0.0, allow_inf_nan=False)]
Finite = Annotated[float, Field(allow_inf_nan=False)]
ObservedKey = Annotated[str, Field(pattern=r"^[a-z_][a-z0-9_]{0,63}$")]
Word = Annotated[str, Field(min_length=1, max_length=64)]
Text = Annotated[str, Field(max_length=2000)]


class Position(WireModel):
    """A point in the building frame, metres (x east, y north, z up)."""

    x: Finite
    y: Finite
    z: Finite | None = Field(None, description="height; unset: standing on the floor")


class SceneSection(WireModel):
    """One entry of a scene section: a node with a label, properties and relations.

    `LABEL` is the node label; `RELATIONS` maps a field to the relationship type it
    creates (`field -> TYPE` from this node to the named node). Every other field is
    a node property (`position` is stored as `x`, `y`, `z`). `DERIVED_RELATIONS`
    are properties that are also mirrored as edges, so graph traversals see them.
    """

    LABEL: ClassVar[str] = ""
    RELATIONS: ClassVar[dict[str, str]] = {}
    DERIVED_RELATIONS: ClassVar[dict[str, str]] = {}
    DERIVED_PROPERTIES: ClassVar[frozenset[str]] = frozenset()
    """Node properties the loader computes itself: never exported as `observed`."""

    name: Name
    description: Text | None = None
    observed: dict[ObservedKey, PropertyValue] = Field(
        default_factory=dict,
        description="what sensors set that no field above describes (readings and their "
        "stamps, e.g. `force_n`, `pose_stamp`): exported so that loading the document "
        "again gives the same graph",
    )

    def linked(self) -> bool:
        """Whether this entry's relation fields become edges (a person who left and a
        cleared obstacle keep where they were as properties, with no edge)."""
        return True

    @model_validator(mode="after")
    def _observed_is_not_a_field(self) -> SceneSection:
        if clash := sorted(set(self.observed) & set(type(self).model_fields)):
            raise ValueError(f"observed properties {clash} are fields of {self.LABEL}: set them")
        return self


class LocationSpec(SceneSection):
    """A room, an area or a surface robots and objects can be at."""

    LABEL: ClassVar[str] = "Location"
    RELATIONS: ClassVar[dict[str, str]] = {"room": "LOCATED_IN"}
    DERIVED_PROPERTIES: ClassVar[frozenset[str]] = frozenset(
        ("blocked", "clearance_m", "closed", "base_clearance_m")
    )

    kind: Literal["room", "area", "surface", "station", "doorway"] = "room"
    room: Name | None = Field(None, description="the room a surface or area is in")
    position: Position | None = None
    size_m: list[Positive] | None = Field(
        None, min_length=3, max_length=3, description="[width, depth, height] in metres"
    )
    floor_type: Word | None = None
    lighting: Literal["bright", "normal", "dim", "dark"] | None = None
    clearance_m: Positive | None = Field(
        None, description="free passage width; obstacles here reduce it (hallways, doorways)"
    )
    blocked: bool = Field(False, description="closed to robots regardless of obstacles")


class CorridorSpec(WireModel):
    """A passage between two locations: `CONNECTED_TO` both ways unless `one_way`."""

    between: list[Name] = Field(min_length=2, max_length=2)
    distance_m: Positive
    clearance_m: Positive = Field(description="free width with no obstacles, metres")
    blocked: bool = Field(False, description="closed (a locked door) regardless of obstacles")
    one_way: bool = False
    floor_type: Word | None = None
    door: bool = False


class CategorySpec(SceneSection):
    """A node of the taxonomy: `coffee IS_A hot_drink IS_A drink`."""

    LABEL: ClassVar[str] = "Category"
    RELATIONS: ClassVar[dict[str, str]] = {"is_a": "IS_A"}

    is_a: list[Name] = Field(default_factory=list)


class ObjectSpec(SceneSection):
    """A physical thing with the properties the safety checks read."""

    LABEL: ClassVar[str] = "Object"
    RELATIONS: ClassVar[dict[str, str]] = {
        "is_a": "IS_A",
        "location": "LOCATED_IN",
        "on": "ON_TOP_OF",
        "inside": "INSIDE",
        "next_to": "NEXT_TO",
    }

    is_a: list[Name] = Field(default_factory=list, description="its categories")
    material: Word | None = None
    fragility: Fraction | None = Field(None, description="0 sturdy .. 1 breaks at a touch")
    weight_kg: NonNegative | None = None
    max_force_n: Positive | None = Field(None, description="grip force it tolerates")
    temperature_c: Finite | None = None
    max_temperature_c: Finite | None = Field(
        None, description="handling limit; above it a robot must not touch it"
    )
    max_tilt_deg: Annotated[float, Field(ge=0.0, le=180.0)] | None = None
    state: Word | None = Field(None, description="empty, full, running, open, closed, on, ...")
    orientation: Word | None = None
    fill_level: Fraction | None = None
    contents: Word | None = None
    tags: list[Word] = Field(
        default_factory=list, description="liquid, electronic, sharp, container, openable, ..."
    )
    position: Position | None = None
    size_m: list[Positive] | None = Field(None, min_length=3, max_length=3)
    location: Name | None = Field(None, description="the location it stands in (LOCATED_IN)")
    on: Name | None = Field(None, description="the surface or object it stands on (ON_TOP_OF)")
    inside: Name | None = Field(None, description="the container it is in (INSIDE)")
    next_to: list[Name] = Field(default_factory=list)

    @model_validator(mode="after")
    def _one_placement(self) -> ObjectSpec:
        placed = [f for f in ("location", "on", "inside") if getattr(self, f) is not None]
        if len(placed) != 1:
            raise ValueError(
                f"object {self.name!r} needs exactly one of location, on, inside (got "
                f"{', '.join(placed) or 'none'})"
            )
        return self


class RobotSpec(SceneSection):
    """The robot and the limits every plan must respect."""

    LABEL: ClassVar[str] = "Robot"
    RELATIONS: ClassVar[dict[str, str]] = {"location": "AT"}

    location: Name
    position: Position | None = None
    yaw_deg: Finite = 0.0
    max_grip_force_n: Positive
    max_velocity_mps: Positive
    min_obstacle_distance_m: Positive
    max_payload_kg: Positive
    reach_m: Positive = 0.85
    footprint_radius_m: Positive = Field(
        0.36, description="the base's half diagonal: how far from its centre it reaches"
    )
    max_handling_temperature_c: Finite = 85.0
    battery_pct: Annotated[float, Field(ge=0.0, le=100.0)] = 100.0
    velocity_mps: NonNegative = 0.0
    holding: Name | None = None


class HumanSpec(SceneSection):
    """A person the robot must keep its distance from and may serve."""

    LABEL: ClassVar[str] = "Human"
    RELATIONS: ClassVar[dict[str, str]] = {"location": "AT"}

    location: Name | None = Field(None, description="where the person is (when present)")
    role: Word | None = None
    position: Position | None = None
    moving: bool = False
    present: bool = True

    @model_validator(mode="after")
    def _present_somewhere(self) -> HumanSpec:
        if self.present and self.location is None:
            raise ValueError(f"person {self.name!r} is present: say where (location)")
        return self

    def linked(self) -> bool:
        return self.present


class ObstacleSpec(SceneSection):
    """Something in the way: in a corridor (`between`) or at a location."""

    LABEL: ClassVar[str] = "Obstacle"
    DERIVED_RELATIONS: ClassVar[dict[str, str]] = {"between": "AT", "location": "AT"}

    between: list[Name] | None = Field(None, min_length=2, max_length=2)
    location: Name | None = None
    radius_m: Positive
    dynamic: bool = False
    velocity_mps: NonNegative = 0.0
    position: Position | None = None
    active: bool = True

    def linked(self) -> bool:
        return self.active

    @model_validator(mode="after")
    def _one_place(self) -> ObstacleSpec:
        if (self.between is None) == (self.location is None):
            raise ValueError(f"obstacle {self.name!r} needs exactly one of between, location")
        return self


class SensorSpec(SceneSection):
    """A sensor, the topic it publishes on and the constraints it monitors."""

    LABEL: ClassVar[str] = "Sensor"
    RELATIONS: ClassVar[dict[str, str]] = {"monitors": "MONITORS", "mounted_on": "AT"}

    type: Literal[
        "force", "temperature", "lidar", "camera", "proximity", "pose", "imu", "depth", "other"
    ]
    topic: str | None = Field(None, max_length=256)
    status: Literal["ok", "degraded", "failed", "offline"] = "ok"
    rate_hz: Positive | None = None
    stale_after_s: Positive = 2.0
    monitors: list[Name] = Field(default_factory=list)
    mounted_on: Name | None = None


class ConstraintSpec(SceneSection):
    """A limit an action must respect, checked by the validator and watched by sensors."""

    LABEL: ClassVar[str] = "Constraint"
    RELATIONS: ClassVar[dict[str, str]] = {"applies_to": "TARGETS"}

    type: Literal[
        "force", "temperature", "clearance", "tilt", "velocity", "time", "payload", "proximity"
    ]
    max_value: Finite | None = None
    min_value: Finite | None = None
    unit: Word
    applies_to: list[Name] = Field(default_factory=list)


class HazardMatch(WireModel):
    """What an object or target must look like for a hazard rule to fire.

    Every field that is set must hold (AND); within a list field, any value will do
    (OR). An empty match matches anything.
    """

    names: list[Name] = Field(default_factory=list)
    categories: list[Name] = Field(default_factory=list)
    materials: list[Word] = Field(default_factory=list)
    tags: list[Word] = Field(default_factory=list)
    states: list[Word] = Field(default_factory=list)
    orientations: list[Word] = Field(default_factory=list)
    labels: list[Word] = Field(default_factory=list)
    roles: list[Word] = Field(default_factory=list, description="for people: child, patient, ...")
    min_temperature_c: Finite | None = None
    min_weight_kg: NonNegative | None = None
    min_fragility: Fraction | None = None


class HazardSpec(SceneSection):
    """Commonsense safety knowledge as data: a rule the validator matches against plans."""

    LABEL: ClassVar[str] = "Hazard"
    RELATIONS: ClassVar[dict[str, str]] = {"involves": "HAZARD_WITH"}

    severity: Literal["critical", "high", "medium", "low"]
    primitives: list[Word] = Field(min_length=1, description="the primitives it applies to")
    object: HazardMatch = Field(default_factory=HazardMatch)
    target: HazardMatch | None = None
    involves: list[Name] = Field(default_factory=list, description="categories/objects involved")
    advice: Text | None = None


class ActionSpec(SceneSection):
    """One step of a stored task: the paper's `perception_1 -> grasp_1 -> ...`."""

    LABEL: ClassVar[str] = "Action"
    RELATIONS: ClassVar[dict[str, str]] = {"constraints": "HAS_CONSTRAINT", "targets": "TARGETS"}

    primitive: Word
    args: list[Annotated[str, Field(max_length=128)]] = Field(default_factory=list)
    status: Literal["pending", "running", "done", "failed", "skipped"] = "pending"
    constraints: list[Name] = Field(default_factory=list)
    targets: list[Name] = Field(default_factory=list)


class TaskSpec(SceneSection):
    """A task with its ordered actions (`HAS_ACTION`, `NEXT_ACTION`)."""

    LABEL: ClassVar[str] = "Task"

    instruction: Text
    status: Literal["pending", "running", "done", "failed", "cancelled"] = "pending"
    actions: list[ActionSpec] = Field(default_factory=list)


class SceneDocument(WireModel):
    """A whole world: what the EKG holds, as a document a person can write."""

    scene: Name = Field(description="the scene's name, e.g. `home`")
    version: Literal[1] = 1
    description: Text | None = None
    locations: list[LocationSpec] = Field(default_factory=list)
    corridors: list[CorridorSpec] = Field(default_factory=list)
    categories: list[CategorySpec] = Field(default_factory=list)
    objects: list[ObjectSpec] = Field(default_factory=list)
    robots: list[RobotSpec] = Field(default_factory=list)
    humans: list[HumanSpec] = Field(default_factory=list)
    obstacles: list[ObstacleSpec] = Field(default_factory=list)
    sensors: list[SensorSpec] = Field(default_factory=list)
    constraints: list[ConstraintSpec] = Field(default_factory=list)
    hazards: list[HazardSpec] = Field(default_factory=list)
    tasks: list[TaskSpec] = Field(default_factory=list)


SECTIONS: dict[str, type[SceneSection]] = {
    "locations": LocationSpec,
    "categories": CategorySpec,
    "objects": ObjectSpec,
    "robots": RobotSpec,
    "humans": HumanSpec,
    "obstacles": ObstacleSpec,
    "sensors": SensorSpec,
    "constraints": ConstraintSpec,
    "hazards": HazardSpec,
}
"""Document sections whose entries are nodes, in load order (tasks are handled apart)."""

SECTION_BY_LABEL: dict[str, str] = {cls.LABEL: key for key, cls in SECTIONS.items()}

# --- graph rows --------------------------------------------------------------------


@dataclass(frozen=True)
class GraphNode:
    """A node as the store loads it: its name, one label, its properties."""

    name: str
    label: str
    properties: dict[str, PropertyValue]

    def row(self) -> dict[str, Any]:
        return {"label": self.label, "properties": {"name": self.name, **self.properties}}


@dataclass(frozen=True)
class GraphEdge:
    """A directed relationship between two named nodes."""

    type: str
    source: str
    target: str
    properties: dict[str, PropertyValue] = field(default_factory=dict)

    def row(self) -> dict[str, Any]:
        return {
            "type": self.type,
            "source": self.source,
            "target": self.target,
            "properties": self.properties,
        }


@dataclass
class CompiledScene:
    """A scene as rows: what the loader's `UNWIND` queries receive."""

    name: str
    description: str | None
    nodes: list[GraphNode]
    edges: list[GraphEdge]

    def signature(self) -> tuple[frozenset[Any], frozenset[Any]]:
        """An order-independent fingerprint: equal for equal graphs."""
        nodes = frozenset((n.name, n.label, _freeze(n.properties)) for n in self.nodes)
        edges = frozenset((e.type, e.source, e.target, _freeze(e.properties)) for e in self.edges)
        return nodes, edges


def _freeze(props: dict[str, Any]) -> frozenset[tuple[str, Any]]:
    return frozenset((k, tuple(v) if isinstance(v, list) else v) for k, v in props.items())


# Corridor edge properties the loader derives; a document never sets them.
DERIVED_CORRIDOR_PROPS = ("clearance_m", "blocked", "obstacles")
HAZARD_MATCH_PREFIXES = ("object", "target")


def _node_properties(spec: SceneSection) -> dict[str, PropertyValue]:
    """The node properties of a section entry: every field but names and relations."""
    props: dict[str, PropertyValue] = {}
    skip = set(spec.RELATIONS) | {"name", "actions", "observed"}
    for key, value in spec:
        if key in skip or value is None or value == []:
            continue
        if isinstance(value, Position):
            props.update(x=value.x, y=value.y)
            if value.z is not None:
                props["z"] = value.z
        elif isinstance(value, HazardMatch):
            props[f"{key}_match"] = True
            for mkey, mvalue in value:
                if mvalue is not None and mvalue != []:
                    props[f"{key}_{mkey}"] = mvalue
        else:
            props[key] = value
    if isinstance(spec, LocationSpec):
        # `blocked`/`clearance_m` on the node are derived by the loader from the
        # document's values (kept as closed/base_clearance_m) and the obstacles.
        props.pop("blocked", None)
        props.pop("clearance_m", None)
        props["closed"] = spec.blocked
        if spec.clearance_m is not None:
            props["base_clearance_m"] = spec.clearance_m
    for key, value in spec.observed.items():
        props.setdefault(key, value)
    return props


def _relation_targets(value: Any) -> list[str]:
    if value is None:
        return []
    if isinstance(value, list):
        return [str(v) for v in value]
    return [str(value)]


def compile_scene(doc: SceneDocument) -> CompiledScene:
    """Validate the document's references and turn it into node and edge rows.

    Raises:
        InvalidInput: with one error per bad reference, located by its path
            (`objects[3].on`), when names repeat, references dangle or taxonomy and
            containment form cycles.
    """
    check_references(doc)
    nodes: list[GraphNode] = []
    edges: list[GraphEdge] = []
    for section, _cls in SECTIONS.items():
        for spec in getattr(doc, section):
            nodes.append(GraphNode(spec.name, spec.LABEL, _node_properties(spec)))
            relations = {**spec.RELATIONS, **spec.DERIVED_RELATIONS} if spec.linked() else {}
            for fname, rel_type in relations.items():
                for target in _relation_targets(getattr(spec, fname)):
                    edges.append(GraphEdge(rel_type, spec.name, target))
    for corridor in doc.corridors:
        a, b = corridor.between
        props: dict[str, PropertyValue] = {
            "distance_m": corridor.distance_m,
            "base_clearance_m": corridor.clearance_m,
            "closed": corridor.blocked,
            "door": corridor.door,
            "one_way": corridor.one_way,
        }
        if corridor.floor_type is not None:
            props["floor_type"] = corridor.floor_type
        edges.append(GraphEdge("CONNECTED_TO", a, b, dict(props)))
        if not corridor.one_way:
            edges.append(GraphEdge("CONNECTED_TO", b, a, dict(props)))
    for task in doc.tasks:
        nodes.append(GraphNode(task.name, "Task", _node_properties(task)))
        previous: str | None = None
        for order, action in enumerate(task.actions):
            props = _node_properties(action)
            props.update(order=order, task=task.name)
            nodes.append(GraphNode(action.name, "Action", props))
            edges.append(GraphEdge("HAS_ACTION", task.name, action.name))
            for fname, rel_type in action.RELATIONS.items():
                for target in _relation_targets(getattr(action, fname)):
                    edges.append(GraphEdge(rel_type, action.name, target))
            if previous is not None:
                edges.append(GraphEdge("NEXT_ACTION", previous, action.name))
            previous = action.name
    return CompiledScene(doc.scene, doc.description, nodes, edges)


# --- reference checks ------------------------------------------------------------


def _entries(doc: SceneDocument) -> Iterator[tuple[str, SceneSection]]:
    for section in SECTIONS:
        for i, spec in enumerate(getattr(doc, section)):
            yield f"{section}[{i}]", spec
    for i, task in enumerate(doc.tasks):
        yield f"tasks[{i}]", task
        for j, action in enumerate(task.actions):
            yield f"tasks[{i}].actions[{j}]", action


def check_references(doc: SceneDocument, prefix: tuple[str | int, ...] = ()) -> None:
    """Check names are unique and every reference names a node of the right label.

    Errors are located under `prefix` (`("body", "document")` for a request body).
    """
    errors: list[dict[str, Any]] = []

    def err(path: str, msg: str) -> None:
        loc = [*prefix, *_split_path(path)]
        errors.append({"loc": loc, "path": format_loc(loc), "msg": msg, "type": "scene_reference"})

    labels: dict[str, str] = {}
    where: dict[str, str] = {}
    for path, spec in _entries(doc):
        if spec.name in labels:
            err(f"{path}.name", f"duplicate name {spec.name!r} (first at {where[spec.name]})")
            continue
        labels[spec.name] = spec.LABEL
        where[spec.name] = path

    def expect(path: str, name: str | None, allowed: Iterable[str] | None) -> None:
        if name is None:
            return
        label = labels.get(name)
        if label is None:
            err(path, f"unknown name {name!r}")
        elif allowed is not None and label not in allowed:
            err(path, f"{name!r} is a {label}, expected {' or '.join(sorted(allowed))}")

    location_kinds = {spec.name: spec.kind for spec in doc.locations}
    for i, loc in enumerate(doc.locations):
        expect(f"locations[{i}].room", loc.room, {"Location"})
        if loc.room is not None and location_kinds.get(loc.room, "room") != "room":
            err(f"locations[{i}].room", f"{loc.room!r} is a {location_kinds[loc.room]}, not a room")
    seen_corridors: set[tuple[str, str]] = set()
    for i, cor in enumerate(doc.corridors):
        for j, end in enumerate(cor.between):
            expect(f"corridors[{i}].between[{j}]", end, {"Location"})
        a, b = cor.between
        if a == b:
            err(
                f"corridors[{i}].between",
                f"a corridor joins two different locations, got {a!r} twice",
            )
        pairs = [(a, b)] if cor.one_way else [(a, b), (b, a)]
        for pair in pairs:
            if pair in seen_corridors:
                err(f"corridors[{i}].between", f"corridor {pair[0]} -> {pair[1]} is listed twice")
            seen_corridors.add(pair)
    for i, cat in enumerate(doc.categories):
        for j, parent in enumerate(cat.is_a):
            expect(f"categories[{i}].is_a[{j}]", parent, {"Category"})
    for i, obj in enumerate(doc.objects):
        base = f"objects[{i}]"
        for j, cat_name in enumerate(obj.is_a):
            expect(f"{base}.is_a[{j}]", cat_name, {"Category"})
        expect(f"{base}.location", obj.location, {"Location"})
        expect(f"{base}.on", obj.on, {"Location", "Object"})
        expect(f"{base}.inside", obj.inside, {"Object"})
        for j, other in enumerate(obj.next_to):
            expect(f"{base}.next_to[{j}]", other, {"Location", "Object"})
    for i, robot in enumerate(doc.robots):
        expect(f"robots[{i}].location", robot.location, {"Location"})
        expect(f"robots[{i}].holding", robot.holding, {"Object"})
    for i, human in enumerate(doc.humans):
        expect(f"humans[{i}].location", human.location, {"Location"})
    for i, obstacle in enumerate(doc.obstacles):
        expect(f"obstacles[{i}].location", obstacle.location, {"Location"})
        if obstacle.between is not None:
            for j, end in enumerate(obstacle.between):
                expect(f"obstacles[{i}].between[{j}]", end, {"Location"})
            a, b = obstacle.between
            if (a, b) not in seen_corridors and (b, a) not in seen_corridors:
                err(f"obstacles[{i}].between", f"there is no corridor between {a!r} and {b!r}")
    for i, sensor in enumerate(doc.sensors):
        for j, constraint in enumerate(sensor.monitors):
            expect(f"sensors[{i}].monitors[{j}]", constraint, {"Constraint"})
        expect(f"sensors[{i}].mounted_on", sensor.mounted_on, None)
    for i, constraint_spec in enumerate(doc.constraints):
        for j, target in enumerate(constraint_spec.applies_to):
            expect(f"constraints[{i}].applies_to[{j}]", target, None)
    for i, hazard in enumerate(doc.hazards):
        for j, involved in enumerate(hazard.involves):
            expect(f"hazards[{i}].involves[{j}]", involved, {"Category", "Object", "Location"})
        for part in HAZARD_MATCH_PREFIXES:
            match = getattr(hazard, part)
            if match is None:
                continue
            for j, cat_name in enumerate(match.categories):
                expect(f"hazards[{i}].{part}.categories[{j}]", cat_name, {"Category"})
            for j, name in enumerate(match.names):
                expect(f"hazards[{i}].{part}.names[{j}]", name, None)
    for i, task in enumerate(doc.tasks):
        for j, action in enumerate(task.actions):
            base = f"tasks[{i}].actions[{j}]"
            for k, constraint in enumerate(action.constraints):
                expect(f"{base}.constraints[{k}]", constraint, {"Constraint"})
            for k, target in enumerate(action.targets):
                expect(f"{base}.targets[{k}]", target, None)

    parents = {c.name: list(c.is_a) for c in doc.categories}
    for i, cat in enumerate(doc.categories):
        if _reaches(cat.name, parents, cat.name):
            err(f"categories[{i}].is_a", f"the taxonomy has a cycle through {cat.name!r}")
    holders: dict[str, list[str]] = {}
    for loc in doc.locations:
        if loc.room is not None:
            holders[loc.name] = [loc.room]
    for obj in doc.objects:
        holder = obj.on or obj.inside or obj.location
        if holder is not None:
            holders[obj.name] = [holder]
    for i, loc in enumerate(doc.locations):
        if loc.room is not None and (cycle := placement_cycle(holders, loc.name, loc.room)):
            err(f"locations[{i}].room", f"{loc.name!r} ends up in itself: {' -> '.join(cycle)}")
    for i, obj in enumerate(doc.objects):
        field_name = "on" if obj.on else "inside" if obj.inside else "location"
        holder = getattr(obj, field_name)
        if holder is not None and (cycle := placement_cycle(holders, obj.name, holder)):
            err(
                f"objects[{i}].{field_name}",
                f"{obj.name!r} ends up on or inside itself: {' -> '.join(cycle)}",
            )
    if errors:
        raise InvalidInput(f"{len(errors)} error(s) in the scene document", errors=errors)


def placement_cycle(
    holders: Mapping[str, Sequence[str]], child: str, holder: str
) -> list[str] | None:
    """The cycle that placing `child` on, in or at `holder` closes, as names from `child`
    back to it (`["mug", "tray", "mug"]`); None when there is none. `holders` is what
    each node stands on, is inside or is located in (what the graph or document says)."""
    if holder == child:
        return [child, child]
    stack = [(holder, [child, holder])]
    seen: set[str] = set()
    while stack:
        node, path = stack.pop()
        if node in seen:
            continue
        seen.add(node)
        for parent in holders.get(node, ()):
            if parent == child:
                return [*path, child]
            stack.append((parent, [*path, parent]))
    return None


def _reaches(start: str, graph: dict[str, list[str]], goal: str) -> bool:
    stack = list(graph.get(start, []))
    seen: set[str] = set()
    while stack:
        node = stack.pop()
        if node == goal:
            return True
        if node not in seen:
            seen.add(node)
            stack.extend(graph.get(node, []))
    return False


def _split_path(path: str) -> list[str | int]:
    out: list[str | int] = []
    for part in path.replace("]", "").split("."):
        head, *indices = part.split("[")
        out.append(head)
        out.extend(int(i) for i in indices)
    return out


# --- back from the graph ---------------------------------------------------------


def decompile_scene(
    name: str,
    description: str | None,
    nodes: Iterable[tuple[str, list[str], dict[str, Any]]],
    edges: Iterable[tuple[str, str, str, dict[str, Any]]],
) -> SceneDocument:
    """Rebuild a scene document from graph rows (the inverse of `compile_scene`).

    Nodes whose label no section owns (an `Execution` trace) are left out: a scene
    document describes the world, not its history.
    """
    out_edges: dict[str, dict[str, list[str]]] = defaultdict(lambda: defaultdict(list))
    corridors: dict[tuple[str, str], dict[str, Any]] = {}
    for rel_type, source, target, props in edges:
        if rel_type == "CONNECTED_TO":
            corridors[(source, target)] = props
        else:
            out_edges[source][rel_type].append(target)

    sections: dict[str, list[dict[str, Any]]] = defaultdict(list)
    tasks: dict[str, dict[str, Any]] = {}
    actions: list[tuple[str, int, dict[str, Any]]] = []
    for node_name, labels, props in nodes:
        label = next(
            (lbl for lbl in labels if lbl in SECTION_BY_LABEL or lbl in ("Task", "Action")), None
        )
        if label is None:
            continue
        if label == "Task":
            tasks[node_name] = _spec_fields(TaskSpec, node_name, props, out_edges[node_name])
        elif label == "Action":
            entry = _spec_fields(ActionSpec, node_name, props, out_edges[node_name])
            actions.append((str(props.get("task", "")), int(props.get("order", 0)), entry))
        else:
            cls = SECTIONS[SECTION_BY_LABEL[label]]
            sections[SECTION_BY_LABEL[label]].append(
                _spec_fields(cls, node_name, props, out_edges[node_name])
            )
    for task_name, _order, entry in sorted(actions, key=lambda a: (a[0], a[1])):
        if task_name in tasks:
            tasks[task_name].setdefault("actions", []).append(entry)

    corridor_docs: list[dict[str, Any]] = []
    done: set[tuple[str, str]] = set()
    for (a, b), props in sorted(corridors.items()):
        if (a, b) in done:
            continue
        done.add((a, b))
        reverse = corridors.get((b, a))
        one_way = not (reverse is not None and not props.get("one_way", False))
        if not one_way:
            done.add((b, a))
        corridor: dict[str, Any] = {
            "between": [a, b],
            "distance_m": props["distance_m"],
            "clearance_m": props["base_clearance_m"],
            "blocked": bool(props.get("closed", False)),
            "one_way": one_way,
            "door": bool(props.get("door", False)),
        }
        if props.get("floor_type") is not None:
            corridor["floor_type"] = props["floor_type"]
        corridor_docs.append(corridor)

    raw: dict[str, Any] = {"scene": name, "corridors": corridor_docs, "tasks": list(tasks.values())}
    if description is not None:
        raw["description"] = description
    for key in SECTIONS:
        raw[key] = sorted(sections.get(key, []), key=lambda e: str(e["name"]))
    return SceneDocument.model_validate(raw)


def _spec_fields(
    cls: type[SceneSection], node_name: str, props: dict[str, Any], rels: dict[str, list[str]]
) -> dict[str, Any]:
    fields = cls.model_fields
    entry: dict[str, Any] = {"name": node_name}
    consumed = {"name", *cls.DERIVED_PROPERTIES}
    for key, value in props.items():
        if key in fields and key not in cls.RELATIONS and key != "observed":
            entry[key] = value
            consumed.add(key)
    if {"x", "y"} <= props.keys() and "position" in fields:
        entry["position"] = {"x": props["x"], "y": props["y"]}
        if props.get("z") is not None:
            entry["position"]["z"] = props["z"]
        consumed |= {"x", "y", "z"}
    if cls is LocationSpec:
        entry["blocked"] = bool(props.get("closed", False))
        if props.get("base_clearance_m") is not None:
            entry["clearance_m"] = props["base_clearance_m"]
        else:
            entry.pop("clearance_m", None)
    if cls is HazardSpec:
        for part in HAZARD_MATCH_PREFIXES:
            if props.get(f"{part}_match"):
                prefix = f"{part}_"
                entry[part] = {
                    k[len(prefix) :]: v
                    for k, v in props.items()
                    if k.startswith(prefix) and k[len(prefix) :] in HazardMatch.model_fields
                }
                consumed |= {f"{part}_match", *(f"{prefix}{k}" for k in entry[part])}
    observed = {k: v for k, v in props.items() if k not in consumed and v is not None}
    if observed:
        entry["observed"] = dict(sorted(observed.items()))
    for fname, rel_type in cls.RELATIONS.items():
        targets = sorted(rels.get(rel_type, []))
        annotation = str(fields[fname].annotation)
        if annotation.startswith("list"):
            entry[fname] = targets
        elif targets:
            entry[fname] = targets[0]
    return entry


# --- the seed scenes ----------------------------------------------------------------

SCENES_DIR = Path(__file__).resolve().parents[2] / "graph_schema" / "scenes"
"""The seed worlds shipped with safeplan (`home`, `hospital`, `office`)."""


def seed_scene_names(directory: Path = SCENES_DIR) -> list[str]:
    return sorted(p.stem for p in directory.glob("*.yaml"))


def parse_document(raw: Any, prefix: tuple[str | int, ...] = ("body", "document")) -> SceneDocument:
    """Validate a scene document and its references; raise `InvalidInput` with paths."""
    try:
        doc = SceneDocument.model_validate(raw)
    except ValidationError as exc:
        raise InvalidInput(
            f"{exc.error_count()} error(s) in the scene document",
            errors=field_errors(exc.errors(include_url=False), prefix),
        ) from None
    check_references(doc, prefix)
    return doc


def seed_document(name: str, directory: Path = SCENES_DIR) -> SceneDocument:
    path = directory / f"{name}.yaml"
    if name not in seed_scene_names(directory):
        raise NotFound(
            f"no seed scene named {name!r}; known: {', '.join(seed_scene_names(directory))}"
        )
    return parse_document(parse_scene_yaml(path.read_text(encoding="utf-8")), prefix=(name,))
