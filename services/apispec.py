"""`python -m services.apispec write|check`: the wire contracts under `api/`.

`api/openapi/<service>.json` is each service's OpenAPI document and
`api/schemas/*.schema.json` the JSON Schemas of the shared wire models (the scene
document among them, for editors and for people writing their own scenes). Both are
generated from the pydantic models; `check` fails when a committed file is stale.
"""

from __future__ import annotations

import importlib
import json
import sys
from pathlib import Path
from typing import Any

from pydantic import TypeAdapter

from services.contracts import ekg as ekg_models
from services.contracts.bridge import (
    ExecutionRequest,
    ExecutionStatus,
    ObstacleRequest,
    ReplayRequest,
    ReplayStatus,
    Telemetry,
)
from services.contracts.plan import TaskPlan
from services.contracts.planner import (
    Clarification,
    ClientMessage,
    OutcomeReport,
    PlanRequest,
    PlanResult,
    ServerMessage,
)
from services.contracts.validator import RouteRequest, ValidationReport
from services.contracts.wire import ErrorBody
from services.domain.knowledge.inventory import Inventory
from services.domain.knowledge.model import CategoriesFile, HazardsFile, KindsFile
from services.domain.observations import Observation
from services.domain.scenarios import ScenarioFile
from services.domain.scene import SceneDocument
from services.settings import REPO_ROOT
from services.stack import SERVICES

API_DIR = REPO_ROOT / "api"

SCHEMAS: dict[str, Any] = {
    "scene": SceneDocument,
    "observation": TypeAdapter(Observation),
    "observation-batch": ekg_models.ObservationBatch,
    "node": ekg_models.Node,
    "edge": ekg_models.Edge,
    "subgraph": ekg_models.Subgraph,
    "change-event": ekg_models.ChangeEvent,
    "error": ErrorBody,
    "task-plan": TaskPlan,
    "validation-report": ValidationReport,
    "route-request": RouteRequest,
    "plan-request": PlanRequest,
    "plan-result": PlanResult,
    "clarification": Clarification,
    "dialogue-client-message": ClientMessage,
    "dialogue-server-message": TypeAdapter(ServerMessage),
    "outcome-report": OutcomeReport,
    "execution-trace": ekg_models.ExecutionTrace,
    "replay-request": ReplayRequest,
    "replay-status": ReplayStatus,
    "execution-request": ExecutionRequest,
    "execution-status": ExecutionStatus,
    "obstacle-request": ObstacleRequest,
    "telemetry": Telemetry,
    "knowledge-categories": CategoriesFile,
    "knowledge-kinds": KindsFile,
    "knowledge-hazards": HazardsFile,
    "inventory": Inventory,
    "scenarios": ScenarioFile,
}


def _dump(document: Any) -> str:
    return json.dumps(document, indent=2, sort_keys=True, ensure_ascii=False) + "\n"


def _schema(model: Any, name: str) -> dict[str, Any]:
    schema: dict[str, Any] = (
        model.json_schema() if isinstance(model, TypeAdapter) else model.model_json_schema()
    )
    schema = {
        "$schema": "https://json-schema.org/draft/2020-12/schema",
        "$id": f"{name}.schema.json",
        **schema,
    }
    return schema


def generate() -> dict[Path, str]:
    """Every file under `api/` and its content, generated now."""
    files: dict[Path, str] = {}
    for name, spec in SERVICES.items():
        module_name, attr = spec.app.split(":")
        app = getattr(importlib.import_module(module_name), attr)
        files[API_DIR / "openapi" / f"{name}.json"] = _dump(app.openapi())
    for name, model in SCHEMAS.items():
        files[API_DIR / "schemas" / f"{name}.schema.json"] = _dump(_schema(model, name))
    return files


def stale() -> list[str]:
    """The `api/` files that differ from what the models generate (or are missing/extra)."""
    files = generate()
    out = [
        str(p.relative_to(REPO_ROOT))
        for p, text in files.items()
        if not p.exists() or p.read_text() != text
    ]
    for directory in (API_DIR / "openapi", API_DIR / "schemas"):
        for path in directory.glob("*.json"):
            if path not in files:
                out.append(f"{path.relative_to(REPO_ROOT)} (no longer generated)")
    return sorted(out)


def write() -> list[str]:
    written = []
    for path, text in generate().items():
        path.parent.mkdir(parents=True, exist_ok=True)
        if not path.exists() or path.read_text() != text:
            path.write_text(text)
            written.append(str(path.relative_to(REPO_ROOT)))
    return written


def main(argv: list[str]) -> int:
    command = argv[1] if len(argv) > 1 else "check"
    if command == "write":
        for path in write():
            print(f"wrote {path}")
        return 0
    if command == "check":
        if files := stale():
            print("api/ is stale; run `make api`:\n  " + "\n  ".join(files))
            return 1
        print("api/ is up to date")
        return 0
    print("usage: python -m services.apispec write|check")
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv))
