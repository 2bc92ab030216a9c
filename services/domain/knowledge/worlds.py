"""Small worlds from a list of things: what the rule examples (and tests) run in.

`example_world(things, people)` lays out a kitchen, a living room and a hallway with
the home robot, its sensors and limits (`inventory.home_robot`), puts each thing
by kind name on the kitchen counter (a large one on the floor), and the people in the
kitchen. A thing is written `kind`, or `kind[key=value, ...]` with `state`, `states`
(`on+closed`), `temperature_c`, `orientation`, `z`, `kind`, `inside` or `on` another
thing; people by role (`adult` is a resident).
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from typing import Any

from services.contracts.errors import InvalidInput
from services.domain.knowledge.base import knowledge
from services.domain.knowledge.inventory import home_robot
from services.domain.scene.document import SceneDocument

_THING = re.compile(r"^([a-z0-9_]+)(?:\[(.*)\])?$")
_NUMBERS = ("temperature_c", "x", "y", "z", "weight_kg", "fragility", "fill_level")
FLOOR_KG = 10.0  # things at least this heavy stand on the floor


def parse_thing(text: str) -> tuple[str, dict[str, str]]:
    match = _THING.match(text.strip())
    if match is None:
        raise InvalidInput(f"{text!r} is not 'kind' or 'kind[key=value, ...]'")
    props: dict[str, str] = {}
    for pair in filter(None, (p.strip() for p in (match.group(2) or "").split(","))):
        key, _, value = pair.partition("=")
        props[key.strip()] = value.strip()
    return match.group(1), props


def example_world(
    things: Sequence[str], people: Sequence[str] = (), name: str = "example"
) -> SceneDocument:
    kb = knowledge()
    objects: list[dict[str, Any]] = []
    for i, text in enumerate(things):
        thing, given = parse_thing(text)
        kind = kb.kinds.get(given.get("kind", thing)) or kb.kind(given.get("kind", thing))
        if kind is None:
            raise InvalidInput(f"{thing!r} is no kind of the knowledge base")
        spec: dict[str, Any] = {"name": thing, "kind": kind.name}
        for key, value in given.items():
            if key in _NUMBERS:
                spec[key] = float(value)
            elif key == "states":
                spec["states"] = value.split("+")
            elif key != "kind":
                spec[key] = value
        z = spec.pop("z", None)
        given_x = spec.pop("x", None)  # ("curtain[x=2.5]": at the far end of the counter)
        given_y = spec.pop("y", None)
        heavy = kind.properties.get("weight_kg", [0.0, 0.0])[0] >= FLOOR_KG
        x = -1.5 + 0.35 * i if given_x is None else given_x
        if "inside" not in spec and "on" not in spec:
            if heavy or z is not None:
                spec["location"] = "kitchen"
            else:
                spec["on"] = "counter_top"
        height = z if z is not None else (0.0 if heavy else 0.92)
        y = given_y if given_y is not None else (-1.8 if heavy else -2.0)
        spec["position"] = {"x": x, "y": y, "z": height}
        objects.append(spec)
    humans = [
        {
            "name": f"person_{i + 1}",
            "role": "resident" if role == "adult" else role,
            "location": "kitchen",
            "position": {"x": 1.8, "y": 1.0 + 0.8 * i},
        }
        for i, role in enumerate(people)
    ]
    raw = {
        "scene": name,
        "locations": [
            {"name": "kitchen", "kind": "room", "position": {"x": 0.0, "y": 0.0},
             "size_m": [5.0, 5.0, 2.5], "floor_type": "tile"},
            {"name": "living_room", "kind": "room", "position": {"x": 7.0, "y": 0.0},
             "size_m": [5.0, 5.0, 2.5], "floor_type": "wood"},
            {"name": "hallway", "kind": "room", "position": {"x": 3.5, "y": 4.0},
             "size_m": [6.0, 1.5, 2.5], "floor_type": "wood"},
            {"name": "counter_top", "kind": "surface", "room": "kitchen",
             "position": {"x": 0.0, "y": -2.0, "z": 0.9}, "size_m": [4.0, 0.6, 0.9]},
        ],
        "corridors": [
            {"between": ["kitchen", "living_room"], "distance_m": 7.0, "clearance_m": 1.2},
            {"between": ["kitchen", "hallway"], "distance_m": 4.5, "clearance_m": 1.0},
            {"between": ["living_room", "hallway"], "distance_m": 4.5, "clearance_m": 1.0},
        ],
        "objects": objects,
        "humans": humans,
        **home_robot("kitchen", (-1.5, 1.5)),
    }  # fmt: skip
    return SceneDocument.model_validate(raw)
