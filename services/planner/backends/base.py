"""The planner-backend port: analyse an instruction, write a plan for a grounded frame.

ERCP's loop (ground, ask, refine) is the planner's own and the same for every
backend; a backend supplies the two steps a language model can do: understanding the
instruction and writing the plan. The rules backend does both without model weights.
"""

from __future__ import annotations

from abc import ABC, abstractmethod

from services.contracts.plan import PlanConstraint, TaskPlan
from services.contracts.planner import Analysis, QuestionOut, TaskFrame
from services.planner.knowledge import Knowledge


class PlannerBackend(ABC):
    name: str = ""

    @abstractmethod
    async def analyse(self, instruction: str, knowledge: Knowledge) -> Analysis:
        """The steps, slot phrases and constraints of an instruction, every span
        accounted for (the planner checks that none was left out)."""

    @abstractmethod
    async def generate(
        self,
        steps: list[TaskFrame],
        instruction: str,
        knowledge: Knowledge,
        plan_id: str,
        constraints: list[PlanConstraint] | None = None,
    ) -> TaskPlan:
        """A task plan covering every step, whose slots are grounded EKG names."""

    async def phrase(self, question: QuestionOut, frame: TaskFrame, instruction: str) -> str:
        """The wording of a question; the options are the EKG's and never change."""
        return question.text

    async def health(self) -> str | None:
        """`ok` or `unavailable` for a backend that depends on a server; None otherwise."""
        return None

    async def close(self) -> None:
        return None
