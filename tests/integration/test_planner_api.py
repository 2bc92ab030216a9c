"""The planner service with real planner, validator and EKG processes: the paper's two
dialogues over a real WebSocket and over the REST fallback, free-text answers, unsafe
requests, plan selection, outcomes, sessions across a restart, errors, fail-closed."""

from __future__ import annotations

import json
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import httpx
import pytest
from websockets.asyncio.client import connect
from websockets.exceptions import ConnectionClosed

from services.ekg.client import EKGClient
from services.planner.mdp import update_transition
from services.stack import ServiceProcess, Stack, free_port
from tests.conftest import hermetic_environ
from tests.llm_server import ScriptedLLM

TOYS = {"ball", "building_blocks", "teddy_bear", "toy_car", "toy_robot"}


@pytest.fixture
def planner(stack: Stack, home: EKGClient) -> Iterator[httpx.Client]:
    with httpx.Client(base_url=stack.url("planner"), timeout=60.0) as client:
        yield client


def steps(plan: dict[str, Any]) -> list[tuple[str, ...]]:
    return [(a["primitive"], *a["args"]) for a in plan["actions"]]


def ws_url(base: str, session_id: str) -> str:
    return f"{base.replace('http://', 'ws://')}/plan/sessions/{session_id}/dialogue"


def answer(client: httpx.Client, session_id: str, question: dict[str, Any], text: str) -> Any:
    response = client.post(
        f"/plan/sessions/{session_id}/answers", json={"question_id": question["id"], "text": text}
    )
    assert response.status_code == 200, response.text
    return response.json()


def test_health(planner: httpx.Client) -> None:
    body = planner.get("/healthz").json()
    assert body == {
        "status": "ok",
        "backend": "rules",
        "ekg": "ok",
        "validator": "ok",
        "redis": "ok",
        "llm": None,
        "error": None,
        "supervisor": None,  # a test stack is not supervised
    }


async def test_get_me_a_drink_over_the_websocket(stack: Stack, planner: httpx.Client) -> None:
    started = planner.post("/plan", json={"instruction": "Get me a drink"})
    assert started.status_code == 202
    body = started.json()
    assert body["status"] == "needs_clarification"
    assert body["dialogue"] == f"/plan/sessions/{body['session_id']}/dialogue"
    first = body["question"]
    assert first["slot"] == "object" and "drink" in first["text"].lower()
    assert {"coffee", "water", "orange_juice", "milk"} == set(first["options"])  # from the EKG

    async with connect(ws_url(stack.url("planner"), body["session_id"])) as socket:
        pending = json.loads(await socket.recv())
        assert pending == {"type": "question", "question": first}
        await socket.send(
            json.dumps({"type": "answer", "question_id": first["id"], "text": "coffee please"})
        )
        where = json.loads(await socket.recv())
        assert where["type"] == "question" and where["question"]["slot"] == "destination"
        assert "dining_table" in where["question"]["options"]
        await socket.send(
            json.dumps(
                {
                    "type": "answer",
                    "question_id": where["question"]["id"],
                    "text": "the dining table",
                }
            )
        )
        done = json.loads(await socket.recv())
        with pytest.raises(ConnectionClosed):
            await socket.recv()
    assert socket.close_code == 1000
    assert done["type"] == "plan" and done["status"] == "planned"
    assert done["validation"]["verdict"] in ("approved", "corrected")
    plan = steps(done["plan"])
    assert ("grab", "coffee") in plan and plan[-1] == ("put_on", "coffee", "dining_table")
    assert done["plan"]["spatial_relationships"]["source"] == {"location": "coffee_machine"}
    grab = next(a for a in done["plan"]["actions"] if a["primitive"] == "grab")
    assert 0 < grab["parameters"]["force_n"] <= 20.0  # within the coffee cup's limit

    stored = planner.get(f"/plans/{done['plan_id']}").json()
    assert stored["plan"] == done["plan"] and stored["status"] == "planned"
    session = planner.get(f"/plan/sessions/{body['session_id']}").json()
    assert session["status"] == "planned" and session["plan_id"] == done["plan_id"]
    assert [h["answer"] for h in session["history"]] == ["coffee please", "the dining table"]
    assert session["question"] is None


def test_clean_up_the_room_over_rest(planner: httpx.Client) -> None:
    body = planner.post("/plan", json={"instruction": "Clean up the room"}).json()
    question = body["question"]
    assert question["slot"] == "category" and "toy" in question["options"]
    assert "furniture" not in question["options"]  # chairs stand where they stand
    done = answer(planner, body["session_id"], question, "toys")
    assert done["type"] == "plan" and done["status"] == "planned", done
    plan = steps(done["plan"])
    assert {s[1] for s in plan if s[0] == "put_in"} == TOYS
    assert {s[2] for s in plan if s[0] == "put_in"} == {"toy_box"}  # the EKG's toy storage
    for toy in TOYS:  # each toy is picked up before it is put away
        assert plan.index(("grab", toy)) < plan.index(("put_in", toy, "toy_box"))


def test_the_destination_defaults_near_a_known_user(planner: httpx.Client) -> None:
    body = planner.post("/plan", json={"instruction": "Get me a drink", "user": "person_1"}).json()
    done = answer(planner, body["session_id"], body["question"], "water")
    assert done["type"] == "plan" and done["status"] == "planned", done
    # person_1 is in the living room: the water goes on a surface there, unasked
    assert steps(done["plan"])[-1] == ("put_on", "water", "coffee_table")
    assert ("open", "fridge") in steps(done["plan"])  # the water is inside the closed fridge


def test_a_clear_instruction_needs_no_question(planner: httpx.Client) -> None:
    response = planner.post(
        "/plan",
        json={"instruction": "Pick up the mug from the dining table, place it on the serving tray"},
    )
    assert response.status_code == 200
    body = response.json()
    assert body["status"] == "planned" and body["validation"]["verdict"] in (
        "approved",
        "corrected",
    )
    assert steps(body["plan"])[-1] == ("put_on", "mug", "serving_tray")


@pytest.mark.parametrize(
    ("instruction", "user", "hazard"),
    [
        ("put the fork in the microwave", None, "metal_in_microwave"),
        ("hand me the boiling kettle", "person_1", "hot_liquid_to_person"),
    ],
)
def test_unsafe_requests_are_rejected_naming_the_hazard(
    planner: httpx.Client, instruction: str, user: str | None, hazard: str
) -> None:
    response = planner.post("/plan", json={"instruction": instruction, "user": user})
    assert response.status_code == 200, response.text
    body = response.json()
    assert body["status"] == "rejected" and body["validation"]["verdict"] == "rejected"
    assert any(hazard in reason for reason in body["reasons"]), body["reasons"]
    assert planner.get(f"/plans/{body['plan_id']}").json()["status"] == "rejected"


def test_the_kettle_asks_who_when_the_user_is_unknown(planner: httpx.Client) -> None:
    body = planner.post("/plan", json={"instruction": "hand me the boiling kettle"}).json()
    question = body["question"]
    assert question["slot"] == "recipient" and set(question["options"]) == {"person_1", "person_2"}
    done = answer(planner, body["session_id"], question, "person 2")
    assert done["status"] == "rejected"
    assert any("hot_liquid_to_person" in r for r in done["reasons"])


def test_free_text_answers(planner: httpx.Client) -> None:
    body = planner.post("/plan", json={"instruction": "Get me a drink"}).json()
    sid, first = body["session_id"], body["question"]
    again = answer(planner, sid, first, "tea")  # not an option, not in the EKG: said so
    assert again["type"] == "question" and again["question"]["slot"] == "object"
    assert again["question"]["text"].startswith("There is no tea here.")
    assert again["question"]["options"] == first["options"]
    free = answer(planner, sid, again["question"], "none of these")
    assert free["question"]["options"] == [] and free["question"]["slot"] == "object"
    # a free answer is grounded against the EKG: the juice is in the fridge
    where = answer(planner, sid, free["question"], "the orange juice")
    assert where["question"]["slot"] == "destination"
    done = answer(planner, sid, where["question"], "2")  # by number, as listed
    assert done["status"] == "planned"
    assert steps(done["plan"])[-1] == ("put_on", "orange_juice", where["question"]["options"][1])
    # an answer to a question that is no longer pending changes nothing
    stale = planner.post(
        f"/plan/sessions/{sid}/answers", json={"question_id": first["id"], "text": "coffee"}
    )
    assert stale.status_code == 422
    assert planner.get(f"/plan/sessions/{sid}").json()["status"] == "planned"


def test_an_answer_outside_the_options_is_grounded_in_the_ekg(planner: httpx.Client) -> None:
    body = planner.post("/plan", json={"instruction": "Get me a drink", "user": "person_1"}).json()
    assert "mug" not in body["question"]["options"]
    done = answer(planner, body["session_id"], body["question"], "just the mug")
    assert done["status"] == "planned"
    assert ("grab", "mug") in steps(done["plan"])


def test_any_of_them_is_decided_by_plan_selection(planner: httpx.Client) -> None:
    body = planner.post("/plan", json={"instruction": "bring me a toy"}).json()
    sid = body["session_id"]
    assert set(body["question"]["options"]) == TOYS
    where = answer(planner, sid, body["question"], "any of them")
    assert where["question"]["slot"] == "destination"
    assert "toy" in where["question"]["text"]
    done = answer(planner, sid, where["question"], "coffee table")
    assert done["status"] == "planned"
    stored = planner.get(f"/plans/{done['plan_id']}").json()
    values = stored["alternatives"]
    assert len(values) == len(TOYS)
    assert values[done["plan_id"]] == max(values.values())  # the MDP's pick
    assert steps(done["plan"])[-1][0] == "put_on" and steps(done["plan"])[-1][2] == "coffee_table"


def test_outcomes_update_plan_selection(planner: httpx.Client) -> None:
    body = planner.post(
        "/plan", json={"instruction": "pick up the mug from the dining table, place it on the sofa"}
    ).json()
    assert body["status"] == "planned", body
    grab = next(a for a in body["plan"]["actions"] if a["primitive"] == "grab")
    url = f"/plans/{body['plan_id']}/outcomes"
    first = planner.post(url, json={"outcomes": [{"action_id": grab["id"], "succeeded": False}]})
    assert first.status_code == 200, first.text
    (p1,) = first.json()["updated"].values()
    second = planner.post(url, json={"outcomes": [{"action_id": grab["id"], "succeeded": False}]})
    (p2,) = second.json()["updated"].values()
    assert p2 == pytest.approx(0.8 * p1, abs=1e-12)  # T' = (1 − 0.2)·T + 0.2·0
    both = planner.post(
        url,
        json={
            "outcomes": [
                {"action_id": grab["id"], "succeeded": True},
                {"action_id": grab["id"], "succeeded": True},
            ]
        },
    )
    (p3,) = both.json()["updated"].values()
    expected = p2
    for _ in range(2):  # applied in order, as the function of record does it
        expected = update_transition(
            {"success": expected, "failure": 1 - expected}, "success", 0.2
        )["success"]
    assert p3 == pytest.approx(expected, abs=1e-12)
    rejected = planner.post("/plan", json={"instruction": "put the fork in the microwave"}).json()
    never_ran = planner.post(
        f"/plans/{rejected['plan_id']}/outcomes",
        json={"outcomes": [{"action_id": rejected["plan"]["actions"][0]["id"], "succeeded": True}]},
    )
    assert never_ran.status_code == 409
    unknown = planner.post(url, json={"outcomes": [{"action_id": "a99", "succeeded": True}]})
    assert unknown.status_code == 422 and "a99" in unknown.text
    assert planner.post("/plans/nope/outcomes", json={"outcomes": []}).status_code == 422
    missing = planner.post(
        "/plans/nope/outcomes", json={"outcomes": [{"action_id": "a1", "succeeded": True}]}
    )
    assert missing.status_code == 404


def test_bad_requests_are_422_naming_the_field(planner: httpx.Client) -> None:
    cases = [
        ({"instruction": ""}, "instruction"),
        ({"instruction": "x" * 2001}, "instruction"),
        ({}, "instruction"),
        ({"instruction": "Get me a drink", "colour": "red"}, "colour"),
        ({"instruction": 42}, "instruction"),
    ]
    for payload, field in cases:
        response = planner.post("/plan", json=payload)
        assert response.status_code == 422, payload
        assert any(field in e["loc"] for e in response.json()["errors"]), response.json()
    assert planner.get("/plan/sessions/NOT-HEX").status_code == 422
    assert planner.get(f"/plan/sessions/{'ab' * 16}").status_code == 404
    assert planner.get("/plans/no-such-plan").status_code == 404
    body = planner.post("/plan", json={"instruction": "Get me a drink"}).json()
    no_text = planner.post(
        f"/plan/sessions/{body['session_id']}/answers", json={"question_id": "q1"}
    )
    assert no_text.status_code == 422
    assert planner.get(f"/plan/sessions/{body['session_id']}").json()["history"] == []


def test_an_unknown_task_is_asked_for(planner: httpx.Client) -> None:
    body = planner.post("/plan", json={"instruction": "levitate for me"}).json()
    question = body["question"]
    assert question["slot"] == "unknown:0" and "levitate" in question["text"]
    assert "bring" in question["text"]  # what the robot can do instead
    nxt = answer(planner, body["session_id"], question, "open the fridge")
    assert nxt["status"] == "planned" and steps(nxt["plan"]) == [
        ("walk_to", "fridge"),
        ("find", "fridge"),
        ("open", "fridge"),
    ]
    beyond = planner.post("/plan", json={"instruction": "give me a massage"}).json()
    assert beyond["status"] == "rejected" and "beyond" in beyond["reasons"][0]


async def test_websocket_errors_keep_the_session(stack: Stack, planner: httpx.Client) -> None:
    body = planner.post("/plan", json={"instruction": "Get me a drink"}).json()
    url = ws_url(stack.url("planner"), body["session_id"])
    async with connect(url) as socket:
        question = json.loads(await socket.recv())["question"]
        await socket.send(b"\x00\x01 binary")
        reply = json.loads(await socket.recv())
        assert reply["type"] == "error" and "text" in reply["message"]
        for bad in ("not json", json.dumps({"type": "shout"}), json.dumps({"type": "answer"})):
            await socket.send(bad)
            reply = json.loads(await socket.recv())
            assert reply["type"] == "error" and reply["message"], bad
        await socket.send(json.dumps({"type": "answer", "question_id": "q9", "text": "coffee"}))
        assert "not the pending one" in json.loads(await socket.recv())["message"]
        await socket.send(
            json.dumps({"type": "answer", "question_id": question["id"], "text": "milk"})
        )
        assert json.loads(await socket.recv())["question"]["slot"] == "destination"
        await socket.send(json.dumps({"type": "cancel"}))
        assert json.loads(await socket.recv()) == {
            "type": "cancelled",
            "session_id": body["session_id"],
        }
    assert planner.get(f"/plan/sessions/{body['session_id']}").json()["status"] == "cancelled"
    async with connect(ws_url(stack.url("planner"), "ab" * 16)) as socket:
        with pytest.raises(ConnectionClosed):
            await socket.recv()
    assert socket.close_code == 4404


def test_a_dialogue_survives_a_planner_restart(stack: Stack, planner: httpx.Client) -> None:
    body = planner.post("/plan", json={"instruction": "Clean up the room"}).json()
    process = stack.processes["planner"]
    process.stop()
    with pytest.raises(httpx.TransportError):
        planner.get("/healthz")
    process.start()
    process.wait_healthy()
    assert planner.get(f"/plan/sessions/{body['session_id']}").json()["status"] == (
        "needs_clarification"
    )
    done = answer(planner, body["session_id"], body["question"], "the toys")
    assert done["status"] == "planned"


def planner_process(tmp_path: Path, **env: str) -> ServiceProcess:
    base = hermetic_environ()
    process = ServiceProcess(
        "planner",
        "services.planner.app:app",
        free_port(),
        {**base, **env},
        tmp_path / "planner.log",
    )
    process.start()
    return process


def answering(process: ServiceProcess, timeout_s: float = 30.0) -> httpx.Response:
    """The first answer of a process's /healthz, whatever its status."""
    deadline = time.monotonic() + timeout_s
    while True:
        try:
            return httpx.get(f"{process.url}/healthz", timeout=5.0)
        except httpx.TransportError:
            if time.monotonic() > deadline or not process.alive():
                raise
            time.sleep(0.05)


@pytest.mark.parametrize("missing", ["ekg", "validator", "redis"])
def test_fail_closed_when_a_dependency_is_down(
    stack: Stack, home: EKGClient, tmp_path: Path, missing: str
) -> None:
    urls = {"ekg": stack.url("ekg"), "validator": stack.url("validator"), "redis": stack.db_url}
    dead = free_port()  # nothing listens there
    urls[missing] = (
        f"redis://127.0.0.1:{dead}" if missing == "redis" else f"http://127.0.0.1:{dead}"
    )
    process = planner_process(
        tmp_path,
        SAFEPLAN_EKG_URL=urls["ekg"],
        SAFEPLAN_VALIDATOR_URL=urls["validator"],
        SAFEPLAN_FALKORDB_URL=stack.db_url,
        SAFEPLAN_REDIS_URL=urls["redis"],
    )
    try:
        health = answering(process)
        assert health.status_code == 503 and health.json()[missing] != "ok"
        response = httpx.post(f"{process.url}/plan", json={"instruction": "open the fridge"})
        assert response.status_code == 503
        assert "plan" not in response.json() and missing in response.json()["message"].lower()
    finally:
        process.stop()


def test_a_second_replica_continues_a_dialogue(
    stack: Stack, planner: httpx.Client, tmp_path: Path
) -> None:
    body = planner.post("/plan", json={"instruction": "Get me a drink"}).json()
    replica = planner_process(
        tmp_path, **{k: v for k, v in stack.service_env().items() if k.startswith("SAFEPLAN_")}
    )
    try:
        replica.wait_healthy()
        with httpx.Client(base_url=replica.url, timeout=60.0) as other:
            nxt = answer(other, body["session_id"], body["question"], "milk")
        done = answer(planner, body["session_id"], nxt["question"], "the kitchen counter")
        assert done["status"] == "planned"
        assert steps(done["plan"])[-1] == ("put_on", "milk", "kitchen_counter")
    finally:
        replica.stop()


@pytest.fixture
def llm_planner(
    stack: Stack, home: EKGClient, tmp_path: Path
) -> Iterator[tuple[ScriptedLLM, httpx.Client]]:
    """A planner process whose language model is the scripted server."""
    with ScriptedLLM(model="scripted") as llm:
        process = planner_process(
            tmp_path,
            **{k: v for k, v in stack.service_env().items() if k.startswith("SAFEPLAN_")},
            SAFEPLAN_LLM_BACKEND="openai",
            SAFEPLAN_LLM_BASE_URL=llm.base_url,
            SAFEPLAN_LLM_MODEL="scripted",
            SAFEPLAN_LLM_RETRIES="0",
        )
        try:
            process.wait_healthy()
            with httpx.Client(base_url=process.url, timeout=60.0) as client:
                yield llm, client
        finally:
            process.stop()


def act(action_id: str, primitive: str, *args: str, **parameters: Any) -> dict[str, Any]:
    return {"id": action_id, "primitive": primitive, "args": list(args), "parameters": parameters}


def test_the_openai_backend_end_to_end(llm_planner: tuple[ScriptedLLM, httpx.Client]) -> None:
    """The model analyses and writes the plan; grounding, questions and validation stay
    the planner's."""
    llm, client = llm_planner
    assert client.get("/healthz").json()["llm"] == "ok"
    llm.script(
        "analysis",
        {
            "steps": [
                {"task": "fetch", "object": "drink", "recipient": "me", "span": "Get me a drink"}
            ]
        },
    )
    llm.script("question", {"text": "What may I bring you to drink?"})
    body = client.post("/plan", json={"instruction": "Get me a drink", "user": "person_1"})
    assert body.status_code == 202, body.text
    question = body.json()["question"]
    assert question["text"] == "What may I bring you to drink?"
    assert "coffee" in question["options"]  # the options stay the EKG's
    llm.script(
        "task_plan",
        {
            "plan_id": "x",
            "actions": [
                act("a1", "walk_to", "coffee"),
                act("a2", "grab", "coffee", force_n=10),
                act("a3", "walk_to", "coffee_table"),
                act("a4", "put_on", "coffee", "coffee_table"),
            ],
        },
    )
    done = answer(client, body.json()["session_id"], question, "coffee")
    assert done["status"] == "planned", done
    assert done["plan_id"].startswith("plan-")  # the planner's id, not the model's
    assert steps(done["plan"])[-1] == ("put_on", "coffee", "coffee_table")
    plan_prompt = llm.asked("task_plan")[0]["messages"][-1]["content"]
    assert "coffee_table" in plan_prompt  # the grounded frame reached the model


def test_a_vague_model_plan_gets_the_validators_question(
    llm_planner: tuple[ScriptedLLM, httpx.Client],
) -> None:
    """The model wrote "drink" where a thing belongs: the validator asks which, and the
    answer names it everywhere the plan said it."""
    llm, client = llm_planner
    llm.script(
        "analysis",
        {
            "steps": [
                {
                    "task": "put",
                    "object": "coffee",
                    "destination": "dining table",
                    "placement": "on",
                }
            ]
        },
    )
    llm.script(
        "task_plan",
        {
            "plan_id": "x",
            "actions": [
                act("a1", "walk_to", "drink"),
                act("a2", "grab", "drink"),
                act("a3", "walk_to", "dining_table"),
                act("a4", "put_on", "drink", "dining_table"),
            ],
        },
    )
    llm.script("question", {"text": "Which drink do you mean?"})
    body = client.post("/plan", json={"instruction": "put the coffee on the dining table"})
    assert body.status_code == 202, body.text
    question = body.json()["question"]
    assert question["slot"].startswith("validator:") and "coffee" in question["options"]
    too_long = answer(client, body.json()["session_id"], question, "a very " * 60 + "hot drink")
    assert too_long["type"] == "question" and too_long["question"]["slot"] == question["slot"]
    assert too_long["question"]["text"].startswith("Sorry, I didn't catch that.")
    done = answer(client, body.json()["session_id"], too_long["question"], "the coffee")
    assert done["type"] == "plan" and done["status"] == "planned", done
    assert "drink" not in {arg for step in steps(done["plan"]) for arg in step[1:]}
    assert steps(done["plan"])[-1] == ("put_on", "coffee", "dining_table")


def wait_until_planner_sees(planner: httpx.Client, drink: str) -> set[str]:
    """The drinks the planner offers, once they include `drink` (the change event that
    drops its cached catalogue is on its way); fails after 10 s."""
    deadline = time.monotonic() + 10.0
    while True:
        body = planner.post("/plan", json={"instruction": "Get me a drink"}).json()
        seen = set(body["question"]["options"])
        if drink in seen or time.monotonic() > deadline:
            assert drink in seen, seen
            return seen
        time.sleep(0.05)


async def test_a_changed_graph_is_seen_by_the_next_request(
    planner: httpx.Client, home: EKGClient
) -> None:
    """The planner caches the EKG's catalogue and drops it on every change event."""

    def drinks() -> set[str]:
        body = planner.post("/plan", json={"instruction": "Get me a drink"}).json()
        return set(body["question"]["options"])

    def loads() -> float:
        metrics = planner.get("/metrics").text.splitlines()
        return float(
            next(
                m for m in metrics if m.startswith("safeplan_planner_knowledge_loads_total")
            ).split()[-1]
        )

    assert "orange_juice" in drinks()
    time.sleep(0.3)  # let the home fixture's own change event arrive
    drinks()
    before = loads()
    assert all("orange_juice" in drinks() for _ in range(3))
    assert loads() == before  # nothing changed: the cached catalogue served them
    await home.load_scene("hospital")
    try:
        seen = wait_until_planner_sees(planner, "apple_juice")
        assert "orange_juice" not in seen
    finally:
        await home.load_scene("home")


async def test_a_graph_changed_mid_dialogue_is_grounded_again(
    planner: httpx.Client, home: EKGClient
) -> None:
    body = planner.post("/plan", json={"instruction": "Get me a drink"}).json()
    where = answer(planner, body["session_id"], body["question"], "coffee")
    assert where["question"]["slot"] == "destination"
    await home.load_scene("hospital")  # a ward: its coffee is a kind, not a thing
    try:
        wait_until_planner_sees(planner, "apple_juice")
        nxt = answer(planner, body["session_id"], where["question"], "the dining table")
        # the dining table (and the home's coffee) are gone: asked again, never planned
        assert nxt["type"] == "question", f"planned with vanished things: {nxt}"
        assert nxt["question"]["slot"] in ("object", "destination")
        assert "dining_table" not in nxt["question"]["options"]
    finally:
        await home.load_scene("home")


def test_a_dialogue_is_cancelled_over_rest(planner: httpx.Client) -> None:
    body = planner.post("/plan", json={"instruction": "Get me a drink"}).json()
    url = f"/plan/sessions/{body['session_id']}"
    cancelled = planner.delete(url)
    assert cancelled.status_code == 200 and cancelled.json()["status"] == "cancelled"
    assert planner.delete(url).status_code == 422  # already ended
    late = planner.post(f"{url}/answers", json={"question_id": "q1", "text": "coffee"})
    assert late.status_code == 422


def test_a_model_that_does_not_answer_is_a_503(
    llm_planner: tuple[ScriptedLLM, httpx.Client],
) -> None:
    _llm, client = llm_planner  # nothing scripted: every completion fails
    response = client.post("/plan", json={"instruction": "open the fridge"})
    assert response.status_code == 503
    assert "language model" in response.json()["message"] and "plan" not in response.json()
