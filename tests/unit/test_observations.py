"""Observation wire models: strict, closed, typed per kind."""

from __future__ import annotations

from typing import Any

import pytest
from pydantic import TypeAdapter, ValidationError

from services.contracts.ekg import ObservationBatch
from services.domain.observations import OBSERVATION_KINDS, Observation

ADAPTER: TypeAdapter[Observation] = TypeAdapter(Observation)


def obs(kind: str, attributes: dict[str, Any], **extra: Any) -> dict[str, Any]:
    return {
        "sensor_id": "/s",
        "seq": 1,
        "stamp": 1.0,
        "kind": kind,
        "entity": "e1",
        "attributes": attributes,
        **extra,
    }


def locs(payload: Any) -> list[tuple[Any, ...]]:
    with pytest.raises(ValidationError) as info:
        ADAPTER.validate_python(payload)
    return [e["loc"] for e in info.value.errors()]


def test_every_kind_has_a_model() -> None:
    examples = {
        "object_pose": {"x": 1.0, "y": 2.0},
        "object_state": {"state": "open"},
        "obstacle": {"between": ["a", "b"], "radius_m": 0.4},
        "human": {"location": "hallway"},
        "temperature": {"value_c": 80.0},
        "force": {"value_n": 12.0},
        "proximity": {"distance_m": 0.5},
        "robot_state": {"x": 0.0, "velocity_mps": 0.2},
        "sensor_status": {"status": "failed"},
        "relation": {},
    }
    assert set(examples) == set(OBSERVATION_KINDS)
    for kind, attributes in examples.items():
        extra = {"relations": [{"type": "NEXT_TO", "target": "x"}]} if kind == "relation" else {}
        assert ADAPTER.validate_python(obs(kind, attributes, **extra)).kind == kind


def test_false_is_not_a_number() -> None:
    assert locs(obs("obstacle", {"between": ["a", "b"], "radius_m": False})) == [
        ("obstacle", "attributes", "radius_m")
    ]


def test_string_is_not_a_number_and_int_seq_is_required() -> None:
    assert ("temperature", "attributes", "value_c") in locs(obs("temperature", {"value_c": "80"}))
    assert ("temperature", "seq") in locs({**obs("temperature", {"value_c": 80.0}), "seq": "1"})


def test_unknown_fields_and_kinds_are_refused() -> None:
    assert locs(obs("force", {"value_n": 1.0, "extra": 1})) == [("force", "attributes", "extra")]
    assert locs(obs("teleport", {})) == [()]


def test_obstacle_needs_a_place_and_radius_unless_cleared() -> None:
    assert locs(obs("obstacle", {"radius_m": 0.4}))
    assert locs(obs("obstacle", {"between": ["a", "b"], "location": "c", "radius_m": 0.4}))
    assert locs(obs("obstacle", {"location": "c"}))
    ADAPTER.validate_python(obs("obstacle", {"cleared": True}))


def test_placement_can_be_replaced_not_removed() -> None:
    bad = obs("relation", {}, relations=[{"type": "ON_TOP_OF", "target": "t", "remove": True}])
    assert locs(bad)
    ok = obs("relation", {}, relations=[{"type": "NEXT_TO", "target": "t", "remove": True}])
    ADAPTER.validate_python(ok)


def test_relation_types_are_whitelisted() -> None:
    bad = obs("relation", {}, relations=[{"type": "DETACH DELETE", "target": "t"}])
    assert ("relation", "relations", 0, "type") in locs(bad)


def test_names_are_checked() -> None:
    assert ("force", "entity") in locs({**obs("force", {"value_n": 1.0}), "entity": "a b'}"})


def test_batch_bounds() -> None:
    with pytest.raises(ValidationError):
        ObservationBatch.model_validate({"observations": []})
    with pytest.raises(ValidationError):
        ObservationBatch.model_validate({"observations": [obs("force", {"value_n": 1.0})] * 10_001})
