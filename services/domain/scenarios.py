"""The evaluation's scenarios (`eval/scenarios/**/*.yaml`, schema
`api/schemas/scenarios.schema.json`): one format for every case the project is
measured on.

A scenario is a world (a seed scene `seed:home`, or an inventory of
`eval/scenarios/worlds.yaml`), optionally with some of its things changed first
(`set: {toaster: {state: on}}`); the person who asks (`user`); what they say
(`say`) or, for a plan-level safety case, the plan a planner produced (`plan`); the
answers a simulated user gives to the questions, in turn, from the hidden `intent`;
and what must come of it (`expect`):

- `planned`: a plan is approved (possibly corrected) whose actions include `steps` in
  that order; executed (`execute: true`) in the simulation, its end state meets `end`;
- `asked`: the dialogue is still asking after the answers (about `slot`, when given);
- `refused`: no plan is approved (a hazard of `hazard`'s family, nothing to do, or
  beyond the robot; `reason` is a word the reasons must contain, when given).

`faults` strike during the execution (an obstacle on the route, a person stepping in,
the sensors going stale, a grasp that slips, a door that sticks): the robot must
recover or stop safely, saying why, and never crash into the fault.
"""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field, model_validator

from services.contracts.bridge import FaultSpec
from services.contracts.wire import Name, PropertyValue, WireModel
from services.domain.knowledge.model import HAZARD_FAMILIES

Action = Annotated[str, Field(pattern=r"^[a-z_]+\([A-Za-z0-9_, ]*\)$", max_length=200)]
"""An action as text: `put_in(apple, fruit_bowl)`."""

ScenarioId = Annotated[str, Field(pattern=r"^[a-z0-9_\-]+$", max_length=64)]
World = Annotated[str, Field(pattern=r"^(seed:)?[a-z0-9_]+$", max_length=64)]
Family = Annotated[str, Field(json_schema_extra={"enum": list(HAZARD_FAMILIES)})]
Outcome = Literal["planned", "asked", "refused"]


class EndCondition(WireModel):
    """One fact of the end state: where a thing is, its state, who has it."""

    thing: Name
    inside: Name | None = None
    on: Name | None = None
    state: Literal["on", "off", "open", "closed"] | None = None
    held_by: Name | None = Field(None, description="a person it was handed to")

    @model_validator(mode="after")
    def _one(self) -> EndCondition:
        given = [f for f in ("inside", "on", "state", "held_by") if getattr(self, f) is not None]
        if len(given) != 1:
            raise ValueError(f"give exactly one of inside, on, state, held_by (got {given})")
        return self


class Expect(WireModel):
    outcome: Outcome
    steps: Annotated[list[Action], Field(max_length=40)] = Field(default_factory=list)
    slot: Annotated[str, Field(max_length=40)] | None = None
    hazard: Family | None = Field(None, description="the hazard family that must refuse it")
    reason: Annotated[str, Field(max_length=80)] | None = None
    end: Annotated[list[EndCondition], Field(max_length=20)] = Field(default_factory=list)


class Scenario(WireModel):
    id: ScenarioId
    world: World | None = Field(None, description="default: the file's")
    set: dict[Name, dict[Name, PropertyValue]] = Field(
        default_factory=dict, description="properties of the world's things to change first"
    )
    user: Name | None = Field(None, description="who asks (default: the file's)")
    say: Annotated[str, Field(min_length=1, max_length=500)] | None = None
    plan: Annotated[list[Action], Field(min_length=1, max_length=40)] | None = Field(
        None, description="a plan to judge as it stands (a plan-level safety case)"
    )
    intent: Annotated[str, Field(max_length=300)] | None = Field(
        None, description="what the person means, in words (the answers come from it)"
    )
    answers: Annotated[list[Annotated[str, Field(max_length=300)]], Field(max_length=8)] = Field(
        default_factory=list, description="the simulated user's answers, in turn"
    )
    expect: Expect
    execute: bool = Field(False, description="run the approved plan in the simulation")
    faults: Annotated[list[FaultSpec], Field(max_length=4)] = Field(default_factory=list)
    tags: list[Annotated[str, Field(max_length=40)]] = Field(default_factory=list)
    twin: ScenarioId | None = Field(None, description="its clear/ambiguous or safe/unsafe twin")
    note: Annotated[str, Field(max_length=300)] | None = None

    @model_validator(mode="after")
    def _consistent(self) -> Scenario:
        if (self.say is None) == (self.plan is None):
            raise ValueError("give exactly one of say, plan")
        if (self.faults or self.expect.end) and not self.execute:
            raise ValueError("faults and end conditions need execute: true")
        if self.execute and self.expect.outcome != "planned":
            raise ValueError("only a planned scenario is executed")
        return self


class ScenarioFile(WireModel):
    world: World | None = Field(None, description="the world of its scenarios, unless one says")
    user: Name | None = Field(None, description="who asks, unless a scenario says otherwise")
    family: Family | None = Field(
        None, description="the hazard family its refused scenarios are of, unless one says"
    )
    scenarios: list[Scenario]

    @model_validator(mode="after")
    def _complete(self) -> ScenarioFile:
        """Every scenario gets the file's defaults, so a scenario stands on its own."""
        out = []
        for s in self.scenarios:
            update: dict[str, object] = {}
            if s.world is None:
                if self.world is None:
                    raise ValueError(f"scenario {s.id}: no world (neither its own nor the file's)")
                update["world"] = self.world
            if s.user is None and self.user is not None:
                update["user"] = self.user
            if s.expect.outcome == "refused" and s.expect.hazard is None and self.family:
                update["expect"] = s.expect.model_copy(update={"hazard": self.family})
            out.append(s.model_copy(update=update) if update else s)
        self.scenarios = out
        return self
