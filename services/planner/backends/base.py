"""The planner-backend port: analyse an instruction, write a plan for a grounded frame.

ERCP's loop (ground, ask, refine) is the planner's own and the same for every
backend; a backend supplies the two steps a language model can do: understanding the
instruction and writing the plan. The rules backend does both without model weights.
"""

from __future__ import annotations

from abc import ABC, abstractmethod

from services.contracts.plan import TaskPlan
from services.contracts.planner import QuestionOut, TaskFrame
from services.planner.knowledge import Knowledge


class PlannerBackend(ABC):
    name: str = ""

    @abstractmethod
    async def analyse(self, instruction: str, knowledge: Knowledge) -> TaskFrame:
        """The task and slot phrases of an instruction."""

    @abstractmethod
    async def generate(
        self, frame: TaskFrame, instruction: str, knowledge: Knowledge, plan_id: str
    ) -> TaskPlan:
        """A task plan for a frame whose slots are grounded EKG names."""

    async def phrase(self, question: QuestionOut, frame: TaskFrame, instruction: str) -> str:
        """The wording of a question; the options are the EKG's and never change."""
        return question.text

    async def health(self) -> str | None:
        """`ok` or `unavailable` for a backend that depends on a server; None otherwise."""
        return None

    async def close(self) -> None:
        return None
