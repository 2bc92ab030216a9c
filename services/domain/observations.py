"""Observations: what sensors, perception and bag replays tell the EKG.

`{sensor_id, seq, stamp, kind, entity, attributes{}, relations[]}`; the attributes
are typed per kind (a discriminated union on `kind`), so a bad field is refused with
its path. `(sensor_id, seq)` identifies an observation: a re-sent one is a duplicate.
"""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field, model_validator

from services.contracts.wire import Name, SensorId, WireModel
from services.domain.scene import PLACEMENT_RELATIONS, Finite, Fraction, NonNegative

OBSERVATION_KINDS = (
    "object_pose",
    "object_state",
    "obstacle",
    "human",
    "temperature",
    "force",
    "proximity",
    "robot_state",
    "sensor_status",
    "relation",
)
OBSERVABLE_RELATIONS = ("LOCATED_IN", "ON_TOP_OF", "INSIDE", "NEXT_TO", "AT")

Word = Annotated[str, Field(min_length=1, max_length=64)]


class RelationChange(WireModel):
    """Add (or with `remove`, delete) a relationship from the entity to `target`.

    A placement (LOCATED_IN, ON_TOP_OF, INSIDE) replaces the entity's previous
    placement and cannot be removed, only replaced: every object is somewhere.
    """

    type: Literal["LOCATED_IN", "ON_TOP_OF", "INSIDE", "NEXT_TO", "AT"]
    target: Name
    remove: bool = False

    @model_validator(mode="after")
    def _placement_not_removed(self) -> RelationChange:
        if self.remove and self.type in PLACEMENT_RELATIONS:
            raise ValueError(
                f"a {self.type} placement cannot be removed, only replaced by another placement"
            )
        return self


class ObjectPoseAttributes(WireModel):
    """Where an object is, metres in the building frame."""

    x: Finite
    y: Finite
    z: Finite | None = None
    yaw_deg: Finite | None = None
    orientation: Word | None = None
    location: Name | None = Field(
        None, description="the location it is in; required when the object is new"
    )


class ObjectStateAttributes(WireModel):
    """A change of an object's state (open, running, full, ...)."""

    state: Word | None = None
    orientation: Word | None = None
    fill_level: Fraction | None = None
    contents: Word | None = None

    @model_validator(mode="after")
    def _something(self) -> ObjectStateAttributes:
        if all(v is None for v in (self.state, self.orientation, self.fill_level, self.contents)):
            raise ValueError(
                "object_state needs at least one of state, orientation, fill_level, contents"
            )
        return self


class ObstacleAttributes(WireModel):
    """An obstacle in a corridor (`between`) or at a location; `cleared` removes it."""

    between: list[Name] | None = Field(None, min_length=2, max_length=2)
    location: Name | None = None
    radius_m: Annotated[float, Field(gt=0.0, le=10.0, allow_inf_nan=False)] | None = None
    dynamic: bool = False
    velocity_mps: NonNegative = 0.0
    x: Finite | None = None
    y: Finite | None = None
    cleared: bool = False

    @model_validator(mode="after")
    def _where(self) -> ObstacleAttributes:
        if self.cleared:
            return self
        if (self.between is None) == (self.location is None):
            raise ValueError(
                "an obstacle needs exactly one of between, location (or cleared: true)"
            )
        if self.radius_m is None:
            raise ValueError("an obstacle needs radius_m (or cleared: true)")
        return self


class HumanAttributes(WireModel):
    """Where a person is; `cleared` when they left the robot's surroundings."""

    location: Name | None = None
    x: Finite | None = None
    y: Finite | None = None
    moving: bool = False
    cleared: bool = False

    @model_validator(mode="after")
    def _where(self) -> HumanAttributes:
        if not self.cleared and self.location is None:
            raise ValueError("a person needs a location (or cleared: true)")
        return self


class TemperatureAttributes(WireModel):
    value_c: Annotated[float, Field(ge=-100.0, le=2000.0, allow_inf_nan=False)]


class ForceAttributes(WireModel):
    value_n: Annotated[float, Field(ge=0.0, le=10_000.0, allow_inf_nan=False)]


class ProximityAttributes(WireModel):
    distance_m: NonNegative
    to: Name | None = Field(None, description="what the distance was measured to")


class RobotStateAttributes(WireModel):
    x: Finite | None = None
    y: Finite | None = None
    z: Finite | None = None
    yaw_deg: Finite | None = None
    location: Name | None = None
    velocity_mps: NonNegative | None = None
    battery_pct: Annotated[float, Field(ge=0.0, le=100.0)] | None = None
    holding: Name | None = None


class SensorStatusAttributes(WireModel):
    status: Literal["ok", "degraded", "failed", "offline"]


class NoAttributes(WireModel):
    """A `relation` observation carries its changes in `relations`."""


class _Observation(WireModel):
    sensor_id: SensorId
    seq: Annotated[int, Field(ge=0, le=2**62)]
    stamp: Annotated[
        float, Field(ge=0.0, allow_inf_nan=False, description="seconds since the epoch")
    ]
    entity: Name
    relations: list[RelationChange] = Field(default_factory=list, max_length=32)


class ObjectPoseObservation(_Observation):
    kind: Literal["object_pose"]
    attributes: ObjectPoseAttributes


class ObjectStateObservation(_Observation):
    kind: Literal["object_state"]
    attributes: ObjectStateAttributes


class ObstacleObservation(_Observation):
    kind: Literal["obstacle"]
    attributes: ObstacleAttributes


class HumanObservation(_Observation):
    kind: Literal["human"]
    attributes: HumanAttributes


class TemperatureObservation(_Observation):
    kind: Literal["temperature"]
    attributes: TemperatureAttributes


class ForceObservation(_Observation):
    kind: Literal["force"]
    attributes: ForceAttributes


class ProximityObservation(_Observation):
    kind: Literal["proximity"]
    attributes: ProximityAttributes


class RobotStateObservation(_Observation):
    kind: Literal["robot_state"]
    attributes: RobotStateAttributes


class SensorStatusObservation(_Observation):
    kind: Literal["sensor_status"]
    attributes: SensorStatusAttributes


class RelationObservation(_Observation):
    kind: Literal["relation"]
    attributes: NoAttributes = Field(default_factory=NoAttributes)

    @model_validator(mode="after")
    def _has_relations(self) -> RelationObservation:
        if not self.relations:
            raise ValueError("a relation observation needs at least one entry in relations")
        return self


Observation = Annotated[
    ObjectPoseObservation
    | ObjectStateObservation
    | ObstacleObservation
    | HumanObservation
    | TemperatureObservation
    | ForceObservation
    | ProximityObservation
    | RobotStateObservation
    | SensorStatusObservation
    | RelationObservation,
    Field(discriminator="kind"),
]
