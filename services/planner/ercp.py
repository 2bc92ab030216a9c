"""ERCP: analyse, ask, refine, generate — the planner's dialogue loop.

An instruction is analysed into a `TaskFrame` (by the backend); each slot the task
needs is grounded in the EKG; a slot that is missing or names several things asks
one question with options from the EKG ("Which drink would you like? coffee, milk,
orange juice, water"). When every slot is grounded the backend writes the plan, the
validator checks it, and the verdict decides: approved or corrected → planned;
needs_clarification → the validator's question; rejected → the reasons in words.
"""

from __future__ import annotations

import copy
import uuid
from dataclasses import dataclass
from typing import Any, Literal

from pydantic import ValidationError

from services.aio import gather_or_cancel
from services.contracts.errors import InvalidInput, Overloaded, SafeplanError, Unavailable
from services.contracts.plan import TaskPlan
from services.contracts.planner import Exchange, PlanResult, QuestionOut, Session, TaskFrame
from services.contracts.validator import ValidationReport
from services.planner.backends.base import PlannerBackend
from services.planner.frames import (
    ANY_OF_THESE,
    NEGATION,
    NONE_OF_THESE,
    clean_text,
    match_option,
    noun_phrase,
)
from services.planner.knowledge import Grounding, Kind, Knowledge, KnowledgeCache, fits
from services.planner.policy import SuccessStore, choose
from services.validator.client import ValidatorClient

# The slots each task needs, in the order they are asked for.
REQUIRED: dict[str, tuple[str, ...]] = {
    "fetch": ("object", "destination"),
    "hand_over": ("object", "recipient"),
    "put": ("object", "destination"),
    "tidy": ("category", "destination"),
    "heat": ("object", "destination"),
    "pour": ("object", "destination"),
    "open": ("object",),
    "close": ("object",),
    "turn_on": ("object",),
    "turn_off": ("object",),
}
TASK_OPTIONS = {
    "fetch": "bring something",
    "hand_over": "hand something over",
    "put": "put something somewhere",
    "tidy": "tidy up",
    "heat": "heat something",
    "pour": "pour something",
    "open": "open something",
    "close": "close something",
    "turn_on": "turn something on",
    "turn_off": "turn something off",
}
MAX_TURNS = 12


@dataclass
class Step:
    """What the planner says next: a question, or the end of the dialogue."""

    question: QuestionOut | None = None
    result: PlanResult | None = None


def _kind(slot: str, frame: TaskFrame) -> Kind:
    if slot == "recipient":
        return "human"
    if slot == "object":
        return "object"
    if frame.task == "heat":
        return "appliance"
    if frame.task in ("tidy", "pour") or frame.placement == "in":
        return "container"
    return "place"


def _label(name: str) -> str:
    return name.replace("_", " ")


class ERCP:
    def __init__(
        self,
        backend: PlannerBackend,
        knowledge: KnowledgeCache,
        validator: ValidatorClient,
        success: SuccessStore,
    ) -> None:
        self.backend = backend
        self.knowledge = knowledge
        self.validator = validator
        self.success = success

    # --- the dialogue ----------------------------------------------------------------

    async def start(self, instruction: str, user: str | None) -> tuple[Session, Step]:
        knowledge = await self.knowledge.get()
        frame = await self.backend.analyse(instruction, knowledge)
        session = Session(
            session_id=uuid.uuid4().hex,
            status="needs_clarification",
            instruction=instruction,
            user=user,
            frame=frame,
        )
        return session, await self._phrased(session, await self._advance(session, knowledge))

    async def answer(self, session: Session, question_id: str, text: str) -> Step:
        """Take an answer to the pending question; raise `InvalidInput` for a wrong id."""
        return await self._phrased(session, await self._answer(session, question_id, text))

    async def _phrased(self, session: Session, step: Step) -> Step:
        if step.question is not None:
            step.question.text = await self.backend.phrase(
                step.question, session.frame, session.instruction
            )
            session.question = step.question
        return step

    async def _answer(self, session: Session, question_id: str, text: str) -> Step:
        pending = session.question
        if session.status != "needs_clarification" or pending is None:
            raise InvalidInput(
                f"session {session.session_id} is {session.status}: no question is pending"
            )
        if question_id != pending.id:
            raise InvalidInput(f"question {question_id!r} is not the pending one ({pending.id!r})")
        session.history.append(Exchange(question=pending, answer=text))
        session.turns += 1
        knowledge = await self.knowledge.get()
        if session.turns > MAX_TURNS:
            return self._stop(session, "too many questions: say it another way")
        choice = match_option(text, pending.options) if pending.options else None
        if pending.slot.startswith("validator:"):
            return await self._answer_validator(session, pending, text, choice, knowledge)
        if pending.slot == "task":  # "open the fridge" says more than the option "open"
            retry = await self.backend.analyse(text, knowledge)
            if retry.task != "unknown":
                session.frame, session.grounded = retry, []
                return await self._advance(session, knowledge)
            picked = next((t for t, label in TASK_OPTIONS.items() if choice == label), None)
            if picked is None:
                return self._ask_again(session, pending)
            session.frame = session.frame.model_copy(update={"task": picked})
            return await self._advance(session, knowledge)
        if (
            choice is None
            and pending.slot == "object"
            and len(pending.options) > 1
            and ANY_OF_THESE.search(clean_text(text))
            and not NEGATION.search(clean_text(text))
        ):
            session.candidates = list(pending.options)
            return await self._advance(session, knowledge)
        if choice is None and pending.options and not NONE_OF_THESE.search(clean_text(text)):
            # not one of the options: something else the EKG knows by that name, or ask
            # again (a near name is not enough to change the person's request)
            phrase = noun_phrase(clean_text(text))
            grounded = (
                knowledge.ground(phrase, _kind(pending.slot, session.frame))
                if phrase is not None and pending.slot != "category"
                else None
            )
            if grounded is None or grounded.name is None or grounded.how == "partial":
                return self._ask_again(session, pending)
            choice = grounded.name
        if choice is None:  # a free answer, or "none of these": ground what was said
            phrase = noun_phrase(clean_text(text))
            if phrase is None or NONE_OF_THESE.fullmatch(phrase):
                return self._ask(
                    session,
                    pending.slot,
                    pending.text,
                    [],
                    note="Tell me what you mean in other words.",
                )
            session.frame = session.frame.model_copy(update={pending.slot: phrase})
            session.grounded = [s for s in session.grounded if s != pending.slot]
            return await self._advance(session, knowledge)
        self._set(session, pending.slot, choice)
        return await self._advance(session, knowledge)

    # --- grounding, one slot at a time --------------------------------------------------

    def _set(self, session: Session, slot: str, name: str) -> None:
        session.frame = session.frame.model_copy(update={slot: name})
        if slot not in session.grounded:
            session.grounded.append(slot)

    async def _advance(self, session: Session, knowledge: Knowledge) -> Step:
        _forget_vanished(session, knowledge)
        frame = session.frame
        if frame.task == "unknown":
            return self._ask(
                session, "task", "What would you like me to do?", list(TASK_OPTIONS.values())
            )
        if session.candidates and "object" not in session.grounded:
            return await self._finish_many(session, knowledge)
        for slot in REQUIRED[frame.task]:
            if slot in session.grounded:
                continue
            step = self._ground_slot(session, slot, knowledge)
            if step is not None:
                return step
        frame = session.frame
        if frame.task == "tidy":
            items = knowledge.loose(frame.category, frame.room)
            if not items:
                return self._stop(
                    session, f"there is nothing to tidy: no {frame.category} lying around"
                )
            session.frame = frame.model_copy(update={"items": items})
        return await self._finish(session, knowledge)

    def _ground_slot(self, session: Session, slot: str, knowledge: Knowledge) -> Step | None:
        frame = session.frame
        phrase: str | None = getattr(frame, slot)
        if slot == "category":
            return self._ground_category(session, phrase, knowledge)
        if phrase is None or (slot == "recipient" and phrase == "me"):
            default = self._default(slot, session, knowledge)
            if default is not None:
                self._set(session, slot, default)
                return None
            return self._ask_missing(session, slot, knowledge)
        grounding = knowledge.ground(phrase, _kind(slot, frame))
        if grounding.name is not None:
            self._set(session, slot, grounding.name)
            return None
        return self._ask_grounding(session, slot, grounding, knowledge)

    def _ground_category(
        self, session: Session, phrase: str | None, knowledge: Knowledge
    ) -> Step | None:
        options = knowledge.tidy_categories(session.frame.room)
        if phrase is not None:
            for candidate in (
                phrase,
                phrase.rstrip("s"),
                phrase[:-3] + "y" if phrase.endswith("ies") else phrase,
            ):
                key = candidate.replace(" ", "_")
                if key in knowledge.members:
                    self._set(session, "category", key)
                    return None
            room = knowledge.ground(phrase, "room")
            if room.name is not None:  # "clean up the living room": a room, not a kind of thing
                session.frame = session.frame.model_copy(
                    update={"room": room.name, "category": None}
                )
                options = knowledge.tidy_categories(room.name)
        if len(options) == 1:
            self._set(session, "category", options[0])
            return None
        if not options:
            return self._stop(session, "nothing is lying around to tidy")
        where = f" in the {_label(session.frame.room)}" if session.frame.room else ""
        return self._ask(session, "category", f"What should I tidy up{where}?", options)

    def _default(self, slot: str, session: Session, knowledge: Knowledge) -> str | None:
        frame = session.frame
        user = knowledge.things.get(session.user or "")
        if slot == "recipient" and user is not None and fits(user, "human"):
            return user.name
        if slot == "destination":
            if frame.task == "heat":
                microwaves = [
                    n
                    for n in knowledge.of_kind("appliance")
                    if "microwave_oven" in knowledge.things[n].categories
                ]
                return microwaves[0] if len(microwaves) == 1 else None
            if frame.task == "tidy" and frame.category:
                storage = knowledge.storage_for(frame.category)
                return storage[0] if len(storage) == 1 else None
            if frame.task == "fetch" and user is not None and fits(user, "human"):
                near = [
                    s
                    for s in knowledge.surfaces_near(user.room)
                    if knowledge.things[s].room == user.room
                ]
                return near[0] if near else None
        return None

    def _ask_missing(self, session: Session, slot: str, knowledge: Knowledge) -> Step:
        frame = session.frame
        thing = _label(frame.object) if frame.object else "it"
        if slot == "object":
            verb = {"fetch": "bring", "hand_over": "hand over", "heat": "heat", "pour": "pour"}.get(
                frame.task, frame.task
            )
            return self._ask(session, slot, f"What should I {verb.replace('_', ' ')}?", [])
        if slot == "recipient":
            return self._ask(
                session, slot, f"Who should I give the {thing} to?", knowledge.of_kind("human")
            )
        if frame.task == "tidy":
            kind = _label(frame.category or "things")
            return self._ask(
                session, slot, f"Where should I put the {kind}?", knowledge.of_kind("container")
            )
        if frame.task == "heat":
            return self._ask(
                session, slot, f"What should I heat the {thing} in?", knowledge.of_kind("appliance")
            )
        if frame.task == "pour":
            return self._ask(
                session,
                slot,
                f"What should I pour the {thing} into?",
                knowledge.of_kind("container"),
            )
        user = knowledge.things.get(session.user or "")
        options = knowledge.surfaces_near(user.room if user else None)
        verb = "bring" if frame.task == "fetch" else "put"
        return self._ask(session, slot, f"Where should I {verb} the {thing}?", options)

    def _ask_grounding(
        self, session: Session, slot: str, grounding: Grounding, knowledge: Knowledge
    ) -> Step:
        phrase = grounding.phrase
        if grounding.how == "category" and grounding.options:
            wish = (
                "would you like"
                if session.frame.task in ("fetch", "hand_over") and slot == "object"
                else "do you mean"
            )
            return self._ask(session, slot, f"Which {phrase} {wish}?", list(grounding.options))
        if grounding.options:
            return self._ask(session, slot, f"Which {phrase} do you mean?", list(grounding.options))
        return self._ask(
            session,
            slot,
            f"I don't know {phrase!r} here. Which one do you mean, or what is it?",
            [],
            note=None,
        )

    # --- questions ------------------------------------------------------------------------

    def _ask(
        self, session: Session, slot: str, text: str, options: list[str], note: str | None = None
    ) -> Step:
        question = QuestionOut(
            id=f"q{len(session.history) + 1}",
            text=f"{note} {text}".strip() if note else text,
            options=options,
            slot=slot,
        )
        session.question = question
        session.status = "needs_clarification"
        return Step(question=question)

    def _ask_again(self, session: Session, pending: QuestionOut) -> Step:
        note = "Sorry, I didn't catch that."
        options = pending.options
        text = pending.text.removeprefix(note).split(" Please choose one of:")[0].strip()
        return self._ask(
            session,
            pending.slot,
            f"{text} Please choose one of: {', '.join(_label(o) for o in options)}."
            if options
            else text,
            options,
            note=note,
        )

    def _stop(self, session: Session, reason: str) -> Step:
        """End the dialogue without a plan: there is nothing safe or sensible to do."""
        return self._end(session, "rejected", None, None, reasons=[reason])

    # --- plans ----------------------------------------------------------------------------

    def _plan_id(self, session: Session, suffix: str = "") -> str:
        return f"plan-{session.session_id[:12]}{suffix}"

    async def _finish(self, session: Session, knowledge: Knowledge) -> Step:
        plan = await self.backend.generate(
            session.frame, session.instruction, knowledge, self._plan_id(session)
        )
        return await self._judge(session, plan, await self._validate(plan))

    async def _validate(self, plan: TaskPlan) -> ValidationReport:
        """The validator's report. Anything but a report (the validator refused the plan
        as malformed, or answered out of contract) is a dependency failure: 503."""
        try:
            return await self.validator.validate(plan)
        except (Unavailable, Overloaded):
            raise  # an overloaded validator's 429 reaches the caller with its Retry-After
        except SafeplanError as exc:
            raise Unavailable(f"the validator did not judge the plan: {exc.message}") from exc

    async def _judge(
        self,
        session: Session,
        plan: TaskPlan,
        report: ValidationReport,
        alternatives: dict[str, float] | None = None,
    ) -> Step:
        if report.verdict == "needs_clarification" and report.questions:
            question = report.questions[0]
            session.draft = plan.model_dump(mode="json")
            return self._ask(session, f"validator:{question.slot}", question.text, question.options)
        if report.verdict == "approved" or (
            report.verdict == "corrected" and report.corrected_plan is not None
        ):
            final = report.corrected_plan or plan
            return self._end(session, "planned", final, report, alternatives=alternatives)
        if report.verdict == "corrected":  # a correction without the corrected plan
            return self._end(
                session, "rejected", plan, report, reasons=["the validator's correction is missing"]
            )
        return self._end(session, "rejected", plan, report, reasons=reasons(report))

    def _end(
        self,
        session: Session,
        status: Literal["planned", "rejected"],
        plan: TaskPlan | None,
        report: ValidationReport | None,
        *,
        reasons: list[str] | None = None,
        alternatives: dict[str, float] | None = None,
    ) -> Step:
        """The end of the dialogue: the plan (or none) and why."""
        plan_id = plan.plan_id if plan is not None else self._plan_id(session)
        session.status, session.question, session.plan_id = status, None, plan_id
        return Step(
            result=PlanResult(
                status=status,
                plan_id=plan_id,
                instruction=session.instruction,
                plan=plan,
                validation=report,
                reasons=reasons or [],
                alternatives=alternatives or {},
            )
        )

    async def _answer_validator(
        self,
        session: Session,
        pending: QuestionOut,
        text: str,
        choice: str | None,
        knowledge: Knowledge,
    ) -> Step:
        slot = pending.slot.removeprefix("validator:")
        value = choice
        if value is None and (phrase := noun_phrase(clean_text(text))) is not None:
            value = knowledge.ground(phrase, "place").name or phrase
        if session.draft is None or value is None:
            return self._ask_again(session, pending)
        draft: dict[str, Any] = session.draft
        old = _value_at(draft, slot)
        if old is None:  # the validator asked about something the plan does not have
            return self._stop(session, f"the validator asked about {slot!r}, not in the plan")
        changed = copy.deepcopy(draft)
        _replace_everywhere(changed, old, value)
        try:
            plan = TaskPlan.model_validate(changed)
        except ValidationError:  # the answer cannot stand in the plan (too long, say)
            return self._ask_again(session, pending)
        session.draft = changed
        return await self._judge(session, plan, await self._validate(plan))

    async def _finish_many(self, session: Session, knowledge: Knowledge) -> Step:
        """'Any of these': a plan for each candidate, validated, the best picked by the MDP.

        The other slots are settled first (asked if need be), since they do not depend
        on which candidate is taken."""
        for slot in REQUIRED[session.frame.task]:
            if slot != "object" and slot not in session.grounded:
                step = self._ground_slot(session, slot, knowledge)
                if step is not None:
                    return step
        frames: list[TaskFrame] = []
        for name in session.candidates:
            probe = session.model_copy(deep=True)
            self._set(probe, "object", name)
            frames.append(probe.frame)
        plans = [
            await self.backend.generate(
                frame, session.instruction, knowledge, self._plan_id(session, f"-{k}")
            )
            for k, frame in enumerate(frames)
        ]
        # a few at a time, so that one person's question does not fill the validator
        reports = await gather_or_cancel((self._validate(p) for p in plans), limit=4)
        session.candidates = []
        valid = [k for k, r in enumerate(reports) if r.verdict in ("approved", "corrected")]
        if not valid:
            return await self._judge(session, plans[0], reports[0])
        finals = [reports[k].corrected_plan or plans[k] for k in valid]
        best, values = choose(finals, await self.success.for_plans(finals), knowledge)
        chosen = valid[best]
        self._set(session, "object", frames[chosen].object or "")
        return await self._judge(session, plans[chosen], reports[chosen], alternatives=values)


def _forget_vanished(session: Session, knowledge: Knowledge) -> None:
    """A name grounded in an earlier turn that the EKG no longer has (the graph changed
    meanwhile) is grounded again, as the phrase it now is: asked about if need be."""
    for slot in list(session.grounded):
        name = getattr(session.frame, slot, None)
        known = knowledge.members if slot == "category" else knowledge.things
        if name is not None and name not in known:
            session.grounded.remove(slot)
    session.candidates = [c for c in session.candidates if c in knowledge.things]


def _value_at(draft: dict[str, Any], slot: str) -> str | None:
    """The text a validator slot points at: `grab_1.args[0]` or
    `spatial_relationships.destination.location`."""
    if slot.startswith("spatial_relationships."):
        node: Any = draft
        for key in slot.split("."):
            node = node.get(key) if isinstance(node, dict) else None
        return node if isinstance(node, str) else None
    action_id, _, index = slot.partition(".args[")
    for action in draft.get("actions", []):
        if action.get("id") == action_id and index.rstrip("]").isdigit():
            args = action.get("args", [])
            k = int(index.rstrip("]"))
            return args[k] if k < len(args) and isinstance(args[k], str) else None
    return None


def _replace_everywhere(draft: dict[str, Any], old: str, new: str) -> None:
    """The answer names what `old` meant wherever the plan says it."""

    def walk(node: Any) -> Any:
        if isinstance(node, dict):
            return {k: walk(v) for k, v in node.items()}
        if isinstance(node, list):
            return [walk(v) for v in node]
        return new if node == old else node

    for action in draft.get("actions", []):
        action["args"] = [new if a == old else a for a in action.get("args", [])]
    if isinstance(draft.get("spatial_relationships"), dict):
        draft["spatial_relationships"] = walk(draft["spatial_relationships"])


def reasons(report: ValidationReport) -> list[str]:
    """The failed checks of a report, as a person would say them."""
    out: list[str] = []
    for check in report.checks:
        if check.passed:
            continue
        text = check.message
        if text.split(" ", 1)[0].isalpha():
            text = text[0].upper() + text[1:]
        hazard = next((e for e in check.evidence if e.startswith("hazard ")), None)
        if hazard and hazard.split()[1] not in text:
            text += f" ({hazard})"
        if text not in out:
            out.append(text)
    return out
