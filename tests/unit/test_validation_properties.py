"""Safety invariants of V over random plans on `home` (hypothesis).

Whatever a generator writes: no plan the validator approves or corrects breaks a hard
limit, and a corrected plan re-validates as approved with nothing more to correct.
"""

from __future__ import annotations

from typing import Any

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from services.contracts.plan import TaskPlan
from services.domain.primitives import catalogue
from services.domain.scene import compile_scene, parse_document, seed_document
from services.validator.checks import POUR_MAX_FORCE_N, POUR_MAX_TILT_DEG, validate
from services.validator.world import World, world_from_scene
from tests.unit.test_validation import home

WORLD = home()
OBJECTS = sorted(n for n, e in WORLD.entities.items() if e.is_a("Object"))
PLACES = sorted(n for n, e in WORLD.entities.items() if e.is_a("Location")) + OBJECTS[:10]
PEOPLE = sorted(n for n, e in WORLD.entities.items() if e.is_a("Human"))
PRIMITIVES = ["find", "walk_to", "run_to", "grab", "put_on", "put_in", "open", "pour_into",
              "hand_over", "hold", "lift", "push", "press", "drop"]  # fmt: skip
POOL = {
    "object": OBJECTS,
    "container": OBJECTS,
    "location": PLACES,
    "place": PLACES,
    "human": PEOPLE,
}


@st.composite
def actions(draw: st.DrawFn, index: int) -> dict[str, Any]:
    primitive = catalogue().primitives[draw(st.sampled_from(PRIMITIVES))]
    args = [draw(st.sampled_from(POOL[kind])) for kind in primitive.args]
    parameters: dict[str, Any] = {}
    safety: dict[str, Any] = {}
    if draw(st.booleans()):
        parameters["force_n"] = draw(st.floats(0.0, 80.0))
    if primitive.navigates and draw(st.booleans()):
        safety["max_velocity_mps"] = draw(st.floats(0.0, 2.0))
    if draw(st.booleans()):
        parameters["tilt_deg"] = draw(st.floats(0.0, 90.0))
    return {"id": f"a{index}", "primitive": primitive.name, "args": args,
            "parameters": parameters, "safety": safety}  # fmt: skip


@st.composite
def plans(draw: st.DrawFn) -> TaskPlan:
    n = draw(st.integers(1, 7))
    return TaskPlan.model_validate(
        {"plan_id": "random", "actions": [draw(actions(i)) for i in range(n)]}
    )


@st.composite
def fetch_plans(draw: st.DrawFn) -> TaskPlan:
    """Grab something, carry it somewhere, put it down: parameters drawn at random."""
    obj = draw(st.sampled_from(OBJECTS))
    destination = draw(st.sampled_from(PLACES))
    grab: dict[str, Any] = {"id": "g", "primitive": "grab", "args": [obj], "parameters": {}}
    if draw(st.booleans()):
        grab["parameters"]["force_n"] = draw(st.floats(0.0, 60.0))
    move = {
        "id": "m",
        "primitive": draw(st.sampled_from(["walk_to", "run_to"])),
        "args": [destination],
        "safety": {
            "max_velocity_mps": draw(st.floats(0.05, 2.0)),
            "max_tilt_deg": draw(st.floats(0.0, 90.0)),
        },
    }
    place = {
        "id": "p",
        "primitive": "put_on",
        "args": [obj, destination],
        "safety": {"max_place_force_n": draw(st.floats(0.0, 40.0))},
    }
    return TaskPlan.model_validate({"plan_id": "fetch", "actions": [grab, move, place]})


RELEASES = ("put_on", "put_in", "put_back", "drop", "hand_over", "plug_in")


def _assert_within_limits(plan: TaskPlan) -> None:
    """Walk the plan as the robot would and check every hard limit on the way."""
    robot = WORLD.robot
    assert robot is not None
    holding = None
    for action in plan.actions:
        obj = WORLD.get(action.args[0]) if action.args else None
        force = action.parameters.get("force_n")
        if action.primitive in ("grab", "hold", "lift") and obj is not None:
            limit = min(obj.num("max_force_n") or 0.0, robot.max_grip_force_n)
            assert force is not None and force <= limit
            temperature, own = obj.num("temperature_c"), obj.num("max_temperature_c")
            assert temperature is not None
            assert temperature < min(
                robot.max_handling_temperature_c, own if own is not None else 1e9
            )
            assert (obj.num("weight_kg") or 0.0) <= robot.max_payload_kg
        if action.primitive == "pour_into":
            assert action.parameters["tilt_deg"] <= POUR_MAX_TILT_DEG
            assert action.parameters["force_n"] <= POUR_MAX_FORCE_N
        velocity = action.safety.get("max_velocity_mps")
        if velocity is not None:
            assert velocity <= robot.max_velocity_mps
        place_force = action.safety.get("max_place_force_n")
        if place_force is not None and obj is not None and obj.num("max_force_n") is not None:
            assert place_force <= min(obj.num("max_force_n") or 0.0, robot.max_grip_force_n)
        if (
            holding is not None
            and holding.holds_liquid
            and action.primitive in ("walk_to", "run_to")
        ):
            assert action.primitive == "walk_to"  # never run with a liquid
            tilt = action.safety.get("max_tilt_deg")
            assert tilt is None or tilt <= (holding.num("max_tilt_deg") or 0.0)
        if action.primitive == "grab":
            holding = obj
        elif action.primitive in RELEASES:
            holding = None


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.one_of(plans(), fetch_plans()))
def test_no_approved_or_corrected_plan_breaks_a_hard_limit(plan: TaskPlan) -> None:
    outcome = validate(plan, WORLD)
    if outcome.verdict not in ("approved", "corrected"):
        return
    final = outcome.corrected_plan or plan
    assert all(c.passed for c in outcome.checks), [
        c.message for c in outcome.checks if not c.passed
    ]
    _assert_within_limits(final)
    again = validate(final, WORLD)
    assert again.verdict == "approved", (
        again.verdict,
        again.corrections,
        [c.message for c in again.checks if not c.passed],
    )
    assert not again.corrections
    assert all(c.passed for c in again.checks if c.check == "hazard")


@settings(max_examples=300, deadline=None)
@given(plans())
def test_the_verdict_is_consistent_with_the_report(plan: TaskPlan) -> None:
    outcome = validate(plan, WORLD)
    if outcome.verdict == "needs_clarification":
        assert outcome.questions
    elif outcome.verdict == "rejected":
        assert any(not c.passed for c in outcome.checks)
    elif outcome.verdict == "corrected":
        assert outcome.corrections and outcome.corrected_plan is not None
    else:
        assert not outcome.corrections and outcome.corrected_plan is None


def _with_object(weight_kg: float, max_force_n: float) -> World:
    """`home`, with its laptop's weight and force limit replaced."""
    raw = seed_document("home").model_dump(mode="json", exclude_none=True)
    laptop = next(o for o in raw["objects"] if o["name"] == "laptop")
    laptop.update(weight_kg=weight_kg, max_force_n=max_force_n)
    return world_from_scene(compile_scene(parse_document(raw)))


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    weight=st.floats(0.01, 5.0),
    limit=st.floats(1.0, 60.0),
    force=st.one_of(st.none(), st.floats(0.0, 80.0)),
    destination=st.sampled_from(["coffee_table", "desk", "dining_table"]),
)
def test_no_round_repeats_a_correction_of_the_one_before(
    weight: float, limit: float, force: float | None, destination: str
) -> None:
    """Whatever the object's weight and limit and the plan's grip: the corrections
    settle (each field is corrected at most once, and to a different value), and the
    plan ends approved, corrected or rejected for a reason, never for not settling."""
    world = _with_object(weight, limit)
    grab: dict[str, Any] = {"id": "g", "primitive": "grab", "args": ["laptop"]}
    if force is not None:
        grab["parameters"] = {"force_n": force}
    plan = TaskPlan.model_validate(
        {
            "plan_id": "place",
            "actions": [
                {"id": "w", "primitive": "walk_to", "args": ["laptop"]},
                grab,
                {"id": "p", "primitive": "put_on", "args": ["laptop", destination]},
            ],
        }
    )
    outcome = validate(plan, world)
    assert all(c.old != c.new for c in outcome.corrections), outcome.corrections
    fields = [(c.action_id, c.field) for c in outcome.corrections if c.field != "actions"]
    assert len(fields) == len(set(fields)), outcome.corrections
    messages = [c.message for c in outcome.checks if not c.passed]
    assert not any("did not settle" in m or "did not hold" in m for m in messages), messages
    if outcome.verdict == "rejected":
        assert messages
    if outcome.verdict in ("approved", "corrected"):
        assert validate(outcome.corrected_plan or plan, world).verdict == "approved"
