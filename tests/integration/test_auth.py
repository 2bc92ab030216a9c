"""With SAFEPLAN_TOKEN set, every endpoint but /healthz needs the bearer token."""

from __future__ import annotations

import json
import time
from collections.abc import Iterator
from pathlib import Path

import httpx
import pytest
from websockets.asyncio.client import connect
from websockets.exceptions import ConnectionClosed

from services.contracts.errors import Unauthorized
from services.ekg.client import EKGClient
from services.stack import Stack
from tests.conftest import start_stack

TOKEN = "s3cret-token"


@pytest.fixture(scope="module")
def secured(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Stack]:
    stack = start_stack(
        Path(tmp_path_factory.mktemp("secured")), scene="home", env={"SAFEPLAN_TOKEN": TOKEN}
    )
    try:
        yield stack
    finally:
        stack.stop()


def test_endpoints_need_the_token(secured: Stack) -> None:
    url = secured.url("ekg")
    assert httpx.get(f"{url}/healthz").status_code == 200
    for path in ("/ekg/scene", "/ekg/scenes", "/ekg/queries", "/metrics", "/ekg/objects/mug"):
        response = httpx.get(f"{url}{path}")
        assert response.status_code == 401, path
        assert response.headers["www-authenticate"] == "Bearer"
        assert response.json()["error"] == "unauthorized"
        wrong = httpx.get(f"{url}{path}", headers={"Authorization": "Bearer nope"})
        assert wrong.status_code == 401
        right = httpx.get(f"{url}{path}", headers={"Authorization": f"Bearer {TOKEN}"})
        assert right.status_code == 200, path


def test_refused_writes_change_nothing(secured: Stack) -> None:
    url = secured.url("ekg")
    assert httpx.post(f"{url}/ekg/scene", json={"name": "office"}).status_code == 401
    info = httpx.get(f"{url}/ekg/scene", headers={"Authorization": f"Bearer {TOKEN}"}).json()
    assert info["scene"] == "home"


async def test_client_with_token(secured: Stack) -> None:
    async with EKGClient(secured.url("ekg"), token=TOKEN) as ekg:
        assert (await ekg.object("mug")).location == "dining_room"
    async with EKGClient(secured.url("ekg")) as anonymous:
        with pytest.raises(Unauthorized):
            await anonymous.scene()


async def test_websocket_needs_the_token(secured: Stack) -> None:
    ws = secured.url("ekg").replace("http://", "ws://") + "/ekg/events"
    with pytest.raises(ConnectionClosed) as info:
        async with connect(ws) as socket:
            await socket.recv()
    assert info.value.rcvd is not None and info.value.rcvd.code == 4401
    async with connect(ws, additional_headers={"Authorization": f"Bearer {TOKEN}"}) as socket:
        await socket.ping()
    async with connect(f"{ws}?token={TOKEN}") as socket:
        await socket.ping()


def test_the_validator_needs_the_token_and_passes_it_on(secured: Stack) -> None:
    url = secured.url("validator")
    plan = {
        "plan": {
            "plan_id": "p",
            "actions": [{"id": "w", "primitive": "walk_to", "args": ["kitchen"]}],
        }
    }
    assert httpx.get(f"{url}/healthz").json()["status"] == "ok"  # it reaches the EKG with the token
    assert httpx.post(f"{url}/validate", json=plan).status_code == 401
    answer = httpx.post(f"{url}/validate", json=plan, headers={"Authorization": f"Bearer {TOKEN}"})
    assert answer.status_code == 200 and answer.json()["verdict"] == "approved"


async def test_the_planner_needs_the_token_and_passes_it_on(secured: Stack) -> None:
    url = secured.url("planner")
    auth = {"Authorization": f"Bearer {TOKEN}"}
    # healthy means it reached the EKG (events included) and the validator with the token
    assert httpx.get(f"{url}/healthz").json()["status"] == "ok"
    assert httpx.post(f"{url}/plan", json={"instruction": "open the fridge"}).status_code == 401
    done = httpx.post(f"{url}/plan", json={"instruction": "open the fridge"}, headers=auth)
    assert done.status_code == 200 and done.json()["status"] == "planned"
    assert httpx.get(f"{url}/plans/{done.json()['plan_id']}").status_code == 401
    started = httpx.post(f"{url}/plan", json={"instruction": "Get me a drink"}, headers=auth)
    assert started.status_code == 202
    ws = url.replace("http://", "ws://") + started.json()["dialogue"]
    with pytest.raises(ConnectionClosed) as info:
        async with connect(ws) as socket:
            await socket.recv()
    assert info.value.rcvd is not None and info.value.rcvd.code == 4401
    async with connect(ws, additional_headers=auth) as socket:
        assert json.loads(await socket.recv())["type"] == "question"


async def test_the_bridge_needs_the_token_and_passes_it_on(secured: Stack) -> None:
    url = secured.url("bridge")
    auth = {"Authorization": f"Bearer {TOKEN}"}
    assert httpx.get(f"{url}/healthz").json()["status"] == "ok"  # reached EKG and validator
    plan = {"plan_id": "p", "actions": [{"id": "o", "primitive": "open", "args": ["fridge"]}]}
    assert httpx.post(f"{url}/bridge/executions", json={"plan": plan}).status_code == 401
    assert httpx.get(f"{url}/bridge/replays/replay-x").status_code == 401
    started = httpx.post(
        f"{url}/bridge/executions", json={"plan": plan, "time_scale": 0}, headers=auth
    )
    assert started.status_code == 202, started.text  # validated with the token
    execution_id = started.json()["execution_id"]
    ws = url.replace("http://", "ws://") + f"/bridge/telemetry?execution_id={execution_id}"
    with pytest.raises(ConnectionClosed) as info:
        async with connect(ws) as socket:
            await socket.recv()
    assert info.value.rcvd is not None and info.value.rcvd.code == 4401
    async with connect(f"{ws}&token={TOKEN}") as socket:
        first = json.loads(await socket.recv())
    assert first["type"] == "started"
    for _ in range(200):
        status = httpx.get(f"{url}/bridge/executions/{execution_id}", headers=auth).json()
        if status["trace_recorded"]:
            break
        time.sleep(0.05)
    assert status["state"] == "succeeded", status["reason"]
    assert status["trace_recorded"]  # the EKG took it, with the token
