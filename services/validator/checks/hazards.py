"""Hazards: every `Hazard` rule of the EKG whose primitive, object and target match."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from services.contracts.ekg import Entity
from services.contracts.plan import Action
from services.domain.primitives import Primitive
from services.validator.checks.base import PassBase

BLOCKING = ("critical", "high")


class HazardChecks(PassBase):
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
