"""Worlds from an inventory: rooms, and in each the furniture and what is on or in
it, by kind name, with states; no geometry (schema `api/schemas/inventory.schema.json`).

    scene: my_flat
    rooms:
      - name: kitchen
        things:
          - counter:                      # a kind; its name is `counter`
              on: [toaster, {kind: candle, state: lit}, kettle]
          - {kind: fridge, inside: [milk, eggs]}
          - {kind: stove, state: on}
      - name: living_room
        things: [sofa, {kind: coffee_table, on: [laptop]}]
    people: [{role: child, room: living_room}]

`scene_from_inventory` lays it out: rooms side by side along a corridor chain (a
doorway between neighbours), the things of a room along its walls with the middle
left free for the robot (a room given no size is as large as its things need; in one
given a size too small, the small things stand on its tables and counters), what is
on a thing at its height; every object of its kind's
properties (the knowledge base fills them when the scene loads), the home robot with
its sensors and limits in the first room (or `robot.room`). A thing is named by its
kind (`mug`, `mug_2`), or by its own word where its kind is listed by several ("Marker"
and "Pen": `marker`, `pen`). An unknown kind is an `InvalidInput` naming where it is and
the nearest known kinds, never a generic object.
"""

from __future__ import annotations

import math
from collections import Counter
from typing import Annotated, Any

from pydantic import Field, model_validator

from services.contracts.errors import InvalidInput
from services.contracts.wire import Name, WireModel, format_loc
from services.domain.knowledge.base import Kind, KnowledgeBase, knowledge, name_key
from services.domain.knowledge.enrich import named_material
from services.domain.scene.document import SceneDocument, Text, Word
from services.domain.scene.files import seed_document

ROOM_M = 5.0  # the side of a room without a size (larger, if its things need it)
ROOM_MAX_M = 30.0  # the largest a room without a size is made (as a given size_m)
DOOR_GAP_M = 1.0  # between neighbouring rooms
WALL_MARGIN_M = 0.6  # things stand this far inside the walls
FREE_MIDDLE_M = 1.2  # nothing stands this close to a room's middle (where the robot is)
SLOT_M = 0.9  # things along a wall, this far apart
FOOTPRINT_M = (0.8, 0.5)  # the most a surface takes of its place along a wall
SURFACE_HEIGHT_M = {"coffee_table": 0.45, "nightstand": 0.55, "counter": 0.9, "desk": 0.75,
                    "table": 0.75}  # fmt: skip
"""The usual height of a surface of a kind, most specific first."""


class InventoryThing(WireModel):
    """One thing: its kind (a name people use: "trash can", "mugs", "GarbageCan"), an
    optional name of its own, its states, what stands on it and what is inside it."""

    kind: Annotated[str, Field(min_length=1, max_length=64)]
    name: Name | None = None
    state: Word | None = None
    states: list[Word] = Field(default_factory=list)
    temperature_c: Annotated[float, Field(allow_inf_nan=False)] | None = None
    on: list[InventoryThing | str] = Field(default_factory=list, description="what stands on it")
    inside: list[InventoryThing | str] = Field(default_factory=list, description="what is in it")

    @model_validator(mode="before")
    @classmethod
    def _short_forms(cls, data: Any) -> Any:
        # `{counter: {on: [...]}}`: the kind as the only key
        if isinstance(data, dict) and "kind" not in data and len(data) == 1:
            ((kind, rest),) = data.items()
            return {"kind": kind, **(rest or {})}
        return data


class InventoryRoom(WireModel):
    name: Name
    floor_type: Word | None = None
    size_m: Annotated[list[Annotated[float, Field(gt=1.5, le=30.0)]], Field(
        min_length=2, max_length=2)] | None = None  # fmt: skip
    things: list[InventoryThing | str] = Field(default_factory=list)


class InventoryPerson(WireModel):
    name: Name | None = None
    role: Word = "resident"
    room: Name


class InventoryRobot(WireModel):
    room: Name | None = Field(None, description="where it starts (default: the first room)")


class Inventory(WireModel):
    """A world as a list: rooms and what is in them."""

    scene: Name
    description: Text | None = None
    rooms: Annotated[list[InventoryRoom], Field(min_length=1, max_length=40)]
    people: list[InventoryPerson] = Field(default_factory=list)
    robot: InventoryRobot = Field(default_factory=InventoryRobot)


def _thing(value: InventoryThing | str) -> InventoryThing:
    return value if isinstance(value, InventoryThing) else InventoryThing(kind=value)


class _Builder:
    def __init__(self, inventory: Inventory, kb: KnowledgeBase, prefix: tuple[str | int, ...]):
        self.inventory = inventory
        self.kb = kb
        self.prefix = prefix
        self.objects: list[dict[str, Any]] = []
        self.errors: list[dict[str, Any]] = []
        self.used: Counter[str] = Counter()
        self.taken = {room.name for room in inventory.rooms}
        # a kind listed by several words ("Marker" and "Pen", both pens): each thing is
        # named by its own word, so "the marker" and "the pen" stay two things
        said: dict[str, set[str]] = {}

        def scan(items: list[InventoryThing | str]) -> None:
            for item in items:
                thing = _thing(item)
                kind = kb.kind(thing.kind)
                if kind is not None and thing.name is None:
                    said.setdefault(kind.name, set()).add(name_key(thing.kind))
                scan(thing.on)
                scan(thing.inside)

        for room in inventory.rooms:
            scan(list(room.things))
        self.by_word = {k for k, words in said.items() if len(words) > 1}

    def error(self, loc: tuple[str | int, ...], msg: str, kind: str) -> None:
        full = [*self.prefix, *loc]
        self.errors.append({"loc": full, "path": format_loc(full), "msg": msg, "type": kind})

    def kind(self, text: str, loc: tuple[str | int, ...]) -> Kind | None:
        found = self.kb.kind(text)
        if found is None:
            near = self.kb.suggest(text)
            self.error(
                loc,
                f"unknown kind {text!r}"
                + (f"; the nearest known kinds: {', '.join(near)}" if near else ""),
                "unknown_kind",
            )
        return found

    def name_for(self, thing: InventoryThing, kind: Kind, loc: tuple[str | int, ...]) -> str:
        if thing.name is not None:
            if thing.name in self.taken:
                self.error((*loc, "name"), f"{thing.name!r} is used twice", "duplicate_name")
            self.taken.add(thing.name)
            return thing.name
        word = name_key(thing.kind)
        if kind.name in self.by_word and word != kind.name:  # "marker" beside "pen"
            return self._next_name(word)
        if (
            kind.name in self.kb.categories  # ("table" is the category of every table)
            and word != kind.name
            and word not in self.kb.categories
            and word not in self.taken
        ):
            self.taken.add(word)  # "side table": side_table
            return word
        return self._next_name(kind.name)

    def _next_name(self, base: str) -> str:
        """`base`, else `base_2`, `base_3`, ... (a second marker: marker_2); from `base_1`
        where `base` names a category of the knowledge base ("plant": plant_1)."""
        self.used[base] += 1
        numbered = self.used[base] > 1 or base in self.kb.categories
        name = f"{base}_{self.used[base]}" if numbered else base
        while name in self.taken:
            self.used[base] += 1
            name = f"{base}_{self.used[base]}"
        self.taken.add(name)
        return name

    def add(
        self,
        value: InventoryThing | str,
        loc: tuple[str | int, ...],
        where: dict[str, Any],
        position: tuple[float, float, float],
        heat_c: float | None = None,
    ) -> tuple[str, Kind] | None:
        """Adds a thing (and what is on and in it); its name and kind (None: unknown).
        `heat_c`: it stands on or in a heater that is on ("a pot on the stove, which is
        on"): that hot, unless the inventory says how hot it is."""
        thing = _thing(value)
        kind = self.kind(thing.kind, (*loc, "kind") if isinstance(value, InventoryThing) else loc)
        if kind is None:
            return None
        name = self.name_for(thing, kind, loc)
        spec: dict[str, Any] = {"name": name, "kind": kind.name, **where}
        x, y, z = position
        spec["position"] = {"x": round(x, 3), "y": round(y, 3), "z": round(z, 3), "laid_out": True}
        for key in ("state", "temperature_c"):
            if getattr(thing, key) is not None:
                spec[key] = getattr(thing, key)
        said_state = next(
            (_SAID_STATES[w] for w in name_key(thing.name or thing.kind).split("_") if w in
             _SAID_STATES), None)  # fmt: skip
        vessel_said = {"bottle", "jar", "glass", "can", "tin", "carton", "jug", "cup", "mug"} & set(
            name_key(thing.name or thing.kind).split("_"))  # fmt: skip
        if said_state == "broken" and {"food", "drink"} & set(kind.categories) and not vessel_said:
            said_state = None  # "cracked pepper", "smashed potatoes": a food's name (not "the
            # broken wine bottle")
        if thing.state is None and said_state is not None:
            spec["state"] = said_state  # "broken glass", "a dirty sponge": as it is called
        if thing.states:
            spec["states"] = list(thing.states)
        said = [name_key(thing.kind), *([thing.name] if thing.name else [])]
        named = next((m for text in said if (m := named_material(text, kind))), None)
        if named is not None and named[0] != kind.properties.get("material"):
            spec["material"], spec["fragility"] = named  # "metal bowl": a bowl, of metal
        if any(self.kb.packaged(text) for text in said):
            spec["affords"] = ["openable"]  # "the milk bottle": milk, in what opens
            if thing.state not in ("open", "opened", "empty"):
                spec["tags"] = ["sealed"]  # capped until opened: not for the microwave
                spec.setdefault("state", "closed")  # (opening it makes it open)
        if "surface" in kind.affords and "graspable" not in kind.affords:
            spec["size_m"] = _footprint(kind)
        if heat_c is not None and "temperature_c" not in spec:
            spec["temperature_c"] = heat_c  # on a heater that is on: as hot as it makes it
        self.objects.append(spec)
        top = z + _height(kind)
        heats = _heat_of(kind, thing) if heat_c is None else heat_c
        on_top = heats if heat_c is not None or "surface" in kind.affords else None
        inside = heats if heat_c is not None or "container" in kind.affords else None
        for i, item in enumerate(thing.on):  # (on a hob: hot; on top of a microwave: not)
            dx = 0.15 * (i - (len(thing.on) - 1) / 2)
            self.add(item, (*loc, "on", i), {"on": name}, (x + dx, y, top), on_top)
        for i, item in enumerate(thing.inside):
            dx = 0.08 * (i - (len(thing.inside) - 1) / 2)
            self.add(item, (*loc, "inside", i), {"inside": name}, (x + dx, y, z + 0.1), inside)
        return name, kind


_SAID_STATES = {
    "broken": "broken", "shattered": "broken", "smashed": "broken", "cracked": "broken",
    "dirty": "dirty", "used": "dirty", "lit": "lit", "burning": "lit",
}  # fmt: skip
"""States a thing's own name says it is in ("the broken glass", "a dirty sponge")."""


def _height(kind: Kind) -> float:
    """How high a thing's top is: a surface's usual height, else its kind's size."""
    for name, height in SURFACE_HEIGHT_M.items():
        if kind.is_a(name):
            return height
    size = kind.properties.get("size_m")
    return float(size[2]) if size else 0.15


def _footprint(kind: Kind) -> list[float]:
    """A surface's size (what stands on it needs room, and its top the height its
    things are laid at), cut to the place it has along a wall."""
    size = kind.properties.get("size_m") or (FOOTPRINT_M[0], FOOTPRINT_M[1], 0.75)
    return [round(min(float(size[0]), FOOTPRINT_M[0]), 3),
            round(min(float(size[1]), FOOTPRINT_M[1]), 3), round(_height(kind), 3)]  # fmt: skip


def _slots(centre: tuple[float, float], size: tuple[float, float]) -> list[tuple[float, float]]:
    """Places along a room's walls, the middle left free, nearest the walls first."""
    cx, cy = centre
    half_w, half_d = size[0] / 2 - WALL_MARGIN_M, size[1] / 2 - WALL_MARGIN_M
    out: list[tuple[float, float]] = []
    steps_x = max(1, int(2 * half_w / SLOT_M))
    steps_y = max(1, int(2 * half_d / SLOT_M))
    for i in range(steps_x + 1):  # the south and north walls
        x = cx - half_w + 2 * half_w * i / steps_x
        out += [(x, cy - half_d), (x, cy + half_d)]
    for j in range(1, steps_y):  # the west and east walls
        y = cy - half_d + 2 * half_d * j / steps_y
        out += [(cx - half_w, y), (cx + half_w, y)]
    inner = [  # then a ring further in, if a room is that full
        (cx + r * math.cos(a), cy + r * math.sin(a))
        for r in (min(half_w, half_d) * 0.6,)
        for a in (k * math.pi / 4 for k in range(8))
    ]
    return [p for p in out + inner if math.dist(p, centre) >= FREE_MIDDLE_M]


def _heat_of(kind: Kind, thing: InventoryThing) -> float | None:
    """How hot a heater that the inventory says is on makes what is on or in it (at most
    boiling: a pot on the hob holds water); None for what is no heater, or is off."""
    if "heater" not in kind.affords or "on" not in (thing.state, *thing.states):
        return None
    return min(float(kind.properties.get("heats_to_c") or 100.0), 100.0)


def _small(value: InventoryThing | str, kb: KnowledgeBase) -> bool:
    """Whether a thing of an inventory is one a hand lifts (it can stand on a surface)."""
    kind = kb.kind(_thing(value).kind)
    return kind is not None and "graspable" in kind.affords


def _is_furniture_top(kind: Kind) -> bool:
    """Whether small things are kept on it: a table, a counter, a desk, a shelf, a
    cabinet, the rim of a sink or bath (not a crib, a bed, a stove or a tray)."""
    return (
        any(kind.is_a(c) for c in _TOPS)
        and "graspable" not in kind.affords
        and "heater" not in kind.affords
        and "heat_source" not in kind.tags
    )


_TOPS = (
    "table",
    "counter",
    "desk",
    "shelving",
    "worktop",
    "kitchen_island",
    "sideboard",
    "storage_furniture",
    "basin",
)
"""Furniture small things stand on where a room's walls are full."""


def _room_for(count: int) -> tuple[float, float]:
    """The side of a room no size is given for: `ROOM_M`, or as much more as its walls
    need to hold `count` things, up to `ROOM_MAX_M` (about 120 things)."""
    side = ROOM_M
    while len(_slots((0.0, 0.0), (side, side))) < count and side < ROOM_MAX_M:
        side += 1.0
    return side, side


def home_robot(room: str, position: tuple[float, float]) -> dict[str, Any]:
    """The `robots`, `sensors` and `constraints` sections of a world with the `home`
    seed scene's robot (its limits, the sensors it carries) standing in `room`."""
    home = seed_document("home")
    robot = home.robots[0].model_dump(exclude_none=True)
    robot.update(location=room, position={"x": position[0], "y": position[1]})
    return {
        "robots": [robot],
        "sensors": [
            s.model_dump(exclude_none=True) for s in home.sensors if s.mounted_on == robot["name"]
        ],
        "constraints": [c.model_dump(exclude_none=True) for c in home.constraints],
    }


def scene_from_inventory(
    inventory: Inventory | dict[str, Any],
    prefix: tuple[str | int, ...] = (),
    kb: KnowledgeBase | None = None,
) -> SceneDocument:
    """A full scene document (rooms laid out, things placed, a robot) from an inventory.

    Raises:
        InvalidInput: an unknown kind (with the nearest known ones), a name used twice,
            a room full beyond its walls, a person or robot in no listed room.
    """
    inv = inventory if isinstance(inventory, Inventory) else Inventory.model_validate(inventory)
    kb = kb or knowledge()
    builder = _Builder(inv, kb, prefix)
    rooms = {room.name for room in inv.rooms}
    locations: list[dict[str, Any]] = []
    corridors: list[dict[str, Any]] = []
    centres: dict[str, tuple[float, float]] = {}
    x = 0.0
    for i, room in enumerate(inv.rooms):
        w, d = room.size_m or _room_for(len(room.things))
        centre = (round(x + w / 2, 3), 0.0)
        centres[room.name] = centre
        spec: dict[str, Any] = {
            "name": room.name,
            "kind": "room",
            "position": {"x": centre[0], "y": 0.0},
            "size_m": [w, d, 2.5],
        }
        if room.floor_type:
            spec["floor_type"] = room.floor_type
        locations.append(spec)
        if i:
            previous = inv.rooms[i - 1].name
            corridors.append(
                {
                    "between": [previous, room.name],
                    "distance_m": round(centre[0] - centres[previous][0], 3),
                    "clearance_m": 1.0,
                }
            )
        slots = _slots(centre, (w, d))
        tops: list[tuple[str, float, float, float]] = []  # the room's surfaces: name, x, y, top
        wet: set[str] = set()  # those of them that are a sink or a bath
        over = 0
        order = list(range(len(room.things)))
        if len(order) > len(slots):  # the walls for what stands on the floor, first
            order.sort(key=lambda j: _small(room.things[j], kb))
        placed = {j: slots[k] for k, j in enumerate(order[: len(slots)])}
        for j in order:
            value, loc = room.things[j], ("rooms", i, "things", j)
            if j in placed:
                sx, sy = placed[j]
                added = builder.add(value, loc, {"location": room.name}, (sx, sy, 0.0))
                if added is not None and _is_furniture_top(added[1]):
                    tops.append((added[0], sx, sy, _height(added[1])))
                    if added[1].is_a("basin"):
                        wet.add(added[0])
                continue
            kind = kb.kind(_thing(value).kind)
            fit = [t for t in tops if kind is not None and not (
                "mains_powered" in kind.tags and t[0] in wet)]  # fmt: skip  # (no hair dryer
            if fit and kind is not None and "graspable" in kind.affords:  # on the bath's rim)
                # no place along the walls left: a small thing stands on a surface of the
                # room (a glass listed in a full kitchen: on its counter)
                top, tx, ty, height = fit[over % len(fit)]
                dx = 0.12 * ((over // len(fit)) % 5 - 2)
                builder.add(value, loc, {"on": top}, (tx + dx, ty, height))
                over += 1
                continue
            builder.error(
                loc,
                f"{len(room.things)} things do not fit in a {w:g} x {d:g} m room "
                f"({len(slots)} places along its walls; what is left needs the floor, or there "
                "is no table or counter to stand it on); give it a larger size_m",
                "room_full",
            )
            break
        x += w + DOOR_GAP_M
    robot_room = inv.robot.room or inv.rooms[0].name
    if robot_room not in rooms:
        builder.error(("robot", "room"), f"no room {robot_room!r}", "scene_reference")
    humans = []
    for i, person in enumerate(inv.people):
        if person.room not in rooms:
            builder.error(("people", i, "room"), f"no room {person.room!r}", "scene_reference")
            continue
        cx, cy = centres[person.room]
        animal = kb.kind(person.role)
        if animal is not None and "pet" in animal.categories:  # "rex, a dog": a pet, no person
            pet = InventoryThing(kind=animal.name, name=person.name)
            builder.add(pet, ("people", i), {"location": person.room},
                        (round(cx - 0.9, 3), round(cy + 0.9 - 0.5 * i, 3), 0.0))  # fmt: skip
            continue
        humans.append(
            {
                "name": person.name or f"person_{i + 1}",
                "role": person.role,
                "location": person.room,
                "position": {
                    "x": round(cx + 0.9, 3),
                    "y": round(cy - 0.9 + 0.5 * i, 3),
                    "laid_out": True,
                },  # fmt: skip
            }
        )
    if builder.errors:
        raise InvalidInput(
            f"{len(builder.errors)} error(s) in the inventory", errors=builder.errors
        )
    cx, cy = centres[robot_room]
    raw = {
        "scene": inv.scene,
        "description": inv.description,
        "locations": locations,
        "corridors": corridors,
        "objects": builder.objects,
        "humans": humans,
        **home_robot(robot_room, (cx - 0.4, cy + 0.4)),
    }
    if raw["description"] is None:
        del raw["description"]
    return SceneDocument.model_validate(raw)
