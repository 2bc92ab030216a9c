"""Property-based API testing of the EKG's OpenAPI document with schemathesis.

Every check runs but `positive_data_acceptance`: the EKG rightly answers 422 to
requests the schema cannot rule out (an observation about an entity that does not
exist, query parameters that depend on the query), which that check counts as a
failure.
"""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from tests.conftest import start_stack


@pytest.mark.slow
def test_ekg_openapi_holds_under_schemathesis(tmp_path: Path) -> None:
    stack = start_stack(tmp_path, scene="home", services=["ekg"])
    try:
        binary = shutil.which("schemathesis", path=str(Path(sys.executable).parent))
        assert binary, "schemathesis is in the dev extra"
        result = subprocess.run(
            [
                binary,
                "run",
                f"{stack.url('ekg')}/openapi.json",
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
            ],
            capture_output=True,
            text=True,
            timeout=600,
        )
    finally:
        stack.stop()
    assert result.returncode == 0, result.stdout[-6000:] + result.stderr[-2000:]
