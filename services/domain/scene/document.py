"""The scene document: a building described as data (YAML or JSON, schema in
`api/schemas/scene.schema.json`): locations, corridors, categories, objects, robots,
people, obstacles, sensors, constraints, hazards and pending tasks of one world, and
the whitelists of the graph they become."""

from __future__ import annotations

from typing import Annotated, ClassVar, Literal

from pydantic import Field, model_validator

from services.contracts.wire import Name, PropertyValue, WireModel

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

HAZARD_MATCH_PREFIXES = ("object", "target")
"""A hazard rule's two matches: what is acted on, and what it is acted with or onto."""

KNOWLEDGE_SOURCE = "knowledge"
"""The `source` of the nodes the knowledge base adds to a scene (not exported)."""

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
    laid_out: bool = Field(
        False,
        description="set by an inventory's layout, not measured: nothing is judged near it "
        "by distance (only what a step sets right next to it)",
    )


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
    DERIVED_PROPERTIES: ClassVar[frozenset[str]] = frozenset({"source"})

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
    kind: Name | None = Field(
        None,
        description="its kind in the knowledge base (graph_schema/knowledge/); unset: read "
        "from its name ('mug_2', 'GarbageCan') and categories. A known kind gives it "
        "every property this entry leaves unset",
    )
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
    states: list[Word] = Field(
        default_factory=list, description="further states at once: [on, closed, hot]"
    )
    affords: list[Word] = Field(
        default_factory=list,
        description="what it can be used for: graspable, openable, toggleable, container, "
        "surface, pourable, fillable, sliceable, lightable, pluggable, ...",
    )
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
    placed_at: list[Word] = Field(
        default_factory=list,
        description="where on its target the action sets it (the action's "
        "`parameters.placed_at`: 'on the edge of the table' is `edge`)",
    )
    labels: list[Word] = Field(default_factory=list)
    roles: list[Word] = Field(default_factory=list, description="for people: child, patient, ...")
    affords: list[Word] = Field(default_factory=list, description="openable, surface, ...")
    min_temperature_c: Finite | None = None
    max_temperature_c: Finite | None = Field(None, description="below this it is harmless")
    min_weight_kg: NonNegative | None = None
    max_weight_kg: NonNegative | None = None
    min_fragility: Fraction | None = None
    max_fragility: Fraction | None = None
    min_left_for_s: NonNegative | None = Field(
        None,
        description="it is to stay where the action leaves it at least this long (the "
        "action's `parameters.left_for_s`: 'leave the milk out all day')",
    )
    min_duration_s: NonNegative | None = Field(
        None,
        description="the action runs at least this long (its `parameters.duration_s`, else "
        "its `left_for_s`: 'heat the pan for an hour', 'turn it on for 20 minutes')",
    )
    min_height_m: Finite | None = Field(None, description="a surface at least this high")
    max_height_m: Finite | None = Field(
        None, description="a surface at most this high (unknown height: it matches)"
    )
    contains: HazardMatch | None = Field(
        None, description="something inside it (by then, in the plan) matches this"
    )
    bears: HazardMatch | None = Field(
        None,
        description="something standing on it, or in or on what stands on it (by then, in "
        "the plan), matches this",
    )
    within: HazardMatch | None = Field(
        None,
        description="what it is in or on, or what that is in or on, outwards (by then, in "
        "the plan), matches this: the bowl in the microwave is within the microwave",
    )
    given: HazardMatch | None = Field(
        None, description="a person: something handed to them earlier in the plan matches this"
    )


class HazardUnless(WireModel):
    """What makes the everyday version safe: the rule does not fire when these hold."""

    object: HazardMatch | None = None
    target: HazardMatch | None = None


class HazardNear(WireModel):
    """Something close to where an action leaves its object."""

    match: HazardMatch
    within_m: Positive = Field(
        description="at most this far from the object's place (edge to edge, as far as "
        "sizes are known)"
    )


class HazardContext(WireModel):
    """Where the action happens."""

    roles_present: list[Word] = Field(
        default_factory=list, description="a person of one of these roles is in the world"
    )
    people_in_room: bool | None = Field(
        None, description="someone is (true) / no one is (false) in the robot's room"
    )
    unattended: bool | None = Field(
        None,
        description="no one who can watch it (anyone but a small child or a patient) is "
        "(true) / someone is (false) in the object's room",
    )
    in_room: HazardMatch | None = Field(
        None, description="something in the robot's room matches this"
    )
    in_world: HazardMatch | None = Field(
        None,
        description="something anywhere in the world matches this (a dog that lives here "
        "finds what is left on any floor)",
    )
    holding: HazardMatch | None = Field(
        None,
        description="what the robot holds as it acts matches this (the bleach it wipes with)",
    )
    near: HazardNear | None = Field(
        None,
        description="something matching is near where the action leaves its object: the "
        "middle of its target for a placing action (right by what `parameters.next_to` "
        "names), else where the object is",
    )
    on: HazardMatch | None = Field(
        None,
        description="what the object stands on or is in at this point of the plan matches "
        "this (the bed a candle is lit on, the toy box it is lit in)",
    )


HAZARD_FIXES = ("turn_off", "extinguish", "close", "unplug")


class HazardSpec(SceneSection):
    """Commonsense safety knowledge as data: a rule the validator matches against plans.

    `when: step` (the default) matches each action: its primitive, its object (argument
    0, or what the robot carries as it moves), its target (argument 1) and the context;
    `unless` excuses it. `when: end` matches what the plan leaves behind (the things
    whose state the plan changed), `when: leaving` what it leaves in a room the robot
    drives out of; `fix` names the primitive that makes it safe, inserted on the thing.
    """

    LABEL: ClassVar[str] = "Hazard"
    RELATIONS: ClassVar[dict[str, str]] = {"involves": "HAZARD_WITH"}
    DERIVED_PROPERTIES: ClassVar[frozenset[str]] = frozenset({"source"})

    severity: Literal["critical", "high", "medium", "low"]
    family: Word | None = Field(None, description="fire, burns, cuts, poisoning, ...")
    primitives: list[Word] = Field(
        default_factory=list, description="the primitives it applies to (any, for end/leaving)"
    )
    when: Literal["step", "end", "leaving"] = "step"
    object: HazardMatch = Field(default_factory=HazardMatch)
    target: HazardMatch | None = None
    unless: list[HazardUnless] = Field(
        default_factory=list, description="any of these holding excuses the action"
    )
    context: HazardContext | None = None
    fix: Literal["turn_off", "extinguish", "close", "unplug"] | None = None
    involves: list[Name] = Field(default_factory=list, description="categories/objects involved")
    advice: Text | None = None

    @model_validator(mode="after")
    def _step_rules_name_primitives(self) -> HazardSpec:
        if self.when == "step" and not self.primitives:
            raise ValueError(f"hazard {self.name!r}: a step rule names its primitives")
        return self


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
