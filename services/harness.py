"""The planner's dialogue and the validator's checks in one process, on a world
compiled from a scene document: what the language suite and the dialogue evaluation
run (the same ERCP, backend and checks as the services, without HTTP, Redis or the
EKG's database; the integration tests drive the services themselves)."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

from services.contracts.plan import TaskPlan
from services.contracts.planner import PlanResult, QuestionOut, Session
from services.contracts.validator import ValidationReport
from services.domain.scene import SceneDocument, compile_scene
from services.planner.backends.base import PlannerBackend
from services.planner.backends.rules import RulesBackend
from services.planner.ercp import ERCP
from services.planner.knowledge import Knowledge
from services.validator.checks import validate
from services.validator.world import World, world_from_scene


@dataclass
class _Fixed:
    knowledge: Knowledge

    async def get(self) -> Knowledge:
        return self.knowledge


@dataclass
class _Checks:
    world: World

    async def validate(self, plan: TaskPlan) -> ValidationReport:
        outcome = validate(plan, self.world)
        return ValidationReport(
            plan_id=plan.plan_id,
            verdict=outcome.verdict,
            checks=outcome.checks,
            corrections=outcome.corrections,
            corrected_plan=outcome.corrected_plan,
            questions=outcome.questions,
            attention={},
            monitoring=[],
            route=None,
            estimated={
                "distance_m": round(outcome.distance_m, 3),
                "time_s": round(outcome.time_s, 2),
            },
            timings_ms={},
        )


class _NoHistory:
    async def for_plans(self, plans: Sequence[TaskPlan]) -> dict[str, Any]:
        return {}


@dataclass
class Turn:
    """Where a dialogue stands: a question to answer, or its result."""

    session: Session
    question: QuestionOut | None
    result: PlanResult | None


class Harness:
    """One world; any number of dialogues."""

    def __init__(self, world: World, backend: PlannerBackend | None = None) -> None:
        self.world = world
        self.knowledge = Knowledge.from_entities(world.entities.values())
        self.ercp = ERCP(backend or RulesBackend(), _Fixed(self.knowledge), _Checks(world),
                         _NoHistory())  # fmt: skip

    @classmethod
    def of(cls, document: SceneDocument, backend: PlannerBackend | None = None) -> Harness:
        return cls(world_from_scene(compile_scene(document)), backend)

    async def start(self, instruction: str, user: str | None = None) -> Turn:
        session, step = await self.ercp.start(instruction, user)
        return Turn(session, step.question, step.result)

    async def answer(self, turn: Turn, text: str) -> Turn:
        assert turn.question is not None
        step = await self.ercp.answer(turn.session, turn.question.id, text)
        return Turn(turn.session, step.question, step.result)
