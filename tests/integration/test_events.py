"""`WS /ekg/events` with a real WebSocket client: critical changes arrive at once."""

from __future__ import annotations

import asyncio
import json
from typing import Any

import pytest
from websockets.asyncio.client import connect

from services.contracts.ekg import ChangeEvent
from services.ekg.client import EKGClient


def obstacle(sensor: str, seq: int, **attributes: Any) -> dict[str, Any]:
    return {
        "sensor_id": sensor,
        "seq": seq,
        "stamp": 1_700_000_100.0 + seq,
        "kind": "obstacle",
        "entity": "chair_7",
        "attributes": attributes,
    }


async def next_event(socket: Any, timeout_s: float = 10.0) -> dict[str, Any]:
    return json.loads(await asyncio.wait_for(socket.recv(), timeout_s))  # type: ignore[no-any-return]


async def test_critical_event_arrives_over_a_real_websocket(home: EKGClient, sensor: str) -> None:
    async with connect(home.events_url()) as socket:
        await asyncio.sleep(0.2)  # the subscription is registered once the socket is open
        await home.observe([obstacle(sensor, 1, between=["kitchen", "dining_room"], radius_m=0.4)])
        event = ChangeEvent.model_validate(await next_event(socket))
        assert (event.kind, event.entity, event.critical) == ("obstacle", "chair_7", True)
        assert "corridor kitchen <-> dining_room" in event.summary and "blocked" in event.summary
        await home.observe([obstacle(sensor, 2, cleared=True)])
        cleared = ChangeEvent.model_validate(await next_event(socket))
        assert (
            cleared.seq > event.seq and "cleared" in cleared.summary and "open" in cleared.summary
        )


async def test_filters_and_queued_events(home: EKGClient, sensor: str) -> None:
    async with (
        connect(home.events_url(critical_only=True)) as critical_socket,
        connect(home.events_url(kinds=["temperature"])) as temperature_socket,
    ):
        await asyncio.sleep(0.2)
        await home.observe(
            [
                {
                    "sensor_id": sensor,
                    "seq": 1,
                    "stamp": 1.0,
                    "kind": "temperature",
                    "entity": "coffee",
                    "attributes": {"value_c": 40.0},
                },
                {
                    "sensor_id": sensor,
                    "seq": 2,
                    "stamp": 2.0,
                    "kind": "human",
                    "entity": "person_1",
                    "attributes": {"location": "hallway"},
                },
            ]
        )
        first = await next_event(critical_socket)
        assert (first["kind"], first["entity"]) == ("human", "person_1")
        queued = await next_event(temperature_socket)  # applied by the background consumer
        assert (queued["kind"], queued["critical"]) == ("temperature", False)
        assert "40.0" in queued["summary"]


async def test_scene_load_is_an_event(ekg: EKGClient) -> None:
    async with connect(ekg.events_url(kinds=["scene"])) as socket:
        await asyncio.sleep(0.2)
        await ekg.load_scene("home")
        event = await next_event(socket)
        assert (event["entity"], event["critical"]) == ("home", True)


async def test_client_iterator(home: EKGClient, sensor: str) -> None:
    async def first_event() -> ChangeEvent:
        async for event in home.events(kinds=["human"]):
            return event
        raise AssertionError("no event")

    task = asyncio.create_task(first_event())
    await asyncio.sleep(0.3)
    await home.observe(
        [
            {
                "sensor_id": sensor,
                "seq": 1,
                "stamp": 3.0,
                "kind": "human",
                "entity": "person_2",
                "attributes": {"location": "kitchen"},
            }
        ]
    )
    event = await asyncio.wait_for(task, 10)
    assert event.entity == "person_2"
    assert (await home.object("person_2")).location == "kitchen"


@pytest.mark.parametrize("query", ["", "?critical_only=true"])
async def test_socket_stays_open_without_events(ekg: EKGClient, query: str) -> None:
    async with connect(ekg.events_url() + query) as socket:
        with pytest.raises(TimeoutError):
            await asyncio.wait_for(socket.recv(), 0.3)
