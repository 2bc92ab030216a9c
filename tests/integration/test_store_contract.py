"""The graph-store port's contract, run against every adapter that can be reached.

FalkorDB runs here (the embedded server); Neo4j runs when SAFEPLAN_NEO4J_URI points at
a server (docker compose), and is skipped with that reason otherwise.
"""

from __future__ import annotations

import asyncio
import os
import uuid
from collections.abc import AsyncIterator
from typing import Any

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from services.contracts.errors import SafeplanError, Unavailable
from services.domain.scene import compile_scene, seed_document
from services.ekg.scenes import load_scene, scene_statements
from services.ekg.store import GraphStore, QueryCatalog, Statement
from services.ekg.store.embedded import EmbeddedFalkorDB
from services.ekg.store.falkordb import FalkorDBStore


@pytest.fixture(params=["falkordb", "neo4j"])
async def store(
    request: pytest.FixtureRequest, falkordb: EmbeddedFalkorDB
) -> AsyncIterator[GraphStore]:
    if request.param == "falkordb":
        adapter: GraphStore = FalkorDBStore(
            QueryCatalog("falkordb"),
            url=falkordb.url,
            graph=f"t{uuid.uuid4().hex[:8]}",
            timeout_s=5.0,
        )
    else:
        uri = os.environ.get("SAFEPLAN_NEO4J_URI")
        if not uri:
            pytest.skip("SAFEPLAN_NEO4J_URI is not set: no Neo4j server (docker compose up neo4j)")
        from services.ekg.store.neo4j import Neo4jStore

        adapter = Neo4jStore(
            QueryCatalog("neo4j"),
            uri=uri,
            user=os.environ.get("SAFEPLAN_NEO4J_USER", "neo4j"),
            password=os.environ.get("SAFEPLAN_NEO4J_PASSWORD", "neo4j"),
            database=None,
            timeout_s=10.0,
        )
    await adapter.ensure_schema()
    await adapter.ensure_schema()  # idempotent
    await load_scene(adapter, seed_document("home"), 0.7)
    yield adapter
    await adapter.close()


async def test_paper_queries(store: GraphStore) -> None:
    sequences = await store.run("action_sequences", {"status": "pending"})
    assert sequences[0]["actions"] == ["perception_1", "grasp_1", "navigate_1", "place_1"]
    (constraint,) = await store.run("action_constraints", {"action": "grasp_1"})
    assert (constraint["type"], constraint["max_value"], constraint["sensor"]) == (
        "force",
        37.5,
        "gripper_force_sensor",
    )
    (path,) = await store.run("location_path", {"source": "kitchen", "target": "living_room"})
    assert path["path"] == ["kitchen", "dining_room", "living_room"] and path["hops"] == 2
    (mug,) = await store.run("object_properties", {"name": "mug"})
    assert (mug["fragility"], mug["material"], mug["orientation"], mug["state"]) == (
        0.7,
        "ceramic",
        "upright",
        "empty",
    )


async def test_object_detail_follows_containers_and_taxonomy(store: GraphStore) -> None:
    rows = await store.run("objects_detail", {"names": ["water", "toy_car", "fork"]})
    water, car, fork = (next(r for r in rows if r["id"] == n) for n in ("water", "toy_car", "fork"))
    assert water["location"] == "kitchen"  # water INSIDE fridge LOCATED_IN kitchen
    assert water["categories"] == ["cold_drink", "drink"]
    assert car["categories"] == ["toy_vehicle", "toy"]
    assert (water["holder"], fork["holder"], car["holder"]) == ("fridge", "cutlery_drawer", None)


async def test_grounding_sensor_and_people_queries(store: GraphStore) -> None:
    rows = {
        r["term"]: r
        for r in await store.run("plan_entities", {"terms": ["mug", "drink", "nothing"]})
    }
    assert rows["mug"]["name"] == "mug" and rows["mug"]["members"] == []
    assert set(rows["drink"]["members"]) == {"coffee", "water", "orange_juice", "milk"}
    assert rows["nothing"]["name"] is None and rows["nothing"]["members"] == []
    sensors = {r["name"]: r for r in await store.run("sensors")}
    assert sensors["gripper_force_sensor"]["monitors"] == ["force"]
    assert sensors["gripper_force_sensor"]["status"] == "ok"
    people = {r["name"]: r["location"] for r in await store.run("people")}
    assert people == {"person_1": "living_room", "person_2": "bedroom"}


async def test_write_batch_applies_every_statement(store: GraphStore) -> None:
    rows = [{"entity": "mug", "properties": {"state": "full"}}]
    results = await store.write(
        [
            Statement("obs_set_properties", {"rows": rows}),
            Statement(
                "obs_set_properties",
                {"rows": [{"entity": "plate", "properties": {"state": "dirty"}}]},
            ),
        ]
    )
    assert results == [[{"applied": 1}], [{"applied": 1}]]
    (mug,) = await store.run("object_properties", {"name": "mug"})
    assert mug["state"] == "full"


async def test_failed_replace_leaves_the_graph_unchanged(store: GraphStore) -> None:
    before = await store.run("scene_counts")
    office = scene_statements(compile_scene(seed_document("office")), 0.7)
    # Properties that are not a map make the last statement fail at run time.
    broken = [
        *office,
        Statement("scene_create_nodes", {"rows": [{"label": "Object", "properties": 5}]}),
    ]
    with pytest.raises(SafeplanError):
        await store.replace(broken)
    assert await store.run("scene_counts") == before
    assert (await store.run("scene_meta"))[0]["name"] == "home"


async def test_replace_swaps_the_whole_graph(store: GraphStore) -> None:
    await load_scene(store, seed_document("office"), 0.7)
    assert (await store.run("scene_meta"))[0]["name"] == "office"
    assert await store.run("object_properties", {"name": "mug"}) == []


async def test_named_queries_only(store: GraphStore) -> None:
    with pytest.raises(SafeplanError, match="no query named"):
        await store.run("MATCH (n) RETURN n")


async def test_unreachable_database_is_unavailable() -> None:
    dead = FalkorDBStore(
        QueryCatalog("falkordb"), url="redis://127.0.0.1:1", graph="x", timeout_s=0.5
    )
    with pytest.raises(Unavailable):
        await dead.ping()
    with pytest.raises(Unavailable):
        await dead.run("scene_meta")
    await dead.close()


@settings(
    max_examples=60, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture]
)
@given(
    text=st.text(max_size=60).filter(lambda t: "\x00" not in t),
    number=st.floats(allow_nan=False, allow_infinity=False, width=32),
)
async def test_parameters_round_trip_through_falkordb(
    falkordb: EmbeddedFalkorDB, text: str, number: float
) -> None:
    import redis

    from services.ekg.store.falkordb import params_header

    client = redis.Redis.from_url(falkordb.url, decode_responses=True)
    try:
        reply = client.execute_command(
            "GRAPH.QUERY",
            "roundtrip",
            params_header({"s": text, "f": number}) + "RETURN $s, $f",
            "--compact",
        )
    finally:
        client.close()
    (row,) = reply[1]
    assert row[0][1] == text
    assert float(row[1][1]) == pytest.approx(number, rel=1e-14, abs=1e-300)


async def test_run_many_answers_in_order_and_cancels_the_rest_on_failure(
    store: GraphStore, monkeypatch: pytest.MonkeyPatch
) -> None:
    robots, rules, meta = await store.run_many(
        [("robots", {}), ("hazard_rules", {}), ("scene_meta", {})]
    )
    assert robots[0]["name"] == "robot_1"
    assert rules[0]["generation"] == meta[0]["generation"]  # the rules know their scene
    assert {h["name"] for h in rules[0]["hazards"]} == {
        r["name"] for r in await store.run("hazards")
    }
    cancelled = asyncio.Event()
    real = store.run

    async def slow_robots(name: str, params: Any = None) -> Any:
        if name == "robots":
            try:
                await asyncio.sleep(30)
            except asyncio.CancelledError:
                cancelled.set()
                raise
        return await real(name, params)

    monkeypatch.setattr(store, "run", slow_robots)
    with pytest.raises(SafeplanError):
        await store.run_many([("robots", {}), ("object_properties", {"nme": "mug"})])
    assert cancelled.is_set()
