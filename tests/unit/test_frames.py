"""The rules analysis of one-step instructions and the matching of free-text answers
(multi-step instructions: tests/unit/test_language.py)."""

from __future__ import annotations

import pytest

from services.planner.frames import match_option, noun_phrase, singular
from services.planner.language import analyse


@pytest.mark.parametrize(
    ("instruction", "expected"),
    [
        ("Get me a drink", {"task": "fetch", "object": "drink", "recipient": "me"}),
        ("Could you bring me the mug please?", {"task": "fetch", "object": "mug"}),
        (
            "Bring the coffee from the coffee machine to the dining table",
            {
                "task": "fetch",
                "object": "coffee",
                "source": "coffee machine",
                "destination": "dining table",
            },
        ),
        ("I'd like some water", {"task": "fetch", "object": "water"}),
        ("Clean up the room", {"task": "tidy", "category": "room"}),
        ("Tidy up the toys", {"task": "tidy", "category": "toys"}),
        ("tidy", {"task": "tidy"}),
        (
            "hand me the boiling kettle",
            {"task": "hand_over", "object": "kettle", "recipient": "me", "care": ["boiling"]},
        ),
        (
            "give the book to person_2",
            {"task": "hand_over", "object": "book", "recipient": "person_2"},
        ),
        (
            "put the fork in the microwave",
            {"task": "put", "object": "fork", "destination": "microwave", "placement": "in"},
        ),
        (
            "heat the soup in the microwave",
            {"task": "heat", "object": "soup", "destination": "microwave"},
        ),
        (
            "pour the water into the glass",
            {"task": "pour", "object": "water", "destination": "glass"},
        ),
        ("open the fridge", {"task": "open", "object": "fridge"}),
        ("shut the door", {"task": "close", "object": "door"}),
        ("switch the lamp on", {"task": "turn_on", "object": "lamp"}),
        ("turn off the stove", {"task": "turn_off", "object": "stove"}),
        ("levitate for me", {"task": "unknown"}),
        ("open something", {"task": "open", "object": None}),
        ("bring something", {"task": "fetch", "object": None}),
    ],
)
def test_analyse(instruction: str, expected: dict[str, object]) -> None:
    analysis = analyse(instruction)
    assert len(analysis.steps) == 1
    frame = analysis.steps[0].model_dump()
    assert {k: frame[k] for k in expected} == expected


def test_care_words_and_time_limits_are_kept() -> None:
    (frame,) = analyse("bring me the hot soup carefully within 2 minutes").steps
    assert frame.task == "fetch"
    assert {"hot", "carefully"} <= set(frame.care)
    assert frame.time_limit_s == 120.0
    assert analyse("open the fridge within 30 s").steps[0].time_limit_s == 30.0
    assert analyse("bring me the apple in 30 s").steps[0].time_limit_s == 30.0
    wait, opened = analyse("open the fridge in 30 s").steps  # a switch or a door: then
    assert (wait.task, wait.duration_s, opened.task) == ("wait", 30.0, "open")
    wait, off, tea = analyse("in ten minutes, turn off the oven and bring me the tea").steps
    assert (wait.duration_s, off.task, tea.task) == (600.0, "turn_off", "fetch")
    assert analyse("turn on the stove at 8 pm").beyond == "doing it at 8 pm (ask me then)"
    assert analyse("water the plants tomorrow").beyond is not None
    assert analyse("set the oven to 200").beyond is None


@pytest.mark.parametrize(
    ("answer", "options", "expected"),
    [
        ("coffee please", ["coffee", "milk", "water"], "coffee"),
        ("the dining table", ["coffee_table", "dining_table"], "dining_table"),
        ("2", ["coffee", "milk"], "milk"),
        ("toys", ["textile", "toy"], "toy"),
        ("Orange juice!", ["coffee", "orange_juice"], "orange_juice"),
        ("the juice", ["coffee", "orange_juice"], "orange_juice"),
        ("table", ["coffee_table", "dining_table"], None),  # two tables: ask again
        ("tea", ["coffee", "milk"], None),
        ("7", ["coffee", "milk"], None),
    ],
)
def test_match_option(answer: str, options: list[str], expected: str | None) -> None:
    assert match_option(answer, options) == expected


def test_noun_phrase_and_singular() -> None:
    assert noun_phrase("the boiling kettle") == "kettle"
    assert noun_phrase("just the mug") == "mug"
    assert noun_phrase("in a ceramic mug") == "ceramic mug"  # the place, said with "in"
    assert noun_phrase("on") == "on"
    assert noun_phrase("i'd like the hot coffee") == "coffee"
    assert noun_phrase("some of your") == "of your"
    assert noun_phrase("the") is None
    assert [singular(w) for w in ("toys", "boxes", "glass", "dishes", "books", "bus")] == [
        "toy",
        "box",
        "glass",
        "dish",
        "book",
        "bus",
    ]
