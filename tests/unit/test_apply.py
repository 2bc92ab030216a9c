"""Observation ingest logic, pure: references, criticality, the write plan."""

from __future__ import annotations

from typing import Any

import pytest
from pydantic import TypeAdapter

from services.contracts.errors import InvalidInput
from services.domain.observations import Observation
from services.ekg.apply import EntityFacts, Limits, check_batch, is_critical, plan_writes

ADAPTER: TypeAdapter[list[Observation]] = TypeAdapter(list[Observation])
LIMITS = Limits(min_obstacle_distance_m=0.7, max_grip_force_n=37.5, max_handling_temperature_c=85.0)
FACTS = {
    "kitchen": EntityFacts("kitchen", ("Location",), kind="room"),
    "dining_room": EntityFacts("dining_room", ("Location",), kind="room"),
    "dining_table": EntityFacts("dining_table", ("Location",), kind="surface"),
    "mug": EntityFacts("mug", ("Object",), max_force_n=25.0, max_temperature_c=85.0),
    "kettle": EntityFacts("kettle", ("Object",), max_temperature_c=60.0),
    "robot_1": EntityFacts("robot_1", ("Robot",), max_grip_force_n=37.5),
    "chair_7": EntityFacts("chair_7", ("Obstacle",), between=("kitchen", "dining_room")),
}
CORRIDORS = {("kitchen", "dining_room"), ("dining_room", "kitchen")}


def batch(*items: tuple[str, str, dict[str, Any]], **extra: Any) -> list[Observation]:
    raw = [
        {
            "sensor_id": "/s",
            "seq": i,
            "stamp": 10.0 + i,
            "kind": kind,
            "entity": entity,
            "attributes": attrs,
            **extra,
        }
        for i, (kind, entity, attrs) in enumerate(items)
    ]
    return ADAPTER.validate_python(raw)


def paths_of(observations: list[Observation]) -> set[str]:
    with pytest.raises(InvalidInput) as info:
        check_batch(observations, FACTS, CORRIDORS)
    return {e["path"] for e in info.value.errors}


def test_unknown_entities_are_refused_by_path() -> None:
    obs = batch(
        ("temperature", "mug", {"value_c": 20.0}), ("temperature", "ghost", {"value_c": 1.0})
    )
    assert paths_of(obs) == {"observations[1].entity"}


def test_wrong_label_is_refused() -> None:
    assert paths_of(batch(("robot_state", "mug", {"x": 1.0}))) == {"observations[0].entity"}
    assert paths_of(batch(("obstacle", "mug", {"location": "kitchen", "radius_m": 0.2}))) == {
        "observations[0].entity"
    }


def test_new_object_must_say_where_it_is() -> None:
    assert paths_of(batch(("object_pose", "cup_9", {"x": 1.0, "y": 1.0}))) == {
        "observations[0].attributes.location"
    }
    check_batch(
        batch(("object_pose", "cup_9", {"x": 1.0, "y": 1.0, "location": "kitchen"})),
        FACTS,
        CORRIDORS,
    )


def test_obstacle_needs_a_real_corridor() -> None:
    obs = batch(("obstacle", "box", {"between": ["kitchen", "dining_table"], "radius_m": 0.2}))
    assert paths_of(obs) == {"observations[0].attributes.between"}


def test_criticality() -> None:
    crit = [
        is_critical(o, FACTS, LIMITS)
        for o in batch(
            ("obstacle", "chair_7", {"between": ["kitchen", "dining_room"], "radius_m": 0.4}),
            ("human", "person_9", {"location": "kitchen"}),
            ("temperature", "mug", {"value_c": 84.9}),
            ("temperature", "mug", {"value_c": 85.0}),
            ("temperature", "kettle", {"value_c": 61.0}),
            ("force", "mug", {"value_n": 25.0}),
            ("force", "mug", {"value_n": 25.1}),
            ("force", "robot_1", {"value_n": 38.0}),
            ("proximity", "robot_1", {"distance_m": 0.69}),
            ("proximity", "robot_1", {"distance_m": 0.7}),
            ("object_pose", "mug", {"x": 1.0, "y": 1.0}),
        )
    ]
    assert crit == [True, True, False, True, True, False, True, True, True, False, False]


def test_plan_keeps_the_last_placement_and_recomputes_old_and_new_corridors() -> None:
    obs = batch(
        ("object_pose", "mug", {"x": 1.0, "y": 1.0, "location": "kitchen"}),
        ("object_pose", "mug", {"x": 2.0, "y": 1.0, "location": "dining_table"}),
        ("obstacle", "chair_7", {"location": "kitchen", "radius_m": 0.3}),
    )
    plan = plan_writes(obs, FACTS, [False, False, True], 0.7)
    by_name = {s.query: s.params for s in plan.statements}
    (relation,) = by_name["obs_relations"]["rows"]
    assert relation == {
        "entity": "mug",
        "type": "ON_TOP_OF",
        "target": "dining_table",
        "remove": False,
        "exclusive": True,
    }
    assert by_name["recompute_corridors"]["locations"] == ["dining_room", "kitchen"]
    assert [e["critical"] for e in plan.events] == [False, False, True]
    assert by_name["obs_set_at"]["rows"] == [{"entity": "chair_7", "targets": ["kitchen"]}]
    assert by_name["obs_touch_sensors"]["rows"] == [{"sensor_id": "/s", "stamp": 12.0}]


def test_cleared_obstacle_is_deactivated_and_unplaced() -> None:
    plan = plan_writes(batch(("obstacle", "chair_7", {"cleared": True})), FACTS, [True], 0.7)
    by_name = {s.query: s.params for s in plan.statements}
    (row,) = by_name["obs_upsert"]["rows"]
    assert row["properties"]["active"] is False
    assert by_name["obs_set_at"]["rows"] == [{"entity": "chair_7", "targets": []}]
    assert "cleared" in plan.events[0]["summary"]


def relation(entity: str, rel_type: str, target: str, seq: int = 0) -> dict[str, Any]:
    return {
        "sensor_id": "/s",
        "seq": seq,
        "stamp": 10.0,
        "kind": "relation",
        "entity": entity,
        "relations": [{"type": rel_type, "target": target}],
    }


def test_placement_cycles_are_refused() -> None:
    """`mug INSIDE mug`, or a tray onto the mug that stands on it, leave them nowhere."""
    facts = {**FACTS, "tray": EntityFacts("tray", ("Object",))}
    holders = {"mug": ["tray"], "tray": ["dining_table"], "dining_table": ["dining_room"]}

    def refused(*raw: dict[str, Any]) -> list[str]:
        with pytest.raises(InvalidInput) as info:
            check_batch(ADAPTER.validate_python(list(raw)), facts, CORRIDORS, holders)
        return [f"{e['path']}: {e['msg']}" for e in info.value.errors]

    assert refused(relation("mug", "INSIDE", "mug")) == [
        "observations[0].relations[0].target: placing 'mug' there closes a cycle: mug -> mug"
    ]
    assert refused(relation("tray", "ON_TOP_OF", "mug")) == [
        "observations[0].relations[0].target: placing 'tray' there closes a cycle: "
        "tray -> mug -> tray"
    ]
    # within one batch: the mug leaves the tray first, so the tray may go on it...
    moves = [relation("mug", "ON_TOP_OF", "dining_table"), relation("tray", "ON_TOP_OF", "mug", 1)]
    check_batch(ADAPTER.validate_python(moves), facts, CORRIDORS, holders)
    # ...but not the other way round
    assert len(refused(*reversed(moves))) == 1
    # a room placed in an object inside it
    assert refused(relation("dining_room", "INSIDE", "mug"))[0].endswith(
        "dining_room -> mug -> tray -> dining_table -> dining_room"
    )


def test_a_robot_state_never_writes_nulls() -> None:
    """FalkorDB's `SET n += {a: null, b: null}` deletes the wrong properties (one null
    is safe): a robot_state read back from the queue with explicit nulls used to delete
    the robot's max_handling_temperature_c. Only what the observation says is written."""
    raw = {
        "sensor_id": "/s",
        "seq": 1,
        "stamp": 10.0,
        "kind": "robot_state",
        "entity": "robot_1",
        "attributes": {"x": 1.0, "y": 2.0, "z": None, "yaw_deg": None, "battery_pct": None},
    }
    (obs,) = ADAPTER.validate_python([raw])
    plan = plan_writes([obs], FACTS, [False], 0.7)
    for statement in plan.statements:
        for row in statement.params.get("rows", []):
            nulls = [k for k, v in (row.get("properties") or {}).items() if v is None]
            assert nulls == [], (statement.query, nulls)
