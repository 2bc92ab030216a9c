"""Contract tests speak HTTP only. Their base URLs come from `SAFEPLAN_*_URL`; when a
variable is not set, the embedded stack of this test session serves them, so the same
tests run in `make test` and, unchanged, against docker compose (`make contract`).

They load the home scene: point them at a stack whose graph may be replaced.
"""

from __future__ import annotations

import os

import pytest


def base_url(request: pytest.FixtureRequest, service: str) -> str:
    """`SAFEPLAN_<SERVICE>_URL` when set, else the service of this session's stack."""
    url = os.environ.get(f"SAFEPLAN_{service.upper()}_URL")
    if url:
        return url.rstrip("/")
    return str(request.getfixturevalue("stack").url(service))


@pytest.fixture(scope="session")
def ekg_base_url(request: pytest.FixtureRequest) -> str:
    return base_url(request, "ekg")


@pytest.fixture(scope="session")
def validator_base_url(request: pytest.FixtureRequest, ekg_base_url: str) -> str:
    return base_url(request, "validator")


@pytest.fixture(scope="session")
def planner_base_url(request: pytest.FixtureRequest, ekg_base_url: str) -> str:
    return base_url(request, "planner")


@pytest.fixture(scope="session")
def auth_headers() -> dict[str, str]:
    token = os.environ.get("SAFEPLAN_TOKEN")
    return {"Authorization": f"Bearer {token}"} if token else {}
