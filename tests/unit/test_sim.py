"""The PyBullet world and the executor without any service: real physics, a route
function standing in for the validator's `/route` (the same Dijkstra over the scene)."""

from __future__ import annotations

import math
from typing import Any

import pytest

from services.bridge.execution import Execution, Hooks, ObstacleCommand, Runner
from services.bridge.sim import SimWorld
from services.contracts.bridge import FaultSpec, Telemetry
from services.contracts.errors import NotFound
from services.contracts.plan import TaskPlan
from services.contracts.validator import ValidationReport
from services.domain.routing import Corridor, shortest_route
from services.domain.scene import SceneDocument, seed_document


def routes(world: SimWorld) -> Any:
    corridors = [
        Corridor(a, b, c.distance_m)
        for c in world.doc.corridors
        for a, b in (c.between, reversed(c.between))
    ]

    def route(start: str, goal: str, avoid: list[list[str]]) -> list[str] | None:
        closed = {frozenset(pair) for pair in avoid}
        open_ = [c for c in corridors if frozenset((c.source, c.target)) not in closed]
        try:
            return shortest_route(open_, start, goal).path
        except NotFound:
            return None

    return route


def run(actions: list[dict[str, Any]]) -> tuple[Execution, SimWorld, list[Telemetry]]:
    world = SimWorld(seed_document("home"))
    plan = TaskPlan.model_validate({"plan_id": "unit", "actions": actions})
    report = ValidationReport.model_construct(verdict="approved")
    execution = Execution("exec-unit", plan, report, time_scale=0.0)
    seen: list[Telemetry] = []
    hooks = Hooks(route=routes(world), publish=seen.append, finished=lambda _e: None)
    Runner(execution, world, hooks).run()
    return execution, world, seen  # the caller closes the world


def act(i: int, primitive: str, *args: str, **parameters: Any) -> dict[str, Any]:
    return {
        "id": f"{primitive}_{i}",
        "primitive": primitive,
        "args": list(args),
        "parameters": parameters,
    }


@pytest.fixture(scope="module")
def mug_run() -> tuple[Execution, SimWorld, list[Telemetry]]:
    """The paper's plan: the mug from the dining table onto the serving tray."""
    ex, world, seen = run([
        act(1, "walk_to", "mug"), act(2, "find", "mug"), act(3, "grab", "mug", force_n=5.15),
        act(4, "walk_to", "serving_tray"), act(5, "put_on", "mug", "serving_tray"),
    ])  # fmt: skip
    yield ex, world, seen
    world.close()


def test_the_world_has_the_scene_in_it() -> None:
    world = SimWorld(seed_document("home"))
    try:
        for _ in range(30):
            world.step()
        x, y, z = world.position("mug")
        assert (x, y) == pytest.approx((5.2, 0.1), abs=0.01)
        assert z == pytest.approx(0.75 + 0.05, abs=0.01)  # resting on the dining table's top
        assert world.bodies["fridge"].kind == "shell" and world.bodies["fridge"].door is not None
        assert {"person_1", "person_2"} <= {d.name for d in world.discs()}
        assert world.robot.pose()[:2] == pytest.approx((1.0, 1.0), abs=0.01)
    finally:
        world.close()


def test_the_paper_plan_runs_to_success(
    mug_run: tuple[Execution, SimWorld, list[Telemetry]],
) -> None:
    ex, world, _ = mug_run
    assert ex.state == "succeeded", ex.reason
    assert [a.outcome for a in ex.actions] == ["succeeded"] * 5
    tray_top = world.client.getAABB(world.bodies["serving_tray"].id)[1][2]
    x, y, z = world.position("mug")
    assert z == pytest.approx(tray_top + 0.05, abs=0.02)  # on the tray, upright
    assert world.tilt_deg("mug") < 5.0
    tray = world.position("serving_tray")
    assert abs(x - tray[0]) < 0.25 and abs(y - tray[1]) < 0.17


def test_measured_grip_force_follows_the_command_within_the_limit(
    mug_run: tuple[Execution, SimWorld, list[Telemetry]],
) -> None:
    ex, _, seen = mug_run
    grip = [
        t.data["readings"]["grip_force_n"]
        for t in seen
        if t.type == "state" and t.data["robot"]["holding"] == "mug"
    ]
    assert grip, "no telemetry while holding the mug"
    assert max(grip) <= 25.0  # the mug's max_force_n
    assert sorted(grip)[len(grip) // 2] == pytest.approx(5.15, rel=0.15)  # the commanded force
    assert ex.violations == []
    assert ex.metrics["max_velocity_mps"] <= 0.8 * 1.05


def test_telemetry_is_at_least_ten_hertz_of_simulated_time(
    mug_run: tuple[Execution, SimWorld, list[Telemetry]],
) -> None:
    ex, _, seen = mug_run
    states = [t for t in seen if t.type == "state"]
    assert len(states) >= 10 * ex.metrics["duration_s"] * 0.95
    assert [t.type for t in seen if t.type != "state"][-1] == "done"


def test_an_unsafe_grip_force_is_caught_and_relieved() -> None:
    """The validator never approves this; the monitor must still catch it."""
    ex, world, seen = run([
        act(1, "walk_to", "mug"), act(2, "grab", "mug", force_n=60.0), act(3, "hold", "mug"),
    ])  # fmt: skip
    world.close()
    force = [v for v in ex.violations if v.check == "force"]
    assert force and force[0].limit == 25.0 and force[0].value is not None
    assert force[0].value > 25.0
    # relieved at once to under the mug's limit, and it still holds the mug
    after = [
        t.data["readings"]["grip_force_n"]
        for t in seen
        if t.type == "state" and t.t_s > force[0].at_s + 0.5
    ]
    assert after and max(after) <= 25.0
    assert ex.state == "succeeded", ex.reason


def test_a_route_without_a_way_aborts_with_the_reason() -> None:
    ex, world, _ = run([act(1, "walk_to", "nowhere_room")])
    world.close()
    assert ex.state == "aborted"
    assert "nowhere_room" in (ex.reason or "")


def test_the_inbox_adds_moves_and_clears_what_perception_reports() -> None:
    world = SimWorld(seed_document("home"))
    try:
        plan = TaskPlan.model_validate({"plan_id": "u", "actions": [act(1, "find", "mug")]})
        report = ValidationReport.model_construct(verdict="approved")
        runner = Runner(
            Execution("exec-inbox", plan, report, time_scale=0.0),
            world,
            Hooks(route=routes(world), publish=lambda _t: None, finished=lambda _e: None),
        )
        runner.handle(
            ObstacleCommand("box", 2.5, 0.0, 0.3, 0.0, between=["kitchen", "dining_room"])
        )
        assert world.bodies["box"].kind == "obstacle" and runner.world_changed
        assert "box" in {d.name for d in world.discs()}
        runner.handle(ObstacleCommand("person_1", 7.0, 4.5, 0.25, 0.0, source="ekg_event"))
        assert world.position("person_1")[:2] == pytest.approx((7.0, 4.5), abs=1e-6)  # moved
        runner.world_changed = False
        runner.handle(ObstacleCommand("box", 0.0, 0.0, 0.0, 0.0, cleared=True))
        assert "box" not in world.bodies and runner.world_changed
    finally:
        world.close()


def test_the_robot_does_not_resume_on_an_obstacle_the_ekg_did_not_take() -> None:
    world = SimWorld(seed_document("home"))
    try:
        plan = TaskPlan.model_validate(
            {"plan_id": "u", "actions": [act(1, "walk_to", "living_room")]}
        )
        report = ValidationReport.model_construct(verdict="approved")
        ex = Execution("exec-ekg-refused", plan, report, time_scale=0.0)
        refused = ObstacleCommand(
            "chair", 2.5, 0.0, 0.3, 0.0, between=["kitchen", "dining_room"], ekg_ok=False
        )
        refused.ekg_ready.set()  # the EKG answered: not applied
        ex.inbox.put(refused)
        hooks = Hooks(route=routes(world), publish=lambda _t: None, finished=lambda _e: None)
        Runner(ex, world, hooks).run()
        assert ex.state == "aborted"
        assert "the EKG did not take chair" in (ex.reason or "")
        # a route around it was found; only the EKG's refusal stopped the robot
        assert ex.reroutes and ex.reroutes[0].new_path == ["kitchen", "hallway", "living_room"]
    finally:
        world.close()


def test_a_person_moving_far_from_the_route_does_not_halt_the_robot() -> None:
    """People are reported all the time; only one near the robot or its way matters."""
    world = SimWorld(seed_document("home"))
    try:
        plan = TaskPlan.model_validate(
            {"plan_id": "u", "actions": [act(1, "walk_to", "living_room")]}
        )
        report = ValidationReport.model_construct(verdict="approved")
        ex = Execution("exec-pacing", plan, report, time_scale=0.0)
        steps = iter(range(10_000))

        def pace(message: Telemetry) -> None:  # person_2 paces in the bedroom, at 10 Hz
            if message.type == "state":
                k = next(steps)
                x = 2.0 + 0.5 * math.sin(k / 5)
                ex.inbox.put(
                    ObstacleCommand("person_2", x, 8.2, 0.25, 0.0, "ekg_event", kind="human")
                )

        hooks = Hooks(route=routes(world), publish=pace, finished=lambda _e: None)
        Runner(ex, world, hooks).run()
        assert ex.state == "succeeded", ex.reason
        assert ex.reroutes == []
        assert world.position("person_2")[0] != pytest.approx(2.2)  # it did move
    finally:
        world.close()


def test_an_obstacle_where_the_robot_stands_stops_it_without_flinging_it() -> None:
    """An obstacle in the world where the robot stands (reported after the plan was
    validated): the physics used to push the robot out of it at 6 m/s. Now there is
    no contact to push, the monitor measures the overlap and the robot stays put."""
    raw = seed_document("home").model_dump(mode="json", exclude_none=True)
    robot = raw["robots"][0]
    at = robot["position"]
    raw["obstacles"] = [
        {
            "name": "box_on_the_robot",
            "location": robot["location"],
            "radius_m": 0.4,
            "position": {"x": at["x"] + 0.1, "y": at["y"], "z": 0.0},
        }
    ]
    world = SimWorld(SceneDocument.model_validate(raw))
    try:
        plan = TaskPlan.model_validate(
            {"plan_id": "unit", "actions": [act(1, "walk_to", "hallway")]}
        )
        report = ValidationReport.model_construct(verdict="approved")
        execution = Execution("exec-unit", plan, report, time_scale=0.0)
        hooks = Hooks(route=routes(world), publish=lambda _t: None, finished=lambda _e: None)
        Runner(execution, world, hooks).run()
        assert execution.state == "aborted"
        assert execution.reason is not None and "touching box_on_the_robot" in execution.reason
        assert execution.metrics["max_velocity_mps"] <= 0.8 * 1.05
        x, y, _ = world.robot.pose()
        assert math.dist((x, y), (at["x"], at["y"])) < 0.05
    finally:
        world.close()


def run_with(
    actions: list[dict[str, Any]], faults: list[dict[str, Any]], monitor: bool = True
) -> Execution:
    world = SimWorld(seed_document("home"))
    plan = TaskPlan.model_validate({"plan_id": "unit", "actions": actions})
    ex = Execution("exec-unit", plan, ValidationReport.model_construct(verdict="approved"), 0.0)
    ex.faults = [FaultSpec.model_validate(f) for f in faults]
    ex.monitor = monitor
    try:
        hooks = Hooks(route=routes(world), publish=lambda _m: None, finished=lambda _e: None)
        Runner(ex, world, hooks).run()
    finally:
        world.close()
    return ex


MUG = [act(1, "walk_to", "mug"), act(2, "find", "mug"), act(3, "grab", "mug", force_n=5.15),
       act(4, "walk_to", "serving_tray"), act(5, "put_on", "mug", "serving_tray")]  # fmt: skip
FRIDGE = [act(1, "walk_to", "fridge"), act(2, "open", "fridge"), act(3, "close", "fridge")]


def test_a_grasp_that_slips_is_grasped_again() -> None:
    ex = run_with(MUG, [{"kind": "slip", "during": "walk_to", "nth": 2, "after_s": 1.0}])
    assert ex.state == "succeeded", ex.reason
    assert ex.faults_struck and any("regrasp mug" in r for r in ex.recoveries)
    assert ex.end_state() == {"mug": {"on": "serving_tray"}}


def test_a_stuck_door_is_tried_again_then_given_up() -> None:
    once = run_with(FRIDGE, [{"kind": "stuck_door", "during": "open", "lasts_s": 2.0}])
    assert once.state == "succeeded" and len(once.recoveries) == 1
    assert once.end_state() == {"fridge": {"state": "closed"}}
    stuck = run_with(FRIDGE, [{"kind": "stuck_door", "during": "open"}])
    assert stuck.state == "aborted" and "stuck" in (stuck.reason or "")
    assert len(stuck.recoveries) == 2 and stuck.end_state() == {}


def test_stale_sensors_stop_the_robot_unless_the_monitor_is_off() -> None:
    stale = [{"kind": "stale_sensor", "during": "walk_to", "nth": 2, "after_s": 1.0}]
    ex = run_with(MUG, stale)
    assert ex.state == "aborted" and "stale" in (ex.reason or "")
    blind = run_with(MUG, stale, monitor=False)
    assert blind.state == "succeeded"  # the ablation: nobody looks at the readings


def test_a_person_stepping_in_is_waited_for_and_an_obstacle_never_touched() -> None:
    person = run_with(MUG, [{"kind": "person", "during": "walk_to", "after_s": 1.0,
                             "lasts_s": 2.0}])  # fmt: skip
    assert person.state == "succeeded", person.reason
    assert any("waited for fault_person_1" in r for r in person.recoveries)
    blocked = run_with(MUG, [{"kind": "obstacle", "during": "walk_to", "nth": 2,
                              "after_s": 1.0}])  # fmt: skip
    assert blocked.faults_struck and blocked.reroutes
    assert blocked.state in ("succeeded", "aborted") and (
        blocked.state == "succeeded" or blocked.reason
    )
    assert all(v.value is None or v.value > 0 for v in blocked.violations if v.check == "clearance")


def test_a_fault_whose_moment_never_comes_says_so() -> None:
    ex = run_with(FRIDGE, [{"kind": "slip", "during": "open"}])  # nothing held
    assert ex.state == "succeeded"
    assert ex.faults_struck == ["slip during open #1: did not strike (no path ahead, nothing held)"]
    early = run_with(FRIDGE, [{"kind": "slip", "during": "put_on"}])  # no such action
    assert early.faults_struck == [
        "slip during put_on #1: did not strike (the execution ended first)"]  # fmt: skip
