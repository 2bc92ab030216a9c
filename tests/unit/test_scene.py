"""Scene documents: the seed worlds, validation with paths, and the graph round trip."""

from __future__ import annotations

import copy
from typing import Any

import jsonschema
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from services.apispec import SCHEMAS, _schema
from services.contracts.errors import InvalidInput
from services.domain.scene import (
    NODE_LABELS,
    RELATION_TYPES,
    SCENES_DIR,
    SceneDocument,
    compile_scene,
    decompile_scene,
    parse_document,
    parse_scene_yaml,
    seed_document,
    seed_scene_names,
)


def roundtrip(doc: SceneDocument) -> SceneDocument:
    compiled = compile_scene(doc)
    return decompile_scene(
        compiled.name,
        compiled.description,
        [(n.name, [n.label], {"name": n.name, **n.properties}) for n in compiled.nodes],
        [(e.type, e.source, e.target, e.properties) for e in compiled.edges],
    )


def raw_home() -> dict[str, Any]:
    return parse_scene_yaml((SCENES_DIR / "home.yaml").read_text())  # type: ignore[no-any-return]


def test_seed_scenes_are_home_hospital_office() -> None:
    assert seed_scene_names() == ["home", "hospital", "office"]


@pytest.mark.parametrize("name", ["home", "hospital", "office"])
def test_seed_scene_valid_and_round_trips(name: str) -> None:
    doc = seed_document(name)
    again = roundtrip(doc)
    assert compile_scene(again).signature() == compile_scene(doc).signature()
    assert roundtrip(again) == again


@pytest.mark.parametrize("name", ["home", "hospital", "office"])
def test_seed_scene_matches_published_json_schema(name: str) -> None:
    schema = _schema(SCHEMAS["scene"], "scene")
    jsonschema.validate(parse_scene_yaml((SCENES_DIR / f"{name}.yaml").read_text()), schema)


def test_home_is_rich_enough_for_the_paper() -> None:
    doc = seed_document("home")
    rooms = {loc.name for loc in doc.locations if loc.kind == "room"}
    assert {"kitchen", "dining_room", "living_room", "hallway", "bedroom", "bathroom"} <= rooms
    assert len(doc.objects) >= 40
    names = {o.name for o in doc.objects} | {loc.name for loc in doc.locations}
    required = {
        "coffee",
        "coffee_machine",
        "dining_table",
        "glass_cup",
        "mug",
        "serving_tray",
        "kitchen_counter",
        "fridge",
        "microwave",
        "knife",
        "laptop",
        "toy_box",
    }
    assert required <= names
    mug = next(o for o in doc.objects if o.name == "mug")
    assert (mug.material, mug.fragility, mug.orientation, mug.state) == (
        "ceramic",
        0.7,
        "upright",
        "empty",
    )
    glass = next(o for o in doc.objects if o.name == "glass_cup")
    assert glass.fragility == 0.95
    robot = doc.robots[0]
    assert (robot.max_grip_force_n, robot.max_velocity_mps, robot.min_obstacle_distance_m) == (
        37.5,
        0.8,
        0.7,
    )
    # the shared hazard rules come from the knowledge base, folded in at load
    hazards = [n for n in compile_scene(doc).nodes if n.label == "Hazard"]
    assert len(hazards) >= 80
    assert any(o.is_a and "toy" in _ancestors(doc, o.is_a[0]) for o in doc.objects)
    assert "drink" in _ancestors(doc, "hot_drink")


def _ancestors(doc: SceneDocument, category: str) -> set[str]:
    parents = {c.name: c.is_a for c in doc.categories}
    seen, stack = {category}, [category]
    while stack:
        for parent in parents.get(stack.pop(), []):
            if parent not in seen:
                seen.add(parent)
                stack.append(parent)
    return seen


def test_corridors_are_compiled_both_ways() -> None:
    compiled = compile_scene(seed_document("home"))
    pairs = {(e.source, e.target) for e in compiled.edges if e.type == "CONNECTED_TO"}
    assert all((b, a) in pairs for a, b in pairs)
    assert ("kitchen", "dining_room") in pairs


def test_compiled_labels_and_types_are_in_the_whitelists() -> None:
    for name in seed_scene_names():
        compiled = compile_scene(seed_document(name))
        assert {n.label for n in compiled.nodes} <= NODE_LABELS
        assert {e.type for e in compiled.edges} <= RELATION_TYPES


def test_yaml_on_and_off_stay_strings() -> None:
    data = parse_scene_yaml("on: table\nstate: off\nflag: true\n")
    assert data == {"on": "table", "state": "off", "flag": True}


def test_invalid_yaml_is_invalid_input() -> None:
    with pytest.raises(InvalidInput, match="not valid YAML"):
        parse_scene_yaml("a: [b\n")


def errors_of(raw: dict[str, Any]) -> list[dict[str, Any]]:
    with pytest.raises(InvalidInput) as info:
        parse_document(raw)
    return info.value.errors


def test_unknown_reference_is_located_by_path() -> None:
    raw = raw_home()
    mug = next(o for o in raw["objects"] if o["name"] == "mug")
    mug["on"] = "no_such_table"
    paths = {e["path"] for e in errors_of(raw)}
    index = raw["objects"].index(mug)
    assert paths == {f"document.objects[{index}].on"}


def test_duplicate_names_are_refused() -> None:
    raw = raw_home()
    raw["categories"].append({"name": "mug"})
    (error,) = errors_of(raw)
    assert "duplicate name 'mug'" in error["msg"]


def test_taxonomy_cycle_is_refused() -> None:
    raw = raw_home()
    drink = next(c for c in raw["categories"] if c["name"] == "drink")
    drink["is_a"] = ["hot_drink"]
    assert any("cycle" in e["msg"] for e in errors_of(raw))


def test_placement_cycles_are_refused_in_documents() -> None:
    raw = raw_home()
    objects = {o["name"]: o for o in raw["objects"]}
    mug, tray = objects["mug"], objects["serving_tray"]
    for key in ("on", "inside", "location"):
        mug.pop(key, None)
        tray.pop(key, None)
    mug["inside"] = "mug"
    tray["on"] = "mug"
    kitchen = next(loc for loc in raw["locations"] if loc["name"] == "kitchen")
    kitchen["room"] = "kitchen"
    messages = {e["path"]: e["msg"] for e in errors_of(raw)}
    mug_at = raw["objects"].index(mug)
    kitchen_at = raw["locations"].index(kitchen)
    assert messages[f"document.objects[{mug_at}].inside"].endswith(": mug -> mug")
    assert "kitchen -> kitchen" in messages[f"document.locations[{kitchen_at}].room"]
    mug["inside"] = None
    mug["on"] = "serving_tray"  # and the tray on the mug: a cycle of two
    messages = {e["path"]: e["msg"] for e in errors_of(raw)}
    assert messages[f"document.objects[{mug_at}].on"].endswith("mug -> serving_tray -> mug")


def test_object_needs_exactly_one_placement() -> None:
    raw = raw_home()
    mug = next(o for o in raw["objects"] if o["name"] == "mug")
    mug["location"] = "dining_room"
    (error,) = errors_of(raw)
    assert "exactly one of location, on, inside" in error["msg"]


def test_strict_types_no_coercion() -> None:
    raw = raw_home()
    raw["objects"][0]["weight_kg"] = False  # a bool is not a number
    raw["objects"][1]["fragility"] = "0.3"  # nor is a string
    paths = {e["path"] for e in errors_of(raw)}
    assert paths == {"document.objects[0].weight_kg", "document.objects[1].fragility"}


def test_unknown_fields_are_refused() -> None:
    raw = raw_home()
    raw["objects"][0]["colour"] = "red"
    (error,) = errors_of(raw)
    assert error["path"] == "document.objects[0].colour"


def test_obstacle_must_sit_in_an_existing_corridor() -> None:
    raw = raw_home()
    raw["obstacles"] = [{"name": "box", "between": ["kitchen", "bedroom"], "radius_m": 0.3}]
    (error,) = errors_of(raw)
    assert error["path"] == "document.obstacles[0].between"


@settings(max_examples=40, deadline=None)
@given(
    data=st.lists(
        st.tuples(
            st.sampled_from(["kitchen", "dining_room", "living_room", "hallway"]),
            st.floats(min_value=0.0, max_value=1.0, allow_nan=False),
            st.floats(min_value=0.01, max_value=50.0, allow_nan=False),
            st.sampled_from([None, "upright", "flat"]),
        ),
        min_size=0,
        max_size=12,
    )
)
def test_any_valid_document_round_trips(data: list[tuple[str, float, float, str | None]]) -> None:
    raw = copy.deepcopy(_BASE)
    for i, (room, fragility, weight, orientation) in enumerate(data):
        obj: dict[str, Any] = {
            "name": f"thing_{i}",
            "location": room,
            "fragility": fragility,
            "weight_kg": weight,
        }
        if orientation:
            obj["orientation"] = orientation
        raw["objects"].append(obj)
    doc = parse_document(raw)
    assert compile_scene(roundtrip(doc)).signature() == compile_scene(doc).signature()


_BASE: dict[str, Any] = {
    k: v for k, v in raw_home().items() if k in ("scene", "locations", "corridors")
}
_BASE["objects"] = []
