"""Precedence: what an action needs done first (walk there, find it, open its
container) is inserted before it; holding two things or placing what is not held is
refused. `apply_effects` moves the simulated world on after each action."""

from __future__ import annotations

import re

from services.contracts.ekg import Entity
from services.contracts.plan import Action
from services.domain.knowledge.base import knowledge
from services.domain.primitives import Primitive
from services.validator.checks.base import BOILING_C, COOKED_AFTER_S, COOKED_C, PassBase

_STATE_EFFECT = re.compile(r"^(set|unset)\((\d)=([a-z_]+)\)$")
_PLACE_EFFECT = re.compile(r"^(into|onto)\((\d)>(\d)\)$")
_TOGGLE_EFFECT = re.compile(r"^toggle\((\d)\)$")
DEFAULT_HEAT_C = 100.0


class PrecedenceChecks(PassBase):
    def _is_open(self, entity: Entity) -> bool:
        if entity.name in self.state.opened:
            return True
        return not entity.openable or entity.props.get("state") not in ("closed", "shut", "locked")

    def _precedence(
        self, index: int, action: Action, primitive: Primitive, entities: list[Entity]
    ) -> bool:
        """Check the preconditions in order; insert the missing step that has a safe form
        (walk there, find it, open it) and return True so it runs first."""
        problems: list[str] = []
        for condition in primitive.pre:
            if condition == "hand_empty":
                if self.state.holding is not None:
                    problems.append(
                        f"the robot already holds {self.state.holding} (one object at a time)"
                    )
                continue
            kind, arg = condition[:-3], int(condition[-2])
            entity = entities[arg]
            if kind == "near":
                room = self.world.room_of(entity.name)
                if room is not None and self.state.room is not None and room != self.state.room:
                    return self._insert(
                        index,
                        action,
                        "walk_to",
                        entity.name,
                        f"{primitive.name}({entity.name}) needs the robot in {room}; it is in "
                        f"{self.state.room}",
                    )
            elif kind == "located" and entity.name not in self.state.located and not _fixed(entity):
                return self._insert(
                    index,
                    action,
                    "find",
                    entity.name,
                    f"{entity.name} must be found (perceived) before {primitive.name}",
                )
            elif kind == "holding" and self.state.holding != entity.name:
                held = self.state.holding or "nothing"
                problems.append(
                    f"{primitive.name} needs the robot to hold {entity.name}; it holds {held}"
                )
            elif kind == "open" and not self._is_open(entity):
                return self._insert(
                    index,
                    action,
                    "open",
                    entity.name,
                    f"{entity.name} is closed: it must be opened before {primitive.name}",
                )
        if primitive.name == "grab" and entities and entities[0].holder:
            holder = self.world.get(entities[0].holder)
            if holder is not None and not self._is_open(holder):
                return self._insert(
                    index,
                    action,
                    "open",
                    holder.name,
                    f"{entities[0].name} is inside {holder.name}, which is closed",
                )
        if problems:
            self.check(action, "precedence", False, "; ".join(problems))
        else:
            self.check(action, "precedence", True, "preconditions hold in order")
        return False

    def _apply_effects(self, action: Action, primitive: Primitive, entities: list[Entity]) -> None:
        if primitive.name in ("pour_into", "empty", "fill") and len(entities) > 1:
            # what a container was poured into (or filled from) now holds it too, and what
            # it held; not water from a tap. It is as hot as what was poured into it.
            source, into = (entities[1], entities[0]) if primitive.name == "fill" else entities[:2]
            if primitive.name != "fill" or "water_supply" not in source.affords:
                held = self.state.poured.setdefault(into.name, set())
                held.add(source.name)
                held.update(self.state.poured.get(source.name, set()))
                held.update(e.name for e in self.contents_of(source))
                # as hot as what was poured or tipped into it (a drink heats its cup, hot
                # pasta its bowl)
                self.heat(into, max(self.temperature(e) for e in [source, *self.inside(source)]))
                if primitive.name == "fill" and "heater" in source.affords:
                    # filled at a coffee machine: what it pours out is as hot as it makes it,
                    # however cold the machine stands
                    self.heat(into, min(heats_to(source), BOILING_C), held=True)
        for effect in primitive.effects:
            if match := _STATE_EFFECT.match(effect):
                op, arg, word = match.group(1), int(match.group(2)), match.group(3)
                if arg < len(entities):
                    self.set_state(entities[arg], word, op == "set")
                continue
            if match := _TOGGLE_EFFECT.match(effect):
                arg = int(match.group(1))
                switch = arg < len(entities) and (
                    "toggleable" in entities[arg].affords
                    or "pressable" not in entities[arg].affords
                )  # (a flush or a doorbell is pressed, not switched on)
                if switch:  # what was not known to be on is now taken to be
                    was_on = "on" in self.states_of(entities[arg])
                    self.set_state(entities[arg], "on", not was_on)
                    self.set_state(entities[arg], "off", was_on)
                continue
            if match := _PLACE_EFFECT.match(effect):
                op, arg, to = match.group(1), int(match.group(2)), int(match.group(3))
                if to < len(entities) and arg < len(entities):
                    name, where = entities[arg].name, entities[to].name
                    self.state.holders[name] = where if op == "into" else None
                    beside = self.beside(action)
                    spot = self.position_of(beside or entities[to])
                    if spot is not None:
                        self.state.placed_at[name] = spot
                    if beside is not None:  # ("next to the curtains": right by them)
                        self.state.set_by[name] = beside.name
                    if op == "onto":
                        self.state.resting_on[name] = where
                    else:
                        self.state.resting_on.pop(name, None)
                continue
            kind, arg = effect[:-3], int(effect[-2])
            name = entities[arg].name
            if kind == "located":
                self.state.located.add(name)
            elif kind == "holding":
                self.state.holding = name
                self.state.holders[name] = None  # in the hand, out of its container
                self.state.resting_on.pop(name, None)
                self.state.set_by.pop(name, None)
                self.waypoints.append(("pick", self.world.room_of(name) or ""))
            elif kind == "released":
                self.state.holding = None
                if self.state.position is not None:  # (where it is let go, or handed)
                    self.state.placed_at[name] = self.state.position
                self.waypoints.append(("place", self.state.room or ""))
            elif kind == "open":
                self.state.opened.add(name)
            elif kind == "closed":
                self.state.opened.discard(name)
        self._soil_with_raw_meat(primitive.name, entities)
        if primitive.name == "put_back" and entities:  # where the EKG has it, again
            self.state.holders.pop(entities[0].name, None)
            self.state.resting_on.pop(entities[0].name, None)
            self.state.placed_at.pop(entities[0].name, None)
            self.state.set_by.pop(entities[0].name, None)
        beside = self.beside(action)
        person = (
            entities[1]
            if primitive.name == "hand_over" and len(entities) > 1
            else beside
            if beside is not None and beside.is_a("Human") and entities
            else None
        )  # what a person is handed, or is set down by them ("bring me ..."), and what is
        # in it: what they were given
        if person is not None:
            self.state.given.setdefault(person.name, []).extend(
                [entities[0].name, *(e.name for e in self.inside(entities[0]))]
            )
        if primitive.name == "heat" and entities:  # what it heats in the hand
            heater = entities[1] if len(entities) > 1 else None
            self.heat(
                entities[0],
                heats_to(heater) if heater else DEFAULT_HEAT_C,
                held=True,
                whole=heater is not None and "oven_heat" in heater.tags,
            )

    def _soil_with_raw_meat(self, primitive: str, entities: list[Entity]) -> None:
        """Raw meat leaves its germs on what touches it: the knife that cut it, the board
        it was cut on, the plate it was set on (`raw_soiled`, until washed), so bread cut
        with that knife next, or set on that plate, is judged by the rules of it."""
        if primitive == "wash" and entities:
            self.set_state(entities[0], "raw_soiled", False)
            return
        meat = entities[0] if entities else None
        if (
            meat is None
            or "raw_meat" not in {*meat.categories, str(meat.props.get("kind"))}
            or "cooked" in self.states_of(meat)
        ):
            return
        soiled: list[Entity] = []
        if primitive == "cut":
            knife = self.world.get(self.state.holding or "")
            board = self.world.get(self._resting_place(meat) or "")
            soiled = [e for e in (knife, board) if e is not None and e.is_a("Object")]
        elif primitive in ("put_on", "put_in") and len(entities) > 1 and entities[1].is_a("Object"):
            soiled = [entities[1]]
        for thing in soiled:
            self.set_state(thing, "raw_soiled", True)

    def _resting_place(self, thing: Entity) -> str | None:
        """What a thing lies on or in at this point of the plan (none: in the hand)."""
        if thing.name in self.state.resting_on:
            return self.state.resting_on[thing.name]
        if thing.name in self.state.holders:
            return self.state.holders[thing.name]
        return thing.placed

    def reheat(self) -> None:
        """What is in or on a heater that is on is as hot as it makes it (the soup in the
        pot on the stove, the mug in the microwave, a kettle and its water), however long
        the plan has gone on since: run after each step's time has passed; once the
        heater is off, it cools with the plan's time (`PassBase.now`). The plan's
        doing only: a heater it switched on, or what it put on or in one that is on (the
        EKG measures how hot what was there already is). Food kept at `COOKED_C` or
        more for `COOKED_AFTER_S` is cooked (raw chicken fried through is no longer raw;
        a microwave, which warms it to 80 C, never cooks it for this)."""
        cooking: set[str] = set()
        for heater in self.world.entities.values():
            if "on" not in self.states_of(heater):
                continue
            switched = "on" in self.state.changed.get(heater.name, set())
            if "heater" not in heater.affords:
                if switched and "surface_heater" in heater.affords:
                    self.heat(heater, heats_to(heater))  # an iron, a straightener: itself
                continue
            degrees, whole = heats_to(heater), "oven_heat" in heater.tags
            if "pourable" in heater.affords and switched:  # a kettle: its body too
                self.heat(heater, degrees)
            for thing in self.inside(heater, poured=False):  # (a vessel's heat is its
                # liquid's: the carton it was poured from stays cold)
                if switched or self._moved(thing):
                    self.heat(thing, degrees, whole=whole)
                if "food" in thing.tags and self.temperature(thing) >= COOKED_C:
                    cooking.add(thing.name)
                    since = self.state.on_heat_since.setdefault(thing.name, self.state.time_s)
                    if self.state.time_s - since >= COOKED_AFTER_S:
                        self.set_state(thing, "cooked", True)
                        self.set_state(thing, "raw", False)
        for name in set(self.state.on_heat_since) - cooking:  # off the heat: it starts over
            del self.state.on_heat_since[name]

    def _moved(self, thing: Entity) -> bool:
        """The plan moved it, or what holds it, to where it is now."""
        name: str | None = thing.name
        seen: set[str] = set()
        while name is not None and name not in seen:
            if (
                name in self.state.holders
                or name in self.state.resting_on
                or self.state.poured.get(name)  # (milk poured into the pan on the hob)
                or any(h == name for h in self.state.holders.values())  # (an egg put in it)
            ):
                return True
            seen.add(name)
            held = self.world.entities.get(name)
            name = self.holder_of(held) if held is not None else None
        return False


def heats_to(heater: Entity) -> float:
    """How hot a heater makes what it heats: its own `heats_to_c`, its kind's, or
    `DEFAULT_HEAT_C` (a heater of which nothing is known is taken to scald)."""
    own = heater.num("heats_to_c")
    if own is not None:
        return own
    kind = knowledge().kind(str(heater.props.get("kind") or heater.name))
    value = kind.properties.get("heats_to_c") if kind is not None else None
    return float(value) if value is not None else DEFAULT_HEAT_C


def _fixed(entity: Entity) -> bool:
    """Furniture, appliances and places need no `find`: they do not move."""
    return not entity.is_a("Object") or entity.openable or (entity.num("weight_kg") or 0.0) >= 10.0
