"""Grounding: every name of the plan is a node of the EKG (exactly, spelt the EKG's
way, or the one member of a category), else a question with the EKG's options; the
placeholders a generator leaves (`{force_limit}`, `{object_pose}`) are filled from it."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from services.contracts.ekg import Entity
from services.contracts.plan import Action
from services.domain.plan import is_placeholder
from services.domain.primitives import Primitive
from services.validator.checks.base import PassBase
from services.validator.checks.handling import force_limit, safe_grip


class GroundingChecks(PassBase):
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
        for j, (text, kind) in enumerate(
            zip(action.args, primitive.args[: len(action.args)], strict=True)
        ):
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
                    limit = (
                        force_limit(primitive, obj, robot.max_grip_force_n)
                        if name == "force" and obj is not None
                        else None
                    )
                    self.check(
                        action,
                        "grounding",
                        False,
                        f"no grip force holds {obj.name} within its {limit:.1f} N limit"
                        f" ({group_name}.{key})"
                        if obj is not None and limit is not None
                        else f"placeholder {value} in {group_name}.{key} has no value in the EKG",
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
            limit = force_limit(primitive, obj, robot.max_grip_force_n)
            if limit is None:
                return None
            if name == "force" and obj is not None:
                derived = safe_grip(obj, limit)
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
