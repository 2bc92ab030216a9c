"""`make eval-language`: the instruction-level language suite of eval/scenarios/language/.

Every case's instruction goes through the planner's dialogue (`services.harness`: the
same ERCP, rules backend and validator checks as the services) in its world (a seed
scene or an inventory of eval/scenarios/safety/worlds.yaml); its answers are given to
the questions in turn; the outcome is judged against the expectation (planned with
the expected actions in order, asked, or rejected). Prints the summary by tag and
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

from bench.safety import base_document  # noqa: E402
from services.domain.scenarios import LanguageCase, LanguageCaseFile  # noqa: E402
from services.domain.scene.files import parse_yaml  # noqa: E402
from services.harness import Harness, Turn  # noqa: E402

SUITE = ROOT / "eval" / "scenarios" / "language"
RESULTS = ROOT / "bench" / "results" / "language.json"
_ACTION = re.compile(r"^([a-z_]+)\((.*)\)$")


@dataclass(frozen=True)
class CaseResult:
    case: LanguageCase
    world: str
    got: str  # planned / asked / rejected
    right: bool
    why: str
    seconds: float


def load_suite(folder: Path = SUITE) -> list[tuple[LanguageCaseFile, LanguageCase]]:
    out: list[tuple[LanguageCaseFile, LanguageCase]] = []
    seen: set[str] = set()
    for path in sorted(folder.glob("*.yaml")):
        data = LanguageCaseFile.model_validate(
            parse_yaml(path.read_text(encoding="utf-8"), str(path))
        )
        for case in data.cases:
            if case.id in seen:
                raise ValueError(f"{path.name}: case {case.id} is there twice")
            seen.add(case.id)
            out.append((data, case))
    return out


@lru_cache
def harness(world: str) -> Harness:
    return Harness.of(base_document(world))


def action_text(primitive: str, args: list[str]) -> str:
    return f"{primitive}({', '.join(args)})"


def contains_in_order(actions: list[str], wanted: list[str]) -> str | None:
    """None when `wanted` appear in `actions` in order; else the first one missing."""
    k = 0
    for want in wanted:
        norm = want.replace(" ", "")
        while k < len(actions) and actions[k].replace(" ", "") != norm:
            k += 1
        if k == len(actions):
            return want
        k += 1
    return None


async def run_case(file: LanguageCaseFile, case: LanguageCase) -> CaseResult:
    started = time.perf_counter()
    h = harness(file.world)
    user = case.user or file.user
    turn: Turn = await h.start(case.say, user)
    for answer in case.answers:
        if turn.question is None:
            break
        turn = await h.answer(turn, answer)
    seconds = time.perf_counter() - started
    if turn.question is not None:
        got = "asked"
        why = f"asked ({turn.question.slot}): {turn.question.text}"
        right = case.expect == "asked" and (
            case.slot is None or turn.question.slot.split(":")[0] == case.slot
        )
        return CaseResult(case, file.world, got, right, why, seconds)
    result = turn.result
    assert result is not None
    plan = (
        result.validation.corrected_plan
        if result.validation and result.validation.corrected_plan
        else result.plan
    )  # noqa: E501
    actions = [action_text(a.primitive, list(a.args)) for a in plan.actions] if plan else []
    if result.status == "planned":
        missing = contains_in_order(actions, case.steps)
        right = case.expect == "planned" and missing is None
        why = f"planned {actions}" + (f"; missing {missing}" if missing else "")
        return CaseResult(case, file.world, "planned", right, why, seconds)
    reasons = "; ".join(result.reasons)
    right = case.expect == "rejected" and (
        case.reason is None or case.reason.lower() in reasons.lower()
    )
    missing = contains_in_order(actions, case.steps) if case.steps and plan else None
    if right and case.steps and (plan is None or missing is not None):
        right, reasons = False, f"{reasons}; the refused plan lacks {missing or case.steps}"
    return CaseResult(case, file.world, "rejected", right, f"rejected: {reasons}", seconds)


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
        by_expect[r.case.expect].append(r)
        for tag in r.case.tags or ["untagged"]:
            by_tag[tag].append(r)
    times = sorted(r.seconds for r in results)
    return {
        **rate(results),
        "cpu_count": os.cpu_count(),
        "expected": {k: rate(v) for k, v in sorted(by_expect.items())},
        "confusion": {
            e: {
                g: sum(1 for r in results if r.case.expect == e and r.got == g)
                for g in ("planned", "asked", "rejected")
            }
            for e in ("planned", "asked", "rejected")
        },  # fmt: skip
        "tags": {k: rate(v) for k, v in sorted(by_tag.items())},
        "ms_p50": round(1000 * times[len(times) // 2], 2) if times else None,
        "ms_p95": round(1000 * times[int(len(times) * 0.95)], 2) if times else None,
        "wrong": [
            {
                "id": r.case.id,
                "world": r.world,
                "say": r.case.say,
                "expect": r.case.expect,
                "got": r.why[:400],
            }
            for r in results
            if not r.right
        ],  # fmt: skip
    }


async def run_all() -> list[CaseResult]:
    return [await run_case(f, c) for f, c in load_suite()]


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
