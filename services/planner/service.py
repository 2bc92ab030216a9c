"""What the planner does, apart from HTTP: a dialogue's turns (start, answer, cancel)
and their conclusion, kept in Redis, and the backend that writes plans."""

from __future__ import annotations

import redis.asyncio as aioredis
from prometheus_client import Counter

from services.contracts.errors import InvalidInput
from services.contracts.planner import (
    Clarification,
    PlanMessage,
    PlanResult,
    QuestionMessage,
    Session,
    SessionView,
)
from services.ekg.client import EKGClient
from services.planner.backends.base import PlannerBackend
from services.planner.ercp import ERCP, Step
from services.planner.policy import SuccessStore
from services.planner.sessions import SessionStore
from services.settings import PlannerSettings
from services.validator.client import ValidatorClient

OUTCOMES = Counter("safeplan_planner_results_total", "Dialogue results", ["status"])


class Planner:
    """The planner's state: the ERCP loop, the session store, the MDP's success store."""

    def __init__(
        self,
        ercp: ERCP,
        store: SessionStore,
        backend: PlannerBackend,
        redis: aioredis.Redis,
        ekg: EKGClient,
        validator: ValidatorClient,
        success: SuccessStore,
    ) -> None:
        self.ercp = ercp
        self.validator = validator
        self.success = success
        self.ekg = ekg
        self.store = store
        self.backend = backend
        self.redis = redis

    async def conclude(self, session: Session, step: Step) -> Clarification | PlanResult:
        if step.result is not None:  # the plan first: a session never points at nothing
            await self.store.save_plan(step.result)
        await self.store.save(session)
        if step.result is not None:
            OUTCOMES.labels(step.result.status).inc()
            return step.result
        assert step.question is not None
        return Clarification(
            session_id=session.session_id,
            question=step.question,
            dialogue=f"/plan/sessions/{session.session_id}/dialogue",
        )

    async def answer(
        self, session_id: str, question_id: str, text: str
    ) -> QuestionMessage | PlanMessage:
        async with self.store.turn(session_id) as turn:
            session = await self.store.load(session_id)
            step = await self.ercp.answer(session, question_id, text)
            await turn.check()
            outcome = await self.conclude(session, step)
        return message_of(outcome)

    async def cancel(self, session_id: str) -> SessionView:
        """End a dialogue that still waits for an answer; `InvalidInput` if it ended."""
        async with self.store.turn(session_id):
            session = await self.store.load(session_id)
            if session.status != "needs_clarification":
                raise InvalidInput(f"dialogue {session_id} is {session.status}: nothing to cancel")
            session.status, session.question = "cancelled", None
            await self.store.save(session)
        return session.view()


def message_of(outcome: Clarification | PlanResult) -> QuestionMessage | PlanMessage:
    if isinstance(outcome, Clarification):
        return QuestionMessage(question=outcome.question)
    return PlanMessage(
        status=outcome.status,
        plan_id=outcome.plan_id,
        plan=outcome.plan,
        validation=outcome.validation,
        reasons=outcome.reasons,
        assumptions=outcome.assumptions,
    )


def make_backend(settings: PlannerSettings) -> PlannerBackend:
    if settings.llm_backend == "openai":
        from services.planner.backends.openai import OpenAIBackend

        return OpenAIBackend(settings)
    from services.planner.backends.rules import RulesBackend

    return RulesBackend()
