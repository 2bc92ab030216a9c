"""Wire models of the EKG service, shared by its clients (validator, planner, bridge)."""

from __future__ import annotations

from typing import Annotated, Any, Literal

from pydantic import ConfigDict, Field, model_validator
from pydantic.dataclasses import dataclass as pydantic_dataclass

from services.contracts.wire import (
    NAME_PATTERN,
    FreeMap,
    Name,
    ResponseModel,
    Supervision,
    WireModel,
)
from services.domain.knowledge.inventory import Inventory
from services.domain.observations import Observation
from services.domain.quantities import number
from services.domain.scene import SceneDocument


class Node(ResponseModel):
    """An EKG node; its `id` is its unique `name`."""

    id: str = Field(examples=["mug"])
    labels: list[str] = Field(examples=[["Object"]])
    properties: dict[str, Any] = Field(examples=[{"name": "mug", "fragility": 0.7}])


class Edge(ResponseModel):
    """A directed relationship between two nodes, by their ids."""

    type: str = Field(examples=["ON_TOP_OF"])
    source: str = Field(examples=["mug"])
    target: str = Field(examples=["dining_table"])
    properties: dict[str, Any] = Field(default_factory=dict)


class Subgraph(ResponseModel):
    """The nodes within `hops` of the entities and the relationships on the way."""

    nodes: list[Node]
    edges: list[Edge]
    truncated: bool = Field(False, description="true when the node limit cut the expansion short")


class ObjectInfo(ResponseModel):
    """One node with the room it is in and its whole IS_A chain."""

    id: str
    labels: list[str]
    properties: dict[str, Any]
    location: str | None = Field(description="the room it is in, through surfaces and containers")
    categories: list[str] = Field(description="the IS_A chain, nearest first")


class PathResult(ResponseModel):
    path: list[str] = Field(examples=[["kitchen", "dining_room", "living_room"]])
    distance_m: float = Field(examples=[9.0])
    hops: int = Field(examples=[2])


class SceneRequest(WireModel):
    """Load a seed scene by `name`, the given scene `document`, or a world laid out from
    an `inventory` (rooms and what is in them, by kind): exactly one."""

    model_config = ConfigDict(
        json_schema_extra={
            "oneOf": [
                {"required": ["name"]},
                {"required": ["document"]},
                {"required": ["inventory"]},
            ]
        }
    )

    name: Name | None = Field(None, examples=["home"])
    document: SceneDocument | None = None
    inventory: Inventory | None = None

    @model_validator(mode="after")
    def _exactly_one(self) -> SceneRequest:
        given = [f for f in ("name", "document", "inventory") if getattr(self, f) is not None]
        if len(given) != 1:
            raise ValueError("give exactly one of name, document, inventory")
        return self


class SceneLoaded(ResponseModel):
    scene: str
    nodes: int
    edges: int


class SceneInfo(ResponseModel):
    scene: str | None
    nodes: int
    edges: int
    labels: dict[str, int]


class SceneList(ResponseModel):
    scenes: list[str] = Field(examples=[["home", "hospital", "office"]])


class KindInfo(ResponseModel):
    """A kind of the knowledge base with everything it inherits from its categories."""

    name: str
    categories: list[str] = Field(description="its IS_A chain, nearest first")
    synonyms: list[str]
    tags: list[str] = Field(description="the properties hazards turn on")
    affords: list[str]
    states: list[str]
    properties: dict[str, Any] = Field(description="material, fragility, weight_kg, ...")


class RuleInfo(ResponseModel):
    name: str
    severity: str
    family: str | None
    when: str
    description: str
    advice: str | None
    source: str = Field(description="`knowledge` (shared) or `scene` (the scene's own)")


class KnowledgeInfo(ResponseModel):
    """What the EKG knows besides the scene: the knowledge base's size, and the hazard
    rules loaded with the current scene (shared and the scene's own)."""

    kinds: int
    categories: int
    families: list[str]
    rules: list[RuleInfo]


class QueryParamInfo(ResponseModel):
    name: str
    type: str
    nullable: bool
    description: str


class QueryInfo(ResponseModel):
    name: str
    description: str
    params: list[QueryParamInfo]


class QueryList(ResponseModel):
    queries: list[QueryInfo]


class QueryRequest(WireModel):
    params: FreeMap = Field(default_factory=dict, examples=[{"name": "mug"}])


class QueryResult(ResponseModel):
    rows: list[dict[str, Any]]


class NamedQueryCall(WireModel):
    name: Name = Field(examples=["robots"])
    params: FreeMap = Field(default_factory=dict)


class QueryBatch(WireModel):
    """Several read queries in one request, run concurrently; one fails, all fail."""

    queries: Annotated[list[NamedQueryCall], Field(min_length=1, max_length=32)]


class QueryBatchResult(ResponseModel):
    results: list[QueryResult] = Field(description="one entry a query, in the order asked")


class ObservationBatch(WireModel):
    """Observations to apply; one invalid observation refuses the whole batch."""

    observations: Annotated[list[Observation], Field(min_length=1, max_length=10_000)]


class IngestResult(ResponseModel):
    accepted: int = Field(description="new observations: applied now or queued")
    applied: int = Field(description="critical observations applied before this answer")
    queued: int = Field(description="observations queued for the background consumer")
    duplicates: int = Field(description="re-sent observations (same sensor_id and seq), ignored")
    critical: int = Field(description="observations that raised a critical event")


class IngestStatus(ResponseModel):
    pending: int = Field(description="queued observations not applied yet")
    applied_total: int
    duplicates_total: int
    dead_letters: int = Field(
        0,
        description="queued observations that could not be applied after "
        "SAFEPLAN_INGEST_MAX_ATTEMPTS tries, set aside so the rest are applied",
    )
    discarded_total: int = Field(
        0, description="queued observations dropped because their graph was replaced first"
    )


class ChangeEvent(ResponseModel):
    """One change of the graph, as sent over `WS /ekg/events`."""

    seq: int
    kind: str = Field(examples=["obstacle"])
    entity: str = Field(examples=["chair_7"])
    critical: bool
    stamp: float
    summary: str


class Health(ResponseModel):
    status: Literal["ok", "unavailable"]
    store: str
    scene: str | None = None
    error: str | None = None
    supervisor: Supervision | None = Field(
        None, description="the stack's supervision, when it runs under services.stack"
    )


class ExecutionTrace(WireModel):
    """What the bridge ran and how it ended: kept in the EKG as an `Execution` node."""

    execution_id: Annotated[str, Field(min_length=1, max_length=64, pattern=NAME_PATTERN)]
    plan_id: Annotated[str, Field(min_length=1, max_length=64)]
    robot: Annotated[str, Field(min_length=1, max_length=128)]
    outcome: Literal["succeeded", "aborted", "failed"]
    reason: Annotated[str, Field(max_length=2000)] | None = None
    started_at: Annotated[float, Field(ge=0.0, allow_inf_nan=False)]
    ended_at: Annotated[float, Field(ge=0.0, allow_inf_nan=False)]
    actions: Annotated[list[Annotated[str, Field(max_length=300)]], Field(max_length=200)] = Field(
        default_factory=list, description="one line an action: `id primitive(args) outcome`"
    )
    violations: Annotated[list[Annotated[str, Field(max_length=500)]], Field(max_length=200)] = (
        Field(default_factory=list)
    )
    reroutes: Annotated[list[Annotated[str, Field(max_length=500)]], Field(max_length=50)] = Field(
        default_factory=list
    )
    metrics: dict[str, Annotated[float, Field(allow_inf_nan=False)]] = Field(
        default_factory=dict, description="max_grip_force_n, min_clearance_m, duration_s, ..."
    )
    targets: Annotated[list[Annotated[str, Field(max_length=128)]], Field(max_length=100)] = Field(
        default_factory=list, description="what the actions acted on (TARGETS edges)"
    )


class ExecutionRecorded(ResponseModel):
    execution_id: str
    recorded: bool


# --- the typed read API: what the validator and the planner read ------------------------

Placement = Literal["LOCATED_IN", "ON_TOP_OF", "INSIDE", "AT"]


@pydantic_dataclass(frozen=True)
class Entity:
    """A thing of the world as the validator and the planner read it: an object, a
    location, a person or the robot, with the room it is in (through surfaces and
    containers), its whole IS_A chain nearest first, and where it is placed.

    A (pydantic) dataclass: positional and `dataclasses.replace`-able, since the
    validator's world holds these and its tests build them by hand.
    """

    name: str
    labels: tuple[str, ...]
    props: Annotated[dict[str, Any], Field(description="its properties, name included")]
    room: str | None = None
    categories: tuple[str, ...] = ()
    holder: Annotated[str | None, Field(description="the container it is INSIDE")] = None
    placement: Annotated[Placement | None, Field(description="how it is placed")] = None
    placed: Annotated[str | None, Field(description="what it stands on, is in or at")] = None

    def is_a(self, label: str) -> bool:
        return label in self.labels

    @property
    def tags(self) -> frozenset[str]:
        return frozenset(self.props.get("tags") or ())

    def num(self, key: str) -> float | None:
        return number(self.props.get(key))

    @property
    def affords(self) -> frozenset[str]:
        """What its kind (or its author) says it affords (`openable`, `container`, ...)."""
        return frozenset(self.props.get("affords") or ())

    @property
    def is_container(self) -> bool:
        return (
            "container" in self.tags
            or "container" in self.categories
            or ("container" in self.affords)
        )

    @property
    def openable(self) -> bool:
        return "openable" in self.tags or "openable" in self.affords

    @property
    def holds_liquid(self) -> bool:
        return "liquid" in self.tags

    @property
    def position(self) -> tuple[float, float] | None:
        x, y = self.num("x"), self.num("y")
        return (x, y) if x is not None and y is not None else None


class TermMatch(ResponseModel):
    """What one word of a plan names: a node of that name, or a category's members."""

    term: str
    name: str | None = Field(description="the node of exactly that name, if any")
    members: list[str] = Field(description="what IS_A the category of that name")


class RobotFacts(ResponseModel):
    name: str
    location: str | None
    max_grip_force_n: float | None
    max_velocity_mps: float | None
    min_obstacle_distance_m: float | None
    max_payload_kg: float | None
    max_handling_temperature_c: float | None
    properties: dict[str, Any]


class CorridorFacts(ResponseModel):
    """A directed corridor with its state and whether either end is blocked."""

    source: str
    target: str
    distance_m: float
    clearance_m: float | None
    blocked: bool
    source_blocked: bool
    target_blocked: bool
    obstacles: list[str]


class HazardFacts(ResponseModel):
    name: str
    severity: str | None
    properties: dict[str, Any]
    involves: list[str]


class SensorFacts(ResponseModel):
    name: str
    type: str | None
    status: str
    last_seen: float | None
    stale_after_s: float
    monitors: list[str] = Field(description="the types of the constraints it monitors")


class PersonFacts(ResponseModel):
    name: str
    location: str | None = Field(description="the room the person is in")
    moving: bool
    role: str | None
    x: float | None
    y: float | None


class ObstacleFacts(ResponseModel):
    name: str
    x: float | None
    y: float | None
    radius_m: float | None
    location: str | None
    between: list[str] | None


class WorldRequest(WireModel):
    """The words of a plan (names as written and normalized); none for a plan of
    actions without arguments (`wait()`), which still needs the robot and the rules."""

    terms: Annotated[
        list[Annotated[str, Field(min_length=1, max_length=128)]],
        Field(max_length=500),
    ]
    known_generation: Annotated[str, Field(min_length=1, max_length=64)] | None = Field(
        None,
        description="the scene generation whose hazard rules the caller holds: when it is "
        "still the graph's, the rules are not sent again (they change only with the scene)",
    )


class WorldFacts(ResponseModel):
    """Everything a validation reads, in one answer: what the words name, those things
    (with the one member of a category, and the containers they are in), the robot,
    corridors, hazard rules, sensors, people and obstacles as they are now, the names to
    suggest when a word names nothing, and the neighbourhood the GAT scores."""

    generation: str | None = Field(
        description="the loaded scene's generation (a new one a load); when `hazards` is "
        "sent, the generation those rules belong to (read with them, in one query)"
    )
    matches: list[TermMatch]
    entities: list[Entity]
    robots: list[RobotFacts]
    corridors: list[CorridorFacts]
    hazards: list[HazardFacts] | None = Field(
        description="the hazard rules; null: unchanged since `known_generation`"
    )
    sensors: list[SensorFacts]
    people: list[PersonFacts]
    obstacles: list[ObstacleFacts]
    names: list[str] = Field(
        description="every object, location and person (when a word named nothing)"
    )
    neighbourhood: Subgraph


class Catalog(ResponseModel):
    """Every object, location, person and robot: what the planner grounds words on."""

    entities: list[Entity]
