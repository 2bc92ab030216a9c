"""No wire model takes a non-finite number, anywhere: NaN compares false with every
limit ("grip nan N ... within 25.0 N" was approved once). Property tests put NaN or an
infinity at every number of valid request bodies, and into their free-form maps."""

from __future__ import annotations

import copy
import json
import math
from collections.abc import Iterator
from typing import Any

import pytest
from hypothesis import given
from hypothesis import strategies as st
from pydantic import BaseModel, ValidationError

import services.contracts.bridge
import services.contracts.ekg
import services.contracts.plan
import services.contracts.planner
import services.contracts.validator
import services.domain.observations
import services.domain.scene
from services.contracts.bridge import ExecutionRequest, ObstacleRequest, ReplayRequest
from services.contracts.ekg import ExecutionTrace, ObservationBatch, QueryBatch, QueryRequest
from services.contracts.plan import TaskPlan
from services.contracts.validator import RouteRequest, ValidateRequest
from services.contracts.wire import WireModel
from services.domain.scene import SceneDocument, seed_document

PLAN = {
    "plan_id": "p",
    "actions": [
        {
            "id": "g",
            "primitive": "grab",
            "args": ["mug"],
            "parameters": {"force_n": 5.0, "approach": {"height_m": 0.1, "offsets": [0.0, 1]}},
            "safety": {"max_force_n": 10.0},
        }
    ],
    "spatial_relationships": {"distance_m": 2.5},
    "estimated_metrics": {"total_distance_m": 3.0, "estimated_time_s": 20.0},
    "time_limit_s": 60.0,
}


def _observation(kind: str, **attributes: Any) -> dict[str, Any]:
    return {
        "sensor_id": "/s",
        "seq": 1,
        "stamp": 1.0,
        "kind": kind,
        "entity": "mug",
        "attributes": attributes,
    }


EXAMPLES: list[tuple[type[BaseModel], dict[str, Any]]] = [
    (ValidateRequest, {"plan": PLAN}),
    (ExecutionRequest, {"plan": PLAN, "time_scale": 1.0}),
    (
        ObservationBatch,
        {
            "observations": [
                _observation("object_pose", x=1.0, y=2.0, z=0.5, yaw_deg=90.0),
                _observation("object_state", fill_level=0.5),
                _observation("obstacle", location="kitchen", radius_m=0.3, x=1.0, y=2.0),
                _observation("human", location="kitchen", x=1.0, y=1.0),
                _observation("temperature", value_c=60.0),
                _observation("force", value_n=3.0),
                _observation("proximity", distance_m=0.5),
                _observation("robot_state", x=0.0, y=0.0, velocity_mps=0.2, battery_pct=80.0),
            ]
        },
    ),
    (QueryRequest, {"params": {"names": ["mug"], "limit": 2.5, "nested": {"x": [1.0]}}}),
    (QueryBatch, {"queries": [{"name": "robots", "params": {"x": 1.5}}]}),
    (RouteRequest, {"start": "a", "stops": ["b"], "weights": {"distance": 1.0, "safety": 2.0}}),
    (ObstacleRequest, {"position": [1.0, 2.0], "radius_m": 0.3}),
    (ReplayRequest, {"bag": "/b.bag", "rate": 1.0}),
    (
        ExecutionTrace,
        {
            "execution_id": "e",
            "plan_id": "p",
            "robot": "robot_1",
            "outcome": "succeeded",
            "started_at": 1.0,
            "ended_at": 2.0,
            "metrics": {"distance_m": 3.0},
        },
    ),
    (SceneDocument, seed_document("home").model_dump(mode="json", exclude_none=True)),
]

BAD = st.sampled_from([math.nan, math.inf, -math.inf])


def number_paths(value: Any, path: tuple[Any, ...] = ()) -> Iterator[tuple[Any, ...]]:
    """Every path to a number (not a bool) in a JSON document."""
    if isinstance(value, dict):
        for key, item in value.items():
            yield from number_paths(item, (*path, key))
    elif isinstance(value, list):
        for i, item in enumerate(value):
            yield from number_paths(item, (*path, i))
    elif isinstance(value, int | float) and not isinstance(value, bool):
        yield path


def put(document: Any, path: tuple[Any, ...], value: Any) -> Any:
    out = copy.deepcopy(document)
    target = out
    for key in path[:-1]:
        target = target[key]
    target[path[-1]] = value
    return out


CASES = [(model, example, path) for model, example in EXAMPLES for path in number_paths(example)]


def test_the_examples_are_valid_and_have_numbers() -> None:
    for model, example in EXAMPLES:
        model.model_validate(example)
        assert list(number_paths(example)), model.__name__
    assert len(CASES) > 100


@given(case=st.sampled_from(CASES), bad=BAD)
def test_no_wire_model_takes_a_non_finite_number(
    case: tuple[type[BaseModel], dict[str, Any], tuple[Any, ...]], bad: float
) -> None:
    model, example, path = case
    broken = put(example, path, bad)
    with pytest.raises(ValidationError):
        model.model_validate(broken)
    # and in JSON, as Python's encoder writes it (`NaN`, `Infinity`)
    with pytest.raises(ValidationError):
        model.model_validate_json(json.dumps(broken))


@given(bad=BAD, key=st.sampled_from(["parameters", "safety"]), depth=st.integers(0, 4))
def test_free_form_plan_maps_take_no_non_finite_number(bad: float, key: str, depth: int) -> None:
    value: Any = bad
    for _ in range(depth):
        value = {"inner": [value]}
    plan = copy.deepcopy(PLAN)
    plan["actions"][0][key]["extra"] = value
    with pytest.raises(ValidationError, match="finite"):
        TaskPlan.model_validate(plan)


def test_every_free_form_field_is_checked() -> None:
    """A field typed `Any` (or a map of them) in a request model must be a `FreeMap`,
    whose validator refuses non-finite numbers: no new field can slip past."""
    modules = (
        services.contracts.bridge,
        services.contracts.planner,
        services.contracts.ekg,
        services.domain.observations,
        services.contracts.validator,
        services.domain.scene,
    )
    models = {
        obj
        for module in modules
        for obj in vars(module).values()
        if isinstance(obj, type) and issubclass(obj, WireModel)
    }
    models |= {
        TaskPlan,
        *(m for m in vars(services.contracts.plan).values() if isinstance(m, type)),
    }
    unchecked = []
    for model in models:
        if not (isinstance(model, type) and issubclass(model, WireModel)):
            continue
        assert model.model_config.get("allow_inf_nan") is False, model.__name__
        for name, info in model.model_fields.items():
            checked = "_free_map" in repr(info.annotation) + repr(info.metadata)
            if "Any" in repr(info.annotation) and not checked:
                unchecked.append(f"{model.__name__}.{name}: {info.annotation}")
    assert unchecked == []
