"""Property-based API testing of all four services' OpenAPI documents with schemathesis.

Every check runs but `positive_data_acceptance`: the EKG rightly answers 422 to
requests the schema cannot rule out (an observation about an entity that does not
exist, query parameters that depend on the query), which that check counts as a
failure; the planner answers 404 to well-formed ids of sessions that do not exist.
The bridge leaves out only the two POSTs that start a simulation or a replay (their
own tests cover them): thousands of generated simulations would take the run hostage.
"""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from services.stack import Stack
from tests.conftest import start_stack


def schemathesis(openapi_url: str, workdir: Path, *extra: str) -> subprocess.CompletedProcess[str]:
    """Run schemathesis in `workdir`: its cache (`.schemathesis/`) never lands in the tree."""
    binary = shutil.which("schemathesis", path=str(Path(sys.executable).parent))
    assert binary, "schemathesis is in the dev extra"
    return subprocess.run(
        [
            binary,
            "run",
            openapi_url,
            "--checks",
            "all",
            "--exclude-checks",
            "positive_data_acceptance",
            "--max-examples",
            "20",
            "--generation-database",
            "none",
            "--seed",
            "7",
            "--no-color",
            *extra,
        ],
        capture_output=True,
        text=True,
        timeout=600,
        cwd=workdir,
    )


@pytest.mark.slow
def test_ekg_openapi_holds_under_schemathesis(tmp_path: Path) -> None:
    stack = start_stack(tmp_path, scene="home", services=["ekg"])
    try:
        result = schemathesis(f"{stack.url('ekg')}/openapi.json", tmp_path)
    finally:
        stack.stop()
    assert result.returncode == 0, result.stdout[-6000:] + result.stderr[-2000:]


@pytest.mark.slow
def test_planner_openapi_holds_under_schemathesis(stack: Stack, tmp_path: Path) -> None:
    """Against the session's stack: the planner only adds sessions and plans to it."""
    result = schemathesis(f"{stack.url('planner')}/openapi.json", tmp_path)
    assert result.returncode == 0, result.stdout[-6000:] + result.stderr[-2000:]


@pytest.mark.slow
def test_validator_openapi_holds_under_schemathesis(stack: Stack, tmp_path: Path) -> None:
    """Against the session's stack: the validator only reads the EKG."""
    result = schemathesis(f"{stack.url('validator')}/openapi.json", tmp_path)
    assert result.returncode == 0, result.stdout[-6000:] + result.stderr[-2000:]


@pytest.mark.slow
def test_bridge_openapi_holds_under_schemathesis(stack: Stack, tmp_path: Path) -> None:
    result = schemathesis(
        f"{stack.url('bridge')}/openapi.json",
        tmp_path,
        "--exclude-name",
        "POST /bridge/executions",
        "--exclude-name",
        "POST /bridge/replays",
    )
    assert result.returncode == 0, result.stdout[-6000:] + result.stderr[-2000:]
    assert "POST /bridge/executions/{execution_id}/obstacles" in result.stdout
