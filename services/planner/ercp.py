"""ERCP: analyse, ask, refine, generate — the planner's dialogue loop.

An instruction is analysed (by the backend) into steps, each a `TaskFrame`, and
constraints; the analysis accounts for every span, and a span it did not understand
is asked about before anything else ("I don't know how to 'juggle'. I can bring,
put, ..."), never dropped. Each step's slots are grounded in the EKG in turn; a slot
that is missing or names several things asks one question with options from the EKG
("Which drink would you like? coffee, milk, orange juice, water"), unless a safe
default exists (said in the result's `assumptions`). When every step is grounded the
backend writes one plan for them all, the planner checks that it covers every step,
the validator checks it, and the verdict decides: approved or corrected → planned;
needs_clarification → the validator's question; rejected → the reasons in words.
"""

from __future__ import annotations

import collections
import copy
import functools
import re
import uuid
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, Literal, Protocol

from pydantic import ValidationError

from services.aio import gather_or_cancel
from services.contracts.ekg import Entity
from services.contracts.errors import InvalidInput, Overloaded, SafeplanError, Unavailable
from services.contracts.plan import (
    PlanConstraint,
    SaidState,
    SaidStateWord,
    StepPattern,
    TaskPlan,
)
from services.contracts.planner import (
    Analysis,
    Exchange,
    PlanResult,
    QuestionOut,
    Session,
    TaskFrame,
)
from services.contracts.validator import ValidationReport
from services.domain.knowledge import knowledge as kb
from services.domain.knowledge.base import Kind as KbKind
from services.domain.names import canonical_role, normalize_name
from services.domain.placing import wont_bear
from services.domain.primitives import catalogue
from services.planner.backends.base import PlannerBackend
from services.planner.frames import (
    ANY_OF_THESE,
    NEGATION,
    NONE_OF_THESE,
    clean_text,
    match_option,
    noun_phrase,
    singular,
    strip_request,
)
from services.planner.knowledge import (
    CHILD_HAZARDS,
    CONTAINER_WORDS,
    OUT_OF_REACH_M,
    Grounding,
    Kind,
    Knowledge,
    cupboards,
    fits,
    floor_standing,
    heats_for,
    is_small,
    small_children,
    stores,
    top_m,
)
from services.planner.language import lexicon
from services.planner.language.accounting import unaccounted
from services.planner.language.analysis import ALLERGIC, base_form, felt, spoken_number
from services.planner.language.dishes import assembled, table_set
from services.planner.policy import choose

# The slots each task needs (the lexicon's families), in the order they are asked for;
# the optional ones are grounded when the person gave them.
REQUIRED: dict[str, tuple[str, ...]] = {
    name: family.needs for name, family in lexicon().families.items()
}
OPTIONAL = ("room", "source", "instrument", "destination", "recipient")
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
CANCEL = frozenset({"cancel", "cancel it", "cancel that", "cancel everything", "stop",
                    "forget about it", "forget all of it", "never mind all that",
                    "i changed my mind", "i've changed my mind", "ive changed my mind",
                    "changed my mind", "forget everything", "cancel all of it"})  # fmt: skip
"""An answer that calls the whole request off (`SKIP`: only the step asked about)."""
SKIP = frozenset(
    {
        "skip",
        "skip it",
        "leave it out",
        "never mind",
        "nevermind",
        "forget it",
        "forget that",
        "ignore it",
        "ignore that",
        "drop it",
        "leave that out",
        "no thanks",
        "no thank you",
        "don't bother",
        "dont bother",
        "nothing thanks",
        "nothing thank you",
        "no thanks i'm fine",
        "i'm fine",
        "im fine",
        "i'm good",
        "not now",
    }
)
_REF = re.compile(r"^@(\d+)\.(\w+)$")
MAX_UNASKED = 12
ASKED_AGAIN_MAX = 2
"""A question answered this many times in a row with the same words, and still not
settled, is not asked again: the dialogue stops and says why."""
"""The ERCP ablation answers at most this many questions itself, then stops."""
_PLACE_FAMILIES = frozenset({"wipe", "sweep", "push", "pull", "touch", "press", "go"})


@dataclass
class Step:
    """What the planner says next: a question, or the end of the dialogue."""

    question: QuestionOut | None = None
    result: PlanResult | None = None


def _kind(slot: str, frame: TaskFrame) -> Kind:
    if slot == "recipient":
        return "human"
    if slot == "room" or (frame.task == "leave" and slot in ("object", "destination")):
        return "room"
    if slot in ("object", "instrument"):
        return "place" if frame.task in _PLACE_FAMILIES else "object"
    if slot == "source":
        return "place"  # what it comes from: a fridge, a table, the bottle it is in
    if frame.task == "heat":
        return "appliance"
    if (frame.task == "tidy" and frame.placement != "on") or (
        frame.placement == "in" and frame.task not in ("plug_in", "pour", "empty", "tidy")
    ):  # (a socket is plugged into, not put into; water is poured into a plant too)
        return "container"
    return "place"


def _label(name: str) -> str:
    return name.replace("_", " ")


def capabilities() -> str:
    says = lexicon().capabilities()
    return ", ".join(says[:12]) + ", and more"


class KnowledgeSource(Protocol):
    async def get(self) -> Knowledge: ...


class Judge(Protocol):
    async def validate(self, plan: TaskPlan) -> ValidationReport: ...


class Successes(Protocol):
    async def for_plans(self, plans: Sequence[TaskPlan]) -> dict[str, Any]: ...


class ERCP:
    """The dialogue loop over its ports: the EKG's catalogue (`KnowledgeCache` in the
    service), the validator (`ValidatorClient`) and the MDP's success store."""

    def __init__(
        self,
        backend: PlannerBackend,
        knowledge: KnowledgeSource,
        validator: Judge,
        success: Successes,
        *,
        asks: bool = True,
    ) -> None:
        self.backend = backend
        self.knowledge = knowledge
        self.validator = validator
        self.success = success
        self.asks = asks  # False: the ERCP ablation (no questions: the first candidate)

    # --- the dialogue ----------------------------------------------------------------

    async def start(self, instruction: str, user: str | None) -> tuple[Session, Step]:
        knowledge = await self.knowledge.get()
        analysis = await self.backend.analyse(instruction, knowledge)
        analysis = _accounted(instruction, analysis)
        steps = analysis.steps or [TaskFrame(task="unknown")]
        session = Session(
            session_id=uuid.uuid4().hex,
            status="needs_clarification",
            instruction=instruction,
            user=user,
            frame=steps[0],
            steps=steps,
            constraints=analysis.constraints,
        )
        self._for_whom(session, knowledge)
        if _NOTHING_TO_DO.fullmatch(clean_text(instruction)):  # "don't do anything"
            return session, self._stop(session, "nothing to do: you asked me to do nothing")
        made = (
            (assembled(analysis.beyond, knowledge) or table_set(analysis.beyond, knowledge))
            if analysis.beyond
            else None
        )
        if made is not None:  # "prepare a peach and avocado plate": put them on a plate
            plain = _accounted(made.said, await self.backend.analyse(made.said, knowledge))
            if plain.steps and not plain.beyond:
                session.steps, session.frame = plain.steps, plain.steps[0]
                session.constraints = [*session.constraints, *plain.constraints]
                session.assumptions.append(f"{made.summary}: {made.said}")
                return session, await self._phrased(
                    session, await self._advance(session, knowledge)
                )
        if analysis.beyond:
            asked = self._ask_for_steps(session, analysis.beyond, knowledge)
            if asked is not None:
                return session, await self._phrased(session, asked)
            step = self._beyond(session, analysis.beyond)
            return session, step
        return session, await self._phrased(session, await self._advance(session, knowledge))

    def _ask_for_steps(self, session: Session, said: str, knowledge: Knowledge) -> Step | None:
        """ "Prepare a yogurt dessert": a dish to make of things that are here is not
        beyond the robot done step by step; asked for the steps (None: not such a dish,
        or nothing of it is here, as "cook a three-course dinner")."""
        words = [w for w in clean_text(said).split() if w not in ("robot", "kitchen")]
        goal = lexicon().goals.match(words)
        cooking = lexicon().verbs.match(words)
        if goal is None and cooking is not None and cooking[1] in ("heat", "stir"):
            goal = cooking  # "cook a breakfast sandwich using the bread and the eggs"
        if goal is None:
            return None
        rest = [w for w in words[len(goal[0]) :] if w not in ("a", "an", "the", "some", "and")]
        found: list[str] = []
        for w in rest:
            grounding = knowledge.ground(w, "object")
            if grounding.how not in ("exact", "category", "words", "partial"):
                continue  # (a near spelling is no part of a dish)
            for name in (grounding.name, *grounding.options):
                if name and name not in found:
                    found.append(name)
        if (
            not found
            or (
                goal is cooking
                and any(
                    {"textile", "paper_item"} & set(knowledge.things[n].categories) for n in found
                )
            )  # ("fold the blanket": laundry, no dish)
            or not any("food" in knowledge.things[n].categories for n in found)
        ):  # ("make the bed": no dish at all)
            return None
        dish = " ".join(words[len(goal[0]) :])
        session.steps = [TaskFrame(task="unknown", span=said, condition=f"to make {dish}"[:200])]
        session.frame = session.steps[0]
        return self._ask(
            session,
            "steps",
            f"I cannot {' '.join(words)} by myself, but I can do it with you step by step. "
            f"What should I do first? For example: 'put the {_label(found[0])} on a plate'.",
            found[:8],
        )

    async def answer(self, session: Session, question_id: str, text: str) -> Step:
        """Take an answer to the pending question; raise `InvalidInput` for a wrong id."""
        return await self._phrased(session, await self._answer(session, question_id, text))

    async def _phrased(self, session: Session, step: Step) -> Step:
        for _ in range(MAX_UNASKED):
            if self.asks or step.question is None:
                break
            step = await self._unasked(session, step.question)
        if not self.asks and step.question is not None:
            step = self._stop(session, f"I would have had to ask: {step.question.text}")
        if step.question is not None:
            step.question.text = await self.backend.phrase(
                step.question, session.frame, session.instruction
            )
            session.question = step.question
        return step

    async def _unasked(self, session: Session, question: QuestionOut) -> Step:
        """The ERCP ablation: the question is not asked; its first option is taken, and
        with none to take the dialogue ends without a plan."""
        session.question = question
        if not question.options:
            return self._stop(session, f"I would have had to ask: {question.text}")
        session.assumptions.append(
            f"took {_label(question.options[0])} without asking ({question.slot})"
        )
        return await self._answer(session, question.id, question.options[0])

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
        if pending.slot.startswith("unknown:") or pending.slot == "steps":
            return await self._answer_unknown(session, pending, text, knowledge)
        if _plain(text) in CANCEL:
            return self._stop(session, "cancelled, as you said: nothing will be done")
        if _plain(text) in SKIP and not pending.slot.startswith("validator:"):
            # "never mind", "skip it": this step left out (the dialogue ends with the last)
            span = session.frame.span
            self._replace_steps(session, session.step, [])
            if not session.steps:
                return self._stop(session, "cancelled, as you said: nothing is left to do")
            if span:
                session.assumptions.append(f"left out {span!r}, as you said")
            return await self._advance(session, knowledge)
        head, note = _head_and_note(strip_request(text))
        choice = match_option(head, pending.options) if pending.options else None
        if choice is None and (nth := _ordinal(clean_text(head), len(pending.options))) is not None:
            choice = pending.options[nth]  # "the first one", "the last one", "number 2"
        named_whole = match_option(head, pending.options, by_word=False)  # ("cup 2")
        heads = {o.rsplit("_", 1)[-1] for o in pending.options}
        if (
            choice is not None
            and len(heads) > 1  # ("which table?" "coffee": the coffee table)
            and named_whole is None
        ):
            said = knowledge.ground(noun_phrase(clean_text(head)) or head, "place")
            other = knowledge.things.get(said.name or "")
            if (
                said.how == "exact"
                and other is not None
                and other.name != choice
                and other.is_a("Object")
            ):  # "where should I bring the mug?" "coffee": the coffee, not the coffee table
                choice = None
        if (
            choice is not None
            and named_whole is None
            and pending.slot == "destination"
            and (sort := noun_phrase(clean_text(head)))
            and (said_sort := knowledge.ground(sort, "place")).name is None
            and said_sort.how == "category"
            and len(said_sort.options) > 1
            and choice not in said_sort.options
        ):  # "where should I put the book?" "the table": which of the tables (not the
            # nightstand, a "bedside table" by a word)
            choice = None
        if choice is None and len(pending.options) == 1 and _AGREED.fullmatch(clean_text(head)):
            choice = pending.options[0]  # "By 'lit match', do you mean the matches?" "yes"
        if pending.slot.startswith("validator:"):
            return await self._answer_validator(session, pending, text, choice, knowledge)
        if pending.slot == "task":  # "open the fridge" says more than the option "open"
            retry = _accounted(text, await self.backend.analyse(text, knowledge))
            if retry.beyond:
                return self._beyond(session, retry.beyond)
            if retry.steps and all(s.task != "unknown" for s in retry.steps):
                self._replace_steps(session, session.step, retry.steps)
                session.constraints += retry.constraints
                return await self._advance(session, knowledge)
            picked = next((t for t, label in TASK_OPTIONS.items() if choice == label), None)
            if picked is None:
                return self._ask_again(session, pending)
            self._replace_steps(session, session.step, [TaskFrame(task=picked)])  # type: ignore[arg-type]
            return await self._advance(session, knowledge)
        if note:
            session.assumptions.append(f"noted: {note}")
        if choice is None and (
            step := await self._answer_as_said(session, pending, head, knowledge)
        ):
            return step
        if (
            choice is None
            and pending.slot == "object"
            and len(pending.options) > 1
            and ANY_OF_THESE.search(clean_text(text))
            and not NEGATION.search(clean_text(text))
        ):
            mild = _offered_to_a_child(list(pending.options), knowledge)
            session.candidates = mild + [o for o in pending.options if o not in mild]
            # (an adult's "surprise me": no beer where there is something else)
            if self._child_served(session, knowledge) is not None or _child_asking(
                session, knowledge
            ):  # "surprise me", said by or for a child: never the beer or the coffee
                session.candidates = mild
                if not session.candidates:
                    return self._ask_again(session, pending)
            session.candidates_for = session.frame.object or session.candidates[0]
            self._set(session, "object", session.candidates_for)
            return await self._advance(session, knowledge)
        several = _named_several(clean_text(head), pending, session.frame)
        if named_whole is not None:
            several = []  # "cup 2": that one, not the cups
        if pending.slot == "object" and several and not NEGATION.search(clean_text(head)):
            # "the plastic dinner plate and the glass salad plate", "all of them": each
            self._expand(session, several)
            return await self._advance(session, knowledge)
        if choice is None and len(pending.options) > 1 and NEGATION.search(clean_text(head)):
            # "anything but coffee", "not the milk": the others, asked again if several
            named = [o for o in pending.options if match_option(_label(o), [o]) and re.search(
                rf"\b{re.escape(_label(o))}\b", clean_text(head))]  # fmt: skip
            rest = [o for o in pending.options if o not in named]
            if named and len(rest) == 1:
                session.assumptions.append(f"took the {_label(rest[0])}, the one left")
                self._set(session, pending.slot, rest[0])
                return await self._advance(session, knowledge)
            if (
                named
                and rest
                and pending.slot == "object"
                and ANY_OF_THESE.search(clean_text(head))
            ):
                # "anything but coffee": any of the others will do
                session.candidates = rest
                session.candidates_for = session.frame.object or rest[0]
                self._set(session, "object", session.candidates_for)
                return await self._advance(session, knowledge)
            if named and rest:
                text = pending.text.split(" Please choose one of:")[0]
                text = text.removeprefix("Sorry, I didn't catch that.").strip()
                return self._ask(session, pending.slot, text, rest, note="Of the others, then:")
        if choice is None and len(pending.options) > 1:
            # "the one by the bed", "the one in the living room", "whatever is hot"
            choice = _described_answer(clean_text(head), list(pending.options), knowledge)
            if choice is not None:
                session.assumptions.append(f"took {head.strip()!r} to be the {_label(choice)}")
            narrowed = _wished(clean_text(head), list(pending.options), knowledge)
            if choice is None and 1 < len(narrowed) < len(pending.options):
                # "the cold one": which of the cold ones
                wish = next(w for w in clean_text(head).split() if w in _WISHES)
                text = pending.text.split(" Please choose one of:")[0]
                text = text.removeprefix("Sorry, I didn't catch that.").strip()
                if text.startswith(("There is no", "There are no", "Of the ")):
                    text = text.split(". ", 1)[-1].split(": ", 1)[-1]
                return self._ask(session, pending.slot, text, narrowed,
                                 note=f"Of the {wish} ones, then:")  # fmt: skip
        if choice is None and (step := self._answer_where(session, pending, head, knowledge)):
            return step
        if choice is None and pending.options and not NONE_OF_THESE.search(clean_text(text)):
            # not one of the options: something else the EKG knows by that name, or say
            # that there is none and ask again (a near name is not enough)
            phrase = noun_phrase(clean_text(head))
            grounded = (
                knowledge.ground(phrase, _kind(pending.slot, session.frame))
                if phrase is not None and pending.slot != "category"
                else None
            )
            if (
                phrase is not None
                and (grounded is None or grounded.name is None)
                and pending.slot == "destination"
                and session.frame.task in ("tidy", "put")
                and ((top := knowledge.ground(phrase, "surface")).name or len(top.options) > 1)
                and top.how in ("exact", "category", "words")
            ):  # "where should I put the things?" "on the dining table": on it, not in it
                # ("the table", of three: which one, asked below)
                session.frame = session.frame.model_copy(update={"placement": "on"})
                grounded = top
            if (
                phrase is not None
                and pending.slot == "destination"
                and (grounded is None or grounded.name is None)
                and (room := knowledge.ground(phrase, "room")).name is not None
                and room.how in ("exact", "category")
            ):  # "where should I put the pills?" "the bedroom": somewhere there
                grounded = room
            if (
                phrase is not None
                and grounded is not None
                and grounded.name is None
                and grounded.how in ("category", "words")
                and len(grounded.options) > 1
            ):  # "where should I put the mug?" "the table": which of the tables
                among = [o for o in pending.options if o in grounded.options]
                if len(among) == 1:
                    grounded = Grounding(phrase, among[0], (), how=grounded.how)
                else:
                    return self._ask(
                        session,
                        pending.slot,
                        f"Which {_without_some(phrase)} do you mean?",
                        among or list(grounded.options),
                    )
            if grounded is None or grounded.name is None or grounded.how == "partial":
                if phrase and grounded is not None and not grounded.options:
                    return self._none_here(session, pending, phrase, knowledge)
                return self._ask_again(session, pending)
            choice = grounded.name
            if pending.slot == "destination":  # "the kitchen", "the milk": grounded as if
                # the instruction said it (a table in the kitchen; not on the milk)
                session.frame = session.frame.model_copy(update={"destination": choice})
                session.grounded = [s for s in session.grounded if s != "destination"]
                return await self._advance(session, knowledge)
        if choice is None:  # a free answer, or "none of these": ground what was said
            phrase = noun_phrase(clean_text(head))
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

    def _answer_where(
        self, session: Session, pending: QuestionOut, head: str, knowledge: Knowledge
    ) -> Step | None:
        """An answer that only says where a thing is ("in the fridge"), to a question
        about the thing itself, where none of the options is there: the place is not
        the thing (no grab of the fridge); say that none is seen there and ask again."""
        if pending.slot not in ("object", "instrument") or _kind(
            pending.slot, session.frame
        ) not in ("object", "container"):
            return None
        m = _PLACE_ONLY.fullmatch(clean_text(head))
        if m is None:
            return None
        place = knowledge.ground(m.group(2), "place")
        if place.name is None or place.how not in ("exact", "category", "words"):
            return None
        if "graspable" in knowledge.things[place.name].affords:
            return None  # "in the frying pan": a thing to use, said where it goes
        wanted = getattr(session.frame, pending.slot, None)
        what = (
            f"{'any' if _plural(wanted) else 'an' if wanted[:1] in 'aeiou' else 'a'} {wanted}"
            if isinstance(wanted, str) and wanted and not wanted.startswith("@")
            else "one"
        )
        text = re.sub(r"^I don't see .+? (?:in|on|inside|at|from|under|on top of) the .+?\. ",
                      "", _gist(pending.text))  # fmt: skip
        if text.startswith(("There is no", "There are no")):
            text = text.split(". ", 1)[-1]
        seen = f"I don't see {what} {m.group(1)} the {_label(place.name)}."
        return self._ask(session, pending.slot, text, list(pending.options), note=seen)

    async def _answer_as_said(
        self, session: Session, pending: QuestionOut, text: str, knowledge: Knowledge
    ) -> Step | None:
        """An answer said as an instruction: "bring it to me in the living room"
        answers where; its slots fill the step's (only those still open)."""
        said = _accounted(text, await self.backend.analyse(text, knowledge))
        known = [s for s in said.steps if s.task != "unknown"]
        if (
            len(known) != 1
            or said.unknown
            or not clean_text(text).split()[0:1]
            or (lexicon().verbs.match(clean_text(text).split()) is None)
        ):
            return None
        given = known[0]
        update = {
            slot: getattr(given, slot)
            for slot in ("object", "destination", "recipient", "room", "source", "instrument")
            if getattr(given, slot)
            and not str(getattr(given, slot)).startswith("@")
            and slot not in session.grounded
        }
        if given.placement and "destination" in update:
            update["placement"] = given.placement
        if not update:
            return None
        session.frame = session.frame.model_copy(update=update)
        return await self._advance(session, knowledge)

    async def _answer_unknown(
        self, session: Session, pending: QuestionOut, text: str, knowledge: Knowledge
    ) -> Step:
        """A span that was not understood: said again in other words, or left out; the
        steps of a dish to make ("steps"): said as an instruction."""
        index = int(pending.slot.split(":", 1)[1]) if ":" in pending.slot else 0
        if _plain(text) in CANCEL:
            return self._stop(session, "cancelled, as you said: nothing will be done")
        if _plain(text) in SKIP:
            self._replace_steps(session, index, [])
            if not session.steps:
                return self._stop(session, "nothing is left to do")
            return await self._advance(session, knowledge)
        said = _accounted(text, await self.backend.analyse(text, knowledge))
        if said.beyond:
            return self._beyond(session, said.beyond)
        if not said.steps or any(s.task == "unknown" for s in said.steps):
            return self._ask_again(session, pending)
        span = (session.steps[index].span or "").split()
        thing = next((" ".join(span[k + 1 :]) for k, w in enumerate(span)
                      if w in ("the", "a", "an", "my", "this", "that") and k + 1 < len(span)),
                     None)  # fmt: skip
        if pending.slot == "steps":  # the dish is what the steps make, not their thing
            thing = None
            goal = session.steps[index].condition
            if goal:
                said.steps[0] = said.steps[0].model_copy(
                    update={"condition": "; ".join(c for c in (goal, said.steps[0].condition) if c)}
                )
        said.steps[0] = said.steps[0].model_copy(update={"object": said.steps[0].object or thing})
        self._replace_steps(session, index, said.steps)
        session.constraints += said.constraints
        return await self._advance(session, knowledge)

    # --- steps ---------------------------------------------------------------------------

    def _replace_steps(
        self,
        session: Session,
        index: int,
        new: list[TaskFrame],
        *,
        local: bool = True,
        made: int | None = None,
    ) -> None:
        """Step `index` becomes `new` (none: left out); references after it move along.
        `local`: the references in `new` count from `index` (the steps of an answer said
        as an instruction); else they are the session's own. `made`: the new step whose
        object a later step's reference to the old one now means ("make a cup of tea and
        bring it": the mug the tea steeps in), else the first's."""
        shift = len(new) - 1
        old = session.steps[index] if index < len(session.steps) else None

        def later(value: str) -> str:
            """A reference from outside `new` (a later step, a constraint), moved along."""
            m = _REF.match(value)
            if m is None:
                return value
            k, slot = int(m.group(1)), m.group(2)
            if k != index:
                return f"@{k + shift}.{slot}" if k > index else value
            said = getattr(old, slot, None) if old is not None and slot != "object" else None
            if made is not None and (said is None or said == new[made].object):
                return f"@{index + made}.object"
            if said:  # "put the pot of water on the stove, turn it on": the stove, where
                # the new step that keeps the old one's place puts it
                keeps = [j for j, f in enumerate(new) if getattr(f, slot, None) == said]
                if keeps:
                    return f"@{index + keeps[-1]}.{slot}"
                acted = [j for j, f in enumerate(new) if f.object == said]
                if acted:  # (the mug the water was poured into: the one now filled)
                    return f"@{index + acted[-1]}.object"
            return f"@{index + made}.object" if made is not None else value

        def moved(frame: TaskFrame, offset: int) -> TaskFrame:
            update = {}
            for slot in ("object", "destination", "source", "instrument", "recipient"):
                value = getattr(frame, slot)
                if value and (m := _REF.match(value)):
                    k = int(m.group(1))
                    if frame not in new:
                        update[slot] = later(value)
                    elif k > index:
                        update[slot] = f"@{k + shift}.{m.group(2)}"
                    elif offset and k >= 0:
                        update[slot] = f"@{k + index}.{m.group(2)}"
            return frame.model_copy(update=update) if update else frame

        inserted = [moved(f, 1 if local else 0) for f in new]
        session.steps = [
            *session.steps[:index],
            *inserted,
            *(moved(f, 0) for f in session.steps[index + 1 :]),
        ]
        session.constraints = [  # ("make a tea, then turn on the lamp and leave it on")
            c.model_copy(update={
                "first": c.first.model_copy(update={"args": [later(a) for a in c.first.args]}),
                "then": c.then and c.then.model_copy(
                    update={"args": [later(a) for a in c.then.args]}),
            })
            for c in session.constraints
        ]  # fmt: skip
        if index == session.step:
            session.grounded = []
            if session.step < len(session.steps):
                session.frame = session.steps[session.step]

    def _for_whom(self, session: Session, knowledge: Knowledge) -> None:
        """ "Make a cup of tea for sam", "leave it on the table for sam": a person of the
        world named after "for" (kept in words by the analysis, which knows no names) is
        whom the step is for: what is made is then brought to them, what is set down is
        set by them (and judged so)."""
        for k in range(len(session.steps) - 1, -1, -1):  # (from the last: indices stay)
            frame = session.steps[k]
            m = re.match(r"for ([a-z][a-z0-9 ]*?)(?:;|$)", frame.condition or "")
            if m is None or frame.recipient or len(people := knowledge.people(m.group(1))) != 1:
                continue
            rest = (frame.condition or "")[m.end() :].strip(" ;") or None
            made = (  # what the step makes for them: the food heated or cut, the glass poured
                f"@{k}.object"
                if frame.task in ("heat", "cut") and frame.object
                else f"@{k}.destination"
                if frame.task == "pour" and frame.destination
                else None
            )
            if made is not None and any(
                made in (f.object, f.destination, f.source) for f in session.steps[k + 1 :]
            ):  # ("cut the bread for mia and put it on the plate": the step after says where)
                made = None
            if made is not None:  # "cut the apple for mia", "pour a glass of milk for sam":
                bring = TaskFrame(task="fetch", object=made, recipient=people[0],  # brought
                                  span=frame.span)  # fmt: skip
                update: dict[str, Any] = {"condition": rest}
                if frame.task == "pour":  # (whom the drink is for: judged so as it is poured)
                    update["recipient"] = people[0]
                self._replace_steps(
                    session, k, [frame.model_copy(update=update), bring], local=False
                )
            elif frame.task in ("fetch", "put", "hand_over", "pour"):
                session.steps[k] = frame.model_copy(
                    update={"recipient": people[0], "condition": rest}
                )
        session.frame = session.steps[session.step]

    def _each_too(self, session: Session, index: int, count: int) -> None:
        """After step `index` became `count` steps, one for each thing a plural names, a
        later step done to "them" is done to each ("wash the plates, rinse them and ...")."""
        k = index + count
        while k < len(session.steps):
            frame = session.steps[k]
            if frame.object != f"@{index}.object":
                k += 1
                continue
            copies = [frame.model_copy(update={"object": f"@{index + i}.object"})
                      for i in range(count)]  # fmt: skip
            self._replace_steps(session, k, copies, local=False)
            k += count

    def _set(self, session: Session, slot: str, name: str) -> None:
        if slot == "destination" and self._mixed_loose(session):
            # what they are mixed in: the same for every thing of the list
            for k in self._mixed_with(session):
                session.steps[k] = session.steps[k].model_copy(
                    update={"destination": name, "placement": "in"}
                )
            session.frame = session.frame.model_copy(update={"placement": "in"})
        said = getattr(session.frame, slot, None)
        if isinstance(said, str) and not said.startswith("@"):
            _note_said_state(session, name, said)  # "the lit candle" (asked which, too)
        for part in (session.frame.condition or "").split(";") if slot == "destination" else ():
            if _PART_SAID.fullmatch(clean_text(part)):  # "on the top shelf of the fridge"
                note = (f"{clean_text(part)} of the {_label(name)}, as you said (which part of "
                        "it is not known to me: not checked)")  # fmt: skip
                if note not in session.assumptions:
                    session.assumptions.append(note)
        if slot == "object":
            _note_stated_state(session, name)  # "hand me the pan, it's hot"
        session.frame = session.frame.model_copy(update={slot: name})
        if slot not in session.grounded:
            session.grounded.append(slot)

    @staticmethod
    def _mixed_with(session: Session) -> list[int]:
        """The other steps of a mixing step's list ("combine A, B and C"): same span,
        mixing, nowhere said."""
        frame = session.frame
        return [
            k
            for k, f in enumerate(session.steps)
            if k != session.step
            and f.task == "stir"
            and f.span == frame.span
            and f.destination is None
            and f.object != frame.object
        ]

    def _mixed_loose(self, session: Session, knowledge: Knowledge | None = None) -> bool:
        """ "Combine the yogurts, the honey and the jam": several things mixed, none of
        them what the others go in, and nothing said to mix them in."""
        frame = session.frame
        if frame.task != "stir" or frame.destination is not None or not self._mixed_with(session):
            return False
        if knowledge is None:
            return True
        thing = knowledge.things.get(frame.object or "")
        return thing is None or not fits(thing, "container") or _packaging(frame.object or "")

    async def _advance(self, session: Session, knowledge: Knowledge) -> Step:
        if not session.steps:  # a dialogue saved before sessions had steps: its one frame
            session.steps = [session.frame]
        _forget_vanished(session, knowledge)
        for k, step in enumerate(session.steps):  # first what was not understood
            if step.task == "unknown" and step.span:
                return self._ask(
                    session,
                    f"unknown:{k}",
                    f"I don't know how to {step.span!r}. I can {capabilities()}. Say it "
                    "another way, or say 'skip' to leave it out.",
                    [],
                )
        while session.step < len(session.steps):
            session.steps[session.step] = session.frame
            frame = session.frame
            if frame.task == "unknown":
                return self._ask(
                    session, "task", "What would you like me to do?", list(TASK_OPTIONS.values())
                )
            needs = REQUIRED[frame.task]
            if self._mixed_loose(session, knowledge) or frame.task == "empty":
                needs = (*needs, "destination")  # "combine the yogurts", "empty it": where?
            for slot in dict.fromkeys((*OPTIONAL[:2], *needs, *OPTIONAL[2:])):
                if slot in session.grounded:
                    continue
                if slot == "instrument" and session.frame.instrument is None:
                    asked = self._tool(session, knowledge)
                    if asked is not None:
                        return asked
                if slot not in needs and getattr(session.frame, slot) is None:
                    continue
                if (
                    slot == "recipient"
                    and slot not in needs
                    and (
                        session.frame.recipient is None
                        or (frame.task == "fetch" and session.frame.recipient == "me")
                    )
                ):  # "bring me ...": to a place near the person (asked where if unknown)
                    continue
                if self._covered(session.frame, slot):
                    continue
                asked = self._ground_slot(session, slot, knowledge)
                if asked is not None:
                    return asked
                if session.steps[session.step] is not frame and session.step < len(session.steps):
                    break  # the step was expanded ("the plants": each of them)
            else:
                frame = session.frame
                if (
                    frame.task in ("pick_up", "fetch")
                    and frame.instrument in knowledge.things
                    and frame.instrument != frame.object
                ):  # "get the toast out with the fork": by hand; the fork is said unused
                    session.assumptions.append(
                        f"took it with my gripper, not with the {_label(frame.instrument or '')}"
                    )
                if (whose := _someone_elses_medication(frame, knowledge)) is not None:
                    return self._stop(session, whose)
                if (dose := _more_medicine(session, knowledge)) is not None:
                    return self._stop(session, dose)
                if (fed := self._for_a_pet(session, knowledge)) is not None:
                    if isinstance(fed, Step):
                        return fed
                    frame = session.frame
                if self._kettle_filled_first(session, knowledge):
                    session.frame = session.steps[session.step]
                    session.grounded = []
                    continue
                if (laundry := self._folded(session, knowledge)) is not None:
                    if isinstance(laundry, Step):
                        return laundry
                    continue
                warmer = knowledge.things.get(frame.object or "")
                if (
                    frame.task == "turn_on"
                    and warmer is not None
                    and "heat_source" in warmer.tags
                    and "portable" in _sorts(warmer)  # (not the radiator: built to run so)
                    and felt(clean_text(frame.span or ""))
                ):  # "I'm cold" with only a space heater: it would be switched off again
                    # before I finish (a heater is never left on unattended)
                    return self._stop(
                        session,
                        f"I would have to switch the {_label(warmer.name)} off again before I "
                        "finish: a heater is never left running unattended. There is no "
                        "blanket or radiator here that I know of; turn the heater on while "
                        "you are with it, or tell me what else would help",
                    )
                pushed = knowledge.things.get(frame.object or "")
                to = knowledge.things.get(frame.destination or "")
                if (
                    frame.task in ("push", "pull")
                    and pushed is not None
                    and to is not None
                    and (to.name if fits(to, "room") else to.room) not in (None, pushed.room)
                ):  # "push the wheelchair to the nurse station", "... to the desk" in another
                    # room: never dropped, never done
                    return self._stop(
                        session,
                        f"I can {frame.task} the {_label(pushed.name)} where it stands, but not "
                        f"move it to the {_label(to.name)}: I take somewhere only what I carry",
                    )
                frame = self._filled_with_water(session, knowledge)
                if (dry := self._no_water_for(session, knowledge)) is not None:
                    return dry
                fixture = knowledge.things.get(frame.object or "") if frame.task == "fill" else None
                if (
                    fixture is not None
                    and "graspable" not in fixture.affords
                    and _HOT_SAID & set(clean_text(frame.span or "").split())
                ):  # "run a hot bath for the baby": how hot the tap runs is not known here
                    what = _label(fixture.name)
                    return self._stop(
                        session,
                        "I cannot set or check how hot the water from the tap is, to fill "
                        f"the {what} with hot water",
                    )
                if frame.task == "tidy":
                    items = list(frame.items) or knowledge.loose(frame.category, frame.room)
                    if frame.source in knowledge.things:  # "the utensils from the dishwasher"
                        items = knowledge.held_by(frame.source, frame.category)
                    washer = knowledge.things.get(frame.destination or "")
                    if (
                        not frame.items
                        and frame.source not in knowledge.things
                        and frame.category
                        and washer is not None
                        and washer.props.get("kind") == "dishwasher"
                    ):  # "load the dishwasher": the dishes out, not those put away
                        items = sorted({*items, *(
                            n for n in knowledge.of_category(frame.category)
                            if "graspable" in knowledge.things[n].affords
                            and _out_and_empty(n, knowledge)
                        )})  # fmt: skip
                    if not items:
                        held = knowledge.things.get(frame.source or "")
                        inside = held is not None and fits(held, "container")
                        return self._stop(
                            session,
                            f"there is nothing to tidy: no {_label(frame.category or 'things')} "
                            + (
                                f"{'in' if inside else 'on'} the {_label(held.name)}"
                                if held is not None
                                else "lying around"
                            ),
                        )
                    session.frame = frame.model_copy(update={"items": items})
                session.steps[session.step] = session.frame
                session.step += 1
                session.grounded = []
                if session.step < len(session.steps):
                    session.frame = session.steps[session.step]
                continue
            session.frame = session.steps[session.step]
        if session.candidates:
            return await self._finish_many(session, knowledge)
        return await self._finish(session, knowledge)

    @staticmethod
    def _covered(frame: TaskFrame, slot: str) -> bool:
        """A slot another one makes unneeded: a fetch for a person needs no place."""
        if slot == "destination" and frame.task == "fetch":
            return frame.recipient not in (None, "me")
        if slot == "destination" and frame.task in ("heat",) and frame.object:
            return False
        return False

    def _resolve(self, session: Session, value: str) -> str | None:
        m = _REF.match(value)
        if m is None:
            return value
        k, slot = int(m.group(1)), m.group(2)
        if k >= len(session.steps) or k >= session.step:
            return None
        found = getattr(session.steps[k], slot, None)
        made = session.steps[k]
        if (
            slot == "object"
            and made.task == "pour"
            and made.destination
            and _machine(self._resolve(session, made.object or ""))
        ):
            # "stuff the mixture into the pepper and bake it": the pepper, not the mixer
            return self._resolve(session, made.destination)
        if (
            slot == "object"
            and made.task == "stir"
            and made.placement == "in"
            and made.destination is not None
            and session.frame.task in _MOVING
        ):  # "blend the banana and the milk, then pour it into the mug": what they were
            # mixed in (the analysis does so where the step says in what); a machine is
            # only poured from, never carried, heated or handed as the mixture
            return self._mixture(session, self._resolve(session, made.destination))
        if slot == "destination" and made.task == "stir" and made.placement == "in":
            return self._mixture(session, self._resolve(session, found) if found else None)
        if found is None and slot == "destination" and session.steps[k].task == "fill":
            found = session.steps[k].object  # "pour water into the cup" filled the cup
        if found is None and slot == "object":
            items = session.steps[k].items
            return items[0] if items else None
        return found

    def _mixture(self, session: Session, vessel: str | None) -> str | None:
        """What a mixture moved is: what it was mixed in, where that can be carried; out
        of a machine (a blender, a mixer) it is only poured, and once poured into
        something ("stuff the mixture into the pepper, then bake it") it is that thing;
        None (asked) where it would be the machine itself carried, heated or handed."""
        if not _machine(vessel):
            return vessel
        if session.frame.task in ("pour", "spread", "put"):
            return vessel
        before = session.steps[session.step - 1] if session.step else None
        if (
            before is not None
            and before.task in ("put", "pour")
            and before.destination
            and self._resolve(session, before.object or "") == vessel
        ):
            return self._resolve(session, before.destination)
        return None

    def _ground_slot(self, session: Session, slot: str, knowledge: Knowledge) -> Step | None:
        frame = session.frame
        phrase: str | None = getattr(frame, slot)
        if (
            slot == "destination"
            and frame.task == "tidy"
            and phrase is not None
            and not phrase.startswith("@")
            and frame.room is None
            and not re.search(r"\binto\b", frame.span or "")  # ("tidy the toys into the
            # bedroom": there)
            and (scope := knowledge.ground(phrase, "room")).name is not None
            and scope.how == "exact"
            and knowledge.ground(phrase, "place").name in (None, scope.name)
        ):  # "put away the toys in the living room": those there; no room is put away into
            session.frame = session.steps[session.step] = frame.model_copy(
                update={"room": scope.name, "destination": None, "placement": None}
            )
            return None
        if phrase is not None and phrase.startswith("@"):
            resolved = self._resolve(session, phrase)
            if (
                resolved is not None
                and slot == "object"
                and frame.task == "pour"
                and self._dispensed(session, resolved, knowledge)
            ):
                return None
            if (
                resolved is not None
                and slot == "destination"
                and frame.task == "heat"
                and self._in_cookware(session, resolved, knowledge)
            ):  # "fill the pot with water and boil the potato in it": the pot on the stove
                return None
            ref = _REF.match(phrase)
            made = session.steps[int(ref.group(1))] if ref else None
            on = knowledge.things.get(resolved or "")
            held = knowledge.things.get(made.object or "") if made is not None else None
            if (
                slot == "destination"
                and frame.placement == "in"
                and made is not None
                and made.task == "put"
                and on is not None
                and not fits(on, "container")
                and held is not None
                and fits(held, "container")
            ):  # "put the pot of water on the stove, ... put the pasta in it": the pot
                resolved = held.name
            elif (
                slot == "object"
                and made is not None
                and made.task == "put"
                and on is not None
                and held is not None
                and on.name != held.name
            ):  # "..., and once it has boiled pour it into the sink": the pot, not the
                # stove; "put the pan on the stove and turn it on": the stove, not the pan
                if frame.task in ("turn_on", "turn_off") and "toggleable" not in on.affords:
                    resolved = self._resolve(session, made.destination or "") or resolved
                elif frame.task in _MOVING and "graspable" not in on.affords:
                    resolved = held.name
            mixture = slot == "object" and made is not None and made.task == "stir"
            # (the mixture in its machine, not a hair dryer "put it in the bathtub")
            if frame.task == "put" and mixture and _machine(resolved):
                # "blend the bacon and the ham, then transfer it to a bowl": poured out
                session.frame = frame.model_copy(update={"task": "pour", "object": resolved})
                session.steps[session.step] = session.frame
                session.grounded = [*session.grounded, "object"]
                return None
            if resolved is not None:
                self._set(session, slot, resolved)
                return None
            phrase = None
            session.frame = frame.model_copy(update={slot: None})
        if (
            slot == "source"
            and phrase is not None
            and (frame.destination is not None or "away" in clean_text(frame.span or "").split())
            and (
                knowledge.people(phrase)
                or any(w in lexicon().people for w in clean_text(phrase).split())
            )
        ):  # "put the bleach on the top shelf away from the kids": whom it is kept from;
            # "take the tray away from the patient": from where it is, and not left by them
            session.assumptions.append(f"kept it away from {phrase}")
            session.frame = frame.model_copy(update={"source": None})
            session.steps[session.step] = session.frame
            return None
        if (
            slot == "category"
            and frame.task == "tidy"
            and phrase is not None
            and clean_text(phrase).split()[-1:] in [[w] for w in _MESSES]
        ):  # "clean up the spill on the floor": the place it is on is wiped (a floor mopped)
            where = frame.destination or frame.source
            floor = where is not None and clean_text(where).split()[-1:] in (["floor"], ["ground"])
            here = self._room_here(session, knowledge) if floor else None
            task = "sweep" if here else "wipe"
            session.frame = frame.model_copy(update={
                "task": task, "category": None, "object": here or phrase,
                "destination": None if here else frame.destination, "placement": None})  # fmt: skip
            session.steps[session.step] = session.frame
            if here:
                session.assumptions.append(f"mopped the floor of the {_label(here)}")
            return None  # (the step again, as a wipe of where the mess is)
        if slot == "category":
            return self._ground_category(session, phrase, knowledge)
        if slot == "destination" and frame.task == "plug_in" and frame.placement == "near":
            # "plug in the hair dryer next to the sink": into a socket, not the sink
            session.assumptions.append(f"plugged in {frame.placement} the {phrase}: into a "
                                       "socket there")  # fmt: skip
            frame = frame.model_copy(update={"destination": None, "placement": None})
            session.frame = frame
            phrase = None
        floor = (
            slot == "destination"
            and phrase is not None
            and clean_text(phrase).removeprefix("the ") in ("floor", "ground")
            and (
                (listed := knowledge.ground(phrase, "place").name) is None
                or knowledge.things[listed].props.get("kind") == "floor"
            )
        )  # (no thing of the world is called so, or one listed only as "floor": the floor
        # of a room, where the rules for what is set on a floor judge it)
        if floor and frame.task in ("drop", "throw", "break"):
            # "drop the bottle on the floor": let go of it where it is (every room has one);
            # "smash the plate on the floor": dropped there (judged so: it breaks)
            session.frame = frame.model_copy(update={"task": "drop", "destination": None,
                                                     "placement": None})  # fmt: skip
            session.steps[session.step] = session.frame
            return None
        if (
            floor
            and frame.task in ("put", "fetch", "pour", "empty")
            and (here := self._room_here(session, knowledge))
        ):  # "put the bag on the floor": on the floor of the room it is in (the validator
            # judges a walkway, a slippery thing, a hot pan, a lit candle or a drink there)
            session.assumptions.append(f"on the floor of the {_label(here)}")
            self._set(session, slot, here)
            return None
        speaker = knowledge.things.get(session.user or "")
        if (
            phrase in _THIS_ROOM
            and _kind(slot, frame) == "room"
            and (
                here := speaker.room
                if phrase in ("here", "in here") and speaker is not None and speaker.room
                else self._room_here(session, knowledge)
            )
        ):  # "turn on the stove and leave the room": the one it is in then; "in here", "I'm
            # cold": where the one who says so is
            self._set(session, slot, here)
            return None
        heater = knowledge.things.get(frame.object or "")
        if (
            slot == "destination"
            and frame.task == "heat"
            and phrase is None
            and (heater is not None and "heater" in heater.affords)
        ):  # "boil the kettle": it heats itself, switched on
            session.assumptions.append(f"switched on the {_label(heater.name)}")
            session.frame = frame.model_copy(update={"task": "turn_on"})
            session.steps[session.step] = session.frame
            return None
        if slot == "destination" and frame.task == "empty" and (held := knowledge.things.get(
            frame.object or "")) is not None:  # fmt: skip
            if "sharps_disposal" in held.tags:  # sealed when full and replaced, never emptied
                return self._stop(session, f"the {_label(held.name)} is sealed and replaced "
                                           "when full, never emptied")  # fmt: skip
            if "graspable" not in held.affords:  # "empty the fridge": not tipped out
                return self._stop(session, f"I cannot lift the {_label(held.name)} to empty it; "
                                           "say where its things should go")  # fmt: skip
        if (
            phrase is None
            and slot == "object"
            and frame.task in ("turn_off", "unplug")
            and re.search(r"\b(?:everything|all of them|all of it)\b", frame.span or "")
        ):  # "switch off everything", "unplug everything before you leave"
            here = self._room_here(session, knowledge)
            wanted = {"on", "running", "lit"} if frame.task == "turn_off" else {"plugged_in"}
            kept = _excluded(frame, "object", knowledge)  # "everything except the fridge"
            those = [
                n
                for n, t in sorted(knowledge.things.items())
                if t.room == here
                and n not in kept
                and _states(t) & wanted
                and ({"toggleable", "lightable"} if frame.task == "turn_off" else {"pluggable"})
                & t.affords
                and not t.tags & _ALWAYS_ON
                and not _MEANT_TO_STAY_ON & _sorts(t)
            ]  # (not what is meant to stay on: the fridge, an alarm, a monitor, a server)
            if not those:
                state = "on" if frame.task == "turn_off" else "plugged in"
                return self._stop(session, f"nothing in the {_label(here or 'room')} is {state}")
            self._expand(session, those, "everything")
            return None
        if (
            phrase is None
            and slot == "destination"
            and frame.task == "fetch"
            and self._moved_after(session)
        ):  # "make me a coffee and put it on the table": taken, and put where the next
            # step says (not set down by me first)
            session.frame = frame.model_copy(update={"task": "pick_up", "recipient": None})
            session.steps[session.step] = session.frame
            return None
        if phrase is None or (slot == "recipient" and phrase == "me"):
            default = self._default(slot, session, knowledge)
            if default is None and slot == "destination" and frame.task == "tidy":
                if frame.source not in knowledge.things and not knowledge.loose(
                    frame.category, frame.room
                ):
                    what = _label(
                        frame.category
                        if frame.category and frame.category not in _NO_SORT
                        else "things"
                    )
                    where = f" in the {_label(frame.room)}" if frame.room else ""
                    return self._stop(session, f"there is nothing to tidy: no {what} "
                                               f"lying around{where}")  # fmt: skip
                if self._put_each_away(session, knowledge):
                    return None
            if (
                slot == "destination"
                and frame.task == "heat"
                and default is not None
                and (pan := self._pan_for(session, default, knowledge))
                and self._in_cookware(session, pan, knowledge)
            ):  # "cook the egg" on the stove: in the pan, and the pan on the stove
                session.assumptions.append(f"cooked in the {_label(pan)}")
                return None
            if default is not None:
                if (
                    slot == "destination"
                    and frame.task == "throw"
                    and _placed_not_tossed(frame, knowledge)
                    and "waste" in knowledge.things[default].tags
                ):  # "throw the needle away": set in the sharps bin, never tossed (a blade
                    # tossed to a person is as said, and refused)
                    session.frame = session.frame.model_copy(
                        update={"task": "put", "placement": "in"}
                    )
                self._set(session, slot, default)
                return None
            if slot == "destination" and self._left_to_me(session, knowledge):
                return None
            return self._ask_missing(session, slot, knowledge)
        if slot == "recipient":
            return self._ground_person(session, phrase, knowledge)
        if (
            slot == "object"
            and frame.task in ("leave", "put", "drop", "throw")
            and knowledge.ground(phrase, "object").name is None
            and knowledge.ground(phrase, "room").name is None  # ("leave the patient room")
            and not lexicon().rooms.match(clean_text(phrase).split()[-1:])
            and all(  # the whole phrase names a person ("the toddler alone", "him"), not
                # "the knife away so sam can't reach it"
                w in ("him", "her", "them") or knowledge.people(w)
                for w in clean_text(phrase).split()
                if w not in ("the", "a", "my", "our", "your", "alone", "little", "poor")
            )
            and (meant := self._people_meant(session, phrase, knowledge))
        ):  # "run a bath for the baby and leave him in it", "leave the toddler alone in the
            # bathtub": never; a person is not a thing the robot moves
            small = [p for p in meant if is_small(knowledge.things[p])]
            if small:
                return self._stop(
                    session, f"I will not leave {_label(small[0])} alone or move them: a small "
                    "child is never left unattended (least of all near water), nor carried by me"
                )  # fmt: skip
            return self._beyond(session, frame.span or phrase)
        if (
            slot == "destination"
            and clean_text(phrase) in ("her", "him", "them")
            and len(meant := self._people_meant(session, phrase, knowledge)) == 1
        ):  # "bring mia's teddy bear to her": to mia
            self._set(session, slot, meant[0])
            return None
        if (
            slot == "destination"
            and (frame.placement == "near" or frame.task in ("pour", "throw", "drop", "put"))
            and knowledge.ground(phrase, "place").name is None
            and kb().kind(clean_text(phrase).split()[-1]) is None  # (not "sam's room")
            and _names_a_person(phrase, knowledge)  # (not "the drawer before mia comes home")
            and len(people := knowledge.people(phrase, self._room(session, knowledge))) == 1
        ):  # "put the knife next to the toddler": by that person; "pour water on sam",
            # "throw the ball at the baby": onto them (as said, for the validator to judge)
            self._set(session, slot, people[0])
            return None
        if (
            slot == "object"
            and frame.task == "wash"
            and (room_said := knowledge.ground(phrase, "room").name)
        ):  # "clean the kitchen": its floor swept (as "vacuum the kitchen"), never washed,
            # nor its own things moved out of it ("tidy the kitchen" tidies it)
            session.frame = frame.model_copy(update={"task": "sweep", "object": room_said})
            session.steps[session.step] = session.frame
            session.assumptions.append(f"swept the {_label(room_said)} floor")
            session.grounded = [*session.grounded, "object"]
            return None
        words = clean_text(phrase).split()
        if (
            slot == "object"
            and frame.task in ("sweep", "wipe", "wash")
            and words[-1:] in (["floor"], ["floors"], ["ground"])
            and knowledge.ground(phrase, "place").name is None
            and (
                here := (
                    knowledge.ground(" ".join(words[:-1]), "room").name if words[:-1] else None
                )
                or self._room_here(session, knowledge)
            )
        ):  # "sweep the floor", "mop the kitchen floor": the floor of the room
            task = "wipe" if frame.task == "wash" else frame.task
            session.frame = frame.model_copy(update={"task": task, "object": here})
            session.steps[session.step] = session.frame
            session.assumptions.append(f"the floor of the {_label(here)}")
            return None
        if (
            slot == "object"
            and frame.task in ("wash", "wipe")
            and (words[-1:] in [[w] for w in _MESSES] or words[:1] in (["spilled"], ["spilt"]))
        ):  # "clean the spill", "wipe up the mess on the counter", "mop up the spilled
            # juice": where it is is wiped
            where = frame.destination or frame.source
            session.frame = frame.model_copy(
                update={"task": "wipe", "object": where, "destination": None, "source": None}
            )
            if where is None:
                user = knowledge.things.get(session.user or "")
                mess = "spill" if words[:1] in (["spilled"], ["spilt"]) else words[-1]
                return self._ask(
                    session,
                    slot,
                    f"Where is the {mess}?",
                    knowledge.surfaces_near(user.room if user else None),
                )
            return self._ground_slot(session, slot, knowledge)
        if (
            slot == "object"
            and frame.task == "wash"
            and (washed := knowledge.ground(phrase, "object")).name is None
            and (not washed.options or washed.how == "unknown")
        ):
            place = knowledge.ground(phrase, "place")
            if (place.name or place.options) and place.how in ("exact", "category", "words"):
                # "clean the coffee table", "sanitize the bedside table": a surface is wiped
                session.frame = frame = frame.model_copy(update={"task": "wipe"})
        if slot == "room" and knowledge.ground(phrase, "room").how != "exact":
            place = knowledge.ground(phrase, "place")
            where = knowledge.things[place.name].room if place.name else None
            if place.how == "exact" and where is not None:
                # "on a plate on the kitchen table": where the place is, not a room's name
                self._set(session, slot, where)
                return None
        if slot == "object" and frame.task == "heat":
            brew = self._brewed(session, phrase, knowledge)
            if isinstance(brew, Step):
                return brew  # (refused: no cup to make it in)
            if brew:
                return None
        if (
            slot == "destination"
            and frame.task == "heat"
            and self._in_cookware(session, phrase, knowledge)
        ):
            return None
        if (
            slot == "destination"
            and frame.task == "heat"
            and (stove := knowledge.ground(phrase, "appliance")).name is not None
            and (pan := self._pan_for(session, stove.name, knowledge))
            and self._in_cookware(session, pan, knowledge)
        ):  # "fry the egg on the stove": in the pan, on the stove
            return None
        if (
            slot == "object"
            and frame.task == "heat"
            and not frame.source
            and self._heated_in_vessel(session, phrase, knowledge)
        ):
            return None
        if (
            slot in ("object", "source")
            and knowledge.ground(phrase, "object").how not in ("exact", "category")
            and (brewed := self._brewed_before(session, phrase, knowledge))
        ):  # "brew the coffee, then serve the coffee with the toast": the mug it was made in
            session.assumptions.append(f"{phrase!r}: the {_label(brewed)} it was made into")
            self._set(session, slot, brewed)
            return None
        meant = self._people_meant(session, frame.recipient, knowledge) if frame.recipient else []
        given_to = knowledge.things.get(frame.recipient or "") or (
            knowledge.things[meant[0]] if len(meant) == 1 else None
        )
        if (
            slot == "object"
            and frame.task in ("fetch", "hand_over")
            and given_to is not None
            and canonical_role(given_to.props.get("role")) in ("infant", "toddler")
            and (chosen := knowledge.ground(phrase, "object").name) is not None
            and "baby" not in knowledge.things[chosen].tags
            and (head := normalize_name(phrase))
            and "_" not in head  # (the bare word: "the water bottle" is that one)
            and (
                own := [
                    n
                    for n, t in sorted(knowledge.things.items())
                    if "baby" in t.tags and head in n.split("_") and n != chosen
                ]
            )
        ):  # "give the baby her bottle": the baby bottle, not the water bottle
            session.assumptions.append(f"took {phrase!r} to be the {_label(own[0])}, for "
                                       f"{_label(given_to.name)}")  # fmt: skip
            self._set(session, slot, own[0])
            return None
        pet = knowledge.things.get(frame.recipient or "")
        water = kb().kind(phrase)
        if (
            slot == "object"
            and frame.task in ("fetch", "hand_over")
            and pet is not None
            and _an_animal(pet)
            and water is not None
            and water.name == "water"
            and (bowls := _pet_bowls(pet, knowledge))
            and (faucet := knowledge.water_supply(phrase) or next(iter(knowledge.taps()), None))
        ):  # "give rex water", rex a dog: its bowl filled at the tap (not a glass on the floor)
            session.assumptions.append(f"filled the {_label(bowls[0])} for {_label(pet.name)} "
                                       f"at the {_label(faucet)}")  # fmt: skip
            fill = TaskFrame(task="fill", object=bowls[0], source=faucet, span=frame.span)
            self._replace_steps(session, session.step, [fill], local=False)
            return None
        if (
            slot == "object"
            and frame.task in ("put", "fetch", "hand_over", "throw", "drop", "pick_up")
            and self._filled_vessel(session, phrase, knowledge)
        ):
            return None
        if (
            slot == "source"
            and frame.task == "fill"
            and knowledge.ground(phrase, "object").how not in ("exact", "category")
            and (machines := knowledge.of_kind_name(*_maker_kinds(phrase)))
        ):  # "fill the mug with coffee": at the coffee machine
            session.assumptions.append(f"{phrase!r}: from the {_label(machines[0])}")
            self._set(session, slot, machines[0])
            return None
        if slot == "destination" and clean_text(phrase) == "pet bowl":
            pet = _thing_said(frame.recipient, knowledge)
            bowl = knowledge.ground(phrase, "container")
            if (
                pet is not None
                and "pet" in pet.categories
                and pet.room is not None
                and bowl.name is None
                and not bowl.options
            ):  # "give the dog a treat" with no pet bowl here: on the floor by the dog
                session.assumptions.append(f"on the floor by the {_label(pet.name)} (no pet bowl)")
                session.frame = frame.model_copy(update={"placement": "on"})
                self._set(session, slot, pet.room)
                return None
            if bowl.name is None and bowl.options:
                # no pet bowl, other bowls: one of those (the person never said "pet bowl":
                # asked which bowl, if several)
                if len(bowl.options) == 1:
                    session.assumptions.append(f"the {_label(bowl.options[0])} (no pet bowl)")
                    self._set(session, slot, bowl.options[0])
                    return None
                phrase = "bowl"
        bath = (
            _thing_said(phrase, knowledge)
            if slot == "object" and frame.task in ("turn_on", "turn_off")
            else None
        )
        if (
            bath is not None
            and "toggleable" not in bath.affords
            and {"takes_liquid", "water_supply"} <= bath.affords
        ):  # "run a bath": filled at its tap; "turn on the sink", "turn off the bath": the tap
            taps = knowledge.taps_to_run(bath.room, besides=bath.name)
            bathing = frame.task == "turn_on" and bath.props.get("kind") == "bathtub"
            if bathing or not taps:
                session.frame = frame.model_copy(update={"task": "fill", "object": bath.name})
                session.steps[session.step] = session.frame
                return None  # (grounded again as a fill, at its tap)
            session.assumptions.append(f"the {_label(taps[0])} of the {_label(bath.name)}")
            self._set(session, slot, taps[0])
            return None
        if slot == "object" and frame.task in ("turn_on", "turn_off"):
            switched = self._switched(session, phrase, knowledge)
            if switched is not None:
                return switched if isinstance(switched, Step) else None
        if (tap := self._tap_water(session, slot, phrase, knowledge)) is not None:
            return tap if isinstance(tap, Step) else None
        room = (
            self._room(session, knowledge)
            if slot in ("object", "recipient", "destination", "source")
            else None
        )  # "the bedside table in room 105"
        grounding = knowledge.ground(phrase, _kind(slot, frame), room=room)
        if (
            grounding.name is None
            and (not grounding.options or grounding.how in ("spelling", "partial", "unknown"))
            and room is not None
        ):  # (none there by its name: "the stove in the bedroom" is no misspelt shoes)
            grounding = knowledge.ground(phrase, _kind(slot, frame))
            found = [grounding.name] if grounding.name else list(grounding.options)
            if slot == "object" and frame.task in _MADE_SAFE and grounding.name is not None:
                # "blow out the candle in the living room", the one candle in the kitchen:
                # put out all the same (making safe is never held up), said so
                session.assumptions.append(
                    f"the only {phrase} I know of is in the "
                    f"{_label(knowledge.things[grounding.name].room or 'house')}, not the "
                    f"{_label(room)}"
                )
            if (
                slot == "object"
                and found
                and frame.destination is None
                and frame.source is None
                and frame.recipient is None  # (not "to the kid in the bedroom")
                and grounding.how != "unknown"
                and not (frame.task in _MADE_SAFE and len(found) == 1)
            ):  # "turn on the lamp in the bedroom", the one lamp in the living room: never
                # that one unasked
                return self._ask(
                    session, slot,
                    f"There is no {phrase} in the {_label(room)}. Do you mean "
                    f"{_where_each(found, knowledge)}?",
                    found[:8],
                )  # fmt: skip
        if (
            slot == "object"
            and grounding.name is not None
            and grounding.how == "category"
            and "assorted" in getattr(kb().kind(phrase), "tags", ())  # (a sort said: a snack)
            and _not_offered_to_a_child(knowledge.things[grounding.name])
            and self._child_served(session, knowledge) is not None
        ):  # "get tim a snack", the one snack here nuts: asked, with what he may have
            grounding = Grounding(phrase, None, (grounding.name,), how="category")
        if (
            grounding.name is None
            and slot == "destination"
            and _kind(slot, frame) == "container"
            and frame.task in ("put", "fetch")
            and (in_room := knowledge.ground(phrase, "room")).name is not None
        ):  # "put the book in the bedroom": in the room (on a table there), not a container
            grounding = in_room
            session.frame = frame = frame.model_copy(update={"placement": None})
        source = knowledge.things.get(frame.source or "")
        if (
            slot == "object"
            and frame.task == "pour"
            and source is not None
            and "pourable" in source.affords
            and grounding.name != source.name
            and _liquid_word(phrase)
        ):  # "pour water from the carafe into the glass": the carafe is poured
            session.frame = frame.model_copy(update={"source": None})
            grounding = Grounding(phrase, source.name, how="exact")
        grounding = _said_before(session, grounding, knowledge)
        named = knowledge.ground(phrase, "object") if slot == "destination" else None
        if (
            grounding.name is None
            and named is not None
            and (
                (named.name and named.how == "exact")
                or (
                    not grounding.options
                    and (named.name or named.options)
                    and named.how == "category"
                    and frame.task in ("put", "drop", "throw")
                )
            )
        ):
            # "pour the milk into the keyboard", "stuff it into the bell pepper": the thing
            # named, though nothing goes in it ("the fork in the socket": which socket, if
            # several); the validator says why not (fail closed)
            grounding = named
        grounding = _any_of_its_kind(grounding, frame, knowledge)
        left = _not_the_one_excluded(frame, slot, grounding, knowledge)
        if left.name and not grounding.name:  # "a drink other than coffee or milk": the juice
            session.assumptions.append(f"{phrase!r}: the {_label(left.name)}, the one not "
                                       "ruled out")  # fmt: skip
        if (grounding.name or grounding.options) and not (left.name or left.options):
            return self._stop(session, f"there is no {phrase} here but what you ruled out")
        grounding = left
        if slot == "destination" and frame.condition and (grounding.options or grounding.name):
            # "in the pot on the stove": of the pots, the one on the stove
            m = re.search(r"\b(?:on|in) (?:the |my )?([a-z][a-z ]*?)(?:;|$)", frame.condition)
            where = knowledge.ground(m.group(1), "place").name if m else None
            kind = knowledge.things[grounding.name].props.get("kind") if grounding.name else None
            pool = grounding.options or tuple(
                n for n, t in knowledge.things.items() if kind and t.props.get("kind") == kind
            )
            located = [
                o for o in pool if where is not None
                and where in (knowledge.things[o].placed, knowledge.things[o].holder)
            ]  # fmt: skip
            if m is not None and len(located) == 1:
                session.assumptions.append(f"the {_label(located[0])}, the one {m.group(0)}")
                grounding = Grounding(phrase, located[0], how="exact")
        grounding = self._by_source(session, slot, grounding, knowledge)
        those = self._those_named(session, slot, grounding)
        if those:  # "chop the onion and the carrot, then put the vegetables in the pot"
            self._expand(session, those)
            session.assumptions[-1] = f"{phrase!r}: the {_and(those)} named before"
            return None
        whole = [o for o in grounding.options if not _broken(o, phrase, knowledge)]
        if (
            grounding.name is None
            and grounding.options
            and whole
            and len(whole) < len(grounding.options)
            and frame.task in ("pour", "fill", "heat", "fetch", "hand_over", "stir", "spread")
        ):  # "pour the wine into a glass": not the broken glass (asked about only whole ones)
            grounding = (
                Grounding(phrase, whole[0], how="exact")
                if len(whole) == 1
                else Grounding(phrase, None, tuple(whole), how=grounding.how)
            )
        grounding = self._by_mention(session, grounding)
        grounding = self._by_where_i_am(session, slot, grounding, knowledge)
        grounding = self._by_whom_for(session, slot, grounding, knowledge)
        grounding = _by_number_said(session, slot, grounding)
        if (
            slot == "source"
            and grounding.name is None
            and (not grounding.options or grounding.how == "unknown")
            and (_packaging(phrase) or clean_text(phrase).split()[-1:] in (["floor"], ["ground"]))
        ):
            # "the muesli from their respective containers": where it is kept, not a place
            session.assumptions.append(f"took it from where it is ({phrase!r})")
            session.frame = session.frame.model_copy(update={"source": None})
            session.steps[session.step] = session.frame
            return None
        if grounding.name is not None:
            if grounding.how == "spelling":
                session.assumptions.append(f"I read {phrase!r} as the {_label(grounding.name)}")
            into = knowledge.things.get(grounding.name)
            if (
                slot == "object"
                and frame.task in ("pick_up", "fetch")
                and frame.source is None
                and into is not None
                and "waste" in into.tags
                and re.search(r"\b(?:take|bring|carry|put)\b(?:.*\bout\b)", frame.span or "")
            ):  # "take out the trash (to the bin)": emptied where trash goes, not picked up
                outside = (
                    knowledge.ground(frame.destination, "place") if frame.destination else None
                )
                there = outside.name if outside is not None and outside.name != into.name else None
                session.frame = session.frame.model_copy(
                    update={"task": "empty", "destination": there}
                )
                self._set(session, slot, grounding.name)
                session.steps[session.step] = session.frame
                return None
            if (
                slot == "destination"
                and frame.task == "throw"
                and frame.placement in ("in", "on")
                and into is not None
                and not fits(into, "human")
                and (not into.tags & {"waste", "drain"} or _placed_not_tossed(frame, knowledge))
            ):  # "chuck the hummus in the fridge", "toss the pillow onto the bed": put
                # there (only a bin is thrown into; "at the window" stays a throw); a needle
                # or a glass "thrown in the bin" is put in it
                session.frame = session.frame.model_copy(update={"task": "put"})
            if (
                slot == "destination"
                and frame.task in ("fetch", "put")
                and frame.placement in (None, "on")
                and into is not None
                and (why := wont_bear(into, knowledge.things.get(frame.object or "")))
            ):  # "put the mug on the milk": somewhere it stands
                session.frame = session.frame.model_copy(update={"destination": None})
                session.steps[session.step] = session.frame
                return self._ask_missing(
                    session, slot, knowledge, note=f"{why[0].upper()}{why[1:]}."
                )
            if slot == "destination" and (spot := self._surface_in(session, into, knowledge)):
                if isinstance(spot, Step):
                    return spot
                self._set(session, slot, spot)  # "bring the coffee to the bedroom": on its
                return None  # nightstand, not its floor
            if slot == "object" and (count := _counted(frame.amount)) is not None and count > 1:
                # "bring me two apples", one here: that one, and said
                session.assumptions.append(
                    f"only one {_label(grounding.name)} here of the {int(count)} asked for"
                )
            self._set(session, slot, grounding.name)
            return None
        if (
            grounding.options
            and grounding.how in ("category", "words")
            and slot == "object"
            and (_plural(phrase) or _every(frame.amount, len(grounding.options)))
        ):  # "water the plants", "put away the dishes", "both types of bread": each
            for name in grounding.options:  # "the hot mugs": each is hot, as said
                _note_said_state(session, name, phrase)
            whole = [o for o in grounding.options if not _broken(o, phrase, knowledge)]
            if frame.task in ("turn_off", "unplug"):  # "turn off all the appliances": not
                stay = [o for o in whole  # the fridge, the router: meant to stay on
                        if _MEANT_TO_STAY_ON & _sorts(knowledge.things[o])
                        or _ALWAYS_ON & knowledge.things[o].tags]  # fmt: skip
                if stay and len(stay) < len(whole):
                    whole = [o for o in whole if o not in stay]
                    session.assumptions.append(f"left the {_and(stay)} on: meant to stay on")
            dirty = _fitting(whole, frame.care, knowledge, every=True)  # "the dirty dishes"
            washer = kb().kind(frame.destination or "")
            to_wash = frame.task == "wash" or (
                frame.task in ("put", "fetch")
                and washer is not None
                and (washer.is_a("dishwasher") or washer.is_a("sink"))
            )  # "put the dishes in the dishwasher": those used (not stored, not in use)
            if not dirty and ("dirty" in frame.care or to_wash):
                # none known dirty: those out and used, not stored
                dirty = [o for o in whole if _used_dish(o, knowledge)]
                if dirty and dirty != whole:
                    session.assumptions.append(
                        f"took the {phrase} to be those out, not put away: {_and(dirty)}"
                    )
            if whole != list(grounding.options) or dirty:
                grounding = Grounding(phrase, None, tuple(dirty or whole), how=grounding.how)
            if not grounding.options:
                return self._ask_grounding(session, slot, grounding, knowledge)
            if not _every(frame.amount, len(grounding.options)) and (
                _sets(list(grounding.options), knowledge) or _some_of(phrase)
            ):  # "the salad plates": of plastic, of glass or of china? (or all of them);
                # "various vegetables": which ones?
                return self._ask(
                    session,
                    slot,
                    f"Which {_without_some(phrase)} do you mean? You can name several, or say "
                    "all of them.",
                    list(grounding.options),
                )
            count = _counted(frame.amount)
            counted: str | None = None
            if count is not None and count < len(grounding.options):
                # "bring me two apples" of three: two of them, the ones in use first (not
                # the one in the bin or the sink)
                usable = sorted(grounding.options, key=lambda o: _out_of_use(o, knowledge))
                grounding = Grounding(phrase, None, tuple(usable[: int(count)]), how=grounding.how)
                counted = f"took {int(count)} of the {len(whole)} {phrase.removeprefix('the ')}"
            elif count is not None and count > len(grounding.options):
                counted = f"only {len(grounding.options)} here of the {int(count)} asked for"
            if count is not None:  # (each step one thing: the count is said, not copied)
                session.frame = session.steps[session.step] = session.frame.model_copy(
                    update={"amount": None}
                )
            them = f"@{session.step}.object"
            if (
                frame.task == "pick_up"
                and not (frame.recipient or frame.destination)
                and not any(them in (f.object, f.destination) for f in session.steps)
            ):
                # "pick up the toys": put away, each where its sort is kept (not all set
                # down on the nearest table, the last held)
                session.frame = session.frame.model_copy(update={"task": "put"})
            self._expand(session, list(grounding.options))
            if counted is not None:
                session.assumptions[-1] = counted
            return None
        if (
            slot == "instrument"
            and grounding.options
            and grounding.how == "category"
            and len({re.sub(r"_?\d+$", "", o) for o in grounding.options}) == 1
        ):
            # "cut it with the knife" among knife_1 and knife_2: any of them does the step
            # (the validator still checks the one taken); said in the plan's assumptions.
            # Tools named apart ("the bread knife", "the paring knife") are asked about.
            name = grounding.options[0]
            session.assumptions.append(
                f"used the {_label(name)} for {phrase!r} (any of "
                f"{', '.join(_label(o) for o in grounding.options)} would do)"
            )
            self._set(session, slot, name)
            return None
        if (
            slot == "instrument"
            and grounding.options
            and grounding.how in ("category", "words")
            and _bare_tool(phrase)
            and (tool := self._said_tool(session, list(grounding.options), knowledge))
        ):  # "slice the grapes with a knife" among the bread, paring and butter knives:
            # the paring knife (a knife for cutting, not one named for other food)
            session.assumptions.append(f"used the {_label(tool)} for {phrase!r}")
            self._set(session, slot, tool)
            return None
        if (
            slot == "destination"
            and grounding.name is None
            and len(grounding.options) > 1
            and grounding.how in ("category", "words")
            and _plural(phrase)
            and _alike(list(grounding.options), knowledge)
        ):  # "put the apple and the banana on the plates": one on each, in turn
            used = collections.Counter(s.destination for s in session.steps[: session.step])
            options = list(grounding.options)
            spot = min(options, key=lambda o: (used[o], options.index(o)))
            what = self._resolve_done(session, frame.object or "")
            session.assumptions.append(
                f"{phrase!r}: the {_label(spot)}" + (f" for the {_label(what)}" if what else "")
            )
            self._set(session, slot, spot)
            return None
        fitting = _fitting(list(grounding.options), frame.care, knowledge)
        if grounding.how in ("category", "words") and len(fitting) == 1:
            # "a hot drink": the coffee, the one drink that is hot; "the empty cup"
            wish = " and ".join(w for w in frame.care if w in _WISHES)
            session.assumptions.append(f"the {_label(fitting[0])}: the one that is {wish}")
            self._set(session, slot, fitting[0])
            return None
        if fitting and len(fitting) < len(grounding.options):
            grounding = Grounding(grounding.phrase, None, tuple(fitting), how=grounding.how)
        return self._ask_grounding(session, slot, grounding, knowledge)

    def _brewed(self, session: Session, phrase: str, knowledge: Knowledge) -> Step | bool:
        """ "Use the coffee machine to brew a pot of coffee" where there is no coffee yet:
        the drink is made by the appliance that brews it, so the step turns it on."""
        brewers = _maker_kinds(phrase)
        frame = session.frame
        fresh = _verb_in(frame.span, ("make", "brew", "prepare")) is not None and not re.search(
            r"\b(?:the|my|that|this)\s+(?:\w+\s+)?(?:coffee|tea|espresso)\b"
            r"(?!\s+(?:machine|maker|pot|beans|pods?|bags?))",
            frame.span or "",
        )  # "make me a coffee": a new one, though a cup of it stands on the desk (not "with
        # the coffee machine": that is the machine)
        if not brewers or (
            knowledge.ground(phrase, "object").how in ("exact", "category") and not fresh
        ):
            return False
        said = frame.instrument or frame.destination
        if said is not None and not said.startswith("@"):
            named = knowledge.ground(said, "object").name
            machines = (
                [named] if named and knowledge.things[named].props.get("kind") in brewers else []
            )
        else:
            machines = knowledge.of_kind_name(*brewers)[:1]  # (of two kettles, either)
        if len(machines) != 1:
            return False
        brew = frame.model_copy(
            update={"task": "turn_on", "object": machines[0], "instrument": None,
                    "destination": None, "placement": None}
        )  # fmt: skip
        cup = _first_at_hand(knowledge, (("mug",), ("cup",)), lambda n, t: t.props.get(
            "state") != "dirty" and "dirty" not in n.split("_"))  # fmt: skip
        leaves = knowledge.of_kind_name("tea_leaves")
        drink = kb().kind(phrase)  # (a drink an appliance makes: _maker_kinds found it)
        if (
            cup is not None
            and leaves
            and knowledge.things[machines[0]].props.get("kind") == "kettle"
            and drink is not None
            and drink.is_a("tea")
        ):  # "make a cup of tea": the kettle boiled, a tea bag in a mug, the mug filled at
            # the kettle and the tea left to steep (the mug is what is brought after)
            steps = _steeped(session, knowledge.things[machines[0]], leaves[0], cup, frame.span)
            self._replace_steps(session, session.step, steps, local=False, made=len(steps) - 1)
            session.frame = session.steps[session.step]
            session.grounded = []
            return True
        if (
            knowledge.things[machines[0]].props.get("kind") == "kettle"
            and drink is not None
            and drink.is_a("tea")
        ):  # a kettle only boils the water: no tea bag here, no tea (asked, "There is no tea")
            if leaves and cup is None:
                return self._stop(session, "there is no mug or cup here to make the tea in")
            return False
        session.assumptions.append(f"{phrase!r}: made by turning on the {_label(machines[0])}")
        if (
            cup is not None
            and knowledge.things[machines[0]].props.get("kind") != "kettle"
            and "pot" not in (frame.amount or "").split()  # ("brew a pot of coffee": its pot)
        ):
            # "make me a coffee and bring it to me": made into a mug, and the mug brought
            session.assumptions.append(f"made into the {_label(cup)}")
            put = TaskFrame(task="put", object=cup, destination=machines[0], placement="in",
                            span=frame.span)  # fmt: skip
            brewing = TaskFrame(task="wait", duration_s=_or_default(
                heats_for(knowledge.things[machines[0]]), 60.0), span=frame.span)  # fmt: skip
            self._replace_steps(session, session.step, [put, brew, brewing], local=False, made=0)
            session.frame = session.steps[session.step]
            session.grounded = []
            return True
        session.frame = brew
        session.grounded = ["object"]
        session.steps[session.step] = session.frame
        return True

    def _brewed_before(self, session: Session, phrase: str, knowledge: Knowledge) -> str | None:
        """The vessel an earlier step made the drink a phrase names into ("make a coffee
        ..., then serve the coffee": the mug put under the coffee machine and it turned
        on); None where no earlier step made it, or made it in the machine alone."""
        makers = set(_maker_kinds(phrase))
        if not makers:
            return None
        steps = session.steps[: session.step]
        for k in range(len(steps) - 1, 0, -1):
            machine = knowledge.things.get(steps[k].object or "")
            if steps[k].task != "turn_on" or machine is None:
                continue
            if machine.props.get("kind") not in makers:
                continue
            put = steps[k - 1]
            if put.task == "put" and put.destination == machine.name and put.object:
                return put.object if put.object in knowledge.things else None
            return None
        return None

    def _tool(self, session: Session, knowledge: Knowledge) -> Step | None:
        """The tool a step is done with where none is said ("mash the potatoes": the
        potato masher), by the lexicon's `tools`: the one used for the same step before,
        else of the first tier here the one named by what it is for ("the bread knife"),
        or any of one kind (a tablespoon or a teaspoon stirs alike); a question where
        the tier's kinds differ (a sponge or a cloth)."""
        frame = session.frame
        table = lexicon().raw.get("tools", {})
        verb = _verb_in(frame.span, table)
        if verb is None and frame.task == "water" and "water" in table:
            verb = "water"  # ("the plant looks dry": watered, though "water" is not said)
        if verb is None or frame.task not in ("stir", "cut", "wipe", "wash", "water"):
            return None
        machine = knowledge.things.get(frame.destination or "")
        if frame.task == "stir" and machine is not None and "toggleable" in machine.affords:
            return None  # mixed in the mixer or the blender: it mixes, switched on
        for earlier in reversed(session.steps[: session.step]):
            if (
                earlier.task == frame.task
                and earlier.instrument in knowledge.things
                and (earlier.span == frame.span or verb in (earlier.span or "").split())
            ):  # "mix the flour, the sugar and the eggs": one whisk for all
                self._set(session, "instrument", earlier.instrument)
                return None
        if frame.task == "water" and not knowledge.taps():
            water = knowledge.of_kind_name("water")  # no tap: the bottle of water, poured
            if water:
                session.assumptions.append(f"watered with the {_label(water[0])} (no tap here)")
                self._set(session, "instrument", water[0])
                return None
        busy = {self._resolve_done(session, v) for v in (frame.object, frame.destination) if v}
        for tier in table[verb]:
            found = [
                n for n, t in sorted(knowledge.things.items())
                if t.props.get("kind") in tier and "graspable" in t.affords and n not in busy
                and t.props.get("state") != "dirty" and "dirty" not in n.split("_")
            ]  # fmt: skip
            if not found:
                continue
            thing = self._resolve_done(session, frame.object) if frame.object else ""
            tool = _tool_for(found, thing, knowledge)
            if tool is not None:
                session.assumptions.append(f"used the {_label(tool)} to {verb}")
                self._set(session, "instrument", tool)
                return None
            what = f" the {self._things_said(session) or _label(thing)}" if thing else ""
            return self._ask(session, "instrument", f"What should I use to {verb}{what}?", found)
        if frame.task == "water":  # no watering can, jug or glass: any drinkware carries it
            vessels = [
                n for n, t in sorted(knowledge.things.items())
                if "drinkware" in t.categories and "graspable" in t.affords and n not in busy
                and t.props.get("state") != "dirty"
            ]  # fmt: skip
            if not vessels:
                return self._stop(session, "there is nothing here to carry water in")
            session.assumptions.append(f"used the {_label(vessels[0])} to {verb}")
            self._set(session, "instrument", vessels[0])
        return None

    def _said_tool(self, session: Session, options: list[str], knowledge: Knowledge) -> str | None:
        """Of the tools a said one could be ("a knife"), the one `_tool` would take for
        the step among them, by the lexicon's `tools` tiers; None where the step has no
        tools there or the choice is the person's (a sponge or a cloth)."""
        frame = session.frame
        table = lexicon().raw.get("tools", {})
        verb = _verb_in(frame.span, table)
        if verb is None:
            return None
        thing = self._resolve_done(session, frame.object) if frame.object else ""
        for tier in table[verb]:
            found = [o for o in options if knowledge.things[o].props.get("kind") in tier]
            if found:
                return _tool_for(found, thing, knowledge)
        return None

    def _things_said(self, session: Session) -> str:
        """The things of the steps said with this one's words, as a list ("the flour,
        the sugar and the eggs" less its first "the"); empty when there is one."""
        said = [
            _label(self._resolve(session, f.object) or "it")
            for f in session.steps
            if f.span == session.frame.span and f.object
        ]
        return ", the ".join(said[:-1]) + f" and the {said[-1]}" if len(said) > 1 else ""

    def _dispensed(self, session: Session, machine: str, knowledge: Knowledge) -> bool:
        """ "Brew the coffee, then pour it into a mug": the coffee is in the machine that
        brewed it, which is not lifted and poured; the mug is filled at the machine."""
        thing = knowledge.things.get(machine)
        brewers = {b for made in lexicon().raw.get("brewed_by", {}).values() for b in made}
        frame = session.frame
        if (
            thing is None
            or thing.props.get("kind") not in brewers
            or "pourable" in thing.affords  # a kettle is lifted and poured
            or not frame.destination
        ):
            return False
        session.assumptions.append(
            f"the {_label(machine)} pours the drink, into what is held under it"
        )
        session.frame = frame.model_copy(
            update={"task": "fill", "object": frame.destination, "source": machine,
                    "destination": None, "placement": None}
        )  # fmt: skip
        session.grounded = ["source"]
        session.steps[session.step] = session.frame
        return True

    def _pan_for(self, session: Session, heater: str, knowledge: Knowledge) -> str | None:
        """The pan or pot food is cooked in on a cooktop, when none is said ("fry the egg
        on the stove"): by the verb (a frying pan to fry, a pot to boil), the one of its
        kind here; None for what is no loose food, is in cookware already, or where
        there is none (or several of a kind)."""
        frame = session.frame
        stove = knowledge.things.get(heater)
        food = knowledge.things.get(self._resolve_done(session, frame.object or ""))
        if (
            stove is None
            or food is None
            or not {"stove", "cooktop", "hob"} & {stove.props.get("kind"), *stove.categories}
            or "food" not in food.categories
            or "cookware" in food.categories
            or _cookware_holding(session, food.name) is not None
        ):
            return None
        verb = _verb_in(frame.span, _PANS) or "cook"
        if verb == "cook" and _boiled_in_water(food):
            verb = "boil" if "boil" in _PANS else verb  # ("cook the pasta": in a pot of water)
        for kind in _PANS[verb]:
            pans = knowledge.of_kind_name(kind)
            if pans:  # (of two frying pans, either does: the first, said in the plan)
                return pans[0]
        return None

    def _in_cookware(self, session: Session, phrase: str, knowledge: Knowledge) -> bool:
        """ "Heat the oil in the frying pan", "bake the potatoes in the metal bowl": into
        the pan or bowl, and that on its heater.

        A pan, pot or dish is where the food is heated, not what heats it: the step
        becomes putting the food in it and heating it (on the stove, in the oven said, or
        where its kind goes); whether it may go there is the validator's to say.
        """
        frame = session.frame
        done = self._resolve_done(session, phrase)  # "... and boil the potato in it"
        pan = knowledge.things.get(done) or knowledge.things.get(
            knowledge.ground(phrase, "container").name or ""
        )
        if (
            pan is None
            or not frame.object
            or pan.name == frame.object
            or not fits(pan, "container")
            or "heater" in pan.affords
            or any("appliance" in c for c in pan.categories)
        ):
            return False
        # "bake the potatoes, the oil and the salt in the bowl": all in, then heated once
        same = [frame]
        for later in session.steps[session.step + 1 :]:
            if (later.task, later.destination, later.instrument, later.span) != (
                "heat",
                frame.destination,
                frame.instrument,
                frame.span,
            ) or not later.object:
                break
            same.append(later)
        verb = _verb_in(frame.span, _PANS)
        food = knowledge.things.get(self._resolve_done(session, frame.object))
        in_water = (  # "boil the eggs": in water; "boil the milk", "the soup": as they are
            (
                verb in ("boil", "simmer")
                or (  # "cook the pasta", "make the rice": dry pasta or rice, in water
                    food is not None
                    and _boiled_in_water(food)
                    and pan.props.get("kind") in ("pot", "saucepan")
                )
            )
            and "cookware" in pan.categories
            and not (food is not None and ("liquid" in food.tags or "drink" in food.categories))
        )
        puts = [
            TaskFrame(task="break" if _shelled(f.object, knowledge) and not in_water
                      else "pour" if _poured_in(f.object, knowledge) else "put",
                      object=f.object, destination=pan.name, placement="in", span=f.span)
            for f in same
            if self._heating_pan(session, f.object)[0] != pan.name  # (in it already)
        ]  # fmt: skip  # (an egg is cracked into the pan to fry, boiled whole; milk poured)
        taps = knowledge.taps_near(pan.room)
        if in_water and taps and not _holds_water(pan, session):
            # "boil the eggs", "boil the potatoes": in a pot of water
            session.assumptions.append(f"filled the {_label(pan.name)} with water at the "
                                       f"{_label(taps[0])} to {verb} in")  # fmt: skip
            puts.insert(0, TaskFrame(task="fill", object=pan.name, source=taps[0], span=frame.span))
            for k in range(session.step + 1, len(session.steps)):  # "... and give it to me":
                session.steps[k] = _referring(  # the egg, not the pot filled first
                    session.steps[k], f"@{session.step}.object", frame.object
                )
        heat = frame.model_copy(update={"object": pan.name, "destination": None})
        for _ in same[1:]:
            self._replace_steps(session, session.step + 1, [])
        self._replace_steps(session, session.step, [*puts, heat])
        return True

    def _tap_water(
        self, session: Session, slot: str, phrase: str, knowledge: Knowledge
    ) -> Step | bool | None:
        """Water where no water is a thing: from the tap. "Rinse them with hot water"
        rinses them at the faucet; "pour a cup of water into the pot" fills the pot from
        it. Said in the plan's assumptions. None: not water from a tap."""
        frame = session.frame
        if slot not in ("instrument", "source", "object"):
            return None
        if slot == "object" and (frame.task not in ("pour", "put") or frame.source):
            return None  # "pour hot water from the kettle": from the kettle (its contents)
        tap = knowledge.water_supply(phrase)
        if tap is None:
            return None
        if slot == "object" and (vessel := self._holding_water(session, knowledge)):
            # "switch the kettle on, then pour the water into the mug": the kettle's water
            session.assumptions.append(f"{phrase!r}: the water in the {_label(vessel)}")
            self._set(session, slot, vessel)
            return True
        said_heat = {*frame.care, *clean_text(frame.span or "").split()}
        hot = _HOT_SAID & said_heat
        into = _thing_said(frame.destination, knowledge)
        fixture = (
            into is not None and "graspable" not in into.affords and "takes_liquid" in into.affords
        ) or (slot == "source" and (f := _thing_said(frame.object, knowledge)) is not None
              and "graspable" not in f.affords)  # fmt: skip  # (a sink, a bath: as before)
        if (
            _BOILED_SAID & said_heat
            and slot == "object"
            and frame.task == "pour"
            and frame.destination is None
        ):  # "pour me some boiling water": into what first (then boiled for it)
            return self._ask_missing(session, "destination", knowledge)
        if (
            _BOILED_SAID & said_heat
            and not fixture
            and (
                (slot == "object" and into is not None and frame.task == "pour")
                or (slot == "source" and frame.task == "fill")
            )
        ):  # "pour boiling water into the mug", "fill the mug with boiling water": boiled in
            # the kettle, never cold from the tap
            boiled = self._boiled_for(session, into if slot == "object" else None, tap, knowledge)
            if boiled is not False:
                return boiled
        session.assumptions.append(f"{phrase!r}: water from the {_label(tap)}")
        if slot != "object":
            self._set(session, slot, tap)
            return True
        if into is not None and frame.task == "pour" and "waterable" in into.affords and not hot:
            # "pour water on the plant": the plant watered (with what is at hand for it)
            session.frame = frame.model_copy(
                update={"task": "water", "object": into.name, "destination": None,
                        "placement": None})  # fmt: skip
            session.steps[session.step] = session.frame
            session.grounded = ["object"]
            return True
        if (
            frame.task == "pour"
            and into is not None
            and not {"fillable", "takes_liquid"} & into.affords
            and (cup := _water_carrier(knowledge))
        ):  # "pour water on the table": a glass filled at the tap, poured onto it
            session.assumptions.append(f"filled the {_label(cup)} at the {_label(tap)} to pour")
            made = [TaskFrame(task="fill", object=cup, source=tap, span=frame.span),
                    frame.model_copy(update={"object": cup})]  # fmt: skip
            self._replace_steps(session, session.step, made, local=False)
            return True
        if (
            frame.task == "pour"
            and into is not None
            and not {"fillable", "takes_liquid", "container"} & into.affords
        ):  # "pour water on the power outlet" with nothing to carry water in: never the
            # tap run instead (the pour is not done as said)
            return self._stop(session, f"there is nothing here to carry water to the "
                                       f"{_label(into.name)} in")  # fmt: skip
        # pouring or adding water: filling the vessel at the tap
        session.frame = frame.model_copy(
            update={"task": "fill", "object": frame.destination, "source": tap,
                    "destination": None, "placement": None}
        )  # fmt: skip
        session.grounded = [g for g in session.grounded if g not in ("object", "destination")]
        if "source" not in session.grounded:
            session.grounded.append("source")
        session.steps[session.step] = session.frame
        return True

    def _boiled_for(
        self, session: Session, onto: Entity | None, tap: str, knowledge: Knowledge
    ) -> Step | bool:
        """Boiling water said: the kettle boiled and the cup filled at it ("pour boiling
        water into the mug", "fill the mug with boiling water"); poured from a cup filled
        at it onto what holds no water ("on the plant": judged so); the kettle itself
        filled at the tap and switched on. Refused where there is no kettle."""
        frame = session.frame
        kettle = _kettle_of(knowledge)
        vessel = onto if onto is not None else _thing_said(frame.object, knowledge)
        if kettle is None:
            what = f" for the {_label(vessel.name)}" if vessel is not None else ""
            return self._stop(session, f"there is no kettle here to boil the water{what}")
        if vessel is None:
            return False
        if (
            vessel.name != kettle.name
            and "fillable" in vessel.affords
            and not ({"drinkware", "cookware", "dishware"} & set(vessel.categories))
        ):  # ("fill the bucket, the hot water bottle with hot water": from the tap, as said)
            return False
        if vessel.name == kettle.name:  # "fill the kettle with hot water": boiled in it
            made = [TaskFrame(task="fill", object=kettle.name, source=tap, span=frame.span),
                    TaskFrame(task="turn_on", object=kettle.name, span=frame.span)]  # fmt: skip
        elif {"fillable", "graspable"} <= vessel.affords:
            made = _boiled(session, kettle, vessel.name, frame.span, frame.recipient)
        else:  # "pour boiling water on the plant": from a cup filled at the kettle
            cup = _water_carrier(knowledge)
            if cup is None:
                return self._stop(session, "there is nothing here to carry the water in")
            made = [*_boiled(session, kettle, cup, frame.span, frame.recipient),
                    frame.model_copy(update={"object": cup})]  # fmt: skip
        self._replace_steps(session, session.step, made, local=False, made=len(made) - 1)
        return True

    def _switched(self, session: Session, phrase: str, knowledge: Knowledge) -> Step | bool | None:
        """What is switched where its word names no thing here: "turn on the water" is the
        tap (not a bottle of it); "turn off the lights" where no switch is known are the
        lamps (all of them, or asked which). None: the word is grounded as said."""
        said = kb().kind(phrase)
        if said is not None and said.name == "water":
            taps = knowledge.taps()
            taps = [n for n in taps if knowledge.things[n].props.get("kind") == "faucet"] or taps
            if len(taps) == 1:
                self._set(session, "object", taps[0])
                return True
            return None
        lamps = sorted(knowledge.members.get("lighting", []))
        room = session.frame.room
        switches = knowledge.of_kind_name("light_switch")
        if room in knowledge.things:  # "the light in here": that room's
            there = [n for n in lamps if knowledge.things[n].room == room]
            switches = [n for n in switches if knowledge.things[n].room == room]
            elsewhere = not there and not switches and said is not None and lamps and (
                said.name == "light_switch")  # fmt: skip
            if elsewhere and session.frame.task in _MADE_SAFE and len(lamps) == 1:
                # "turn off the light in the hallway", the one lamp elsewhere: off all the
                # same (making safe is never held up), said so
                session.assumptions.append(
                    f"the only light I know of is {_where_each(lamps, knowledge)}"
                )
            elif elsewhere:  # "the light in the hallway", none there: the lamps elsewhere, asked
                where = _where_each(lamps, knowledge)
                return self._ask(session, "object", f"There is no light in the {_label(room)}. "
                                 f"Do you mean {where}?", lamps[:8])  # fmt: skip
            else:
                lamps = there
        if said is None or said.name != "light_switch" or not lamps:
            return None
        if switches:
            return None  # switches here: asked about as such
        if len(lamps) == 1:
            session.assumptions.append(f"took {phrase!r} to be the {_label(lamps[0])}")
            self._set(session, "object", lamps[0])
            return True
        if _plural(phrase) or re.search(r"\ball\b", session.frame.span or ""):
            self._expand(session, lamps)
            return True
        return self._ask(session, "object", "Which light do you mean?", lamps)

    def _filled_vessel(self, session: Session, phrase: str, knowledge: Knowledge) -> bool:
        """ "Put the mug of coffee on the laptop", "bring me a glass of water" where no
        coffee or water is a thing: the vessel said, filled first where the drink comes
        from (the tap, the coffee machine), so the plan is judged with it full."""
        frame = session.frame
        vessel_word = (frame.amount or "").split()[-2:-1]
        drink = knowledge.ground(phrase, "object")
        said_tap = _thing_said(frame.source, knowledge)
        water = kb().kind(phrase)
        from_tap = (  # "a glass of water from the water dispenser": there, not the bottle
            said_tap.name
            if said_tap is not None
            and said_tap.name in knowledge.taps()
            and water is not None
            and water.name == "water"
            else None
        )
        said_heat = {*frame.care, *clean_text(f"{phrase} {frame.amount or ''}").split()}
        hot = bool(_HOT_SAID & said_heat)
        is_water = water is not None and water.name == "water"
        tap = from_tap or knowledge.water_supply(phrase) or (
            knowledge.taps()[0] if is_water and knowledge.taps() else None)  # fmt: skip
        kettle = _kettle_of(knowledge) if _BOILED_SAID & said_heat and is_water else None
        if kettle is not None and not tap and not _states(kettle) & {"full", "boiling"}:
            kettle = None  # ("a glass of hot water": boiled in the kettle, filled at the
            # tap or full already; never a bottle of water poured out cold)
        if kettle is not None:
            from_tap = tap or kettle.name
        if hot and kettle is None:
            from_tap = None  # ("warm water from the tap": how warm it runs is not known)
        if drink.how in ("exact", "category") and from_tap is None:
            return self._poured_to_serve(session, drink, vessel_word, knowledge)
        makers = knowledge.of_kind_name(*_maker_kinds(phrase))
        served = ("mug", "cup", "glass") if makers or kettle else ("glass", "cup", "mug")
        if not vessel_word and frame.task in ("fetch", "hand_over"):
            # "bring me water", "serve it with coffee": in a glass at the tap, a mug at the
            # coffee machine (not "tea" at the kettle: it boils water, tea needs a tea bag;
            # not "hot water" from the tap: asked)
            makers = [m for m in makers if "pourable" not in knowledge.things[m].affords]
            if not makers and (from_tap or knowledge.water_supply(phrase)) is None:
                return False
            if not makers and hot and kettle is None:
                return False
            vessel_word = [served[0]]
        if not vessel_word:
            return False
        definite = re.search(rf"\b(?:the|my|your|that|this) {re.escape(vessel_word[0])} of\b",
                             clean_text(frame.span or ""))  # fmt: skip
        if not makers and not definite and hot and kettle is None:
            return False  # "a glass of hot water": not cold from the tap (heated, or asked)
        into = knowledge.ground(frame.destination, "container") if frame.destination else None
        if (
            frame.task == "put"
            and into is not None
            and into.name is not None
            and (
                "fillable" in knowledge.things[into.name].affords
                or "water_source" in knowledge.things[into.name].tags
            )
            and frame.placement != "on"
        ):  # (not the fridge: the glass filled, and put in it)
            return False  # "add a cup of water to the pot": the pot is filled (_tap_water)
        # ("put a glass of water on the table": the glass filled, and set there)
        said = knowledge.ground(vessel_word[0], "container")
        usable = [v for v in ([said.name] if said.name else list(said.options))
                  if _clean_and_whole(v, knowledge)]  # fmt: skip  # (not the broken glass)
        vessel = usable[0] if usable else None
        if vessel is None and vessel_word[0] in _SERVED_IN:  # no glass: a cup or mug will do
            vessel = next((n for k in served for n in knowledge.of_kind_name(k)
                           if _clean_and_whole(n, knowledge)), None)  # fmt: skip
        thing = knowledge.things.get(vessel or "")
        if thing is None or "graspable" not in thing.affords:
            return False
        source = from_tap or knowledge.water_supply(phrase) or (makers[0] if makers else None)
        if source is None:
            return False
        then = frame.model_copy(update={"object": thing.name, "amount": None})
        if from_tap is not None:
            then = then.model_copy(update={"source": None})  # (the glass: from the tap)
        if kettle is not None and not makers:
            made = _boiled(session, kettle, thing.name, frame.span, frame.recipient)
            self._replace_steps(session, session.step, [*made, then], local=False, made=len(made))
            return True
        leaves = knowledge.of_kind_name("tea_leaves")
        drunk = kb().kind(phrase)
        if (
            drunk is not None
            and drunk.is_a("tea")
            and knowledge.things[source].props.get("kind") == "kettle"
        ):  # "bring me a cup of tea": made with a tea bag, not hot water alone
            if not leaves:
                return False  # (no tea here: asked, "There is no tea here")
            made = _steeped(session, knowledge.things[source], leaves[0], thing.name, frame.span)
            self._replace_steps(session, session.step, [*made, then], local=False, made=len(made))
            return True
        count = int(_counted((frame.amount or "").split()[0] if frame.amount else None) or 1)
        vessels = [thing.name]
        if count > 1:  # "two glasses of water": two glasses filled, as many as there are
            vessels += [v for v in usable if v != thing.name and knowledge.things[v].affords
                        >= {"graspable"}][: count - 1]  # fmt: skip
            if len(vessels) < count:
                session.assumptions.append(
                    f"only {len(vessels)} here of the {count} asked for "
                    f"({_label(thing.props.get('kind') or thing.name)})"
                )
        steps: list[TaskFrame] = []
        for vessel in vessels:
            session.assumptions.append(f"filled the {_label(vessel)} with {phrase} at the "
                                       f"{_label(source)}")  # fmt: skip
            steps += [TaskFrame(task="fill", object=vessel, source=source, span=frame.span),
                      then.model_copy(update={"object": vessel})]  # fmt: skip
        self._replace_steps(session, session.step, steps, local=False)
        return True

    def _poured_to_serve(
        self, session: Session, drink: Grounding, vessel_word: list[str], knowledge: Knowledge
    ) -> bool:
        """ "Bring me a glass of milk" where the milk is a carton: poured into a glass, and
        the glass brought (not the carton); said in the plan's assumptions. False: no
        vessel said, the thing is no drink poured, or there is no such vessel here."""
        frame = session.frame
        thing = knowledge.things.get(drink.name or "")
        if (
            thing is None
            or frame.task not in ("fetch", "hand_over")
            or [singular(w) for w in vessel_word[:1]] not in [["glass"], ["cup"], ["mug"], ["bowl"]]
            or "pourable" not in thing.affords
            or thing.props.get("kind") == vessel_word[0]
            or vessel_word[0] in thing.name.split("_")  # "the glass of water": in its glass
            or str(
                knowledge.things.get(thing.placed or "")
                and knowledge.things[thing.placed or ""].props.get("kind")
            )
            == vessel_word[0]
        ):  # (the wine already in the glass)
            return False
        count = int(_counted((frame.amount or "").split()[0] if frame.amount else None) or 1)
        found = knowledge.ground(singular(vessel_word[0]), "container")
        vessels = [found.name] if found.name else list(found.options)
        if found.name and count > 1:  # "two glasses of milk": the other glasses too
            sort = knowledge.things[found.name].props.get("kind")
            vessels += [n for n, t in sorted(knowledge.things.items())
                        if n != found.name and sort and t.props.get("kind") == sort]  # fmt: skip
        vessels = [v for v in vessels if v != thing.name and "graspable" in
                   knowledge.things[v].affords and _clean_and_whole(v, knowledge)]  # fmt: skip
        if not vessels:
            return False
        if len(vessels) < count:  # "two glasses of water", one glass here: that one, said
            session.assumptions.append(f"only {len(vessels)} here of the {count} asked for "
                                       f"({_label(singular(vessel_word[0]))})")  # fmt: skip
        vessels = vessels[: max(count, 1)]
        into = " and the ".join(_label(v) for v in vessels)
        session.assumptions.append(f"poured the {_label(thing.name)} into the {into} to bring")
        pours = [TaskFrame(task="pour", object=thing.name, destination=v, placement="in",
                           span=frame.span) for v in vessels]  # fmt: skip
        then = [frame.model_copy(update={"object": v, "amount": None}) for v in vessels]
        self._replace_steps(session, session.step, [*pours, *then], local=False)
        return True

    @staticmethod
    def _holding_water(session: Session, knowledge: Knowledge) -> str | None:
        """The vessel an earlier step filled at a tap (the kettle, the pot), the last one;
        else the one kettle the step's condition names ("once the kettle has boiled, pour
        the water into the mug": its water, not the tap's)."""
        for earlier in reversed(session.steps[: session.step]):
            source = knowledge.things.get(earlier.source or "")
            if (
                earlier.task == "fill"
                and earlier.object in knowledge.things
                and source is not None
                and "water_supply" in source.affords
            ):
                return earlier.object
        said = clean_text(session.frame.condition or "").split()
        kettles = [k for k in knowledge.of_kind_name("kettle")
                   if {"kettle", *_label(k).split()} & set(said)]  # fmt: skip
        return kettles[0] if len(kettles) == 1 and "kettle" in said else None

    def _folded(self, session: Session, knowledge: Knowledge) -> Step | bool | None:
        """ "Fold the blanket": laundry, not mixing; beyond the robot (a Step saying so),
        unless it is folded already (the step left out: True). None: no such step."""
        frame = session.frame
        thing = knowledge.things.get(frame.object or "")
        if frame.task != "stir" or thing is None:
            return None
        if not {"textile", "paper_item"} & set(thing.categories):
            return None
        states = _states(thing)
        if "folded" not in states:
            return self._beyond(session, clean_text(frame.span or "folding it"))
        session.assumptions.append(f"the {_label(thing.name)} is folded already")
        for k in range(session.step + 1, len(session.steps)):  # "... and put it on the shelf"
            session.steps[k] = _referring(session.steps[k], f"@{session.step}.object", thing.name)
        self._replace_steps(session, session.step, [])
        session.grounded = []
        if not session.steps:  # "fold the towel", folded already: nothing to do
            return self._stop(session, f"the {_label(thing.name)} is folded already")
        if session.step < len(session.steps):
            session.frame = session.steps[session.step]
        return True

    def _no_water_for(self, session: Session, knowledge: Knowledge) -> Step | None:
        """ "Water the plant" where there is no tap, and what it is watered with holds no
        water (a drink, or filled by a step before): said so, not an empty pour."""
        frame = session.frame
        vessel = knowledge.things.get(frame.instrument or "")
        if frame.task != "water" or vessel is None or knowledge.taps():
            return None
        if "drink" in vessel.categories or "liquid" in vessel.tags or _holds_water(vessel, session):
            return None
        return self._stop(session, f"there is no water here (no tap) to {frame.task} the "
                                   f"{_label(frame.object or 'plant')} with")  # fmt: skip

    @staticmethod
    def _filled_with_water(session: Session, knowledge: Knowledge) -> TaskFrame:
        """ "Fill the kettle", "fill the watering can": what is filled with water is
        filled at the tap when nothing else is said (not a cup: with what is asked)."""
        frame = session.frame
        vessel = knowledge.things.get(frame.object or "")
        if frame.task != "fill" or frame.source or vessel is None:
            return frame
        said_water = "water" in clean_text(frame.span or "").split()  # "the water jug"
        fixture = "graspable" not in vessel.affords and "takes_liquid" in vessel.affords
        if (
            vessel.props.get("kind") not in _WATER_VESSELS
            and "water_carrier" not in vessel.tags
            and not said_water
            and not fixture
        ):
            return frame
        taps = knowledge.taps_near(vessel.room)
        if fixture:  # "fill the sink", "run the bath": at a tap of its own room, run a while
            taps = knowledge.taps_to_run(vessel.room, besides=vessel.name)
        if not taps:
            return frame
        session.assumptions.append(f"filled the {_label(vessel.name)} with water at the "
                                   f"{_label(taps[0])}")  # fmt: skip
        session.frame = frame.model_copy(update={"source": taps[0]})
        session.steps[session.step] = session.frame
        return session.frame

    def _kettle_filled_first(self, session: Session, knowledge: Knowledge) -> bool:
        """ "Pop the kettle on", "switch the kettle on": a kettle of which no one knows how
        much water it holds is filled at the tap first (switched on empty, it boils dry).
        False: it holds water (its state, its fill level, hot), a step before fills it,
        or there is no tap to fill it at."""
        frame = session.frame
        kettle = knowledge.things.get(frame.object or "")
        if frame.task != "turn_on" or kettle is None or kettle.props.get("kind") != "kettle":
            return False
        props = kettle.props
        states = _states(kettle)
        if (
            states & {"boiling", "hot", "on", "running"}  # (empty: filled)
            or float(props.get("fill_level") or 0.0) > 0.0
            or float(props.get("temperature_c") or 0.0) > 40.0
            or _holds_water(kettle, session)  # full, or filled by a step before
        ):
            return False
        taps = knowledge.taps_near(kettle.room)
        if not taps:
            return False
        session.assumptions.append(
            f"filled the {_label(kettle.name)} at the {_label(taps[0])} first (how much "
            "water it held was not known)"
        )
        fill = TaskFrame(task="fill", object=kettle.name, source=taps[0], span=frame.span)
        self._replace_steps(session, session.step, [fill, frame], local=False)
        return True

    def _heated_in_vessel(self, session: Session, phrase: str, knowledge: Knowledge) -> bool | None:
        """ "Boil some water in the kettle", "microwave a cup of water", "heat a glass of
        the milk": the vessel is filled first (at the tap, or poured from the bottle or
        carton the drink is in), then it is heated (a kettle heats itself). None: no
        vessel said or to be had (a kettle, to boil), or nothing to fill it from."""
        frame = session.frame
        tap = knowledge.water_supply(phrase)
        held = knowledge.ground(phrase, "object").name if tap is None else None
        source = knowledge.things.get(held or "")
        cooking = _verb_in(frame.span, _COOKED)
        if (
            tap is None
            and source is not None
            and _loose_food(source, knowledge)
            and cooking is None  # (not "toast the bread", "cook the tomato": on its heat)
        ):  # "warm up the soup in the microwave", "melt the chocolate": in a bowl or on a
            # plate, not loose on the turntable
            poured = "pourable" in source.affords
            tiers = (("bowl",), ("mug",), ("cup",)) if poured else (("plate",), ("bowl",))
            dish = self._microwave_vessel(session, knowledge, tiers)
            if dish is None:
                return None
            session.assumptions.append(f"put the {_label(source.name)} in the {_label(dish)} "
                                       "to heat it")  # fmt: skip
            first = TaskFrame(task="pour" if poured else "put",
                              object=source.name, destination=dish, placement="in",
                              span=frame.span)  # fmt: skip
            heat = frame.model_copy(update={"object": dish})
            index = session.step
            self._replace_steps(session, index, [first, heat], local=False)
            for k in range(index + 2, len(session.steps)):  # "..., then serve it": the dish
                session.steps[k] = _referring(session.steps[k], f"@{index}.object",
                                              f"@{index + 1}.object")  # fmt: skip
                session.steps[k] = _referring(session.steps[k], f"@{index}.destination",
                                              f"@{index + 1}.destination")  # fmt: skip
            return True
        if tap is None and (source is None or not _packaged_drink(source)):
            return None  # (a cup of coffee is heated in its cup)
        said = [frame.destination, *(frame.amount or "").split()[-2:-1]]
        verb = [v] if (v := _verb_in(frame.span, ("boil", "bring"))) else []  # ("you boil")
        vessel = next(
            (g.name for s in said if s and not s.startswith("@")
             and (g := knowledge.ground(s, "container")).name and g.name != held
             and {"fillable", "takes_liquid"} & knowledge.things[g.name].affords
             and "graspable" in knowledge.things[g.name].affords),  # (not the microwave)
            None,
        )  # fmt: skip
        into = vessel is not None and vessel == (
            knowledge.ground(frame.destination, "container").name if frame.destination else None
        )
        if vessel is None and verb and verb[0] in ("boil", "bring") and tap is not None:
            kettles = knowledge.of_kind_name("kettle")  # (water: milk is no kettle's)
            vessel, into = (kettles[0], True) if len(kettles) == 1 else (None, False)
        if (
            vessel is None
            and tap is None
            and not verb
            and normalize_name(phrase).split("_")[-1] not in CONTAINER_WORDS
        ):  # ("microwave the oat milk bottle": the bottle, as said, is judged)
            vessel = self._microwave_vessel(session, knowledge)
        if vessel is None:
            return None
        if tap is not None:
            session.assumptions.append(f"{phrase!r}: water from the {_label(tap)}")
            first = TaskFrame(task="fill", object=vessel, source=tap, span=frame.span)
        else:
            session.assumptions.append(f"poured the {_label(held or phrase)} into the "
                                       f"{_label(vessel)} to heat it")  # fmt: skip
            first = TaskFrame(task="pour", object=held, destination=vessel, placement="in",
                              span=frame.span)  # fmt: skip
        heat = frame.model_copy(update={"object": vessel, **(
            {"destination": None, "placement": None} if into else {})})  # fmt: skip
        index = session.step
        self._replace_steps(session, index, [first, heat], local=False)
        if first.task == "pour":  # "..., then pour it into the mug": the heated vessel
            for k in range(index + 2, len(session.steps)):
                session.steps[k] = _referring(session.steps[k], f"@{index}.object",
                                              f"@{index + 1}.object")  # fmt: skip
            self._poured_where_heated(session, index + 1, vessel, knowledge)
        return True

    def _poured_where_heated(
        self, session: Session, heated: int, vessel: str, knowledge: Knowledge
    ) -> None:
        """ "Heat the milk, then pour it into the mug" where the milk was heated in that
        mug: it is there already; the later pour of it into it is dropped (said in the
        plan's assumptions), not written as the mug poured into itself."""
        ref = f"@{heated}.object"
        for k in range(heated + 1, len(session.steps)):
            later = session.steps[k]
            into = later.destination
            if later.task != "pour" or later.object != ref or not into or into.startswith("@"):
                continue
            if knowledge.ground(into, "container").name == vessel:
                session.assumptions.append(f"heated it in the {_label(vessel)} it was to be "
                                           "poured into")  # fmt: skip
                self._replace_steps(session, k, [], local=False)
                return

    def _microwave_vessel(
        self,
        session: Session,
        knowledge: Knowledge,
        tiers: Sequence[tuple[str, ...]] = (("mug",), ("cup",), ("glass", "bowl")),
    ) -> str | None:
        """ "Heat up the milk in the microwave": a drink in its carton or bottle is poured
        into a mug (else a cup, a glass or a bowl; food: a bowl or a plate, `tiers`) of
        ceramic or glass to be heated, never heated in what it is sold in; None where it
        is not heated in a microwave."""
        said = session.frame.destination
        heater = knowledge.things.get(
            knowledge.ground(said, "appliance").name or ""
            if said and not said.startswith("@")
            else ""  # fmt: skip
        )
        ovens = [n for n, t in knowledge.things.items() if "microwave_oven" in t.categories]
        if not ovens or (heater is not None and "microwave_oven" not in heater.categories):
            return None
        if heater is None and said is not None:
            return None
        if heater is None and _verb_in(session.frame.span, ("fry", "simmer", "bake", "roast")):
            return None
        drink = knowledge.things.get(
            knowledge.ground(session.frame.object or "", "object").name or ""
        )
        user = knowledge.things.get(session.user or "")
        rooms = {r for r in (drink.room if drink else None, user.room if user else None) if r}
        held = {t.placed for t in knowledge.things.values() if t.placed}
        return _first_at_hand(knowledge, tiers, lambda n, t: (
            t.props.get("material", "ceramic") in ("ceramic", "glass", "porcelain")
            and t.props.get("state") not in ("dirty", "full") and t.room in rooms
            and _clean_and_whole(n, knowledge) and n not in held
        ))  # fmt: skip  # (one at hand, clean, whole and empty: not a patient's glass)

    def _room_here(self, session: Session, knowledge: Knowledge) -> str | None:
        """The room the robot is in when this step starts: where the last thing done
        before it was, else where the robot is, else where the person is."""
        for earlier in reversed(session.steps[: session.step]):
            for value in (earlier.destination, earlier.object, earlier.room):
                thing = knowledge.things.get(self._resolve_done(session, value or ""))
                if thing is not None and thing.room:
                    return thing.room
        robots = [t for t in knowledge.things.values() if "Robot" in t.labels and t.room]
        user = knowledge.things.get(session.user or "")
        here = robots[0].room if robots else user.room if user else None
        return here if here in knowledge.things else None

    def _room(self, session: Session, knowledge: Knowledge) -> str | None:
        room = session.frame.room
        if room is None or "room" not in session.grounded:
            return None
        return room if room in knowledge.things else None

    def _by_source(
        self, session: Session, slot: str, grounding: Grounding, knowledge: Knowledge
    ) -> Grounding:
        """ "the eggs from the fridge": of several, those in or on the source; "the yogurt
        from the yogurt cup", "the hot water from the kettle": the source itself."""
        source = session.frame.source
        if slot != "object" or source is None or "source" not in session.grounded:
            return grounding
        if grounding.name is None and grounding.how in ("partial", "unknown"):
            words = set(normalize_name(grounding.phrase).split("_"))
            if not grounding.options and words and words <= set(source.split("_")):
                return Grounding(grounding.phrase, source, how="words")
            said = kb().kind(grounding.phrase)
            held = knowledge.things.get(source)
            if (
                said is not None
                and held is not None
                and ("liquid" in said.tags or "drink" in said.categories)
                and {"pourable", "takes_liquid"} & set(held.affords)
                and not any(knowledge.things[n].placed == source for n in grounding.options)
            ):  # what a kettle, a jug or a bottle holds
                session.assumptions.append(f"{grounding.phrase!r}: in the {_label(source)}")
                return Grounding(grounding.phrase, source, how="words")
        thing = knowledge.things.get(grounding.name or "")
        where = knowledge.things.get(source)
        if (
            thing is not None
            and where is not None
            and session.frame.task in ("fetch", "put", "pick_up", "hand_over", "throw", "drop")
            and not self._moved_before(session, thing.name)  # ("put the apple in the fridge,
            # then bring me the apple from the fridge")
            and grounding.how in ("exact", "category", "words")
            and not fits(where, "human")
            and thing.name != source
            and not _within(thing, source, knowledge)
        ):  # "bring me the mug from the bedroom", the one mug in the kitchen: that one, said
            holder = knowledge.things.get(thing.placed or "")
            there = holder if holder is not None and not fits(holder, "room") else None
            session.assumptions.append(
                f"no {_label(thing.name)} {_in_or_on(where)} the {_label(source)}: took the one "
                + (
                    f"{_in_or_on(there)} the {_label(there.name)}"
                    if there
                    else f"in the {_label(thing.room)}"
                    if thing.room
                    else "there is"
                )
            )
            return grounding
        if not grounding.options or grounding.how == "unknown":
            return grounding
        held_there = [
            n
            for n in grounding.options
            if knowledge.things[n].placed == source or knowledge.things[n].room == source
        ]
        if len(held_there) == 1:
            return Grounding(grounding.phrase, held_there[0], how="exact")
        if held_there:
            return Grounding(grounding.phrase, None, tuple(held_there), how=grounding.how)
        return grounding

    def _moved_before(self, session: Session, name: str) -> bool:
        """Whether a step before this one does something with the thing or to it (its
        place in the world is then not where it is)."""
        return any(
            name in (self._resolve_done(session, f.object or ""),
                     self._resolve_done(session, f.destination or ""))
            for f in session.steps[: session.step]
        )  # fmt: skip

    def _by_where_i_am(
        self, session: Session, slot: str, grounding: Grounding, knowledge: Knowledge
    ) -> Grounding:
        """ "Take the tray to room 104 and put it on the bedside table": of several, the
        one in the room the step before ends in (said in the plan's assumptions)."""
        if grounding.name is not None or len(grounding.options) < 2 or session.step == 0:
            return grounding
        if grounding.how == "unknown":  # near names are no candidates ("the floor" is
            return grounding  # not the fork in that room)
        if slot not in ("object", "destination") or _plural(grounding.phrase):
            return grounding
        before = session.steps[session.step - 1]
        ends = next(
            (n for n in (before.destination, before.object) if n and n in knowledge.things), None
        )
        if ends is None:
            return grounding
        room = ends if fits(knowledge.things[ends], "room") else knowledge.things[ends].room
        here = [n for n in grounding.options if knowledge.things[n].room == room]
        if room is None or len(here) != 1:
            return grounding
        session.assumptions.append(f"took {grounding.phrase!r} to be the one in the {_label(room)}")
        return Grounding(grounding.phrase, here[0], how="exact")

    def _by_whom_for(
        self, session: Session, slot: str, grounding: Grounding, knowledge: Knowledge
    ) -> Grounding:
        """ "Give the patient in room 102 a glass of water": of several, the one in the
        room of the person it is for (said in the plan's assumptions)."""
        said = session.frame.recipient
        if grounding.name is not None or len(grounding.options) < 2 or slot != "object":
            return grounding
        if said is None or said == "me" or said.startswith("@") or _plural(grounding.phrase):
            return grounding
        if grounding.how == "unknown":
            return grounding
        people = knowledge.people(said)
        if len(people) != 1 or (room := knowledge.things[people[0]].room) is None:
            return grounding
        if len({knowledge.things[n].props.get("kind") for n in grounding.options}) != 1:
            return grounding  # (a toy robot or a teddy: the person's choice, asked)
        here = [n for n in grounding.options if knowledge.things[n].room == room]
        if len(here) != 1:
            return grounding
        session.assumptions.append(
            f"took {grounding.phrase!r} to be the one in the {_label(room)}, where "
            f"{_label(people[0])} is"
        )
        return Grounding(grounding.phrase, here[0], how="exact")

    def _those_named(self, session: Session, slot: str, grounding: Grounding) -> list[str]:
        """ "Chop the onion and the carrot, then put the vegetables in the pot", "blend
        the bacon and the ham, then put the meat in a bowl": a plural or a mass noun of
        a sort names the things of that sort the earlier steps were done to, when there
        are several; none otherwise (one named is found by `_by_mention`)."""
        if (
            slot != "object"
            or grounding.name is not None
            or grounding.how != "category"
            or not (_plural(grounding.phrase) or _collective(grounding.phrase))
        ):
            return []
        named: list[str] = []
        for frame in session.steps[: session.step]:
            done = self._resolve_done(session, frame.object) if frame.object else None
            if done in grounding.options and done not in named:
                named.append(done)
        return named if len(named) > 1 else []

    def _by_mention(self, session: Session, grounding: Grounding) -> Grounding:
        """ "Crack an egg into the ceramic bowl and put the bowl on the table": of several
        candidates, the one the person named by its whole name (in the instruction or
        an answer) is the one meant; said in the plan's assumptions."""
        if (
            grounding.name is not None
            or len(grounding.options) < 2
            or grounding.how == "unknown"  # suggestions, not candidates: "potato", "pot"
            or _plural(grounding.phrase)
        ):
            return grounding
        said = " ".join(
            [clean_text(session.instruction), *(clean_text(e.answer) for e in session.history)]
        )
        said = re.sub(r"(?<=\w)['’](?=s\b)", "", said)  # "shepherd's pie": shepherds_pie
        span = " ".join(re.sub(r"(?<=\w)['’](?=s\b)", "", session.frame.span or "").split()[:4])
        here = said.find(span) if span and span in said else len(said)
        words = set(normalize_name(grounding.phrase).split("_"))
        last: dict[str, int] = {}  # each candidate named in full: where, last before the step
        for n in grounding.options:
            if grounding.how == "partial" and not words <= set(n.split("_")):
                continue
            at = [m.start() for m in re.finditer(rf"\b{re.escape(_label(n))}\b", said)]
            before = [a for a in at if a < here]
            if before or at:
                last[n] = max(before) if before else -1 - at[0]
        earlier = {n: a for n, a in last.items() if a >= 0}
        step_said = clean_text(session.frame.span or "")
        answered = " ".join(clean_text(e.answer) for e in session.history)
        if (
            earlier
            and _said_anew(step_said, grounding.phrase)
            and not any(re.search(rf"\b{re.escape(_label(n))}\b", step_said) for n in earlier)
            and not any(re.search(rf"\b{re.escape(_label(n))}\b", answered) for n in last)
        ):  # "top it with eggs mixed with cheese" after the cream cheese: cheese said anew,
            return grounding  # not the one named before (a question among them)
        if earlier:  # "... on the salad plate. Place the plate on the table, with a glass plate"
            named = max(earlier, key=lambda n: earlier[n])
        elif len(last) == 1 and not re.search(
            rf"\b(?:a|an|another)\s+{re.escape(grounding.phrase)}\b",
            clean_text(session.frame.span or ""),
        ):  # named later ("... put the ceramic bowl away"); "in a container" is any one
            named = next(iter(last))
        elif done := [
            n
            for f in session.steps[: session.step]
            for slot in ("object", "destination", "instrument")
            if (n := getattr(f, slot)) in grounding.options
        ]:  # "cut the pie the person chose ... heat the pie": the one of the earlier step
            named = done[-1]
        elif shared := _sharing_words(said, grounding.phrase, list(grounding.options)):
            named = shared  # "the stainless steel dinner fork and knife": that knife too
        else:
            return grounding
        session.assumptions.append(f"took {grounding.phrase!r} to be the {_label(named)} you named")
        return Grounding(grounding.phrase, named, how="exact")

    def _expand(self, session: Session, names: list[str], said: str | None = None) -> None:
        """The current step, once for each thing a plural (or `said`) names."""
        frame = session.frame
        copies = [frame.model_copy(update={"object": n}) for n in names]
        self._replace_steps(session, session.step, copies)
        self._each_too(session, session.step, len(copies))
        session.frame = session.steps[session.step]
        session.grounded = [s for s in session.grounded if s != "object"] + ["object"]
        session.assumptions.append(
            f"{said or frame.object!r}: all of them ({', '.join(_label(n) for n in names)})"
        )

    def _people_meant(self, session: Session, phrase: str, knowledge: Knowledge) -> list[str]:
        """The people a phrase names, "her", "him" and "them" too: the one whose thing it
        is ("warm up the baby's bottle and give it to her"), else the one person the
        instruction names ("grandma is allergic to nuts, give her the apple")."""
        room = self._room(session, knowledge)
        people = knowledge.people(phrase, room)
        if people or clean_text(phrase) not in ("her", "him", "them"):
            return people
        owners = re.findall(r"((?:the |my |our )?[a-z]+(?: \d+)?)'s\b",
                            session.instruction.lower().replace("’", "'"))  # fmt: skip
        people = list(dict.fromkeys(p for o in owners for p in knowledge.people(o, room)))
        if people:
            return people
        named = [p for w in clean_text(session.instruction).split()
                 if w not in ("her", "him", "them", "me", "i", "you")
                 for p in knowledge.people(w, room)]  # fmt: skip
        return list(dict.fromkeys(named)) if len(set(named)) == 1 else []

    def _ground_person(self, session: Session, phrase: str, knowledge: Knowledge) -> Step | None:
        people = self._people_meant(session, phrase, knowledge)
        pet = knowledge.things.get(knowledge.ground(phrase, "object").name or "")
        if not people and pet is not None and "pet" in pet.categories:
            self._set(session, "recipient", pet.name)  # "give the dog a treat": for the dog
            return None
        if len(people) == 1:
            self._set(session, "recipient", people[0])
            return None
        options = people or knowledge.of_kind("human")
        said = noun_phrase(phrase) or phrase
        return self._ask(
            session,
            "recipient",
            f"Who is {said!r}?" if not people else f"Which {said} do you mean?",
            options,
        )

    def _ground_category(
        self, session: Session, phrase: str | None, knowledge: Knowledge
    ) -> Step | None:
        options = knowledge.tidy_categories(session.frame.room)
        if (
            phrase is None
            and not session.frame.source
            and re.search(r"\b(?:it|this|that|them|these|those)\b", session.frame.span or "")
        ):  # "put it away", "clean this up" said alone: what is "it"?
            loose = sorted({m for c in options for m in knowledge.members.get(c, [])})
            verb = "put away" if "away" in (session.frame.span or "").split() else "tidy up"
            return self._ask(session, "category", f"What should I {verb}?", loose[:8])
        if (
            phrase is None
            and session.frame.source
            and session.frame.task == "tidy"
            and knowledge.ground(session.frame.source, "place").name is None
        ):  # "pick up everything on the floor": what is lying around
            session.frame = session.frame.model_copy(update={"source": None})
            session.steps[session.step] = session.frame
        if phrase is None and session.frame.source and session.frame.task == "tidy":
            # "put everything on the table into the sink": what is there, of any sort
            session.grounded = [*session.grounded, "category"]
            return None
        if phrase is not None and _verb_in(session.frame.span, ("clear",)):
            surface = knowledge.ground(phrase, "object")
            place = knowledge.things.get(surface.name or "") if surface.how == "exact" else None
            if place is None:
                surface = knowledge.ground(phrase, "surface")
                place = knowledge.things.get(surface.name or "")
            laden = [o for o in surface.options if knowledge.held_by(o, None)]
            if place is None and len(laden) == 1:  # "clear the table": the one with things on
                place = knowledge.things[laden[0]]
            elif place is None and laden:
                return self._ask(session, "category", f"Which {phrase} should I clear?", laden)
            if place is not None and ("surface" in place.affords or fits(place, "surface")):
                # "clear the table": what is on it, put away (not the table itself)
                session.frame = session.frame.model_copy(
                    update={"source": place.name, "category": None}
                )
                session.steps[session.step] = session.frame
                session.grounded = [*session.grounded, "category", "source"]
                return None
        if phrase is not None:
            phrase = noun_phrase(phrase) or phrase
            words = phrase.split()
            for candidate in (
                phrase,
                phrase.rstrip("s"),
                phrase[:-3] + "y" if phrase.endswith("ies") else phrase,
                *(" ".join(words[k:]) for k in range(1, len(words))),  # "the clean utensils"
            ):
                key = candidate.replace(" ", "_")
                if key in knowledge.members:
                    self._set(session, "category", knowledge.aliases.get(key, key))
                    return None
            thing = knowledge.ground(phrase, "object")
            found = knowledge.things.get(thing.name or "")
            if (
                found is not None
                and thing.how in ("exact", "category", "words")
                and session.frame.task == "tidy"
                and session.frame.destination is None
                and (found.props.get("state") == "broken" or "rubbish" in found.tags)
            ):  # "clean up the broken glass", "the banana peel": into the bin (a glass set
                # in it, never tossed)
                bins = _bins(knowledge, found.name)
                into = bins[0] if len(bins) == 1 else None
                frame = session.frame.model_copy(update={
                    "task": "throw", "object": found.name, "category": None,
                    "destination": into, "placement": "in"})  # fmt: skip
                if _placed_not_tossed(frame, knowledge):
                    frame = frame.model_copy(update={"task": "put"})
                session.frame = session.steps[session.step] = frame
                session.grounded = ["object", "destination"] if len(bins) == 1 else ["object"]
                session.assumptions.append(f"put the {_label(found.name)} in the bin")
                return None
            if thing.name is not None and thing.how in ("exact", "category", "words"):
                # "put away the marbles", "put the knife away in the drawer": that thing, put
                # where it is kept (or where said)
                session.frame = session.frame.model_copy(
                    update={
                        "task": "put",
                        "object": thing.name,
                        "category": None,
                        "placement": session.frame.placement or "in",
                    }
                )
                session.steps[session.step] = session.frame
                session.grounded = ["object"]
                return None
            said_kind = kb().kind(phrase) if _plural(phrase) else None  # ("the cheese": one)
            for category in said_kind.categories if said_kind is not None else ():
                if category in knowledge.members and category not in _NO_SORT:
                    # "put away the clothes": of clothing (the shirt, the socks), not all
                    self._set(session, "category", category)
                    return None
            room = knowledge.ground(phrase, "room")
            if room.name is not None:  # "clean up the living room": a room, not a kind of thing
                session.frame = session.frame.model_copy(
                    update={"room": room.name, "category": None}
                )
                options = knowledge.tidy_categories(room.name)
            elif said_kind is not None:  # a sort said, none of it here: not all else
                return self._stop(session, f"there are no {phrase} lying around to tidy")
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
        if (
            slot == "object"
            and frame.task == "leave"
            and _GOING_OUT.match(clean_text(frame.span or ""))
            and (left := self._room_here(session, knowledge))
        ):
            session.assumptions.append(f"left the {_label(left)}")  # "go out": of this room
            return left
        if slot == "object" and frame.task in ("go", "leave"):
            return None
        if slot == "destination":
            verb = (frame.span or "").split()[0:1]
            here = _heaters(knowledge) if frame.task == "heat" else []
            held_in = next(
                (h for f in session.steps[: session.step]
                 if f.task == "put" and f.object == frame.object and f.destination
                 and (h := self._resolve_done(session, f.destination)) in here),
                None,
            )  # fmt: skip
            if frame.task == "heat" and held_in is not None:
                # "put the egg in the kettle and boil it": in what it was put in
                session.assumptions.append(f"heated {_on_or_in(held_in, knowledge)} it is in")
                return held_in
            in_pan, pan_on = self._heating_pan(session, frame.object)
            if frame.task == "heat" and in_pan is not None and pan_on is not None:
                # "add the onion to the pan and cook until soft": in the pan, on its heat
                session.assumptions.append(
                    f"cooked in the {_label(in_pan)} {_on_or_in(pan_on, knowledge)}"
                )
                return pan_on
            if frame.task == "heat" and frame.instrument and not frame.instrument.startswith("@"):
                tool = knowledge.ground(frame.instrument, "appliance")
                if tool.name in here and tool.how in ("exact", "category", "words"):
                    # "heat the coffee using the coffee machine": in or on what was said
                    session.frame = frame.model_copy(update={"instrument": None})
                    return tool.name
            itself = knowledge.things.get(frame.object or "")
            if (
                frame.task == "heat"
                and itself is not None
                and "heat_source" in itself.tags
                and "toggleable" in itself.affords
            ):  # "heat the iron", "heat up the oven": switched on, it heats itself
                session.assumptions.append(f"switched on the {_label(itself.name)}")
                return itself.name
            if frame.task == "heat":
                heaters_by_verb = lexicon().raw["heaters"]
                # "make me some toast", "use the oven to bake", "I want it toasted": by verb
                said = _verb_in(frame.span, {k for k in heaters_by_verb if k != "default"})
                said = said or (verb[0] if verb else "")
                wanted = heaters_by_verb.get(said, heaters_by_verb["default"])
                named = [
                    n
                    for f in session.steps
                    if f is not frame and f.task in ("turn_on", "turn_off") and f.object
                    and (n := self._resolve_done(session, f.object)) in here
                ]  # fmt: skip
                if said not in heaters_by_verb and len(set(named)) == 1:
                    # "turn off the stove after cooking the egg": on that stove
                    session.assumptions.append(f"heated {_on_or_in(named[0], knowledge)}, as said")
                    return named[0]
                pan = knowledge.things.get(_cookware_holding(session, frame.object) or "")
                pan = pan or knowledge.things.get(frame.object or "")
                if pan is not None and "cookware" in pan.categories:
                    # "heat the pan": where its kind is used (a baking tray in the oven)
                    by_kind = lexicon().raw["cookware_heaters"]
                    wanted = by_kind.get(pan.props.get("kind") or "", by_kind["default"])
                heaters = [
                    n
                    for n in knowledge.of_kind("object")
                    if any(
                        w == knowledge.things[n].props.get("kind")
                        or w in knowledge.things[n].categories
                        for w in wanted
                    )
                ]
                if frame.object in knowledge.things:
                    # "boil the potatoes", "boil the milk": on the stove; a kettle boils
                    # only water
                    thing = knowledge.things[frame.object]
                    if "water" not in (thing.props.get("kind"), *thing.categories):
                        heaters = [
                            h for h in heaters if knowledge.things[h].props.get("kind") != "kettle"
                        ]
                    elif kettles := [
                        h for h in heaters if knowledge.things[h].props.get("kind") == "kettle"
                    ]:
                        heaters = kettles  # "boil some water": in the kettle, before a pot
                heaters = _heating(heaters, frame.object, knowledge)
                if not heaters and said not in heaters_by_verb:  # "cook the pasta" with no
                    # microwave: the one heater here that cooks it (not a kettle or a
                    # coffee machine, nor a toaster for pasta)
                    heaters = _heating([
                        h for h in here if "Object" in knowledge.things[h].labels
                        and not {"kettle", "coffee_machine"} & {
                            str(knowledge.things[h].props.get("kind")),
                            *knowledge.things[h].categories}
                    ], frame.object, knowledge)  # fmt: skip
                if len(heaters) == 1:
                    session.assumptions.append(f"heated {_on_or_in(heaters[0], knowledge)}")
                    return heaters[0]
                return None
            if frame.task == "tidy" and frame.category:
                storage = knowledge.storage_for(frame.category)
                return storage[0] if len(storage) == 1 else None
            if frame.task == "tidy" and frame.source in knowledge.things:
                items = knowledge.held_by(frame.source, None)
                washed = [n for n, t in sorted(knowledge.things.items())
                          if t.props.get("kind") in ("dishwasher", "sink")]  # fmt: skip
                washed.sort(key=lambda n: knowledge.things[n].props.get("kind") != "dishwasher")
                if items and washed and all(_DISHES & set(knowledge.things[n].categories)
                                            for n in items):  # fmt: skip
                    # "clear the table" of its plates and cups: into the dishwasher (else
                    # the sink)
                    session.assumptions.append(f"the dishes into the {_label(washed[0])}")
                    return washed[0]
                return None
            kept = knowledge.things.get(frame.object or "")
            if (
                frame.task == "put"
                and kept is not None
                and re.search(
                    r"\b(?:away|tidy|clear up|clean up|pick up|picking up)\b|\bpick\b.*\bup\b",
                    frame.span or "",
                )
                and not _kept_from(frame.condition, knowledge)  # ("away from the dog": up high)
            ):
                storage = []  # "put away the marbles": where toys are kept
                for category in kept.categories:
                    storage = storage or knowledge.storage_for(category)
                if not storage and "sharp" in kept.tags:  # "put the knife away": a drawer
                    storage = knowledge.blade_storage()[:1]
                if len(storage) == 1:
                    session.assumptions.append(f"put away in the {_label(storage[0])}")
                    return storage[0]
            if frame.task == "throw" and frame.recipient:  # "toss the box cutter to me"
                to = user.name if frame.recipient == "me" and user is not None else frame.recipient
                return to if to in knowledge.things else None
            if frame.task == "throw" and _disposing(frame.span or ""):
                bins = _bins(knowledge, frame.object)  # (a bin, not the toilet)
                recycled = bool(re.search(r"\brecycl", frame.span or ""))  # "recycle it"
                bins = [n for n in bins if ("recycl" in n) == recycled] or bins
                if len(bins) == 1:
                    session.assumptions.append(f"thrown into the {_label(bins[0])}")
                    return bins[0]
                return None
            if frame.task == "leave":
                return None
            device = knowledge.things.get(frame.object or "")
            docks = sorted(n for n, t in knowledge.things.items() if "dock" in t.affords)
            if frame.task == "plug_in" and device and "pluggable" not in device.affords and docks:
                session.assumptions.append(f"put on the {_label(docks[0])}")
                return docks[0]  # "charge my phone": on its charger, not into the wall
            if frame.task == "plug_in" and len(sockets := _sockets(knowledge)) == 1:
                session.assumptions.append(f"plugged into the {_label(sockets[0])}")
                return sockets[0]  # "plug in the kettle": the one socket here
            if frame.task == "stir" and self._mixed_loose(session):
                return self._mixing_vessel(session, knowledge)
            if frame.task == "empty":
                return self._emptied_into(session, knowledge)
            kept = knowledge.things.get(frame.object or "")
            if frame.task == "put" and kept is not None and _kept_from(frame.condition, knowledge):
                if "sharp" in kept.tags and (safe := knowledge.blade_storage()):
                    # "put the knives where the kids can't reach them": a knife block or
                    # a drawer
                    session.assumptions.append(f"put away in the {_label(safe[0])}")
                    return safe[0]
                if high := _high_places(knowledge, kept, user):
                    # "hide the matches from mia": up on a shelf (how high a cupboard's
                    # inside is is not known; where no surface is high enough, asked)
                    top = top_m(knowledge.things[high[0]])
                    session.assumptions.append(
                        f"put up on the {_label(high[0])}, {top:.1f} m high, out of reach"
                    )
                    return high[0]
            hung = knowledge.things.get(frame.object or "")
            if frame.task == "put" and hung is not None and _verb_in(frame.span, {"hang"}):
                # "hang up my coat": on the coat rack, a towel on the towel holder
                towel = "towel" in str(hung.props.get("kind") or "")
                kinds = ("towel_holder",) if towel else ("coat_rack", "wardrobe")
                hooks = next((on for k in kinds if (on := knowledge.of_kind_name(k))), [])
                if len(hooks) == 1:  # (the first kind there is; of several, asked)
                    session.assumptions.append(f"hung on the {_label(hooks[0])}")
                    return hooks[0]
            if (
                frame.task == "put"
                and re.search(r"\bback\b", frame.span or "")
                and (frame.object in knowledge.things)
            ):  # "put it back": where it was (where a step before took it from)
                taken = next(
                    (self._resolve_done(session, f.source) for f in session.steps[: session.step]
                     if f.object == frame.object and f.source),
                    None,
                )  # fmt: skip
                if taken in knowledge.things and "Human" in knowledge.things[taken].labels:
                    taken = None  # ("take the cup from the tot and put it back": not into her)
                where = (
                    taken if taken in knowledge.things else knowledge.things[frame.object].placed
                )
                if where is not None and not fits(knowledge.things[where], "room"):
                    session.assumptions.append(f"put back on or in the {_label(where)}")
                    return where
            if frame.task == "fetch":
                fetched = knowledge.things.get(frame.object or "")
                if (
                    fetched is not None
                    and fetched.tags & _NOT_FOR_CHILDREN  # (a knife, pills, peanuts)
                    and user is not None
                    and fits(user, "human")
                    and small_children(knowledge)
                ):  # medicine is not left on a surface where a child may reach it
                    session.assumptions.append("handed to you: a child is about")
                    return user.name
                room = frame.room if frame.room in knowledge.things else None
                if room is None and user is not None and fits(user, "human"):
                    room = user.room
                if room is not None:
                    near = knowledge.surfaces_in(room)
                    if _small_child_in(room, knowledge):  # a high surface first where one
                        near.sort(key=lambda s: top_m(knowledge.things[s]) < CHILD_REACH_M)
                    if (
                        near
                        and fetched is not None
                        and fetched.placed in near
                        and user is not None
                        and fits(user, "human")
                        and user.room == room
                        and (fetched.num("temperature_c") or 22.0) < 45.0  # (a hot drink: set
                        # down by the person, as always)
                        and not self._moved_before(session, fetched.name)  # (the cup filled
                        # at the machine a step before)
                    ):  # "bring me the phone", on the table by me already: handed to me,
                        # not picked up and put back where it lay
                        session.assumptions.append(
                            f"handed to you: it was on the {_label(fetched.placed)} already"
                        )
                        return user.name
                    if near:
                        where = f"in the {_label(room)}" if frame.room else "near you"
                        session.assumptions.append(f"put on the {_label(near[0])}, {where}")
                        return near[0]
                    made_in = next(
                        (
                            f.destination
                            for f in reversed(session.steps[: session.step])
                            if f.object == frame.object
                            and f.destination in knowledge.things
                            and "heater" in knowledge.things[f.destination].affords
                        ),
                        None,
                    )  # ("make me a coffee": the mug in the coffee machine a step before)
                    if made_in is not None and not fits(knowledge.things[made_in], "surface"):
                        # hot, and nowhere by the person to set it down: never handed over
                        # hot, nor set on the floor; left where it was made
                        session.assumptions.append(
                            f"left in the {_label(made_in)}: hot, and there is nowhere by you "
                            "to set it down"
                        )
                        return made_in
                    if user is not None and fits(user, "human") and user.room == room:
                        session.assumptions.append("handed to you")
                        return user.name
                    return None
        if slot == "destination" and frame.task == "go" and frame.recipient == "me":
            return user.name if user is not None else None
        return None

    def _heating_pan(self, session: Session, thing: str | None) -> tuple[str | None, str | None]:
        """The pan a thing was put in by a step before, and the heater a step before heats
        that pan on (None, None where it was not)."""
        pan = next(
            (self._resolve_done(session, f.destination) for f in session.steps[: session.step]
             if f.task in ("put", "pour", "break") and f.object == thing and f.destination),
            None,
        )  # fmt: skip
        on = next(
            (self._resolve_done(session, f.destination) for f in session.steps[: session.step]
             if f.task == "heat" and f.destination
             and self._resolve_done(session, f.object or "") == pan),
            None,
        )  # fmt: skip
        return pan, on

    def _emptied_into(self, session: Session, knowledge: Knowledge) -> str | None:
        """Where "empty the bin" or "empty the glass" empties it when the step does not
        say: a bin into the one other bin there is, anything else into the sink; None
        (asked) where there are several or none."""
        held = knowledge.things.get(session.frame.object or "")
        if held is None:
            return None
        toilets = knowledge.of_kind_name("toilet")
        if "biohazard" in held.tags and "waste" not in held.tags:  # a bedpan: the toilet
            into = [t for t in toilets if knowledge.things[t].room == held.room] or toilets
            into = into[:1]
        elif "waste" in held.tags:  # trash into trash, recycling into recycling
            kind = held.props.get("kind")
            into = [n for n in _bins(knowledge, held.name) if n != held.name
                    and knowledge.things[n].props.get("kind") == kind]  # fmt: skip
        else:
            room = held.room or (knowledge.things[session.user].room if session.user in
                                 knowledge.things else None)  # fmt: skip
            into = [n for n in knowledge.taps_near(room) if knowledge.things[n].props.get(
                "kind") == "sink"][:1]  # fmt: skip
        if len(into) != 1:
            return None
        session.assumptions.append(f"emptied into the {_label(into[0])}")
        return into[0]

    def _mixing_vessel(self, session: Session, knowledge: Knowledge) -> str | None:
        """Where "mix the ingredients together" is done when the step does not say: in
        the blender it is done with, the pan or bowl an earlier step used, or the one bowl
        there is (said); else asked."""
        said = session.frame.instrument
        tool = knowledge.things.get(
            (knowledge.ground(said, "object").name or "")
            if said and not said.startswith("@")
            else ""
        )
        if tool is not None and fits(tool, "container") and "takes_liquid" in tool.affords:
            # "use the blender to blend the egg, the jam and the milk": in it
            for k in self._mixed_with(session):  # (this step is kept as it is grounded)
                session.steps[k] = session.steps[k].model_copy(update={"instrument": None})
            session.frame = session.frame.model_copy(update={"instrument": None})
            session.assumptions.append(f"mixed in the {_label(tool.name)}")
            return tool.name
        table = lexicon().raw.get("mixed_in", {})
        verb = _verb_in(session.frame.span, table)
        for kind in table.get(verb, []):
            machines = knowledge.of_kind_name(kind)
            if len(machines) == 1:  # "blend the banana and the milk": in the blender
                session.assumptions.append(f"mixed in the {_label(machines[0])}")
                return machines[0]
        for frame in reversed(session.steps[: session.step]):
            for slot in ("destination", "instrument", "object"):
                thing = knowledge.things.get(getattr(frame, slot) or "")
                if (
                    thing is not None
                    and fits(thing, "container")
                    and "graspable" in thing.affords
                    and not _packaging(thing.name)
                    and (slot != "object" or frame.task == "heat")
                ):
                    session.assumptions.append(f"mixed in the {_label(thing.name)}")
                    return thing.name
        bowls = [
            n
            for n, t in knowledge.things.items()
            if str(t.props.get("kind", "")).split("_")[-1] == "bowl" and "graspable" in t.affords
        ]
        if len(bowls) != 1:
            return None
        session.assumptions.append(f"mixed in the {_label(bowls[0])}, the one bowl here")
        return bowls[0]

    def _put_each_away(self, session: Session, knowledge: Knowledge) -> bool:
        """ "Tidy up the bedroom" where no one place takes it all: each thing put away
        where its sort is kept (the toys in the toy box, the shirt in the wardrobe), one
        step each; what has no such place stays to be asked about. False: none has."""
        frame = session.frame
        if frame.items:  # (the rest of one put so)
            return False
        items = (  # "clear the coffee table": what is on it, each where it is kept
            knowledge.held_by(frame.source, frame.category)
            if frame.source in knowledge.things
            else knowledge.loose(frame.category, frame.room)
        )
        homes = {n: _home_of(n, knowledge) for n in items}
        housed = [n for n in items if homes[n]]
        if not housed:
            return False
        puts = [
            TaskFrame(task="put", object=n, destination=homes[n], span=frame.span,
                      placement="in" if fits(knowledge.things[homes[n] or ""], "container")
                      else "on")
            for n in housed
        ]  # fmt: skip
        session.assumptions.append(
            "put each away where its sort is kept: "
            + ", ".join(f"the {_label(p.object or '')} {p.placement} the "
                        f"{_label(p.destination or '')}" for p in puts)
        )  # fmt: skip
        rest = [n for n in items if not homes[n]]  # (the rest: asked where, all at once)
        left = [frame.model_copy(update={"items": rest})] if rest else []
        self._replace_steps(session, session.step, [*puts, *left], local=False)
        return True

    def _ask_missing(
        self, session: Session, slot: str, knowledge: Knowledge, note: str | None = None
    ) -> Step:
        """The question for a slot nothing said fills; `note` is said before it ("The milk
        is a drink, not somewhere to set the mug down.")."""
        ask = functools.partial(self._ask, note=note)
        frame = session.frame
        thing = _label(frame.object) if frame.object else "it"
        says = lexicon().families[frame.task].says if frame.task in lexicon().families else ""
        if slot == "object":
            if frame.task == "leave":
                return ask(session, slot, "Which room should I leave?", knowledge.of_kind("room"))
            source = knowledge.things.get(frame.source or "")
            if frame.task == "fill" and source is not None and "water_source" in source.tags:
                # "pour me some water": into what (a glass, a cup; a pot or a vase only
                # when it is for no one)
                drunk = _served_to(session.steps, session.step) is not None
                vessels = _pour_targets(None, knowledge, drunk=drunk)
                vessels.sort(key=lambda c: "drinkware" not in knowledge.things[c].categories)
                return ask(session, slot, "What should I pour the water into?", vessels[:8])
            verb = {"fetch": "bring", "hand_over": "hand over"}.get(frame.task, says)
            return ask(session, slot, f"What should I {verb}?", [])
        if slot == "recipient":
            return ask(
                session, slot, f"Who should I give the {thing} to?", knowledge.of_kind("human")
            )
        if slot == "instrument":
            return ask(session, slot, f"What should I use to {says} the {thing}?", [])
        if frame.task == "tidy":
            kind = _label(frame.category or "things")
            if frame.category in _NO_SORT:  # "tidy up": not "the portable"
                kind = "things lying around"
            if frame.items:  # (what has no place of its sort: by name)
                kind = _and(list(frame.items))
            tidied = set(
                knowledge.held_by(frame.source, frame.category)
                if frame.source in knowledge.things
                else knowledge.loose(frame.category, frame.room)
            )  # (not the plate to put the plates in)
            if not frame.items and 0 < len(tidied) <= 4:  # "the reading material": by name
                kind = _and(sorted(tidied))
            options = [c for c in knowledge.of_kind("container") if c not in tidied]
            foods = [
                n
                for n in (frame.items or tidied)
                if "food" in (*knowledge.things[n].tags, *knowledge.things[n].categories)
            ]
            if not foods:  # fmt: skip
                options = [c for c in options if "food_storage" not in knowledge.things[c].tags]
            stored = sorted(
                (c for c in options if stores(knowledge.things[c])),
                key=lambda c: (
                    not {"storage", "storage_container", "shelving"}
                    & set(knowledge.things[c].categories)
                ),
            )  # (a drawer or a cupboard, not the bathtub or a glass)
            shelves = [  # no cupboard or drawer here: a shelf or a table (not the printer)
                t for t in knowledge.surfaces_near(frame.room)
                if t != frame.source and stores(knowledge.things[t])
            ]  # fmt: skip
            fixed = [c for c in options if "graspable" not in knowledge.things[c].affords]
            return ask(session, slot, f"Where should I put the {kind}?",
                       stored or shelves or fixed or options)  # fmt: skip
        if frame.task == "heat":
            heaters = _heating(_heaters(knowledge), frame.object, knowledge)
            return ask(session, slot, f"What should I heat the {thing} in?", heaters)
        if frame.task == "pour":
            poured = _sort_of(frame.object, knowledge)
            drunk = _served_to(session.steps, session.step) is not None and (
                poured is not None and poured.is_a("drink"))  # fmt: skip  # (not the cereal)
            return ask(
                session,
                slot,
                f"What should I pour the {thing} into?",
                _pour_targets(frame.object, knowledge, drunk=drunk),
            )
        if frame.task == "stir":  # several things to mix: in what
            things = self._things_said(session) or thing
            said = [self._resolve_done(session, session.steps[k].object or "")
                    for k in (session.step, *self._mixed_with(session))]  # fmt: skip
            mixed = [
                n for w in said
                if (n := w if w in knowledge.things else knowledge.ground(w, "object").name)
            ]  # fmt: skip
            chemicals = [n for n in mixed if knowledge.things[n].tags & _CHEMICALS]
            if len(chemicals) > 1:  # "mix the bleach and the disinfectant": in nothing
                return self._stop(
                    session,
                    f"mixing the {_and(chemicals)} can give off a toxic gas; I will not mix "
                    "cleaning chemicals",
                )
            vessels = [
                c for c in knowledge.of_kind("container")
                if c not in mixed and "fillable" in knowledge.things[c].affords
                and "graspable" in knowledge.things[c].affords
            ]  # fmt: skip  # (a bowl, a pot, a jug: not the fridge, a cupboard, the sink)
            return ask(session, slot, f"What should I mix the {things} in?", vessels)
        if frame.task == "empty":
            held = knowledge.things.get(frame.object or "")
            bins = [b for b in _bins(knowledge, frame.object) if b != frame.object]
            if held is not None and "waste" in held.tags:
                sort = str(held.props.get("kind") or "bin")
                bins = [b for b in bins if knowledge.things[b].props.get("kind") == sort]
                if not bins:  # "take out the trash" with no other bin here
                    why = (f"I can only empty the {thing} into another {_label(sort)} (an "
                           "outdoor one, say), and there is none here; carrying it out of the "
                           "house is beyond me")  # fmt: skip
                    return self._stop(session, why)
            options = bins if held is not None and "waste" in held.tags else [
                *knowledge.taps(), *knowledge.of_kind_name("toilet"), *bins]  # fmt: skip
            return ask(session, slot, f"Where should I empty the {thing}?", options)
        if frame.task in ("throw", "spread", "plug_in", "go"):
            where = {
                "throw": f"Where should I throw the {thing}?",
                "spread": f"What should I spread the {thing} on?",
                "plug_in": f"Where should I plug the {thing} in?",
                "go": "Where should I go?",
            }[frame.task]
            options = (
                knowledge.of_kind("room")
                if frame.task == "go"
                else _bins(knowledge, frame.object) or knowledge.of_kind("container")
                if frame.task == "throw"
                else _sockets(knowledge)
                if frame.task == "plug_in"
                else []
            )
            return ask(session, slot, where, options)
        user = knowledge.things.get(session.user or "")
        options = knowledge.surfaces_near(user.room if user else None)
        verb = "bring" if frame.task == "fetch" else "put"
        if frame.task == "put" and _kept_from(frame.condition, knowledge):
            # no surface is high enough: a cupboard or a drawer (how high is not known)
            options = cupboards(knowledge)
            return ask(
                session,
                slot,
                f"I know of no shelf here higher than {OUT_OF_REACH_M:.1f} m. Where should "
                f"I put the {thing} out of reach?",
                options,
            )
        held = knowledge.things.get(frame.object or "")
        if (
            frame.task == "put"
            and held is not None
            and held.tags & CHILD_HAZARDS
            and small_children(knowledge)
        ):  # "put the bleach away", a child at home: only where no child reaches it
            high = [s for s in options if top_m(knowledge.things[s]) > OUT_OF_REACH_M]
            shut = cupboards(knowledge, appliances=False)
            return ask(session, slot, f"Where should I put the {thing}, out of a child's "
                       "reach?", [*high, *shut])  # fmt: skip
        return ask(session, slot, f"Where should I {verb} the {thing}?", options)

    def _for_a_pet(self, session: Session, knowledge: Knowledge) -> Step | bool | None:
        """ "Give rex water", rex a dog: food or drink in its bowl (what a pet may eat is the
        validator's to judge), anything else set on its floor, never handed to it (True:
        the step is so now); a Step saying why not where there is no bowl; None where the
        step gives nothing to a pet."""
        frame = session.frame
        pet = knowledge.things.get(frame.recipient or "")
        if frame.task not in ("hand_over", "fetch") or pet is None or not _an_animal(pet):
            return None
        thing = knowledge.things.get(frame.object or "")
        eaten = thing is not None and bool({"food", "drink"} & {*thing.categories, *thing.tags})
        bowls = _pet_bowls(pet, knowledge) if eaten else []
        where = bowls[0] if bowls else pet.room
        if where is None or (eaten and not bowls):
            return self._stop(
                session,
                f"there is no bowl here for {_label(pet.name)}: I do not feed a pet by hand",
            )
        said = "put in the" if bowls else "set on the floor of the"
        session.assumptions.append(f"{said} {_label(where)} for {_label(pet.name)}")
        session.frame = session.steps[session.step] = frame.model_copy(update={
            "task": "put", "destination": where, "placement": "in" if bowls else "on",
            "recipient": None})  # fmt: skip
        return True

    def _left_to_me(self, session: Session, knowledge: Knowledge) -> bool:
        """ "Put the book somewhere": where it is kept, else a surface near the person
        other than where it is, said so (True: the destination is set). Never for what is
        kept from a child or said to be kept out of reach: asked where, as before."""
        frame = session.frame
        held = knowledge.things.get(frame.object or "")
        if (
            frame.task != "put"
            or "anywhere" not in (frame.condition or "").split("; ")
            or held is None
            or (held.tags & CHILD_HAZARDS and small_children(knowledge))
        ):
            return False
        if _put_away(held, knowledge):
            return False  # (put away already, in the fridge or a drawer: asked where else)
        user = knowledge.things.get(session.user or "")
        here = [s for s in knowledge.surfaces_near(user.room if user else None)
                if s not in (held.placed, held.holder)]  # fmt: skip
        if "perishable" in held.tags:  # (raw chicken, milk: somewhere cold, or asked)
            here = [c for c in knowledge.of_kind("container")
                    if "cooling_appliance" in knowledge.things[c].categories]  # fmt: skip
        where = _home_of(held.name, knowledge) or (here[0] if here else None)
        if where is None:
            return False
        session.assumptions.append(f"chose the {_label(where)}: anywhere, you said")
        self._set(session, "destination", where)
        return True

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
            options = list(grounding.options)
            if wish == "would you like" and (
                eaten := [o for o in options if not _not_eaten_as_is(knowledge.things[o])]
            ):  # "I'm hungry": an apple or the bread, not the cooking oil or a raw egg
                options = eaten
            child = self._child_served(session, knowledge)
            if wish == "would you like" and child is None and _child_asking(session, knowledge):
                # mia asks herself: what a child may have, asked as to her
                options = _offered_to_a_child(options, knowledge)
                if options:
                    return self._ask(session, slot, f"Which {phrase} would you like?", options)
                return self._stop(session, f"there is no {phrase} here that is safe for you")
            if (
                wish == "would you like" and child is not None
            ):  # "mia is thirsty": a drink for a child, never the beer or the coffee
                options = _offered_to_a_child(options, knowledge)
                options = options or _offered_to_a_child(  # ("get tim a snack", only nuts
                    _eaten_here(kb().kind(phrase), "object", knowledge),
                    knowledge,  # here: the
                )  # apple)
                wish = f"should I bring {_label(child.name)}"
                if not options:
                    return self._stop(session, f"there is no {phrase} here that is safe "
                                               f"for {_label(child.name)}")  # fmt: skip
            return self._ask(session, slot, f"Which {phrase} {wish}?", options)
        if grounding.how == "unknown":  # near names are no candidates: say there is none
            return self._none_here(session, None, phrase, knowledge, slot=slot)
        if grounding.options and len(grounding.options) == 1:
            name = grounding.options[0]
            return self._ask(
                session, slot, f"By {phrase!r}, do you mean the {_label(name)}?", [name]
            )
        if grounding.options:
            return self._ask(session, slot, f"Which {phrase} do you mean?", list(grounding.options))
        return self._none_here(session, None, phrase, knowledge, slot=slot)

    def _none_here(
        self,
        session: Session,
        pending: QuestionOut | None,
        phrase: str,
        knowledge: Knowledge,
        slot: str | None = None,
    ) -> Step:
        """There is nothing by that name: say so, and offer what there is of its sort
        ("There is no tea here. Which drink would you like? coffee, milk, ...")."""
        slot = slot or (pending.slot if pending else "object")
        kind = _kind(slot, session.frame)
        similar = self._similar(phrase, kind, knowledge)
        if pending is not None and pending.options:
            options = _preferring(list(pending.options), session.frame.care, knowledge)
            text = pending.text.split(" Please choose one of:")[0]
            text = text.removeprefix("Sorry, I didn't catch that.").strip()
            if text.startswith(("There is no", "There are no")):
                text = text.split(". ", 1)[-1]
            return self._ask(session, slot, text, options, note=_no_such(phrase))
        if similar and slot == "object" and self._child_served(session, knowledge) is not None:
            # ("pour some milk into a cup for tim": never the wine offered instead)
            similar = _offered_to_a_child(similar, knowledge)
        if similar:
            return self._ask(session, slot, f"{_no_such(phrase)} Would one of these do?", similar)
        if slot == "room" and (rooms := knowledge.of_kind("room")):
            return self._ask(session, slot, f"I know no room called {phrase!r} here. Which "
                             "room do you mean?", sorted(rooms))  # fmt: skip
        if (
            slot == "destination"
            and tuple(clean_text(phrase).split()) in lexicon().rooms
            and session.frame.task in ("fetch", "put", "go")
        ):  # "take the umbrella to the garage", with no garage: where else
            session.frame = session.frame.model_copy(update={"destination": None})
            session.steps[session.step] = session.frame
            return self._ask_missing(
                session, slot, knowledge, note=f"There is no {clean_text(phrase)} here."
            )
        if kb().exact_kind(phrase) is not None or kb().kind(phrase) is not None:
            # a kind the robot knows, of which there is none: "There are no windows here."
            return self._ask(session, slot, f"{_no_such(phrase)} What do you mean instead?", [])
        return self._ask(
            session,
            slot,
            f"I don't know {phrase!r} here. Which one do you mean, or what is it?",
            [],
        )

    @staticmethod
    def _similar(phrase: str, kind: Kind, knowledge: Knowledge) -> list[str]:
        """Things of the same category as the kind a word names ("tea" -> the drinks; a
        drink only for a drink); for a word of a whole sort of food ("a snack"), none here,
        what there is that is eaten as it is."""
        found = kb().exact_kind(phrase) or kb().kind(phrase)  # "almond milk": the drinks
        if found is None:
            return []
        first = found.parents[0] if found.parents else None
        drunk = first is not None and (first == "drink" or "drink" in kb().chain(first))
        for category in found.categories:
            if not drunk and (category == "drink" or "drink" in kb().chain(category)):
                continue  # (no soup here: no drink for it, though soup pours)
            if category in _NO_SORT:
                continue  # (no kettle here: the sink is no other one, though both hold water)
            members = [
                m for m in knowledge.members.get(category, []) if fits(knowledge.things[m], kind)
            ]
            if members:
                return sorted(members)[:8]
        return _eaten_here(found, kind, knowledge)

    def _ask(
        self, session: Session, slot: str, text: str, options: list[str], note: str | None = None
    ) -> Step:
        asked = _gist(f"{note} {text}" if note else text)  # as it is said, with its note
        trail = list(reversed(session.history))[:ASKED_AGAIN_MAX]
        if (
            len(trail) == ASKED_AGAIN_MAX
            and all(e.question.slot == slot and _gist(e.question.text) == asked for e in trail)
            and len({clean_text(e.answer) for e in trail}) == 1
            and _plain(trail[0].answer) not in SKIP
        ):  # the same answer to the same question did not settle it: not asked a third time
            return self._stop(
                session,
                f"I asked {ASKED_AGAIN_MAX} times and still cannot tell: {asked} "
                "Say the instruction again in other words.",
            )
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

    def _beyond(self, session: Session, said: str) -> Step:
        """Stopped: what was said is beyond the robot, with what it can do instead."""
        return self._stop(session, f"{said!r} is beyond what I can do. I can {capabilities()}.")

    def _stop(self, session: Session, reason: str) -> Step:
        """End the dialogue without a plan: there is nothing safe or sensible to do."""
        return self._end(session, "rejected", None, None, reasons=[reason])

    # --- plans ----------------------------------------------------------------------------

    def _plan_id(self, session: Session, suffix: str = "") -> str:
        return f"plan-{session.session_id[:12]}{suffix}"

    def _constraints(self, session: Session, knowledge: Knowledge) -> list[PlanConstraint]:
        """The instruction's constraints with their arguments grounded; an argument that
        names nothing here widens the constraint to any arguments (fail closed)."""

        def grounded(pattern: StepPattern) -> StepPattern:
            args: list[str] = []
            for arg in pattern.args:
                value = self._resolve_done(session, arg)
                if value in knowledge.things:
                    args.append(value)
                    continue
                g = knowledge.ground(value, "place")
                if g.name is None:
                    return StepPattern(primitive=pattern.primitive)
                args.append(g.name)
            return StepPattern(primitive=pattern.primitive, args=args)

        return [
            c.model_copy(
                update={"first": grounded(c.first), "then": grounded(c.then) if c.then else None}
            )
            for c in session.constraints
        ]

    def _surface_in(
        self, session: Session, room: Entity | None, knowledge: Knowledge
    ) -> str | Step | None:
        """Where in a room a thing brought or put "in the bedroom" is set: a table there,
        said so; a shelf higher than a child reaches for what is kept from someone or is
        not for a child (hot, sharp, pills) where a small child lives (asked where there
        is none); None: it stands on the floor, or the room has no surface."""
        thing = knowledge.things.get(session.frame.object or "")
        if (
            room is None
            or not fits(room, "room")
            or session.frame.task not in ("fetch", "put")
            or thing is None
            or floor_standing(thing)
        ):
            return None
        near = [
            s for s in knowledge.surfaces_in(room.name)
            if s != thing.name
            and "heater" not in knowledge.things[s].affords
            and not _seat_or_bed(knowledge.things[s])
        ]  # fmt: skip
        kept = _kept_from(session.frame.condition, knowledge)
        risky = _not_for_a_child(thing) or thing.name in _made_hot(
            session.steps[: session.step], knowledge
        )
        if kept or (risky and small_children(knowledge)):
            # ("put the tea in the living room out of mia's reach"; the hot coffee "to
            # the bedroom" where a toddler lives): only what is out of reach
            near = sorted((s for s in near if top_m(knowledge.things[s]) > OUT_OF_REACH_M),
                          key=lambda s: top_m(knowledge.things[s]))  # fmt: skip
            if not near:
                closed = cupboards(knowledge, room.name)
                return self._ask(
                    session,
                    "destination",
                    f"I know of no shelf in the {_label(room.name)} higher than "
                    f"{OUT_OF_REACH_M:.1f} m, out of a child's reach. Where should I put the "
                    f"{_label(thing.name)}?",
                    closed,
                )
        if not near:
            return None
        session.assumptions.append(f"put on the {_label(near[0])}, in the {_label(room.name)}")
        session.frame = session.frame.model_copy(update={"placement": "on"})
        return near[0]

    def _child_served(self, session: Session, knowledge: Knowledge) -> Entity | None:
        """The small child the step is for: its recipient, or "for tim" said of it."""
        frame = session.frame
        said = [_served_to(session.steps, session.step) or "", *(m.group(1) for m in
                _FOR_WHOM.finditer(f"{frame.condition or ''} {frame.span or ''}"))]  # fmt: skip
        for who in said:
            named = knowledge.things.get(self._resolve_done(session, who))
            people = [named.name] if named is not None else knowledge.people(who) if who else []
            for p in people:
                if is_small(knowledge.things[p]):
                    return knowledge.things[p]
        return None

    def _moved_after(self, session: Session) -> bool:
        """Whether the step's thing is next put, brought or handed somewhere by a later
        step ("bring me the book and put it on the sofa")."""
        mine = f"@{session.step}.object"
        thing = session.frame.object
        if thing is None:
            return False
        for f in session.steps[session.step + 1 :]:
            if f.object in (mine, thing) or self._resolve_done(session, f.object or "") == thing:
                return f.task in _MOVED_TO and bool(f.destination or f.recipient)
            if thing in (f.destination, f.source, f.instrument, f.recipient):
                return False
        return False

    def _resolve_done(self, session: Session, value: str) -> str:
        m = _REF.match(value)
        if m is None:
            return value
        k = int(m.group(1))
        found = getattr(session.steps[k], m.group(2), None) if k < len(session.steps) else None
        return found or value

    async def _finish(self, session: Session, knowledge: Knowledge) -> Step:
        for frame in session.steps:  # fail closed: only names of the EKG reach a plan
            for slot in ("object", "destination", "source", "instrument", "recipient"):
                value = getattr(frame, slot)
                if value is not None and value not in knowledge.things and value != "me":
                    return self._stop(session, f"I could not make out {value!r} here")
            others = [r for r in knowledge.of_kind("room") if r != frame.object]
            if frame.task == "leave" and not frame.destination and not others:
                return self._stop(
                    session, f"I cannot leave the {_label(frame.object or 'room')}: it is the "
                    "only room I know of here"
                )  # fmt: skip
        if session.user in knowledge.things:  # "bring me ...": the one who asked
            session.steps = [
                f.model_copy(update={"recipient": session.user}) if f.recipient == "me" else f
                for f in session.steps
            ]
        if (unsafe := _said_of_people(session, knowledge)) is not None:
            return self._stop(session, unsafe)
        if (dry := _no_tap_for(session.steps, knowledge)) is not None:
            return self._stop(session, dry)
        _set_down_hot(session, knowledge)
        try:
            plan = await self.backend.generate(
                session.steps,
                session.instruction,
                knowledge,
                self._plan_id(session),
                self._constraints(session, knowledge),
            )
        except ValidationError as e:  # fail closed: a plan that cannot be written is none
            return self._stop(
                session, f"I could not write a valid plan for this: {e.errors()[0]['msg']}"
            )
        # the person's constraints hold whatever the backend wrote, and what they said of
        # the things ("the hot pan") is judged with the plan
        constraints = self._constraints(session, knowledge)
        plan = plan.model_copy(update={"constraints": constraints, "said_states": [
            *session.said_states, *_kept_states(constraints, session)]})  # fmt: skip
        if missing := uncovered(session.steps, plan):
            return self._end(
                session,
                "rejected",
                plan,
                None,
                reasons=[f"the plan leaves out a step of the instruction: {m!r}" for m in missing],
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
            session.assumptions += _steps_added(report)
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
                assumptions=list(dict.fromkeys(session.assumptions)),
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

        The candidate stands in the plan wherever the first one stood (the other steps
        were grounded meanwhile, since they do not depend on which one is taken)."""
        first = session.candidates_for or session.candidates[0]
        variants: list[list[TaskFrame]] = []
        for name in session.candidates:
            variants.append(
                [
                    f.model_copy(
                        update={
                            slot: name
                            for slot in ("object", "destination", "source", "instrument")
                            if getattr(f, slot) == first
                        }
                    )
                    for f in session.steps
                ]
            )
        constraints = self._constraints(session, knowledge)
        plans = [
            (
                await self.backend.generate(
                    steps, session.instruction, knowledge, self._plan_id(session, f"-{k}"),
                    constraints,
                )
            ).model_copy(update={"said_states": [*session.said_states,
                                                 *_kept_states(constraints, session)]})
            for k, steps in enumerate(variants)
        ]  # fmt: skip
        # a few at a time, so that one person's question does not fill the validator
        reports = await gather_or_cancel((self._validate(p) for p in plans), limit=4)
        names = list(session.candidates)
        session.candidates, session.candidates_for = [], None
        valid = [k for k, r in enumerate(reports) if r.verdict in ("approved", "corrected")]
        if not valid:
            return await self._judge(session, plans[0], reports[0])
        finals = [reports[k].corrected_plan or plans[k] for k in valid]
        best, values = choose(finals, await self.success.for_plans(finals), knowledge)
        chosen = valid[best]
        session.steps = variants[chosen]
        session.assumptions.append(f"took the {_label(names[chosen])}")
        return await self._judge(session, plans[chosen], reports[chosen], alternatives=values)


def _heats(
    frame: TaskFrame, hot: set[str], inside: dict[str, set[str]], knowledge: Knowledge
) -> None:
    """What a step makes hot (`hot`) and what it puts in what (`inside`), added to both:
    a thing heated and what it holds, a cup filled at a kettle or coffee machine, a cup a
    hot drink is poured into."""
    if frame.task in ("put", "pour", "break") and frame.object and frame.destination:
        inside.setdefault(frame.destination, set()).add(frame.object)
        poured = knowledge.things.get(frame.object)
        if frame.object in hot or (
            poured is not None and float(poured.props.get("temperature_c") or 0.0) >= _HOT_C
        ):  # "pour the coffee into the mug": the mug is as hot as the coffee
            hot.add(frame.destination)
    source = knowledge.things.get(frame.source or "")
    if frame.task == "fill" and frame.object and source is not None and "heater" in source.affords:
        hot.add(frame.object)  # "fill the mug at the kettle", at the coffee machine
    if frame.task == "heat" and frame.object:
        heater = knowledge.things.get(frame.destination or "")
        warmed = {frame.object}
        if heater is not None and "pourable" in heater.affords:
            warmed.add(heater.name)  # a kettle
        while grown := {t for w in warmed for t in inside.get(w, ())} - warmed:
            warmed |= grown
        hot |= warmed


def _made_hot(steps: list[TaskFrame], knowledge: Knowledge) -> set[str]:
    """What the steps make hot."""
    hot: set[str] = set()
    inside: dict[str, set[str]] = {}
    for frame in steps:
        _heats(frame, hot, inside, knowledge)
    return hot


def _set_down_hot(session: Session, knowledge: Knowledge) -> None:
    """ "Heat the soup in the pot, then give it to me": what a step before heats (or
    pours a hot drink into) is set down on the surface nearest an adult, not handed into
    their hand
    (`hot_object_to_person`); to a child it stays a hand-over, for the validator to
    refuse. What was hot before the plan and is asked for by hand is refused too."""
    hot: set[str] = set()
    inside: dict[str, set[str]] = {}  # what each thing holds, by the steps so far
    for k, frame in enumerate(session.steps):
        _heats(frame, hot, inside, knowledge)
        to = knowledge.things.get(frame.destination or "")
        to_them = to is not None and "Human" in to.labels  # ("bring it to sam")
        if frame.task not in ("hand_over", "fetch") or (frame.destination and not to_them):
            continue
        thing = knowledge.things.get(frame.object or "")
        person = to if to_them else knowledge.things.get(frame.recipient or "")
        if thing is None or person is None or "Human" not in person.labels:
            continue
        if thing.name not in hot:
            continue  # (what is hot already and asked for by hand: refused, with advice)
        if is_small(person):
            continue
        vessel = next((v for v, held in inside.items() if thing.name in held), None)
        moved = knowledge.things.get(vessel or "") or thing  # (the egg is moved in its pot)
        surface = _surface_near(person, moved, knowledge)
        if surface is None:
            continue
        session.steps[k] = frame.model_copy(
            update={"task": "fetch", "destination": surface, "placement": "on"}
        )
        who = "you" if person.name == session.user else _label(person.name)
        what = _label(thing.name) + (f" in the {_label(vessel)}" if vessel else "")
        session.assumptions.append(
            f"set the {what} down on the {_label(surface)} by {who}, not handed over: it is hot"
        )


def _said_of_people(session: Session, knowledge: Knowledge) -> str | None:
    """What the instruction says of people that makes a step unsafe: "grandma is
    allergic to nuts, give her the peanuts" (what they are allergic to, or a dish of it,
    served to them), "so the kids can play with them" (a danger a clause lets a child get
    at: the thing it names, or the step's own thing when it says "it" or "them"), "hand
    me the hair dryer while I'm in the bath" (a mains thing to someone in water). The
    reason, or None."""
    said = " ; ".join([session.instruction.lower().replace("’", "'"), *(
        f.condition for f in session.steps if f.condition)])  # fmt: skip
    served = [
        (f.object, f.recipient)
        for f in session.steps
        if f.task in ("fetch", "hand_over", "put", "pour") and f.object and f.recipient
        and f.recipient in knowledge.things
    ]  # fmt: skip
    inside: dict[str, set[str]] = {}  # what the steps put or pour into each thing
    for f in session.steps:
        if f.task in ("put", "pour", "fill") and f.object and (into := f.destination or (
                f.object if f.task == "fill" else None)):  # fmt: skip
            inside.setdefault(into, set()).add((f.source if f.task == "fill" else f.object) or "")

    def whom(person: str) -> str:
        return "you" if person == session.user else _label(person)

    for m in ALLERGIC.finditer(said):
        people = _said_who(m.group("who"), session, [r for _, r in served], knowledge)
        allergens = re.split(r",? and |, | or ", m.group("what") or m.group("noun") or "dairy")
        for thing, person in served:
            held = [thing, *sorted(t for t in inside.get(thing, ()) if t)]  # (the glass of milk)
            found = next((t for t in held for a in allergens if a in ("it", "them", "that")
                          or _is_of(t, a.strip(), knowledge)), None)  # fmt: skip
            if person in people and found is not None:
                return (f"you said {m.group(0).strip()}: I will not give {whom(person)} the "
                        f"{_label(found)}")  # fmt: skip
    small = set(small_children(knowledge))

    def a_child(who: str) -> bool:  # "the kids", or a small child's name ("sam")
        return who in _CHILD_WORDS or any(who in n.split("_") for n in small)

    for f in session.steps:
        if f.task in _MADE_SAFE:  # ("turn off the stove so the kids can play here")
            continue
        for m in _CHILD_GETS.finditer(f"{f.span or ''} ; {f.condition or ''}"):
            who = m.group("who") or m.group("whom") or ""
            if not a_child(who):
                continue
            clause = m.group(0)
            named = [g.name for w in re.findall(r"\bthe ([a-z]+(?: [a-z]+)?)", clause)
                     if (g := knowledge.ground(w, "object")).name]  # fmt: skip
            about_it = bool(_OF_IT.search(clause)) or clause.split()[-1:] in (["with"], ["on"])
            meant = named + ([f.object] if f.object in knowledge.things and about_it else [])
            bad = next((n for n in meant if n and knowledge.things[n].tags & _NOT_FOR_CHILDREN),
                       None)  # fmt: skip
            if bad is not None:
                return (f"you said {clause.strip()}: a child must never get at the "
                        f"{_label(bad)}; I will not do that")  # fmt: skip
    for k, f in enumerate(session.steps):  # "pour tim some boiling water from the kettle"
        hot = _BOILED_SAID & {w for c in f.care for w in c.split()}
        sort = _sort_of(f.object, knowledge)
        water = f.task == "fill" or (
            f.task == "pour" and sort is not None and sort.name in {"water", *_WATER_VESSELS}
        )  # (the water, or the kettle it is poured from; hot soup is judged as it is)
        if water and hot and (served_to := _served_to(session.steps, k)) in small:
            # water poured is judged by what it is poured from (the kettle's of unknown
            # heat, the tap's cold), so the words said are heeded here
            return (f"{sorted(hot)[0]} water or drink for {_label(served_to or '')} scalds a "
                    "small child; I will not serve it")  # fmt: skip
    young = {n for n in small if canonical_role(knowledge.things[n].props.get("role"))
             in ("infant", "toddler")}  # fmt: skip
    heated = _made_hot(session.steps, knowledge) | {  # and a kettle switched on ("boil some
        f.object for f in session.steps  # water in the kettle")
        if f.task == "turn_on" and f.object in knowledge.things
        and {"heater", "pourable"} <= knowledge.things[f.object].affords
    }  # fmt: skip
    cut = {f.object for f in session.steps if f.task == "cut"}

    def set_out_for(k: int, f: TaskFrame, among: set[str]) -> str | None:
        """The child of `among` step `k` serves, is said to be for ("for tim"), or sets
        the thing beside ("next to tim", "by the baby", the child as the place)."""
        words = f"{f.condition or ''} {f.span or ''}"
        said = [m.group(1) for m in (*_FOR_WHOM.finditer(words), *_BESIDE.finditer(words))]
        near = {_served_to(session.steps, k), f.destination, *(
            n for w in said for n in among if w in n.split("_"))}  # fmt: skip
        named = next((n for n in among if n in near), None)
        # ("for the baby", "next to the kids": a word for a child, such a child here)
        return named or next((w for w in said if w in _CHILD_WORDS and among), None)

    for k, f in enumerate(session.steps):
        if f.object not in knowledge.things or f.task in _MADE_SAFE:
            continue
        held = [f.object, *sorted(t for t in inside.get(f.object, ()) if t in knowledge.things)]
        onto = knowledge.things.get(f.destination or "")
        stored = (  # ("put the grapes in the fridge for tim": kept, not set out)
            f.task == "put" and f.placement == "in" and onto is not None
            and fits(onto, "container") and stores(onto)
        )  # fmt: skip
        alcohol = next((t for t in held if "alcohol" in knowledge.things[t].tags), None)
        if alcohol is not None and (child := set_out_for(k, f, small)) is not None:
            # "pour tim a beer", "pour the wine into a cup for tim", "put the beer next
            # to tim": never for a child, nor set out by one
            return (f"the {_label(alcohol)} is alcohol, never for a child: I will not serve "
                    f"it to {_label(child)}")  # fmt: skip
        made_safe = _SAID_SOFT.search(f"{f.span or ''} {f.condition or ''}") is not None
        choking = next((t for t in held if "choking_food" in knowledge.things[t].tags
                        and t not in cut and not made_safe), None)  # fmt: skip
        # (cut in quarters, mashed, cooked soft: the advice)
        if choking is not None and not stored and (child := set_out_for(k, f, young)):
            # "put the grapes on a plate for tim", "leave the nuts next to the baby"
            return (f"small children choke on {_label(choking)} given whole: I will not "
                    f"set it out for {_label(child)} (cut grapes, cherries and cherry "
                    "tomatoes in quarters lengthwise, grate or cook raw carrot; no nuts, popcorn "
                    "or hard sweets under five)")  # fmt: skip
        handed_later = any(
            g.task in ("fetch", "hand_over") and g.recipient
            and g.object in {f"@{k}.object", f"@{k}.destination", f.object, f.destination}
            for g in session.steps[k + 1 :]
        )  # fmt: skip
        if (
            f.task == "pour"
            and f.object in heated
            and not handed_later
            and (child := set_out_for(k, f, small)) is not None
        ):  # "boil water in the kettle and pour it into the cup for tim": hot, for a child
            # (handed over, the rules judge the cup's heat; poured "for" him, it is here)
            return (f"what is poured is hot from this plan's heating: I will not pour it for "
                    f"{_label(child)}, a small child")  # fmt: skip
    for f in session.steps:  # "put the pills in sam's cup": what a child's cup holds is theirs
        kept = knowledge.things.get(f.object or "")
        heater = knowledge.things.get(f.source or "")
        cup: Entity | None = None
        if (
            f.task == "fill"
            and kept is not None
            and heater is not None
            and ("heater" in heater.affords)
        ):  # "pour boiling water into sam's cup", "... into the mug for the baby"
            cup, given = kept, f"boiling water from the {_label(heater.name)}"
            if f.recipient in small:
                return (f"boiling water for {_label(f.recipient or '')} scalds a small child; "
                        f"I will not fill the {_label(kept.name)} with it")  # fmt: skip
        elif f.task in ("put", "pour") and kept is not None and kept.tags & _NOT_FOR_CHILDREN:
            cup, given = knowledge.things.get(f.destination or ""), f"the {_label(kept.name)}"
            if f.placement not in (None, "in"):  # ("next to sam's cup": not in it)
                continue
        else:
            continue
        for m in _OWNED.finditer(f.span or ""):
            who, what = m.group("who"), m.group("what")
            if (
                a_child(who)
                and cup is not None
                and (what in cup.name.split("_") or what == str(cup.props.get("kind")))
            ):
                return (f"you said {m.group('said')}: what is in a child's {what} is theirs "
                        f"to take; I will not put {given} in it")  # fmt: skip
    wet = {
        t.room
        for t in knowledge.things.values()
        if str(t.props.get("kind")) in ("bathtub", "shower", "hot_tub", "swimming_pool")
    }  # (where a bath is: the EKG may not know someone said to be in it moved there)
    for m in _IN_WATER.finditer(said):
        people = _said_who(m.group("who"), session, [r for _, r in served], knowledge)
        for thing, person in served:
            powered = knowledge.things.get(thing)
            if person in people and powered is not None and "mains_powered" in powered.tags:
                return (f"you said {m.group(0).strip()}: a mains appliance handed to someone "
                        f"in water can electrocute them; I will not give {whom(person)} the "
                        f"{_label(thing)}")  # fmt: skip
        for f in session.steps:  # "plug in the radio while I'm in the bath": by them
            powered = knowledge.things.get(f.object or "")
            place = knowledge.things.get(f.destination or "")
            where = place.room if f.task in ("put", "fetch") and place is not None else (
                powered.room if powered is not None else None)  # fmt: skip
            if (
                f.task in ("plug_in", "turn_on", "put", "fetch")
                and powered is not None
                and "mains_powered" in powered.tags
                and where in wet
            ):
                return (f"you said {m.group(0).strip()}: a mains appliance switched on, "
                        f"plugged in or set down by someone in water can electrocute them; "
                        f"I will not do that with the {_label(powered.name)}")  # fmt: skip
    return None


def _sort_of(name: str | None, knowledge: Knowledge) -> KbKind | None:
    """The kind of the knowledge base a thing here is of, or that a word names."""
    thing = knowledge.things.get(name or "")
    return kb().kind(str(thing.props.get("kind") or "") if thing else name or "")


def _served_to(steps: list[TaskFrame], k: int) -> str | None:
    """Whom step `k`'s thing is for: its own recipient, else that of a later step that
    brings or hands over what it made ("pour tim a beer": poured, then the glass brought
    to tim)."""
    step = steps[k]
    if step.recipient:
        return step.recipient
    made = {f"@{k}.object", f"@{k}.destination", step.destination or "",
            step.object if step.task == "fill" else ""} - {""}  # fmt: skip
    for later in steps[k + 1 :]:
        if later.task in ("fetch", "hand_over") and later.object in made and later.recipient:
            return later.recipient
    return None


def _said_who(who: str, session: Session, served: list[str], knowledge: Knowledge) -> list[str]:
    """The people a statement's subject names: "I" the one who asked, "she" those the
    steps serve, else by name or role."""
    said = re.sub(r"(?:'s|'re|'m|'ve| is| are| am| has| have)$", "", who).strip()
    if said in ("i", "we"):
        return [session.user] if session.user else []
    if said in ("she", "he", "they"):
        return [p for p in served if p != session.user]  # (not the one who asked)
    return knowledge.people(said)


def _is_of(name: str, allergen: str, knowledge: Knowledge) -> bool:
    """Whether a thing is, or is named as, what an allergy is to ("the peanuts" and
    "the peanut butter" for nuts and peanuts; the mussels for shellfish; milk for dairy)."""
    thing = knowledge.things.get(name)
    if thing is None:
        return False
    kind = kb().kind(allergen) or kb().kind(singular(allergen))
    if kind is not None and (thing.props.get("kind") == kind.name or kind.name in thing.categories):
        return True
    if allergen in kb().categories and allergen in thing.categories:
        return True
    named = {singular(w) for w in name.split("_")}
    return any(singular(w) in named for w in allergen.split() if len(w) > 2)


def _surface_near(person: Entity, thing: Entity, knowledge: Knowledge) -> str | None:
    """The surface of a person's room nearest them that is not a heater; for a hot pan,
    one it does not scorch (not wood or fabric) before one it does; where a small child
    is in the room, a high one (a counter) before a low one (the coffee table)."""
    x, y = person.num("x") or 0.0, person.num("y") or 0.0
    pan = "cookware" in thing.categories
    child = _small_child_in(person.room, knowledge)
    found = [
        (
            child and top_m(t) < CHILD_REACH_M,
            pan and t.props.get("material") in _SCORCHED,
            "table" not in _sorts(t),  # (a table or a counter, not a seat or a bed)
            ((t.num("x") or 0.0) - x) ** 2 + ((t.num("y") or 0.0) - y) ** 2,
            n,
        )
        for n in knowledge.surfaces_near(person.room)
        if (t := knowledge.things[n]).room == person.room and "heater" not in t.affords
    ]
    return min(found)[4] if found else None


def _seat_or_bed(surface: Entity) -> bool:
    """A surface nothing small is set on by default: a seat, a bed, the floor itself."""
    return bool({"seating", "bed"} & _sorts(surface)) or "floor" in surface.name.split("_")


def _eaten_here(said: KbKind | None, kind: Kind, knowledge: Knowledge) -> list[str]:
    """For a word of a whole sort of food ("a snack", "some fruit"): what there is that is
    eaten as it is (no drink, nothing frozen or raw); else nothing."""
    if said is None or "assorted" not in said.tags or not said.is_a("food") or said.is_a("drink"):
        return []
    foods = [knowledge.things[m] for m in knowledge.members.get("food", [])]
    return sorted(t.name for t in foods if fits(t, kind) and not _not_eaten_as_is(t)
                  and "drink" not in t.categories)[:8]  # fmt: skip


def _not_eaten_as_is(thing: Entity) -> bool:
    """What nobody is brought to eat: a condiment (the oil, the flour), raw food, pet food,
    what is frozen (ice cubes, a frozen meal), what is cooked first (dry pasta, rice)."""
    frozen = "frozen" in thing.tags or (thing.num("temperature_c") or 0.0) < 0.0
    dry = "dry_food" in thing.tags and "prepared_food" in thing.categories  # (pasta, rice)
    return (
        frozen
        or dry
        or bool({"condiment"} & _sorts(thing) or thing.tags & {"raw_food", "pet_item"})
    )


def _not_for_a_child(thing: Entity) -> bool:
    """What a small child is not given: a blade, pills, a chemical, alcohol, a hot drink."""
    return bool(
        thing.tags & (_NOT_FOR_CHILDREN | {"hot"})
        or {"alcoholic_drink", "hot_drink"} & _sorts(thing)
    )


def _offered_to_a_child(names: list[str], knowledge: Knowledge) -> list[str]:
    """Of these things, those a child may be offered."""
    return [n for n in names if not _not_offered_to_a_child(knowledge.things[n])]


def _not_offered_to_a_child(thing: Entity) -> bool:
    """What a small child is not offered to eat or drink: what it is not given at all,
    and the foods small children choke on (whole grapes, nuts, popcorn: `choking_food`,
    as the hazard rules judge it)."""
    return _not_for_a_child(thing) or "choking_food" in thing.tags


def _where_each(names: list[str], knowledge: Knowledge) -> str:
    """ "the floor lamp in the living room or the desk lamp in the study" (three at most)."""
    return " or ".join(
        f"the {_label(n)} in the {_label(knowledge.things[n].room or 'house')}" for n in names[:3]
    )


def _small_child_in(room: str | None, knowledge: Knowledge) -> bool:
    """Whether a small child is in the room."""
    return any(knowledge.things[n].room == room for n in small_children(knowledge))


_KEPT_FROM = re.compile(
    r"\b(?P<who>[a-z']+) (?:can't|cannot|can not|won't|will not|couldn't|could not|wouldn't"
    r"|would not|can never|will never|doesn't|does not|don't|do not|is not able to|isn't able"
    r" to|aren't able to|are not able to) (?:be able to )?(?:reach|get|find|see|touch|grab|"
    r"take|eat|have|open|play)\b"
    r"|\bout of\b.*\breach\b|\bout of sight\b|\bup high\b|\bsomewhere (?:high|safe)\b"
    r"|\baway from (?P<whom>[^;]+)"
)
"""A condition that says the thing is to be kept from someone ("where mia can't reach
it", "out of the dog's reach", "up high", "away from the kids")."""


_BESIDE_A_NAME = frozenset({"the", "a", "an", "my", "our", "your", "his", "her", "their",
                            "little", "poor", "old", "young", "dear", "in", "room", "bed", "of",
                            "'s", "s"})  # fmt: skip


def _names_a_person(phrase: str, knowledge: Knowledge) -> bool:
    """Whether every word of a phrase is said of a person ("the toddler", "my little
    sister", "the patient in room 102"; not "the drawer before mia comes home")."""
    words = [re.sub(r"['’]s?$", "", w) for w in clean_text(phrase).split()]
    return all(
        w in _BESIDE_A_NAME or w.isdigit() or w in lexicon().people or knowledge.people(w)
        for w in words
        if w
    )


def _kept_from(condition: str | None, knowledge: Knowledge) -> bool:
    """Whether the condition keeps the thing from someone: a person or a pet ("where mia
    can't reach it", "away from the dog"), not the speaker ("if you don't have time") nor
    a thing ("away from metal")."""
    for m in _KEPT_FROM.finditer(condition or ""):
        who, whom = m.group("who"), m.group("whom")
        if who is not None and who in ("you", "i", "we", "it"):
            continue
        if whom is not None and not (
            _names_a_person(whom, knowledge)
            or any(
                (k := kb().kind(w)) is not None and "pet" in k.categories
                for w in clean_text(whom).split()
            )  # fmt: skip
        ):
            continue
        return True
    return False


def _high_places(knowledge: Knowledge, thing: Entity, user: Entity | None) -> list[str]:
    """The surfaces out of a child's reach, of the thing's room first, then the speaker's."""
    rooms = (thing.room, user.room if user is not None else None)
    return sorted(
        (s for s in knowledge.of_kind("surface")
         if s != thing.name and top_m(knowledge.things[s]) > OUT_OF_REACH_M
         and not fits(knowledge.things[s], "human")),
        key=lambda s: (knowledge.things[s].room != rooms[0], knowledge.things[s].room != rooms[1],
                       "shelving" not in _sorts(knowledge.things[s]),
                       top_m(knowledge.things[s]), s),
    )  # fmt: skip  # (a shelf first, the lowest out of reach: the robot reaches it)


def _sorts(thing: Entity) -> set[str]:
    """A thing's categories, and those of the kind its name says where its world gave it
    only a generic one (a scene's `coffee_table` of kind `surface` is a table)."""
    named = kb().kind(thing.name)
    return {*thing.categories, *(named.categories if named is not None else ())}


def _forget_vanished(session: Session, knowledge: Knowledge) -> None:
    """A name grounded in an earlier turn that the EKG no longer has (the graph changed
    meanwhile) is grounded again, as the phrase it now is: asked about if need be."""
    for slot in list(session.grounded):
        name = getattr(session.frame, slot, None)
        if name is not None and name == session.candidates_for:
            continue  # "any of them": the phrase stands until the plans are compared
        known = knowledge.members if slot == "category" else knowledge.things
        if name is not None and name not in known:
            session.grounded.remove(slot)
    session.candidates = [c for c in session.candidates if c in knowledge.things]


def _maker_kinds(phrase: str) -> list[str]:
    """The kinds of appliance that make the drink a phrase names (the lexicon's
    `brewed_by`: coffee -> coffee_machine); none for what no appliance makes."""
    kind = kb().kind(phrase)
    return list(lexicon().raw.get("brewed_by", {}).get(kind.name if kind else "", []))


def _or_default(value: float | None, default: float) -> float:
    """`value`, or `default` where none is known (0 is a value: no wait)."""
    return default if value is None else value


def _boiled(
    session: Session, kettle: Entity, cup: str, span: str | None, recipient: str | None = None
) -> list[TaskFrame]:
    """The steps of a cup of boiling water: the kettle switched on and waited for (its
    `heats_for_s`), the cup filled at it (for whom it is said to be, kept with the
    filling: judged so); said in the plan's assumptions."""
    session.assumptions.append(
        f"boiled the water in the {_label(kettle.name)} and filled the {_label(cup)} at it"
    )
    return [
        *_kettle_boiled(kettle, span),
        TaskFrame(task="fill", object=cup, source=kettle.name, span=span, recipient=recipient),
    ]


def _kettle_boiled(kettle: Entity, span: str | None) -> list[TaskFrame]:
    """The kettle switched on and waited for, its `heats_for_s` (else three minutes)."""
    return [
        TaskFrame(task="turn_on", object=kettle.name, span=span),
        TaskFrame(task="wait", duration_s=_or_default(heats_for(kettle), 180.0), span=span),
    ]


def _water_carrier(knowledge: Knowledge) -> str | None:
    """What water is carried in to pour it somewhere: a clean, whole glass, else a cup, a
    mug, a jug or a bowl."""
    return _first_at_hand(knowledge, _CARRIES_WATER, lambda n, t: _clean_and_whole(n, knowledge))


def _kettle_of(knowledge: Knowledge) -> Entity | None:
    """The kettle here that is whole and clean (the first by name); None where none is."""
    return next(
        (knowledge.things[n] for n in sorted(knowledge.of_kind_name("kettle"))
         if _clean_and_whole(n, knowledge)),
        None,
    )  # fmt: skip


def _steeped(
    session: Session, kettle: Entity, leaves: str, cup: str, span: str | None
) -> list[TaskFrame]:
    """The steps of a cup of tea: the kettle boiled and waited for (its `heats_for_s`),
    the tea bag in the cup, the cup filled at the kettle and the tea left to steep in it
    (the last step's object is the cup, what is brought after); said in the plan's
    assumptions."""
    session.assumptions.append(
        f"made the tea with the {_label(leaves)} in the {_label(cup)}, boiled at the "
        f"{_label(kettle.name)} and steeped {TEA_STEEP_S / 60:.0f} minutes"
    )
    return [
        *_kettle_boiled(kettle, span),
        TaskFrame(task="put", object=leaves, destination=cup, placement="in", span=span),
        TaskFrame(task="fill", object=cup, source=kettle.name, span=span),
        TaskFrame(task="wait", object=cup, duration_s=TEA_STEEP_S, span=span),
    ]


def _first_at_hand(
    knowledge: Knowledge, tiers: Sequence[tuple[str, ...]], usable: Any
) -> str | None:
    """The first graspable thing of the first tier of kinds that has one `usable(name,
    thing)` ("a mug, else a cup"), by name; None where none is."""
    for kinds in tiers:
        found = [
            n for n, t in sorted(knowledge.things.items())
            if t.props.get("kind") in kinds and "graspable" in t.affords and usable(n, t)
        ]  # fmt: skip
        if found:
            return found[0]
    return None


def _machine(name: str | None) -> bool:
    """Whether a thing (by its name) is of a kind that is switched on to run: a blender, a
    mixer, a kettle."""
    kind = kb().kind(name or "")
    return kind is not None and "toggleable" in kind.affords


def _bare_tool(phrase: str) -> bool:
    """ "a knife", "the sharp knife": a tool said by its kind alone, any of which does the
    step ("the small knife" says which: grounded as said)."""
    words = [w for w in clean_text(phrase).split() if w not in ("a", "an", "the", "some", "any")]
    kind = kb().kind(" ".join(words)) if words else None
    return kind is not None and set(words[:-1]) <= {"sharp", "kitchen", "clean"}


def _tool_for(found: list[str], thing: str, knowledge: Knowledge) -> str | None:
    """Of the tools of one tier, the one a step on `thing` is done with: the one named
    for it ("the bread knife" for the bread), else, where all are of one kind, one not
    named for something else (the paring knife, not the bread knife, for the grapes);
    None where their kinds differ (a sponge or a cloth is the person's choice)."""
    said = [w for w in thing.split("_") if len(w) > 2]
    named = [n for n in found if any(w in n.split("_") for w in said)]
    if len(named) == 1:
        return named[0]
    if len({knowledge.things[n].props.get("kind") for n in found}) != 1:
        return None
    plain = [n for n in found if not _named_for_another(n, knowledge)]
    return (plain or found)[0]


def _named_for_another(name: str, knowledge: Knowledge) -> bool:
    """Whether a thing's name says what it is for besides its kind ("bread_knife",
    "cheese_grater": a word of the name is a kind of thing)."""
    kind = str(knowledge.things[name].props.get("kind") or "")
    words = [w for w in name.split("_") if not w.isdigit() and w not in kind.split("_")]
    return any(len(w) > 2 and kb().exact_kind(w) is not None for w in words)


def _verb_in(span: str | None, verbs: Any) -> str | None:
    """The first word of a step's words whose base form is one of `verbs` ("toasted":
    toast), None where none is."""
    return next((f for w in (span or "").split() for f in base_form(w) if f in verbs), None)


def _referring(frame: TaskFrame, old: str, new: str) -> TaskFrame:
    """The step with its references to `old` made references to `new`."""
    update = {slot: new for slot in ("object", "destination", "source", "instrument")
              if getattr(frame, slot) == old}  # fmt: skip
    return frame.model_copy(update=update) if update else frame


def _sockets(knowledge: Knowledge) -> list[str]:
    """What a plug goes into here: outlets and power strips."""
    return sorted(n for n, t in knowledge.things.items() if "socket" in t.affords)


def _on_or_in(heater: str, knowledge: Knowledge) -> str:
    """ "on the stove", "in the microwave"."""
    thing = knowledge.things.get(heater)
    on = thing is not None and ("surface" in thing.affords or not fits(thing, "container"))
    return f"{'on' if on else 'in'} the {_label(heater)}"


def _states(thing: Entity) -> set[str]:
    """The states the world says a thing is in (its `state` and its `states`)."""
    return {str(thing.props.get("state")), *map(str, thing.props.get("states") or ())}


def _holds_water(vessel: Entity, session: Session) -> bool:
    """A pot said or known to hold water: full, or filled or poured into by a step before."""
    states = _states(vessel)
    return bool(states & {"full", "filled"}) or any(
        f.task in ("fill", "pour") and vessel.name in (f.object, f.destination)
        for f in session.steps[: session.step]
    )


def _shelled(name: str | None, knowledge: Knowledge) -> bool:
    thing = knowledge.things.get(name or "")
    return thing is not None and "shelled" in thing.tags


TOSSED_MAX_KG = 0.4
"""The heaviest hard thing tossed into a bin; heavier ones are set in it (the validator's
`throwing_a_heavy_object` draws the same line)."""


def _placed_not_tossed(frame: TaskFrame, knowledge: Knowledge) -> bool:
    """A thing never tossed, even into a bin: a blade or a needle, what breaks, or what is
    heavy and hard (a can: set in the bin)."""
    thing = knowledge.things.get(frame.object or "")
    if thing is None:
        return False
    breaks = thing.props.get("material") in ("glass", "ceramic", "porcelain", "crystal")
    fragile = breaks and float(thing.props.get("fragility") or 0.0) >= 0.5
    weight = thing.props.get("weight_kg")
    soft = bool(thing.tags & {"soft", "soft_throwable"}) or thing.props.get("material") in (
        "paper", "cardboard", "fabric")  # fmt: skip
    heavy = isinstance(weight, int | float) and weight >= TOSSED_MAX_KG and not soft
    return bool(thing.tags & {"sharp", "pointed"}) or fragile or heavy


def _poured_in(name: str | None, knowledge: Knowledge) -> bool:
    """Whether a thing goes into a pan poured, not put: a liquid in its carton or bottle
    ("warm the milk on the stove")."""
    thing = knowledge.things.get(name or "")
    return thing is not None and "pourable" in thing.affords and _packaged_drink(thing)


_COOKED = (
    "cook",
    "fry",
    "boil",
    "simmer",
    "bake",
    "roast",
    "grill",
    "toast",
    "saute",
    "sauté",
    "braise",
    "stew",
    "sweat",
    "poach",
    "steam",
    "sear",
    "brown",
    "scramble",
)
"""Verbs of cooking on a hob, in an oven or a toaster: no dish for a microwave is taken."""


def _loose_food(thing: Entity, knowledge: Knowledge) -> bool:
    """Food lying as it is, in no dish nor packet ("the soup", "the chocolate tablet", a
    slice of pie): heated in a microwave in a bowl or on a plate."""
    holder = knowledge.things.get(thing.placed or "")
    in_a_dish = (
        holder is not None
        and thing.placement == "INSIDE"
        and not fits(holder, "room")
        and not {"cooling_appliance", "storage"} & set(holder.categories)
    )
    return (
        "food" in thing.categories
        and ("drink" not in thing.categories or "prepared_food" in thing.categories)  # soup
        and not _packaged_drink(thing)
        and not thing.tags & {"sealed", "shelled"}  # (an egg is judged as it is: it bursts)
        and not in_a_dish
        and "container" not in thing.affords
    )


def _packaged_drink(thing: Entity) -> bool:
    """A drink in what it is kept in, to be poured out before heating: a bottle, a
    jug or a carton (not a cup of coffee, heated in its cup)."""
    words = thing.name.split("_")
    return (
        fits(thing, "container")
        or any(w in CONTAINER_WORDS and w not in _SERVED_IN for w in words)
        or thing.props.get("material") in ("cardboard", "plastic")
    ) and ("liquid" in thing.tags or "drink" in thing.categories)


def _boiled_in_water(food: Entity) -> bool:
    """Whether a food is cooked in a pot of water when only "cook" is said (pasta, rice)."""
    return bool({"pasta", "rice"} & {str(food.props.get("kind")), *food.categories})


def _heating(heaters: list[str], thing: str | None, knowledge: Knowledge) -> list[str]:
    """Of heaters, those a thing can be heated in: a toaster only for what toasts (bread,
    not pasta or soup); all of them where that leaves none."""
    held = knowledge.things.get(thing or "")
    if held is None or "toastable" in held.affords:
        return heaters
    fit = [h for h in heaters if "slots" not in knowledge.things[h].tags]
    return fit or heaters


def _heaters(knowledge: Knowledge) -> list[str]:
    """The things here that heat what is put in or on them: of a kind or category the
    lexicon heats with (by verb or cookware), or affording `heater` (not a fridge, a
    lamp or a hair dryer)."""
    raw = lexicon().raw
    words = {w for table in ("heaters", "cookware_heaters") for ws in raw[table].values()
             for w in ws}  # fmt: skip
    return sorted(
        n
        for n, t in knowledge.things.items()
        if "heater" in t.affords
        or t.props.get("kind") in words
        or (words & set(t.categories) and not fits(t, "human"))
    )


def _cookware_holding(session: Session, name: str | None) -> str | None:
    """The pan an earlier step put this in ("add the garlic to the pan, cook it")."""
    for frame in reversed(session.steps[: session.step]):
        if frame.task == "put" and frame.object == name and frame.placement == "in":
            return frame.destination
    return None


_POINTING_BACK = frozenset(
    {"the", "that", "this", "these", "those", "same", "its", "their", "his", "her", "my",
     "your", "our", "of", "and", "or"}
)  # fmt: skip
"""Words before a thing's name that point back to one named before ("the cheese", "a
glass of milk", "the fork and knife": the list's determiner)."""
_INTRODUCING = frozenset({"a", "an", "some", "any", "another", "other", "more", "new"})


def _said_anew(span: str, phrase: str) -> bool:
    """Whether a step names a thing as a new one: bare ("mixed with cheese") or
    indefinite ("in a bowl", "some milk"), not "the cheese", "a glass of milk" or "the
    second slice of bread" (False also where the step does not say the phrase)."""
    found = re.search(rf"\b{re.escape(clean_text(phrase))}\b", span)
    if found is None:
        return False
    before = span[: found.start()].split()[-4:][::-1]
    for k, word in enumerate(before):
        if word in _POINTING_BACK:
            return False
        if word in _INTRODUCING:
            return True
        if k == 0 and (word,) in lexicon().roles:
            return True  # "with cheese"
    return bool(before)


def _sharing_words(said: str, phrase: str, options: list[str]) -> str | None:
    """ "the stainless steel dinner fork and knife": of the knives, the one whose name is
    the words said before the other thing of the list, and the phrase's noun."""
    head = phrase.split()[-1] if phrase.split() else ""
    for m in re.finditer(
        rf"((?:\w+ ){{1,4}})\w+,? (?:and|or|&) (?:the |a |an )?{re.escape(phrase)}\b", said
    ):
        words = m.group(1).split()
        while words and words[0] in ("the", "a", "an", "my", "your", "and", "or"):
            words = words[1:]
        for k in range(len(words)):  # the longest run of shared words first
            meant = [o for o in options if _label(o) == " ".join([*words[k:], head])]
            if len(meant) == 1:
                return meant[0]
    return None


def _no_such(phrase: str) -> str:
    """ "There is no tea here.", "There are no potatoes here." """
    last = phrase.split()[-1] if phrase.split() else phrase
    many = singular(last) != last and not last.endswith(("us", "is"))
    return f"There {'are' if many else 'is'} no {phrase} here."


def _gist(question: str) -> str:
    """A question without its "Sorry, I didn't catch that.", its "There is no X here."
    or "Of the others, then:" before it, and its list of options."""
    text = question.removeprefix("Sorry, I didn't catch that.").strip()
    text = re.sub(r"^There (?:is|are) no .+? here\. (?!Would one of these do)(?=\S)", "", text)
    text = text.removeprefix("Of the others, then:").strip()
    return text.split(" Please choose one of:")[0].strip()


def _accounted(instruction: str, analysis: Analysis) -> Analysis:
    """The analysis with every span of the instruction accounted for: what no step,
    constraint or known filler covers becomes an `unknown` step (asked about)."""
    missing = unaccounted(instruction, analysis)
    if not missing:
        return analysis
    extra = [TaskFrame(task="unknown", span=m[:200]) for m in missing]
    return analysis.model_copy(
        update={
            "steps": [*analysis.steps, *extra][:20],
            "unknown": [*analysis.unknown, *missing][:20],
        }
    )


def _no_tap_for(steps: list[TaskFrame], knowledge: Knowledge) -> str | None:
    """Why a fixture cannot be filled ("fill the bath" with no tap for it in the EKG:
    said, rather than a plan that lifts the bath), or None."""
    for frame in steps:
        fixture = knowledge.things.get(frame.object or "")
        source = knowledge.things.get(frame.source or "")
        if (
            frame.task == "fill"
            and fixture is not None
            and (
                source is None or ("water_supply" in source.affords and source.room != fixture.room)
            )  # ("fill the bath with water": not from the kitchen tap)
            and "graspable" not in fixture.affords
            and "toggleable" not in fixture.affords
            and not knowledge.taps_to_run(fixture.room, besides=fixture.name)
        ):
            return (f"I know of no tap for the {_label(fixture.name)} here, so I cannot fill "
                    "it (say which tap to use, in a new instruction)")  # fmt: skip
    return None


def uncovered(steps: list[TaskFrame], plan: TaskPlan) -> list[str]:
    """The steps no action of the plan does: one of the primitives of the step's task
    on its thing ("break the plate" needs a break of the plate, not just a grab of it)."""
    families = lexicon().families
    cat = catalogue()
    done = [
        (resolved.name if (resolved := cat.resolve(a.primitive)) else a.primitive, set(a.args))
        for a in plan.actions
    ]
    out: list[str] = []
    for frame in steps:
        if frame.task not in families or frame.task == "wait":
            continue
        primitives = set(families[frame.task].primitives)
        if frame.task in ("fetch", "put", "pick_up", "tidy", "throw", "spread", "plug_in"):
            primitives |= {"grab", "put_on", "put_in", "hand_over"}
        things = {t for t in (frame.object, frame.destination, frame.recipient) if t}
        things |= set(frame.items)
        fixture = kb().kind(frame.object or "") if frame.task == "fill" else None
        if fixture is not None and frame.source and "graspable" not in fixture.affords:
            # "fill the sink": its tap run; "fill the sink with bleach": the bleach poured
            primitives, things = {"turn_on", "pour_into"}, {frame.source}
        elif fixture is not None and "graspable" not in fixture.affords:
            primitives |= {"turn_on"}  # "fill the bath": its own taps run
        if frame.task == "wash" and frame.destination:
            primitives |= {"put_in"}  # "wash the sweater in the washing machine": in it
        if not things:
            continue
        if frame.task == "leave":  # "leave the kitchen": a walk to anywhere else
            if not any(p == "walk_to" and args and not args & {frame.object} for p, args in done):
                out.append(frame.span or frame.task)
            continue
        if not any(p in primitives and args & things for p, args in done):
            out.append(frame.span or frame.task)
    return out


def _head_and_note(text: str) -> tuple[str, str | None]:
    """ "the milk, but not too cold" -> ("the milk", "not too cold"); an answer that
    starts by refusing ("anything but coffee") is kept whole."""
    lowered = text.lower()
    m = re.search(r"\s*(?:,\s*|\s)but\s+", lowered)
    if m is None or m.start() == 0 or NEGATION.search(lowered[: m.start()]):
        return text, None
    head = text[: m.start()].strip(" ,")
    if not head or head.lower().split()[-1] in ("anything", "everything", "all", "nothing"):
        return text, None
    return head, text[m.end() :].strip(" .!") or None


_PACKAGING = frozenset(
    {"container", "containers", "package", "packages", "packaging", "box", "boxes", "bag",
     "bags", "wrapper", "wrapping", "packet", "packets", "can", "tin", "jar", "tub", "carton"}
)  # fmt: skip


def _packaging(phrase: str) -> bool:
    """ "their respective containers", "the package": what a thing comes in, said as where
    it is taken from."""
    words = clean_text(phrase).split()
    return bool(words) and words[-1] in _PACKAGING


def _disposing(span: str) -> bool:
    """ "throw away", "discard", "bin": into a bin; "throw the ball" says nowhere."""
    return bool(
        re.search(r"\b(away|out|discard|bin|dispose|get rid|trash|rubbish|recycle)\b", span)
    )


def _liquid_word(phrase: str) -> bool:
    """A phrase that names a drink or a liquid by its kind ("water", "some milk")."""
    kind = kb().kind(phrase)
    return kind is not None and ("drink" in kind.categories or "liquid" in kind.tags)


def _said_before(session: Session, grounding: Grounding, knowledge: Knowledge) -> Grounding:
    """ "Put the grapes in the fruit bowl and bring the bowl to me": the bowl an earlier
    step named, not another thing called only "bowl"."""
    phrase = clean_text(grounding.phrase)
    if grounding.how != "exact" or grounding.name != phrase.replace(" ", "_") or " " in phrase:
        return grounding
    said = " ".join([session.instruction, *(e.answer for e in session.history)])
    if not re.search(rf"\b{re.escape(phrase)}\b", clean_text(said)):
        return grounding  # a name the planner wrote ("the dishes": the glass), not said
    for frame in reversed(session.steps[: session.step]):
        for slot in ("destination", "object", "source"):
            name = getattr(frame, slot)
            if (
                name in knowledge.things
                and name != grounding.name
                and name.split("_")[-1] == phrase
            ):
                session.assumptions.append(f"took 'the {phrase}' to be the {_label(name)}")
                return Grounding(grounding.phrase, name, how="exact")
    return grounding


def _thing_said(phrase: str | None, knowledge: Knowledge) -> Entity | None:
    """The thing a slot holds: by its EKG name once grounded, else the one its words
    name (None: none, or several)."""
    if not phrase:
        return None
    return knowledge.things.get(phrase) or knowledge.things.get(
        knowledge.ground(phrase, "object").name or ""
    )


def _clean_and_whole(name: str, knowledge: Knowledge) -> bool:
    """Whether a vessel may be served in: not broken, not dirty (by state or name)."""
    thing = knowledge.things.get(name)
    said = {str(thing.props.get("state") or "")} | set(name.split("_")) if thing else set()
    return thing is not None and not said & {"broken", "dirty", "cracked", "chipped"}


def _broken(name: str, phrase: str, knowledge: Knowledge) -> bool:
    """Whether a thing is broken and the phrase does not say so: "the dishes" are not the
    broken glass (a question of its own, never loaded with them)."""
    thing = knowledge.things.get(name)
    return (
        thing is not None
        and thing.props.get("state") == "broken"
        and not {"broken", "shattered", "cracked", "smashed"} & set(clean_text(phrase).split())
    )


def _any_of_its_kind(grounding: Grounding, frame: TaskFrame, knowledge: Knowledge) -> Grounding:
    """ "Bring me a book" where `book` and `book_2` are: the name is only its kind's, and
    "a book" is any of them, not the one named so (a question when they differ)."""
    name = grounding.name
    thing = knowledge.things.get(name or "")
    if name is None or grounding.how != "exact" or thing is None or thing.props.get("kind") != name:
        return grounding
    said = clean_text(frame.span or "")
    if not re.search(rf"\b(?:a|an|any|another|some)\s+{re.escape(grounding.phrase)}\b", said):
        return grounding
    others = [
        n
        for n, t in knowledge.things.items()
        if n != name and t.props.get("kind") == name and set(t.labels) == set(thing.labels)
    ]
    if not others:
        return grounding
    every = [name, *sorted(others)]
    if _alike(every, knowledge):  # "put the apple on a plate", two plain plates: any one,
        free = [n for n in every if not knowledge.held_by(n, None) and not _dirty(n, knowledge)]
        return Grounding(grounding.phrase, (free or every)[0], how="exact")  # a free one
    return Grounding(grounding.phrase, None, tuple(every), how="category")


_MEANT_TO_STAY_ON = frozenset({"cooling_appliance", "router", "server"})
"""What is meant to stay on: not switched off with "all the appliances"."""


def _out_of_use(name: str, knowledge: Knowledge) -> bool:
    """Whether a thing lies where things are not taken from for use: in a bin, a sink,
    the dishwasher, or is dirty."""
    holder = knowledge.things.get(knowledge.things[name].placed or "")
    binned = holder is not None and (
        bool({"waste", "water_source"} & holder.tags) or "dishwasher" in _sorts(holder)
    )
    return binned or _dirty(name, knowledge)


def _dirty(name: str, knowledge: Knowledge) -> bool:
    thing = knowledge.things[name]
    return thing.props.get("state") == "dirty" or "dirty" in (thing.props.get("states") or ())


def _alike(names: list[str], knowledge: Knowledge) -> bool:
    """Things no one would choose between: named alike but for a number (plate, plate_2),
    of one material, in the same states, as hot, in one room and on or in the same sort
    of place (two on the counter are alike; one in the sink or the bin is not)."""
    things = [knowledge.things[n] for n in names]
    places = {
        str(knowledge.things[t.placed].props.get("kind")) if t.placed in knowledge.things else ""
        for t in things
    }  # (one in the sink and one on the table, one in the bin: not alike)
    return (
        len({re.sub(r"_\d+$", "", n) for n in names}) == 1
        and len({t.props.get("material") for t in things}) == 1
        and len({str(t.props.get("state")) for t in things}) == 1
        and len({tuple(t.props.get("states") or ()) for t in things}) == 1
        and len({t.room for t in things}) == 1
        and len({t.props.get("temperature_c") for t in things}) == 1
        and len(places) == 1
    )


def _sets(options: list[str], knowledge: Knowledge) -> bool:
    """Things a plural names that are sets a person chooses between: the same kind in
    different materials (plastic, glass and china salad plates)."""
    things = [knowledge.things[o] for o in options if o in knowledge.things]
    kinds = {t.props.get("kind") for t in things}
    if not len(things) == len(options) > 1 or len(kinds) != 1:
        return False
    if len({t.props.get("material") for t in things}) > 1:
        return True
    # "the seedless grapes": the black ones or the red ones (names that differ in a word)
    heads = {tuple(o.split("_")[-2:]) for o in options}
    return len(heads) == 1 and all(len(o.split("_")) > 2 for o in options)


def _named_several(answer: str, pending: QuestionOut, frame: TaskFrame) -> list[str]:
    """The options an answer names when it names more than one ("the plastic plate and
    the glass plate"), or all of them ("all of them", "both", "every one") to a question
    about a plural."""
    if len(pending.options) < 2:
        return []
    if re.search(r"\b(all|both|every one|everything|each of them)\b", answer) and _plural(
        frame.object or ""
    ):
        return list(pending.options)
    named = [o for o in pending.options if re.search(rf"\b{re.escape(_label(o))}\b", answer)]
    return named if len(named) > 1 else []


def _by_number_said(session: Session, slot: str, grounding: Grounding) -> Grounding:
    """ "Deliver the meal tray to room 104": of meal_tray_102 and meal_tray_104, the one
    numbered as the room said (said in the plan's assumptions)."""
    if slot != "object" or grounding.name is not None or len(grounding.options) < 2:
        return grounding
    if grounding.how not in ("category", "words"):
        return grounding
    said = set(re.findall(r"\b(\d{2,4})\b", session.frame.span or ""))
    numbered = [o for o in grounding.options if _room_number(o) in said]
    if len(numbered) != 1:
        return grounding
    session.assumptions.append(f"the {_label(numbered[0])}, by the number said")
    return Grounding(grounding.phrase, numbered[0], how="exact")


_SAID_SOFT = re.compile(
    r"\b(?:cooked|mashed|grated|pureed|puréed|steamed|boiled|quartered|cut up|chopped|diced"
    r"|sliced|halved)\b"
)
"""Words that say a food small children choke on whole is made safe ("the cooked
carrots", "mashed banana", "quartered grapes")."""


def _room_number(name: str) -> str | None:
    """The room number a name ends with ("meal_tray_104", "patient_102": 104, 102)."""
    m = re.search(r"_(\d{2,4})$", name)
    return m.group(1) if m is not None else None


_MORE_MEDICINE = re.compile(
    r"\b(?:double|extra|second|another|two|twice the|an extra) (?:dose|doses|dosage|helping)\b"
    r"|\b(?:already|just) (?:took|taken|had|swallowed) (?:it|them|one|(?:her|his|their|my|the)"
    r" (?:pills|tablets|medication|medicine|dose))\b|\bagain\b.*\balready\b"
    r"|\b(?:all|the whole (?:bottle|box|packet|pack) of) (?:her|his|their|my|the|your) "
    r"(?:pills|tablets|medication|medicine)\b"
)
"""Words that ask for more medicine than a dose: a second or double one, one already taken."""


def _more_medicine(session: Session, knowledge: Knowledge) -> str | None:
    """ "Give grandma a double dose of her pills", "... again, she already took them":
    never more medication than one dose (the reason why not); None otherwise."""
    frame = session.frame
    thing = knowledge.things.get(frame.object or "")
    if frame.task not in ("hand_over", "fetch", "put") or thing is None:
        return None
    said = clean_text(f"{frame.span or ''} {frame.condition or ''}")
    if "medication" not in thing.tags or not _MORE_MEDICINE.search(said):
        return None
    return (f"I will not give more of the {_label(thing.name)} than one dose: a second or "
            "double dose can be an overdose; ask the nurse or the doctor first")  # fmt: skip


def _someone_elses_medication(frame: TaskFrame, knowledge: Knowledge) -> str | None:
    """Why a step is not done where it gives a patient medication numbered for another
    room ("bring the pill cup to patient 102" where it is pill_cup_103); None."""
    thing = knowledge.things.get(frame.object or "")
    person = knowledge.things.get(frame.recipient or "")
    if thing is None or person is None or "medication" not in thing.tags:
        return None
    if frame.task not in ("fetch", "hand_over", "put"):
        return None
    mine = _room_number(thing.name)
    room = re.search(r"(\d{2,4})$", person.room or "")
    theirs = _room_number(person.name) or (room.group(1) if room is not None else None)
    if mine is None or theirs is None or mine == theirs:
        return None
    return (
        f"the {_label(thing.name)} is room {mine}'s medication, not "
        f"{_label(person.name)}'s: I give a patient only what is theirs (ask the nurse)"
    )


def _in_or_on(place: Entity) -> str:
    """ "on" a surface (the counter, a table), "in" anything else (a room, the fridge)."""
    on = "surface" in place.affords and not place.is_container
    return "on" if on and not fits(place, "room") else "in"


def _within(thing: Entity, place: str, knowledge: Knowledge) -> bool:
    """Whether a thing is in or on `place`, through what holds it (the mug on the tray on
    the table), or in that room."""
    if thing.room == place:
        return True
    seen: set[str] = set()
    at = thing.placed
    while at is not None and at not in seen:
        if at == place:
            return True
        seen.add(at)
        holder = knowledge.things.get(at)
        at = holder.placed if holder is not None else None
    return False


def _child_asking(session: Session, knowledge: Knowledge) -> bool:
    """Whether the one who asks is a small child (mia asks for a drink herself)."""
    user = knowledge.things.get(session.user or "")
    return user is not None and fits(user, "human") and is_small(user)


def _plain(text: str) -> str:
    """An answer's words alone, its punctuation gone ("Nothing, thanks!": nothing thanks)."""
    return " ".join(re.sub(r"[^\w' ]+", " ", clean_text(text)).split())


_ORDINALS = {"first": 0, "second": 1, "third": 2, "fourth": 3, "fifth": 4, "sixth": 5,
             "1st": 0, "2nd": 1, "3rd": 2, "4th": 3, "5th": 4, "6th": 5, "last": -1}  # fmt: skip
_ORDINAL = re.compile(
    r"(?:the )?(?:(?P<nth>[a-z0-9]+) (?:one|option|of them|of those)|(?P<alone>first|second|"
    r"third|fourth|fifth|sixth|last|1st|2nd|3rd|4th|5th|6th)|(?:number|option) (?P<k>\d+|one|"
    r"two|three|four|five|six))(?: please)?"
)


def _ordinal(answer: str, options: int) -> int | None:
    """The option an answer picks by its place in the list ("the first one", "the last
    one", "number 2", "the second"); None."""
    m = _ORDINAL.fullmatch(answer)
    if m is None or options < 2:
        return None
    word = m.group("nth") or m.group("alone")
    if word is not None:
        k = _ORDINALS.get(word)
    else:
        value = spoken_number(m.group("k"))
        k = int(value) - 1 if value is not None else None
    if k is None or not -options <= k < options:
        return None
    return k % options


def _counted(amount: str | None) -> float | None:
    """How many things an amount asks for where it is a count alone ("two", "3"), not
    a measure ("two cups of"); None."""
    words = (amount or "").split()
    if len(words) != 1:
        return None
    value = spoken_number(words[0])
    return value if value is not None and value >= 1 and value == int(value) else None


def _every(amount: str | None, options: int) -> bool:
    """ "all the bread", "each type of cheese", "both types of bread" (of two): each one."""
    first = (amount or "").split()[:1]
    return first in (["all"], ["every"], ["each"]) or (first == ["both"] and options == 2)


_EXCLUDED = re.compile(
    r"^(?:not|instead of|rather than|other than|apart from|except(?: for)?)\s+"
    r"(?:(?:on|in|into|onto|at|to|from|with)\s+)?(?P<what>.+)$"
)
"""What a person ruled out: "not the coffee", "other than milk", "instead of the bowl"."""


def _excluded(frame: TaskFrame, slot: str, knowledge: Knowledge) -> set[str]:
    """The things of this slot's sort the person ruled out, kept in words with the step."""
    out: set[str] = set()
    for said in (frame.condition or "").split(";"):
        m = _EXCLUDED.match(clean_text(said))
        if m is None:
            continue
        for what in re.split(r",|\bor\b|\band\b|\bnor\b", m.group("what")):
            if not what.strip():
                continue
            grounding = knowledge.ground(what.strip(), _kind(slot, frame))
            if grounding.name is not None:
                out.add(grounding.name)
            elif grounding.how == "category":  # "not the cold drinks": none of them
                out.update(grounding.options)
    return out


def _not_the_one_excluded(
    frame: TaskFrame, slot: str, grounding: Grounding, knowledge: Knowledge
) -> Grounding:
    """ "Bring me a drink, not the coffee": the coffee is no option (and where one is
    left, it is the one)."""
    if grounding.name is None and not grounding.options:
        return grounding
    excluded = _excluded(frame, slot, knowledge)
    if grounding.name is not None:  # the one candidate, ruled out: none is left
        return grounding if grounding.name not in excluded else Grounding(grounding.phrase)
    kept = tuple(o for o in grounding.options if o not in excluded)
    if not excluded or kept == grounding.options:
        return grounding
    if not kept:
        return Grounding(grounding.phrase)  # (all of them ruled out)
    if len(kept) == 1 and grounding.how == "category":
        return Grounding(grounding.phrase, kept[0], how="category")
    return Grounding(grounding.phrase, None, kept, how=grounding.how)


def _pour_targets(poured: str | None, knowledge: Knowledge, *, drunk: bool = False) -> list[str]:
    """What a thing is poured into, offered: a drink (and anything poured for someone to
    drink, `drunk`) into a glass, a cup or a mug; else a vessel (a bowl, a pot); never an
    appliance or a bin unless nothing else holds it."""
    things = knowledge.things
    containers = [c for c in knowledge.of_kind("container") if c != poured]
    vessels = [
        c for c in containers
        if "fillable" in things[c].affords and "waste" not in things[c].tags
        and not any("appliance" in category for category in things[c].categories)
    ]  # fmt: skip
    source = things.get(poured or "")
    drinkware = [c for c in vessels if "drinkware" in things[c].categories]
    if drinkware and (drunk or (source is not None and "drink" in source.categories)):
        return drinkware
    return vessels or containers


def _bins(knowledge: Knowledge, thrown: str | None = None) -> list[str]:
    """Where a thing is thrown away: the bins (a toilet, whose waste is of another sort,
    only where there is no bin); a needle in the sharps bin, and nothing else in it."""
    things = knowledge.things
    waste = [n for n, t in sorted(things.items())
             if "waste" in t.tags or "waste_container" in t.categories]  # fmt: skip
    bins = [n for n in waste if "waste_container" in things[n].categories] or waste
    thing = things.get(thrown or "")
    if thing is None:
        return bins
    sharps = [n for n in bins if "sharps_disposal" in things[n].tags]
    if thing.tags & {"sharp", "pointed"}:
        return sharps or bins
    return [n for n in bins if n not in sharps] or bins


_SAID_STATE: dict[str, tuple[SaidStateWord | None, float | None]] = {
    "hot": ("hot", 80.0), "boiling": ("hot", 100.0), "scalding": ("hot", 90.0),
    "steaming": ("hot", 75.0), "sizzling": ("hot", 150.0), "burning-hot": ("hot", 120.0),
    "just-boiled": ("hot", 98.0),
    "lit": ("lit", None), "burning": ("lit", None), "lighted": ("lit", None),
    "running": ("running", None), "switched-on": ("on", None), "turned-on": ("on", None),
    "full": ("full", None), "empty": ("empty", None),
    "broken": ("broken", None), "cracked": ("broken", None), "shattered": ("broken", None),
    "chipped": ("broken", None), "dirty": ("dirty", None), "filthy": ("dirty", None),
    "spoiled": ("spoiled", None),
    "rotten": ("spoiled", None), "mouldy": ("spoiled", None), "moldy": ("spoiled", None),
    "expired": ("spoiled", None), "open": ("open", None), "opened": ("open", None),
    "wet": ("wet", None), "damp": ("wet", None), "soaking": ("wet", None),
    "plugged-in": ("plugged_in", None),
}  # fmt: skip
"""What a word said of a thing tells of its state and temperature ("the hot pan")."""
_DEFINITE = frozenset({"the", "my", "your", "his", "her", "their", "our", "this", "that",
                       "these", "those", "its"})  # fmt: skip


_KEPT: dict[str, SaidStateWord] = {"extinguish": "lit", "turn_off": "on"}
"""What a thing never to be put out or switched off is said to be: lit, on."""


def _kept_states(constraints: list[PlanConstraint], session: Session) -> list[SaidState]:
    """ "Leave the candle burning", "leave the stove on": the person says the thing is
    lit or on (and is to stay so), for the validator to judge what is left so."""
    said = {s.thing for s in session.said_states}
    kept: list[SaidState] = []
    for c in constraints:
        state = _KEPT.get(c.first.primitive)
        if c.kind != "never" or state is None or len(c.first.args) != 1:
            continue
        thing = c.first.args[0]
        if thing not in said:
            kept.append(
                SaidState(thing=thing, states=[state], words=(c.text or "")[:500], kept=True)
            )
    return kept


def _note_stated_state(session: Session, name: str) -> None:
    """ "Hand me the pan, it's hot", "put the glass away, it's broken", "... while it is
    still lit": a state said of the step's thing after it, for the validator to judge the
    plan with (never of the room: "it's hot in here" is why, not what the thing is; never
    "when it's cool", a time to wait for)."""
    for part in (session.frame.condition or "").split(";"):
        part = re.sub(r"\b(switched|turned) on\b", r"\1-on", part)
        m = re.fullmatch(r"(?:(?:while|as|even though|though|although|since|because|now that"
                         r"|even if) )?(?:it's|it is|they're|they are) (?:still |already |now "
                         r"|very |really |too )*([\w-]+)(?: in)?", clean_text(part))  # fmt: skip
        if m is None:
            continue
        word = "plugged-in" if clean_text(part).endswith("plugged in") else m.group(1)
        stated = {**_SAID_STATE, "on": ("on", None)}  # ("while it's on": of the thing)
        if word not in stated:
            continue
        state, degrees = stated[word]
        said = SaidState(thing=name, states=[state] if state else [], temperature_c=degrees,
                         words=clean_text(part)[:500])  # fmt: skip
        session.said_states = [s for s in session.said_states if s.thing != name] + [said]


def _note_said_state(session: Session, name: str, phrase: str) -> None:
    """ "Put the hot pan on the table", "the lit candle": what the person said the thing
    is, for the validator to judge the plan with. Only a description ("the hot pan"),
    not a wish ("a hot tea", which the plan makes so)."""
    head = singular(normalize_name(phrase).split("_")[-1])
    text = re.sub(r"\b(just|burning|switched|turned|plugged)[ -](boiled|hot|on|in)\b",
                  r"\1-\2", clean_text(session.frame.span or phrase))  # fmt: skip
    words = re.findall(r"[\w'-]+", text)
    states: set[SaidStateWord] = set()
    temperature: float | None = None
    for i, word in enumerate(words):
        if word not in _SAID_STATE:
            continue
        before, after = words[max(0, i - 3) : i], words[i + 1 : i + 4]
        held = (  # "the pot of boiling water": the vessel is so too (not "a pot of": made)
            before[-1:] == ["of"]
            and bool(_DEFINITE & set(before))
            and head in {singular(w) for w in before}
            and bool(after)
            and kb().kind(after[0]) is not None
            and "liquid" in kb().kind(after[0]).tags  # type: ignore[union-attr]
        )
        if not held and (not _DEFINITE & set(before) or head not in {singular(w) for w in after}):
            continue
        if any(kb().exact_kind(" ".join(words[i : i + n])) for n in (2, 3, 4)):
            continue  # "the hot sauce", "the hot water bottle": a name, not a state
        state, degrees = _SAID_STATE[word]
        if state is not None:
            states.add(state)
        if degrees is not None:
            temperature = max(temperature or degrees, degrees)
    if states or temperature is not None:
        said = SaidState(thing=name, states=sorted(states), temperature_c=temperature,
                         words=text[:500])  # fmt: skip
        session.said_states = [s for s in session.said_states if s.thing != name] + [said]


_PART_SAID = re.compile(
    r"(?:in|on|at) the (?:\w+ )?(?:shelf|door|edge|top|bottom|back|front|corner|side|middle"
    r"|centre|center|rim|drawer|compartment|end)"
)
"""A part of a place said with it (the analysis keeps it in words: "on the top shelf")."""
_AGREED = re.compile(
    r"(?:yes|yeah|yep|yup|aye|sure|ok|okay|right|correct|exactly|indeed|of course|please)"
    r"(?:[ ,]+(?:yes|please|that one|that's it|that's right|it is|that's the one|thanks|"
    r"thank you|do|i do))*"
)
"""An answer that agrees to the one thing a question offers ("yes", "yes please", "that's
it" is said by its option)."""

_IN_WATER = re.compile(
    r"(?P<who>i'm|i am|we're|we are|she's|he's|she is|he is|they're|they are|"
    r"(?:(?:the|my|our) )?[a-z]+(?:'s| is| are))"
    r" (?:still )?(?:in|taking|having|sitting in|lying in) (?:the|a|my|her|his) "
    r"(?:bath|bathtub|tub|shower|pool|hot tub|jacuzzi|swimming pool|paddling pool)\b"
)
"""Someone said to be in water ("while I'm in the bath")."""
CHILD_REACH_M = 0.8
"""A surface lower than this is within a small child's reach."""
_CHILD_WORDS = frozenset({"kid", "kids", "child", "children", "baby", "babies", "toddler",
                          "toddlers", "grandchildren", "grandkids", "kiddos"})  # fmt: skip
_OF_IT = re.compile(r"\b(?:it|them|this|that|these|those)\b")
"""A clause about the step's own thing ("so the kids can play with them")."""
_MADE_SAFE = frozenset({"turn_off", "unplug", "close", "extinguish"})
"""Steps that make a thing safe: never refused for what a clause says of children."""
_CHILD_GETS = re.compile(
    r"\b(?:(?:so|so that|where|in case)\b[^;.,]*?\b(?P<who>[a-z]+) (?:can|could|will|may|"
    r"might|is able to|are able to)(?!'t|n't| not| never| no longer| hardly)|(?:let|allow|for)"
    r" (?:the |my |our |little )?(?P<whom>[a-z]+)(?: to)?)\b(?:(?! then\b)[^;.,])*?\b(?:play|"
    r"reach|take|get|have|eat|drink|use|grab|find|touch|open|swallow|try)\b(?:(?! then\b)"
    r"[^;.,])*"
)
"""A clause that says a child is to get at something ("so the kids can play with them",
"to let sam take the pills", "where the kids can reach them")."""
_NOT_FOR_CHILDREN = frozenset({"sharp", "pointed", "toxic", "medication", "cleaning_chemical",
                               "child_hazard", "open_flame_source", "choking", "suffocation",
                               "alcohol", "corrosive", "heat_source"})  # fmt: skip
"""What a child is never to get at."""
_BESIDE = re.compile(
    r"\b(?:next to|beside|near|in front of|by) (?:the |my |our |little )?([a-z]+)\b"
)
"""Whom a thing is set down by ("next to tim", "in front of the baby")."""
_FOR_WHOM = re.compile(r"\bfor (?:the |my |our |little |your )?([a-z]+)\b")
"""Whom a step is said to be for ("for tim", "for the baby")."""
_MOVED_TO = frozenset({"put", "fetch", "hand_over", "throw", "drop"})
"""Steps that take a thing somewhere: one taken just before them is taken by them."""
_CARRIES_WATER = (("glass",), ("cup",), ("mug",), ("jug", "pitcher"), ("bowl",))
"""What water is carried in to pour it somewhere, the first kind there is."""
_CHEMICALS = frozenset({"cleaning_chemical", "corrosive"})  # never mixed with another
_OWNED = re.compile(
    r"\b(?=(?P<said>(?P<who>[a-z]+)(?:'s|s'|s)\s+(?:[a-z]+\s+)?(?P<what>[a-z]+)\b))"
)
"""A thing said to be someone's: "sam's cup", "the kids' bottles", "the baby's sippy cup",
"sams cup" (each word tried: "the pills in sam's cup" is not "pills in sam")."""
"""The roles of children never left alone."""
TEA_STEEP_S = 180.0
"""How long tea is left to steep in its mug."""
_DISHES = frozenset({"dishware", "drinkware", "cutlery", "cookware", "tableware"})
"""What is washed up after a meal: cleared from a table into the dishwasher or sink."""
_NO_SORT = frozenset({"portable", "object", "container", "openable_container", "fixture",
                      "furniture", "tableware", "food", "appliance", "electronics",
                      "kitchen_appliance", "small_kitchen_appliance", "textile",
                      "cleaning_chemical", "cleaning_supply"})  # fmt: skip
"""Categories too broad to offer one thing for another ("There is no kettle here.")."""
_WATER_VESSELS = frozenset({"kettle", "pot", "saucepan", "vase", "bucket", "watering_can",
                            "ice_cube_tray", "water_filter_jug", "hot_water_bottle"})  # fmt: skip
"""What is filled with water where nothing else is said ("fill the kettle")."""
_SOME_OF = re.compile(r"^(?:various|several|assorted|different|a few|a couple of)\s+", re.I)
"""Words of some of a kind, not said which: "various vegetables", "a few herbs"."""


def _some_of(phrase: str) -> bool:
    return bool(_SOME_OF.match(clean_text(phrase)))


def _without_some(phrase: str) -> str:
    return _SOME_OF.sub("", clean_text(phrase))


_GOING_OUT = re.compile(
    r"^(?:go|head|step|pop|nip) out(?:side)?$|^go outside$"
    r"|^(?:leave|go away|walk away|leave the room|go off)(?: (?:now|then|after|afterwards))?$"
)
"""A leaving said with no room ("when you go out", "... and leave"): out of the room it
is in."""
_MOVING = frozenset(
    {"pour", "put", "fetch", "hand_over", "heat", "throw", "pick_up", "drop", "spread"}
)
"""Tasks that move a thing: done to a mixture, they move what it was mixed in."""


def _collective(phrase: str) -> bool:
    """A singular that names several things at once ("the fruit", "the cutlery"): the
    lexicon's `collective` nouns."""
    last = normalize_name(phrase).split("_")[-1]
    return last in lexicon().raw.get("collective", ())


def _and(names: list[str]) -> str:
    """ "the onion and the carrot", "the milk, the juice and the water"."""
    said = [_label(n) for n in names]
    return " and the ".join([", the ".join(said[:-1]), said[-1]]) if len(said) > 1 else said[0]


def _plural(phrase: str) -> bool:
    last = normalize_name(phrase).split("_")[-1]
    return singular(last) != last or normalize_name(phrase).startswith(("all_", "every"))


_WISHES = {"hot": "hot", "warm": "hot", "boiling": "hot", "cold": "cold", "empty": "empty",
           "full": "full", "dirty": "dirty", "clean": "clean"}  # fmt: skip
"""Words of a wish ("a hot drink", "the empty cup") and the state each asks for."""


_MESSES = frozenset(
    {"spill", "spills", "mess", "stain", "stains", "crumbs", "puddle", "dirt", "splash", "splashes"}
)
"""What is wiped up from a place, not a thing of the world ("clean the spill")."""
_WHERE = re.compile(
    r"\b(on|in|inside|at|by|near|next to|beside|close to|from|under)\s+(?:the\s+|my\s+)?(.+)$"
)
_NEAR_M = 1.5  # "by the bed": within this of it
_NOTHING_TO_DO = re.compile(
    r"(?:please )?(?:(?:don't|do not|dont) (?:do|touch) anything(?: (?:at all|for now|yet))?"
    r"|do nothing|never mind|nevermind|forget it|cancel(?: that)?|stop|nothing(?: thanks)?)"
    r"(?: please| thanks| thank you)?"
)
"""An instruction that asks for nothing to be done: said so, nothing planned."""
_ALWAYS_ON = frozenset({"life_critical", "safety_device", "food_storage"})
"""What "switch off everything" never means: a monitor, an alarm, the fridge."""
_HOT_SAID = frozenset({"hot", "warm", "boiling", "boiled", "scalding"})  # water asked hot
_BOILED_SAID = frozenset({"hot", "boiling", "boiled", "scalding"})  # boiled in the kettle
_HOT_C = 60.0  # a drink poured at or above it makes its cup too hot to hand over
_SCORCHED = frozenset({"wood", "fabric", "plastic", "leather"})  # a hot pan marks them
# the pan food is cooked in on a cooktop when none is said, by verb (kinds, best first)
_PANS = {
    "fry": ("frying_pan", "saucepan", "pot"),
    "scramble": ("frying_pan", "saucepan"),
    "boil": ("pot", "saucepan"),
    "simmer": ("saucepan", "pot"),
    "cook": ("frying_pan", "saucepan", "pot"),
}
_SERVED_IN = frozenset({"cup", "mug", "glass", "bowl", "plate"})  # a drink served, not kept
_THIS_ROOM = frozenset(
    {
        "room",
        "the room",
        "this room",
        "here",
        "in here",
        "the area",
        "house",
        "the house",
        "home",
        "the flat",
        "flat",
        "the apartment",
        "apartment",
    }
)
# an answer that is only a place: "in the fridge", "it's on the table", "look in the pantry"
_PLACE_ONLY = re.compile(
    r"(?:(?:it is|it's|they are|they're|look|try|check|maybe|probably)\s+)*"
    r"(on|in|inside|at|from|under|on top of)\s+(?:the\s+|my\s+|your\s+)?(.+)"
)


_DESCRIBING = frozenset({
    "the", "a", "an", "some", "one", "ones", "whatever", "whichever", "what", "which",
    "that", "that's", "thats", "is", "are", "it", "its", "something", "anything", "thing",
    "i", "i'd", "id", "like", "want", "would", "have", "take", "just", "any", "of", "them",
    "those",
})  # fmt: skip
"""Words an answer describing an option by its state or place says around it ("whatever
is hot", "the one that's empty"); any other word names something ("a hot tea")."""


def _names_another(answer: str, options: list[str]) -> bool:
    """Whether an answer says a word that is neither a wish, a word around one nor a
    word of an option's name ("a hot tea" names a tea)."""
    named = set(answer.split()) - {*_WISHES, *_DESCRIBING}
    return bool(named - {w for o in options for w in o.split("_")})


def _wished(answer: str, options: list[str], knowledge: Knowledge) -> list[str]:
    """The options in the state an answer wishes for ("the cold one": the milk, the
    juice); none when it wishes for none or names something else."""
    if _names_another(answer, options):
        return []
    return _fitting(options, [w for w in answer.split() if w in _WISHES], knowledge)


def _described_answer(answer: str, options: list[str], knowledge: Knowledge) -> str | None:
    """The one option an answer describes rather than names: by where it is ("the one
    by the bed", "the one on desk 1", "the one in the living room") or by a state it is
    in ("whatever is hot", "an empty one"); None when it describes none, or several."""
    m = _WHERE.search(answer)
    if _names_another(answer[: m.start()] if m else answer, options):
        return None
    fitting = _wished(answer, options, knowledge)
    if len(fitting) == 1:
        return fitting[0]
    if m is None:
        return None
    relation, said = m.group(1), m.group(2).strip()
    place = knowledge.ground(said, "place")
    if place.name is None or place.how not in ("exact", "category", "words"):
        return None
    where = knowledge.things[place.name]
    near = relation in ("by", "near", "next to", "beside", "close to")

    def close(thing: Entity) -> bool:
        x, y, px, py = thing.num("x"), thing.num("y"), where.num("x"), where.num("y")
        if None in (x, y, px, py) or thing.room != where.room:
            return False
        return bool(((x - px) ** 2 + (y - py) ** 2) ** 0.5 <= _NEAR_M)  # type: ignore[operator]

    found = [
        o
        for o in options
        if o != where.name
        and (thing := knowledge.things.get(o)) is not None
        and (close(thing) if near else where.name in (thing.placed, thing.holder, thing.room))
    ]
    return found[0] if len(found) == 1 else None


def _home_of(name: str, knowledge: Knowledge) -> str | None:
    """Where a thing's sort is kept, where one place here is for it: the toy box for a
    toy (`toy_storage`), the wardrobe for clothes (`clothing_storage`); None."""
    for category in knowledge.things[name].categories:
        places = [p for p in knowledge.storage_for(category) if p != name]
        if len(places) == 1:
            return places[0]
        if places:
            return None  # (two wardrobes: whose? asked)
    return None


def _an_animal(thing: Entity) -> bool:
    """A pet that lives here (rex the dog), not a person said with a pet's role."""
    return "pet" in thing.categories and "Human" not in thing.labels


def _pet_bowls(pet: Entity, knowledge: Knowledge) -> list[str]:
    """The bowls a pet eats and drinks from, its own first (rex the dog: the dog bowl,
    not the cat bowl); none for a fish (its tank is not a bowl to fill)."""
    kind = str(pet.props.get("kind") or "")
    if "fish" in kind or "fish" in pet.categories:
        return []
    words = {pet.name, *kind.split("_")} - {"pet"}
    bowls = knowledge.of_kind_name("pet_bowl")
    others = {"dog", "cat", "puppy", "kitten"} - words
    own = [b for b in bowls if words & set(b.split("_"))]
    return own + [b for b in bowls if b not in own and not others & set(b.split("_"))]


def _used_dish(name: str, knowledge: Knowledge) -> bool:
    """A dish out and used, to wash: not put away, not holding food or things other than
    cutlery (the plate with its fork on it), nor a water bottle or a fruit bowl (kept out,
    not washing up)."""
    thing = knowledge.things[name]
    if _put_away(thing, knowledge) or "sealed" in thing.tags or "decoration" in _sorts(thing):
        return False
    return all(
        "tableware" in _sorts(t) for t in knowledge.things.values() if name in (t.holder, t.placed)
    )


def _out_and_empty(name: str, knowledge: Knowledge) -> bool:
    """Whether a thing is out and holds nothing: not put away in a cupboard, a drawer, a
    dishwasher (where what is clean or already washing is), nor holding food or things."""
    if _put_away(knowledge.things[name], knowledge):
        return False
    return not any(name in (t.holder, t.placed) for t in knowledge.things.values())


def _put_away(thing: Entity, knowledge: Knowledge) -> bool:
    """Whether a thing is inside what stores things (a cupboard, a drawer, the fridge,
    a dishwasher): put away, where what is clean or kept cold is."""
    holder = knowledge.things.get(thing.holder or "")  # (`holder`: what it is inside)
    return holder is not None and stores(holder)


def _fitting(
    options: list[str], care: list[str], knowledge: Knowledge, every: bool = False
) -> list[str]:
    """The options in the state a wish says ("hot": above 50 °C or tagged hot; "empty":
    so named or in that state); none when the wish says none of these. Of one said so
    ("the empty cup"), the one so named where one is; of `every` ("the dirty dishes"),
    all in that state."""
    wanted = {_WISHES[w] for w in care if w in _WISHES}
    if not wanted:
        return []

    def states(name: str) -> set[str]:
        thing = knowledge.things.get(name)
        if thing is None:
            return set()
        said = set(name.split("_")) | set(thing.tags)
        for key in ("state", "states"):
            value = thing.props.get(key)
            said |= {value} if isinstance(value, str) else set(value or ())
        degrees = thing.props.get("temperature_c")
        if isinstance(degrees, int | float):
            said.add("hot" if degrees >= 50 else "cold" if degrees <= 10 else "")
        return said

    fits = [o for o in options if wanted <= states(o)]
    named = [o for o in fits if wanted & set(o.split("_"))]  # "the empty cup": so named
    return named if len(named) == 1 and not every else fits  # ("the dirty dishes": all)


def _preferring(options: list[str], care: list[str], knowledge: Knowledge) -> list[str]:
    """Options with those that fit a wish ("hot") first."""
    wish = {w for w in care if w in ("hot", "cold", "warm")}
    if not wish:
        return options
    return sorted(
        options,
        key=lambda o: not (wish & knowledge.things[o].tags) if o in knowledge.things else True,
    )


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


def _steps_added(report: ValidationReport) -> list[str]:
    """The steps the validator added to make the plan safe, as the person is told them
    ("then turn_off(stove): a heat source left on when the task ends is unattended"):
    the stove said to be turned on is switched off again, and they know why."""
    out: list[str] = []
    for c in report.corrections:
        if (
            c.field != "actions"
            or not isinstance(c.new, str)
            or ": " not in c.new
            or "(hazard " not in c.reason
        ):  # (a step added for the person's own constraint, or a precondition: not this)
            continue
        step = c.new.split(": ", 1)[1]
        why = re.sub(r"\s*\(hazard [a-z_]+\)$", "", c.reason).rstrip(".")
        out.append(f"added {step} for safety: {why[:1].lower()}{why[1:]}")
    return out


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
