"""Observation ingest keeps its promises through resets, crashes and poison input.

Dedup is scoped to the graph it protects, an observation counts as seen only once it
is applied (or queued), a queued observation that cannot be applied is dead-lettered
without stalling the rest, and stamps from the future are refused.
"""

from __future__ import annotations

import asyncio
import time
from collections.abc import AsyncIterator, Sequence
from pathlib import Path
from typing import Any

import httpx
import orjson
import pytest
import redis.asyncio as aioredis
from pydantic import TypeAdapter

from services.contracts.errors import InvalidInput, Unavailable
from services.domain.observations import Observation
from services.domain.scene import seed_document
from services.ekg.client import EKGClient
from services.ekg.ingest import Ingestor
from services.ekg.scenes import load_scene
from services.ekg.store import QueryCatalog, Statement
from services.ekg.store.base import Row
from services.ekg.store.embedded import EmbeddedFalkorDB
from services.ekg.store.falkordb import FalkorDBStore
from services.stack import Stack, free_port
from tests.conftest import ingest_on, ingestor_for

OBSERVATIONS: TypeAdapter[list[Observation]] = TypeAdapter(list[Observation])


def obstacle(sensor: str, seq: int, **attributes: Any) -> dict[str, Any]:
    return {
        "sensor_id": sensor,
        "seq": seq,
        "stamp": time.time(),
        "kind": "obstacle",
        "entity": f"box_{seq}",
        "attributes": {"between": ["kitchen", "dining_room"], "radius_m": 0.5, **attributes},
    }


async def route(ekg: EKGClient) -> list[str] | None:
    try:
        return (await ekg.path("kitchen", "living_room")).path
    except Exception:  # NotFound: no open route at all
        return None


async def test_dedup_is_scoped_to_the_loaded_graph(home: EKGClient, sensor: str) -> None:
    """A blocking obstacle re-sent after a scene reset is applied again, not refused as
    a duplicate of what the old graph had (and the route goes around it again)."""
    open_route = await route(home)
    assert open_route == ["kitchen", "dining_room", "living_room"]
    first = await home.observe([obstacle(sensor, 1)])
    assert first.applied == 1
    assert await route(home) != open_route
    await home.load_scene("home")  # the reset `make run` does at every start
    assert await route(home) == open_route
    again = await home.observe([obstacle(sensor, 1)])
    assert (again.applied, again.duplicates) == (1, 0)
    assert await route(home) != open_route
    # within one graph, a re-send is still a duplicate
    assert (await home.observe([obstacle(sensor, 1)])).duplicates == 1


@pytest.fixture
async def stack_redis(stack: Stack) -> AsyncIterator[aioredis.Redis]:
    """The session stack's Redis (the embedded FalkorDB), to queue entries directly."""
    client = aioredis.Redis.from_url(stack.db_url, decode_responses=True)
    try:
        yield client
    finally:
        await client.aclose()


async def test_observations_queued_for_a_replaced_graph_are_dropped(
    home: EKGClient, sensor: str, stack_redis: aioredis.Redis
) -> None:
    status = await home.ingest_status()
    stale = {
        "sensor_id": sensor,
        "seq": 1,
        "stamp": time.time(),
        "kind": "temperature",
        "entity": "coffee",
        "attributes": {"value_c": 31.0},
    }
    await stack_redis.incrby("safeplan:ekg:ingest:queued", 1)
    await stack_redis.xadd(
        "safeplan:ekg:observations",
        {"n": 1, "g": "a-graph-since-replaced", "a": 0, "o": orjson.dumps([stale])},
    )
    for _ in range(200):
        now = await home.ingest_status()
        if now.discarded_total > status.discarded_total:
            break
        await asyncio.sleep(0.05)
    assert now.discarded_total == status.discarded_total + 1
    assert (await home.object("coffee")).properties["temperature_c"] != 31.0


async def test_poison_observation_is_dead_lettered_and_the_rest_applied(
    home: EKGClient, sensor: str, stack_redis: aioredis.Redis
) -> None:
    """A queued entry that can never be applied (a NUL an old edge let through) is
    tried `ingest_max_attempts` times and set aside; the 9 good observations queued
    with it are applied, and later ones are not held up."""
    before = await home.ingest_status()
    good = [
        {
            "sensor_id": sensor,
            "seq": i,
            "stamp": time.time(),
            "kind": "object_state",
            "entity": "mug",
            "attributes": {"state": f"state_{i}"},
        }
        for i in range(9)
    ]
    poison = {**good[0], "seq": 99, "attributes": {"state": "bad\x00state"}}
    entry = [*good[:5], poison, *good[5:]]
    (generation,) = [r["generation"] for r in await home.query("scene_meta")]
    await stack_redis.incrby("safeplan:ekg:ingest:queued", len(entry))
    await stack_redis.xadd(
        "safeplan:ekg:observations",
        {"n": len(entry), "g": generation, "a": 0, "o": orjson.dumps(entry)},
    )
    for _ in range(200):
        status = await home.ingest_status()
        if status.dead_letters > before.dead_letters and status.pending == 0:
            break
        await asyncio.sleep(0.05)
    assert status.dead_letters == before.dead_letters + 1
    assert status.pending == 0
    assert status.applied_total >= before.applied_total + 9
    assert (await home.object("mug")).properties["state"] == "state_8"
    # the consumer goes on: a later observation is applied as usual
    later = {**good[0], "seq": 100, "attributes": {"state": "upright"}}
    assert (await home.observe([later])).queued == 1
    for _ in range(200):
        if (await home.object("mug")).properties["state"] == "upright":
            break
        await asyncio.sleep(0.05)
    assert (await home.object("mug")).properties["state"] == "upright"


async def test_nul_in_an_observation_attribute_is_refused_at_the_edge(
    ekg_url: str, home: EKGClient, sensor: str
) -> None:
    batch = [
        {
            "sensor_id": sensor,
            "seq": i,
            "stamp": time.time(),
            "kind": "object_state",
            "entity": "mug",
            "attributes": {"state": "bad\x00state" if i == 3 else "ok"},
        }
        for i in range(10)
    ]
    before = await home.ingest_status()
    response = httpx.post(f"{ekg_url}/ekg/observations", json={"observations": batch})
    assert response.status_code == 422, response.text
    (error,) = response.json()["errors"]
    assert error["path"] == "observations[3].attributes.state"
    after = await home.ingest_status()
    assert (after.pending, after.applied_total) == (before.pending, before.applied_total)


async def test_future_stamp_is_refused(ekg_url: str, home: EKGClient, sensor: str) -> None:
    """One far-future stamp would keep its sensor fresh for ever."""
    for stamp in (1e300, time.time() + 60.0):
        force = {
            "sensor_id": "/gripper/wrench",
            "seq": int(stamp) % 1_000_000,
            "stamp": stamp,
            "kind": "force",
            "entity": "robot_1",
            "attributes": {"value_n": 1.0},
        }
        with pytest.raises(InvalidInput) as info:
            await home.observe([force])
        assert info.value.errors[0]["path"] == "observations[0].stamp"
        assert "ahead of the EKG's clock" in info.value.errors[0]["msg"]
    (row,) = await home.query("action_constraints", {"action": "grasp_1"})
    assert row["last_seen"] is None or row["last_seen"] < time.time() + 5.0
    small_skew = {**force, "seq": 1, "stamp": time.time() + 1.0}  # within the 5 s allowed
    assert (await home.observe([small_skew])).accepted == 1


# --- a crash between dedupe and the graph write (in process, real FalkorDB) ---------


class CrashingStore(FalkorDBStore):
    """The real FalkorDB store, whose database is killed (SIGKILL) just before a write:
    the crash of the defect, between the dedupe script and the graph write."""

    database: EmbeddedFalkorDB
    crash_next_write = False

    async def write(self, statements: Sequence[Statement]) -> list[list[Row]]:
        if self.crash_next_write:
            self.crash_next_write = False
            self.database.kill()
        return await super().write(statements)


@pytest.fixture
async def crashable(tmp_path: Path) -> AsyncIterator[tuple[Ingestor, CrashingStore]]:
    database = EmbeddedFalkorDB(free_port(), tmp_path)
    database.start()
    store = CrashingStore(QueryCatalog("falkordb"), url=database.url, graph="ekg", timeout_s=5.0)
    store.database = database
    await store.ensure_schema()
    await load_scene(store, seed_document("home"), 0.7)
    try:
        async with ingest_on(store, database.url) as ingestor:
            yield ingestor, store
    finally:
        await store.close()
        store.database.stop()


async def test_critical_observation_never_applied_is_not_a_duplicate(
    crashable: tuple[Ingestor, CrashingStore],
) -> None:
    ingestor, store = crashable
    observations = OBSERVATIONS.validate_python([obstacle("/lidar", 7)])
    store.crash_next_write = True
    with pytest.raises(Unavailable):
        await ingestor.submit(observations)
    restarted = EmbeddedFalkorDB(store.database.port, store.database.data_dir.parent)
    restarted.start()  # the append-only file brings back what the dedupe script wrote
    store.database = restarted
    for _ in range(100):
        try:
            result = await ingestor.submit(observations)
            break
        except Unavailable:
            await asyncio.sleep(0.05)  # the clients reconnect
    assert (result.applied, result.duplicates) == (1, 0)
    rows = await store.run("objects_detail", {"names": ["box_7"]})
    assert rows and rows[0]["labels"] == ["Obstacle"]
    again = await ingestor.submit(observations)
    assert again.duplicates == 1  # applied now: a re-send is a duplicate


class RedisKillingStore(FalkorDBStore):
    """The real FalkorDB store; the separate Redis of streams and dedup dies (SIGKILL)
    right after the graph write, before the change event is published."""

    redis_server: EmbeddedFalkorDB

    async def write(self, statements: Sequence[Statement]) -> list[list[Row]]:
        rows = await super().write(statements)
        self.redis_server.kill()
        return rows


async def test_redis_down_during_ingest_is_unavailable(tmp_path: Path) -> None:
    """Redis lost half-way through a critical observation is `Unavailable` (503), not
    a ConnectionError (500); the retry applies it."""
    graph_db = EmbeddedFalkorDB(free_port(), tmp_path / "graph")
    redis_server = EmbeddedFalkorDB(free_port(), tmp_path / "redis")
    graph_db.start()
    redis_server.start()
    store = RedisKillingStore(
        QueryCatalog("falkordb"), url=graph_db.url, graph="ekg", timeout_s=5.0
    )
    store.redis_server = redis_server
    redis = aioredis.Redis.from_url(redis_server.url, decode_responses=True)
    try:
        await store.ensure_schema()
        await load_scene(store, seed_document("home"), 0.7)
        ingestor = ingestor_for(store, redis)
        with pytest.raises(Unavailable):
            await ingestor.submit(OBSERVATIONS.validate_python([obstacle("/lidar", 3)]))
    finally:
        await redis.aclose()
        await store.close()
        graph_db.stop()
        redis_server.stop()
