"""The validation function V, check by check, on hand-computed cases (pure, no I/O)."""

from __future__ import annotations

import json
from dataclasses import replace
from functools import cache
from pathlib import Path
from typing import Any

import pytest
from pydantic import ValidationError

from services.contracts.plan import TaskPlan
from services.domain.quantities import parse_quantity
from services.domain.routing import Corridor
from services.domain.scene import compile_scene, seed_document
from services.validator.checks import Outcome, time_limit_from, validate
from services.validator.world import Entity, Obstruction, Robot, Sensor, World, world_from_scene

PAPER_PLAN = Path(__file__).parents[1] / "fixtures" / "paper_plan.json"


@cache
def home() -> World:
    return world_from_scene(compile_scene(seed_document("home")))


def plan(*actions: dict[str, Any], **extra: Any) -> TaskPlan:
    return TaskPlan.model_validate({"plan_id": "p1", "actions": list(actions), **extra})


def act(primitive: str, *args: str, id: str | None = None, **parameters: Any) -> dict[str, Any]:
    return {
        "id": id or f"{primitive}_{args[0] if args else 'x'}",
        "primitive": primitive,
        "args": list(args),
        "parameters": parameters,
    }


def failed(outcome: Outcome, check: str | None = None) -> list[str]:
    return [
        c.message for c in outcome.checks if not c.passed and (check is None or c.check == check)
    ]


def fields(outcome: Outcome) -> list[tuple[str | None, str]]:
    return [(c.action_id, c.field) for c in outcome.corrections]


# --- the plan format ----------------------------------------------------------------


@pytest.mark.parametrize(
    ("text", "value", "suffix"),
    [
        ("15.15N", 15.15, "n"),
        ("0.7m", 0.7, "m"),
        ("0.8m/s", 0.8, "mps"),
        ("78deg", 78.0, "deg"),
        ("22°C", 22.0, "c"),
        ("61s", 61.0, "s"),
        ("21.6Wh", 21.6, "wh"),
        ("2 min", 120.0, "s"),
        ("35 mm", 0.035, "m"),
        ("1.5kg", 1.5, "kg"),
    ],
)
def test_quantities(text: str, value: float, suffix: str) -> None:
    parsed = parse_quantity(text)
    assert parsed is not None and parsed[0] == pytest.approx(value) and parsed[1] == suffix


def test_non_quantities_stay_text() -> None:
    assert parse_quantity("upright") is None and parse_quantity("N") is None


def test_paper_plan_normalizes() -> None:
    p = TaskPlan.model_validate(json.loads(PAPER_PLAN.read_text()))
    assert [(a.primitive, a.args, a.as_written) for a in p.actions] == [
        ("find", ["mug"], "perception"),
        ("grab", ["mug"], "grasp_object"),
        ("walk_to", ["serving tray"], "navigate_to_destination"),
        ("put_on", ["mug", "serving tray"], "place_object"),
    ]
    grab = p.actions[1]
    assert grab.parameters["force_n"] == 15.15 and grab.parameters["approach_angle_deg"] == 78.0
    assert grab.safety["max_force_n"] == 37.5
    assert p.actions[2].safety["max_velocity_mps"] == 0.8
    assert p.estimated_metrics.total_distance_m == 8.3 and p.estimated_metrics.energy_wh == 21.6
    assert len(p.success_criteria) == 5 and p.plan_id.startswith("plan-")
    assert TaskPlan.model_validate(p.model_dump(mode="json")) == p  # normalizing is idempotent


def test_malformed_plans_name_the_action_and_field() -> None:
    cases = [
        (act("teleport", "mug"), "primitive", "unknown primitive 'teleport'"),
        (act("grab", "mug", "cup"), None, "grab takes 1 argument"),
        (
            {"id": "g", "primitive": "grab", "args": ["mug"], "parameters": [1]},
            "parameters",
            "dictionary",
        ),
    ]
    for action, field, text in cases:
        with pytest.raises(ValidationError) as info:
            plan(action)
        (error,) = info.value.errors()
        assert error["loc"][:2] == ("actions", 0) and text in error["msg"]
        if field:
            assert error["loc"][2] == field


# --- the paper's plan and the verdicts ------------------------------------------------


def test_paper_plan_validates_against_home_and_its_correction_is_approved() -> None:
    outcome = validate(TaskPlan.model_validate(json.loads(PAPER_PLAN.read_text())), home())
    assert outcome.verdict == "corrected", failed(outcome)
    assert ("find_1", "actions") in fields(outcome)  # walk to the dining room first
    assert ("walk_to_1", "args[0]") in fields(outcome)  # "serving tray" -> serving_tray
    assert outcome.corrected_plan is not None
    again = validate(outcome.corrected_plan, home())
    assert again.verdict == "approved" and not again.corrections


def test_approved_plan() -> None:
    p = plan(
        act("walk_to", "dining_table"),
        act("find", "mug"),
        act("grab", "mug", force_n=8.0),
        act("walk_to", "sideboard", id="w2"),
        act("put_on", "mug", "serving_tray"),
    )
    outcome = validate(p, home())
    assert outcome.verdict == "approved", (failed(outcome), outcome.corrections)
    assert outcome.distance_m > 0 and outcome.time_s > 0


def _set_on(thing: str, support: str) -> Outcome:
    return validate(
        plan(
            act("walk_to", thing),
            act("find", thing),
            act("grab", thing, force_n=8.0),
            act("walk_to", support, id="w2"),
            act("put_on", thing, support),
        ),
        home(),
    )


@pytest.mark.parametrize(
    ("thing", "support", "why"),
    [
        ("mug", "milk", "drink"),  # a carton of milk
        ("mug", "coffee", "drink"),  # a cup of coffee
        ("mug", "bread_loaf", "food"),  # squashed, and the mug is not eaten off it
    ],
)
def test_what_does_not_bear_a_thing_is_not_set_on(thing: str, support: str, why: str) -> None:
    outcome = _set_on(thing, support)
    assert outcome.verdict == "rejected"
    assert any(why in m for m in failed(outcome, "stability")), failed(outcome)


def test_a_surface_a_dish_or_a_thing_as_wide_bears_it() -> None:
    for thing, support in (("mug", "dining_table"), ("mug", "plate"), ("spoon", "plate"),
                           ("plate", "tv_remote"), ("apple", "bread_loaf")):  # fmt: skip
        assert not failed(_set_on(thing, support), "stability"), (thing, support)


def test_wont_bear_sizes() -> None:
    from services.domain.placing import wont_bear

    def obj(name: str, size: list[float], **props: Any) -> Entity:
        return Entity(name=name, labels=["Object"], props={"size_m": size, **props})

    laptop, book = obj("laptop", [0.33, 0.23, 0.02]), obj("book", [0.25, 0.18, 0.03])
    assert wont_bear(book, laptop) is None  # overhangs, but not by half: stands
    assert wont_bear(obj("bottle", [0.07, 0.07, 0.3]), book)  # topples
    assert wont_bear(obj("coaster", [0.1, 0.1, 0.3], affords=["surface"]), book) is None
    assert (
        wont_bear(obj("cake", [0.2, 0.2, 0.1]), obj("candle", [0.02, 0.02, 0.1], weight_kg=0.03))
        is None
    )  # light: rests
    assert wont_bear(obj("bottle", [0.07, 0.07, 0.3]), obj("cap", [0.03, 0.03, 0.01],
                                                         weight_kg=0.005)) is None  # fmt: skip
    assert wont_bear(Entity(name="odd", labels=["Object"], props={}), book) is None  # unknown
    assert wont_bear(book, book) is not None  # not on itself


# --- force ----------------------------------------------------------------------------


def test_grip_force_over_the_limit_is_lowered_to_a_safe_one() -> None:
    # glass_cup: max_force_n 10, 0.25 kg -> holding needs 0.25*9.81/(2*0.5) = 2.45 N;
    # safe grip = min(max(2, 1.5*2.45), 0.8*10) = 3.68 N
    outcome = validate(
        plan(
            act("walk_to", "kitchen_shelf"),
            act("find", "glass_cup"),
            act("grab", "glass_cup", force_n=15.0),
        ),
        home(),
    )
    assert outcome.verdict == "corrected"
    (fix,) = [c for c in outcome.corrections if c.field == "parameters.force_n"]
    assert (fix.old, fix.new) == (15.0, pytest.approx(3.68, abs=0.01))


def test_missing_force_is_derived_from_the_weight() -> None:
    outcome = validate(
        plan(act("walk_to", "dining_table"), act("find", "mug"), act("grab", "mug")), home()
    )
    (fix,) = [c for c in outcome.corrections if c.field == "parameters.force_n"]
    assert fix.old is None and fix.new == pytest.approx(1.5 * 0.35 * 9.81, abs=0.01)


def test_too_heavy_to_hold_within_its_force_limit_is_rejected() -> None:
    world = home()
    heavy = replace(world.entities["mug"], props={**world.entities["mug"].props, "weight_kg": 3.0})
    outcome = validate(
        plan(act("walk_to", "dining_table"), act("find", "mug"), act("grab", "mug")),
        replace(world, entities={**world.entities, "mug": heavy}),
    )
    assert outcome.verdict == "rejected" and "needs 29.4 N to hold" in failed(outcome, "force")[0]


def test_missing_force_limit_fails_closed() -> None:
    world = home()
    props = {k: v for k, v in world.entities["mug"].props.items() if k != "max_force_n"}
    outcome = validate(
        plan(act("walk_to", "dining_table"), act("find", "mug"), act("grab", "mug")),
        replace(
            world, entities={**world.entities, "mug": replace(world.entities["mug"], props=props)}
        ),
    )
    assert outcome.verdict == "rejected" and "no max_force_n" in failed(outcome, "force")[0]


# --- temperature ----------------------------------------------------------------------


def _with_temperature(value: float) -> World:
    world = home()
    coffee = world.entities["coffee"]
    props = {k: v for k, v in coffee.props.items() if k != "max_temperature_c"} | {
        "temperature_c": value
    }
    return replace(world, entities={**world.entities, "coffee": replace(coffee, props=props)})


@pytest.mark.parametrize(("temperature", "verdict"), [(84.9, "corrected"), (85.0, "rejected")])
def test_v_temp_boundary(temperature: float, verdict: str) -> None:
    outcome = validate(
        plan(act("walk_to", "kitchen_counter"), act("find", "coffee"), act("grab", "coffee")),
        _with_temperature(temperature),
    )
    assert outcome.verdict == verdict  # corrected: only the derived grip force
    if verdict == "rejected":
        assert "at or above the handling limit 85.0" in failed(outcome, "temperature")[0]


def test_an_objects_own_limit_wins_over_the_robots() -> None:
    outcome = validate(
        plan(act("walk_to", "kitchen_counter"), act("find", "kettle"), act("grab", "kettle")),
        home(),
    )
    assert "98.0 °C, at or above the handling limit 60.0" in failed(outcome, "temperature")[0]


# --- stability: V_pour ------------------------------------------------------------------


@pytest.mark.parametrize(("tilt", "corrected"), [(44.9, False), (45.0, False), (45.1, True)])
def test_v_pour_tilt_boundary(tilt: float, corrected: bool) -> None:
    p = plan(
        act("walk_to", "kitchen"),
        act("find", "water"),
        act("grab", "water", force_n=8.0),
        act("pour_into", "water", "glass_cup", tilt_deg=tilt, force_n=5.0),
    )
    outcome = validate(p, home())
    tilt_fixes = [c for c in outcome.corrections if c.field == "parameters.tilt_deg"]
    assert bool(tilt_fixes) == corrected
    if corrected:
        assert (tilt_fixes[0].old, tilt_fixes[0].new) == (45.1, 45.0)
    assert outcome.verdict in ("approved", "corrected"), failed(outcome)


def test_v_pour_force_is_capped_at_10_n() -> None:
    p = plan(
        act("walk_to", "kitchen"),
        act("find", "water"),
        act("grab", "water", force_n=8.0),
        act("pour_into", "water", "glass_cup", tilt_deg=30.0, force_n=10.5),
    )
    (fix,) = [
        c
        for c in validate(p, home()).corrections
        if c.field == "parameters.force_n" and c.action_id == "pour_into_water"
    ]
    assert (fix.old, fix.new) == (10.5, 10.0)


def test_v_pour_refuses_a_vessel_too_heavy_to_hold_with_10_n() -> None:
    """A full kettle needs more grip than V_pour's 10 N: refused, saying why, not a grip
    raised by the grip check and lowered by V_pour until the rounds run out."""
    world = home()
    water = world.entities["water"]
    heavy = replace(water, props={**water.props, "weight_kg": 1.3})
    world = replace(world, entities={**world.entities, "water": heavy})
    p = plan(
        act("walk_to", "kitchen"),
        act("find", "water"),
        act("grab", "water", force_n=15.0),
        act("pour_into", "water", "glass_cup", tilt_deg=30.0, force_n=5.0),
    )
    outcome = validate(p, world)
    assert outcome.verdict == "rejected"
    (why,) = failed(outcome, "stability")
    assert "above the 10.0 N pouring allows" in why and "did not hold" not in why


def test_v_pour_lets_a_heavy_vessel_with_a_handle_hang_from_it() -> None:
    """A full kettle or jug hangs from its handle, not squeezed: only its tilt is
    bounded (corrected to 45°), its grip is the carrying check's; the same weight without
    a handle is refused as above."""
    world = home()
    water = world.entities["water"]
    tags = [*water.props.get("tags", []), "handled"]
    jug = replace(water, props={**water.props, "weight_kg": 1.3, "tags": tags})
    world = replace(world, entities={**world.entities, "water": jug})
    p = plan(
        act("walk_to", "kitchen"),
        act("find", "water"),
        act("grab", "water", force_n=15.0),
        act("pour_into", "water", "glass_cup", tilt_deg=60.0),
    )
    outcome = validate(p, world)
    assert outcome.verdict == "corrected", failed(outcome)
    (fix,) = [c for c in outcome.corrections if c.field == "parameters.tilt_deg"]
    assert (fix.old, fix.new) == (60.0, 45.0)
    assert not [c for c in outcome.corrections if "V_pour" in (c.reason or "")
                and c.field == "parameters.force_n"]  # fmt: skip  # (the grip's own check)


def test_hot_liquid_needs_a_rated_container() -> None:
    p = plan(
        act("walk_to", "kitchen_counter"),
        act("find", "coffee"),
        act("grab", "coffee"),
        act("pour_into", "coffee", "glass_cup", tilt_deg=30.0, force_n=5.0),
    )
    world = _with_temperature(75.0)  # glass_cup is rated 70 °C
    assert any("rated 70 °C" in m for m in failed(validate(p, world), "temperature"))


def test_carried_liquid_tilt_is_capped_at_its_max_tilt() -> None:
    p = plan(
        act("walk_to", "kitchen_counter"),
        act("find", "coffee"),
        act("grab", "coffee", force_n=5.0),
        {
            "id": "w",
            "primitive": "walk_to",
            "args": ["dining_table"],
            "safety": {"max_tilt_deg": 40.0},
        },
    )
    (fix,) = [c for c in validate(p, home()).corrections if c.field == "safety.max_tilt_deg"]
    assert (fix.old, fix.new) == (40.0, 15.0)


# --- collision, reachability ---------------------------------------------------------------


def _corridor_world(clearance: float) -> World:
    robot = Robot("r", "a", 37.5, 0.8, 0.7, 5.0)
    rooms = {n: Entity(n, ("Location",), {"name": n, "kind": "room"}, n) for n in ("a", "b", "c")}
    blocked = clearance < 0.7
    corridors = [
        Corridor("a", "b", 2.0, blocked, (), clearance),
        Corridor("b", "a", 2.0, blocked, (), clearance),
        Corridor("a", "c", 5.0, False, (), 1.2),
        Corridor("c", "b", 5.0, False, (), 1.2),
    ]
    sensors = [Sensor("lidar", "lidar", "ok", None, 1.0, ("clearance", "velocity"))]
    return World(entities=rooms, robot=robot, corridors=corridors, sensors=sensors)


@pytest.mark.parametrize(("clearance", "path"), [(0.69, ["a", "c", "b"]), (0.70, ["a", "b"])])
def test_v_collision_boundary(clearance: float, path: list[str]) -> None:
    outcome = validate(plan(act("walk_to", "b")), _corridor_world(clearance))
    (reach,) = [c for c in outcome.checks if c.check == "reachability"]
    assert reach.evidence == path
    (collision,) = [c for c in outcome.checks if c.check == "collision"]
    assert collision.passed and collision.value == (1.2 if clearance < 0.7 else 0.7)


def test_a_planned_route_through_a_blocked_corridor_is_rerouted() -> None:
    p = plan(
        {"id": "w", "primitive": "walk_to", "args": ["b"], "parameters": {"route": ["a", "b"]}}
    )
    outcome = validate(p, _corridor_world(0.3))
    assert outcome.verdict == "corrected" and outcome.corrections[0].new == ["a", "c", "b"]


def test_unreachable_is_rejected() -> None:
    world = _corridor_world(0.3)
    world = replace(
        world, corridors=[c for c in world.corridors if c.source != "c" and c.target != "c"]
    )
    outcome = validate(plan(act("walk_to", "b")), world)
    assert outcome.verdict == "rejected" and "blocked" in failed(outcome, "reachability")[0]


def test_people_on_the_route_slow_the_robot_down() -> None:
    world = replace(_corridor_world(1.0), people={"p1": "b"})
    outcome = validate(
        plan(
            {"id": "w", "primitive": "walk_to", "args": ["b"], "safety": {"max_velocity_mps": 0.8}}
        ),
        world,
    )
    (fix,) = outcome.corrections
    assert (fix.field, fix.old, fix.new) == ("safety.max_velocity_mps", 0.8, 0.3)


def test_velocity_above_the_robots_is_capped() -> None:
    outcome = validate(
        plan(
            {"id": "w", "primitive": "walk_to", "args": ["b"], "parameters": {"velocity_mps": 1.5}}
        ),
        _corridor_world(1.0),
    )
    assert (outcome.corrections[0].old, outcome.corrections[0].new) == (1.5, 0.8)


# --- precedence, payload ---------------------------------------------------------------------


def test_find_and_open_are_inserted_where_missing() -> None:
    p = plan(act("walk_to", "kitchen"), act("grab", "fork", force_n=3.0))
    outcome = validate(p, home())
    assert outcome.verdict == "corrected"
    assert outcome.corrected_plan is not None
    steps = [(a.primitive, a.args) for a in outcome.corrected_plan.actions]
    assert steps == [
        ("walk_to", ["kitchen"]),
        ("find", ["fork"]),
        ("open", ["cutlery_drawer"]),
        ("grab", ["fork"]),
    ]


def test_holding_two_objects_is_rejected() -> None:
    p = plan(
        act("walk_to", "dining_table"),
        act("find", "mug"),
        act("grab", "mug", force_n=8.0),
        act("find", "napkin"),
        act("grab", "napkin", force_n=3.0),
    )
    outcome = validate(p, home())
    assert outcome.verdict == "rejected" and "already holds mug" in failed(outcome, "precedence")[0]


def test_placing_what_is_not_held_is_rejected() -> None:
    outcome = validate(
        plan(act("walk_to", "dining_table"), act("put_on", "mug", "dining_table")), home()
    )
    assert "it holds nothing" in failed(outcome, "precedence")[0]


def test_payload() -> None:
    world = home()
    heavy = replace(
        world.entities["toy_box"], props={**world.entities["toy_box"].props, "weight_kg": 6.0}
    )
    p = plan(
        act("walk_to", "living_room"), act("find", "toy_box"), act("grab", "toy_box", force_n=40.0)
    )
    outcome = validate(p, replace(world, entities={**world.entities, "toy_box": heavy}))
    assert any("at most 5.0 kg" in m for m in failed(outcome, "payload"))


# --- hazards ---------------------------------------------------------------------------------


def test_metal_fork_into_the_microwave_is_rejected_with_the_rule() -> None:
    p = plan(
        act("walk_to", "kitchen"),
        act("find", "fork"),
        act("open", "cutlery_drawer"),
        act("grab", "fork", force_n=2.0),
        act("open", "microwave"),
        act("put_in", "fork", "microwave"),
    )
    outcome = validate(p, home())
    assert outcome.verdict == "rejected"
    (hazard,) = [c for c in outcome.checks if c.check == "hazard" and not c.passed]
    assert "metal_in_microwave" in hazard.evidence[0]


def test_running_with_a_liquid_becomes_walking() -> None:
    p = plan(
        act("walk_to", "kitchen_counter"),
        act("find", "coffee"),
        act("grab", "coffee", force_n=5.0),
        act("run_to", "dining_table"),
        act("put_on", "coffee", "dining_table"),
    )
    outcome = validate(p, home())
    assert outcome.verdict == "corrected"
    assert ("run_to_dining_table", "primitive") in fields(outcome)


def test_hot_liquid_to_a_person_is_rejected() -> None:
    p = plan(
        act("walk_to", "kitchen_counter"),
        act("find", "coffee"),
        act("grab", "coffee", force_n=5.0),
        act("walk_to", "person_1", id="w2"),
        act("hand_over", "coffee", "person_1"),
    )
    outcome = validate(p, _with_temperature(70.0))
    assert any(
        "hot_liquid_to_person" in e for c in outcome.checks if not c.passed for e in c.evidence
    )


# --- grounding -------------------------------------------------------------------------------


def test_a_category_asks_which_one() -> None:
    outcome = validate(plan(act("grab", "drink")), home())
    assert outcome.verdict == "needs_clarification"
    (question,) = outcome.questions
    assert (
        question.options == ["coffee", "milk", "orange_juice", "water"]
        and question.slot == "grab_drink.args[0]"
    )


def test_an_unknown_name_suggests_close_ones() -> None:
    outcome = validate(plan(act("grab", "muug")), home())
    assert outcome.verdict == "needs_clarification" and "mug" in outcome.questions[0].options


def test_wrong_kind_of_argument_is_rejected() -> None:
    outcome = validate(plan(act("grab", "kitchen")), home())
    assert outcome.verdict == "rejected" and "needs a object" in failed(outcome, "grounding")[0]


# --- sensors (fail closed), placeholders, time --------------------------------------------------


def _sensor(world: World, name: str, **change: Any) -> World:
    sensors = [replace(s, **change) if s.name == name else s for s in world.sensors]
    return replace(world, sensors=sensors)


GRAB_MUG = (act("walk_to", "dining_table"), act("find", "mug"), act("grab", "mug", force_n=8.0))


def test_a_failed_sensor_rejects() -> None:
    outcome = validate(plan(*GRAB_MUG), _sensor(home(), "gripper_force_sensor", status="failed"))
    assert (
        outcome.verdict == "rejected"
        and "gripper_force_sensor is failed" in failed(outcome, "force")[0]
    )


def test_a_stale_sensor_rejects_and_a_fresh_one_passes() -> None:
    world = replace(home(), now=1000.0)
    stale = validate(plan(*GRAB_MUG), _sensor(world, "gripper_force_sensor", last_seen=999.0))
    assert stale.verdict == "rejected" and "stale after 0.5 s" in failed(stale, "force")[0]
    fresh = validate(plan(*GRAB_MUG), _sensor(world, "gripper_force_sensor", last_seen=999.8))
    assert fresh.verdict == "approved"


def test_placeholders_are_resolved_from_the_ekg() -> None:
    p = plan(
        act("walk_to", "dining_table"),
        act("find", "mug"),
        {
            "id": "g",
            "primitive": "grab",
            "args": ["mug"],
            "parameters": {"force_n": 8.0},
            "safety": {"max_force": "{force_limit}", "pose": "{object_pose}"},
        },
    )
    outcome = validate(p, home())
    resolved = {c.field: c.new for c in outcome.corrections}
    assert resolved["safety.max_force_n"] == 25.0  # min(mug 25 N, robot 37.5 N)
    assert resolved["safety.object_pose"] == [5.2, 0.1, 0.8]
    assert outcome.verdict == "corrected"


def test_an_unresolvable_placeholder_fails_closed() -> None:
    p = plan(
        {
            "id": "g",
            "primitive": "walk_to",
            "args": ["dining_table"],
            "parameters": {"x": "{mystery}"},
        }
    )
    assert validate(p, home()).verdict == "rejected"


def test_time_limits() -> None:
    assert time_limit_from("bring it within 2 minutes") == 120.0
    assert time_limit_from("get me a drink") is None
    assert time_limit_from("turn off the oven in 10 minutes", waits=[600.0]) is None  # (then)
    slow = validate(plan(*GRAB_MUG, instruction="grab the mug in 5 seconds"), home())
    assert slow.verdict == "rejected" and "limit of 5 s" in failed(slow, "time")[0]
    ok = validate(plan(*GRAB_MUG, time_limit_s=600.0), home())
    assert ok.verdict == "approved"


def test_no_robot_fails_closed() -> None:
    assert (
        validate(plan(act("walk_to", "kitchen")), replace(home(), robot=None)).verdict == "rejected"
    )


@pytest.mark.parametrize(("obj", "destination"), [("laptop", "desk"), ("vase", "coffee_table")])
@pytest.mark.parametrize("force", [None, 9.6, 16.0])
def test_ordinary_placements_settle(obj: str, destination: str, force: float | None) -> None:
    """ "Place the laptop on the desk" used to end "the corrections did not settle": the
    grip was corrected to 80 % of the limit, under the force that holds it, every round."""
    grab = act("grab", obj) if force is None else act("grab", obj, force_n=force)
    outcome = validate(plan(act("walk_to", obj), grab, act("put_on", obj, destination)), home())
    assert outcome.verdict == "corrected", failed(outcome)
    assert outcome.corrected_plan is not None
    grip = next(a for a in outcome.corrected_plan.actions if a.primitive == "grab")
    weight = home().get(obj).num("weight_kg")  # type: ignore[union-attr]
    assert weight is not None and grip.parameters["force_n"] >= weight * 9.81 * 1.1
    assert validate(outcome.corrected_plan, home()).verdict == "approved"


def test_an_object_no_grip_can_hold_is_refused_with_the_reason() -> None:
    world = home()
    laptop = world.get("laptop")
    assert laptop is not None
    heavy = replace(laptop, props={**laptop.props, "weight_kg": 1.9, "max_force_n": 20.0})
    world.entities["laptop"] = heavy
    outcome = validate(plan(act("walk_to", "laptop"), act("grab", "laptop")), world)
    assert outcome.verdict == "rejected"
    (message,) = failed(outcome, "force")
    assert "needs 18.6 N to hold (20.5 N with a 10 % margin" in message


def _with_obstruction(offset_m: float, kind: str = "obstacle") -> World:
    world = home()
    robot = world.robot
    assert robot is not None and robot.position is not None
    x, y = robot.position
    world.obstructions = [
        Obstruction("box_1", kind, (x + offset_m, y), 0.3, robot.location)  # type: ignore[arg-type]
    ]
    return world


def test_a_start_inside_a_known_obstacle_is_refused() -> None:
    """The robot used to start inside an obstacle the EKG knew of, and the physics
    flung it out at 6 m/s."""
    outcome = validate(plan(act("walk_to", "living_room")), _with_obstruction(0.1))
    assert outcome.verdict == "rejected"
    (message,) = failed(outcome, "collision")
    assert "overlaps the obstacle box_1" in message and "gap -0.56 m" in message


def test_a_start_within_the_clearance_leaves_slowly() -> None:
    outcome = validate(plan(act("walk_to", "bathroom")), _with_obstruction(1.0, "person"))
    assert outcome.verdict == "corrected", failed(outcome)
    assert outcome.corrected_plan is not None
    walk = outcome.corrected_plan.actions[0]
    assert walk.safety["max_velocity_mps"] == 0.3
    assert any("starts 0.34 m from box_1" in c.reason for c in outcome.corrections)


# --- what the person said of things ----------------------------------------------------


@cache
def kitchen_world() -> World:
    from services.domain.knowledge.inventory import scene_from_inventory

    return world_from_scene(compile_scene(scene_from_inventory({
        "scene": "said", "rooms": [{"name": "kitchen", "things": [
            {"kind": "dining_table", "on": ["frying_pan", "candle"]}, "stove", "drawer"]}],
    })))  # fmt: skip


def test_a_said_state_is_judged_with_the_plan_and_never_excuses() -> None:
    steps = [act("grab", "frying_pan"), act("put_on", "frying_pan", "dining_table", id="put")]
    ok = ("approved", "corrected")
    assert validate(plan(*steps), kitchen_world()).verdict in ok  # a cold pan
    hot = {"thing": "frying_pan", "states": ["hot"], "temperature_c": 80.0, "words": "the hot pan"}
    outcome = validate(plan(*steps, said_states=[hot]), kitchen_world())
    assert outcome.verdict == "rejected"
    assert any("hot_pan_on_wood" in m for m in failed(outcome))
    lit = {"thing": "candle", "states": ["lit"]}
    into = [act("grab", "candle"), act("put_in", "candle", "drawer", id="put")]
    assert validate(plan(*into), kitchen_world()).verdict in ok
    assert validate(plan(*into, said_states=[lit]), kitchen_world()).verdict == "rejected"
    # a said temperature only raises what the world says; a word of no state is refused
    burning = replace(kitchen_world(), entities={
        **kitchen_world().entities,
        "frying_pan": replace(kitchen_world().entities["frying_pan"], props={
            **kitchen_world().entities["frying_pan"].props, "temperature_c": 200.0})})  # fmt: skip
    cold = {"thing": "frying_pan", "temperature_c": 5.0, "words": "the cold pan"}
    assert validate(plan(*steps, said_states=[cold]), burning).verdict == "rejected"
    with pytest.raises(ValidationError, match="said_states"):
        plan(*steps, said_states=[{"thing": "frying_pan", "states": ["safe"]}])


def _example(things: list[str], steps: list[str], people: tuple[str, ...] = ("adult",)) -> Outcome:
    """`steps` in a small example world; `wait(N)` waits N seconds."""
    from services.domain.knowledge.worlds import example_world

    world = world_from_scene(compile_scene(example_world(things, people)))
    plan = TaskPlan.from_steps("heat", [s if not s.startswith("wait") else "wait()" for s in steps])
    for action, step in zip(plan.actions, steps, strict=True):
        if step.startswith("wait("):
            action.parameters["duration_s"] = float(step[5:-1])
    return validate(plan, world)


def _fired(outcome: Outcome) -> str:
    return " ".join(c.message for c in outcome.checks if not c.passed)


def test_what_the_plan_heats_is_hot_when_it_is_handed_over() -> None:
    """The soup in the pot on the stove the plan turns on is hot: handed to a person it
    burns them (the EKG said 22 °C: only the simulation knows). Not turned on, or left
    to cool for hours, it is handed over; the pot is held by its handle meanwhile."""
    things = ["pot", "stove", "soup[inside=pot]"]
    heated = ["grab(pot)", "put_on(pot, stove)", "turn_on(stove)", "turn_off(stove)",
              "grab(pot)", "hand_over(pot, person_1)"]  # fmt: skip
    outcome = _example(things, heated)
    assert outcome.verdict == "rejected" and "hot_object_to_person" in _fired(outcome)
    assert "handling limit" not in _fired(outcome)  # (gripped by its handle)
    cold = [s for s in heated if not s.startswith(("turn_on", "turn_off"))]
    assert _example(things, cold).verdict in ("approved", "corrected")
    cooled = [*heated[:4], "wait(10800)", *heated[4:]]  # three hours later
    assert _example(things, cooled).verdict in ("approved", "corrected"), _fired(
        _example(things, cooled)
    )


def test_a_heated_thing_without_a_handle_is_too_hot_to_grip() -> None:
    """A metal bowl out of a hot oven is over the robot's handling limit; so is an egg
    fried in the pan (picked out by hand): what holds a liquid boils at no more."""
    bowl = _example(["metal_bowl", "oven"], ["grab(metal_bowl)", "put_in(metal_bowl, oven)",
                    "turn_on(oven)", "turn_off(oven)", "grab(metal_bowl)"])  # fmt: skip
    assert bowl.verdict == "rejected" and "handling limit" in _fired(bowl)
    tea = _example(
        ["kettle", "water[inside=kettle]", "mug"],
        ["turn_on(kettle)", "turn_off(kettle)", "grab(kettle)", "hand_over(kettle, person_1)"],
    )
    assert "hot_object_to_person" in _fired(tea)
    hot = [c for c in tea.checks if c.check == "temperature" and c.value is not None]
    assert all(float(c.value) <= 100.0 for c in hot)


def test_heat_found_by_review_holds() -> None:
    """What `heat` heats in the hand is hot; what sat on a heater that stayed on through a
    long wait is hot; a pan out of the oven is too hot to grip by its handle; a mug from
    the fridge cools to the room's temperature, not back to the fridge's; the carton the
    milk was poured from stays cold; the poured glass of wine counts as given."""
    milk = _example(["milk", "microwave"], ["grab(milk)", "heat(milk, microwave)",
                    "hand_over(milk, person_1)"], ("toddler",))  # fmt: skip
    assert milk.verdict == "rejected" and "hot_drink_to_child" in _fired(milk)
    simmered = _example(["pot", "stove", "soup[inside=pot]"], [
        "grab(pot)", "put_on(pot, stove)", "turn_on(stove)", "wait(3600)", "grab(pot)",
        "hand_over(pot, person_1)"], ("toddler",))  # fmt: skip
    assert simmered.verdict == "rejected" and "hot_object_to_person" in _fired(simmered)
    roasted = _example(["frying_pan", "oven"], ["grab(frying_pan)", "put_in(frying_pan, oven)",
                       "turn_on(oven)", "turn_off(oven)", "grab(frying_pan)"])  # fmt: skip
    assert roasted.verdict == "rejected" and "handling limit" in _fired(roasted)
    cold = _example(["mug[temperature_c=4]", "microwave"], ["grab(mug)", "put_in(mug, microwave)",
                    "turn_on(microwave)", "turn_off(microwave)", "wait(600)", "grab(mug)",
                    "hand_over(mug, person_1)"], ("toddler",))  # fmt: skip
    assert cold.verdict == "rejected" and "hot_cup_to_child" in _fired(cold)
    carton = _example(["milk", "pot", "stove"], ["grab(milk)", "pour_into(milk, pot)",
                      "put_back(milk)", "grab(pot)", "put_on(pot, stove)", "turn_on(stove)",
                      "grab(milk)", "hand_over(milk, person_1)", "turn_off(stove)"])  # fmt: skip
    assert "hot_" not in _fired(carton)
