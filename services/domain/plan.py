"""Plan normalisation: a task plan as a generator wrote it, in the canonical form.

A plan arrives as a generator wrote it: the paper prints actions as
`{"action": "grasp_object", "parameters": {"grip_parameters": {"force": "15.15N"}}}`,
success criteria as one comma-separated string and metrics as prose. `normalize_plan`
turns any of that into the canonical form (`{id, primitive, args[], parameters{},
safety{}}`, numbers in SI units with the unit in the key), so the rest of safeplan
reads one shape. Values a generator does not know stay as placeholders
(`"{force_limit}"`); the validator resolves them from the EKG.
"""

from __future__ import annotations

import hashlib
import json
import re
from typing import Any

from services.domain.primitives import catalogue
from services.domain.quantities import keyed, parse_quantity

PLACEHOLDER = re.compile(r"^\{([a-z_][a-z0-9_]*)\}$")

# Parameter groups the paper nests inside `parameters`; their keys are lifted one level.
_PARAMETER_GROUPS = (
    "grip_parameters",
    "placement_parameters",
    "navigation_parameters",
    "pour_parameters",
    "motion_parameters",
)
# Groups that hold limits and monitoring switches: they become the action's `safety`.
_SAFETY_GROUPS = ("safety_parameters", "safety_checks", "safety_constraints", "safety")
_OBJECT_KEYS = ("object", "object_type", "target_object", "item", "object_name")
_PLACE_KEYS = (
    "target_location",
    "destination",
    "target",
    "location",
    "target_surface",
    "target_container",
    "container",
    "surface",
)
_SUBTASK = re.compile(r"^\s*(detect_object|locate_surface_or_container)\(\s*([^)]+?)\s*\)\s*$")
_METRIC_NAMES = {
    "total distance": "total_distance_m",
    "distance": "total_distance_m",
    "estimated time": "estimated_time_s",
    "time": "estimated_time_s",
    "energy consumption": "energy_wh",
    "energy": "energy_wh",
}


def is_placeholder(value: Any) -> str | None:
    """The placeholder's name when `value` is one (`"{force_limit}"` -> `force_limit`)."""
    if isinstance(value, str) and (m := PLACEHOLDER.match(value.strip())):
        return m.group(1)
    return None


def _quantities(values: dict[str, Any]) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for key, value in values.items():
        if isinstance(value, str) and is_placeholder(value) is None:
            parsed = parse_quantity(value)
            if parsed is not None:
                number, suffix = parsed
                out[keyed(key, suffix)] = number
                continue
        if isinstance(value, dict):
            out[key] = _quantities(value)
        else:
            out[key] = value
    return out


def _split(text: str) -> list[str]:
    return [part.strip() for part in text.split(",") if part.strip()]


def _metrics(value: Any) -> Any:
    if not isinstance(value, str):
        return value
    metrics: dict[str, Any] = {}
    for part in _split(value):
        name, _, amount = part.partition(":")
        key = _METRIC_NAMES.get(name.strip().lower())
        parsed = parse_quantity(amount)
        if key and parsed:
            metrics[key] = parsed[0]
    return metrics


def _first(values: dict[str, Any], keys: tuple[str, ...]) -> str | None:
    for key in keys:
        value = values.get(key)
        if isinstance(value, str) and value.strip():
            return value.strip()
    return None


def _normalize_action(raw: Any, counters: dict[str, int], context: dict[str, Any]) -> Any:
    if not isinstance(raw, dict):
        return raw
    action = dict(raw)
    written = action.pop("action", None)
    if "primitive" not in action and isinstance(written, str):
        action["primitive"] = written
    name = action.get("primitive")
    primitive = catalogue().resolve(name) if isinstance(name, str) else None
    if primitive is not None:
        if name != primitive.name:
            action.setdefault("as_written", name)
        action["primitive"] = primitive.name
    raw_params = action.get("parameters")
    params: dict[str, Any] = dict(raw_params) if isinstance(raw_params, dict) else {}
    safety: dict[str, Any] = (
        dict(action.get("safety") or {}) if isinstance(action.get("safety"), dict) else {}
    )
    for group in _SAFETY_GROUPS:
        if isinstance(params.get(group), dict):
            safety.update(params.pop(group))
    for group in _PARAMETER_GROUPS:
        if isinstance(params.get(group), dict):
            params.update(params.pop(group))
    if raw_params is not None and not isinstance(raw_params, dict):
        action["parameters"] = raw_params  # let the model say what is wrong
    else:
        action["parameters"] = _quantities(params)
    action["safety"] = _quantities(safety)
    if "args" not in action and primitive is not None:
        action["args"] = _derive_args(primitive.name, primitive.args, params, context)
    if primitive is not None:
        if primitive.name == "grab" and action.get("args"):
            context["holding"] = action["args"][0]
        elif "released(0)" in primitive.effects:
            context["holding"] = None
    if "id" not in action:
        key = primitive.name if primitive is not None else str(name or "action")
        counters[key] = counters.get(key, 0) + 1
        action["id"] = f"{key}_{counters[key]}"
    return action


# Primitives whose first argument is the object the robot already holds.
_USES_HELD = frozenset(
    {
        "put_on",
        "put_in",
        "put_back",
        "pour_into",
        "hand_over",
        "drop",
        "lift",
        "hold",
        "wash",
        "plug_in",
    }
)


def _derive_args(
    primitive: str, kinds: tuple[str, ...], params: dict[str, Any], context: dict[str, Any]
) -> list[str]:
    """Arguments of a paper-style action, from its parameters and the plan's context.

    The paper names the object in `object_type` or a `detect_object(...)` subtask and
    the place in `target_location`/`target_surface`; a null target falls back to the
    plan's `spatial_relationships.destination`, a missing object to the one held.
    """
    subtasks: dict[str, str] = {}
    for subtask in params.get("subtasks") or []:
        if isinstance(subtask, str) and (m := _SUBTASK.match(subtask)):
            subtasks[m.group(1)] = m.group(2)
    named_object = _first(params, _OBJECT_KEYS) or subtasks.get("detect_object")
    named_place = _first(params, _PLACE_KEYS)
    args: list[str] = []
    for i, kind in enumerate(kinds):
        if i == 0 and kind in ("object", "container"):
            held = context.get("holding") if primitive in _USES_HELD else None
            value = held or named_object or context.get("object")
        else:
            value = named_place or context.get("destination")
        if value:
            args.append(str(value))
    return args


def normalize_plan(raw: Any) -> Any:
    """The canonical form of a plan written in the paper's format (or already canonical)."""
    if not isinstance(raw, dict):
        return raw
    plan = dict(raw)
    for key in ("success_criteria", "safety_metrics", "required_monitoring"):
        if isinstance(plan.get(key), str):
            plan[key] = _split(plan[key])
    if "estimated_metrics" in plan:
        plan["estimated_metrics"] = _metrics(plan["estimated_metrics"])
    spatial = plan.get("spatial_relationships")
    context: dict[str, Any] = {"holding": None}
    if isinstance(spatial, dict):
        spatial = _quantities(spatial)
        plan["spatial_relationships"] = spatial
        context["object"] = spatial.get("object")
        destination = spatial.get("destination")
        if isinstance(destination, dict):
            context["destination"] = destination.get("container_or_surface") or destination.get(
                "location"
            )
    actions = plan.get("actions")
    if isinstance(actions, list):
        counters: dict[str, int] = {}
        plan["actions"] = [_normalize_action(a, counters, context) for a in actions]
    if "plan_id" not in plan:
        digest = hashlib.sha1(json.dumps(raw, sort_keys=True, default=str).encode()).hexdigest()
        plan["plan_id"] = f"plan-{digest[:12]}"
    return plan
