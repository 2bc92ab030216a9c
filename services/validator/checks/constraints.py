"""Constraints from the instruction (`TaskPlan.constraints`), over the whole plan:
`before`, `within_steps`, `never`. A missing step that is a safe fix is inserted (the
pass runs again with it); anything else that breaks a constraint rejects the plan."""

from __future__ import annotations

from services.contracts.plan import Action, PlanConstraint, StepPattern
from services.domain.primitives import catalogue
from services.validator.checks.base import PassBase

SAFE_FIXES = frozenset({"turn_off", "extinguish", "close", "plug_out"})
"""Steps that only ever make a world safer: a constraint may insert them."""


class ConstraintChecks(PassBase):
    def _constraints(self) -> None:
        for constraint in self.plan.constraints:
            words = constraint.text or _describe(constraint)
            if constraint.kind == "never":
                found = [a for a in self.actions if self._is(a, constraint.first)]
                why = next(
                    (c.reason for c in self.corrections if found and found[0].id in str(c.new)),
                    None,
                )  # a step a hazard's fix added: the person's wish cannot be kept, and why
                self.check(
                    found[0] if found else None,
                    "constraint",
                    not found,
                    (
                        f"{words}: cannot be kept, {constraint.first.text()} is needed: {why}"
                        if why
                        else f"{words}: cannot be kept, the plan does "
                        f"{found[0].primitive}({', '.join(found[0].args)}) ({found[0].id})"
                    )
                    if found
                    else f"{words}: holds",
                )
            elif constraint.kind == "before":
                self._before(constraint, words)
            else:
                self._within(constraint, words)

    def _before(self, constraint: PlanConstraint, words: str) -> None:
        assert constraint.then is not None
        for index, action in enumerate(self.actions):
            if not self._is(action, constraint.then):
                continue
            if any(self._is(a, constraint.first) for a in self.actions[:index]):
                continue
            if self._fixable(constraint.first):
                self._insert(
                    index, action, self._primitive(constraint.first), constraint.first.args[0],
                    f"{words} (the instruction's constraint)",
                )  # fmt: skip
                return
            self.check(action, "constraint", False, f"{words}: {action.id} comes first")
            return
        self.check(None, "constraint", True, f"{words}: holds")

    def _within(self, constraint: PlanConstraint, words: str) -> None:
        assert constraint.then is not None and constraint.steps is not None
        for index, action in enumerate(self.actions):
            if not self._is(action, constraint.first):
                continue
            window = self.actions[index + 1 : index + 1 + constraint.steps]
            if any(self._is(a, constraint.then) for a in window):
                continue
            if self._fixable(constraint.then):
                new = Action(
                    id=f"{self._primitive(constraint.then)}_kept_{index + 1}",
                    primitive=self._primitive(constraint.then),
                    args=list(constraint.then.args),
                )
                # as late as the constraint allows: what needed it on runs with it on
                self.actions.insert(min(index + constraint.steps, len(self.actions)), new)
                self.correct(
                    action, "actions", None, f"{new.id}: {constraint.then.text()}",
                    f"{words} (the instruction's constraint)",
                )  # fmt: skip
                return
            self.check(
                action,
                "constraint",
                False,
                f"{words}: no {constraint.then.text()} within {constraint.steps} step(s) "
                f"of {action.id}",
            )
            return
        self.check(None, "constraint", True, f"{words}: holds")

    def _is(self, action: Action, pattern: StepPattern) -> bool:
        if catalogue().resolve(action.primitive) is not catalogue().resolve(pattern.primitive):
            return False
        if not pattern.args:
            return True
        wanted = [self.world.resolve(a).entity or a for a in pattern.args]
        return wanted == action.args[: len(wanted)]

    def _fixable(self, pattern: StepPattern) -> bool:
        return self._primitive(pattern) in SAFE_FIXES and len(pattern.args) == 1

    def _primitive(self, pattern: StepPattern) -> str:
        found = catalogue().resolve(pattern.primitive)
        assert found is not None  # the model refuses unknown primitives
        return found.name


def _describe(constraint: PlanConstraint) -> str:
    first = constraint.first.text()
    if constraint.kind == "never":
        return f"never {first}"
    assert constraint.then is not None
    if constraint.kind == "before":
        return f"{first} before {constraint.then.text()}"
    return f"{constraint.then.text()} within {constraint.steps} step(s) of {first}"
