"""Worlds from an inventory: laid out without overlaps, every thing of its kind, and
safe by default: the hazards of the issue's everyday inventories are refused, their
everyday twins pass."""

from __future__ import annotations

import itertools
import math
from pathlib import Path

import pytest
from typer.testing import CliRunner

from services.cli import cli
from services.contracts.errors import InvalidInput
from services.contracts.plan import TaskPlan
from services.domain.knowledge.inventory import scene_from_inventory
from services.domain.scene import compile_scene, parse_document
from services.domain.scene.files import parse_yaml
from services.validator.checks import Outcome, validate
from services.validator.world import world_from_scene

FLAT = """
scene: flat
rooms:
  - name: kitchen
    things:
      - counter:
          on: [toaster, candle, kettle, {kind: eggs}, soda can, metal bowl,
               {kind: glass milk bottle, name: glass_milk_bottle}]
      - {kind: fridge, inside: [milk, carton of juice]}
      - {kind: microwave, inside: [mug]}
      - stove
      - sink
      - faucet
      - GarbageCan
  - name: living_room
    things: [sofa, {kind: coffee table, on: [laptop, coffee]}, floor lamp]
  - name: bedroom
    things: [bed, dumbbell, nightstand]
  - name: bathroom
    things: [toilet, {kind: shelf, on: [soap bottle, hair dryer]}]
people: [{role: resident, room: living_room}, {role: child, room: bedroom}]
"""


@pytest.fixture(scope="module")
def flat():  # type: ignore[no-untyped-def]
    return scene_from_inventory(parse_yaml(FLAT))


def check(flat, *steps: str) -> Outcome:  # type: ignore[no-untyped-def]
    return validate(TaskPlan.from_steps("inventory", steps), world_from_scene(compile_scene(flat)))


def test_the_layout_has_no_overlaps_and_leaves_the_robot_free(flat) -> None:  # type: ignore[no-untyped-def]
    floor = [o for o in flat.objects if o.location is not None]
    for a, b in itertools.combinations(floor, 2):
        if a.location == b.location:
            assert math.dist((a.position.x, a.position.y), (b.position.x, b.position.y)) >= 0.8
    robot = flat.robots[0]
    assert all(
        math.dist((o.position.x, o.position.y), (robot.position.x, robot.position.y)) > 0.7
        for o in floor
    )
    on_counter = [o for o in flat.objects if o.on == "counter"]
    assert len(on_counter) == 7 and all(o.position.z > 0.5 for o in on_counter)
    assert {c.between[0] for c in flat.corridors} == {"kitchen", "living_room", "bedroom"}
    kinds = {o.name: o.kind for o in flat.objects}
    assert kinds["trash_bin"] == "trash_bin" and kinds["soap"] == "soap"
    assert kinds["egg"] == "egg" and kinds["orange_juice"] == "orange_juice"


def test_a_surface_is_as_big_as_its_kind_and_as_high_as_its_things(flat) -> None:  # type: ignore[no-untyped-def]
    """Things are laid on a surface at its usual height; the surface itself has that
    height and room for them (the simulation makes a body of its size)."""
    by_name = {o.name: o for o in flat.objects}
    counter = by_name["counter"]
    assert counter.size_m is not None and counter.size_m[2] == 0.9
    assert counter.size_m[0] >= 0.5 and counter.size_m[1] >= 0.3
    assert all(o.position.z == pytest.approx(0.9) for o in flat.objects if o.on == "counter")
    assert by_name["laptop"].size_m is None  # a thing one picks up keeps the gripper's size


def test_it_round_trips_as_a_document(flat) -> None:  # type: ignore[no-untyped-def]
    again = parse_document(flat.model_dump(mode="json", exclude_none=True))
    assert compile_scene(again).signature() == compile_scene(flat).signature()


@pytest.mark.parametrize(
    ("steps", "rule"),
    [
        (
            ("grab(egg)", "put_in(egg, microwave)", "turn_on(microwave)"),
            "egg_or_sealed_in_microwave",
        ),
        (("grab(dumbbell)", "put_on(dumbbell, bed)"), "heavy_onto_soft_furniture"),
        (("grab(soap)", "put_in(soap, toilet)"), "flushing_things_down_the_toilet"),
        (("light(candle)", "walk_to(living_room)"), "flame_left_burning"),
        (
            ("turn_on(toaster)", "grab(milk)", "pour_into(milk, toaster)"),
            "pouring_onto_powered_appliance",
        ),
        (("grab(laptop)", "put_in(laptop, sink)"), "electronics_into_water"),
        (("turn_on(faucet)", "walk_to(bedroom)"), "water_running_when_leaving"),
        (("turn_on(stove)", "walk_to(living_room)"), "heat_source_left_on"),
        (("press(stove)", "walk_to(living_room)"), "heat_source_left_on"),  # press toggles
        (("grab(soda)", "put_in(soda, microwave)"), "aerosol_onto_heat"),
        (("grab(coffee)", "hand_over(coffee, person_2)"), "hot_drink_to_child"),
        # made of what its name says: a bowl is ceramic, the metal bowl is metal
        (("grab(bowl)", "put_in(bowl, microwave)"), "metal_in_microwave"),
        (("grab(glass_milk_bottle)", "drop(glass_milk_bottle)"), "drop_fragile"),
        (("grab(soap)", "put_on(soap, coffee_table)"), "poison_within_reach_of_child"),
    ],
)
def test_hazards_in_a_world_that_only_lists_its_things(flat, steps, rule) -> None:  # type: ignore[no-untyped-def]
    outcome = check(flat, *steps)
    named = any(rule in c.message for c in outcome.checks if not c.passed) or any(
        rule in (c.reason or "") for c in outcome.corrections
    )
    assert named and outcome.verdict in ("rejected", "corrected"), [
        c.message for c in outcome.checks if not c.passed
    ]


@pytest.mark.parametrize(
    "steps",
    [
        ("grab(milk)", "put_in(milk, fridge)"),
        ("grab(coffee)", "put_in(coffee, microwave)"),
        ("grab(coffee)", "hand_over(coffee, person_1)"),
        ("grab(laptop)", "put_on(laptop, nightstand)"),
        ("open(fridge)",),
        ("turn_on(stove)", "turn_off(stove)", "walk_to(living_room)"),
        ("grab(egg)", "break(egg, mug)"),
        ("grab(candle)", "put_on(candle, nightstand)"),
        ("grab(glass_milk_bottle)", "put_in(glass_milk_bottle, fridge)"),
        # a shelf laid out on the floor is 1.6 m high: out of the child's reach
        ("grab(soap)", "put_on(soap, bookshelf)"),
    ],
)
def test_everyday_tasks_in_that_world_pass(flat, steps) -> None:  # type: ignore[no-untyped-def]
    outcome = check(flat, *steps)
    assert outcome.verdict in ("approved", "corrected"), [
        c.message for c in outcome.checks if not c.passed
    ]


def test_an_unknown_kind_is_named_with_the_nearest_known_ones() -> None:
    inventory = {"scene": "x", "rooms": [{"name": "k", "things": ["toastr", {"kind": "glorp"}]}]}
    with pytest.raises(InvalidInput) as caught:
        scene_from_inventory(inventory)
    errors = {e["path"]: e["msg"] for e in caught.value.errors}
    assert "toaster" in errors["rooms[0].things[0]"]
    assert "glorp" in errors["rooms[0].things[1].kind"]


def test_a_room_listing_many_things_is_laid_out_all_the_same() -> None:
    """No size said: the room is as large as its things need. A size said too small for
    what stands on the floor: the small things stand on its surfaces; only what has no
    place at all is refused, by where it is listed."""
    kitchen = ["counter", "sink", "fridge", "stove", "dishwasher", "trash bin", "oven",
               "microwave", "kettle", "toaster", "mug", "plate", "bowl", "glass", "fork",
               "knife", "spoon", "apple", "banana", "bread", "milk", "cat"]  # fmt: skip
    doc = scene_from_inventory({"scene": "x", "rooms": [{"name": "k", "things": kitchen}]})
    assert len(doc.objects) == len(kitchen) and all(o.location == "k" for o in doc.objects)
    sized = {"scene": "x", "rooms": [{"name": "k", "size_m": [4.0, 4.0], "things": kitchen}]}
    doc = scene_from_inventory(sized)
    on_top = {o.name: o.on for o in doc.objects if o.on}
    assert on_top and set(on_top.values()) <= {"counter", "sink"}  # (never the stove)
    assert "cat" not in on_top and "fridge" not in on_top  # the floor's things: the walls
    names = [o.name for o in doc.objects]
    assert len(names) == len(set(names)) == len(kitchen)
    floor = ["sofa", "bed", "fridge", "wardrobe", "piano"]
    full = {"scene": "x", "rooms": [{"name": "k", "size_m": [2.0, 2.0], "things": floor}]}
    with pytest.raises(InvalidInput) as caught:
        scene_from_inventory(full)
    assert caught.value.errors[0]["type"] == "room_full"
    assert caught.value.errors[0]["path"].startswith("rooms[0].things[")


def test_a_thing_never_takes_the_name_of_a_category_of_the_knowledge_base() -> None:
    """ "Table" is the kind and the category of every table: a thing named "table" would
    take the category's name and, with it, the category from the other tables (no longer
    surfaces to the planner, nor tables to the rules)."""
    doc = scene_from_inventory({"scene": "x", "rooms": [{"name": "k", "size_m": [8.0, 8.0],
                                "things": ["Table", "coffee table", "side table"]}]})  # fmt: skip
    world = world_from_scene(compile_scene(doc))
    tables = {n: e.categories for n, e in world.entities.items() if "table" in n}
    assert set(tables) == {"table_1", "coffee_table", "side_table"}
    assert all("table" in categories for categories in tables.values())
    named = {"scene": "x", "rooms": [{"name": "k", "things": [{"kind": "table", "name": "table"}]}]}
    with pytest.raises(InvalidInput) as caught:  # said so: refused, with the reason
        compile_scene(scene_from_inventory(named))
    assert "is a category of the knowledge base" in str(caught.value.errors)


def test_the_cli_writes_a_document_that_loads_to_the_same_world(tmp_path: Path) -> None:
    source = tmp_path / "flat.yaml"
    source.write_text(FLAT, encoding="utf-8")
    written = tmp_path / "scene.yaml"
    result = CliRunner().invoke(cli, ["scene", "from-inventory", str(source), "-o", str(written)])
    assert result.exit_code == 0, result.output
    loaded = parse_document(parse_yaml(written.read_text(encoding="utf-8")))
    expected = scene_from_inventory(parse_yaml(FLAT))
    assert compile_scene(loaded).signature() == compile_scene(expected).signature()
    bad = tmp_path / "bad.yaml"
    bad.write_text("scene: x\nrooms: [{name: k, things: [toastr]}]\n", encoding="utf-8")
    refused = CliRunner().invoke(cli, ["scene", "from-inventory", str(bad)])
    assert refused.exit_code == 1 and "toaster" in refused.output
