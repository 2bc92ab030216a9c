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
