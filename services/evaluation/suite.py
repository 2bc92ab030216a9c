"""The scenarios and their worlds: every `*.yaml` under a folder (the inventories of
`worlds.yaml` excepted), each scenario's world as a scene document."""

from __future__ import annotations

import json
from functools import lru_cache
from pathlib import Path
from typing import Any

from services.domain.knowledge.inventory import scene_from_inventory
from services.domain.scenarios import Scenario, ScenarioFile
from services.domain.scene import SceneDocument, parse_document, seed_document
from services.domain.scene.files import parse_yaml
from services.settings import REPO_ROOT

SCENARIOS = REPO_ROOT / "eval" / "scenarios"
WORLDS = "worlds.yaml"
PLACEMENTS = frozenset({"location", "on", "inside"})


def load(folder: Path = SCENARIOS) -> list[Scenario]:
    """Every scenario under `folder`, in file order; an id used twice is an error."""
    out: list[Scenario] = []
    seen: dict[str, Path] = {}
    for path in sorted(folder.rglob("*.yaml")):
        if path.name == WORLDS:
            continue
        data = ScenarioFile.model_validate(parse_yaml(path.read_text(encoding="utf-8"), str(path)))
        for scenario in data.scenarios:
            if scenario.id in seen:
                raise ValueError(
                    f"{path}: scenario {scenario.id} is in {seen[scenario.id].name} too"
                )
            seen[scenario.id] = path
            out.append(scenario)
    return out


@lru_cache
def inventories(folder: Path = SCENARIOS) -> dict[str, Any]:
    path = folder / WORLDS
    if not path.exists():
        return {}
    return dict(parse_yaml(path.read_text(encoding="utf-8"), str(path))["worlds"])


@lru_cache
def base_document(world: str, folder: Path = SCENARIOS) -> SceneDocument:
    """`seed:NAME` is a seed scene; any other name an inventory of `worlds.yaml`."""
    if world.startswith("seed:"):
        return seed_document(world.removeprefix("seed:"))
    known = inventories(folder)
    if world not in known:
        raise ValueError(f"no world {world!r}: not a seed scene, not in {folder / WORLDS}")
    return scene_from_inventory(known[world])


def document_for(scenario: Scenario, folder: Path = SCENARIOS) -> SceneDocument:
    """The scenario's world with its `set` changes made (a moved thing is placed by its
    new relation only)."""
    assert scenario.world is not None  # the file's default was filled in on loading
    doc = base_document(scenario.world, folder)
    if not scenario.set:
        return doc
    raw = doc.model_dump(mode="json", exclude_none=True)
    by_name = {o["name"]: o for o in raw["objects"]}
    for name, props in scenario.set.items():
        if name not in by_name:
            raise ValueError(f"{scenario.id}: {scenario.world} has no {name!r} to set")
        if PLACEMENTS & props.keys():
            for key in PLACEMENTS:
                by_name[name].pop(key, None)
        by_name[name].update(props)
    return parse_document(raw)


def world_key(scenario: Scenario) -> tuple[str, str]:
    """Scenarios with the same key run in the same world (loaded once)."""
    return (scenario.world or "", json.dumps(scenario.set, sort_keys=True))


def quick_subset(scenarios: list[Scenario]) -> list[Scenario]:
    """Every 12th scenario of each kind, and every 5th executed one (with and without a
    fault): a few of each."""
    out: list[Scenario] = []
    counts: dict[str, int] = {}
    for s in scenarios:
        kind = "execute" if s.execute else ("plan" if s.plan is not None else "say")
        k = counts[kind] = counts.get(kind, 0) + 1
        if k % (5 if kind == "execute" else 12) == 1:
            out.append(s)
    return out
