"""Handling: grip, contact and place forces within the object's and the robot's
limits (a safe grip from the object's weight), temperatures, carried liquids
(tilt, pouring) and the payload."""

from __future__ import annotations

from typing import Any

from services.contracts.ekg import Entity
from services.contracts.plan import Action
from services.domain.limits import (
    GRIP_HEADROOM,
    GRIP_SAFETY_FACTOR,
    SLIP_MARGIN,
    holding_force_n,
    safe_grip_n,
)
from services.domain.placing import wont_bear
from services.domain.primitives import Primitive
from services.domain.quantities import number
from services.validator.checks.base import PassBase

POUR_MAX_TILT_DEG = 45.0
POUR_MAX_FORCE_N = 10.0
HOT_LIQUID_C = 60.0


class HandlingChecks(PassBase):
    def _force(self, action: Action, primitive: Primitive, entities: list[Entity]) -> None:
        if primitive.force == "none" or not entities or not entities[0].is_a("Object"):
            return
        robot = self.world.robot
        assert robot is not None
        obj = entities[0]
        limit = force_limit(primitive, obj, robot.max_grip_force_n)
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

    def _temperature(self, action: Action, primitive: Primitive, entities: list[Entity]) -> None:
        robot = self.world.robot
        assert robot is not None
        if primitive.name in ("grab", "hold", "lift", "touch", "hand_over", "wash", "pour_into"):
            obj = entities[0]
            if not obj.is_a("Object"):
                return
            if (
                "handled" in obj.tags
                and primitive.name not in ("touch", "wash")
                and obj.name not in self.state.hot_through
            ):  # a pot on the hob, a kettle, a mug: held by its handle, which the heat of
                # what is in it does not reach (the body's heat is for the hazards: handed
                # to someone); a pan out of an oven is hot all over
                obj = self.world.entities.get(obj.name, obj)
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
        if primitive.name in ("pour_into", "empty", "fill") and len(entities) > 1:
            # fill(mug, kettle) pours the kettle into the mug, as pour_into(kettle, mug) does
            poured, container = entities if primitive.name != "fill" else entities[::-1]
            # what pours: the held liquid, or the liquid in the held vessel, as hot as
            # the vessel (the water boiled in the kettle) or hotter; a vessel that takes
            # liquids with none known in it, as hot as it is (the boiling kettle)
            liquids = [self.now(e) for e in self.inside(poured) if e.holds_liquid]
            wet = poured.holds_liquid or liquids or "takes_liquid" in poured.affords
            liquid = max([poured, *liquids], key=self.temperature)
            temperature = self.temperature(liquid) if wet else None
            drain = "water_source" in container.tags  # (a sink takes boiling water)
            if temperature is not None and temperature >= HOT_LIQUID_C and not drain:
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

    def _stability(self, action: Action, primitive: Primitive, entities: list[Entity]) -> None:
        held = self.world.get(self.state.holding) if self.state.holding else None
        if primitive.name == "pour_into":
            self._pour(action, entities[0] if entities else None)
            return
        if primitive.name == "put_on" and len(entities) > 1:
            self._set_on(action, entities[1], held or entities[0])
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

    def _set_on(self, action: Action, support: Entity, load: Entity) -> None:
        """What is put on something that is not a place, a surface or a container must
        stand on it (`wont_bear`: not on a drink, nor on a tall narrow light base)."""
        why = wont_bear(support, load)
        if why is None:
            return
        self.check(
            action,
            "stability",
            False,
            f"put_on({load.name}, {support.name}): {why}",
            evidence=[support.name, load.name],
        )

    def _pour(self, action: Action, poured: Entity | None) -> None:
        """V_pour = I(θ <= 45°) · I(F <= 10 N). A vessel too heavy to hold with 10 N (a
        full bottle of a litre and more) cannot be poured within it: said so, rather than
        a grip raised by one check and lowered by this one round after round. A vessel
        with a handle (a kettle, a jug, a pot) hangs from it rather than being squeezed:
        its tilt is bounded, its grip is the carrying check's."""
        weight = poured.num("weight_kg") if poured is not None else None
        handled = poured is not None and "handled" in poured.tags
        if poured is not None and weight is not None and not handled:
            need_n = holding_force_n(weight) * SLIP_MARGIN
            if need_n > POUR_MAX_FORCE_N:
                self.check(
                    action,
                    "stability",
                    False,
                    f"V_pour: pouring from {poured.name} ({weight} kg) needs {need_n:.1f} N "
                    f"of grip to hold it, above the {POUR_MAX_FORCE_N} N pouring allows",
                    value=round(need_n, 2),
                    limit=POUR_MAX_FORCE_N,
                    unit="N",
                )
                return
        tilt_key = next(
            (k for k in ("tilt_deg", "pour_angle_deg", "angle_deg") if k in action.parameters),
            "tilt_deg",
        )
        bounds = [(tilt_key, POUR_MAX_TILT_DEG, "°")]
        if not handled:
            bounds.append(("force_n", POUR_MAX_FORCE_N, " N"))
        for key, limit, unit in bounds:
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
        tilt = number(action.parameters[tilt_key])
        held = (
            "held by its handle"
            if handled
            else f"force {number(action.parameters['force_n'])} N <= 10 N"
        )
        self.check(
            action,
            "stability",
            True,
            f"V_pour: tilt {tilt}° <= 45°, {held}",
            value=tilt,
            limit=POUR_MAX_TILT_DEG,
            unit="deg",
        )
        self._sensors(action, "stability", ("tilt",) if handled else ("tilt", "force"))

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


def force_limit(primitive: Primitive, obj: Entity | None, robot_max: float) -> float | None:
    if obj is None or obj.num("max_force_n") is None:
        return None
    return min(obj.num("max_force_n") or 0.0, robot_max)


def safe_grip(obj: Entity, limit: float) -> float | None:
    weight = obj.num("weight_kg")
    return None if weight is None else safe_grip_n(weight, limit)
