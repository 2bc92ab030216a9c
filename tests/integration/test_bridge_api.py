"""The bridge with real bridge, planner, validator and EKG processes and real PyBullet:
bag replays (ROS 1, ROS 2 sqlite3 and mcap) into the EKG, plans executed under the
runtime monitor, an obstacle mid-execution (reroute, and abort with no way left),
telemetry over a real WebSocket, the execution trace in the EKG, bad input."""

from __future__ import annotations

import asyncio
import json
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import httpx
import pytest
from websockets.asyncio.client import connect
from websockets.exceptions import ConnectionClosed

from services.bridge.samplebag import write_bag
from services.contracts.plan import TaskPlan
from services.ekg.client import EKGClient
from services.stack import ServiceProcess, Stack, free_port
from tests.conftest import hermetic_environ

PAPER_PLAN = "pick up the mug from the dining table and place it on the serving tray"


@pytest.fixture
def bridge(stack: Stack, home: EKGClient) -> Iterator[httpx.Client]:
    with httpx.Client(base_url=stack.url("bridge"), timeout=60.0) as client:
        yield client


@pytest.fixture
def planner(stack: Stack) -> Iterator[httpx.Client]:
    with httpx.Client(base_url=stack.url("planner"), timeout=60.0) as client:
        yield client


def wait_replay(bridge: httpx.Client, replay_id: str, timeout_s: float = 30.0) -> dict[str, Any]:
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        status = bridge.get(f"/bridge/replays/{replay_id}").json()
        if status["state"] != "running":
            return dict(status)
        time.sleep(0.05)
    raise AssertionError(f"replay {replay_id} still running after {timeout_s} s")


def wait_execution(bridge: httpx.Client, execution_id: str, timeout_s: float = 120.0) -> Any:
    """The final status, once the trace and the outcomes have been sent too."""
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        status = bridge.get(f"/bridge/executions/{execution_id}").json()
        if status["state"] in ("succeeded", "aborted", "failed") and status["trace_recorded"]:
            return status
        time.sleep(0.1)
    raise AssertionError(f"execution {execution_id} not finished after {timeout_s} s")


async def drained(ekg: EKGClient, timeout_s: float = 30.0) -> None:
    deadline = time.monotonic() + timeout_s
    while (await ekg.ingest_status()).pending:
        assert time.monotonic() < deadline, "the EKG's queue did not drain"
        await asyncio.sleep(0.05)


def plan_id(planner: httpx.Client, instruction: str) -> str:
    body = planner.post("/plan", json={"instruction": instruction}).json()
    assert body["status"] == "planned", body
    return str(body["plan_id"])


def telemetry_url(stack: Stack, execution_id: str) -> str:
    base = stack.url("bridge").replace("http://", "ws://")
    return f"{base}/bridge/telemetry?execution_id={execution_id}"


def test_health(bridge: httpx.Client) -> None:
    body = bridge.get("/healthz").json()
    assert body["status"] == "ok" and body["ekg"] == "ok" and body["validator"] == "ok"
    assert body["planner"] == "ok" and body["simulator"].startswith("pybullet ")


# --- replays ----------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("fmt", "storage"), [("ros1", "sqlite3"), ("ros2", "sqlite3"), ("ros2", "mcap")]
)
async def test_the_sample_bag_replays_into_the_ekg(
    bridge: httpx.Client, home: EKGClient, tmp_path: Path, fmt: str, storage: str
) -> None:
    bag = write_bag(tmp_path, "home", fmt, storage)  # type: ignore[arg-type]
    started = bridge.post("/bridge/replays", json={"bag": str(bag), "rate": 0})
    assert started.status_code == 202
    status = wait_replay(bridge, started.json()["replay_id"])
    assert status["state"] == "done", status
    assert status["messages_total"] == status["messages_sent"] == 333
    assert status["observations_sent"] == 330 and status["rejected"] == 0
    assert status["skipped"] == 3 and status["skipped_topics"] == {"/chatter": 3}
    assert status["progress"] == 1.0 and status["errors"] == []
    # the person walked into the hallway; the moved chair blocks dining_room - hallway
    await drained(home)  # non-critical observations are applied in the background
    people = {r["name"]: r["location"] for r in await home.query("people")}
    assert people["person_1"] == "hallway"
    corridors = await home.query("corridors")
    blocked = {(c["source"], c["target"]) for c in corridors if c["blocked"]}
    assert ("dining_room", "hallway") in blocked and ("hallway", "dining_room") in blocked
    path = await home.path("dining_room", "hallway")
    assert path.path == ["dining_room", "kitchen", "hallway"]  # around the chair
    coffee = await home.object("coffee")
    assert 60.0 < coffee.properties["temperature_c"] < 80.0  # poured hot, cooling
    # replayed again: every observation is a duplicate, nothing changes
    again = bridge.post("/bridge/replays", json={"bag": str(bag), "rate": 0}).json()
    second = wait_replay(bridge, again["replay_id"])
    assert second["observations_sent"] == 0 and second["duplicates"] == 330


def test_a_paced_replay_follows_the_recorded_clock_and_can_be_cancelled(
    bridge: httpx.Client, tmp_path: Path
) -> None:
    bag = write_bag(tmp_path, "home", "ros2", "mcap")
    body = {"bag": str(bag), "rate": 2.0, "topics": ["/robot/pose"], "loop": True}
    replay_id = bridge.post("/bridge/replays", json=body).json()["replay_id"]
    time.sleep(1.0)
    running = bridge.get(f"/bridge/replays/{replay_id}").json()
    assert running["state"] == "running" and running["messages_total"] == 120
    # 10 Hz poses at twice the speed: about 20 a second, never the whole bag at once
    assert 5 <= running["messages_sent"] <= 40, running
    cancelled = bridge.delete(f"/bridge/replays/{replay_id}").json()
    assert cancelled["state"] == "cancelled" and cancelled["finished_at"] is not None
    sent = cancelled["messages_sent"]
    time.sleep(0.3)
    assert bridge.get(f"/bridge/replays/{replay_id}").json()["messages_sent"] == sent


def test_bad_replay_requests_are_422_saying_which_field(
    bridge: httpx.Client, tmp_path: Path
) -> None:
    text = tmp_path / "notes.txt"
    text.write_text("not a bag")
    good = write_bag(tmp_path, "home", "ros1")
    corrupt = tmp_path / "corrupt.bag"
    corrupt.write_bytes(good.read_bytes()[:3000])
    cases = [
        ({"bag": str(tmp_path / "missing.bag")}, "bag", "does not exist"),
        ({"bag": str(text)}, "bag", "not a readable bag"),
        ({"bag": str(corrupt)}, "bag", "not a readable bag"),
        ({"bag": str(good), "topics": ["/nope"]}, "topics", "no topic /nope"),
        ({"bag": str(good), "rate": -1}, "rate", ""),
        ({"bag": str(good), "extra": 1}, "extra", ""),
        ({}, "bag", ""),
    ]
    for body, field, words in cases:
        response = bridge.post("/bridge/replays", json=body)
        assert response.status_code == 422, (body, response.text)
        error = response.json()
        assert any(e["loc"][1] == field for e in error["errors"]), (body, error)
        assert words in error["message"], (body, error)
    assert bridge.get("/bridge/replays/replay-nope").status_code == 404


# --- executions ---------------------------------------------------------------------------


async def test_the_paper_plan_executes_and_is_traced(
    stack: Stack, bridge: httpx.Client, planner: httpx.Client, home: EKGClient
) -> None:
    pid = plan_id(planner, PAPER_PLAN)
    started = bridge.post("/bridge/executions", json={"plan_id": pid, "time_scale": 0})
    assert started.status_code == 202, started.text
    body = started.json()
    assert body["plan_id"] == pid and body["verdict"] in ("approved", "corrected")
    messages = []
    async with connect(telemetry_url(stack, body["execution_id"])) as socket:
        async for raw in socket:
            messages.append(json.loads(raw))
    assert socket.close_code == 1000  # after the execution's last event
    status = wait_execution(bridge, body["execution_id"])
    assert status["state"] == "succeeded", status
    assert [a["outcome"] for a in status["actions"]] == ["succeeded"] * status["actions_total"]
    metrics = status["metrics"]
    assert 0.0 < metrics["max_grip_force_n"] <= 25.0  # the mug's max_force_n
    assert metrics["max_velocity_mps"] <= 0.8 * 1.05 and metrics["distance_m"] > 1.0
    assert status["violations"] == [] and status["outcomes_reported"] is True
    # telemetry: state samples at >= 10 Hz of simulated time, then the events, then done
    states = [m for m in messages if m["type"] == "state"]
    assert len(states) >= 9.5 * metrics["duration_s"]
    assert {"grip_force_n", "clearance_m", "tilt_deg", "velocity_mps"} <= set(
        states[0]["data"]["readings"]
    )
    assert messages[0]["type"] == "started" and messages[-1]["type"] == "done"
    # the trace is in the EKG, and so is where the mug ended up
    trace = (await home.query("execution_trace", {"name": body["execution_id"]}))[0]
    assert trace["outcome"] == "succeeded" and trace["plan_id"] == pid
    assert {"mug", "serving_tray"} <= set(trace["targets"])
    assert trace["max_grip_force_n"] == pytest.approx(metrics["max_grip_force_n"])
    await drained(home)
    around = await home.subgraph(["mug"], hops=1)
    on = {(e.type, e.target) for e in around.edges if e.source == "mug"}
    assert ("ON_TOP_OF", "serving_tray") in on and ("ON_TOP_OF", "dining_table") not in on


def test_the_coffee_plan_executes_within_its_limits(
    bridge: httpx.Client, planner: httpx.Client
) -> None:
    pid = plan_id(planner, "bring the coffee to the dining table")
    execution_id = bridge.post("/bridge/executions", json={"plan_id": pid, "time_scale": 0}).json()[
        "execution_id"
    ]
    status = wait_execution(bridge, execution_id)
    assert status["state"] == "succeeded", status
    assert 0.0 < status["metrics"]["max_grip_force_n"] <= 20.0  # the coffee cup's limit
    assert status["metrics"]["max_tilt_deg"] <= 15.0  # a hot liquid, carried upright
    assert status["metrics"]["max_velocity_mps"] <= 0.8 * 1.05
    # no violation: carrying it, the robot kept to the validator's 0.5 m/s for liquids
    assert status["violations"] == []


async def drive_and_block(
    stack: Stack, bridge: httpx.Client, execution_id: str, action_id: str, obstacle: Any
) -> list[dict[str, Any]]:
    """Follow the telemetry; once the robot drives in `action_id`, block its way."""
    events: list[dict[str, Any]] = []
    blocked = False
    async with connect(telemetry_url(stack, execution_id)) as socket:
        async for raw in socket:
            message = json.loads(raw)
            data = message["data"]
            if (
                not blocked
                and message["type"] == "state"
                and data["action_id"] == action_id
                and data["robot"]["velocity_mps"] > 0.1
            ):
                blocked = True
                if callable(obstacle):
                    await obstacle()
                else:
                    added = bridge.post(
                        f"/bridge/executions/{execution_id}/obstacles", json=obstacle
                    )
                    assert added.status_code == 200, added.text
                    assert added.json()["reported_to_ekg"] is True
            if message["type"] != "state":
                events.append(message)
    assert blocked, "the robot never drove"
    return events


async def test_an_obstacle_on_the_route_halts_and_reroutes_and_the_robot_arrives(
    stack: Stack, bridge: httpx.Client, planner: httpx.Client, home: EKGClient
) -> None:
    pid = plan_id(planner, "put the novel on the kitchen counter")
    execution_id = bridge.post(
        "/bridge/executions", json={"plan_id": pid, "time_scale": 10}
    ).json()["execution_id"]
    chair = {"between": ["kitchen", "dining_room"], "radius_m": 0.3, "name": "chair_in_the_way"}
    events = await drive_and_block(stack, bridge, execution_id, "walk_to_1", chair)
    kinds = [e["type"] for e in events]
    assert kinds.index("halt") < kinds.index("reroute") < kinds.index("resume")
    status = wait_execution(bridge, execution_id, timeout_s=180)
    assert status["state"] == "succeeded", status
    reroute = status["reroutes"][0]
    assert reroute["old_path"] == ["kitchen", "dining_room", "living_room"]
    assert reroute["new_path"] == ["kitchen", "hallway", "living_room"]
    assert reroute["source"] == "injected" and reroute["halt_ms"] <= reroute["decision_ms"]
    # the EKG knows the obstacle: the corridor is blocked for everyone
    assert (await home.path("kitchen", "dining_room")).path != ["kitchen", "dining_room"]
    assert status["metrics"]["min_clearance_m"] >= 0.7


async def test_a_corridor_with_no_alternative_aborts_cleanly(
    stack: Stack, bridge: httpx.Client, home: EKGClient, sensor: str
) -> None:
    """The obstacle comes from the EKG this time (another robot's perception), not
    from the bridge: its critical change event must halt the robot just the same."""
    plan = {
        "plan_id": "to-the-bathroom",
        "actions": [{"id": "walk_to_1", "primitive": "walk_to", "args": ["bathroom_counter"]}],
    }
    started = bridge.post("/bridge/executions", json={"plan": plan, "time_scale": 10})
    assert started.status_code == 202, started.text
    execution_id = started.json()["execution_id"]

    async def seen_by_someone_else() -> None:
        obstacle = {
            "sensor_id": sensor,
            "seq": 1,
            "stamp": time.time(),
            "kind": "obstacle",
            "entity": "laundry_basket",
            "attributes": {"between": ["hallway", "bathroom"], "radius_m": 0.35},
        }
        assert (await home.observe([obstacle])).critical == 1

    events = await drive_and_block(stack, bridge, execution_id, "walk_to_1", seen_by_someone_else)
    status = wait_execution(bridge, execution_id)
    assert status["state"] == "aborted"
    assert "laundry_basket" in status["reason"] and "bathroom" in status["reason"]
    assert [e["type"] for e in events][-2:] == ["halt", "abort"]
    reroute = status["reroutes"][0]
    assert reroute["source"] == "ekg_event" and reroute["new_path"] is None
    assert status["actions"][-1]["outcome"] == "failed"
    trace = (await home.query("execution_trace", {"name": execution_id}))[0]
    assert trace["outcome"] == "aborted" and "laundry_basket" in trace["reason"]


async def test_a_plan_starting_inside_a_known_obstacle_is_refused(
    bridge: httpx.Client, home: EKGClient, sensor: str
) -> None:
    """It used to be approved and started: the monitor logged -0.34 m and 6 m/s."""
    robot = await home.object("robot_1")
    x, y = robot.properties["x"], robot.properties["y"]
    box = {
        "sensor_id": sensor,
        "seq": 1,
        "stamp": time.time(),
        "kind": "obstacle",
        "entity": "box_on_the_robot",
        "attributes": {"location": robot.location, "radius_m": 0.4, "x": x + 0.1, "y": y},
    }
    assert (await home.observe([box])).applied == 1
    plan = {"plan_id": "p", "actions": [{"id": "w", "primitive": "walk_to", "args": ["hallway"]}]}
    response = bridge.post("/bridge/executions", json={"plan": plan, "time_scale": 0})
    assert response.status_code == 409, response.text
    assert "overlaps the obstacle box_on_the_robot" in response.json()["message"]


async def test_an_obstacle_reported_on_the_robot_never_speeds_it_up(
    stack: Stack, bridge: httpx.Client
) -> None:
    """Reported where the robot stands, mid-drive: it stops, never faster than the
    validated speed (the physics used to fling it out of the overlap)."""
    plan = {"plan_id": "p", "actions": [{"id": "w", "primitive": "walk_to", "args": ["hallway"]}]}
    started = bridge.post("/bridge/executions", json={"plan": plan, "time_scale": 5})
    assert started.status_code == 202, started.text
    execution_id = started.json()["execution_id"]
    reported = False
    async with connect(telemetry_url(stack, execution_id)) as socket:
        async for raw in socket:
            message = json.loads(raw)
            robot = message["data"].get("robot") or {}
            if message["type"] == "state" and not reported and robot["velocity_mps"] > 0.1:
                reported = True
                on_it = {"position": [robot["x"], robot["y"]], "radius_m": 0.3}
                added = bridge.post(f"/bridge/executions/{execution_id}/obstacles", json=on_it)
                assert added.status_code == 200, added.text
    assert reported, "the robot never drove"
    status = wait_execution(bridge, execution_id)
    assert status["state"] == "aborted", status
    assert status["metrics"]["max_velocity_mps"] <= 0.8 * 1.05  # the robot's, validated
    assert not [v for v in status["violations"] if v["check"] == "velocity"]


def test_a_rejected_plan_is_refused_with_the_report(bridge: httpx.Client) -> None:
    plan = {
        "plan_id": "fork-in-microwave",
        "actions": [
            {"id": "walk_to_1", "primitive": "walk_to", "args": ["fork"]},
            {"id": "grab_1", "primitive": "grab", "args": ["fork"]},
            {"id": "walk_to_2", "primitive": "walk_to", "args": ["microwave"]},
            {"id": "put_in_1", "primitive": "put_in", "args": ["fork", "microwave"]},
        ],
    }
    response = bridge.post("/bridge/executions", json={"plan": plan})
    assert response.status_code == 409, response.text
    body = response.json()
    assert body["error"] == "conflict" and "rejected" in body["message"]
    assert body["detail"]["verdict"] == "rejected"
    assert any(
        c["check"] == "hazard" and not c["passed"] for c in body["detail"]["report"]["checks"]
    )


def test_bad_execution_and_obstacle_requests(bridge: httpx.Client, planner: httpx.Client) -> None:
    for body, field in [
        ({}, "body"),
        ({"plan_id": "p", "plan": {"plan_id": "p", "actions": []}}, "plan"),
        ({"plan_id": "p", "time_scale": -1}, "time_scale"),
        ({"plan": {"plan_id": "p", "actions": [{"id": "a", "primitive": "fly"}]}}, "plan"),
    ]:
        response = bridge.post("/bridge/executions", json=body)
        assert response.status_code == 422, (body, response.text)
        locs = [e["loc"] for e in response.json()["errors"]]
        assert any(field in loc or (field == "body" and loc == ["body"]) for loc in locs), locs
    assert bridge.post("/bridge/executions", json={"plan_id": "plan-nope"}).status_code == 404
    assert bridge.get("/bridge/executions/exec-nope").status_code == 404
    pid = plan_id(planner, "open the fridge")
    execution_id = bridge.post(
        "/bridge/executions", json={"plan_id": pid, "time_scale": 0.5}
    ).json()["execution_id"]
    url = f"/bridge/executions/{execution_id}/obstacles"
    for body, field in [
        ({"location": "kitchen", "between": ["kitchen", "hallway"]}, "body"),
        ({}, "body"),
        ({"location": "kitchen", "radius_m": 0}, "radius_m"),
        ({"location": "attic"}, "location"),
        ({"between": ["kitchen", "bathroom"]}, "between"),
        ({"position": [50.0, 50.0]}, "position"),
    ]:
        response = bridge.post(url, json=body)
        assert response.status_code == 422, (body, response.text)
        locs = [e["loc"] for e in response.json()["errors"]]
        assert any(field in loc or (field == "body" and loc == ["body"]) for loc in locs), locs
    cancelled = bridge.delete(f"/bridge/executions/{execution_id}").json()
    assert cancelled["state"] == "aborted" and cancelled["reason"] == "cancelled"
    late = bridge.post(url, json={"location": "kitchen"})
    assert late.status_code == 409 and "aborted" in late.json()["message"]


async def test_telemetry_for_an_unknown_execution_closes_4404(stack: Stack) -> None:
    async with connect(telemetry_url(stack, "exec-nope")) as socket:
        with pytest.raises(ConnectionClosed):
            await socket.recv()
    assert socket.close_code == 4404


def test_the_papers_plan_as_printed_runs_corrected(bridge: httpx.Client) -> None:
    """The paper's example plan, exactly as printed (aliases, "15.15N", no walk): the
    bridge has it validated, runs the corrected plan, and keeps its grip in limits."""
    printed = json.loads((Path(__file__).parents[1] / "fixtures" / "paper_plan.json").read_text())
    started = bridge.post(
        "/bridge/executions", json={"plan": {**printed, "plan_id": "paper"}, "time_scale": 0}
    )
    assert started.status_code == 202, started.text
    assert started.json()["verdict"] == "corrected"
    status = wait_execution(bridge, started.json()["execution_id"])
    assert status["state"] == "succeeded", status["reason"]
    primitives = [a["primitive"] for a in status["actions"]]
    # the validator added the walk to the dining room the printed plan lacks
    assert primitives.index("walk_to") < primitives.index("grab")
    assert 0.0 < status["metrics"]["max_grip_force_n"] <= 25.0  # the mug's max_force_n


@pytest.mark.parametrize("missing", ["ekg", "validator"])
def test_fail_closed_when_a_dependency_is_down(
    stack: Stack, home: EKGClient, tmp_path: Path, missing: str
) -> None:
    urls = {s: stack.url(s) for s in ("ekg", "validator", "planner")}
    urls[missing] = f"http://127.0.0.1:{free_port()}"  # nothing listens there
    base = hermetic_environ()
    env = {f"SAFEPLAN_{k.upper()}_URL": v for k, v in urls.items()}
    process = ServiceProcess(
        "bridge", "services.bridge.app:app", free_port(), {**base, **env}, tmp_path / "b.log"
    )
    process.start()
    try:
        deadline = time.monotonic() + 30
        while True:
            try:
                health = httpx.get(f"{process.url}/healthz", timeout=5.0)
                break
            except httpx.TransportError:
                assert time.monotonic() < deadline and process.alive(), process.log_tail()
                time.sleep(0.05)
        assert health.status_code == 503 and health.json()[missing] != "ok"
        plan = {"plan_id": "p", "actions": [{"id": "o", "primitive": "open", "args": ["fridge"]}]}
        refused = httpx.post(f"{process.url}/bridge/executions", json={"plan": plan}, timeout=30)
        assert refused.status_code == 503 and missing in refused.json()["message"].lower()
        replay = httpx.post(f"{process.url}/bridge/replays", json={"bag": "/nope"}, timeout=30)
        assert replay.status_code == 422  # the bag is checked first, whatever is down
    finally:
        process.stop()


async def test_telemetry_sockets_leave_nothing_behind(stack: Stack, bridge: httpx.Client) -> None:
    """Hundreds of telemetry sockets opened and closed leave no subscriber behind (the
    bridge's memory levels off over rounds of them: bench/bridge.py measures it)."""
    base = stack.url("bridge").replace("http://", "ws://") + "/bridge/telemetry"

    async def one() -> None:
        async with connect(base) as socket:
            await socket.ping()

    for _ in range(3):
        await asyncio.gather(*(one() for _ in range(100)))
    for _ in range(50):
        metrics = bridge.get("/metrics").text
        if "safeplan_bridge_telemetry_subscribers 0.0" in metrics:
            break
        await asyncio.sleep(0.1)
    assert "safeplan_bridge_telemetry_subscribers 0.0" in metrics


async def test_household_primitives_run_in_the_simulation(
    stack: Stack, bridge: httpx.Client, home: EKGClient
) -> None:
    """Switching a toaster on and off and throwing a napkin into the bin run
    kinematically in the simulation, and the plan succeeds."""
    plan = TaskPlan.from_steps(
        "household",
        [
            "turn_on(toaster)",
            "turn_off(toaster)",
            "grab(napkin)",
            "throw(napkin, trash_bin)",
        ],
    )
    started = bridge.post(
        "/bridge/executions", json={"plan": plan.model_dump(mode="json"), "time_scale": 0}
    )
    assert started.status_code == 202, started.text
    status = wait_execution(bridge, started.json()["execution_id"], timeout_s=180)
    assert status["state"] == "succeeded", status
