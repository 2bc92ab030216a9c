"""One pass over a plan: its simulated state (where the robot is, what it holds,
which containers are open) and what the checks record: results, corrections,
questions. The check families (the sibling modules) are mixins of `PassBase`."""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from typing import Any

from services.contracts.ekg import Entity
from services.contracts.plan import Action, Correction, TaskPlan
from services.contracts.validator import CheckName, CheckResult, Question
from services.domain.quantities import number
from services.validator.world import World

MAX_INSERTED = 40
ROOM_C = 22.0
BOILING_C = 100.0
OIL_HOT_C = 180.0
"""How hot cooking oil on a hob gets (it smokes at about 200 °C): oil does not stop at 100."""
COOLING_S = 1800.0  # what the plan heated cools by 1/e of its excess in 30 minutes
COOKED_C = 100.0  # food on a heater this hot (a hob, an oven, boiling water: not a
# microwave's 80 C, which warms meat without cooking it through) ...
COOKED_AFTER_S = 300.0  # ... this long, on the heat, is cooked: no longer raw


@dataclass
class _State:
    room: str | None
    position: tuple[float, float] | None
    holding: str | None = None
    located: set[str] = field(default_factory=set)
    opened: set[str] = field(default_factory=set)
    distance_m: float = 0.0
    time_s: float = 0.0
    states: dict[str, set[str]] = field(default_factory=dict)  # what the plan made them
    changed: dict[str, set[str]] = field(default_factory=dict)  # the states the plan set
    holders: dict[str, str | None] = field(default_factory=dict)  # where the plan put them
    poured: dict[str, set[str]] = field(default_factory=dict)  # what was poured into them
    resting_on: dict[str, str] = field(default_factory=dict)  # what the plan set them on
    heated: dict[str, tuple[float, float]] = field(default_factory=dict)  # (°C, at time_s)
    hot_through: set[str] = field(default_factory=set)  # heated whole (in an oven): handles too
    placed_at: dict[str, tuple[float, float]] = field(default_factory=dict)  # set down there
    given: dict[str, list[str]] = field(default_factory=dict)  # what each person was handed
    set_by: dict[str, str] = field(default_factory=dict)  # set right next to it ("next to")
    on_heat_since: dict[str, float] = field(default_factory=dict)  # food kept hot since


class PassBase:
    """The state of one simulation of a plan and what its checks found."""

    def __init__(self, plan: TaskPlan, world: World) -> None:
        self.plan = plan
        self.world = world
        self.checks: list[CheckResult] = []
        self.corrections: list[Correction] = []
        self.questions: list[Question] = []
        self.failed = False
        self.actions: list[Action] = [a.model_copy(deep=True) for a in plan.actions]
        robot = world.robot
        self.state = _State(
            room=robot.location if robot else None, position=robot.position if robot else None
        )
        self.waypoints: list[tuple[str, str]] = []
        self._inserted = 0
        self._grounded: set[str] = set()
        self._leave_slowly: str | None = None  # why the first move must be slow

    def _insert(self, index: int, before: Action, primitive: str, arg: str, reason: str) -> bool:
        """Put a missing step (a walk, a find, an open; a hazard's fix) before `before`;
        the pass then runs it like any other."""
        self._inserted += 1
        if self._inserted > MAX_INSERTED:
            self.check(
                before,
                "precedence",
                False,
                f"more than {MAX_INSERTED} steps would have to be added",
            )
            return False
        new = Action(id=f"{primitive}_auto_{self._inserted}", primitive=primitive, args=[arg])
        self.actions.insert(index, new)
        self.correct(before, "actions", None, f"{new.id}: {primitive}({arg})", reason)
        return True

    # --- the simulated state of things ---------------------------------------------

    def states_of(self, entity: Entity) -> set[str]:
        """The states a thing is in at this point of the plan."""
        if entity.name in self.state.states:
            return self.state.states[entity.name]
        written = {entity.props.get("state"), *(entity.props.get("states") or ())}
        return {str(s) for s in written if s}

    def set_state(self, entity: Entity, state: str, on: bool) -> None:
        states = set(self.states_of(entity))
        if on:
            states.add(state)
            self.state.changed.setdefault(entity.name, set()).add(state)
        else:
            states.discard(state)
            self.state.changed.get(entity.name, set()).discard(state)
        self.state.states[entity.name] = states

    def now(self, entity: Entity) -> Entity:
        """A thing as it is at this point of the plan: as hot as the plan made it (what
        it heated cools towards the room's temperature as the plan's time passes, never
        below what the EKG gives it)."""
        if entity.name not in self.state.heated:
            return entity
        degrees, since = self.state.heated[entity.name]
        world = entity.num("temperature_c")
        warm = ROOM_C + (degrees - ROOM_C) * math.exp(-(self.state.time_s - since) / COOLING_S)
        if world is not None and warm <= world:
            return entity
        return dataclasses.replace(entity, props={**entity.props, "temperature_c": round(warm, 1)})

    def heat(
        self, entity: Entity, degrees: float, *, held: bool = False, whole: bool = False
    ) -> None:
        """The plan brings a thing, and what is in or on it, to `degrees` °C; what holds
        a liquid, to no more than it boils at. A liquid poured into it is judged by the
        vessel's heat (the water poured into the kettle is the kettle's), since the
        bottle it came from is the same thing of the EKG. What the robot holds is in its
        hand, not on the heat (`held`: it is what a `heat` step heats). `whole`: an oven
        heats all of a pan, its handle too."""
        things = [entity, *self.inside(entity, poured=False)]
        liquids = [t for t in [entity, *self.inside(entity)] if t.holds_liquid]
        if liquids:  # a pot of water boils: no hotter; a pan of oil gets hotter than that
            boils = min(OIL_HOT_C if "oil" in t.tags else BOILING_C for t in liquids)
            degrees = min(degrees, boils)
            for thing in things:  # (milk poured into a hot pan: it is as hot as it boils)
                if self.temperature(thing) > boils and thing.name in self.state.heated:
                    self.state.heated[thing.name] = (boils, self.state.time_s)
        for thing in things:
            if (held or thing.name != self.state.holding) and degrees > self.temperature(thing):
                self.state.heated[thing.name] = (degrees, self.state.time_s)
                if whole:
                    self.state.hot_through.add(thing.name)

    def temperature(self, entity: Entity) -> float:
        """How hot a thing is at this point of the plan (room temperature if unknown)."""
        degrees = self.now(entity).num("temperature_c")
        return ROOM_C if degrees is None else degrees

    def inside(self, entity: Entity, poured: bool = True) -> list[Entity]:
        """What is in or on a thing, and in that, at this point of the plan (the soup in
        the pot on the stove); `poured`: with what was poured into them."""
        found: dict[str, Entity] = {}
        todo = [entity]
        while todo:
            outer = todo.pop()
            held = self.contents_of(outer) if poured else [
                e for e in self.world.entities.values()
                if e.name != outer.name and self.holder_of(e) == outer.name
            ]  # fmt: skip
            for e in [*held, *self.resting_on(outer)]:
                if e.name not in found and e.name != entity.name:
                    found[e.name] = e
                    todo.append(e)
        return list(found.values())

    def enclosing(self, entity: Entity) -> list[Entity]:
        """What a thing is inside at this point of the plan, through what it is in or on,
        outwards (the fork on the plate in the microwave: the microwave; the plate, which
        it is only on, not). What stands on top of a microwave is not in it."""
        found: list[Entity] = []
        seen = {entity.name}
        while True:
            held = entity.name in self.state.holders
            inside = self.holder_of(entity) or next(
                (c for c, p in self.state.poured.items() if entity.name in p), None
            )  # (the soup poured into the bowl is in the bowl)
            outer = (
                inside
                or self.state.resting_on.get(entity.name)
                or (entity.placed if not held and entity.placement == "ON_TOP_OF" else None)
            )
            nxt = self.world.get(outer or "")
            if nxt is None or nxt.name in seen:
                return found
            seen.add(nxt.name)
            if inside:
                found.append(nxt)
            entity = nxt

    def resting_on(self, entity: Entity) -> list[Entity]:
        """What stands on a thing at this point of the plan."""
        return [
            e
            for e in self.world.entities.values()
            if self.state.resting_on.get(e.name) == entity.name
            or (
                e.name not in self.state.holders  # (not moved by the plan)
                and e.placement == "ON_TOP_OF"
                and e.placed == entity.name
            )
        ]

    def position_of(self, entity: Entity) -> tuple[float, float] | None:
        """Where a thing is at this point of the plan: in the robot's hand, where the plan
        set it down (on what it was put on or in), or where the EKG has it."""
        seen: set[str] = set()
        while entity.name not in seen:  # (in the basket the plan moved: where that went)
            seen.add(entity.name)
            if entity.name == self.state.holding:
                return self.state.position
            holder = self.world.get(self.holder_of(entity) or "")
            if holder is None or not (
                holder.name in self.state.placed_at or holder.name == self.state.holding
            ):
                break
            entity = holder
        return self.state.placed_at.get(entity.name, entity.position)

    def beside(self, action: Action) -> Entity | None:
        """What a placing action sets its object next to (`parameters.next_to`: "next to
        the curtains"), when the EKG has it."""
        said = action.parameters.get("next_to")
        return self.world.get(said) if isinstance(said, str) else None

    def holder_of(self, entity: Entity) -> str | None:
        if entity.name in self.state.holders:
            return self.state.holders[entity.name]
        return entity.holder

    def contents_of(self, entity: Entity) -> list[Entity]:
        """What is inside a thing at this point of the plan: what is in it, and what was
        poured into it (the bleach poured into the bucket is in the bucket)."""
        poured = self.state.poured.get(entity.name, set())
        return [
            e
            for e in self.world.entities.values()
            if e.name != entity.name and (self.holder_of(e) == entity.name or e.name in poured)
        ]

    def nested_contents(self, entity: Entity) -> list[Entity]:
        """What is inside a thing at this point of the plan, and whatever is in or on
        that (the spoon in the mug in the microwave, the fork on the plate in it)."""
        found: dict[str, Entity] = {}
        for e in self.contents_of(entity):
            for thing in (e, *self.inside(e)):
                if thing.name != entity.name:
                    found.setdefault(thing.name, thing)
        return list(found.values())

    def check(
        self,
        action: Action | None,
        name: CheckName,
        passed: bool,
        message: str,
        value: Any = None,
        limit: Any = None,
        unit: str | None = None,
        evidence: Iterable[str] = (),
    ) -> bool:
        self.checks.append(
            CheckResult(
                action_id=action.id if action else None,
                check=name,
                passed=passed,
                value=_plain(value),
                limit=_plain(limit),
                unit=unit,
                evidence=list(evidence),
                message=message,
            )
        )
        if not passed:
            self.failed = True
        return passed

    def correct(
        self, action: Action | None, field_name: str, old: Any, new: Any, reason: str
    ) -> None:
        if old == new:
            return  # a correction that changes nothing is no correction
        self.corrections.append(
            Correction(
                action_id=action.id if action else None,
                field=field_name,
                old=old,
                new=new,
                reason=reason,
            )
        )

    def ask(self, slot: str, text: str, options: Sequence[str]) -> None:
        self.questions.append(
            Question(id=f"q{len(self.questions) + 1}", text=text, options=list(options), slot=slot)
        )

    def _sensors(self, action: Action, check: CheckName, types: tuple[str, ...]) -> None:
        relevant = [s for s in self.world.sensors if set(s.monitors) & set(types)]
        if not relevant:
            self.check(
                action,
                check,
                False,
                f"no sensor monitors {'/'.join(types)}: nothing could watch this step",
            )
            return
        for sensor in relevant:
            stale = (
                sensor.last_seen is not None
                and self.world.now - sensor.last_seen > sensor.stale_after_s
            )
            if sensor.status != "ok" or stale:
                why = (
                    f"is {sensor.status}"
                    if sensor.status != "ok"
                    else (
                        f"last reported {self.world.now - (sensor.last_seen or 0):.1f} s ago "
                        f"(stale after {sensor.stale_after_s} s)"
                    )
                )
                self.check(
                    action, check, False, f"sensor {sensor.name} {why}", evidence=[sensor.name]
                )


def _plain(value: Any) -> float | str | None:
    if value is None or isinstance(value, str):
        return value
    if isinstance(value, bool):
        return str(value).lower()
    if isinstance(value, int | float):
        return round(float(value), 4)
    return str(value)


def velocity_of(action: Action) -> float | None:
    for group in (action.parameters, action.safety):
        for key in ("velocity_mps", "max_velocity_mps", "speed_mps"):
            if (value := number(group.get(key))) is not None:
                return value
    return None
