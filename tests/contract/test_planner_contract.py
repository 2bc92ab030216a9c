"""The planner's HTTP and WebSocket contract (`SAFEPLAN_PLANNER_URL`, else the embedded
stack): the shapes a client may rely on, checked against the committed JSON Schemas."""

from __future__ import annotations

import json
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import httpx
import jsonschema
import pytest
from websockets.sync.client import connect

SCHEMAS = Path(__file__).parents[2] / "api" / "schemas"


def schema(name: str) -> dict[str, Any]:
    return json.loads((SCHEMAS / f"{name}.schema.json").read_text())  # type: ignore[no-any-return]


@pytest.fixture
def http(
    planner_base_url: str, ekg_base_url: str, auth_headers: dict[str, str]
) -> Iterator[httpx.Client]:
    httpx.post(
        f"{ekg_base_url}/ekg/scene", json={"name": "home"}, headers=auth_headers
    ).raise_for_status()
    with httpx.Client(base_url=planner_base_url, headers=auth_headers, timeout=60.0) as client:
        yield client


def test_health(http: httpx.Client) -> None:
    body = http.get("/healthz").json()
    assert body["status"] == "ok" and {"backend", "ekg", "validator", "redis"} <= set(body)


def test_a_plan_without_questions(http: httpx.Client) -> None:
    response = http.post("/plan", json={"instruction": "open the fridge"})
    assert response.status_code == 200
    body = response.json()
    jsonschema.validate(body, schema("plan-result"))
    assert {"status", "plan_id", "instruction", "plan", "validation"} <= set(body)
    assert body["status"] == "planned"
    assert http.get(f"/plans/{body['plan_id']}").json()["plan_id"] == body["plan_id"]


def test_a_dialogue_over_rest_then_the_websocket(
    http: httpx.Client, planner_base_url: str, auth_headers: dict[str, str]
) -> None:
    started = http.post("/plan", json={"instruction": "Get me a drink"})
    assert started.status_code == 202
    body = started.json()
    jsonschema.validate(body, schema("clarification"))
    question = body["question"]
    assert set(question) == {"id", "text", "options", "slot"} and question["options"]
    reply = http.post(
        f"/plan/sessions/{body['session_id']}/answers",
        json={"question_id": question["id"], "text": question["options"][0]},
    ).json()
    server_message = schema("dialogue-server-message")
    jsonschema.validate(reply, server_message)
    assert reply["type"] == "question"
    url = planner_base_url.replace("http", "ws", 1) + body["dialogue"]
    with connect(url, additional_headers=auth_headers) as socket:
        pending = json.loads(socket.recv())
        assert pending == reply  # the pending question first, on connect
        message = {"type": "answer", "question_id": pending["question"]["id"], "text": "1"}
        jsonschema.validate(message, schema("dialogue-client-message"))
        socket.send(json.dumps(message))
        done = json.loads(socket.recv())
    jsonschema.validate(done, server_message)
    assert done["type"] == "plan" and done["status"] in ("planned", "rejected")
    view = http.get(f"/plan/sessions/{body['session_id']}").json()
    assert view["status"] == done["status"] and len(view["history"]) == 2
    assert set(view["history"][0]) == {"question", "answer"}


def test_errors(http: httpx.Client) -> None:
    for payload in ({"instruction": ""}, {"instruction": "x" * 2001}, {}):
        response = http.post("/plan", json=payload)
        assert response.status_code == 422
        jsonschema.validate(response.json(), schema("error"))
        assert response.json()["errors"][0]["loc"][:2] == ["body", "instruction"]
    assert http.get(f"/plan/sessions/{'0' * 32}").status_code == 404
    assert http.get("/plans/nothing-here").status_code == 404
