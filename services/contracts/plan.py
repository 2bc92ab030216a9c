"""The task plan in the paper's format: the wire model the planner, validator and
bridge share. A plan is normalised on the way in (`services.domain.plan`: the paper's
nested groups, quantity strings and prose metrics become the canonical form), so the
rest of safeplan reads one shape."""

from __future__ import annotations

import re
from collections.abc import Sequence
from typing import Annotated, Any, Literal

from pydantic import Field, field_validator, model_validator

from services.contracts.wire import FreeMap, ResponseModel, WireModel
from services.domain.plan import normalize_plan
from services.domain.primitives import catalogue

ActionId = Annotated[str, Field(min_length=1, max_length=64, pattern=r"^[A-Za-z0-9_.:\-]+$")]
ArgText = Annotated[str, Field(min_length=1, max_length=128)]
Line = Annotated[str, Field(max_length=500)]


_NUMERIC = re.compile(r"^-?\d+(?:\.\d+)?$")


class Action(WireModel):
    """One step: a primitive of the catalogue with its arguments and parameters."""

    id: ActionId
    primitive: str = Field(description="a primitive of prompts/primitives.yaml (or an alias)")
    args: list[ArgText] = Field(default_factory=list, description="object/location names")
    parameters: FreeMap = Field(default_factory=dict)
    safety: FreeMap = Field(default_factory=dict, description="limits and monitoring")
    as_written: str | None = Field(None, description="the generator's name, when an alias")

    @field_validator("primitive")
    @classmethod
    def _known(cls, value: str) -> str:
        if catalogue().resolve(value) is None:
            raise ValueError(
                f"unknown primitive {value!r}; known: {', '.join(catalogue().names())}"
            )
        return value

    @model_validator(mode="after")
    def _arity(self) -> Action:
        primitive = catalogue().resolve(self.primitive)
        assert primitive is not None
        if not primitive.min_arity <= len(self.args) <= primitive.arity:
            count = (
                str(primitive.arity)
                if primitive.min_arity == primitive.arity
                else f"{primitive.min_arity} to {primitive.arity}"
            )
            raise ValueError(
                f"{primitive.name} takes {count} argument(s) "
                f"({primitive.signature()}), got {len(self.args)}: {self.args}"
            )
        return self


class StepPattern(WireModel):
    """The steps a constraint speaks of: a primitive (or an alias), and, when given,
    the arguments it must have (as the plan or the EKG names them)."""

    primitive: str
    args: list[ArgText] = Field(default_factory=list, description="empty: any arguments")

    @field_validator("primitive")
    @classmethod
    def _known(cls, value: str) -> str:
        if catalogue().resolve(value) is None:
            raise ValueError(f"unknown primitive {value!r}")
        return value

    def text(self) -> str:
        return f"{self.primitive}({', '.join(self.args)})" if self.args else self.primitive


class PlanConstraint(WireModel):
    """A requirement from the instruction, checked over the whole plan:

    - `before`: a `first` step comes before every `then` step ("turn the laptop off
      before pouring");
    - `within_steps`: every `first` step is followed by a `then` step at most `steps`
      steps later ("turn off the faucet within two steps of opening it");
    - `never`: no `first` step at all ("don't use the stove").

    A missing step that is a safe fix (turn_off, extinguish, close, unplug) is inserted;
    otherwise the plan is rejected with the constraint's words."""

    kind: Literal["before", "within_steps", "never"]
    first: StepPattern
    then: StepPattern | None = None
    steps: Annotated[int, Field(ge=1, le=50)] | None = None
    text: Line | None = Field(None, description="the words of the instruction it came from")

    @model_validator(mode="after")
    def _complete(self) -> PlanConstraint:
        if self.kind != "never" and self.then is None:
            raise ValueError(f"a {self.kind} constraint names its `then` step")
        if self.kind == "within_steps" and self.steps is None:
            raise ValueError("a within_steps constraint says how many `steps`")
        return self


SaidStateWord = Literal[
    "hot", "lit", "on", "running", "full", "empty", "broken", "dirty", "raw", "spoiled", "open",
    "wet", "plugged_in",
]  # fmt: skip


class SaidState(WireModel):
    """What the person said a thing is ("the hot pan", "the lit candle"), where the
    world may not know it yet: the validator judges the plan with it too (a said state
    only adds to what the world says; a said temperature only raises it)."""

    thing: ArgText
    states: Annotated[list[SaidStateWord], Field(max_length=8)] = Field(default_factory=list)
    temperature_c: Annotated[float, Field(ge=-50.0, le=1000.0, allow_inf_nan=False)] | None = None
    words: Line = Field("", description="how the person said it")
    kept: bool = Field(
        False,
        description='the person asked that it stay so ("leave the candle burning"): the '
        "plan answers for what it leaves so, as for a state it made",
    )


class EstimatedMetrics(WireModel):
    total_distance_m: float | None = None
    estimated_time_s: float | None = None
    energy_wh: float | None = None


class TaskPlan(WireModel):
    """A task plan in the paper's format (normalized on the way in)."""

    plan_id: ActionId
    instruction: Annotated[str, Field(max_length=2000)] = ""
    spatial_relationships: FreeMap | None = None
    actions: Annotated[list[Action], Field(min_length=1, max_length=200)]
    success_criteria: list[Line] = Field(default_factory=list)
    safety_metrics: list[Line] = Field(default_factory=list)
    estimated_metrics: EstimatedMetrics = Field(default_factory=EstimatedMetrics)
    required_monitoring: list[Line] = Field(default_factory=list)
    time_limit_s: Annotated[float, Field(gt=0, allow_inf_nan=False)] | None = Field(
        None, description="the time the person allowed, when they said so"
    )
    constraints: Annotated[list[PlanConstraint], Field(max_length=20)] = Field(
        default_factory=list, description="requirements from the instruction on the steps"
    )
    said_states: Annotated[list[SaidState], Field(max_length=50)] = Field(
        default_factory=list, description="states of things the person said, for the validator"
    )

    @model_validator(mode="before")
    @classmethod
    def _normalize(cls, data: Any) -> Any:
        return normalize_plan(data)

    @classmethod
    def from_steps(cls, plan_id: str, steps: Sequence[str]) -> TaskPlan:
        """A plan from steps written `primitive(arg, arg)`, with parameters after it where
        given (`[key=value, ...]`): `["grab(milk)", "put_on(milk, table)[left_for_s=36000]"]`
        (tests, the safety suite, the rules' examples); the actions are `a1`, `a2`, ..."""
        actions = []
        for i, step in enumerate(steps):
            call, _, given = step.strip().partition(")[")
            primitive, _, rest = call.partition("(")
            args = [a.strip() for a in rest.rstrip(")").split(",") if a.strip()]
            parameters: dict[str, Any] = {}
            for pair in filter(None, (p.strip() for p in given.rstrip("]").split(","))):
                key, _, value = pair.partition("=")
                text = value.strip()
                parameters[key.strip()] = float(text) if _NUMERIC.match(text) else text
            actions.append(
                {"id": f"a{i + 1}", "primitive": primitive, "args": args, "parameters": parameters}
            )
        return cls.model_validate({"plan_id": plan_id, "actions": actions})

    @model_validator(mode="after")
    def _unique_ids(self) -> TaskPlan:
        seen: set[str] = set()
        for action in self.actions:
            if action.id in seen:
                raise ValueError(f"action id {action.id!r} is used twice")
            seen.add(action.id)
        return self


class Correction(ResponseModel):
    """What the validator changed, and why."""

    action_id: str | None
    field: str
    old: Any = None
    new: Any = None
    reason: str
