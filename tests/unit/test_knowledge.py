"""How words ground onto the EKG's things (categories, partial names, near misses)."""

from __future__ import annotations

from typing import Any

import pytest

from services.planner.knowledge import Knowledge


def row(name: str, labels: list[str], categories: list[str], **props: Any) -> dict[str, Any]:
    room = props.pop("room", "kitchen")
    placement = props.pop("placement", "ON_TOP_OF")
    return {
        "id": name,
        "labels": labels,
        "properties": props,
        "room": room,
        "categories": categories,
        "placement": placement,
        "holder": props.pop("holder", None),
    }


@pytest.fixture
def knowledge() -> Knowledge:
    return Knowledge.from_rows(
        [
            row("coffee", ["Object"], ["hot_drink", "drink"], weight_kg=0.3),
            row("water", ["Object"], ["drink"], weight_kg=0.5),
            row("mug", ["Object"], ["cup"], weight_kg=0.3),
            row("dining_table", ["Location"], [], kind="surface"),
            row("coffee_table", ["Location"], [], kind="surface", room="living_room"),
            row("kitchen", ["Location"], [], kind="room"),
            row("living_room", ["Location"], [], kind="room", room="living_room"),
            row("ball", ["Object"], ["toy"], weight_kg=0.2, placement="LOCATED_IN"),
            row("armchair", ["Object"], ["furniture"], weight_kg=8.0, placement="LOCATED_IN"),
            row(
                "toy_box",
                ["Object"],
                ["toy_storage"],
                tags=["container"],
                placement="LOCATED_IN",
                weight_kg=3.0,
            ),
            row("person_1", ["Human"], []),
        ]
    )


def test_exact_names_and_plurals(knowledge: Knowledge) -> None:
    assert knowledge.ground("mug", "object").name == "mug"
    assert knowledge.ground("dining table", "place").name == "dining_table"
    assert knowledge.ground("mugs", "object").how == "exact"


def test_a_category_lists_its_members(knowledge: Knowledge) -> None:
    drink = knowledge.ground("drink", "object")
    assert drink.name is None and drink.how == "category"
    assert drink.options == ("coffee", "water")
    hot = knowledge.ground("hot drink", "object")
    assert (hot.name, hot.how) == ("coffee", "category")


def test_partial_names_and_near_misses(knowledge: Knowledge) -> None:
    table = knowledge.ground("table", "surface")
    assert table.name is None and table.options == ("coffee_table", "dining_table")
    assert knowledge.ground("the box", "container").name == "toy_box"
    typo = knowledge.ground("cofee", "object")  # a misspelling of one name: read as it
    assert (typo.name, typo.how) == ("coffee", "spelling")
    assert knowledge.ground("unicorn", "object").options == ()


def test_a_word_of_a_name_is_asked_about_never_picked(knowledge: Knowledge) -> None:
    # "dining" names no thing by its kind, only a word of a name: a question, even with
    # one candidate
    dining = knowledge.ground("dining", "surface")
    assert dining.name is None and dining.how == "partial" and dining.options == ("dining_table",)
    # "toy" is a kind (the toys), and a toy box is none: asked about, the box only offered
    toy = knowledge.ground("toy", "container")
    assert toy.name is None and toy.how == "unknown" and toy.options == ("toy_box",)


def test_kinds_keep_grounding_honest(knowledge: Knowledge) -> None:
    assert knowledge.ground("person_1", "object").name is None
    assert knowledge.ground("person_1", "human").name == "person_1"
    assert knowledge.ground("kitchen", "room").name == "kitchen"
    assert knowledge.of_kind("surface") == ["coffee_table", "dining_table"]


def test_what_tidying_picks_up_and_where_it_goes(knowledge: Knowledge) -> None:
    assert knowledge.loose() == ["ball"]  # not the armchair, not the toy box itself
    assert knowledge.tidy_categories() == ["toy"]
    assert knowledge.storage_for("toy") == ["toy_box"]
    assert knowledge.surfaces_near("living_room")[0] == "coffee_table"


def test_a_word_of_another_sort_of_thing_is_no_candidate() -> None:
    kitchen = Knowledge.from_rows(
        [
            row("bread_knife", ["Object"], ["cutlery", "blade"], kind="knife"),
            row("plate", ["Object"], ["dishware", "tableware"], kind="plate", material="ceramic"),
            row("ceramic_bowl", ["Object"], ["dishware"], kind="bowl", material="ceramic"),
            row("almond_milk_chocolate_tablet", ["Object"], ["snack", "food"], kind="chocolate"),
        ]
    )
    # a bread knife is no bread, a chocolate tablet no almond milk: there is none here
    # (near spellings come back as `unknown`: the ERCP says there is none and offers its sort)
    assert kitchen.ground("bread", "object").how == "unknown"
    assert kitchen.ground("almond milk", "object").how == "unknown"
    # the one plate, described: taken; said of another material: asked about
    assert kitchen.ground("the ceramic dinner plate", "object").name == "plate"
    glass = kitchen.ground("the glass plate", "object")
    assert glass.name is None and glass.options == ("plate",)
