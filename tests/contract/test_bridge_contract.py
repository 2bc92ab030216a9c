"""The bridge's HTTP and WebSocket contract (`SAFEPLAN_BRIDGE_URL`, else the embedded
stack), checked against the committed JSON Schemas. Bags are files on the bridge's
machine, so only the refusals of a replay are part of this contract."""

from __future__ import annotations

import json
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import httpx
import jsonschema
import pytest
from websockets.sync.client import connect

SCHEMAS = Path(__file__).parents[2] / "api" / "schemas"
PLAN = {
    "plan_id": "contract-open-fridge",
    "actions": [
        {"id": "walk_to_1", "primitive": "walk_to", "args": ["fridge"]},
        {"id": "open_1", "primitive": "open", "args": ["fridge"]},
    ],
}


def schema(name: str) -> dict[str, Any]:
    return json.loads((SCHEMAS / f"{name}.schema.json").read_text())  # type: ignore[no-any-return]


@pytest.fixture
def http(
    request: pytest.FixtureRequest, ekg_base_url: str, auth_headers: dict[str, str]
) -> Iterator[httpx.Client]:
    from tests.contract.conftest import base_url

    httpx.post(
        f"{ekg_base_url}/ekg/scene", json={"name": "home"}, headers=auth_headers
    ).raise_for_status()
    with httpx.Client(
        base_url=base_url(request, "bridge"), headers=auth_headers, timeout=60.0
    ) as client:
        yield client


def test_health(http: httpx.Client) -> None:
    body = http.get("/healthz").json()
    assert body["status"] == "ok" and {"ekg", "validator", "planner", "simulator"} <= set(body)


def test_an_execution_runs_and_its_messages_match_the_schemas(
    http: httpx.Client, auth_headers: dict[str, str]
) -> None:
    started = http.post("/bridge/executions", json={"plan": PLAN, "time_scale": 0})
    assert started.status_code == 202, started.text
    execution_id = started.json()["execution_id"]
    ws = str(http.base_url).replace("http://", "ws://").rstrip("/")
    with connect(
        f"{ws}/bridge/telemetry?execution_id={execution_id}", additional_headers=auth_headers
    ) as socket:
        messages = [json.loads(m) for m in socket]
    for message in messages:
        jsonschema.validate(message, schema("telemetry"))
    assert messages[-1]["type"] == "done", messages[-3:]
    for _ in range(100):
        status = http.get(f"/bridge/executions/{execution_id}").json()
        if status["trace_recorded"]:
            break
        time.sleep(0.1)
    jsonschema.validate(status, schema("execution-status"))
    assert status["state"] == "succeeded"


def test_refusals(http: httpx.Client) -> None:
    missing = http.post("/bridge/replays", json={"bag": "/no/such/bag"})
    assert missing.status_code == 422 and missing.json()["errors"][0]["loc"] == ["body", "bag"]
    assert http.get("/bridge/executions/exec-none").status_code == 404
    assert http.post("/bridge/executions", json={}).status_code == 422
