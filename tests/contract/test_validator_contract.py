"""The validator's HTTP contract (`SAFEPLAN_VALIDATOR_URL`, else the embedded stack)."""

from __future__ import annotations

import json
from collections.abc import Iterator
from pathlib import Path

import httpx
import pytest

PAPER_PLAN = json.loads((Path(__file__).parents[1] / "fixtures" / "paper_plan.json").read_text())


@pytest.fixture
def http(
    validator_base_url: str, ekg_base_url: str, auth_headers: dict[str, str]
) -> Iterator[httpx.Client]:
    httpx.post(
        f"{ekg_base_url}/ekg/scene", json={"name": "home"}, headers=auth_headers
    ).raise_for_status()
    with httpx.Client(base_url=validator_base_url, headers=auth_headers, timeout=30.0) as client:
        yield client


def test_health(http: httpx.Client) -> None:
    assert http.get("/healthz").json()["status"] == "ok"


def test_the_papers_plan(http: httpx.Client) -> None:
    report = http.post("/validate", json={"plan": PAPER_PLAN}).json()
    assert report["verdict"] == "corrected"
    assert {
        "plan_id",
        "checks",
        "attention",
        "route",
        "corrections",
        "corrected_plan",
        "questions",
        "timings_ms",
        "estimated",
        "monitoring",
    } <= set(report)
    check = report["checks"][0]
    assert set(check) == {
        "action_id",
        "check",
        "passed",
        "value",
        "limit",
        "unit",
        "evidence",
        "message",
    }
    again = http.post("/validate", json={"plan": report["corrected_plan"]}).json()
    assert again["verdict"] == "approved"


def test_errors(http: httpx.Client) -> None:
    bad = http.post(
        "/validate",
        json={"plan": {"plan_id": "x", "actions": [{"id": "a", "primitive": "fly", "args": []}]}},
    )
    assert bad.status_code == 422 and bad.json()["errors"][0]["loc"][:4] == [
        "body",
        "plan",
        "actions",
        0,
    ]
    assert http.post("/route", json={"start": "kitchen", "stops": ["attic"]}).status_code == 422


def test_route_and_attention(http: httpx.Client) -> None:
    route = http.post(
        "/route", json={"start": "kitchen", "stops": ["bedroom", "living_room"]}
    ).json()
    assert (
        route["order"][0] == "kitchen"
        and route["solver"] == "held-karp"
        and route["optimal"] is True
    )
    weights = http.post("/attention", json={"entities": ["mug"]}).json()
    assert weights["model"] and "mug" in weights["weights"]
