"""The graph survives the database process being killed (SIGKILL) and restarted."""

from __future__ import annotations

import asyncio
from collections.abc import Iterator
from pathlib import Path

import pytest

from services.ekg.client import EKGClient
from services.ekg.store.embedded import EmbeddedFalkorDB, wait_for_rewrite
from services.stack import Stack
from tests.conftest import start_stack


@pytest.fixture
def own_stack(tmp_path: Path) -> Iterator[Stack]:
    stack = start_stack(tmp_path, scene="home", services=["ekg"])
    try:
        yield stack
    finally:
        stack.stop()


async def test_data_survives_kill_and_restart(own_stack: Stack) -> None:
    async with EKGClient(own_stack.url("ekg"), timeout_s=30) as ekg:
        await ekg.observe(
            [
                {
                    "sensor_id": "/p",
                    "seq": 1,
                    "stamp": 5.0,
                    "kind": "obstacle",
                    "entity": "chair_7",
                    "attributes": {"between": ["kitchen", "dining_room"], "radius_m": 0.4},
                }
            ]
        )
        wait_for_rewrite(own_stack.db_url)
        assert own_stack.database is not None
        own_stack.database.kill()
        assert (await ekg.health()).status == "unavailable"
        restarted = EmbeddedFalkorDB(own_stack.db_port, own_stack.data_dir)
        restarted.start()
        own_stack.database = restarted
        for _ in range(100):  # the service reconnects on its own
            if (await ekg.health()).status == "ok":
                break
            await asyncio.sleep(0.1)
        assert (await ekg.scene()).scene == "home"
        assert (await ekg.path("kitchen", "living_room")).path == [
            "kitchen",
            "hallway",
            "living_room",
        ]
        assert (await ekg.object("chair_7")).labels == ["Obstacle"]
