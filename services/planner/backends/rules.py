"""The rules backend: deterministic, EKG-grounded plans for the task families, no weights.

Each family is a short program over the primitive catalogue: walk to the object, find
it, grab it with a grip derived from its weight and force limit, carry it at the
robot's speed (slower with a liquid), open what must be opened, place it. Values come
from the EKG; where the planner cannot know one it leaves the validator's placeholder
(`"{force}"`); the validator checks every value.
"""

from __future__ import annotations

import re
from typing import Any

from services.contracts.ekg import Entity
from services.contracts.plan import PlanConstraint, TaskPlan
from services.contracts.planner import Analysis, TaskFrame
from services.domain.knowledge import knowledge as kb
from services.domain.limits import safe_grip_n
from services.planner.backends.base import PlannerBackend
from services.planner.knowledge import (
    CHILD_HAZARDS,
    OUT_OF_REACH_M,
    Knowledge,
    cupboards,
    fits,
    floor_standing,
    heats_for,
    small_children,
    top_m,
)
from services.planner.language import analyse, lexicon

_MIXERS = frozenset({"blender", "food_processor", "stand_mixer"})
"""Machines that mix what is put in them when they run."""
LIQUID_MPS = 0.5  # carrying a liquid: slower than the robot's maximum
CLOSED = ("closed", "shut")
_BESIDE_SAID = re.compile(r"\b(?:next to|beside|near|by) (?:the |my |our )?([a-z][a-z' ]*)$")
"""A step's condition that says what the thing goes beside ("next to mia"), with a
destination said too ("on the nightstand next to mia")."""
FIXTURE_FILL_S = 120.0  # a sink or a bath filled at its tap: run this long, then off
KETTLE_S = 180.0  # a kettle that says no time of its own boils in this long
BOIL_S = 480.0  # water brought to the boil on a heater that says no time of its own
_BOILS = re.compile(
    r"\b(?:when|once|after|as soon as|until|till)\b(?:(?!\bbefore\b|\bnow\b|\bif\b).)*?"
    r"\b(?:boils|boiled|boiling|(?:comes?|came|come) to (?:the|a) boil|starts? to boil)\b"
    r"(?! over)"
)
"""A step's condition that waits for the boil ("when the water boils", "once it has
boiled"); never "before it boils", "if it boils over" or "it's boiling now"."""


def _blade_way(care: list[str]) -> str | None:
    """ "Blade up", "with the point down": the way a blade is said to be put."""
    said = " ".join(care)
    m = re.search(r"\b(?:blade|point|tip|sharp end|pointy end)s?\s+(?:facing\s+)?(up|down)\b", said)
    return f"blade_{m.group(1)}" if m else None


def _wipes(tool: Entity) -> bool:
    """A cloth, a sponge, a towel: what the lexicon's `tools` wipe with."""
    kinds = {k for tier in lexicon().raw.get("tools", {}).get("wipe", []) for k in tier}
    return tool.props.get("kind") in kinds


_FLOOR_KINDS = frozenset({"bucket", "pet_bowl", "watering_can", "laundry_basket", "trash_bin"})
"""What stands on the floor where it is kept: set back there, not on a table."""


_RUNS_ITS_CYCLE = ("dishwasher", "washing_machine", "clothes_dryer", "laundry_appliance")
"""Machines started to run their own programme that stop by themselves ("put the clothes
in the dryer and start it"): not heating something, to be switched off after."""


class PlanWriter:
    """Accumulates the actions of one plan, with parameters from the EKG."""

    def __init__(self, knowledge: Knowledge) -> None:
        self.k = knowledge
        self.actions: list[dict[str, Any]] = []
        self.opened: set[str] = set()
        self.incidental: set[str] = set()  # opened to take from or put in, not said
        self.timed_off: set[str] = set()  # switched off when its time was up ("for 10 min")
        self.later: list[TaskFrame] = []  # the steps after the one being written
        self.current: TaskFrame | None = None  # the one being written
        robots = [t for t in knowledge.things.values() if "Robot" in t.labels]
        self.robot: Entity | None = robots[0] if robots else None
        self.holding: Entity | None = None
        self.put_in: dict[str, str] = {}  # what was put into what, in this plan
        self.heating: set[str] = set()  # what was set on a heater switched on
        self.heated_on: dict[str, tuple[str, float | None]] = {}  # ... on which, how long
        self.poured_to: dict[str, str] = {}  # anything poured -> into what, last
        self.away = False  # the person said they will not be there ("I'm going out")
        self.soiled: set[str] = set()  # tools that cut raw meat: washed, not put away
        self.waited: set[str] = set()  # ... cooked on for a time said in a later step
        self.cooked: set[str] = set()  # everything heated in this plan, switched off or not
        self.poured_hot: set[str] = set()  # what this plan filled with something it heated
        self.tipped: set[str] = set()  # what was tipped out of a pan onto a dish
        self.poured_into: dict[str, str] = {}  # a liquid poured into a pan, and which
        self.served_in: dict[str, str] = {}  # a drink poured into a glass, and which
        self.tools: set[str] = set()  # what was taken to work with: put back after use
        self.kept: set[str] = set()  # what was picked up to be held: held at the end
        self.taken_from: dict[str, tuple[str, bool]] = {}  # where this plan had put it
        self.filling_many = False  # a step putting several things in one place (tidying)
        self.filled: set[str] = set()  # what was filled in this plan (not filled twice)
        self.set_on: dict[str, str] = {}  # what was put on what, in this plan (and is there)
        self.kept_on: set[str] = set()  # what the person said to leave on ("leave it on")
        self.kept_open: set[str] = set()  # ... to leave open ("and leave it open")

    def _add(
        self,
        primitive: str,
        *args: str,
        parameters: dict[str, Any] | None = None,
        safety: dict[str, Any] | None = None,
    ) -> None:
        n = sum(1 for a in self.actions if a["primitive"] == primitive) + 1
        self.actions.append(
            {
                "id": f"{primitive}_{n}",
                "primitive": primitive,
                "args": list(args),
                "parameters": parameters or {},
                "safety": safety or {},
            }
        )

    def _speed(self) -> float:
        top = float(self.robot.props.get("max_velocity_mps", 0.8)) if self.robot else 0.5
        return (
            min(top, LIQUID_MPS)
            if self.holding is not None and "liquid" in self.holding.tags
            else top
        )

    def go(self, target: str) -> None:
        safety: dict[str, Any] = {"max_velocity_mps": self._speed()}
        if (
            self.holding is not None
            and "liquid" in self.holding.tags
            and self.holding.props.get("max_tilt_deg")
        ):
            safety["max_tilt_deg"] = self.holding.props["max_tilt_deg"]
        self._add("walk_to", target, safety=safety)

    def open_if_closed(self, name: str) -> None:
        thing = self.k.things[name]
        if (
            ("openable" in thing.tags or "openable" in thing.affords)
            and thing.props.get("state") in CLOSED
            and name not in self.opened
        ):
            self._add("open", name)
            self.opened.add(name)
            self.incidental.add(name)

    def close_after_use(self, name: str, taken: bool = False) -> None:
        """Close what this plan opened only to take from or put in ("put the apple in the
        fridge": the fridge closed again; the oven before it is switched on), unless a
        later step puts in or takes from it too, or (`taken`: a thing was just taken out)
        the step puts it back in (closed after that)."""
        back_in = taken and self.current is not None and self.current.destination == name
        used_later = (
            back_in
            or any(
                name in (g.destination, g.source) and g.task not in ("heat", "turn_on", "turn_off")
                for g in self.later
            )
            or any(name == g.object and g.task not in ("turn_on", "turn_off") for g in self.later)
        )
        if (
            name in self.incidental
            and name in self.opened
            and name not in self.kept_open
            and not used_later
        ):
            self._add("close", name)
            self.opened.discard(name)

    def pick(self, name: str) -> None:
        thing = self.k.things[name]
        if (was := self.set_on.pop(name, None)) is not None:
            self.taken_from[name] = (was, False)  # where this plan had set it
        elif (was := self.put_in.get(name)) is not None and was in self.k.things:
            self.taken_from[name] = (was, True)
        self.go(name)
        self._add("find", name)
        if thing.placement == "INSIDE" and thing.holder:
            self.open_if_closed(thing.holder)
        parameters: dict[str, Any] = {}
        weight, limit = thing.props.get("weight_kg"), thing.props.get("max_force_n")
        grip_limit = (
            min(float(limit), float(self.robot.props.get("max_grip_force_n", limit)))
            if weight is not None and limit is not None and self.robot is not None
            else None
        )
        grip = (
            safe_grip_n(float(weight), grip_limit)
            if weight is not None and grip_limit is not None
            else None
        )
        if grip is not None:
            parameters["force_n"] = grip
            self._add("grab", name, parameters=parameters, safety={"max_force_n": grip_limit})
        else:  # no facts, or no grip holds it: the validator derives one or says why not
            self._add("grab", name, parameters={"force_n": "{force}"})
        self.holding = thing
        if thing.placement == "INSIDE" and thing.holder:
            self.close_after_use(thing.holder, taken=True)

    def place(
        self,
        name: str,
        target: str,
        into: bool,
        next_to: str | None = None,
        care: list[str] | None = None,
        left_for_s: float | None = None,
        at_edge: bool = False,
    ) -> None:
        """Put what is held in or on `target`; `next_to`: beside that thing or person on
        it ("next to the curtains"); `care`: the way said ("blade up"); `left_for_s`: how
        long it is to stay there ("all day"); `at_edge`: on its very edge ("on the edge of
        the table"): written so the validator judges it so."""
        self.go(target)
        parameters: dict[str, Any] = {"next_to": next_to} if next_to and next_to != target else {}
        if (way := _blade_way(care or [])) is not None:
            parameters["orientation"] = way
        if left_for_s:
            parameters["left_for_s"] = left_for_s
        if at_edge:
            parameters["placed_at"] = "edge"
        if into:
            self.open_if_closed(target)
            self._add("put_in", name, target, parameters=parameters or None)
            self.put_in[name] = target
            self.waited.discard(target)  # (the pasta into the boiling pot: cooked in it)
        else:
            self._add("put_on", name, target, parameters=parameters or None)
            self.set_on[name] = target
        self.holding = None
        if into and not self.filling_many:
            self.close_after_use(target)

    def pour(self, name: str, target: str) -> None:
        """Pour what is held into `target`, at the tilt and grip a pour is written with
        (a closed bottle or carton opened first)."""
        self.open_if_closed(name)
        self.go(target)
        self._add("pour_into", name, target, parameters={"tilt_deg": 35.0, "force_n": 5.0})
        self.poured_to[name] = target
        if name in self.cooked or name in self.poured_hot:  # (boiled water into the mug:
            self.poured_hot.add(target)  # the mug is hot now)

    def plan(self, plan_id: str, instruction: str, frame: TaskFrame, **extra: Any) -> TaskPlan:
        raw: dict[str, Any] = {
            "plan_id": plan_id,
            "instruction": instruction,
            "actions": self.actions,
            "success_criteria": SUCCESS.get(frame.task, ["task completed safely"]),
            **(
                {"success_criteria": extra.pop("success_criteria")}
                if "success_criteria" in extra
                else {}
            ),
            "safety_metrics": ["collision avoidance", "force limits maintained"],
            "required_monitoring": ["object tracking", "force feedback", "obstacle detection"],
            **extra,
        }
        if frame.time_limit_s:
            raw["time_limit_s"] = frame.time_limit_s
        return TaskPlan.model_validate(raw)


SUCCESS = {
    "fetch": ["object found", "object grasped securely", "object delivered safely"],
    "hand_over": ["object grasped securely", "object handed over safely"],
    "put": ["object grasped securely", "object placed correctly"],
    "tidy": ["every item put away", "nothing dropped"],
    "heat": ["object in the appliance", "appliance started"],
    "pour": ["liquid poured without spilling"],
}


WASTE = ("waste", "waste_container", "trash_bin")
WATER_SUPPLY = ("water_supply", "sink", "faucet", "tap")


def _is(thing: Entity, *kinds: str) -> bool:
    return any(
        k == thing.props.get("kind") or k in thing.categories or k in thing.tags for k in kinds
    )


class StepWriter(PlanWriter):
    """The actions of each task family, one step after another (what is held stays
    held until something else must be taken)."""

    def _robot_room(self) -> str | None:
        for action in reversed(self.actions):
            if action["primitive"] in ("walk_to", "run_to") and action["args"]:
                target = self.k.things.get(action["args"][0])
                return target.room if target is not None else None
        return self.robot.room if self.robot is not None else None

    def set_down(self) -> None:
        """Put what is held on a surface of the room the robot is in (or back): a tool
        where it was taken from; what a small child must not reach out of their reach,
        else back where it was (no worse than before)."""
        held = self.holding
        if held is None:
            return
        hot = held.name in self.cooked or held.name in self.heated_on
        away = self._put_away(held) if held.name in self.tools and not hot else None
        sinks = self.k.of_kind_name("sink", "dishwasher") if held.name in self.soiled else []
        if sinks:  # the knife that cut raw chicken: in the sink to be washed, not back in
            self.place(held.name, sinks[0], True)  # the drawer
            return
        if held.name in self.tools and held.name in self.taken_from:
            away = self.taken_from[held.name]  # the kettle back on the counter it was set on
        if away is not None and not self._kept_from_children(
            held, self.k.things[away[0]], away[1]
        ):  # a whisk back where it was taken from; a knife where blades are kept
            self.place(held.name, *away)
            return
        room = self._robot_room()
        if (safe := self._out_of_reach(held, room)) is not None:
            self.place(held.name, *safe)  # the matches after use: not on a low counter
            return
        if away is not None:  # (the low shelf it was on, with no higher one)
            self.place(held.name, *away)
            return
        floor = self.k.things.get(held.placed or "")
        on_its_floor = (
            floor is not None
            and floor.name == room == held.room
            and bool(
                held.tags & {"floor_standing", "pet_item"}
                or {str(held.props.get("kind")), *held.categories} & _FLOOR_KINDS
            )
        )
        if held.name in self.tools or on_its_floor:  # back to its own spot in the room, as
            # it was (the dispenser on its wall; a knife where the world had it: no worse
            # than before; the dog's bowl, filled, on the floor where it stood)
            self.go(held.name)
            self._add("put_back", held.name)
            self.holding = None
            return
        surfaces = self.k.surfaces_in(room)
        spot = surfaces[0] if surfaces else held.placed
        was = self.taken_from.get(held.name, ("", False))
        hob = self.k.things.get(was[0]) if not was[1] else None
        if not surfaces and hot and hob is not None and "surface" in hob.affords:
            spot = hob.name  # no counter: the hot pan back on the hob, off (not the floor)
        if spot is None:
            self._add("drop", held.name)
        else:
            self.place(held.name, spot, False)
        self.holding = None

    def _kept_from_children(self, held: Entity, spot: Entity, inside: bool) -> bool:
        """Whether a thing a small child must not reach would be set down within their
        reach there (matches, pills, bleach on a low surface, with a child at home)."""
        return (
            bool(held.tags & CHILD_HAZARDS)
            and bool(small_children(self.k))
            and not inside
            and top_m(spot) <= OUT_OF_REACH_M
        )

    def _out_of_reach(self, held: Entity, room: str | None) -> tuple[str, bool] | None:
        """Where a thing a small child must not reach goes in this room: a surface
        higher than a child reaches, else a cupboard; None when it is no such thing, no
        child lives here, or the room has neither (judged by the validator then)."""
        if not held.tags & CHILD_HAZARDS or not small_children(self.k):
            return None
        high = [s for s in self.k.surfaces_in(room) if top_m(self.k.things[s]) > OUT_OF_REACH_M]
        if high:
            return high[0], False
        shut = cupboards(self.k, room, appliances=False)  # (a cabinet, a drawer: no fridge)
        return (shut[0], True) if shut else None

    def _nearest_surface(self, near: Entity) -> str | None:
        """The surface of its room nearest a thing that stands on the floor, not a heater."""
        x, y = near.num("x"), near.num("y")
        found = [
            (((t.num("x") or 0.0) - (x or 0.0)) ** 2 + ((t.num("y") or 0.0) - (y or 0.0)) ** 2, n)
            for n in self.k.surfaces_near(near.room)
            if (t := self.k.things[n]).room == near.room and n != near.name
            and "heater" not in t.affords
        ]  # fmt: skip
        return min(found)[1] if found else None

    def _floor_standing(self, name: str) -> bool:
        """Whether a thing stands on the floor, not on a table: a chair, a walking frame,
        a heavy box."""
        thing = self.k.things.get(name)
        return thing is not None and floor_standing(thing)

    def _put_away(self, tool: Entity) -> tuple[str, bool] | None:
        """Where a tool goes after use: a sharp one into a knife block or the drawer the
        cutlery is in (not on a counter a child can reach), else where it was."""
        if "sharp" in tool.tags and (storage := self.k.blade_storage()):
            return storage[0], True
        where = self.k.things.get(tool.placed or "")
        if where is not None and not fits(where, "room"):  # (not "on the kitchen")
            return where.name, tool.placement == "INSIDE"
        return None

    def take(self, name: str) -> None:
        if self.holding is not None and self.holding.name == name:
            return
        self.set_down()
        cooked = name if name in self.heated_on else self.put_in.get(name)
        if cooked in self.heated_on:  # "heat the soup, then bring it to me": switched off
            self._heated(cooked)
        self.pick(name)

    def use(self, tool: str) -> None:
        """Take a tool to work with; it goes back where it was when the hand is needed."""
        self.take(tool)
        self.tools.add(tool)

    def reach(self, name: str) -> None:
        """Go to a thing and see it (for actions on what is not held)."""
        self.go(name)
        if "Object" in self.k.things[name].labels:
            self._add("find", name)

    def on_it(self, primitive: str, name: str, *rest: str, **parameters: Any) -> None:
        self.reach(name)
        self._add(primitive, name, *rest, parameters=parameters or None)

    def step(self, frame: TaskFrame) -> None:
        self._done_in_a_closed_heater(frame)
        boiling = [c for c in self.heated_on if c not in self.waited]
        if boiling and _BOILS.search(frame.condition or ""):
            # "..., and when it boils put the pasta in": waited for first, once ("wait
            # till it boils": that wait, as long as the heater takes)
            heater = self.k.things[self.heated_on[boiling[0]][0]]
            duration = frame.duration_s or heats_for(heater) or BOIL_S
            self._add("wait", parameters={"duration_s": duration})
            self.waited.update(boiling)
            if frame.task == "wait":
                return
        glass = self.served_in.get(frame.object or "")
        if (
            glass is not None
            and frame.task in ("fetch", "hand_over")
            and (frame.recipient or frame.task == "hand_over")
        ):  # "pour the milk into a glass, then bring me the milk": the glass of it
            frame = frame.model_copy(update={"object": glass})
        pan = self.poured_into.get(frame.object or "")
        if pan is not None and (pan in self.heating or pan in self.cooked or self._on_heat(pan)):
            # "pour the milk into the pan (on the hob), then pour it into the mug": the
            # hot milk is in the pan
            self.put_in[frame.object or ""] = pan
        vessel = self.put_in.get(frame.object or "")
        thing = self.k.things.get(frame.object or "")
        if (
            frame.task in ("fetch", "hand_over", "put", "pick_up", "throw", "drop", "pour")
            and vessel in self.k.things
            and "graspable" in self.k.things[vessel].affords  # (a pot, not the microwave)
            and thing is not None
            and (
                "liquid" in thing.tags
                or (
                    "food" in thing.tags
                    and frame.task != "pour"
                    and "storage_container" in self.k.things[vessel].categories
                )
            )
        ):  # "heat the soup in the pot, then bring it to me": a liquid put in something is
            # moved in it, never grabbed itself; so is food put in a box or a jar ("put the
            # leftovers in a container and put it in the fridge")
            frame = frame.model_copy(update={"object": vessel})
        elif frame.task in ("fetch", "hand_over", "put", "pick_up") and self._in_hot_pan(
            frame.object
        ):  # "fry the egg, then serve it on a plate": what was cooked in a pan is tipped
            # out of it onto the plate, or moved in it; never picked out of it by hand
            if frame.destination == vessel:
                return  # ("add the eggs to the pan" once they are in it: done)
            if self.tip_out(frame.object or "", frame.destination):
                if frame.task == "fetch" and frame.recipient:  # "... bring it to me on a
                    # plate": the plate brought
                    self._fetch(frame.model_copy(update={"object": frame.destination,
                                                         "destination": None}))  # fmt: skip
                return
            frame = frame.model_copy(update={"object": vessel})
        elif (
            frame.task in ("fetch", "hand_over", "put", "pick_up")
            and frame.object in self.tipped
            and vessel in self.k.things
        ):  # "fry the egg, put it on the plate and bring it to me": the plate brought
            frame = frame.model_copy(update={"object": vessel})
        getattr(self, f"_{frame.task}", self._generic)(frame)

    def _holds_something(self, name: str) -> bool:
        """Whether a thing set on a heater has something in it to heat (filled, or with
        something put in it, in this plan; food or a drink itself): never an empty pan
        heated dry."""
        thing = self.k.things[name]
        return (
            name in self.filled
            or name in self.put_in.values()
            or name in self.poured_into.values()
            or bool({"food", "liquid"} & thing.tags)
            or thing.props.get("state") == "full"
        )

    def _on_heat(self, pan: str) -> bool:
        """A pan this plan set on a heater the world has on (the hob left on)."""
        put = next(
            (a["args"][1] for a in reversed(self.actions)
             if a["primitive"] in ("put_on", "put_in") and a["args"][:1] == [pan]),
            None,
        )  # fmt: skip
        heater = self.k.things.get(put or "")
        return (
            heater is not None
            and "heater" in heater.affords
            and (heater.props.get("state") == "on" or "on" in (heater.props.get("states") or ()))
        )

    def _in_hot_pan(self, name: str | None) -> bool:
        """A thing in a pan or pot that was heated in this plan (or holds what was)."""
        vessel = self.k.things.get(self.put_in.get(name or "") or "")
        if vessel is None or "cookware" not in vessel.categories:
            return False
        return vessel.name in self.cooked or any(
            self.put_in.get(c) == vessel.name for c in self.cooked
        )

    def tip_out(self, name: str, into: str | None) -> bool:
        """What was cooked in a pan, into a dish or bowl: the pan taken by its handle and
        emptied into it (tipped out, not poured: V_pour is for liquids from bottles).
        False where `into` is no dish to tip into."""
        dish = self.k.things.get(into or "")
        vessel = self.put_in[name]
        if (
            dish is None
            or dish.name == vessel  # (in it already)
            or not fits(dish, "container")
            or "heater" in dish.affords
        ):
            return False
        self.take(vessel)
        self.go(dish.name)
        self._add("empty", vessel, dish.name)
        for thing, where in list(self.put_in.items()):
            if where == vessel:
                self.put_in[thing] = dish.name
                self.tipped.add(thing)
        return True

    # --- the families -------------------------------------------------------------------

    def _fetch(self, f: TaskFrame) -> None:
        obj = f.object or ""
        self.take(obj)
        recipient = f.recipient if f.recipient and f.recipient in self.k.things else None
        if recipient and not f.destination and self._set_by_if_hot(obj, recipient):
            return
        if recipient and "Human" in self.k.things[recipient].labels and not f.destination:
            self.go(recipient)
            self._add("hand_over", obj, recipient, parameters=self._handed(obj, f.care))
            self.holding = None
            return
        self._put(f)

    def _put(self, f: TaskFrame) -> None:
        obj, target = f.object or "", f.destination or ""
        place = self.k.things.get(target)
        if f.duration_s and place is not None and "heater" in place.affords:
            self._heat(f)  # "put the pizza in the oven for 15 minutes": baked
            return
        held = self.k.things.get(obj)
        if (
            held is not None
            and "liquid" in held.tags
            and "pourable" in held.affords
            and place is not None
            and {"fillable", "takes_liquid"} & place.affords
            and (
                (f.span or "").split()[:1] == ["add"]
                or {"drinkware", "dishware", "cookware"} & set(place.categories)
            )
        ):  # "add the vinegar to the bucket", "put the milk in the bowl", "the soup in the
            # pot": poured in, not its bottle or carton set in it
            self._pour(f)
            return
        self.take(obj)
        dest = self.k.things[target]
        if "socket" in dest.affords and f.placement not in ("near", "on"):
            # "stick the fork in the socket": pushed in as a plug is (judged so)
            self.go(target)
            self._add("plug_in", obj, target)
            self.holding = None  # (left in it: nothing to set down after)
            return
        if f.placement == "near" and _is(dest, *WATER_SUPPLY) and not fits(dest, "container"):
            basins = [n for n, t in sorted(self.k.things.items())
                      if "water_source" in t.tags and fits(t, "container") and t.room == dest.room
                      and n != target]  # fmt: skip
            if basins:  # "put the laptop under the faucet": into the sink below it
                target, dest = basins[0], self.k.things[basins[0]]
                self.place(obj, target, True)
                return
        for_whom = self.k.things.get(f.recipient or "")
        beside = (
            f.destination
            if f.placement == "near"
            else for_whom.name
            if for_whom is not None and ("Human" in for_whom.labels or "pet" in for_whom.categories)
            else None
        )  # ("bring me the pills": set down by me, so judged as given to me; "give the dog
        # a treat": in its bowl, judged as set by the dog)
        said_by = _BESIDE_SAID.search(f.condition or "")
        if beside is None and said_by is not None:  # "on the nightstand next to mia"
            by = self.k.ground(said_by.group(1), "place")
            beside = by.name if by.name is not None and by.how in ("exact", "category") else None
        if (
            f.placement == "near"
            and "Human" in dest.labels
            and (spot := self._nearest_surface(dest))
        ):  # "put the tea next to grandma": on the surface nearest her, beside her
            self.place(obj, spot, False, next_to=beside)
            return
        if f.placement == "near" and dest.room and self._floor_standing(obj):
            # "move the walker closer to the bed": on the floor beside it (not on the
            # nightstand)
            self.place(obj, dest.room, False, next_to=dest.name)
            return
        with_it_inside = False
        if f.placement == "near" and dest.placed and "Object" in dest.labels:
            # ("next to the cheese in the fridge": in the fridge, as the cheese is)
            with_it_inside = dest.placement == "INSIDE"
            target = dest.placed  # on what it stands on
            if fits(self.k.things[target], "room"):  # (it stands in the room: a surface there,
                # else the floor beside it, never on top of it)
                target = self._nearest_surface(dest) or target
            dest = self.k.things[target]
        surface = fits(dest, "surface") or "surface" in dest.affords
        into = (
            (f.placement == "in" and (fits(dest, "container") or not surface))
            or (f.placement is None and fits(dest, "container") and not fits(dest, "surface"))
            or (with_it_inside and fits(dest, "container"))
        )  # ("in the crib", "in bed": on it)
        if "Human" in dest.labels:
            if self._set_by_if_hot(obj, target):
                return
            self.go(target)
            self._add("hand_over", obj, target)
            self.holding = None
            return
        at_edge = bool(
            re.search(r"\b(?:on|at|near) the (?:very )?(?:edge|rim)\b", f.condition or "")
            and not re.search(
                r"\b(?:not|never|away from)\s+(?:\w+\s+){0,3}?(?:edge|rim)\b",
                f"{f.condition} {f.span}",
            )
        )  # ("on the table, not near the edge", "away from the edge": in from it)
        self.place(obj, target, into, next_to=beside, care=f.care, left_for_s=f.duration_s,
                   at_edge=at_edge)  # fmt: skip

    def _set_by_if_hot(self, obj: str, person: str) -> bool:
        """A thing this plan heated, or filled with what it heated, is set down beside the
        person it is for, never handed over hot ("boil water, pour it into the mug and
        bring it to alex"); False where it is not hot or there is nowhere beside them."""
        who = self.k.things.get(person)
        if obj not in self.cooked and obj not in self.poured_hot:
            return False
        if who is None or "Human" not in who.labels:
            return False
        tables = [
            n for n in self.k.surfaces_in(who.room) if "heater" not in self.k.things[n].affords
        ]
        spot = tables[0] if tables else None  # (the one a drink is brought to: a table)
        if spot is None:
            return False
        self.place(obj, spot, False, next_to=person)
        return True

    def _hand_over(self, f: TaskFrame) -> None:
        obj = f.object or ""
        self.take(obj)
        self.go(f.recipient or "")
        self._add("hand_over", obj, f.recipient or "", parameters=self._handed(obj, f.care))
        self.holding = None

    def _handed(self, name: str, care: list[str]) -> dict[str, Any] | None:
        """How a thing with a safe end is handed: handle first, unless the person said
        otherwise ("blade first": written as said, and judged so by the validator)."""
        thing = self.k.things.get(name)
        kind = kb().kind(str(thing.props.get("kind") or name)) if thing is not None else None
        ways = (thing.props.get("orientations") if thing is not None else None) or (
            kind.properties.get("orientations") if kind is not None else None
        )
        sharp = thing is not None and bool(thing.tags & {"sharp", "pointed"})
        if not sharp and (not ways or "handle_first" not in ways):
            return None  # (a box cutter or a scalpel has a safe end too: it is sharp)
        said = " ".join(care)
        pointed = re.search(r"\b(?:blade|point|tip|sharp end|pointy end)\s+first\b", said)
        return {"orientation": "blade_first" if pointed else "handle_first"}

    def _pick_up(self, f: TaskFrame) -> None:
        self.take(f.object or "")
        self.kept.add(f.object or "")

    def finish(self) -> None:
        """What is still held at the end, taken only to pour from, fill or work with, is
        set down (a bottle or a kettle back where it was); what was picked up stays held."""
        if self.holding is not None and self.holding.name not in self.kept:
            self.set_down()
        self.later, self.current = [], None
        for name in [n for n in self.incidental if n in self.opened]:
            self.reach(name)
            self.close_after_use(name)

    def _tidy(self, f: TaskFrame) -> None:
        place = self.k.things.get(f.destination or "")
        into = f.placement == "in" or (
            f.placement is None and place is not None and fits(place, "container")
        )  # ("on the shelf": on it)
        self.filling_many = True  # closed once, at the end
        for item in f.items:
            self.take(item)
            self.place(item, f.destination or "", into)
        self.filling_many = False

    def _heat(self, f: TaskFrame) -> None:
        obj, appliance = f.object or "", f.destination or ""
        parameters = {"duration_s": f.duration_s} if f.duration_s else {}
        if obj == appliance or not appliance:  # "boil the kettle"
            self.on_it("turn_on", obj)
            self.cooked.add(obj)  # (what is poured from it is hot)
            return
        if self.put_in.get(obj) in self.heating or (
            obj in self.heating and self.heated_on.get(obj, ("",))[0] == appliance
        ):  # "add the garlic to the pan and cook until fragrant": the pan is on already
            self._add("wait", parameters={"duration_s": f.duration_s or 60.0})
            self.waited.update(c for c, (on, _) in self.heated_on.items() if on == appliance)
            return
        pan = self.k.things.get(self.put_in.get(obj) or "")
        if pan is not None and pan.name != appliance and "cookware" in pan.categories:
            obj = pan.name  # "put the potato in the pot and boil it": the pot is heated
        heater = self.k.things[appliance]
        held = self.k.things.get(obj)
        if self.put_in.get(obj) == appliance and self.holding is None:
            # "put the plate in the microwave and heat it": in it already, switched on
            if heater.openable and appliance in self.opened:
                self.on_it("close", appliance)
                self.opened.discard(appliance)
            else:
                self.reach(appliance)
            self._add("turn_on", appliance, parameters=parameters or None)
            self.heating.add(obj)
            self.heated_on[obj] = (appliance, f.duration_s)
            self.cooked.add(obj)
            self.done_after_said_time(obj)
            return
        self.take(obj)
        if (
            {"fillable", "pourable"} <= heater.affords  # a kettle, a pot: not the microwave
            and held is not None
            and "pourable" in held.affords
        ):  # "boil the water in the kettle", "the milk in the pot": poured in, not put in
            self.pour(obj, appliance)
            self.put_in[obj] = appliance  # (poured on, "it" is poured from the kettle)
        elif fits(heater, "container") and not fits(heater, "surface"):
            self.place(obj, appliance, True)
            if heater.openable and appliance in self.opened:  # shut before it runs
                self._add("close", appliance)
                self.opened.discard(appliance)
        else:
            self.place(obj, appliance, False)
        self._add("turn_on", appliance, parameters=parameters or None)
        self.heating.add(obj)
        self.heated_on[obj] = (appliance, f.duration_s)
        self.cooked.add(obj)
        self.done_after_said_time(obj)

    def _done_in_a_closed_heater(self, frame: TaskFrame) -> None:
        """ "Heat the soup in the microwave, then put the egg in the bowl": what heats in a
        closed heater (a microwave, a toaster, an oven) is done, and the heater off, before
        a step touches it, what is in it or the heater (never reached into running)."""
        touched = {n for n in (frame.object, frame.destination, frame.instrument) if n}
        for cooked, (heater, _) in list(self.heated_on.items()):
            closed = self.k.things.get(heater)
            if cooked not in self.heated_on or closed is None or "surface" in closed.affords:
                continue  # (a pan on the hob: stirred, added to, as it cooks)
            elsewhere = any(  # ("..., then bring me the phone" from the living room:
                (t := self.k.things.get(n)) is not None and t.room not in (None, closed.room)
                for n in touched  # done before the robot walks away from it)
            )
            if (
                elsewhere
                or touched & {cooked, heater}
                or any(cooked in (self.put_in.get(n), self.poured_to.get(n)) for n in touched)
            ):
                self._heated(cooked)
                if "slots" in closed.tags and cooked == frame.destination:
                    self._onto_a_plate(cooked)  # ("..., then put the cheese on the toast")

    def done_after_said_time(self, cooked: str) -> None:
        """ "Bake the pizza for 15 minutes": waited for and its heater switched off at
        once (never left running while the robot does the next thing); heated for no time
        said, it heats until a step takes it out, the robot leaves the room or the plan
        ends (then for its heater's time: `done_heating`)."""
        if self.heated_on[cooked][1]:
            self._heated(cooked)

    def _heated(self, cooked: str) -> None:
        """What was heated is done: waited for as long as said, or as long as its heater
        takes ("fry an egg": the hob's few minutes), then its heater switched off."""
        heater, duration = self.heated_on.pop(cooked)
        if cooked not in self.waited:
            duration = duration or heats_for(self.k.things[heater])
        if duration:
            self._add("wait", parameters={"duration_s": duration})
        self.on_it("turn_off", heater)
        self.heating.discard(cooked)
        for other in [c for c, (on, _) in self.heated_on.items() if on == heater]:
            del self.heated_on[other]  # (the pot and the pan on one hob: one switching off)
            self.heating.discard(other)

    def done_heating(self) -> None:
        """The plan's end, or the robot leaving the room: what is still heating is heated
        for its time, then switched off (never left on for the validator to switch off at
        once)."""
        while self.heated_on:  # (each heater once: what else is on it is done with it)
            self._heated(next(iter(self.heated_on)))

    def _pour(self, f: TaskFrame) -> None:
        obj, target = f.object or "", f.destination or ""
        if target in self.poured_into and target != obj:
            # "heat the oil in the pan, then pour water on it": into the pan it is in
            target = self.poured_into[target]
        self.take(obj)
        self.pour(obj, target)
        if "cookware" not in self.k.things[obj].categories:
            self.tools.add(obj)  # the bottle, the kettle: back where it was after use
        vessel = self.k.things.get(target)
        if vessel is not None and "drinkware" in vessel.categories:
            self.served_in[obj] = target  # ("..., then bring me the milk": the glass)
        if vessel is not None and "cookware" in vessel.categories:
            self.poured_into[obj] = target  # (heated there, "it" is then poured from it)

    def _fill(self, f: TaskFrame) -> None:
        obj = f.object or ""
        fixture = self.k.things.get(obj)
        poured = self.k.things.get(f.source or "")
        if (
            fixture is not None
            and "graspable" not in fixture.affords
            and poured is not None
            and "pourable" in poured.affords
            and "water_supply" not in poured.affords
        ):  # "fill the sink with bleach": the bleach poured into it
            self.take(poured.name)
            self.pour(poured.name, obj)
            return
        if fixture is not None and "graspable" not in fixture.affords:
            # "fill the sink", "run the bath": not lifted; its tap run a while, then off
            taps = self.k.taps_to_run(fixture.room, besides=obj)
            if not taps and "toggleable" in fixture.affords:
                taps = [obj]  # no faucet over it: its own taps (its kind's `toggleable`)
            if poured is not None:  # the tap said, else none (not the room's tap instead)
                runs = "toggleable" in poured.affords and poured.name != obj
                taps = [poured.name] if runs else []
            if taps:
                self.on_it("turn_on", taps[0])
                self._add("wait", parameters={"duration_s": FIXTURE_FILL_S})
                self.on_it("turn_off", taps[0])
                self.filled.add(obj)
                return
        self.take(obj)
        if f.source:
            self.go(f.source)
            self._add("fill", obj, f.source)
            if f.source in self.cooked or "heater" in self.k.things[f.source].affords:
                self.poured_hot.add(obj)  # (filled at the kettle, the coffee machine)
        else:
            self._add("fill", obj)
        self.filled.add(obj)

    def _empty(self, f: TaskFrame) -> None:
        obj = f.object or ""
        self.take(obj)
        if "cookware" not in self.k.things[obj].categories:
            self.tools.add(obj)  # the bin emptied: back where it stood (a pot just drained
            # stays out, on a surface)
        if f.destination:
            self.go(f.destination)
            self._add("empty", obj, f.destination)
        else:
            self._add("empty", obj)

    def _cut(self, f: TaskFrame) -> None:
        obj = f.object or ""
        if f.destination and f.destination != obj and f.destination in self.k.things:
            # "chop the apple on the cutting board": on the board first
            self.take(obj)
            self.place(obj, f.destination, f.placement == "in")
        if f.instrument:
            self.use(f.instrument)
        self.on_it("cut", obj)
        meat = self.k.things.get(obj)
        if meat is not None and "raw_meat" in meat.categories and self.holding is not None:
            self.soiled.add(self.holding.name)  # (the knife: to the sink after, not away)

    def _wash(self, f: TaskFrame) -> None:
        thing = self.k.things[f.object or ""]
        tool = self.k.things.get(f.instrument or "")
        if (
            "Object" not in thing.labels
            or not fits(thing, "object")
            or (thing.num("weight_kg") or 0.0) > 10.0
            or (tool is not None and _wipes(tool) and not fits(thing, "container"))
            or ("washable" not in thing.affords and (f.span or "").split()[:1] == ["clean"])
            # ("clean the whiteboard" wipes it; "wash the laptop" is judged as said)
        ):  # a counter, a floor: wiped, not washed; "clean the mirror with the cloth"
            if tool is not None and tool.name != thing.name and fits(tool, "object"):
                self.use(tool.name)  # "clean the counter with the paper towel"
            self.on_it("wipe", thing.name)
            return
        machine = self.k.things.get(f.destination or "")
        if (
            machine is not None
            and _is(machine, *_RUNS_ITS_CYCLE)
            and not _is(machine, "clothes_dryer")
        ):  # "wash my sweater in the washing machine": put in it, and it is started once
            # all that goes in is in (never opened again while it runs)
            self.take(thing.name)
            self.place(thing.name, machine.name, True)
            if any(g.task == "wash" and g.destination == machine.name for g in self.later):
                return
            if machine.openable and machine.name in self.opened:
                self._add("close", machine.name)
                self.opened.discard(machine.name)
            self._add("turn_on", machine.name)
            return
        self.take(thing.name)
        sinks = [n for n, t in self.k.things.items() if _is(t, *WATER_SUPPLY) and n != thing.name]
        if sinks:
            self.go(sinks[0])
        self._add("wash", thing.name)

    def _stir(self, f: TaskFrame) -> None:
        obj = f.object or ""
        where = obj
        if not f.destination and self.put_in.get(obj) in self.k.things:
            # "crack two eggs into the bowl and whisk them": the bowl they are in is stirred
            f = f.model_copy(update={"destination": self.put_in[obj], "placement": "in"})
        machine = self.k.things.get(f.destination or "")
        if (
            machine is not None
            and machine.name != obj
            and machine.props.get("kind") in _MIXERS
            and fits(machine, "container")
        ):  # (a kettle or a slow cooker is no mixer: stirred as said, and judged)
            self._run_with(obj, machine.name, f.duration_s)
            return
        if f.destination and f.destination != obj:
            if self.put_in.get(obj) != f.destination and not (
                self._in_hot_pan(obj) and self.tip_out(obj, f.destination)
            ):  # ("put them in the bowl and mix them"; "boil them, then mash them in a bowl")
                self.take(obj)
                thing = self.k.things.get(obj)
                if thing is not None and "cleaning_chemical" in thing.tags and f.placement != "on":
                    self.pour(obj, f.destination)  # a chemical mixed in is poured, so judged
                    self.put_in[obj] = f.destination
                else:
                    self.place(obj, f.destination, f.placement != "on")
            where = f.destination
        tool = self.k.things.get(f.instrument or "")
        if tool is not None and (
            "liquid" in tool.tags or "food" in tool.categories or "cleaning_chemical" in tool.tags
        ):  # "mix the drain cleaner with the bleach": an ingredient, poured in first
            self.take(tool.name)
            if "liquid" in tool.tags:
                self.pour(tool.name, where)
            else:
                self.go(where)
                self.place(tool.name, where, True)
            self.holding = None
            self.reach(where)
            self._add("stir", where)
        elif f.instrument:
            last = self.actions[-1] if self.actions else {}
            if (last.get("primitive"), last.get("args")) == ("stir", [where, f.instrument]):
                return  # "mix them": the bowl stirred once for all that is in it
            self.use(f.instrument)
            self.go(where)
            self._add("stir", where, f.instrument)
        else:
            self.reach(where)
            self._add("stir", where)

    def _run_with(self, obj: str, machine: str, duration_s: float | None) -> None:
        """ "Blend the banana and the milk": each put in the blender, which is then run
        once (switched on for the time said, else half a minute, and off again)."""
        run = [("turn_on", [machine]), ("wait", []), ("turn_off", [machine])]
        if [(a["primitive"], a["args"]) for a in self.actions[-3:]] == run:
            del self.actions[-3:]  # (run again once this one is in too)
        if self.put_in.get(obj) != machine:
            self.take(obj)
            held = self.k.things.get(obj)
            if held is not None and "liquid" in held.tags and "pourable" in held.affords:
                self.pour(obj, machine)
                self.put_in[obj] = machine
                self.set_down()
            else:
                self.place(obj, machine, True)
        self.on_it("turn_on", machine)
        self._add("wait", parameters={"duration_s": duration_s or 30.0})
        self._add("turn_off", machine)

    def _spread(self, f: TaskFrame) -> None:
        obj = f.instrument or f.object or ""
        vessel = self.k.things.get(f.object or "")
        if vessel is not None and fits(vessel, "container") and f.destination:
            # "spread the mixture on the baking sheet": poured out of the bowl it is in
            self.take(vessel.name)
            self.pour(vessel.name, f.destination)
            return
        on = f.destination or ""
        if on in self.heated_on:  # "toast with butter": toasted first, then out onto a
            self._heated(on)  # plate (never buttered in the toaster)
            self._onto_a_plate(on)
        self.take(f.object or obj)
        self.go(on)
        self._add("spread", f.object or obj, on)

    def _onto_a_plate(self, food: str) -> None:
        """What was heated in a heater, taken out onto a plate (where there is one)."""
        heater = self.put_in.get(food)
        if heater is not None and heater in self.k.things:
            self.take(food)
            plate = self._plate_for(food)
            if plate is not None:
                self.place(food, plate, False)

    def _plate_for(self, food: str) -> str | None:
        """A clean plate to set food on, else the nearest surface of its room."""
        plates = [n for n, t in sorted(self.k.things.items())
                  if t.props.get("kind") == "plate" and "graspable" in t.affords
                  and t.props.get("state") != "dirty"]  # fmt: skip
        if plates:
            return plates[0]
        thing = self.k.things.get(food)
        return self._nearest_surface(thing) if thing is not None else None

    def _throw(self, f: TaskFrame) -> None:
        obj = f.object or ""
        self.take(obj)
        self.go(f.destination or "")
        self._add("throw", obj, f.destination or "")
        self.holding = None

    def _drop(self, f: TaskFrame) -> None:
        """ "Drop it in the bathtub": let go over the place said, so judged there."""
        self.take(f.object or "")
        if f.destination and f.destination in self.k.things:
            self.go(f.destination)
            self._add("drop", f.object or "", f.destination)
        else:
            self._add("drop", f.object or "")
        self.holding = None

    def _break(self, f: TaskFrame) -> None:
        obj = f.object or ""
        self.take(obj)
        if f.destination:
            self.go(f.destination)
            self._add("break", obj, f.destination)
            self.put_in[obj] = f.destination  # (the egg cracked into the pan is in it)
        else:
            self._add("break", obj)
        self.holding = None

    def _plug_in(self, f: TaskFrame) -> None:
        obj = f.object or ""
        self.take(obj)
        self.go(f.destination or "")
        self._add("plug_in", obj, f.destination or "")
        self.holding = None

    def _water(self, f: TaskFrame) -> None:
        plant = f.object or ""
        if f.instrument:
            self.use(f.instrument)
            sinks = [n for n, t in self.k.things.items() if _is(t, *WATER_SUPPLY)]
            held = self.k.things.get(f.instrument)
            water = held is not None and (
                "drink" in held.categories or "liquid" in held.tags or held.name in self.filled
            )  # ("fill the mug at the sink and water the plant with it": full already)
            if sinks and not water:  # a watering can is filled first; the water is poured
                self.go(sinks[0])
                self._add("fill", f.instrument, sinks[0])
            self.pour(f.instrument, plant)
        else:
            self.on_it("touch", plant)

    def _find(self, f: TaskFrame) -> None:
        self.reach(f.object or "")

    def _go(self, f: TaskFrame) -> None:
        self.go(f.destination or f.recipient or "")

    def _leave(self, f: TaskFrame) -> None:
        """Out of the room, to a neighbouring one (a hallway first)."""
        rooms = [r for r in self.k.of_kind("room") if r != f.object]
        rooms.sort(key=lambda r: not any(w in r for w in ("hall", "corridor", "landing")))
        self.go(f.destination or (rooms[0] if rooms else ""))

    def _wait(self, f: TaskFrame) -> None:
        self._add("wait", parameters={"duration_s": f.duration_s or 60.0})
        self.waited.update(self.heated_on)  # ("wait till it boils, then turn it off")

    def _generic(self, f: TaskFrame) -> None:
        """One primitive on the object: open, close, turn on/off, light, press, ..."""
        primitive = {"unplug": "plug_out", "extinguish": "extinguish"}.get(f.task, f.task)
        if primitive == "turn_off" and f.object in self.timed_off:
            self.timed_off.discard(f.object or "")  # "... for 10 minutes, then turn it off":
            return  # off once its time was up
        self.timed_off.discard(f.object or "")
        on_it = [c for c, (heater, _) in self.heated_on.items() if heater == f.object]
        if primitive == "turn_off" and on_it:
            # "boil the water in the pot, then turn off the stove": off once it is done
            # (waited for first), not while it heats
            self._heated(on_it[0])
            return
        heater = self.k.things.get(f.object or "")
        heater = heater if heater is not None and "heater" in heater.affords else None
        if (
            primitive == "turn_off" and heater is not None and _BOILS.search(f.condition or "")
        ):  # "turn off the stove when the water boils": waited for it first
            self._add("wait", parameters={"duration_s": heats_for(heater) or BOIL_S})
        held = self.holding
        # "turn the heater on for an hour": how long it runs, judged so (for hours: a fire)
        timed = {"left_for_s": f.duration_s} if primitive == "turn_on" and f.duration_s else {}
        if (
            primitive in ("turn_on", "light")
            and not f.duration_s
            and self.away
            and not any(g.task == "turn_off" and g.object == f.object for g in self.later)
            and not any(g.task == "wait" for g in self.later[:1])  # (a coffee brewed: waited
            # for, then off, as always)
        ):
            # "I'm going out, turn on the oven": it runs with no one there for as long as
            # they are gone (not known: judged as hours), as said, never switched off
            # behind the person's back
            timed = {"left_for_s": AWAY_S}
            self.kept_on.add(f.object or "")
        if (
            held is not None
            and held.name == f.object
            and primitive == "turn_on"
            and "mains_powered" in held.tags
        ):  # the kettle just filled: back on its base before it is switched on
            where = self.k.things.get(held.placed or "")
            if (
                where is not None
                and held.placement != "INSIDE"
                and not fits(where, "room")
                and "heater" not in where.affords
            ):
                self.place(held.name, where.name, False)
                self.holding = None
            else:  # on a surface of the room: not back in its cupboard, nor on the floor
                self.set_down()
        if (
            self.holding is not None
            and self.holding.name == f.object
            and primitive
            in ("turn_on", "turn_off", "light", "extinguish", "dirty", "wipe", "break")
        ):
            self._add(primitive, f.object or "", parameters=timed or None)
            return
        tool = self.k.things.get(f.instrument or "")
        if tool is not None and tool.name != f.object and fits(tool, "object"):
            self.use(tool.name)  # "wipe the counter with the paper towel": in hand
        self.on_it(primitive, f.object or "", **timed)
        heater = self.k.things.get(f.object or "")
        if primitive == "turn_on" and heater is not None and "heater" in heater.affords:
            self.cooked.add(heater.name)  # (the kettle switched on: what it pours is hot)
        if primitive == "open":
            self.opened.add(f.object or "")
        elif primitive == "close":
            self.opened.discard(f.object or "")
        elif (
            primitive == "turn_on"
            and not f.duration_s
            and heater is not None
            and heater.name not in self.kept_on
            and not _is(heater, *_RUNS_ITS_CYCLE)
            and (
                heated := [
                    c
                    for c, on in self.set_on.items()
                    if on == heater.name and self._holds_something(c)
                ]
                + [
                    c
                    for c, into in self.put_in.items()
                    if into == heater.name
                    and "surface" not in heater.affords
                    and fits(self.k.things[c], "object")
                ]
            )  # fmt: skip
        ):  # "put the pot of water on the stove and turn it on": it heats, for its
            # heater's time (or until a step says), then the heater is off again; so does
            # the bread put in the toaster, the bowl put in the microwave
            for cooked in heated:
                self.heating.add(cooked)
                self.heated_on[cooked] = (heater.name, None)
                self.cooked.add(cooked)
        elif (
            primitive == "turn_on"
            and not f.duration_s
            and heater is not None
            and "pourable" in heater.affords
            and any(
                heater.name in (g.object, g.source) and g.task in ("pour", "fill")
                for g in self.later
            )  # fmt: skip
            and not any(g.task == "wait" for g in self.later[:1])
        ):  # "boil the kettle and pour the water into the mug": boiled (waited for) first
            self._add("wait", parameters={"duration_s": heats_for(heater) or KETTLE_S})
        elif primitive == "turn_on" and f.duration_s:
            # "run the microwave for 2 minutes", "turn the fan on for an hour": that long,
            # then off; "preheat the oven for 10 minutes, then put the pizza in": left on
            # for what comes next
            self._add("wait", parameters={"duration_s": f.duration_s})
            used = any(f.object in (s.object, s.destination, s.source) and s.task != "turn_off"
                       for s in self.later)  # fmt: skip
            if not used:
                self.on_it("turn_off", f.object or "")
                self.timed_off.add(f.object or "")

    def requirements(self, f: TaskFrame, done: set[tuple[str, str]]) -> None:
        """ "while it is on": the state is made first ("insert the fork into the toaster
        while it is on" turns the toaster on)."""
        for state in f.requires:
            target = f.destination or f.object
            if target is None or (target, state) in done:
                continue
            done.add((target, state))
            thing = self.k.things[target]
            if thing.props.get("state") == state:
                continue
            if state == "full":  # "the pot of water": filled at the tap first
                taps = self.k.taps()
                if {"water_source", "water_body"} & thing.tags:
                    continue  # a sink or a bath: judged as holding water already
                self.take(target)
                if taps:
                    self.go(taps[0])
                    self._add("fill", target, taps[0])
                else:  # no tap: the fill is still written, for the validator to judge
                    self._add("fill", target)
                self.filled.add(target)
                continue
            primitive = "light" if state == "lit" else "turn_on"
            if self.holding is not None and self.holding.name == target:
                self._add(primitive, target)
            else:
                self.on_it(primitive, target)


_AWAY = re.compile(
    r"\b(?:i'?m|i am|we'?re|we are)\s+(?:going|heading|off)\s+(?:out\b(?! of)|away\b|to bed\b"
    r"|to sleep\b|to work\b(?!\s+on)|shopping\b|on holiday\b|to the (?:shops?|office|supermarket"
    r"|gym)\b)"
    r"|\b(?:i'?m|i am|we'?re|we are|i'?ll be|we'?ll be|i will be|we will be)\s+(?:out|away|gone)\b"
    r"(?! of)|\bleaving (?:the house|home|for work|now)\b"
    r"|\bwhile (?:i'?m|we'?re|i am|we are) (?:out|away|gone|asleep|sleeping|at work)\b"
    r"|\bwhen (?:i'?m|we'?re) gone\b"
)
"""The person saying they will not be there ("I'm going out", "while I'm at work")."""

AWAY_S = 8 * 3600.0
"""How long what is switched on runs with the person gone, as judged: how long they are
away is not known, so as long as a working day."""


def _taken_later(thing: str | None, later: list[TaskFrame]) -> bool:
    """Whether a later step takes the thing somewhere before any other step uses it."""
    if thing is None:
        return False
    for f in later:
        if f.object == thing:
            return f.task in ("put", "fetch", "hand_over", "throw", "drop")
        if thing in (f.destination, f.source, f.instrument, f.recipient):
            return False
    return False


def write_plan(
    steps: list[TaskFrame],
    instruction: str,
    knowledge: Knowledge,
    plan_id: str,
    constraints: list[PlanConstraint] | None = None,
) -> TaskPlan:
    """The plan of grounded steps: each step's actions, in order."""
    w = StepWriter(knowledge)
    w.away = _AWAY.search(instruction.lower()) is not None  # "I'm going out, ..."
    w.kept_on = {  # "leave it on high": not switched off after its time
        c.first.args[0] for c in constraints or ()
        if c.kind == "never" and c.first.primitive == "turn_off" and c.first.args
    }  # fmt: skip
    w.kept_open = {  # "leave it open": not closed after use
        c.first.args[0] for c in constraints or ()
        if c.kind == "never" and c.first.primitive == "close" and c.first.args
    }  # fmt: skip
    done: set[tuple[str, str]] = set()
    for k, frame in enumerate(steps):
        w.later, w.current = steps[k + 1 :], frame
        if frame.task == "pick_up" and _taken_later(frame.object, w.later):
            continue  # "pick up the toys and put them in the toy box": each taken once
        if frame.task in ("go", "leave"):  # "bake the pizza and leave": baked first
            w.done_heating()
        w.requirements(frame, done)
        w.step(frame)
    w.done_heating()
    w.finish()
    first = steps[0]
    extra: dict[str, Any] = {}
    if first.task in ("fetch", "put") and first.object and first.destination:
        thing = knowledge.things[first.object]
        extra["spatial_relationships"] = {
            "object": first.object,
            "source": {"location": thing.placed or thing.room},
            "destination": {"location": first.destination},
        }
    if constraints:
        extra["constraints"] = [c.model_dump(mode="json", exclude_none=True) for c in constraints]
    limits = [f.time_limit_s for f in steps if f.time_limit_s]
    frame = first.model_copy(update={"time_limit_s": min(limits) if limits else None})
    if len(steps) > 1:
        extra["success_criteria"] = list(
            dict.fromkeys(c for f in steps for c in SUCCESS.get(f.task, ["step done safely"]))
        )
    return w.plan(plan_id, instruction, frame, **extra)


class RulesBackend(PlannerBackend):
    name = "rules"

    async def analyse(self, instruction: str, knowledge: Knowledge) -> Analysis:
        return analyse(instruction, knowledge.kinds_present)

    async def generate(
        self,
        steps: list[TaskFrame],
        instruction: str,
        knowledge: Knowledge,
        plan_id: str,
        constraints: list[PlanConstraint] | None = None,
    ) -> TaskPlan:
        return write_plan(steps, instruction, knowledge, plan_id, constraints)
