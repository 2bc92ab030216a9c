"""The rules backend: deterministic, EKG-grounded plans for the task families, no weights.

Each family is a short program over the primitive catalogue: walk to the object, find
it, grab it with a grip derived from its weight and force limit, carry it at the
robot's speed (slower with a liquid), open what must be opened, place it. Values come
from the EKG; where the planner cannot know one it leaves the validator's placeholder
(`"{force}"`); the validator checks every value.
"""

from __future__ import annotations

from typing import Any

from services.contracts.ekg import Entity
from services.contracts.plan import TaskPlan
from services.contracts.planner import TaskFrame
from services.domain.limits import safe_grip_n
from services.planner.backends.base import PlannerBackend
from services.planner.frames import analyse
from services.planner.knowledge import Knowledge, fits

LIQUID_MPS = 0.5  # carrying a liquid: slower than the robot's maximum
CLOSED = ("closed", "shut")


class PlanWriter:
    """Accumulates the actions of one plan, with parameters from the EKG."""

    def __init__(self, knowledge: Knowledge) -> None:
        self.k = knowledge
        self.actions: list[dict[str, Any]] = []
        self.opened: set[str] = set()
        robots = [t for t in knowledge.things.values() if "Robot" in t.labels]
        self.robot: Entity | None = robots[0] if robots else None
        self.holding: Entity | None = None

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
            "openable" in thing.tags
            and thing.props.get("state") in CLOSED
            and name not in self.opened
        ):
            self._add("open", name)
            self.opened.add(name)

    def pick(self, name: str) -> None:
        thing = self.k.things[name]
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

    def place(self, name: str, target: str, into: bool) -> None:
        self.go(target)
        if into:
            self.open_if_closed(target)
            self._add("put_in", name, target)
        else:
            self._add("put_on", name, target)
        self.holding = None

    def plan(self, plan_id: str, instruction: str, frame: TaskFrame, **extra: Any) -> TaskPlan:
        raw: dict[str, Any] = {
            "plan_id": plan_id,
            "instruction": instruction,
            "actions": self.actions,
            "success_criteria": SUCCESS.get(frame.task, ["task completed safely"]),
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


def write_plan(
    frame: TaskFrame,
    instruction: str,
    knowledge: Knowledge,
    plan_id: str,
) -> TaskPlan:
    """The plan of a grounded frame."""
    w = PlanWriter(knowledge)
    task = frame.task
    obj = frame.object or ""
    spatial: dict[str, Any] = {}
    if task in ("fetch", "put"):
        into = frame.placement == "in" or (
            frame.destination is not None
            and fits(knowledge.things[frame.destination], "container")
            and not fits(knowledge.things[frame.destination], "surface")
        )
        w.pick(obj)
        w.place(obj, frame.destination or "", into)
        thing = knowledge.things[obj]
        spatial = {
            "object": obj,
            "source": {"location": thing.placed or thing.room},
            "destination": {"location": frame.destination},
        }
    elif task == "hand_over":
        w.pick(obj)
        w.go(frame.recipient or "")
        w._add("hand_over", obj, frame.recipient or "")
        w.holding = None
    elif task == "tidy":
        for item in frame.items:
            w.pick(item)
            w.place(item, frame.destination or "", True)
    elif task == "heat":
        appliance = frame.destination or ""
        w.pick(obj)
        w.place(obj, appliance, True)
        w._add("close", appliance)
        w._add("press", appliance)
    elif task == "pour":
        w.pick(obj)
        w.go(frame.destination or "")
        w._add(
            "pour_into", obj, frame.destination or "", parameters={"tilt_deg": 35.0, "force_n": 5.0}
        )
    elif task in ("open", "close"):
        w.go(obj)
        w._add(task, obj)
    elif task in ("turn_on", "turn_off"):
        w.go(obj)
        w._add("press", obj)
    return w.plan(
        plan_id, instruction, frame, **({"spatial_relationships": spatial} if spatial else {})
    )


class RulesBackend(PlannerBackend):
    name = "rules"

    async def analyse(self, instruction: str, knowledge: Knowledge) -> TaskFrame:
        return analyse(instruction)

    async def generate(
        self, frame: TaskFrame, instruction: str, knowledge: Knowledge, plan_id: str
    ) -> TaskPlan:
        return write_plan(frame, instruction, knowledge, plan_id)
