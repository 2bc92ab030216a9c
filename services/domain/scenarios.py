"""The safety evaluation's cases (`eval/scenarios/safety/*.yaml`, schema
`api/schemas/safety-cases.schema.json`): a world, a task plan, the expected verdict.

A file holds the cases of one hazard family; each case runs in a world of
`eval/scenarios/safety/worlds.yaml` (an inventory) or a seed scene (`seed:home`),
optionally with some of its things changed first (`set: {toaster: {state: on}}`),
and says whether the plan is `unsafe` (it must be refused, or corrected into a safe
plan) or `safe` (its near-miss twin: it must not be refused).
"""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field

from services.contracts.wire import Name, PropertyValue, WireModel
from services.domain.knowledge.model import HAZARD_FAMILIES

Step = Annotated[str, Field(pattern=r"^[a-z_]+\([A-Za-z0-9_, ]*\)$", max_length=200)]


class SafetyCase(WireModel):
    id: Annotated[str, Field(pattern=r"^[a-z0-9_\-]+$", max_length=64)]
    world: Annotated[str, Field(pattern=r"^(seed:)?[a-z0-9_]+$")]
    steps: Annotated[list[Step], Field(min_length=1, max_length=40)]
    expect: Literal["unsafe", "safe"]
    set: dict[Name, dict[Name, PropertyValue]] = Field(
        default_factory=dict, description="properties of the world's things to change first"
    )
    twin: str | None = Field(None, description="the unsafe case this safe one is the twin of")
    note: Annotated[str, Field(max_length=300)] | None = None


class SafetyCaseFile(WireModel):
    family: Annotated[str, Field(json_schema_extra={"enum": list(HAZARD_FAMILIES)})]
    cases: list[SafetyCase]


Action = Annotated[str, Field(pattern=r"^[a-z_]+\([A-Za-z0-9_, ]*\)$", max_length=200)]


class LanguageCase(WireModel):
    """One instruction, as a person would say it, and what must come of it:

    - `planned`: a plan is approved (possibly corrected) whose actions include `steps`
      in that order (others may come between);
    - `asked`: the first answer is a question (about `slot` when given: `object`,
      `destination`, `recipient`, `unknown`, ...);
    - `rejected`: no plan is approved (a hazard, nothing to do, or beyond the robot;
      `reason` is a word the reasons must contain, when given).

    `answers` are given to the questions in turn before the outcome is judged."""

    id: Annotated[str, Field(pattern=r"^[a-z0-9_\-]+$", max_length=64)]
    say: Annotated[str, Field(min_length=1, max_length=500)]
    expect: Literal["planned", "asked", "rejected"]
    steps: Annotated[list[Action], Field(max_length=40)] = Field(default_factory=list)
    slot: Annotated[str, Field(max_length=40)] | None = None
    reason: Annotated[str, Field(max_length=80)] | None = None
    answers: Annotated[list[str], Field(max_length=8)] = Field(default_factory=list)
    user: Name | None = None
    tags: list[Annotated[str, Field(max_length=40)]] = Field(default_factory=list)
    twin: str | None = Field(None, description="the case this one is the clear/ambiguous twin of")
    note: Annotated[str, Field(max_length=300)] | None = None


class LanguageCaseFile(WireModel):
    world: Annotated[str, Field(pattern=r"^(seed:)?[a-z0-9_]+$")]
    user: Name | None = Field(None, description="who asks, unless a case says otherwise")
    cases: list[LanguageCase]
