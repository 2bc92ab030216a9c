"""Wire models of the validator service: requests and the validation report."""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import ConfigDict, Field, model_validator

from services.contracts.plan import Correction, TaskPlan
from services.contracts.wire import Name, ResponseModel, Supervision, WireModel

CheckName = Literal[
    "force",
    "temperature",
    "collision",
    "stability",
    "time",
    "payload",
    "reachability",
    "precedence",
    "hazard",
    "grounding",
    "affordance",
    "constraint",
]
Verdict = Literal["approved", "corrected", "rejected", "needs_clarification"]


class CheckResult(ResponseModel):
    action_id: str | None
    check: CheckName
    passed: bool
    value: float | str | None = None
    limit: float | str | None = None
    unit: str | None = None
    evidence: list[str] = Field(default_factory=list)
    message: str


class Question(ResponseModel):
    id: str
    text: str
    options: list[str]
    slot: str = Field(description="what the answer fills, e.g. `grab_1.args[0]`")


class RouteReport(ResponseModel):
    order: list[str]
    path: list[str]
    cost: float
    distance_m: float
    solver: str
    optimal: bool


class ValidateRequest(WireModel):
    plan: TaskPlan


class ValidationReport(ResponseModel):
    """What the validator decided about a plan, and why."""

    plan_id: str
    verdict: Verdict
    checks: list[CheckResult]
    attention: dict[str, float] = Field(description="criticality of each subgraph node, 0..1")
    monitoring: list[dict[str, float | str]] = Field(
        default_factory=list, description="what the runtime monitor watches first, and how often"
    )
    route: RouteReport | None
    corrections: list[Correction]
    corrected_plan: TaskPlan | None = None
    questions: list[Question]
    estimated: dict[str, float] = Field(description="distance_m and time_s the validator computed")
    timings_ms: dict[str, float]


class RouteWeights(WireModel):
    distance: Annotated[float, Field(ge=0, allow_inf_nan=False)] = 1.0
    safety: Annotated[float, Field(ge=0, allow_inf_nan=False)] = 2.0
    dynamics: Annotated[float, Field(ge=0, allow_inf_nan=False)] = 0.5


class RouteRequest(WireModel):
    """Visit every stop once from `start` (to `end`), `a` before `b` for each pair."""

    start: Name
    stops: Annotated[list[Name], Field(min_length=1, max_length=40)]
    end: Name | None = None
    precedence: list[Annotated[list[Name], Field(min_length=2, max_length=2)]] = Field(
        default_factory=list
    )
    weights: RouteWeights = Field(default_factory=RouteWeights)
    avoid: list[Annotated[list[Name], Field(min_length=2, max_length=2)]] = Field(
        default_factory=list,
        max_length=40,
        description="corridors (both ends) to treat as blocked: what a robot just saw "
        "in its way, before the EKG has taken the observation",
    )


class AttentionRequest(WireModel):
    """Score the subgraph of these entities, or of the entities a plan names."""

    model_config = ConfigDict(
        json_schema_extra={"oneOf": [{"required": ["entities"]}, {"required": ["plan"]}]}
    )

    entities: Annotated[list[Name], Field(min_length=1, max_length=100)] | None = None
    plan: TaskPlan | None = None

    @model_validator(mode="after")
    def _exactly_one(self) -> AttentionRequest:
        if (self.entities is None) == (self.plan is None):
            raise ValueError("give exactly one of entities, plan")
        return self


class AttentionResponse(ResponseModel):
    weights: dict[str, float]
    model: str


class ValidatorHealth(ResponseModel):
    status: Literal["ok", "unavailable"]
    ekg: str
    model: str | None
    error: str | None = None
    supervisor: Supervision | None = Field(
        None, description="the stack's supervision, when it runs under services.stack"
    )
