"""`api/` is generated from the wire models: a changed model without `make api` fails."""

from __future__ import annotations

import json

import pytest

from services import apispec


def test_api_directory_is_up_to_date() -> None:
    stale = apispec.stale()
    assert not stale, "api/ is stale; run `make api`: " + ", ".join(stale)


PROBES = ("/healthz", "/readyz")  # open, and a 503 answers with the probe's own body


@pytest.mark.parametrize("service", ["ekg", "validator", "planner", "bridge"])
def test_every_error_status_is_documented_with_the_error_body(service: str) -> None:
    spec = json.loads((apispec.API_DIR / "openapi" / f"{service}.json").read_text())
    for path, methods in spec["paths"].items():
        for method, operation in methods.items():
            for status, response in operation["responses"].items():
                if status.startswith(("4", "5")) and path not in PROBES:
                    ref = response["content"]["application/json"]["schema"]["$ref"]
                    assert ref.endswith("/ErrorBody"), f"{method} {path} {status}"
            if path not in PROBES:
                assert "401" in operation["responses"], f"{method} {path} lacks 401"
