"""Hostile and broken input gets its 4xx (or 503) with a clear body, changes nothing,
and the keep-alive connection it came on stays usable (an unhandled 500 used to reset
it). Every service passes the same request guard (`services.http.body`)."""

from __future__ import annotations

import json
import time
from collections.abc import Iterator
from pathlib import Path

import httpx
import pytest

from bench.ekg import synthetic_document
from services.ekg.store.embedded import EmbeddedFalkorDB
from services.stack import Stack, free_port
from tests.conftest import start_stack

DEEP = b"[" * 900 + b"]" * 900
HUGE_INT = b"1" + b"0" * 400


def force_observation(value: bytes) -> bytes:
    return (
        b'{"observations": [{"sensor_id": "/w", "seq": 1, "stamp": 1.0, "kind": "force",'
        b' "entity": "mug", "attributes": {"value_n": ' + value + b"}}]}"
    )


def grip_plan(force: bytes) -> bytes:
    return (
        b'{"plan": {"plan_id": "p", "actions": [{"id": "g", "primitive": "grab",'
        b' "args": ["mug"], "parameters": {"force_n": ' + force + b"}}]}}"
    )


HOSTILE = {
    "nan in query params": ("ekg", "/ekg/queries/nodes_by_name", b'{"params": {"names": [NaN]}}'),
    "backtick map key": (
        "ekg",
        "/ekg/queries/nodes_by_name",
        b'{"params": {"names": [{"a`b": 1}]}}',
    ),
    "nul map key": (
        "ekg",
        "/ekg/queries/nodes_by_name",
        b'{"params": {"names": [{"a\\u0000": 1}]}}',
    ),
    "900-deep nesting": (
        "ekg",
        "/ekg/queries/nodes_by_name",
        b'{"params": {"names": ' + DEEP + b"}}",
    ),
    "400-digit force": ("ekg", "/ekg/observations", force_observation(HUGE_INT)),
    "infinite force": ("ekg", "/ekg/observations", force_observation(b"Infinity")),
    "nan grip": ("validator", "/validate", grip_plan(b"NaN")),
    "1e999 grip": ("validator", "/validate", grip_plan(b'"1e999N"')),
    "nested plan parameters": ("validator", "/validate", grip_plan(DEEP)),
    "nan in a scene document": (
        "ekg",
        "/ekg/scene",
        b'{"document": {"scene": "s", "locations": [{"name": "a", "kind": "room",'
        b' "position": {"x": NaN, "y": 0}}]}}',
    ),
    "blank instruction": ("planner", "/plan", b'{"instruction": " \\t\\n "}'),
    "nul instruction": ("planner", "/plan", b'{"instruction": "get me\\u0000 a drink"}'),
    "nan outcome": (
        "bridge",
        "/bridge/executions",
        b'{"plan": {"plan_id": "p"}, "time_scale": NaN}',
    ),
}


@pytest.mark.parametrize("case", sorted(HOSTILE))
def test_hostile_input_gets_4xx_and_the_connection_stays_usable(stack: Stack, case: str) -> None:
    service, path, body = HOSTILE[case]
    with httpx.Client(base_url=stack.url(service), timeout=30) as client:
        response = client.post(path, content=body, headers={"content-type": "application/json"})
        assert response.status_code == 422, (case, response.status_code, response.text)
        error = response.json()
        assert error["error"] == "invalid_input" and error["message"]
        # the same keep-alive connection answers the next request
        assert client.get("/healthz").status_code == 200
    assert httpx.get(f"{stack.url('ekg')}/ekg/scene").json()["scene"] == "home"


def test_whitespace_only_instruction_is_422(stack: Stack) -> None:
    response = httpx.post(f"{stack.url('planner')}/plan", json={"instruction": "   "})
    assert response.status_code == 422
    (error,) = response.json()["errors"]
    assert error["path"] == "instruction" and "whitespace" in error["msg"]


def test_oversized_body_is_413_before_parsing(stack: Stack) -> None:
    big = b'{"instruction": "' + b"a" * (30 << 20) + b'"}'
    with httpx.Client(base_url=stack.url("planner"), timeout=60) as client:
        response = client.post("/plan", content=big, headers={"content-type": "application/json"})
        assert response.status_code == 413
        assert response.json()["error"] == "too_large"

        def chunks() -> Iterator[bytes]:  # no Content-Length: counted as it arrives
            for _ in range(40):
                yield b"x" * (1 << 16)

        streamed = client.post(
            "/plan", content=chunks(), headers={"content-type": "application/json"}
        )
        assert streamed.status_code == 413
        assert client.get("/healthz").status_code == 200
    # a scene document may be larger than the default limit (its own setting)
    ekg = stack.url("ekg")
    document = synthetic_document(6000)  # ~1.4 MB
    assert len(json.dumps(document)) > 1 << 20
    loaded = httpx.post(f"{ekg}/ekg/scene", json={"document": document}, timeout=60)
    assert loaded.status_code == 200, loaded.text
    httpx.post(f"{ekg}/ekg/scene", json={"name": "home"}, timeout=60)


@pytest.fixture
def split_redis_stack(tmp_path: Path) -> Iterator[tuple[Stack, EmbeddedFalkorDB]]:
    """An EKG whose Redis (streams, dedup) is a server of its own, so it can go down
    while the graph stays up."""
    redis = EmbeddedFalkorDB(free_port(), tmp_path / "redis")
    redis.start()
    stack = start_stack(
        tmp_path / "stack", scene="home", services=["ekg"], env={"SAFEPLAN_REDIS_URL": redis.url}
    )
    try:
        yield stack, redis
    finally:
        stack.stop()
        redis.stop()


def test_redis_down_during_ingest_is_503(
    split_redis_stack: tuple[Stack, EmbeddedFalkorDB],
) -> None:
    stack, redis = split_redis_stack
    obstacle = {
        "sensor_id": "/lidar",
        "seq": 1,
        "stamp": time.time(),
        "kind": "obstacle",
        "entity": "box_1",
        "attributes": {"between": ["kitchen", "dining_room"], "radius_m": 0.3},
    }
    with httpx.Client(base_url=stack.url("ekg"), timeout=30) as client:
        redis.kill()
        for path, body in (
            ("/ekg/observations", {"observations": [obstacle]}),
            ("/ekg/observations", {"observations": [{**obstacle, "kind": "human",
                                                    "entity": "p", "attributes":
                                                    {"location": "kitchen"}}]}),
        ):  # fmt: skip
            response = client.post(path, json=body)
            assert response.status_code == 503, response.text
            assert response.json()["error"] == "unavailable"
        assert client.get("/ekg/ingest").status_code == 503
        assert client.get("/ekg/scene").status_code == 200  # the graph still answers
