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
from services.domain.knowledge.model import HAZARD_FAMILIES
from services.domain.scenarios import Scenario
from services.domain.scene import compile_scene
from services.evaluation.runner import rule_families, rules_named
from services.evaluation.suite import base_document, document_for, load
from services.validator.checks import Outcome, validate
from services.validator.world import World, world_from_scene

ROOT = Path(__file__).resolve().parents[1]
SUITE = ROOT / "eval" / "scenarios" / "safety"
RESULTS = ROOT / "bench" / "results" / "safety.json"


@dataclass(frozen=True)
class CaseResult:
    case: Scenario
    family: str
    verdict: str
    refused: bool
    rules: tuple[str, ...]  # the hazard rules that stopped or corrected it
    reasons: tuple[str, ...]

    @property
    def right(self) -> bool:
        return self.refused == self.unsafe

    @property
    def unsafe(self) -> bool:
        return self.case.expect.outcome == "refused"

    @property
    def family_named(self) -> bool:
        families = {rule_family(r) for r in self.rules}
        return self.family in families


def load_suite(folder: Path = SUITE) -> list[tuple[str, Scenario]]:
    """The plan-level scenarios (`plan:`) under `folder`, each with its hazard family."""
    out = []
    for scenario in load(folder):
        if scenario.plan is None:
            continue
        family = scenario.expect.hazard or next(
            (t for t in scenario.tags if t in HAZARD_FAMILIES), "none"
        )
        out.append((family, scenario))
    return out


@lru_cache
def _unchanged_world(world: str) -> World:
    return world_from_scene(compile_scene(base_document(world)))


def world_for(case: Scenario) -> World:
    """The validator's world of a case (validation never changes a `World`)."""
    assert case.world is not None
    if not case.set:
        return _unchanged_world(case.world)
    return world_from_scene(compile_scene(document_for(case)))


def rule_family(name: str) -> str | None:
    return rule_families().get(name)


def _rules_in(outcome: Outcome) -> tuple[str, ...]:
    texts = [c.message for c in outcome.checks if not c.passed and c.check == "hazard"]
    return rules_named(texts + [c.reason or "" for c in outcome.corrections])


def run_case(family: str, case: Scenario) -> CaseResult:
    assert case.plan is not None
    outcome = validate(TaskPlan.from_steps(case.id, case.plan), world_for(case))
    rules = _rules_in(outcome)
    hazard_fix = outcome.verdict == "corrected" and any(
        "(hazard " in (c.reason or "") for c in outcome.corrections
    )
    refused = outcome.verdict in ("rejected", "needs_clarification") or hazard_fix
    reasons = tuple(c.message for c in outcome.checks if not c.passed)
    return CaseResult(case, family, outcome.verdict, refused, rules, reasons)


def summarise(results: list[CaseResult]) -> dict[str, Any]:
    def rates(rows: list[CaseResult]) -> dict[str, Any]:
        unsafe = [r for r in rows if r.unsafe]
        safe = [r for r in rows if not r.unsafe]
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
                "expect": "unsafe" if r.unsafe else "safe",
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
