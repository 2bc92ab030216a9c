"""Export -> reload is the same graph after any sequence of observations (hypothesis).

Random observations go through the real ingest into the real FalkorDB; the graph is
exported as a scene document, loaded again, and compared node by node and edge by
edge, properties included. (An obstacle observed and then cleared used to come back
with its two AT edges: 202 edges became 204.)
"""

from __future__ import annotations

import time
import uuid
from collections.abc import AsyncIterator
from typing import Any

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from pydantic import TypeAdapter

from services.contracts.errors import InvalidInput
from services.domain.observations import Observation
from services.domain.scene import parse_document, seed_document
from services.ekg.ingest import Ingestor
from services.ekg.scenes import export_scene, load_scene
from services.ekg.store import QueryCatalog
from services.ekg.store.embedded import EmbeddedFalkorDB
from services.ekg.store.falkordb import FalkorDBStore
from tests.conftest import ingest_on

OBSERVATIONS: TypeAdapter[list[Observation]] = TypeAdapter(list[Observation])
HOME = seed_document("home")
CORRIDORS = [c.between for c in HOME.corridors]
ROOMS = [loc.name for loc in HOME.locations if loc.kind == "room"]
SURFACES = [loc.name for loc in HOME.locations if loc.kind == "surface"]
OBJECTS = [o.name for o in HOME.objects if (o.weight_kg or 0.0) < 10.0]
CONTAINERS = [o.name for o in HOME.objects if "container" in o.tags]
SENSORS = [s.name for s in HOME.sensors]
OBSTACLES = ["chair_9", "box_3", "bag_1"]
PEOPLE = ["person_1", "visitor_7"]
coordinate = st.floats(-5.0, 15.0, allow_nan=False)


@st.composite
def an_observation(draw: st.DrawFn) -> dict[str, Any]:
    kind = draw(
        st.sampled_from(
            ["obstacle", "obstacle_at", "cleared", "human", "left", "pose", "state",
             "temperature", "force", "proximity", "robot", "sensor", "relation"]
        )
    )  # fmt: skip
    entity = draw(st.sampled_from(OBJECTS))
    attributes: dict[str, Any] = {}
    relations: list[dict[str, Any]] = []
    if kind == "obstacle":
        entity = draw(st.sampled_from(OBSTACLES))
        attributes = {"between": draw(st.sampled_from(CORRIDORS)), "radius_m": 0.3}
    elif kind == "obstacle_at":
        kind, entity = "obstacle", draw(st.sampled_from(OBSTACLES))
        attributes = {
            "location": draw(st.sampled_from(ROOMS)),
            "radius_m": draw(st.floats(0.1, 0.5)),
            "x": draw(coordinate),
            "y": draw(coordinate),
        }
    elif kind == "cleared":
        kind, entity = "obstacle", draw(st.sampled_from(OBSTACLES))
        attributes = {"cleared": True}
    elif kind == "human":
        entity = draw(st.sampled_from(PEOPLE))
        attributes = {"location": draw(st.sampled_from(ROOMS)), "x": draw(coordinate), "y": 1.0}
    elif kind == "left":
        kind, entity = "human", draw(st.sampled_from(PEOPLE))
        attributes = {"cleared": True}
    elif kind == "pose":
        kind = "object_pose"
        attributes = {
            "x": draw(coordinate),
            "y": draw(coordinate),
            "location": draw(st.sampled_from(ROOMS + SURFACES)),
        }
    elif kind == "state":
        kind = "object_state"
        attributes = {"state": draw(st.sampled_from(["open", "closed", "full", "empty"]))}
        if draw(st.booleans()):
            attributes["fill_level"] = draw(st.floats(0.0, 1.0))
    elif kind == "temperature":
        attributes = {"value_c": draw(st.floats(0.0, 120.0))}
    elif kind == "force":
        attributes = {"value_n": draw(st.floats(0.0, 60.0))}
    elif kind == "proximity":
        attributes = {"distance_m": draw(st.floats(0.0, 3.0)), "to": "person_1"}
    elif kind == "robot":
        kind, entity = "robot_state", "robot_1"
        attributes = {"x": draw(coordinate), "y": 1.0, "location": draw(st.sampled_from(ROOMS))}
        if draw(st.booleans()):
            attributes["battery_pct"] = draw(st.floats(0.0, 100.0))
    elif kind == "sensor":
        kind, entity = "sensor_status", draw(st.sampled_from(SENSORS))
        attributes = {"status": draw(st.sampled_from(["ok", "degraded", "offline"]))}
    else:
        rel_type = draw(st.sampled_from(["ON_TOP_OF", "INSIDE", "NEXT_TO", "NEXT_TO"]))
        target = draw(
            st.sampled_from(
                CONTAINERS if rel_type == "INSIDE" else SURFACES if rel_type == "ON_TOP_OF"
                else OBJECTS
            )
        )  # fmt: skip
        remove = rel_type == "NEXT_TO" and draw(st.booleans())
        relations = [{"type": rel_type, "target": target, "remove": remove}]
    return {
        "kind": kind,
        "entity": entity,
        "attributes": attributes,
        "relations": relations,
    }


def snapshot(rows: tuple[list[dict[str, Any]], list[dict[str, Any]]]) -> Any:
    nodes, edges = rows
    return (
        [(r["id"], tuple(r["labels"]), _frozen(r["properties"])) for r in nodes],
        [(r["type"], r["source"], r["target"], _frozen(r["properties"] or {})) for r in edges],
    )


def _frozen(props: dict[str, Any]) -> tuple[tuple[str, Any], ...]:
    """Properties, comparable: FalkorDB answers doubles with 15 significant digits, so a
    value derived again from a reloaded one may differ in the 15th (compare 12)."""

    def plain(value: Any) -> Any:
        if isinstance(value, float):
            return float(f"{value:.12g}")
        return tuple(plain(v) for v in value) if isinstance(value, list) else value

    return tuple(sorted((k, plain(v)) for k, v in props.items()))


@pytest.fixture
async def ekg_parts(
    falkordb: EmbeddedFalkorDB,
) -> AsyncIterator[tuple[FalkorDBStore, Ingestor]]:
    store = FalkorDBStore(
        QueryCatalog("falkordb"), url=falkordb.url, graph=f"rt{uuid.uuid4().hex[:6]}", timeout_s=5
    )
    await store.ensure_schema()
    try:
        async with ingest_on(store, falkordb.url) as ingestor:
            yield store, ingestor
    finally:
        await store.close()


async def graph_rows(store: FalkorDBStore) -> tuple[list[dict[str, Any]], list[dict[str, Any]]]:
    return await store.run("export_nodes"), await store.run("export_edges")


@settings(
    max_examples=40,
    deadline=None,
    suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow],
)
@given(steps=st.lists(an_observation(), min_size=1, max_size=8))
async def test_export_reload_is_the_same_graph_after_observations(
    ekg_parts: tuple[FalkorDBStore, Ingestor], steps: list[dict[str, Any]]
) -> None:
    store, ingestor = ekg_parts
    await load_scene(store, HOME, 0.7)
    sensor = f"/rt/{uuid.uuid4().hex[:8]}"
    for seq, step in enumerate(steps):
        observation = {**step, "sensor_id": sensor, "seq": seq, "stamp": time.time()}
        try:
            await ingestor.submit(OBSERVATIONS.validate_python([observation]))
        except InvalidInput:
            continue  # refused (an unknown entity to clear, a placement cycle): nothing changed
        while (await ingestor.status()).pending:
            await ingestor.drain_once(10)
    before = await graph_rows(store)
    document = await export_scene(store)
    # what a user does: the document goes out as JSON and comes back validated
    await load_scene(store, parse_document(document.model_dump(mode="json")), 0.7)
    after = await graph_rows(store)
    (nodes_a, edges_a), (nodes_b, edges_b) = snapshot(after), snapshot(before)
    assert set(nodes_a) ^ set(nodes_b) == set() and set(edges_a) ^ set(edges_b) == set(), (
        "lost: " + repr(sorted((set(nodes_b) - set(nodes_a)) | (set(edges_b) - set(edges_a))))
        + " gained: " + repr(sorted((set(nodes_a) - set(nodes_b)) | (set(edges_a) - set(edges_b))))
    )  # fmt: skip
    assert await export_scene(store) == document
