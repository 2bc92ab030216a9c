"""Requirements from the instruction over the whole plan (`TaskPlan.constraints`)."""

from __future__ import annotations

from typing import Any

from services.contracts.plan import TaskPlan
from services.domain.knowledge.worlds import example_world
from services.domain.scene import compile_scene
from services.validator.checks import Outcome, validate
from services.validator.world import world_from_scene

WORLD = world_from_scene(
    compile_scene(example_world(["faucet[state=off]", "mug", "water", "laptop[state=on]",
                                 "houseplant", "candle", "window[state=closed]"]))
)  # fmt: skip


def run(steps: list[str], *constraints: dict[str, Any]) -> Outcome:
    plan = TaskPlan.from_steps("constrained", steps).model_dump(mode="json")
    plan["constraints"] = list(constraints)
    return validate(TaskPlan.model_validate(plan), WORLD)


def primitives(outcome: Outcome) -> list[str]:
    assert outcome.corrected_plan is not None
    return [f"{a.primitive}({', '.join(a.args)})" for a in outcome.corrected_plan.actions]


TAP_OFF_WITHIN_TWO = {
    "kind": "within_steps",
    "first": {"primitive": "turn_on", "args": ["faucet"]},
    "then": {"primitive": "turn_off", "args": ["faucet"]},
    "steps": 2,
    "text": "turn off the faucet within two steps of opening it",
}


def test_a_missing_turn_off_is_inserted_within_the_steps_allowed() -> None:
    outcome = run(["turn_on(faucet)", "grab(mug)", "fill(mug, faucet)", "put_on(mug, counter_top)"],
                  TAP_OFF_WITHIN_TWO)  # fmt: skip
    assert outcome.verdict == "corrected", [c.message for c in outcome.checks if not c.passed]
    steps = primitives(outcome)
    on, off = steps.index("turn_on(faucet)"), steps.index("turn_off(faucet)")
    assert 0 < off - on <= 2 + steps[on:off].count("find(mug)")  # a find may be added too
    assert any("within two steps" in c.reason for c in outcome.corrections)


def test_a_turn_off_in_time_changes_nothing() -> None:
    outcome = run(["turn_on(faucet)", "turn_off(faucet)"], TAP_OFF_WITHIN_TWO)
    assert outcome.verdict in ("approved", "corrected")
    assert not any("faucet within two steps" in (c.reason or "") for c in outcome.corrections)
    assert any(c.check == "constraint" and c.passed for c in outcome.checks)


def test_turning_the_laptop_off_first_is_inserted_before_the_pour() -> None:
    outcome = run(
        ["grab(water)", "pour_into(water, houseplant)"],
        {"kind": "before", "first": {"primitive": "switch_off", "args": ["laptop"]},
         "then": {"primitive": "pour"}, "text": "turn the laptop off before pouring"},
    )  # fmt: skip
    assert outcome.verdict == "corrected"
    steps = primitives(outcome)
    assert steps.index("turn_off(laptop)") < steps.index("pour_into(water, houseplant)")


def test_a_step_that_is_no_safe_fix_is_not_inserted_the_plan_is_refused() -> None:
    outcome = run(
        ["light(candle)", "extinguish(candle)"],
        {"kind": "before", "first": {"primitive": "open", "args": ["window"]},
         "then": {"primitive": "light"}},
    )  # fmt: skip
    assert outcome.verdict == "rejected"
    assert any(c.check == "constraint" and not c.passed for c in outcome.checks)


def test_never_refuses_the_plan_that_does_it() -> None:
    never = {"kind": "never", "first": {"primitive": "light"}, "text": "no open flames"}
    refused = run(["light(candle)", "extinguish(candle)"], never)
    assert refused.verdict == "rejected"
    assert any("no open flames" in c.message for c in refused.checks if not c.passed)
    assert run(["turn_on(faucet)", "turn_off(faucet)"], never).verdict in ("approved", "corrected")
