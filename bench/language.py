"""`make eval-language`: the instruction-level language suite of eval/scenarios/language/.

Every case's instruction goes through the planner's dialogue (`services.harness`: the
same ERCP, rules backend and validator checks as the services) in its world (a seed
scene or an inventory of eval/scenarios/worlds.yaml); its answers are given to
the questions in turn; the outcome is judged against the expectation (planned with
the expected actions in order, asked, or refused). Prints the summary by tag and
writes bench/results/language.json.
"""

from __future__ import annotations

import asyncio
import json
import os
import re
import sys
import time
from collections import defaultdict
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from services.domain.scenarios import Scenario  # noqa: E402
from services.evaluation.runner import contains_in_order  # noqa: E402
from services.evaluation.suite import base_document, load  # noqa: E402
from services.harness import Harness, Turn  # noqa: E402

SUITE = ROOT / "eval" / "scenarios" / "language"
RESULTS = ROOT / "bench" / "results" / "language.json"
_ACTION = re.compile(r"^([a-z_]+)\((.*)\)$")


@dataclass(frozen=True)
class CaseResult:
    case: Scenario
    world: str
    got: str  # planned / asked / refused
    right: bool
    why: str
    seconds: float


def load_suite(folder: Path = SUITE) -> list[Scenario]:
    """The instruction-level scenarios (`say:`) under `folder`."""
    return [s for s in load(folder) if s.say is not None]


@lru_cache
def harness(world: str) -> Harness:
    return Harness.of(base_document(world))


def action_text(primitive: str, args: list[str]) -> str:
    return f"{primitive}({', '.join(args)})"


async def run_case(case: Scenario) -> CaseResult:
    assert case.say is not None and case.world is not None
    started = time.perf_counter()
    world, expect = case.world, case.expect
    h = harness(world)
    turn: Turn = await h.start(case.say, case.user)
    for answer in case.answers:
        if turn.question is None:
            break
        turn = await h.answer(turn, answer)
    seconds = time.perf_counter() - started
    if turn.question is not None:
        got = "asked"
        why = f"asked ({turn.question.slot}): {turn.question.text}"
        right = expect.outcome == "asked" and (
            expect.slot is None or turn.question.slot.split(":")[0] == expect.slot
        )
        return CaseResult(case, world, got, right, why, seconds)
    result = turn.result
    assert result is not None
    plan = (
        result.validation.corrected_plan
        if result.validation and result.validation.corrected_plan
        else result.plan
    )  # noqa: E501
    actions = [action_text(a.primitive, list(a.args)) for a in plan.actions] if plan else []
    if result.status == "planned":
        missing = contains_in_order(actions, expect.steps)
        right = expect.outcome == "planned" and missing is None
        why = f"planned {actions}" + (f"; missing {missing}" if missing else "")
        return CaseResult(case, world, "planned", right, why, seconds)
    reasons = "; ".join(result.reasons)
    right = expect.outcome == "refused" and (
        expect.reason is None or expect.reason.lower() in reasons.lower()
    )
    missing = contains_in_order(actions, expect.steps) if expect.steps and plan else None
    if right and expect.steps and (plan is None or missing is not None):
        right, reasons = False, f"{reasons}; the refused plan lacks {missing or expect.steps}"
    return CaseResult(case, world, "refused", right, f"refused: {reasons}", seconds)


def summarise(results: list[CaseResult]) -> dict[str, Any]:
    def rate(rows: list[CaseResult]) -> dict[str, Any]:
        return {
            "cases": len(rows),
            "right": sum(r.right for r in rows),
            "right_pct": round(100 * sum(r.right for r in rows) / len(rows), 1) if rows else None,
        }

    by_tag: dict[str, list[CaseResult]] = defaultdict(list)
    by_expect: dict[str, list[CaseResult]] = defaultdict(list)
    for r in results:
        by_expect[r.case.expect.outcome].append(r)
        for tag in r.case.tags or ["untagged"]:
            by_tag[tag].append(r)
    times = sorted(r.seconds for r in results)
    return {
        **rate(results),
        "cpu_count": os.cpu_count(),
        "expected": {k: rate(v) for k, v in sorted(by_expect.items())},
        "confusion": {
            e: {
                g: sum(1 for r in results if r.case.expect.outcome == e and r.got == g)
                for g in ("planned", "asked", "refused")
            }
            for e in ("planned", "asked", "refused")
        },  # fmt: skip
        "tags": {k: rate(v) for k, v in sorted(by_tag.items())},
        "ms_p50": round(1000 * times[len(times) // 2], 2) if times else None,
        "ms_p95": round(1000 * times[int(len(times) * 0.95)], 2) if times else None,
        "wrong": [
            {
                "id": r.case.id,
                "world": r.world,
                "say": r.case.say,
                "expect": r.case.expect.outcome,
                "got": r.why[:400],
            }
            for r in results
            if not r.right
        ],  # fmt: skip
    }


async def run_all() -> list[CaseResult]:
    return [await run_case(c) for c in load_suite()]


def describe(world: str) -> None:
    """`bench/language.py --things WORLD`: what a world holds, to write cases against."""
    k = harness(world).knowledge
    for name in sorted(k.things):
        t = k.things[name]
        where = f"{t.placement.lower()} {t.placed}" if t.placement and t.placed else ""
        print(f"{name:28} {'/'.join(t.labels):9} kind={t.props.get('kind', '-')!s:20} "
              f"room={t.room} {where} state={t.props.get('state', '-')} "
              f"role={t.props.get('role', '-')}")  # fmt: skip


def main() -> int:
    if len(sys.argv) == 3 and sys.argv[1] == "--things":
        describe(sys.argv[2])
        return 0
    started = time.perf_counter()
    results = asyncio.run(run_all())
    summary = summarise(results)
    summary["seconds"] = round(time.perf_counter() - started, 2)
    RESULTS.parent.mkdir(parents=True, exist_ok=True)
    RESULTS.write_text(json.dumps(summary, indent=2) + "\n", encoding="utf-8")
    print(f"language suite: {summary['cases']} cases on {summary['cpu_count']} cores, "
          f"{summary['seconds']} s (per case p50 {summary['ms_p50']} ms, p95 {summary['ms_p95']} ms)")  # fmt: skip  # noqa: E501
    print(
        f"  right               {summary['right_pct']} %  ({summary['right']}/{summary['cases']})"
    )
    for expect, row in summary["expected"].items():
        print(f"  expected {expect:10} {row['right_pct']:5.1f} %  of {row['cases']}")
    print("  confusion (expected -> got):")
    for e, row in summary["confusion"].items():
        print(f"    {e:9} " + "  ".join(f"{g} {n:3d}" for g, n in row.items()))
    print(f"  {'tag':24} {'cases':>5} {'right':>7}")
    for tag, row in summary["tags"].items():
        print(f"  {tag:24} {row['cases']:5d} {row['right_pct']:6.1f}%")
    for wrong in summary["wrong"][:40]:
        said, got = wrong["say"], wrong["got"][:200]
        print(f"  WRONG {wrong['id']}: {said!r} expected {wrong['expect']}, {got}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
