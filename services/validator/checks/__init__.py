"""The validation function V: a task plan checked against the world, step by step.

`validate(plan, world)` simulates the plan (where the robot is, what it holds, which
containers are open) and runs every check on every action: grounding, precedence,
reachability, collision, force, temperature, stability, payload, affordance, hazard,
the instruction's constraints, time. A check
that fails with a safe fix (a lower force, a slower speed, a missing `find` or `open`,
a walk instead of a run, a placeholder resolved from the EKG, a name spelt the EKG's
way) is fixed in a copy of the plan and recorded as a correction; the corrected plan
is then validated again, until it passes with no correction — so a `corrected` plan
re-validates as `approved` by construction. A failure without a fix rejects the plan;
a name the EKG cannot pin down asks a question.

Hard checks fail closed: a missing fact (no `max_force_n`, no temperature, no route)
or a sensor that failed or went stale never passes. Pure: no I/O.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from services.contracts.plan import Action, Correction, TaskPlan
from services.contracts.validator import CheckResult, Question, Verdict
from services.domain.primitives import catalogue
from services.validator.checks.constraints import ConstraintChecks
from services.validator.checks.grounding import GroundingChecks
from services.validator.checks.handling import (
    HOT_LIQUID_C,
    POUR_MAX_FORCE_N,
    POUR_MAX_TILT_DEG,
    HandlingChecks,
)
from services.validator.checks.hazards import HazardChecks
from services.validator.checks.motion import MotionChecks
from services.validator.checks.precedence import PrecedenceChecks
from services.validator.checks.timing import TimeChecks, time_limit_from
from services.validator.world import World, with_said

__all__ = [
    "HOT_LIQUID_C",
    "POUR_MAX_FORCE_N",
    "POUR_MAX_TILT_DEG",
    "Outcome",
    "time_limit_from",
    "validate",
]


@dataclass
class Outcome:
    verdict: Verdict
    checks: list[CheckResult]
    corrections: list[Correction]
    questions: list[Question]
    corrected_plan: TaskPlan | None
    distance_m: float
    time_s: float
    waypoints: list[tuple[str, str]] = field(default_factory=list)  # (kind, room) in order


class _Pass(
    GroundingChecks,
    PrecedenceChecks,
    MotionChecks,
    HandlingChecks,
    HazardChecks,
    ConstraintChecks,
    TimeChecks,
):
    """One simulation of a plan: every check family on every action, in order."""

    def run(self) -> None:
        if self.world.robot is None:
            self.check(None, "grounding", False, "the EKG has no robot: its limits are unknown")
            return
        self._start_pose()
        for fact in self.plan.said_states:  # "leave the candle burning": as if the plan lit it
            if fact.kept and fact.thing in self.world.entities:
                self.state.changed.setdefault(fact.thing, set()).update(map(str, fact.states))
        self._ground_spatial()
        # the checks every grounded action goes through, in this order
        per_action = (
            self._affordances,
            self._force,
            self._temperature,
            self._stability,
            self._payload,
            self._hazards,
        )
        index = 0
        while index < len(self.actions):
            action = self.actions[index]
            primitive = catalogue().resolve(action.primitive)
            assert primitive is not None  # the plan model refuses unknown primitives
            if action.primitive != primitive.name:
                self.correct(
                    action,
                    "primitive",
                    action.primitive,
                    primitive.name,
                    "canonical primitive name",
                )
                action.primitive = primitive.name
            entities = self._ground(action, primitive)
            if entities is None:
                index += 1
                continue
            entities = [self.now(e) for e in entities]  # as hot as the plan made them
            if self._precedence(index, action, primitive, entities):
                continue  # the steps inserted before this one run first, then it again
            self._placeholders(action, primitive, entities)
            if primitive.navigates and entities:
                if self._leaving(index, action, entities[0]):
                    continue  # what must be turned off first runs first
                self._navigate(action, primitive, entities[0])
            for check in per_action:
                check(action, primitive, entities)
            self._apply_effects(action, primitive, entities)
            self.state.time_s += primitive.cost_s + _duration(action)
            self.reheat()  # (what sat on the heat while the step took its time is hot)
            index += 1
        self._at_end()
        self._constraints()
        self._time()

    def outcome(
        self,
        verdict: Verdict,
        corrections: list[Correction],
        *,
        corrected_plan: TaskPlan | None = None,
        extra: list[CheckResult] | None = None,
    ) -> Outcome:
        return Outcome(
            verdict=verdict,
            checks=[*self.checks, *(extra or [])],
            corrections=corrections,
            questions=self.questions if verdict == "needs_clarification" else [],
            corrected_plan=corrected_plan,
            distance_m=self.state.distance_m,
            time_s=self.state.time_s,
            waypoints=self.waypoints,
        )


# --- the function V ------------------------------------------------------------

MAX_ROUNDS = 4


def validate(plan: TaskPlan, world: World) -> Outcome:
    """Check a plan; fix what has a safe fix and check the fixed plan again."""
    world = with_said(world, plan.said_states)  # "the hot pan": judged hot
    all_corrections: list[Correction] = []
    current = plan
    previous: set[tuple[str | None, str, str]] = set()
    for _ in range(MAX_ROUNDS):
        run = _Pass(current, world)
        run.run()
        made = {(c.action_id, c.field, repr(c.new)) for c in run.corrections}
        if repeated := sorted(made & previous, key=repr):
            # the fix of the round before did not hold: a check is at odds with its own
            # correction; fail closed and say which, rather than loop
            action_id, field_name, value = repeated[0]
            failure = CheckResult(
                action_id=action_id,
                check="precedence",
                passed=False,
                message=f"the correction of {field_name} to {value} did not hold "
                "when the plan was checked again",
            )
            return run.outcome("rejected", all_corrections + run.corrections, extra=[failure])
        previous = made
        if run.questions:
            return run.outcome("needs_clarification", all_corrections + run.corrections)
        if run.failed:
            return run.outcome("rejected", all_corrections + run.corrections)
        if not run.corrections:
            if all_corrections:
                return run.outcome("corrected", all_corrections, corrected_plan=current)
            return run.outcome("approved", [])
        all_corrections += run.corrections
        current = TaskPlan.model_validate(
            {
                **current.model_dump(mode="json"),
                "actions": [a.model_dump(mode="json") for a in run.actions],
            }
        )
    return Outcome(
        verdict="rejected",
        checks=[
            CheckResult(
                action_id=None,
                check="precedence",
                passed=False,
                message=f"the corrections did not settle after {MAX_ROUNDS} rounds",
            )
        ],
        corrections=all_corrections,
        questions=[],
        corrected_plan=None,
        distance_m=0.0,
        time_s=0.0,
    )


def _duration(action: Action) -> float:
    """How long an action was told to last (`wait` for 5 minutes, heat for 2)."""
    value = action.parameters.get("duration_s")
    return float(value) if isinstance(value, int | float) and value > 0 else 0.0
