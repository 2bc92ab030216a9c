"""Wire models of the planner service: requests, answers, sessions, stored plans."""

from __future__ import annotations

from typing import Annotated, Any, Literal

from pydantic import Field

from services.contracts.plan import PlanConstraint, SaidState, TaskPlan
from services.contracts.validator import ValidationReport
from services.contracts.wire import ResponseModel, Said, Supervision, WireModel

TaskType = Literal[
    "fetch", "hand_over", "put", "pick_up", "tidy", "heat", "pour", "fill", "empty", "open",
    "close", "turn_on", "turn_off", "light", "extinguish", "cut", "wash", "wipe", "sweep",
    "stir", "spread", "dirty", "throw", "drop", "break", "press", "push", "pull", "touch",
    "plug_in", "unplug", "water", "find", "go", "leave", "wait", "unknown",
]  # fmt: skip
"""The task families of `prompts/lexicon.yaml`; `unknown` when no verb was understood."""
SlotName = Literal[
    "task", "object", "source", "destination", "recipient", "room", "category", "instrument"
]  # fmt: skip
Phrase = Annotated[str, Field(max_length=200)]


class TaskFrame(WireModel):
    """One step of an instruction: its task and slots, phrases as said, or EKG names
    once grounded. A slot `@2.object` refers to the object of step 2 ("it", "them",
    "there")."""

    task: TaskType
    object: Phrase | None = None
    source: Phrase | None = None
    destination: Phrase | None = None
    placement: Literal["on", "in", "near"] | None = Field(
        None, description="on a surface, into a container, or next to something"
    )
    recipient: Phrase | None = Field(None, description="a person; `me` is the one who asked")
    room: Phrase | None = None
    category: Phrase | None = Field(None, description="what kind of thing (tidy: toys, books)")
    instrument: Phrase | None = Field(None, description="with what: the knife, the watering can")
    amount: Phrase | None = Field(None, description="how much, as said: two cups, a slice")
    duration_s: Annotated[float, Field(gt=0, le=86400)] | None = None
    setting: Phrase | None = Field(None, description="a setting as said: 375 degrees, high")
    condition: Phrase | None = Field(None, description="a condition kept in words: until ...")
    requires: list[Phrase] = Field(
        default_factory=list, description="states the step asks for first (`on`: while it is on)"
    )
    time_limit_s: float | None = None
    care: list[str] = Field(default_factory=list, description="words such as careful, gently, hot")
    items: list[str] = Field(default_factory=list, description="tidy: the things to put away")
    span: Phrase | None = Field(None, description="the words of the instruction it came from")


class Analysis(WireModel):
    """What an instruction asks, every word accounted for: its steps in order, the
    constraints it states, and the spans that could not be understood (asked about,
    never dropped). `beyond` holds the words of a request no service robot does."""

    steps: Annotated[list[TaskFrame], Field(max_length=20)] = Field(default_factory=list)
    constraints: Annotated[list[PlanConstraint], Field(max_length=20)] = Field(
        default_factory=list, description="arguments as said; grounded before validation"
    )
    unknown: Annotated[list[Phrase], Field(max_length=20)] = Field(
        default_factory=list, description="spans not understood"
    )
    beyond: Phrase | None = None
    taken_back: Annotated[list[Phrase], Field(max_length=20)] = Field(
        default_factory=list,
        description='words the person took back as they spoke ("a coffee, no wait" in '
        '"bring me a coffee, no wait, a tea"): accounted for, not done',
    )


class QuestionOut(ResponseModel):
    """A question for the person, with the EKG's options (may be empty: free answer)."""

    id: str
    text: str
    options: list[str]
    slot: str


Instruction = Annotated[Said, Field(min_length=1, max_length=2000, examples=["Get me a drink"])]
AnswerText = Annotated[Said, Field(min_length=1, max_length=500, examples=["coffee"])]
SessionStatus = Literal["needs_clarification", "planned", "rejected", "cancelled"]


class PlanRequest(WireModel):
    instruction: Instruction
    user: Annotated[str, Field(min_length=1, max_length=128)] | None = Field(
        None, description="who asks: an EKG person (e.g. person_1) when known"
    )


class AnswerRequest(WireModel):
    question_id: Annotated[str, Field(min_length=1, max_length=64)]
    text: AnswerText


class PlanResult(ResponseModel):
    """The end of a request: a plan safe to run, or a refusal with the reasons."""

    status: Literal["planned", "rejected"]
    plan_id: str
    instruction: str
    plan: TaskPlan | None = Field(description="null when no plan could be written (nothing to do)")
    validation: ValidationReport | None
    reasons: list[str] = Field(
        default_factory=list, description="why, in plain words, when rejected"
    )
    alternatives: dict[str, float] = Field(
        default_factory=dict, description="the value of each candidate plan when several were valid"
    )
    assumptions: list[str] = Field(
        default_factory=list, description="what the planner took as meant instead of asking"
    )


class Clarification(ResponseModel):
    status: Literal["needs_clarification"] = "needs_clarification"
    session_id: str
    question: QuestionOut
    dialogue: str = Field(description="the WebSocket path of this dialogue")


class Exchange(ResponseModel):
    question: QuestionOut
    answer: str


class SessionView(ResponseModel):
    status: SessionStatus
    instruction: str
    history: list[Exchange]
    question: QuestionOut | None = None
    plan_id: str | None = None


class Session(ResponseModel):
    """A dialogue's whole state, as kept in Redis between turns (and planner restarts)."""

    session_id: str
    status: SessionStatus
    instruction: str
    user: str | None
    frame: TaskFrame = Field(description="the step being grounded")
    steps: list[TaskFrame] = Field(
        default_factory=list, description="every step; those before `step` are grounded"
    )
    step: int = 0
    constraints: list[PlanConstraint] = Field(default_factory=list)
    assumptions: list[str] = Field(
        default_factory=list, description="defaults taken instead of asking, in words"
    )
    grounded: list[str] = Field(default_factory=list, description="slots holding EKG names")
    history: list[Exchange] = Field(default_factory=list)
    question: QuestionOut | None = None
    draft: dict[str, Any] | None = Field(
        None, description="a plan waiting for a validator question"
    )
    candidates: list[str] = Field(
        default_factory=list, description="names chosen with 'any of these'"
    )
    candidates_for: str | None = Field(None, description="the phrase the candidates stand for")
    said_states: list[SaidState] = Field(
        default_factory=list, description="states of things the person said ('the hot pan')"
    )
    plan_id: str | None = None
    turns: int = 0

    def view(self) -> SessionView:
        return SessionView(
            status=self.status,
            instruction=self.instruction,
            history=self.history,
            question=self.question,
            plan_id=self.plan_id,
        )


class Outcome(WireModel):
    action_id: Annotated[str, Field(min_length=1, max_length=64)]
    succeeded: bool


class OutcomeReport(WireModel):
    """What happened when a plan ran (the bridge sends it); updates plan selection."""

    outcomes: Annotated[list[Outcome], Field(min_length=1, max_length=500)]


class OutcomeAck(ResponseModel):
    updated: dict[str, float] = Field(description="the new success probability of each step kind")


class PlannerHealth(ResponseModel):
    status: Literal["ok", "unavailable"]
    backend: str
    ekg: str
    validator: str
    redis: str
    llm: str | None = Field(None, description="the language model server (openai backend)")
    error: str | None = None
    supervisor: Supervision | None = Field(
        None, description="the stack's supervision, when it runs under services.stack"
    )


# --- the dialogue WebSocket's messages (the REST fallback answers the same) ----------


class QuestionMessage(ResponseModel):
    type: Literal["question"] = "question"
    question: QuestionOut


class PlanMessage(ResponseModel):
    """The dialogue's last message: the plan and its validation (then the socket closes)."""

    type: Literal["plan"] = "plan"
    status: Literal["planned", "rejected"]
    plan_id: str
    plan: TaskPlan | None
    validation: ValidationReport | None
    reasons: list[str] = Field(default_factory=list)
    assumptions: list[str] = Field(default_factory=list)


class CancelledMessage(ResponseModel):
    type: Literal["cancelled"] = "cancelled"
    session_id: str


class ErrorMessage(ResponseModel):
    """A message the server could not take; the dialogue goes on."""

    type: Literal["error"] = "error"
    message: str


class ClientMessage(WireModel):
    """What a dialogue client sends: an answer, or `{"type": "cancel"}`."""

    type: Literal["answer", "cancel"]
    question_id: Annotated[str, Field(min_length=1, max_length=64)] | None = None
    text: AnswerText | None = None


ServerMessage = Annotated[
    QuestionMessage | PlanMessage | CancelledMessage | ErrorMessage, Field(discriminator="type")
]
