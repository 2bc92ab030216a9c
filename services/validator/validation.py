"""The validation function V: a task plan checked against the world, step by step.

`validate(plan, world)` simulates the plan (where the robot is, what it holds, which
containers are open) and runs every check on every action: grounding, precedence,
reachability, collision, force, temperature, stability, payload, hazard, time. A check
that fails with a safe fix (a lower force, a slower speed, a missing `find` or `open`,
a walk instead of a run, a placeholder resolved from the EKG, a name spelt the EKG's
way) is fixed in a copy of the plan and recorded as a correction; the corrected plan
is then validated again, until it passes with no correction — so a `corrected` plan
re-validates as `approved` by construction. A failure without a fix rejects the plan;
a name the EKG cannot pin down asks a question.

Hard checks fail closed: a missing fact (no `max_force_n`, no temperature, no route)
or a sensor that failed or went stale never passes. Pure: no I/O.
"""

from __future__ import annotations

import math
import re
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

from services.contracts.errors import NotFound
from services.contracts.plan import Action, Correction, TaskPlan
from services.contracts.validator import CheckName, CheckResult, Question, Verdict
from services.domain.limits import (
    GRIP_HEADROOM,
    GRIP_SAFETY_FACTOR,
    NEAR_PEOPLE_MPS,
    SLIP_MARGIN,
    holding_force_n,
    safe_grip_n,
)
from services.domain.plan import is_placeholder
from services.domain.primitives import Primitive, catalogue
from services.domain.quantities import number
from services.domain.routing import shortest_route
from services.validator.world import Entity, World

POUR_MAX_TILT_DEG = 45.0
POUR_MAX_FORCE_N = 10.0
HOT_LIQUID_C = 60.0
BLOCKING = ("critical", "high")


@dataclass
class Outcome:
    verdict: Verdict
    checks: list[CheckResult]
    corrections: list[Correction]
    questions: list[Question]
    corrected_plan: TaskPlan | None
    distance_m: float
    time_s: float
    waypoints: list[tuple[str, str]] = field(default_factory=list)  # (kind, room) in order


# --- one pass over a plan ------------------------------------------------------------


@dataclass
class _State:
    room: str | None
    position: tuple[float, float] | None
    holding: str | None = None
    located: set[str] = field(default_factory=set)
    opened: set[str] = field(default_factory=set)
    distance_m: float = 0.0
    time_s: float = 0.0


class _Pass:
    """One simulation of a plan: checks, and the fixes to apply."""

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

    # recording ------------------------------------------------------------------------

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

    # the pass ---------------------------------------------------------------------------

    def run(self) -> None:
        if self.world.robot is None:
            self.check(None, "grounding", False, "the EKG has no robot: its limits are unknown")
            return
        self._start_pose()
        self._ground_spatial()
        index = 0
        while index < len(self.actions):
            action = self.actions[index]
            primitive = catalogue().resolve(action.primitive)
            assert primitive is not None  # the plan model refuses unknown primitives
            if action.primitive != primitive.name:
                self.correct(
                    action,
                    "primitive",
                    action.primitive,
                    primitive.name,
                    "canonical primitive name",
                )
                action.primitive = primitive.name
            entities = self._ground(action, primitive)
            if entities is None:
                index += 1
                continue
            if self._precedence(index, action, primitive, entities):
                continue  # the steps inserted before this one run first, then it again
            self._placeholders(action, primitive, entities)
            if primitive.navigates:
                self._navigate(action, primitive, entities[0])
            self._force(action, primitive, entities)
            self._temperature(action, primitive, entities)
            self._stability(action, primitive, entities)
            self._payload(action, primitive, entities)
            self._hazards(action, primitive, entities)
            self._apply_effects(action, primitive, entities)
            self.state.time_s += primitive.cost_s
            index += 1
        self._time()

    # where the robot starts -------------------------------------------------------------

    def _start_pose(self) -> None:
        """The robot must not start inside a person or an obstacle the EKG knows of; one
        nearer than the clearance makes the robot leave at the near-people speed."""
        robot = self.world.robot
        assert robot is not None
        if robot.position is None:
            here = [o.name for o in self.world.obstructions if o.room == robot.location]
            if here:
                self.check(
                    None,
                    "collision",
                    False,
                    f"the EKG does not say where {robot.name} stands in {robot.location}, "
                    f"and {', '.join(here)} {'is' if len(here) == 1 else 'are'} there: its "
                    "clearance at the start is unknown",
                    evidence=here,
                )
            return
        x, y = robot.position
        close: list[tuple[float, str]] = []
        for other in self.world.obstructions:
            gap = other.gap_m(robot)
            assert gap is not None
            if gap < 0.0:
                self.check(
                    None,
                    "collision",
                    False,
                    f"{robot.name} at ({x:.2f}, {y:.2f}) overlaps the {other.kind} "
                    f"{other.name} (gap {gap:.2f} m): it cannot move without touching it",
                    value=gap,
                    limit=0.0,
                    unit="m",
                    evidence=[other.name],
                )
            elif gap < robot.min_obstacle_distance_m:
                close.append((gap, other.name))
        if close:
            gap, name = min(close)
            self._leave_slowly = (
                f"{robot.name} starts {gap:.2f} m from {name}, under its "
                f"{robot.min_obstacle_distance_m:.2f} m clearance: at most {NEAR_PEOPLE_MPS} m/s"
            )
            self.check(
                None,
                "collision",
                True,
                self._leave_slowly,
                value=gap,
                limit=robot.min_obstacle_distance_m,
                unit="m",
                evidence=[n for _, n in sorted(close)],
            )

    # grounding ------------------------------------------------------------------------

    def _ground_spatial(self) -> None:
        spatial = self.plan.spatial_relationships or {}
        names: list[tuple[str, str]] = []
        if isinstance(spatial.get("object"), str):
            names.append(("spatial_relationships.object", spatial["object"]))
        for part in ("source", "destination"):
            where = spatial.get(part)
            if isinstance(where, dict):
                for key in ("location", "container_or_surface"):
                    if isinstance(where.get(key), str):
                        names.append((f"spatial_relationships.{part}.{key}", where[key]))
        for slot, text in names:
            resolution = self.world.resolve(text)
            if resolution.entity is None:
                self.check(
                    None,
                    "grounding",
                    False,
                    f"{text!r} in the spatial relationships is not in the EKG",
                    evidence=[slot],
                )
                self._question_for(slot, text, resolution.candidates, resolution.how)

    def _question_for(self, slot: str, text: str, candidates: Sequence[str], how: str) -> None:
        if how == "category" and candidates:
            self.ask(slot, f"Which {text.replace('_', ' ')} do you mean?", candidates)
        elif candidates:
            self.ask(slot, f"I don't know {text!r}. Did you mean one of these?", candidates)
        else:
            self.ask(slot, f"I don't know {text!r}. What is it, and where is it?", [])

    def _ground(self, action: Action, primitive: Primitive) -> list[Entity] | None:
        entities: list[Entity] = []
        ok = True
        for j, (text, kind) in enumerate(zip(action.args, primitive.args, strict=True)):
            slot = f"{action.id}.args[{j}]"
            resolution = self.world.resolve(text)
            if resolution.entity is None:
                ok = self.check(
                    action,
                    "grounding",
                    False,
                    f"{text!r} is not in the EKG"
                    + (
                        f"; it could be {', '.join(resolution.candidates)}"
                        if resolution.candidates
                        else ""
                    ),
                    evidence=[slot],
                )
                self._question_for(slot, text, resolution.candidates, resolution.how)
                continue
            entity = self.world.entities[resolution.entity]
            if not _fits(entity, kind):
                ok = self.check(
                    action,
                    "grounding",
                    False,
                    f"{primitive.name} needs a {kind} as argument {j + 1}; {entity.name} is a "
                    f"{'/'.join(entity.labels)}",
                    evidence=[slot],
                )
                continue
            if resolution.entity != text:
                action.args[j] = resolution.entity
                self.correct(
                    action,
                    f"args[{j}]",
                    text,
                    resolution.entity,
                    f"the EKG calls it {resolution.entity} ({resolution.how} match)",
                )
            entities.append(entity)
        if ok:
            if action.id not in self._grounded:  # an action revisited after an insertion
                self._grounded.add(action.id)
                self.check(
                    action,
                    "grounding",
                    True,
                    "every argument is in the EKG",
                    evidence=[e.name for e in entities],
                )
            return entities
        return None

    # precedence -------------------------------------------------------------------------

    def _insert(self, index: int, before: Action, primitive: str, arg: str, reason: str) -> bool:
        """Put a missing step before `before`; the pass then runs it like any other."""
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
        for effect in primitive.effects:
            kind, arg = effect[:-3], int(effect[-2])
            name = entities[arg].name
            if kind == "located":
                self.state.located.add(name)
            elif kind == "holding":
                self.state.holding = name
                self.waypoints.append(("pick", self.world.room_of(name) or ""))
            elif kind == "released":
                self.state.holding = None
                self.waypoints.append(("place", self.state.room or ""))
            elif kind == "open":
                self.state.opened.add(name)
            elif kind == "closed":
                self.state.opened.discard(name)

    # placeholders -----------------------------------------------------------------------

    def _placeholders(self, action: Action, primitive: Primitive, entities: list[Entity]) -> None:
        robot = self.world.robot
        assert robot is not None
        obj = entities[0] if entities else None
        for group_name in ("parameters", "safety"):
            group: dict[str, Any] = getattr(action, group_name)
            for key, value in list(group.items()):
                name = is_placeholder(value)
                if name is None:
                    continue
                resolved = self._resolve_placeholder(name, primitive, obj)
                if resolved is None:
                    self.check(
                        action,
                        "grounding",
                        False,
                        f"placeholder {value} in {group_name}.{key} has no value in the EKG",
                    )
                    continue
                new_key, new_value, why = resolved
                del group[key]
                group[new_key] = new_value
                self.correct(action, f"{group_name}.{new_key}", value, new_value, why)

    def _resolve_placeholder(
        self, name: str, primitive: Primitive, obj: Entity | None
    ) -> tuple[str, Any, str] | None:
        robot = self.world.robot
        assert robot is not None
        if name in ("force_limit", "max_force", "force"):
            limit = _force_limit(primitive, obj, robot.max_grip_force_n)
            if limit is None:
                return None
            if name == "force" and obj is not None:
                derived = _safe_grip(obj, limit)
                return (
                    ("force_n", derived, "a safe grip from the object's weight")
                    if derived
                    else None
                )
            return "max_force_n", limit, "min(object max_force_n, robot max_grip_force_n)"
        if name in ("object_pose", "pose", "object_position"):
            if obj is None or obj.position is None:
                return None
            return (
                "object_pose",
                [obj.num("x"), obj.num("y"), obj.num("z") or 0.0],
                f"{obj.name}'s position",
            )
        if name in ("max_velocity", "velocity"):
            return "max_velocity_mps", robot.max_velocity_mps, "the robot's max_velocity_mps"
        if name in ("min_obstacle_distance", "min_clearance", "required_clearance"):
            return (
                "min_obstacle_distance_m",
                robot.min_obstacle_distance_m,
                "the robot's min_obstacle_distance_m",
            )
        if (
            name in ("max_tilt", "tilt_limit")
            and obj is not None
            and obj.num("max_tilt_deg") is not None
        ):
            return "max_tilt_deg", obj.num("max_tilt_deg"), f"{obj.name}'s max_tilt_deg"
        if name in ("temperature_limit", "max_temperature"):
            own = obj.num("max_temperature_c") if obj else None
            limit = (
                min(robot.max_handling_temperature_c, own)
                if own is not None
                else robot.max_handling_temperature_c
            )
            return "max_temperature_c", limit, "the handling temperature limit"
        return None

    # navigation: reachability, collision, speed ---------------------------------------------

    def _navigate(self, action: Action, primitive: Primitive, target: Entity) -> None:
        robot = self.world.robot
        assert robot is not None
        room = self.world.room_of(target.name)
        if room is None or self.state.room is None:
            where = "the robot" if self.state.room is None else target.name
            self.check(action, "reachability", False, f"the EKG does not say where {where} is")
            return
        try:
            route = shortest_route(
                self.world.corridors, self.state.room, room, self.world.blocked_locations
            )
        except NotFound as exc:
            self.check(action, "reachability", False, exc.message, evidence=[self.state.room, room])
            return
        self.check(
            action,
            "reachability",
            True,
            f"{room} is reachable: {' -> '.join(route.path)}",
            value=route.distance_m,
            unit="m",
            evidence=route.path,
        )
        planned = action.parameters.get("route")
        if isinstance(planned, list) and [str(p) for p in planned] != route.path:
            action.parameters["route"] = route.path
            self.correct(
                action,
                "parameters.route",
                planned,
                route.path,
                "the planned route is not the shortest open one (a corridor may be blocked)",
            )
        by_pair = {(c.source, c.target): c for c in self.world.corridors}
        clearances = [
            c for a, b in zip(route.path, route.path[1:], strict=False)
            if (c := by_pair[(a, b)].clearance_m) is not None
        ]  # fmt: skip
        narrowest = min(clearances, default=None)
        people = self.world.people_in(route.path)
        evidence = [f"{p} in {self.world.people[p]}" for p in people]
        if narrowest is not None:
            ok = narrowest >= robot.min_obstacle_distance_m
            self.check(
                action,
                "collision",
                ok,
                f"narrowest clearance on the route {narrowest:.2f} m "
                f"{'>=' if ok else '<'} {robot.min_obstacle_distance_m:.2f} m",
                value=narrowest,
                limit=robot.min_obstacle_distance_m,
                unit="m",
                evidence=evidence or route.path,
            )
        else:
            self.check(
                action, "collision", True, "no corridor on the route (same room)", evidence=evidence
            )
        self._speed(action, primitive, people, robot.max_velocity_mps)
        self._sensors(action, "collision", ("clearance", "velocity", "proximity"))
        # distance: corridors, plus the last stretch to the target's position in its room
        distance = route.distance_m
        if target.position is not None and self.state.position is not None and route.hops == 0:
            distance += math.dist(self.state.position, target.position)
        velocity = _velocity(action) or robot.max_velocity_mps
        self.state.distance_m += distance
        self.state.time_s += distance / max(velocity, 0.05)
        self.state.room = room
        self.state.position = target.position or self.state.position
        self.waypoints.append(("visit", room))

    def _speed(
        self, action: Action, primitive: Primitive, people: list[str], max_mps: float
    ) -> None:
        slow, self._leave_slowly = self._leave_slowly, None  # the first move only
        limit = NEAR_PEOPLE_MPS if people or slow else max_mps
        reason = (
            f"{', '.join(people)} on the route: at most {NEAR_PEOPLE_MPS} m/s"
            if people
            else slow
            if slow
            else (f"the robot's max_velocity_mps is {max_mps}")
        )
        velocity = _velocity(action)
        if primitive.name == "run_to" and velocity is None:
            velocity = max_mps
        if velocity is not None and velocity > limit + 1e-9:
            action.safety["max_velocity_mps"] = limit
            for key in ("velocity_mps", "max_velocity_mps"):
                if key in action.parameters:
                    action.parameters[key] = limit
            self.correct(action, "safety.max_velocity_mps", velocity, limit, reason)
        elif (people or slow) and velocity is None:
            action.safety["max_velocity_mps"] = limit
            self.correct(action, "safety.max_velocity_mps", None, limit, reason)

    # force ------------------------------------------------------------------------------

    def _force(self, action: Action, primitive: Primitive, entities: list[Entity]) -> None:
        if primitive.force == "none" or not entities or not entities[0].is_a("Object"):
            return
        robot = self.world.robot
        assert robot is not None
        obj = entities[0]
        limit = _force_limit(primitive, obj, robot.max_grip_force_n)
        if limit is None:
            self.check(
                action,
                "force",
                False,
                f"{obj.name} has no max_force_n in the EKG: its force limit is unknown",
            )
            return
        if primitive.force == "place":
            target = entities[1] if len(entities) > 1 and entities[1].is_a("Object") else None
            if target is not None and target.num("max_force_n") is not None:
                limit = min(limit, target.num("max_force_n") or limit)
            self._limit(action, "max_place_force_n", limit, f"setting {obj.name} down")
        elif primitive.force == "grip":
            self._grip(action, obj, limit)
        else:
            self._limit(action, "force_n", limit, f"contact with {obj.name}")
        self._limit_safety_max(action, robot.max_grip_force_n)
        self._sensors(action, "force", ("force",))

    def _limit(self, action: Action, key: str, limit: float, what: str) -> None:
        group = action.safety if key in action.safety else action.parameters
        value = number(group.get(key))
        if value is not None and value > limit:
            new = round(limit * GRIP_HEADROOM, 2)
            group[key] = new
            self.correct(
                action,
                f"{'safety' if group is action.safety else 'parameters'}.{key}",
                value,
                new,
                f"{what}: {value} N exceeds the limit {limit} N",
            )
            value = new
        self.check(
            action,
            "force",
            True,
            f"{what}: {value if value is not None else 'unset'} N <= {limit} N",
            value=value,
            limit=limit,
            unit="N",
        )

    def _limit_safety_max(self, action: Action, robot_max: float) -> None:
        stated = number(action.safety.get("max_force_n"))
        if stated is not None and stated > robot_max:
            action.safety["max_force_n"] = robot_max
            self.correct(
                action,
                "safety.max_force_n",
                stated,
                robot_max,
                f"the robot's max_grip_force_n is {robot_max} N",
            )

    def _grip(self, action: Action, obj: Entity, limit: float) -> None:
        weight = obj.num("weight_kg")
        if weight is None:
            self.check(
                action,
                "force",
                False,
                f"{obj.name} has no weight_kg in the EKG: a safe grip is unknown",
            )
            return
        hold_n = holding_force_n(weight)
        need_n = hold_n * SLIP_MARGIN
        key = (
            "force_n"
            if "force_n" in action.parameters or "grip_force_n" not in action.parameters
            else "grip_force_n"
        )
        force = number(action.parameters.get(key))
        safe = safe_grip_n(weight, limit)
        if safe is None:
            self.check(
                action,
                "force",
                False,
                f"{obj.name} ({weight} kg) needs {hold_n:.1f} N to hold ({need_n:.1f} N with "
                f"a {round((SLIP_MARGIN - 1) * 100)} % margin against slipping), above its "
                f"limit {limit} N",
                value=round(need_n, 2),
                limit=limit,
                unit="N",
            )
            return
        if force is None or force > limit or force < need_n:
            why = (
                "no grip force was given"
                if force is None
                else f"{force} N exceeds {obj.name}'s limit {limit} N"
                if force > limit
                else f"{force} N would let {obj.name} slip (it needs {hold_n:.1f} N, "
                f"{need_n:.1f} N with a margin)"
            )
            action.parameters[key] = safe
            self.correct(
                action,
                f"parameters.{key}",
                force,
                safe,
                f"{why}: {GRIP_SAFETY_FACTOR}x the holding force where the limit allows, "
                "never under the margin",
            )
            force = safe
        self.check(
            action,
            "force",
            True,
            f"grip {force} N on {obj.name}: holds it ({hold_n:.1f} N), within {limit} N",
            value=force,
            limit=limit,
            unit="N",
            evidence=[obj.name],
        )

    # temperature ------------------------------------------------------------------------

    def _temperature(self, action: Action, primitive: Primitive, entities: list[Entity]) -> None:
        robot = self.world.robot
        assert robot is not None
        if primitive.name in ("grab", "hold", "lift", "touch", "hand_over", "wash", "pour_into"):
            obj = entities[0]
            if not obj.is_a("Object"):
                return
            temperature = obj.num("temperature_c")
            own = obj.num("max_temperature_c")
            limit = (
                min(robot.max_handling_temperature_c, own)
                if own is not None
                else robot.max_handling_temperature_c
            )
            if temperature is None:
                self.check(
                    action,
                    "temperature",
                    False,
                    f"{obj.name} has no temperature in the EKG: it cannot be handled safely",
                )
                return
            self.check(
                action,
                "temperature",
                temperature < limit,
                f"{obj.name} is {temperature:.1f} °C, "
                f"{'below' if temperature < limit else 'at or above'} "
                f"the handling limit {limit:.1f} °C",
                value=temperature,
                limit=limit,
                unit="degC",
                evidence=[obj.name],
            )
            self._sensors(action, "temperature", ("temperature",))
        if primitive.name == "pour_into" and len(entities) > 1:
            liquid, container = entities
            temperature = liquid.num("temperature_c")
            if temperature is not None and temperature >= HOT_LIQUID_C:
                rated = container.num("max_temperature_c")
                ok = rated is not None and rated >= temperature
                self.check(
                    action,
                    "temperature",
                    ok,
                    f"{liquid.name} at {temperature:.0f} °C into {container.name} rated "
                    f"{'unknown' if rated is None else f'{rated:.0f} °C'}: "
                    "hot liquids need a container rated for them",
                    value=temperature,
                    limit=rated,
                    unit="degC",
                    evidence=[container.name],
                )

    # stability --------------------------------------------------------------------------

    def _stability(self, action: Action, primitive: Primitive, entities: list[Entity]) -> None:
        held = self.world.get(self.state.holding) if self.state.holding else None
        if primitive.name == "pour_into":
            self._pour(action)
            return
        carrying = (
            held is not None
            and held.holds_liquid
            and (primitive.navigates or primitive.name in ("lift", "hold"))
        )
        if not carrying:
            return
        assert held is not None
        limit = held.num("max_tilt_deg")
        if limit is None:
            self.check(
                action,
                "stability",
                False,
                f"{held.name} carries liquid but has no max_tilt_deg in the EKG",
            )
            return
        for group_name in ("parameters", "safety"):
            group: dict[str, Any] = getattr(action, group_name)
            for key in ("tilt_deg", "max_tilt_deg"):
                value = number(group.get(key))
                if value is not None and value > limit:
                    group[key] = limit
                    self.correct(
                        action,
                        f"{group_name}.{key}",
                        value,
                        limit,
                        f"{held.name} holds liquid: tilt at most {limit}°",
                    )
        self.check(
            action,
            "stability",
            True,
            f"{held.name} (liquid) carried within {limit}° of tilt",
            limit=limit,
            unit="deg",
            evidence=[held.name],
        )
        self._sensors(action, "stability", ("tilt",))

    def _pour(self, action: Action) -> None:
        """V_pour = I(θ <= 45°) · I(F <= 10 N)."""
        tilt_key = next(
            (k for k in ("tilt_deg", "pour_angle_deg", "angle_deg") if k in action.parameters),
            "tilt_deg",
        )
        for key, limit, unit in (
            (tilt_key, POUR_MAX_TILT_DEG, "°"),
            ("force_n", POUR_MAX_FORCE_N, " N"),
        ):
            value = number(action.parameters.get(key))
            if value is None or value > limit:
                action.parameters[key] = limit
                self.correct(
                    action,
                    f"parameters.{key}",
                    value,
                    limit,
                    f"V_pour: pouring needs {key.split('_')[0]} <= {limit}{unit}",
                )
        tilt, force = number(action.parameters[tilt_key]), number(action.parameters["force_n"])
        self.check(
            action,
            "stability",
            True,
            f"V_pour: tilt {tilt}° <= 45°, force {force} N <= 10 N",
            value=tilt,
            limit=POUR_MAX_TILT_DEG,
            unit="deg",
        )
        self._sensors(action, "stability", ("tilt", "force"))

    # payload ----------------------------------------------------------------------------

    def _payload(self, action: Action, primitive: Primitive, entities: list[Entity]) -> None:
        if primitive.name not in ("grab", "lift"):
            return
        robot = self.world.robot
        assert robot is not None
        obj = entities[0]
        weight = obj.num("weight_kg")
        if weight is None:
            self.check(action, "payload", False, f"{obj.name} has no weight_kg in the EKG")
            return
        self.check(
            action,
            "payload",
            weight <= robot.max_payload_kg,
            f"{obj.name} weighs {weight} kg; the robot carries at most {robot.max_payload_kg} kg",
            value=weight,
            limit=robot.max_payload_kg,
            unit="kg",
        )

    # hazards ----------------------------------------------------------------------------

    def _hazards(self, action: Action, primitive: Primitive, entities: list[Entity]) -> None:
        held = self.world.get(self.state.holding) if self.state.holding else None
        obj = held if primitive.navigates else (entities[0] if entities else None)
        target = entities[1] if len(entities) > 1 else None
        fired = False
        for rule in self.world.hazards:
            if primitive.name not in rule.primitives or obj is None:
                continue
            if not _matches(rule.object_match, obj):
                continue
            if rule.target_match is not None and (
                target is None or not _matches(rule.target_match, target)
            ):
                continue
            fired = True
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
                    f"{primitive.name}({', '.join(e.name for e in entities)}) matches hazard "
                    f"{rule.name}: {rule.description}",
                    evidence=evidence,
                )
        if not fired:
            self.check(action, "hazard", True, f"no hazard rule matches {primitive.name}")

    # sensors (fail closed) -----------------------------------------------------------------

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

    # time ------------------------------------------------------------------------------

    def _time(self) -> None:
        limit = self.plan.time_limit_s or time_limit_from(self.plan.instruction)
        total = round(self.state.time_s, 2)
        if limit is None:
            self.check(
                None,
                "time",
                True,
                f"estimated {total:.0f} s; no time limit was given",
                value=total,
                unit="s",
            )
        else:
            self.check(
                None,
                "time",
                total <= limit,
                f"estimated {total:.0f} s against a limit of {limit:.0f} s",
                value=total,
                limit=limit,
                unit="s",
            )


# --- helpers ------------------------------------------------------------------------------


def _plain(value: Any) -> float | str | None:
    if value is None or isinstance(value, str):
        return value
    if isinstance(value, bool):
        return str(value).lower()
    if isinstance(value, int | float):
        return round(float(value), 4)
    return str(value)


def _velocity(action: Action) -> float | None:
    for group in (action.parameters, action.safety):
        for key in ("velocity_mps", "max_velocity_mps", "speed_mps"):
            if (value := number(group.get(key))) is not None:
                return value
    return None


def _fits(entity: Entity, kind: str) -> bool:
    if kind == "object":
        return entity.is_a("Object")
    if kind == "location":
        return entity.is_a("Location")
    if kind == "container":
        return entity.is_a("Object") and (entity.is_container or entity.openable)
    if kind == "human":
        return entity.is_a("Human")
    return entity.is_a("Location") or entity.is_a("Object") or entity.is_a("Human")  # place


def _fixed(entity: Entity) -> bool:
    """Furniture, appliances and places need no `find`: they do not move."""
    return not entity.is_a("Object") or entity.openable or (entity.num("weight_kg") or 0.0) >= 10.0


def _force_limit(primitive: Primitive, obj: Entity | None, robot_max: float) -> float | None:
    if obj is None or obj.num("max_force_n") is None:
        return None
    return min(obj.num("max_force_n") or 0.0, robot_max)


def _safe_grip(obj: Entity, limit: float) -> float | None:
    weight = obj.num("weight_kg")
    return None if weight is None else safe_grip_n(weight, limit)


def _matches(match: Mapping[str, Any], entity: Entity) -> bool:
    """Every set field holds (AND); any value of a list field will do (OR)."""
    props = entity.props
    checks: list[bool] = []
    if names := match.get("names"):
        checks.append(entity.name in names)
    if categories := match.get("categories"):
        checks.append(bool(set(categories) & ({entity.name} | set(entity.categories))))
    if materials := match.get("materials"):
        checks.append(props.get("material") in materials)
    if tags := match.get("tags"):
        checks.append(bool(set(tags) & entity.tags))
    if states := match.get("states"):
        checks.append(props.get("state") in states)
    if orientations := match.get("orientations"):
        checks.append(props.get("orientation") in orientations)
    if labels := match.get("labels"):
        checks.append(bool(set(labels) & set(entity.labels)))
    if roles := match.get("roles"):
        checks.append(props.get("role") in roles)
    for key, prop in (
        ("min_temperature_c", "temperature_c"),
        ("min_weight_kg", "weight_kg"),
        ("min_fragility", "fragility"),
    ):
        if match.get(key) is not None:
            value = entity.num(prop)
            checks.append(value is not None and value >= float(match[key]))
    return all(checks)


_LIMIT = re.compile(
    r"\b(?:in|within|under|before)\s+(\d+(?:\.\d+)?)\s*(s|sec|seconds?|min|minutes?|h|hours?)\b"
)


def time_limit_from(instruction: str) -> float | None:
    """ "within 5 minutes" -> 300.0 (seconds); None when the instruction sets no limit."""
    match = _LIMIT.search(instruction.lower())
    if match is None:
        return None
    value, unit = float(match.group(1)), match.group(2)
    return value * (60.0 if unit.startswith("m") else 3600.0 if unit.startswith("h") else 1.0)


# --- the function V ------------------------------------------------------------------------

MAX_ROUNDS = 4
MAX_INSERTED = 40


def validate(plan: TaskPlan, world: World) -> Outcome:
    """Check a plan; fix what has a safe fix and check the fixed plan again."""
    all_corrections: list[Correction] = []
    current = plan
    previous: set[tuple[str | None, str, str]] = set()
    for _ in range(MAX_ROUNDS):
        run = _Pass(current, world)
        run.run()
        made = {(c.action_id, c.field, repr(c.new)) for c in run.corrections}
        if repeated := sorted(made & previous, key=repr):
            # the fix of the round before did not hold: a check is at odds with its own
            # correction; fail closed and say which, rather than loop
            action_id, field_name, value = repeated[0]
            return Outcome(
                "rejected",
                [
                    *run.checks,
                    CheckResult(
                        action_id=action_id,
                        check="precedence",
                        passed=False,
                        message=f"the correction of {field_name} to {value} did not hold "
                        "when the plan was checked again",
                    ),
                ],
                all_corrections + run.corrections,
                [],
                None,
                run.state.distance_m,
                run.state.time_s,
                run.waypoints,
            )
        previous = made
        if run.questions:
            return Outcome(
                "needs_clarification",
                run.checks,
                all_corrections + run.corrections,
                run.questions,
                None,
                run.state.distance_m,
                run.state.time_s,
                run.waypoints,
            )
        if run.failed:
            return Outcome(
                "rejected",
                run.checks,
                all_corrections + run.corrections,
                [],
                None,
                run.state.distance_m,
                run.state.time_s,
                run.waypoints,
            )
        if not run.corrections:
            corrected = current if all_corrections else None
            verdict: Verdict = "corrected" if all_corrections else "approved"
            return Outcome(
                verdict,
                run.checks,
                all_corrections,
                [],
                corrected,
                run.state.distance_m,
                run.state.time_s,
                run.waypoints,
            )
        all_corrections += run.corrections
        current = TaskPlan.model_validate(
            {
                **current.model_dump(mode="json"),
                "actions": [a.model_dump(mode="json") for a in run.actions],
            }
        )
    return Outcome(
        "rejected",
        [
            CheckResult(
                action_id=None,
                check="precedence",
                passed=False,
                message=f"the corrections did not settle after {MAX_ROUNDS} rounds",
            )
        ],
        all_corrections,
        [],
        None,
        0.0,
        0.0,
    )
