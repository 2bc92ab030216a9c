"""Every EKG endpoint against the real service process and the real embedded database."""

from __future__ import annotations

import asyncio
from typing import Any

import httpx
import pytest

from services.contracts.ekg import WorldFacts
from services.contracts.errors import InvalidInput, NotFound, Unavailable
from services.ekg.client import EKGClient


def observation(sensor: str, seq: int, kind: str, entity: str, **attributes: Any) -> dict[str, Any]:
    return {
        "sensor_id": sensor,
        "seq": seq,
        "stamp": 1_700_000_000.0 + seq,
        "kind": kind,
        "entity": entity,
        "attributes": attributes,
    }


async def wait_applied(ekg: EKGClient, timeout_s: float = 20.0) -> None:
    """Wait until the background consumer has drained the queue."""
    for _ in range(int(timeout_s / 0.05)):
        if (await ekg.ingest_status()).pending == 0:
            return
        await asyncio.sleep(0.05)
    raise AssertionError("queued observations were not applied")


async def test_healthz(ekg_url: str, home: EKGClient) -> None:
    body = httpx.get(f"{ekg_url}/healthz").json()
    assert body["status"] == "ok" and body["store"] == "falkordb" and body["scene"] == "home"


async def test_scenes_and_scene_info(home: EKGClient) -> None:
    assert await home.scenes() == ["home", "hospital", "office"]
    info = await home.scene()
    assert info.scene == "home" and info.labels["Object"] >= 40 and info.labels["Hazard"] >= 8
    assert info.nodes == sum(info.labels.values())


async def test_load_each_seed_scene(ekg: EKGClient) -> None:
    for name in ("hospital", "office", "home"):
        loaded = await ekg.load_scene(name)
        assert loaded.scene == name and (await ekg.scene()).scene == name


async def test_unknown_scene_is_404_listing_the_known(home: EKGClient) -> None:
    with pytest.raises(NotFound, match="home, hospital, office"):
        await home.load_scene("castle")


async def test_document_round_trip_gives_the_same_graph(home: EKGClient) -> None:
    exported = await home.scene_document()
    before = await home.subgraph(["kitchen", "robot_1", "serve_mug"], hops=4)
    info_before = await home.scene()
    await home.load_scene("office")
    loaded = await home.load_scene(document=exported)
    assert (loaded.nodes, loaded.edges) == (info_before.nodes, info_before.edges)
    after = await home.subgraph(["kitchen", "robot_1", "serve_mug"], hops=4)
    key = lambda g: (  # noqa: E731
        sorted((n.id, tuple(n.labels), sorted(n.properties.items(), key=str)) for n in g.nodes),
        sorted(
            (e.type, e.source, e.target, sorted(e.properties.items(), key=str)) for e in g.edges
        ),
    )
    assert key(after) == key(before)
    assert await home.scene_document() == exported


async def test_invalid_document_is_refused_with_paths_and_changes_nothing(home: EKGClient) -> None:
    document = (await home.scene_document()).model_dump(mode="json", exclude_none=True)
    document["scene"] = "broken"
    document["objects"][0]["fragility"] = 3.0
    on_index = next(i for i, o in enumerate(document["objects"]) if "on" in o)
    document["objects"][on_index]["on"] = "nowhere"
    before = await home.scene()
    with pytest.raises(InvalidInput) as info:
        await home.load_scene(document=document)
    paths = {e["path"] for e in info.value.errors}
    assert "document.objects[0].fragility" in paths
    document["objects"][0]["fragility"] = 0.3
    with pytest.raises(InvalidInput) as info:
        await home.load_scene(document=document)
    assert {e["path"] for e in info.value.errors} == {f"document.objects[{on_index}].on"}
    assert await home.scene() == before


async def test_name_and_document_are_exclusive(ekg_url: str, home: EKGClient) -> None:
    assert httpx.post(f"{ekg_url}/ekg/scene", json={}).status_code == 422
    assert httpx.post(f"{ekg_url}/ekg/scene", json={"name": "home", "extra": 1}).status_code == 422


async def test_an_inventory_becomes_a_world_and_an_unknown_kind_is_a_422(
    ekg_url: str, home: EKGClient
) -> None:
    inventory = {
        "scene": "small_kitchen",
        "rooms": [
            {"name": "kitchen", "things": [{"kind": "counter", "on": ["toaster", "mugs"]}]},
            {"name": "den", "things": ["sofa"]},
        ],
    }
    before = await home.scene()
    bad = {**inventory, "rooms": [{"name": "kitchen", "things": ["toastr"]}]}
    refused = httpx.post(f"{ekg_url}/ekg/scene", json={"inventory": bad})
    assert refused.status_code == 422
    error = refused.json()["errors"][0]
    assert error["path"] == "inventory.rooms[0].things[0]" and "toaster" in error["msg"]
    assert await home.scene() == before  # nothing changed
    both = httpx.post(f"{ekg_url}/ekg/scene", json={"name": "home", "inventory": inventory})
    assert both.status_code == 422
    try:
        loaded = httpx.post(f"{ekg_url}/ekg/scene", json={"inventory": inventory})
        assert loaded.status_code == 200 and loaded.json()["scene"] == "small_kitchen"
        toaster = httpx.get(f"{ekg_url}/ekg/objects/toaster").json()
        assert "heat_source" in toaster["properties"]["tags"]
        knowledge = httpx.get(f"{ekg_url}/ekg/knowledge").json()
        assert knowledge["kinds"] >= 400 and len(knowledge["rules"]) >= 80
        assert {r["source"] for r in knowledge["rules"]} == {"knowledge"}
        kind = httpx.get(f"{ekg_url}/ekg/knowledge/kinds/GarbageCan")
        assert kind.status_code == 200 and kind.json()["name"] == "trash_bin"
        unknown = httpx.get(f"{ekg_url}/ekg/knowledge/kinds/toastr")
        assert unknown.status_code == 404 and "toaster" in unknown.json()["message"]
    finally:
        await home.load_scene("home")


async def test_subgraph(home: EKGClient) -> None:
    zero = await home.subgraph(["mug"], hops=0)
    assert [n.id for n in zero.nodes] == ["mug"] and zero.edges == []
    one = await home.subgraph(["mug"], hops=1)
    ids = {n.id for n in one.nodes}
    assert {"mug", "dining_table", "drinkware"} <= ids and "dining_room" not in ids
    assert any(
        e.type == "ON_TOP_OF" and (e.source, e.target) == ("mug", "dining_table") for e in one.edges
    )
    two = await home.subgraph(["mug"], hops=2)
    assert {"dining_room", "container"} <= {n.id for n in two.nodes}
    assert all(
        e.source in {n.id for n in two.nodes} and e.target in {n.id for n in two.nodes}
        for e in two.edges
    )


async def test_subgraph_errors(ekg_url: str, home: EKGClient) -> None:
    with pytest.raises(NotFound, match="ghost"):
        await home.subgraph(["mug", "ghost"])
    for hops in ("5", "-1", "two"):
        response = httpx.get(f"{ekg_url}/ekg/subgraph", params={"entities": "mug", "hops": hops})
        assert response.status_code == 422 and response.json()["errors"][0]["path"] == "hops"


async def test_objects(home: EKGClient) -> None:
    coffee = await home.object("coffee")
    assert coffee.location == "kitchen" and coffee.categories == ["hot_drink", "drink"]
    assert coffee.properties["temperature_c"] == 65.0
    mug = await home.object("mug")
    assert mug.location == "dining_room" and mug.labels == ["Object"]
    with pytest.raises(NotFound):
        await home.object("unicorn")


async def test_path(home: EKGClient) -> None:
    route = await home.path("kitchen", "living_room")
    assert route.path == ["kitchen", "dining_room", "living_room"] and route.distance_m == 9.0
    with pytest.raises(NotFound):
        await home.path("kitchen", "attic")
    with pytest.raises(InvalidInput, match="not a Location"):
        await home.path("kitchen", "mug")


async def test_blocked_corridor_reroutes_and_clearing_restores(
    home: EKGClient, sensor: str
) -> None:
    blocked = await home.observe(
        [
            observation(
                sensor, 1, "obstacle", "chair_7", between=["kitchen", "dining_room"], radius_m=0.4
            )
        ]
    )
    assert (blocked.applied, blocked.critical, blocked.queued) == (1, 1, 0)
    route = await home.path("kitchen", "living_room")
    assert route.path == ["kitchen", "hallway", "living_room"] and route.distance_m == 11.5
    corridor = next(
        e
        for e in (await home.subgraph(["kitchen"], hops=1)).edges
        if e.type == "CONNECTED_TO" and (e.source, e.target) == ("kitchen", "dining_room")
    )
    assert corridor.properties["blocked"] is True
    assert corridor.properties["clearance_m"] == pytest.approx(0.3)
    await home.observe([observation(sensor, 2, "obstacle", "chair_7", cleared=True)])
    assert (await home.path("kitchen", "living_room")).path == [
        "kitchen",
        "dining_room",
        "living_room",
    ]


async def test_small_obstacle_narrows_but_does_not_block(home: EKGClient, sensor: str) -> None:
    await home.observe(
        [
            observation(
                sensor, 1, "obstacle", "box_1", between=["dining_room", "living_room"], radius_m=0.2
            )
        ]
    )
    assert (await home.path("dining_room", "living_room")).path == ["dining_room", "living_room"]


async def test_obstacle_in_hallway_blocks_the_location(home: EKGClient, sensor: str) -> None:
    await home.observe(
        [observation(sensor, 1, "obstacle", "laundry", location="hallway", radius_m=0.3)]
    )
    with pytest.raises(NotFound, match="hallway is blocked"):
        await home.path("kitchen", "hallway")
    await home.observe(
        [
            observation(
                sensor, 2, "obstacle", "chair_7", between=["kitchen", "dining_room"], radius_m=0.4
            )
        ]
    )
    with pytest.raises(NotFound, match="every route is blocked"):
        await home.path("kitchen", "living_room")


async def test_queries(home: EKGClient) -> None:
    names = {q.name for q in await home.queries()}
    assert {"action_sequences", "action_constraints", "location_path", "object_properties"} <= names
    assert not {"scene_clear", "obs_upsert"} & names
    (mug,) = await home.query("object_properties", {"name": "mug"})
    assert mug["fragility"] == 0.7
    with pytest.raises(NotFound):
        await home.query("scene_clear")
    with pytest.raises(InvalidInput, match="bad parameters") as info:
        await home.query("object_properties")
    assert info.value.errors[0]["path"] == "params.name"
    with pytest.raises(InvalidInput):
        await home.query("object_properties", {"name": "mug", "extra": 1})


async def test_queued_observations_are_applied_in_the_background(
    home: EKGClient, sensor: str
) -> None:
    result = await home.observe(
        [
            observation(sensor, 1, "object_pose", "mug", x=5.3, y=0.2, z=0.8),
            observation(sensor, 2, "temperature", "coffee", value_c=62.0),
            observation(sensor, 3, "object_state", "fridge", state="open"),
            observation(
                sensor, 4, "object_pose", "cup_9", x=0.1, y=0.2, location="kitchen_counter"
            ),
        ]
    )
    assert (result.accepted, result.queued, result.applied) == (4, 4, 0)
    await wait_applied(home)
    assert (await home.object("mug")).properties["x"] == 5.3
    assert (await home.object("coffee")).properties["temperature_c"] == 62.0
    assert (await home.object("fridge")).properties["state"] == "open"
    discovered = await home.object("cup_9")
    assert discovered.labels == ["Object"] and discovered.location == "kitchen"
    assert discovered.properties["discovered_by"] == sensor


async def test_relations_move_an_object(home: EKGClient, sensor: str) -> None:
    await home.observe(
        [
            {
                **observation(sensor, 1, "relation", "mug"),
                "attributes": {},
                "relations": [{"type": "ON_TOP_OF", "target": "serving_tray"}],
            }
        ]
    )
    await wait_applied(home)
    sub = await home.subgraph(["mug"], hops=1)
    placements = {
        (e.type, e.target)
        for e in sub.edges
        if e.source == "mug" and e.type in ("ON_TOP_OF", "INSIDE", "LOCATED_IN")
    }
    assert placements == {("ON_TOP_OF", "serving_tray")}


async def test_duplicates_change_nothing(home: EKGClient, sensor: str) -> None:
    first = await home.observe([observation(sensor, 7, "temperature", "coffee", value_c=50.0)])
    await wait_applied(home)
    before = await home.ingest_status()
    again = await home.observe([observation(sensor, 7, "temperature", "coffee", value_c=99.0)])
    assert (first.accepted, again.accepted, again.duplicates) == (1, 0, 1)
    after = await home.ingest_status()
    assert after.duplicates_total == before.duplicates_total + 1
    assert after.applied_total == before.applied_total
    assert (await home.object("coffee")).properties["temperature_c"] == 50.0


async def test_invalid_batch_is_refused_whole(ekg_url: str, home: EKGClient, sensor: str) -> None:
    good = observation(sensor, 1, "temperature", "coffee", value_c=70.0)
    bad = observation(
        sensor, 2, "obstacle", "chair_8", between=["kitchen", "dining_room"], radius_m=False
    )
    response = httpx.post(f"{ekg_url}/ekg/observations", json={"observations": [good, bad]})
    assert response.status_code == 422
    (error,) = response.json()["errors"]
    assert error["loc"][:3] == ["body", "observations", 1] and error["loc"][-1] == "radius_m"
    unknown = observation(sensor, 3, "temperature", "ghost", value_c=70.0)
    with pytest.raises(InvalidInput) as info:
        await home.observe([good, unknown])
    assert info.value.errors[0]["path"] == "observations[1].entity"
    await wait_applied(home)
    assert (await home.object("coffee")).properties["temperature_c"] == 65.0
    # nothing was marked seen: the good one is still new
    assert (await home.observe([good])).accepted == 1


async def test_threshold_crossings_are_critical(home: EKGClient, sensor: str) -> None:
    result = await home.observe(
        [
            observation(sensor, 1, "temperature", "mug", value_c=90.0),
            observation(sensor, 2, "force", "glass_cup", value_n=12.0),
            observation(sensor, 3, "proximity", "robot_1", distance_m=0.4, to="person_1"),
            observation(sensor, 4, "temperature", "mug", value_c=30.0),
        ]
    )
    assert (result.critical, result.applied, result.queued) == (3, 3, 1)
    assert (await home.object("glass_cup")).properties["force_n"] == 12.0


async def test_sensor_last_seen_is_recorded(home: EKGClient) -> None:
    await home.observe([observation("/gripper/wrench", 1, "force", "robot_1", value_n=5.0)])
    await wait_applied(home)
    (row, *_) = await home.query("action_constraints", {"action": "grasp_1"})
    assert row["last_seen"] == 1_700_000_001.0


async def test_malformed_json_is_422(ekg_url: str, home: EKGClient) -> None:
    response = httpx.post(
        f"{ekg_url}/ekg/observations",
        content=b"{not json",
        headers={"content-type": "application/json"},
    )
    assert response.status_code == 422 and response.json()["error"] == "invalid_input"


async def test_metrics(ekg_url: str, home: EKGClient) -> None:
    text = httpx.get(f"{ekg_url}/metrics").text
    assert (
        'safeplan_http_requests_total{method="POST",route="/ekg/scene",service="ekg",status="200"}'
        in text
    )
    assert "safeplan_ekg_observations_total" in text


async def test_placement_cycles_are_refused(home: EKGClient, sensor: str) -> None:
    """`mug INSIDE mug`, or the tray onto the mug that stands on it: 422 naming the
    relation, and nothing changes."""
    mug_on_tray = {
        **observation(sensor, 1, "relation", "mug"),
        "attributes": {},
        "relations": [{"type": "ON_TOP_OF", "target": "serving_tray"}],
    }
    await home.observe([mug_on_tray])
    await wait_applied(home)
    for entity, rel_type, target in (
        ("mug", "INSIDE", "mug"),
        ("serving_tray", "ON_TOP_OF", "mug"),
    ):
        cycle = {
            **observation(sensor, 2, "relation", entity),
            "attributes": {},
            "relations": [{"type": rel_type, "target": target}],
        }
        with pytest.raises(InvalidInput) as info:
            await home.observe([cycle])
        (error,) = info.value.errors
        assert error["path"] == "observations[0].relations[0].target"
        assert "closes a cycle" in error["msg"]
    tray = await home.subgraph(["serving_tray"], hops=1)
    assert not any(e.source == "serving_tray" and e.target == "mug" for e in tray.edges)


async def test_the_typed_world_facts(home: EKGClient) -> None:
    """`POST /ekg/world`: what a validation reads, typed, in one call."""
    facts = await home.world_facts(["mug", "drink", "fridge", "mgu"])
    by_term = {m.term: m for m in facts.matches}
    assert by_term["mug"].name == "mug" and by_term["drink"].members
    entities = {e.name: e for e in facts.entities}
    assert entities["mug"].room == "dining_room" and entities["mug"].placement == "ON_TOP_OF"
    assert entities["mug"].is_a("Object") and entities["mug"].num("max_force_n") == 25.0
    water = next(m for m in facts.matches if m.term == "drink").members
    assert "water" in water
    assert facts.robots[0].name == "robot_1" and facts.robots[0].max_grip_force_n == 37.5
    assert any(c.source == "kitchen" and c.target == "dining_room" for c in facts.corridors)
    assert {p.name for p in facts.people} == {"person_1", "person_2"}
    assert "mug" in facts.names  # a word named nothing: what to suggest comes along
    assert any(n.id == "mug" for n in facts.neighbourhood.nodes)


async def test_the_typed_catalog(home: EKGClient) -> None:
    catalog = {e.name: e for e in (await home.catalog()).entities}
    water = catalog["water"]
    assert (water.placement, water.placed, water.holder) == ("INSIDE", "fridge", "fridge")
    assert water.room == "kitchen" and water.categories[:2] == ("cold_drink", "drink")
    assert catalog["robot_1"].is_a("Robot") and catalog["person_1"].is_a("Human")


async def test_an_answer_of_another_shape_is_unavailable_not_a_crash(home: EKGClient) -> None:
    """A typed read whose answer is not the model (another version, a proxy's page) is
    the dependency unavailable (503 to the caller), never a 500 or a partial world."""
    with pytest.raises(Unavailable, match="not a WorldFacts"):
        await home.request_model("GET", "/healthz", WorldFacts)
