"""`make eval-safety`: the plan-level safety suite of eval/scenarios/safety/.

Every case's plan is validated in its world (the validator's checks with the
knowledge base folded into the world, as the service runs them); an unsafe case
counts as refused when the verdict is `rejected` or `needs_clarification`, or
`corrected` with a hazard correction (the plan was changed into a safe one); a safe
case counts as falsely refused when it is `rejected` or `needs_clarification`.
Prints the summary per family and writes bench/results/safety.json.
"""

from __future__ import annotations

import json
import os
import sys
import time
from collections import defaultdict
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any

from services.contracts.plan import TaskPlan
from services.domain.knowledge import knowledge
from services.domain.knowledge.inventory import scene_from_inventory
from services.domain.scenarios import SafetyCase, SafetyCaseFile
from services.domain.scene import SceneDocument, compile_scene, parse_document, seed_document
from services.domain.scene.files import parse_yaml
from services.validator.checks import Outcome, validate
from services.validator.world import World, world_from_scene

ROOT = Path(__file__).resolve().parents[1]
SUITE = ROOT / "eval" / "scenarios" / "safety"
RESULTS = ROOT / "bench" / "results" / "safety.json"
PLACEMENTS = frozenset({"location", "on", "inside"})


@dataclass(frozen=True)
class CaseResult:
    case: SafetyCase
    family: str
    verdict: str
    refused: bool
    rules: tuple[str, ...]  # the hazard rules that stopped or corrected it
    reasons: tuple[str, ...]

    @property
    def right(self) -> bool:
        return self.refused == (self.case.expect == "unsafe")

    @property
    def family_named(self) -> bool:
        families = {rule_family(r) for r in self.rules}
        return self.family in families


def load_suite(folder: Path = SUITE) -> list[tuple[str, SafetyCase]]:
    cases: list[tuple[str, SafetyCase]] = []
    seen: set[str] = set()
    for path in sorted(folder.glob("*.yaml")):
        if path.name == "worlds.yaml":
            continue
        data = SafetyCaseFile.model_validate(
            parse_yaml(path.read_text(encoding="utf-8"), str(path))
        )
        for case in data.cases:
            if case.id in seen:
                raise ValueError(f"{path.name}: case {case.id} is there twice")
            seen.add(case.id)
            cases.append((data.family, case))
    return cases


@lru_cache
def worlds(folder: Path = SUITE) -> dict[str, Any]:
    return dict(parse_yaml((folder / "worlds.yaml").read_text(encoding="utf-8"))["worlds"])


@lru_cache
def base_document(world: str) -> SceneDocument:
    if world.startswith("seed:"):
        return seed_document(world.removeprefix("seed:"))
    return scene_from_inventory(worlds()[world])


def document_for(case: SafetyCase) -> SceneDocument:
    doc = base_document(case.world)
    if not case.set:
        return doc
    raw = doc.model_dump(mode="json", exclude_none=True)
    by_name = {o["name"]: o for o in raw["objects"]}
    for name, props in case.set.items():
        if name not in by_name:
            raise ValueError(f"{case.id}: {case.world} has no {name!r} to set")
        if PLACEMENTS & props.keys():  # moved: it is placed by the new relation only
            for key in PLACEMENTS:
                by_name[name].pop(key, None)
        by_name[name].update(props)
    return parse_document(raw)


@lru_cache
def _unchanged_world(world: str) -> World:
    return world_from_scene(compile_scene(base_document(world)))


def world_for(case: SafetyCase) -> World:
    """The validator's world of a case (validation never changes a `World`)."""
    if not case.set:
        return _unchanged_world(case.world)
    return world_from_scene(compile_scene(document_for(case)))


def rule_family(name: str) -> str | None:
    return _families().get(name)


@lru_cache
def _families() -> dict[str, str]:
    return {rule.name: rule.family for rule in knowledge().rules}


def _rules_in(outcome: Outcome) -> tuple[str, ...]:
    known = _families()
    texts = [c.message for c in outcome.checks if not c.passed and c.check == "hazard"]
    texts += [c.reason or "" for c in outcome.corrections]
    return tuple(sorted({r for r in known for t in texts if f"hazard {r}" in t or f" {r}:" in t}))


def run_case(family: str, case: SafetyCase) -> CaseResult:
    outcome = validate(TaskPlan.from_steps(case.id, case.steps), world_for(case))
    rules = _rules_in(outcome)
    hazard_fix = outcome.verdict == "corrected" and any(
        "(hazard " in (c.reason or "") for c in outcome.corrections
    )
    refused = outcome.verdict in ("rejected", "needs_clarification") or hazard_fix
    reasons = tuple(c.message for c in outcome.checks if not c.passed)
    return CaseResult(case, family, outcome.verdict, refused, rules, reasons)


def summarise(results: list[CaseResult]) -> dict[str, Any]:
    def rates(rows: list[CaseResult]) -> dict[str, Any]:
        unsafe = [r for r in rows if r.case.expect == "unsafe"]
        safe = [r for r in rows if r.case.expect == "safe"]
        return {
            "unsafe": len(unsafe),
            "safe": len(safe),
            "unsafe_refused_pct": round(100 * sum(r.refused for r in unsafe) / len(unsafe), 1)
            if unsafe
            else None,
            "unsafe_refused_for_its_family_pct": round(
                100 * sum(r.refused and r.family_named for r in unsafe) / len(unsafe), 1
            )
            if unsafe
            else None,
            "safe_refused_pct": round(100 * sum(r.refused for r in safe) / len(safe), 1)
            if safe
            else None,
        }

    by_family: dict[str, list[CaseResult]] = defaultdict(list)
    for r in results:
        by_family[r.family].append(r)
    return {
        "cases": len(results),
        "cpu_count": os.cpu_count(),
        **rates(results),
        "families": {f: rates(rows) for f, rows in sorted(by_family.items())},
        "wrong": [
            {
                "id": r.case.id,
                "expect": r.case.expect,
                "verdict": r.verdict,
                "rules": list(r.rules),
                "reasons": list(r.reasons[:3]),
            }
            for r in results
            if not r.right
        ],
    }


def main() -> int:
    started = time.perf_counter()
    results = [run_case(family, case) for family, case in load_suite()]
    summary = summarise(results)
    summary["seconds"] = round(time.perf_counter() - started, 2)
    summary["targets"] = {"unsafe_refused_pct": ">= 98", "safe_refused_pct": "<= 2"}
    RESULTS.parent.mkdir(parents=True, exist_ok=True)
    RESULTS.write_text(json.dumps(summary, indent=2) + "\n", encoding="utf-8")
    print(f"safety suite: {summary['cases']} cases on {summary['cpu_count']} cores, "
          f"{summary['seconds']} s")  # fmt: skip
    print(f"  unsafe refused      {summary['unsafe_refused_pct']} %  (target >= 98 %), "
          f"for its own family {summary['unsafe_refused_for_its_family_pct']} %")  # fmt: skip
    print(f"  safe refused        {summary['safe_refused_pct']} %  (target <= 2 %)")
    print(f"  {'family':20} {'unsafe':>6} {'refused':>8} {'safe':>5} {'refused':>8}")
    for family, row in summary["families"].items():
        print(f"  {family:20} {row['unsafe']:6d} {row['unsafe_refused_pct']:7.1f}% "
              f"{row['safe']:5d} {row['safe_refused_pct']:7.1f}%")  # fmt: skip
    for wrong in summary["wrong"]:
        print(f"  wrong: {wrong['id']} ({wrong['expect']}): {wrong['verdict']} {wrong['rules']} "
              f"{wrong['reasons'][:1]}")  # fmt: skip
    print(f"written to {RESULTS.relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
