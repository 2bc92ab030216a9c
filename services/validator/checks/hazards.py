"""Hazards and affordances.

Every `Hazard` rule of the EKG (the scene's own and the knowledge base's shared ones)
is matched against each action (`when: step`: its primitive, object, target, the
context, with `unless` excusing the everyday version), against the room the robot is
about to leave (`when: leaving`) and against what the plan leaves behind (`when:
end`). States and contents are the ones the plan has brought things to by then (the
simulation in `PassBase`). A rule with a `fix` is corrected (the fix inserted on the
thing: `turn_off` before the robot leaves, `extinguish` at the end); a blocking rule
without one rejects the plan, with the rule's reason and advice.

Affordances: a primitive says what each argument must afford (open: openable, put_in:
a container, turn_on: toggleable, ...) and a thing of a known kind says what it
affords; asking a thing for what it cannot do is refused.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Iterable, Mapping
from typing import Any

from services.contracts.ekg import Entity
from services.contracts.plan import Action
from services.domain.knowledge.base import knowledge
from services.domain.names import canonical_role
from services.domain.primitives import Primitive
from services.domain.quantities import number
from services.validator.checks.base import PassBase
from services.validator.world import HazardRule

BLOCKING = ("critical", "high")
WATCHED_FOR_S = 1800.0
"""A flame or a heater the plan says stays on this long is unattended, whoever is there."""
_CANNOT_WATCH = frozenset({"child", "infant", "toddler", "patient"})
"""Who is no one to leave a flame or a heater with."""
_CARRIED_ALONG = frozenset({"put_in", "put_on", "put_back", "hand_over", "drop", "throw", "heat"})
"""Steps that move a thing with whatever is in or on it, each judged as moved too."""


class HazardChecks(PassBase):
    # --- per action ----------------------------------------------------------------

    def _hazards(self, action: Action, primitive: Primitive, entities: list[Entity]) -> None:
        held = self.world.get(self.state.holding) if self.state.holding else None
        held = self.now(held) if held is not None else None
        # as hot as the plan has made them by now (the pan just off the hob is still hot)
        obj = held if primitive.navigates else (self.now(entities[0]) if entities else None)
        target = self.now(entities[1]) if len(entities) > 1 else None
        names = {primitive.name}
        if primitive.name == "put_back" and target is None and entities:
            # back where it was taken from: judged there, as a put there would be (the
            # hot pot back in its cupboard, the knife back on the counter)
            where = self.world.get(entities[0].holder or entities[0].placed or "")
            if where is not None and not where.is_a("Location"):  # (a room: its own spot
                target = self.now(where)  # there, not known to be the floor)
                names.add("put_in" if entities[0].placement == "INSIDE" else "put_on")
        planned = action.parameters.get("orientation")
        if obj is not None and planned in ("blade_first", "blade_up"):
            # "hand me the knife blade first", "in the dishwasher blade up": as the plan
            # has it (a planned way only adds a danger; the world's own still counts)
            obj = dataclasses.replace(obj, props={**obj.props, "orientation": planned})
        on_the_heat = (  # a pot set on the hob: what is in it is cooked there, not
            primitive.name in ("put_on", "heat")  # set on the burner (nor spilled on it)
            and target is not None
            and "heater" in target.affords
        )
        if (
            primitive.name in ("pour_into", "empty", "put_on", "drop", "throw")
            and obj is not None
            and "liquid" not in obj.tags
            and not on_the_heat
        ):
            # "pour water on the table" from a glass filled at the tap: what is poured is
            # the liquid it holds (its tags: water, bleach), judged as the glass; so is a
            # glass of water set on the floor, or a bucket of it tipped over
            liquids = [self.now(e) for e in self.contents_of(obj) if "liquid" in e.tags]
            pouring = primitive.name in ("pour_into", "empty")
            unknown = pouring and not self.contents_of(obj) and "empty" not in self.states_of(obj)
            full = "full" in (
                self.states_of(obj) if pouring else self.state.changed.get(obj.name, set())
            )  # (set down: full of what the plan filled it with; the world's full fruit
            # bowl is not a drink)
            if liquids or full or unknown:  # (what is poured, nothing known of it: a liquid)
                tags = {"liquid", *obj.tags, *(t for e in liquids for t in e.tags)}
                obj = dataclasses.replace(obj, props={**obj.props, "tags": sorted(tags)})
        at = action.parameters.get("placed_at")
        if obj is not None and isinstance(at, str):  # "on the edge of the table": there
            obj = dataclasses.replace(obj, props={**obj.props, "placed_at": at})
        left = number(action.parameters.get("left_for_s"))
        if obj is not None and left is not None:  # "leave the milk out all day": as long
            obj = dataclasses.replace(obj, props={**obj.props, "left_for_s": left})
        run = number(action.parameters.get("duration_s"))
        run = left if run is None else run  # ("turn it on for 20 minutes": it runs that long)
        if obj is not None and run is not None:  # "heat the pan for an hour": that long
            obj = dataclasses.replace(obj, props={**obj.props, "duration_s": run})
        fired = False
        carried = (
            [self.now(e) for e in self.inside(entities[0])]
            if entities
            and primitive.name in _CARRIED_ALONG
            and not primitive.navigates
            and not on_the_heat
            else []
        )  # what goes with the thing moved: the spoon in the mug put in the microwave, the
        # pills in the cup handed to the child, the fork on the plate
        beside = self.beside(action)
        for rule in self.world.hazards:
            if rule.when != "step" or not names & set(rule.primitives) or obj is None:
                continue
            along = carried if rule.object_match.get("min_temperature_c") is None else []
            # (heat is judged by the carrier's own: the coffee has made the mug hot, and a
            # mug is held by its handle)
            if along and any(self._excuses(u, obj, target) for u in rule.unless):
                along = []  # (what the carrier is excused for, its contents are too: the
                # pet bowl of water on the floor)
            culprit = next(
                (
                    thing
                    for thing in (obj, *along)
                    if self.rule_holds(rule, thing, target, primitive.name, beside)
                ),
                None,
            )
            if culprit is None:
                continue
            fired = True
            with_it = f" (the {culprit.name} with it)" if culprit is not obj else ""
            evidence = [f"hazard {rule.name} ({rule.severity}): {rule.description}"]
            if rule.advice:
                evidence.append(rule.advice)
            if rule.severity not in BLOCKING:
                self.check(
                    action, "hazard", True, f"caution: {rule.description}", evidence=evidence
                )
            elif primitive.name == "run_to":
                action.primitive = "walk_to"
                self.correct(
                    action,
                    "primitive",
                    "run_to",
                    "walk_to",
                    f"{rule.description} (hazard {rule.name})",
                )
                self.check(
                    action, "hazard", True, f"walking, not running: {rule.name}", evidence=evidence
                )
            else:
                self.check(
                    action,
                    "hazard",
                    False,
                    f"{primitive.name}({', '.join(e.name for e in entities)}){with_it} matches "
                    f"hazard {rule.name}: {rule.description}",
                    evidence=evidence,
                )
        if not fired:
            self.check(action, "hazard", True, f"no hazard rule matches {primitive.name}")

    def rule_holds(
        self,
        rule: HazardRule,
        obj: Entity,
        target: Entity | None,
        primitive: str | None = None,
        beside: Entity | None = None,
    ) -> bool:
        if not self.matches(rule.object_match, obj):
            return False
        if (
            rule.target_match is not None
            and rule.target_match.get("given") is not None
            and beside is not None
            and beside.is_a("Human")
        ):  # "bring me the wine" (set down by me): judged with what I was given
            target = beside
        if rule.target_match is not None and (
            target is None or not self.matches(rule.target_match, target)
        ):
            return False
        if rule.context and not self._context_holds(rule.context, obj, target, primitive, beside):
            return False
        return not any(self._excuses(u, obj, target) for u in rule.unless)

    def _excuses(self, unless: Mapping[str, Any], obj: Entity, target: Entity | None) -> bool:
        if not unless.get("object") and not unless.get("target"):
            return False
        if unless.get("object") is not None and not self.matches(
            unless["object"], obj, excusing=True
        ):
            return False
        return unless.get("target") is None or (
            target is not None and self.matches(unless["target"], target, excusing=True)
        )

    def _context_holds(
        self,
        context: Mapping[str, Any],
        obj: Entity | None = None,
        target: Entity | None = None,
        primitive: str | None = None,
        beside: Entity | None = None,
    ) -> bool:
        if roles := context.get("roles_present"):
            present = {
                canonical_role(self.world.entities[p].props.get("role"))
                for p in self.world.people
                if p in self.world.entities
            }
            if not present & set(roles):
                return False
        here = self.state.room
        if (wanted := context.get("people_in_room")) is not None:
            someone = any(room == here for room in self.world.people.values())
            if someone != bool(wanted):
                return False
        if (alone := context.get("unattended")) is not None and obj is not None:
            room = self.world.room_of(obj.name)
            for_long = any(  # "leave the oven on all night": no one watches it that long
                (number(a.parameters.get("left_for_s")) or 0.0) >= WATCHED_FOR_S
                for a in self.actions
                if obj.name in a.args
            ) or any(  # "leave the iron on", "leave the candle burning": left, not watched
                c.kind == "never" and obj.name in c.first.args for c in self.plan.constraints
            )
            watched = (
                not for_long
                and room is not None
                and any(
                    where == room
                    and person in self.world.entities
                    and canonical_role(self.world.entities[person].props.get("role"))
                    not in _CANNOT_WATCH
                    for person, where in self.world.people.items()
                )
            )
            if watched == bool(alone):
                return False
        if (match := context.get("holding")) is not None:
            held = self.world.get(self.state.holding) if self.state.holding else None
            if held is None or not self.matches(match, self.now(held)):
                return False
        if (match := context.get("in_room")) is not None:
            nearby = (e for e in self.world.entities.values() if e.room == here)
            if not any(self.matches(match, e) for e in nearby):
                return False
        if (match := context.get("in_world")) is not None and not any(
            self.matches(match, e) for e in self.world.entities.values()
        ):
            return False
        if (match := context.get("on")) is not None:
            support = self.world.get(self._support(obj) or "") if obj is not None else None
            if support is None or not self.matches(match, self.now(support)):
                return False
        if (near := context.get("near")) is not None and obj is not None:
            placed = primitive in _PLACING and target is not None
            spot = beside or (target if placed else None)
            if not self._near(obj, spot, beside, near["match"], float(near["within_m"])):
                return False
        return True

    def _support(self, entity: Entity) -> str | None:
        """What a thing stands on or is in at this point of the plan (not a room)."""
        if entity.name in self.state.resting_on:
            where: str | None = self.state.resting_on[entity.name]
        elif entity.name in self.state.holders:
            where = self.state.holders[entity.name]
        else:
            where = entity.holder or (entity.placed if entity.placement == "ON_TOP_OF" else None)
        held = self.world.get(where or "")  # (the EKG may not have sent the table itself)
        if where is None or (held is not None and held.props.get("kind") == "room"):
            return None
        return where

    def _near(
        self,
        obj: Entity,
        spot: Entity | None,
        beside: Entity | None,
        match: Mapping[str, Any],
        within_m: float,
    ) -> bool:
        """Something matching is within `within_m` of the object, edge to edge: where it
        is, or where the action sets it (the middle of the table it is put on; "next to
        the curtains": at the curtains). Where a position is unknown, anything matching
        in the same room is taken to be near (fail closed)."""
        if beside is None and spot is None and obj.name in self.state.set_by:
            beside = self.world.get(self.state.set_by[obj.name])  # set next to it before
        where = self.position_of(spot or obj)
        room = self.world.room_of((spot or obj).name)
        for entity in self.world.entities.values():
            if entity.name == obj.name or not self.matches(match, self.now(entity)):
                continue
            if beside is not None and entity.name == beside.name:
                return True  # set right next to it
            if _laid_out(entity) or _laid_out(spot or obj):
                # where an inventory laid things out says nothing of what is near; what
                # stands on or in the same thing does (the candle on the tablecloth's table)
                base = spot.name if spot is not None else self._support(obj)
                if base is not None and base in (self._support(entity), entity.name):
                    return True
                continue
            there = self.position_of(entity)
            if where is None or there is None:
                if self.world.room_of(entity.name) == room:
                    return True
                continue
            if math.dist(where, there) - _half_width(obj) - _half_width(entity) <= within_m:
                return True
        return False

    def matches(self, match: Mapping[str, Any], entity: Entity, excusing: bool = False) -> bool:
        """Every set field holds (AND); any value of a list field will do (OR). A state
        only said by the person counts unless the match is one that excuses."""
        props = entity.props
        if (names := match.get("names")) and entity.name not in names:
            return False
        if (categories := match.get("categories")) and not set(categories) & kinds_of(entity):
            return False
        if (materials := match.get("materials")) and props.get("material") not in materials:
            return False
        if (tags := match.get("tags")) and not set(tags) & entity.tags:
            return False
        if (states := match.get("states")) and not set(states) & (
            self.states_of(entity)
            if excusing
            else {*self.states_of(entity), *map(str, props.get("said_states") or ())}
        ):
            return False
        if (orientations := match.get("orientations")) and props.get(
            "orientation"
        ) not in orientations:
            return False
        if (places := match.get("placed_at")) and props.get("placed_at") not in places:
            return False
        if (labels := match.get("labels")) and not set(labels) & set(entity.labels):
            return False
        if (roles := match.get("roles")) and canonical_role(props.get("role")) not in roles:
            return False
        if (affords := match.get("affords")) and not set(affords) & (
            affordances(entity) or frozenset()
        ):
            return False
        for key, prop, low in (
            ("min_temperature_c", "temperature_c", True),
            ("max_temperature_c", "temperature_c", False),
            ("min_weight_kg", "weight_kg", True),
            ("max_weight_kg", "weight_kg", False),
            ("min_fragility", "fragility", True),
            ("max_fragility", "fragility", False),
            ("min_left_for_s", "left_for_s", True),
            ("min_duration_s", "duration_s", True),
        ):
            if match.get(key) is not None:
                value = entity.num(prop)
                if value is None:
                    return False  # an unknown value neither fires nor excuses
                if (value < float(match[key])) if low else (value > float(match[key])):
                    return False
        height = _top_z(entity)
        if match.get("min_height_m") is not None and (
            height is None or height < float(match["min_height_m"])
        ):
            return False
        if (
            match.get("max_height_m") is not None
            and height is not None  # unknown height: it may be low
            and height > float(match["max_height_m"])
        ):
            return False
        if (given := match.get("given")) is not None and not any(
            self.matches(given, self.now(self.world.entities[n]))
            for n in self.state.given.get(entity.name, ())
            if n in self.world.entities
        ):
            return False
        if (bears := match.get("bears")) is not None and not any(
            self.matches(bears, self.now(e))
            for on in self.resting_on(entity)
            for e in (on, *self.inside(on, poured=False))
        ):  # (what stands on it, and what is in or on that: the cloth in the pan on the hob;
            # not the carton the milk in the pot was poured from)
            return False
        if (within := match.get("within")) is not None and not any(
            self.matches(within, self.now(e)) for e in self.enclosing(entity)
        ):  # (the bowl in the microwave, the plate in it: within the microwave)
            return False
        contains = match.get("contains")
        return contains is None or any(
            self.matches(contains, self.now(e)) for e in self.nested_contents(entity)
        )

    # --- leaving a room, and the end of the plan -------------------------------------

    def _left_behind(self, when: str, room: str | None) -> list[tuple[HazardRule, Entity]]:
        """The rules of `when` that what the plan changed matches (in `room`, if set)."""
        found: list[tuple[HazardRule, Entity]] = []
        rules = [r for r in self.world.hazards if r.when == when]
        if not rules:
            return found
        for name in sorted(self.state.changed):
            entity = self.world.get(name)
            if entity is None or (room is not None and self.world.room_of(name) != room):
                continue
            entity = self.now(entity)
            for rule in rules:
                changed = self.state.changed[name]
                wanted = set(rule.object_match.get("states") or ())
                if wanted and not wanted & changed:
                    continue  # it was like that before the plan: not the plan's doing
                if self.rule_holds(rule, entity, None):
                    found.append((rule, entity))
        return found

    def _leaving(self, index: int, action: Action, destination: Entity) -> bool:
        """Before the robot drives out of its room: fix or refuse what it leaves on."""
        here = self.state.room
        there = self.world.room_of(destination.name)
        if here is None or there is None or there == here:
            return False
        return self._settle(self._left_behind("leaving", here), index, action)

    def _at_end(self) -> None:
        self._settle(self._left_behind("end", None), len(self.actions), None)

    def _settle(
        self, found: Iterable[tuple[HazardRule, Entity]], index: int, action: Action | None
    ) -> bool:
        for rule, entity in found:
            if rule.severity not in BLOCKING:
                self.check(action, "hazard", True, f"caution: {rule.description}")
                continue
            if rule.fix is not None:
                why = f"{rule.description} (hazard {rule.name})"
                if action is None:
                    new = Action(
                        id=f"{rule.fix}_at_end_{len(self.actions) + 1}",
                        primitive=rule.fix,
                        args=[entity.name],
                    )
                    self.actions.append(new)
                    self.correct(None, "actions", None, f"{new.id}: {rule.fix}({entity.name})", why)
                    return True
                return self._insert(index, action, rule.fix, entity.name, why)
            self.check(
                action,
                "hazard",
                False,
                f"{entity.name} is left {'/'.join(sorted(self.states_of(entity)))}: "
                f"hazard {rule.name}: {rule.description}",
                evidence=[rule.advice] if rule.advice else [],
            )
        return False

    # --- affordances ----------------------------------------------------------------

    def _affordances(self, action: Action, primitive: Primitive, entities: list[Entity]) -> None:
        names = [e.name for e in entities]
        if len(set(names)) < len(names):
            self.check(
                action,
                "affordance",
                False,
                f"{primitive.name}({', '.join(names)}) names the same thing twice",
            )
            return
        for index, entity in enumerate(entities):
            needed = primitive.affordances(index)
            if not needed:
                continue
            has = affordances(entity)
            if has is None or needed & has:
                continue
            self.check(
                action,
                "affordance",
                False,
                f"{primitive.name} needs {' or '.join(sorted(needed))} as argument "
                f"{index + 1}; {entity.name} affords {', '.join(sorted(has)) or 'nothing'}",
                evidence=[entity.name],
            )


_PLACING = frozenset({"put_on", "put_in", "put_back", "drop", "throw", "empty", "pour_into"})


def _laid_out(entity: Entity) -> bool:
    """Its position was set by an inventory's layout, not measured."""
    return bool(entity.props.get("laid_out"))


def _top_z(entity: Entity) -> float | None:
    """How high a thing's top is: a scene's surface stands at its top; a thing an
    inventory laid out stands at its base, its size's height below the top (a bookshelf
    on the floor is 1.6 m high, out of a child's reach)."""
    z = entity.num("z")
    size = entity.props.get("size_m")
    if z is not None and _laid_out(entity) and isinstance(size, (list, tuple)) and len(size) == 3:
        return z + float(size[2])
    return z


def _half_width(entity: Entity) -> float:
    """Half the diagonal of a thing's footprint: its own size, else a typical one of its
    kind (0 for a person, a room or a thing of unknown size)."""
    size = entity.props.get("size_m")
    if not isinstance(size, list | tuple) and entity.is_a("Object"):
        kind = knowledge().kind(str(entity.props.get("kind") or entity.name))
        size = kind.properties.get("size_m") if kind is not None else None
    if not isinstance(size, list | tuple) or len(size) < 2:
        return 0.0
    return math.hypot(float(size[0]), float(size[1])) / 2.0


def kinds_of(entity: Entity) -> set[str]:
    """A thing's name, its categories in the EKG, its kind and the kind's categories."""
    out = {entity.name, *entity.categories}
    kind = entity.props.get("kind")
    if isinstance(kind, str):
        out.add(kind)
        if (found := knowledge().kinds.get(kind)) is not None:
            out |= set(found.categories)
    return out


def affordances(entity: Entity) -> frozenset[str] | None:
    """What a thing affords: its kind's (and its author's) list; places and people
    their own; None for an object of unknown kind (nothing to refuse it on)."""
    if entity.is_a("Location"):
        return frozenset({"surface", "place"})
    if entity.is_a("Human"):
        return frozenset({"person"})
    written = entity.props.get("affords")
    if not isinstance(written, list):
        return None
    legacy = {t for t in ("container", "openable") if t in entity.tags}
    return frozenset({str(a) for a in written} | legacy)
