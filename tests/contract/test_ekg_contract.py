"""The EKG's HTTP contract, as any client sees it."""

from __future__ import annotations

import time
import uuid
from collections.abc import Iterator
from typing import Any

import httpx
import pytest


@pytest.fixture
def http(ekg_base_url: str, auth_headers: dict[str, str]) -> Iterator[httpx.Client]:
    with httpx.Client(base_url=ekg_base_url, headers=auth_headers, timeout=30.0) as client:
        assert client.post("/ekg/scene", json={"name": "home"}).status_code == 200
        yield client


def obs(seq: int, kind: str, entity: str, sensor: str, **attributes: Any) -> dict[str, Any]:
    return {
        "sensor_id": sensor,
        "seq": seq,
        "stamp": time.time(),
        "kind": kind,
        "entity": entity,
        "attributes": attributes,
    }


def test_health_and_scene(http: httpx.Client) -> None:
    health = http.get("/healthz").json()
    assert health["status"] == "ok" and health["scene"] == "home"
    assert http.get("/ekg/scenes").json()["scenes"] == ["home", "hospital", "office"]
    scene = http.get("/ekg/scene").json()
    assert scene["scene"] == "home" and scene["labels"]["Location"] >= 6


def test_unknown_scene(http: httpx.Client) -> None:
    response = http.post("/ekg/scene", json={"name": "moon_base"})
    assert response.status_code == 404 and "home" in response.json()["message"]


def test_paper_queries_over_http(http: httpx.Client) -> None:
    path = http.post(
        "/ekg/queries/location_path",
        json={"params": {"source": "kitchen", "target": "living_room"}},
    )
    assert path.json()["rows"][0]["path"] == ["kitchen", "dining_room", "living_room"]
    mug = http.post("/ekg/queries/object_properties", json={"params": {"name": "mug"}}).json()[
        "rows"
    ][0]
    assert (mug["fragility"], mug["material"]) == (0.7, "ceramic")
    grasp = http.post(
        "/ekg/queries/action_constraints", json={"params": {"action": "grasp_1"}}
    ).json()
    assert grasp["rows"][0]["max_value"] == 37.5
    seqs = http.post("/ekg/queries/action_sequences", json={"params": {"status": "pending"}}).json()
    assert seqs["rows"][0]["actions"] == ["perception_1", "grasp_1", "navigate_1", "place_1"]
    assert http.post("/ekg/queries/object_properties", json={"params": {}}).status_code == 422
    assert http.post("/ekg/queries/nope", json={"params": {}}).status_code == 404


def test_subgraph_object_path(http: httpx.Client) -> None:
    sub = http.get("/ekg/subgraph", params={"entities": "mug,serving_tray", "hops": 1}).json()
    assert {"mug", "serving_tray", "dining_table", "sideboard"} <= {n["id"] for n in sub["nodes"]}
    assert http.get("/ekg/subgraph", params={"entities": "nope"}).status_code == 404
    assert http.get("/ekg/subgraph", params={"entities": "mug", "hops": 9}).status_code == 422
    coffee = http.get("/ekg/objects/coffee").json()
    assert coffee["location"] == "kitchen" and coffee["categories"][-1] == "drink"
    route = http.get("/ekg/path", params={"from": "kitchen", "to": "living_room"}).json()
    assert route == {
        "path": ["kitchen", "dining_room", "living_room"],
        "distance_m": 9.0,
        "hops": 2,
    }


def test_observation_contract(http: httpx.Client) -> None:
    sensor = f"/contract/{uuid.uuid4().hex[:8]}"
    chair = obs(1, "obstacle", "chair_7", sensor, between=["kitchen", "dining_room"], radius_m=0.4)
    first = http.post("/ekg/observations", json={"observations": [chair]}).json()
    assert first == {"accepted": 1, "applied": 1, "queued": 0, "duplicates": 0, "critical": 1}
    again = http.post("/ekg/observations", json={"observations": [chair]}).json()
    assert again["duplicates"] == 1 and again["accepted"] == 0
    route = http.get("/ekg/path", params={"from": "kitchen", "to": "living_room"}).json()
    assert route["path"] == ["kitchen", "hallway", "living_room"]
    bad = obs(2, "obstacle", "chair_8", sensor, between=["kitchen", "dining_room"], radius_m=False)
    response = http.post("/ekg/observations", json={"observations": [bad]})
    assert response.status_code == 422 and response.json()["errors"][0]["loc"][2] == 0
    status = http.get("/ekg/ingest").json()
    assert set(status) == {
        "pending",
        "applied_total",
        "duplicates_total",
        "dead_letters",
        "discarded_total",
    }
