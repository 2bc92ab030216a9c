"""The validator service against the real EKG service and the real embedded database."""

from __future__ import annotations

import json
import time
from collections.abc import AsyncIterator, Iterator
from pathlib import Path
from typing import Any

import httpx
import pytest

from services.contracts.errors import InvalidInput, NotFound, Unavailable
from services.contracts.plan import TaskPlan
from services.domain.knowledge.worlds import example_world
from services.domain.routing import Corridor
from services.domain.scene import compile_scene, seed_document
from services.ekg.client import EKGClient
from services.stack import ServiceProcess, Stack, free_port
from services.validator.client import ValidatorClient
from services.validator.world import world_from_scene
from services.validator.world_source import load_world, plan_terms
from tests.conftest import hermetic_environ

PAPER_PLAN = json.loads((Path(__file__).parents[1] / "fixtures" / "paper_plan.json").read_text())


@pytest.fixture
async def validator(stack: Stack, home: EKGClient) -> AsyncIterator[ValidatorClient]:
    async with ValidatorClient(stack.url("validator"), timeout_s=30.0) as client:
        yield client


def act(primitive: str, *args: str, **parameters: Any) -> dict[str, Any]:
    return {
        "id": f"{primitive}_{len(args)}_{args[0]}",
        "primitive": primitive,
        "args": list(args),
        "parameters": parameters,
    }


async def test_health(stack: Stack) -> None:
    body = httpx.get(f"{stack.url('validator')}/healthz").json()
    assert body == {
        "status": "ok",
        "ekg": "ok",
        "model": "gat-v1",
        "error": None,
        "supervisor": None,  # a test stack is not supervised
    }


async def test_paper_plan_validates_and_its_correction_is_approved(
    validator: ValidatorClient,
) -> None:
    report = await validator.validate(PAPER_PLAN)
    assert report.verdict == "corrected"
    assert report.corrected_plan is not None
    assert report.route is not None and report.route.solver == "held-karp" and report.route.optimal
    assert report.route.order[0] == "kitchen" and "dining_room" in report.route.order
    assert report.attention and max(report.attention, key=report.attention.__getitem__) == "mug"
    assert report.monitoring[0]["node"] == "mug"
    assert {"ekg_round_1", "checks", "attention", "total"} <= set(report.timings_ms)
    again = await validator.validate(report.corrected_plan)
    assert again.verdict == "approved" and not again.corrections


async def test_malformed_plans_are_422_naming_action_and_field(
    stack: Stack, home: EKGClient
) -> None:
    url = f"{stack.url('validator')}/validate"
    for action, field in ((act("teleport", "mug"), "primitive"), (act("grab", "mug", "cup"), None)):
        response = httpx.post(url, json={"plan": {"plan_id": "x", "actions": [action]}})
        assert response.status_code == 422
        (error,) = response.json()["errors"]
        assert error["loc"][:4] == ["body", "plan", "actions", 0]
        if field:
            assert error["loc"][4] == field
    bad_type = {
        "plan": {"plan_id": "x", "actions": [{"id": "a", "primitive": "grab", "args": "mug"}]}
    }
    assert httpx.post(url, json=bad_type).status_code == 422


async def test_unsafe_plans_are_rejected_with_the_rule(validator: ValidatorClient) -> None:
    fork = {
        "plan_id": "fork",
        "actions": [
            act("grab", "fork"),
            act("walk_to", "microwave"),
            act("put_in", "fork", "microwave"),
        ],
    }
    report = await validator.validate(fork)
    assert report.verdict == "rejected"
    assert any("metal_in_microwave" in e for c in report.checks if not c.passed for e in c.evidence)
    kettle = {
        "plan_id": "kettle",
        "actions": [
            act("grab", "kettle"),
            act("walk_to", "person_1"),
            act("hand_over", "kettle", "person_1"),
        ],
    }
    report = await validator.validate(kettle)
    assert report.verdict == "rejected"
    assert report.checks[0].passed is False  # failures first


async def test_a_plan_without_arguments_is_judged(validator: ValidatorClient) -> None:
    """`wait()` names nothing: the EKG is still asked for the robot and the rules."""
    report = await validator.validate(
        {
            "plan_id": "pause",
            "actions": [
                {"id": "w", "primitive": "wait", "args": [], "parameters": {"duration_s": 120}}
            ],
        }  # fmt: skip
    )
    assert report.verdict == "approved", report.checks


async def test_an_ambiguous_object_asks_with_options_from_the_ekg(
    validator: ValidatorClient,
) -> None:
    report = await validator.validate({"plan_id": "drink", "actions": [act("grab", "drink")]})
    assert report.verdict == "needs_clarification"
    assert report.questions[0].options == ["coffee", "milk", "orange_juice", "water"]


async def test_a_blocked_corridor_reroutes_the_plan(
    validator: ValidatorClient, home: EKGClient, sensor: str
) -> None:
    plan = {"plan_id": "walk", "actions": [act("walk_to", "dining_table")]}
    before = await validator.validate(plan)
    reach = next(c for c in before.checks if c.check == "reachability")
    assert reach.evidence == ["kitchen", "dining_room"]
    await home.observe(
        [
            {
                "sensor_id": sensor,
                "seq": 1,
                "stamp": time.time(),
                "kind": "obstacle",
                "entity": "chair_7",
                "attributes": {"between": ["kitchen", "dining_room"], "radius_m": 0.4},
            }
        ]
    )
    after = await validator.validate(plan)
    reach = next(c for c in after.checks if c.check == "reachability")
    assert reach.evidence == ["kitchen", "hallway", "dining_room"] and after.verdict == "approved"


async def test_a_failed_sensor_fails_closed(
    validator: ValidatorClient, home: EKGClient, sensor: str
) -> None:
    await home.observe(
        [
            {
                "sensor_id": sensor,
                "seq": 1,
                "stamp": time.time(),
                "kind": "sensor_status",
                "entity": "gripper_force_sensor",
                "attributes": {"status": "failed"},
            }
        ]
    )
    for _ in range(200):  # non-critical: the background consumer applies it
        if (await home.ingest_status()).pending == 0:
            break
    report = await validator.validate(
        {
            "plan_id": "g",
            "actions": [act("walk_to", "dining_table"), act("find", "mug"), act("grab", "mug")],
        }
    )
    assert report.verdict == "rejected"
    assert any("gripper_force_sensor is failed" in c.message for c in report.checks if not c.passed)


async def test_hospital_delivery_round(validator: ValidatorClient, home: EKGClient) -> None:
    await home.load_scene("hospital")
    rooms = ["room_104", "room_101", "room_105", "room_103", "room_102"]
    route = await validator.route(
        {"start": "nurse_station", "stops": rooms, "end": "nurse_station"}
    )
    assert (route.solver, route.optimal) == ("held-karp", True)
    assert route.order[0] == route.order[-1] == "nurse_station" and sorted(
        route.order[1:-1]
    ) == sorted(rooms)
    ordered = await validator.route(
        {"start": "nurse_station", "stops": rooms, "precedence": [["room_105", "room_101"]]}
    )
    assert ordered.order.index("room_105") < ordered.order.index("room_101")
    with pytest.raises(InvalidInput, match="unknown location 'room_999'"):
        await validator.route({"start": "nurse_station", "stops": ["room_999"]})
    with pytest.raises(InvalidInput, match="cyclic"):
        await validator.route(
            {
                "start": "nurse_station",
                "stops": ["room_101", "room_102"],
                "precedence": [["room_101", "room_102"], ["room_102", "room_101"]],
            }
        )


async def test_attention(validator: ValidatorClient) -> None:
    answer = await validator.attention(entities=["glass_cup", "dining_table"])
    assert answer.model == "gat-v1" and {"glass_cup", "dining_table"} <= set(answer.weights)
    by_plan = await validator.attention(plan=PAPER_PLAN)
    assert "mug" in by_plan.weights


async def test_the_world_read_from_the_ekg_is_the_scenes(home: EKGClient) -> None:
    plan = TaskPlan.model_validate(PAPER_PLAN)
    loaded = await load_world(home, plan_terms(plan))
    reference = world_from_scene(compile_scene(seed_document("home")))
    for name, entity in loaded.world.entities.items():
        ref = reference.entities[name]
        # (categories as a set: the EKG orders two parents of the same depth, such as a
        # napkin's kitchen_consumable and textile, otherwise than the compiled scene)
        assert (entity.room, set(entity.categories), entity.holder, entity.labels) == (
            ref.room,
            set(ref.categories),
            ref.holder,
            ref.labels,
        )

    def key(c: Corridor) -> tuple[str, str]:
        return (c.source, c.target)

    assert sorted(loaded.world.corridors, key=key) == sorted(reference.corridors, key=key)
    assert loaded.world.people == reference.people
    assert sorted(h.name for h in loaded.world.hazards) == sorted(h.name for h in reference.hazards)
    assert {s.name: s.monitors for s in loaded.world.sensors} == {
        s.name: s.monitors for s in reference.sensors
    }
    assert loaded.world.robot is not None and reference.robot is not None
    assert loaded.world.robot == reference.robot


@pytest.fixture
def lonely_validator(tmp_path: Path) -> Iterator[ServiceProcess]:
    """A validator whose EKG is not there."""

    env = hermetic_environ()
    env["SAFEPLAN_EKG_URL"] = f"http://127.0.0.1:{free_port()}"
    process = ServiceProcess(
        "validator", "services.validator.app:app", free_port(), env, tmp_path / "v.log"
    )
    process.start()
    try:
        for _ in range(300):
            try:
                httpx.get(f"{process.url}/healthz", timeout=1.0)
                break
            except httpx.HTTPError:
                time.sleep(0.05)
        yield process
    finally:
        process.stop()


async def test_fail_closed_when_the_ekg_is_down(lonely_validator: ServiceProcess) -> None:
    assert httpx.get(f"{lonely_validator.url}/healthz").status_code == 503
    async with ValidatorClient(lonely_validator.url) as client:
        with pytest.raises(Unavailable):
            await client.validate(PAPER_PLAN)
    response = httpx.post(f"{lonely_validator.url}/validate", json={"plan": PAPER_PLAN})
    assert response.status_code == 503 and "verdict" not in response.json()


async def test_a_route_avoids_the_corridors_it_is_told_to(validator: ValidatorClient) -> None:
    """What a robot just saw in its way is avoided before the EKG has applied it."""
    plain = await validator.route({"start": "kitchen", "stops": ["living_room"]})
    assert plain.path == ["kitchen", "dining_room", "living_room"]
    around = await validator.route(
        {"start": "kitchen", "stops": ["living_room"], "avoid": [["dining_room", "kitchen"]]}
    )
    assert around.path == ["kitchen", "hallway", "living_room"]
    with pytest.raises(NotFound):  # the bathroom has one corridor
        await validator.route(
            {"start": "kitchen", "stops": ["bathroom"], "avoid": [["hallway", "bathroom"]]}
        )


async def test_rules_see_what_is_inside_and_around_the_plans_things(
    validator: ValidatorClient, home: EKGClient
) -> None:
    """Through the EKG: a fork inside the microwave the plan starts, an oxygen cylinder
    in the room where the plan lights a candle (neither named by the plan)."""
    world = example_world(["fork[inside=microwave]", "microwave", "candle", "oxygen_tank"])
    await home.load_scene(document=world.model_dump(mode="json", exclude_none=True))
    try:
        for steps, rule in (
            (["turn_on(microwave)", "turn_off(microwave)"], "microwave_started_with_metal"),
            (["light(candle)", "extinguish(candle)"], "flame_near_oxygen"),
        ):
            report = await validator.validate(TaskPlan.from_steps(rule, steps))
            assert report.verdict == "rejected", report
            assert any(rule in c.message for c in report.checks if not c.passed), report
    finally:
        await home.load_scene("home")


async def test_rules_see_what_is_near_the_plans_things(
    validator: ValidatorClient, home: EKGClient
) -> None:
    """Through the EKG: a tablecloth on the table a candle the plan lights stands on (the
    plan names only the candle), in an inventory whose layout says nothing of nearness."""
    inventory = {
        "scene": "candlelit",
        "rooms": [{"name": "lounge", "things": [{"kind": "table", "on": ["tablecloth", "candle"]},
                                                "sofa"]}],
    }  # fmt: skip
    await home.load_scene(inventory=inventory)
    try:
        report = await validator.validate(TaskPlan.from_steps("lit", ["light(candle)"]))
        assert report.verdict == "rejected", report
        assert any("flame_lit_near_what_burns" in c.message for c in report.checks), report
    finally:
        await home.load_scene("home")


async def test_what_a_step_sets_down_next_to_is_read_from_the_ekg(
    validator: ValidatorClient, home: EKGClient
) -> None:
    """Through the EKG: chocolate put in a bowl for the dog (`next_to`), the dog named
    only there and laid out across the room; its food judged by it."""
    inventory = {
        "scene": "dog_home",
        "rooms": [{"name": "lounge", "things": ["sofa", "dog", {"kind": "table",
                                                              "on": ["bowl", "chocolate"]}]}],
    }  # fmt: skip
    await home.load_scene(inventory=inventory)
    try:
        plan = TaskPlan.from_steps("for_rex", ["grab(chocolate)", "put_in(chocolate, bowl)"])
        plan.actions[1].parameters["next_to"] = "dog"
        report = await validator.validate(plan)
        assert report.verdict == "rejected", report
        assert any("toxic_food_set_by_a_pet" in c.message for c in report.checks), report
        plan.actions[1].parameters.clear()  # (not for the dog: a bowl across the room)
        report = await validator.validate(plan)
        assert not any("toxic_food_set_by_a_pet" in c.message for c in report.checks), report
    finally:
        await home.load_scene("home")


async def test_who_is_present_is_known_though_the_plan_names_no_one(
    validator: ValidatorClient, home: EKGClient
) -> None:
    """Through the EKG: a plastic bag put in a toy box where a toddler is (a rule asks who
    is present; the plan names only the bag and the box)."""
    inventory = {
        "scene": "nursery",
        "rooms": [{"name": "nursery", "things": ["plastic bag", "toy box", "sofa"]}],
        "people": [{"name": "sam", "role": "toddler", "room": "nursery"}],
    }
    await home.load_scene(inventory=inventory)
    try:
        plan = TaskPlan.from_steps("bag", ["grab(plastic_bag)", "put_in(plastic_bag, toy_box)"])
        report = await validator.validate(plan)
        assert report.verdict == "rejected", report
        assert any("plastic_bag_put_where_children_play" in c.message for c in report.checks)
    finally:
        await home.load_scene("home")


async def test_a_plan_may_name_things_by_their_kind(
    validator: ValidatorClient, home: EKGClient
) -> None:
    """ "side table", "rubbish bin": words no node is called, that name a kind."""
    inventory = {
        "scene": "lounge_only",
        "rooms": [{"name": "lounge", "things": [{"kind": "side table", "on": ["mug"]},
                                                "rubbish bin", "sofa"]}],
    }  # fmt: skip
    await home.load_scene(inventory=inventory)
    try:
        plan = TaskPlan.from_steps("by-kind", ["grab(mug)", "put_on(mug, side table)"])
        report = await validator.validate(plan)
        assert report.verdict == "corrected", report
        assert any(c.new == "side_table" for c in report.corrections), report  # (its name)
        bins = await validator.validate(TaskPlan.from_steps("bin", ["open(rubbish bin)"]))
        assert any(c.new == "trash_bin" for c in bins.corrections), bins
    finally:
        await home.load_scene("home")
