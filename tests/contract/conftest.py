"""Contract tests speak HTTP only. Their base URLs come from `SAFEPLAN_*_URL`; when a
variable is not set, the embedded stack of this test session serves them, so the same
tests run in `make test` and, unchanged, against docker compose (`make contract`).

They load the home scene: point them at a stack whose graph may be replaced.
"""

from __future__ import annotations

import os

import pytest


@pytest.fixture(scope="session")
def ekg_base_url(request: pytest.FixtureRequest) -> str:
    url = os.environ.get("SAFEPLAN_EKG_URL")
    if url:
        return url.rstrip("/")
    stack = request.getfixturevalue("stack")
    return str(stack.url("ekg"))


@pytest.fixture(scope="session")
def validator_base_url(request: pytest.FixtureRequest, ekg_base_url: str) -> str:
    url = os.environ.get("SAFEPLAN_VALIDATOR_URL")
    if url:
        return url.rstrip("/")
    stack = request.getfixturevalue("stack")
    return str(stack.url("validator"))


@pytest.fixture(scope="session")
def auth_headers() -> dict[str, str]:
    token = os.environ.get("SAFEPLAN_TOKEN")
    return {"Authorization": f"Bearer {token}"} if token else {}


@pytest.fixture(scope="session")
def planner_base_url(request: pytest.FixtureRequest, ekg_base_url: str) -> str:
    url = os.environ.get("SAFEPLAN_PLANNER_URL")
    if url:
        return url.rstrip("/")
    stack = request.getfixturevalue("stack")
    return str(stack.url("planner"))
