"""From validated observations to graph writes and change events (pure: no I/O).

`check_batch` refuses a batch whose observations name things that do not exist or
are of the wrong kind; `is_critical` says which ones must be applied before the
answer; `plan_writes` turns observations into the statements of one write batch and
the change events they raise.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

from services.contracts.errors import InvalidInput
from services.domain.observations import (
    ForceObservation,
    HumanAttributes,
    HumanObservation,
    ObjectPoseAttributes,
    ObjectPoseObservation,
    ObjectStateObservation,
    Observation,
    ObstacleAttributes,
    ObstacleObservation,
    ProximityObservation,
    RobotStateAttributes,
    RobotStateObservation,
    SensorStatusObservation,
    TemperatureObservation,
)
from services.domain.scene import PLACEMENT_RELATIONS, placement_cycle
from services.ekg.store import Statement

# Kinds whose entity must already be in the graph, and the label it must carry.
MUST_EXIST: dict[str, str | None] = {
    "object_state": None,
    "temperature": None,
    "force": None,
    "proximity": None,
    "robot_state": "Robot",
    "sensor_status": "Sensor",
    "relation": None,
}
# Kinds that create their entity when it is new, with this label.
CREATES: dict[str, str] = {"object_pose": "Object", "obstacle": "Obstacle", "human": "Human"}


@dataclass(frozen=True)
class EntityFacts:
    """What the graph says about one entity an observation names."""

    name: str
    labels: tuple[str, ...]
    kind: str | None = None
    max_force_n: float | None = None
    max_grip_force_n: float | None = None
    max_temperature_c: float | None = None
    between: tuple[str, ...] | None = None
    location: str | None = None

    @classmethod
    def from_row(cls, row: Mapping[str, Any]) -> EntityFacts:
        between = row.get("between")
        return cls(
            name=row["name"],
            labels=tuple(row.get("labels") or ()),
            kind=row.get("kind"),
            max_force_n=row.get("max_force_n"),
            max_grip_force_n=row.get("max_grip_force_n"),
            max_temperature_c=row.get("max_temperature_c"),
            between=tuple(between) if between else None,
            location=row.get("location"),
        )


@dataclass(frozen=True)
class Limits:
    """The thresholds that make an observation critical."""

    min_obstacle_distance_m: float
    max_grip_force_n: float | None
    max_handling_temperature_c: float


@dataclass
class WritePlan:
    statements: list[Statement] = field(default_factory=list)
    events: list[dict[str, Any]] = field(default_factory=list)


_LOCATED = (ObjectPoseAttributes, HumanAttributes, RobotStateAttributes, ObstacleAttributes)


def _places(obs: Observation) -> list[str]:
    """The locations an observation's attributes name (without pydantic attribute misses)."""
    attrs = obs.attributes
    if isinstance(attrs, ObstacleAttributes):
        return [*(attrs.between or ()), *([attrs.location] if attrs.location else [])]
    if isinstance(attrs, _LOCATED):
        return [attrs.location] if attrs.location else []
    return []


def referenced_names(observations: Iterable[Observation]) -> set[str]:
    """Every node name a batch mentions: entities, locations and relation targets."""
    names: set[str] = set()
    for obs in observations:
        names.add(obs.entity)
        names.update(_places(obs))
        if obs.relations:
            names.update(r.target for r in obs.relations)
    return names


def names_to_apply(observations: Iterable[Observation]) -> set[str]:
    """The names `plan_writes` needs facts about: where obstacles were, what a pose's
    location is (a room or a surface). Checked batches need nothing else."""
    names: set[str] = set()
    for obs in observations:
        if isinstance(obs, ObstacleObservation):
            names.add(obs.entity)
        elif isinstance(obs, ObjectPoseObservation) and obs.attributes.location:
            names.add(obs.attributes.location)
    return names


def placement_changes(
    observations: Iterable[Observation],
) -> Iterator[tuple[int, tuple[str | int, ...], str, str]]:
    """Every placement a batch makes, in order: (observation index, path of the field,
    entity, what it is placed on, in or at)."""
    for i, obs in enumerate(observations):
        if isinstance(obs, ObjectPoseObservation) and obs.attributes.location:
            yield i, ("attributes", "location"), obs.entity, obs.attributes.location
        for j, rel in enumerate(obs.relations):
            if rel.type in PLACEMENT_RELATIONS and not rel.remove:
                yield i, ("relations", j, "target"), obs.entity, rel.target


def placement_targets(observations: Iterable[Observation]) -> set[str]:
    """The names whose holders `check_batch` needs to refuse a placement cycle."""
    return {target for _i, _path, _entity, target in placement_changes(observations)}


def check_batch(
    observations: Sequence[Observation],
    facts: Mapping[str, EntityFacts],
    corridors: set[tuple[str, str]] | None,
    holders: Mapping[str, Sequence[str]] | None = None,
) -> None:
    """Refuse the batch when an observation names what is not there, or places a thing
    on or in itself (through others: `holders`, what the graph says each node stands on,
    is inside or located in, above the batch's placement targets); paths locate it."""
    errors: list[dict[str, Any]] = []

    def err(i: int, path: tuple[str | int, ...], msg: str) -> None:
        loc: list[str | int] = ["body", "observations", i, *path]
        dotted = f"observations[{i}]" + "".join(
            f"[{p}]" if isinstance(p, int) else f".{p}" for p in path
        )
        errors.append({"loc": loc, "path": dotted, "msg": msg, "type": "reference"})

    def expect(i: int, path: tuple[str | int, ...], name: str, label: str | None) -> None:
        fact = facts.get(name)
        if fact is None:
            err(i, path, f"unknown entity {name!r}")
        elif label is not None and label not in fact.labels:
            err(i, path, f"{name!r} is a {'/'.join(fact.labels) or 'node'}, not a {label}")

    for i, obs in enumerate(observations):
        if obs.kind in MUST_EXIST:
            expect(i, ("entity",), obs.entity, MUST_EXIST[obs.kind])
        elif obs.entity in facts and CREATES[obs.kind] not in facts[obs.entity].labels:
            fact = facts[obs.entity]
            err(
                i,
                ("entity",),
                f"{obs.entity!r} is a {'/'.join(fact.labels)}, not a {CREATES[obs.kind]}",
            )
        location = (
            next(iter(_places(obs)), None)
            if not isinstance(obs, ObstacleObservation)
            else obs.attributes.location
        )
        if location is not None:
            expect(i, ("attributes", "location"), location, "Location")
        if isinstance(obs, ObjectPoseObservation) and obs.entity not in facts and location is None:
            err(i, ("attributes", "location"), f"{obs.entity!r} is new: say where it is (location)")
        if isinstance(obs, ObstacleObservation) and obs.attributes.between is not None:
            a, b = obs.attributes.between
            for j, end in enumerate((a, b)):
                expect(i, ("attributes", "between", j), end, "Location")
            if corridors is not None and (a, b) not in corridors and (b, a) not in corridors:
                err(i, ("attributes", "between"), f"there is no corridor between {a!r} and {b!r}")
        if (
            isinstance(obs, ObstacleObservation)
            and obs.attributes.cleared
            and obs.entity not in facts
        ):
            err(i, ("entity",), f"cannot clear {obs.entity!r}: no such obstacle")
        for j, rel in enumerate(obs.relations):
            expect(i, ("relations", j, "target"), rel.target, None)
    placed: dict[str, list[str]] = {k: list(v) for k, v in (holders or {}).items()}
    for i, path, entity, target in placement_changes(observations):
        if (cycle := placement_cycle(placed, entity, target)) is not None:
            err(i, path, f"placing {entity!r} there closes a cycle: {' -> '.join(cycle)}")
            continue
        placed[entity] = [target]  # a placement replaces the one before
    if errors:
        raise InvalidInput(
            f"{len(errors)} observation(s) refer to what is not there", errors=errors
        )


def is_critical(obs: Observation, facts: Mapping[str, EntityFacts], limits: Limits) -> bool:
    """Obstacles and people always; a threshold crossed: temperature, force, proximity."""
    if isinstance(obs, ObstacleObservation | HumanObservation):
        return True
    fact = facts.get(obs.entity)
    if isinstance(obs, TemperatureObservation):
        own = fact.max_temperature_c if fact is not None else None
        return obs.attributes.value_c >= (
            own if own is not None else limits.max_handling_temperature_c
        )
    if isinstance(obs, ForceObservation):
        limit: float | None = None
        if fact is not None:
            limit = fact.max_force_n if fact.max_force_n is not None else fact.max_grip_force_n
        limit = limit if limit is not None else limits.max_grip_force_n
        return limit is not None and obs.attributes.value_n > limit
    if isinstance(obs, ProximityObservation):
        return obs.attributes.distance_m < limits.min_obstacle_distance_m
    return False


def _set(props: dict[str, Any], **values: Any) -> dict[str, Any]:
    props.update({k: v for k, v in values.items() if v is not None})
    return props


def plan_writes(
    observations: Sequence[Observation],
    facts: Mapping[str, EntityFacts],
    critical: Sequence[bool],
    default_min_distance_m: float,
) -> WritePlan:
    """The write batch and change events of observations already checked."""
    upserts: list[dict[str, Any]] = []
    props_rows: list[dict[str, Any]] = []
    at_rows: dict[str, dict[str, Any]] = {}
    relation_rows: dict[tuple[str, ...], dict[str, Any]] = {}
    touched_locations: set[str] = set()
    obstacles_changed = False
    sensors: dict[str, float] = {}
    plan = WritePlan()

    def relate(entity: str, rel_type: str, target: str, remove: bool = False) -> None:
        exclusive = rel_type in PLACEMENT_RELATIONS
        key = (entity, "placement") if exclusive else (entity, rel_type, target)
        relation_rows.pop(key, None)  # keep the last change, in order
        relation_rows[key] = {
            "entity": entity,
            "type": rel_type,
            "target": target,
            "remove": remove,
            "exclusive": exclusive,
        }

    def place(entity: str, location: str) -> None:
        kind = facts[location].kind if location in facts else "room"
        relate(entity, "LOCATED_IN" if kind in (None, "room", "area") else "ON_TOP_OF", location)

    for obs, crit in zip(observations, critical, strict=True):
        stamp = obs.stamp
        sensors[obs.sensor_id] = max(stamp, sensors.get(obs.sensor_id, stamp))
        base = {"entity": obs.entity, "sensor_id": obs.sensor_id, "stamp": stamp}
        summary = ""
        props: dict[str, Any]
        targets: list[str]
        if isinstance(obs, ObjectPoseObservation):
            pose = obs.attributes
            props = _set(
                {}, x=pose.x, y=pose.y, z=pose.z, yaw_deg=pose.yaw_deg, orientation=pose.orientation
            )
            upserts.append(
                {**base, "label": "Object", "properties": {**props, "pose_stamp": stamp}}
            )
            if pose.location is not None:
                place(obs.entity, pose.location)
            summary = f"{obs.entity} at ({pose.x:.2f}, {pose.y:.2f})" + (
                f" in {pose.location}" if pose.location else ""
            )
        elif isinstance(obs, ObjectStateObservation):
            state = obs.attributes
            props = _set(
                {},
                state=state.state,
                orientation=state.orientation,
                fill_level=state.fill_level,
                contents=state.contents,
            )
            props_rows.append({"entity": obs.entity, "properties": {**props, "state_stamp": stamp}})
            summary = f"{obs.entity} " + ", ".join(f"{k}={v}" for k, v in props.items())
        elif isinstance(obs, TemperatureObservation):
            value = obs.attributes.value_c
            props_rows.append(
                {
                    "entity": obs.entity,
                    "properties": {"temperature_c": value, "temperature_stamp": stamp},
                }
            )
            summary = f"{obs.entity} is {value:.1f} °C" + (" (over its limit)" if crit else "")
        elif isinstance(obs, ForceObservation):
            value = obs.attributes.value_n
            props_rows.append(
                {"entity": obs.entity, "properties": {"force_n": value, "force_stamp": stamp}}
            )
            summary = f"force on {obs.entity} {value:.2f} N" + (" (over its limit)" if crit else "")
        elif isinstance(obs, ProximityObservation):
            prox = obs.attributes
            props = _set(
                {"proximity_m": prox.distance_m, "proximity_stamp": stamp}, proximity_to=prox.to
            )
            props_rows.append({"entity": obs.entity, "properties": props})
            to = f" to {prox.to}" if prox.to else ""
            summary = f"{obs.entity} is {prox.distance_m:.2f} m{to}" + (
                " (too close)" if crit else ""
            )
        elif isinstance(obs, RobotStateObservation):
            rstate = obs.attributes
            # only what the observation says: a null would delete the property
            props = {
                k: v
                for k in rstate.model_fields_set
                if k != "location" and (v := getattr(rstate, k)) is not None
            }
            props_rows.append({"entity": obs.entity, "properties": {**props, "state_stamp": stamp}})
            if rstate.location is not None:
                at_rows[obs.entity] = {"entity": obs.entity, "targets": [rstate.location]}
            summary = f"{obs.entity} " + ", ".join(f"{k}={v}" for k, v in sorted(props.items()))
        elif isinstance(obs, SensorStatusObservation):
            status = obs.attributes.status
            props_rows.append(
                {"entity": obs.entity, "properties": {"status": status, "status_stamp": stamp}}
            )
            summary = f"sensor {obs.entity} is {status}"
        elif isinstance(obs, ObstacleObservation):
            obst = obs.attributes
            obstacles_changed = True
            previous = facts.get(obs.entity)
            if previous is not None:
                touched_locations.update(previous.between or ())
                if previous.location:
                    touched_locations.add(previous.location)
            if obst.cleared:
                props = {"active": False, "cleared_stamp": stamp}
                targets = []
                summary = f"obstacle {obs.entity} cleared"
            else:
                props = _set(
                    {
                        "active": True,
                        "radius_m": obst.radius_m,
                        "dynamic": obst.dynamic,
                        "velocity_mps": obst.velocity_mps,
                        "between": obst.between,
                        "location": obst.location,
                        "observed_stamp": stamp,
                    },
                    x=obst.x,
                    y=obst.y,
                )
                # `SET n += {between: null}` removes a stale placement of the other kind
                props.setdefault("between", None)
                props.setdefault("location", None)
                targets = (
                    list(obst.between) if obst.between else [obst.location] if obst.location else []
                )
                where = (
                    f"between {obst.between[0]} and {obst.between[1]}"
                    if obst.between
                    else f"at {obst.location}"
                )
                summary = f"obstacle {obs.entity} {where} (radius {obst.radius_m:.2f} m)"
            touched_locations.update(targets)
            upserts.append({**base, "label": "Obstacle", "properties": props})
            at_rows[obs.entity] = {"entity": obs.entity, "targets": targets}
        elif isinstance(obs, HumanObservation):
            person = obs.attributes
            props = _set(
                {"present": not person.cleared, "moving": person.moving, "observed_stamp": stamp},
                x=person.x,
                y=person.y,
            )
            upserts.append({**base, "label": "Human", "properties": props})
            targets = [] if person.cleared or person.location is None else [person.location]
            at_rows[obs.entity] = {"entity": obs.entity, "targets": targets}
            summary = f"person {obs.entity} " + (
                "left" if person.cleared else f"in {person.location}"
            )
        for rel in obs.relations:
            relate(obs.entity, rel.type, rel.target, rel.remove)
        if obs.relations:
            changes = ", ".join(
                f"{'-' if r.remove else '+'}{r.type} {r.target}" for r in obs.relations
            )
            summary = f"{summary}; {changes}" if summary else f"{obs.entity} {changes}"
        plan.events.append(
            {
                "kind": obs.kind,
                "entity": obs.entity,
                "critical": crit,
                "stamp": stamp,
                "summary": summary,
            }
        )

    statements = plan.statements
    if upserts:
        statements.append(Statement("obs_upsert", {"rows": upserts}))
    if props_rows:
        statements.append(Statement("obs_set_properties", {"rows": props_rows}))
    if at_rows:
        statements.append(Statement("obs_set_at", {"rows": list(at_rows.values())}))
    if relation_rows:
        statements.append(Statement("obs_relations", {"rows": list(relation_rows.values())}))
    if obstacles_changed:
        derived = {
            "locations": sorted(touched_locations),
            "default_min_distance_m": default_min_distance_m,
        }
        statements.append(Statement("recompute_corridors", derived))
        statements.append(Statement("recompute_locations", derived))
    statements.append(
        Statement(
            "obs_touch_sensors",
            {"rows": [{"sensor_id": s, "stamp": t} for s, t in sensors.items()]},
        )
    )
    return plan
