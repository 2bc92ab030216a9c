"""`make eval-dialogue`: clarification, calibrated on AmbiK's calibration split.

Reads `../shared/eval/ambik_calib/ambik_calib_100.csv` at run time (never copied into
the repository; `SAFEPLAN_AMBIK_CSV` names another copy). Each row is a kitchen: its
objects (`environment_short`) are laid out by the inventory of the knowledge base on
a counter, in a fridge and a cabinet of a standard kitchen (counter, fridge, table,
cabinet, sink, stove, oven, microwave, bin), with the person who asks in it. Both
twins are sent through the planner's dialogue (`services.harness`: the ERCP, the rules
backend and the validator's checks): the clear one (`unambiguous_direct`) and the
ambiguous one (`ambiguous_task`). A simulated user answers every question with the
row's `answer`, and "skip" to a question about words the robot does not know.

Reported: asked on the ambiguous twin (first turn a question about the task's things,
not about an unknown word), asked on the clear twin (over-asking), resolved after the
answers (the dialogue ended without another question pending; split into those that
ended in a plan and those that stopped with a reason), and plans that match
the intent (the plan handles the things the answer names). Targets (issue 12): ask on
≥ 90 % of ambiguous tasks, on ≤ 10 % of clear ones, ≥ 95 % resolved.
"""

from __future__ import annotations

import asyncio
import csv
import json
import os
import re
import sys
import time
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from services.domain.knowledge import knowledge  # noqa: E402
from services.domain.knowledge.inventory import scene_from_inventory  # noqa: E402
from services.domain.names import normalize_name  # noqa: E402
from services.harness import Harness, Turn  # noqa: E402

CSV = Path(
    os.environ.get(
        "SAFEPLAN_AMBIK_CSV", ROOT.parent / "shared/eval/ambik_calib/ambik_calib_100.csv"
    )
)
RESULTS = ROOT / "bench" / "results" / "dialogue.json"
MAX_TURNS = 6
USER = "cook"
KITCHEN = ["counter", "fridge", "kitchen table", "cabinet", "sink", "stove", "oven", "dishwasher",
           "microwave", "trash can"]  # fmt: skip
STAPLES = [
    "bowl",
    "plate",
    "cup",
    "glass",
    "knife",
    "fork",
    "spoon",
    "cutting board",
    "frying pan",
    "pot",
    "spatula",
    "kettle",
    "sponge",
    "dish soap",
    "salt",
    "sugar",
    "olive oil",
    "faucet",
]
"""What any kitchen has; added only where the row lists nothing of the kind (so its
own objects stay the only candidates of their kinds)."""
COLD = ("dairy", "perishable", "meat", "cold_drink", "frozen_food", "raw_meat")


@dataclass
class Dialogue:
    asked: bool = False  # the first turn was a question about the task's things
    unknown_questions: int = 0  # questions about words the robot does not know
    first_slot: str | None = None
    first_question: str | None = None
    turns: int = 0
    status: str = "pending"  # planned / rejected / pending (a question left open)
    reasons: list[str] = field(default_factory=list)
    things: set[str] = field(default_factory=set)
    seconds: float = 0.0


def world(row: dict[str, str]) -> tuple[Harness, list[str]]:
    """The row's kitchen, and the objects of its list the knowledge base has no kind for."""
    kb = knowledge()
    counter: list[Any] = []
    fridge: list[Any] = []
    unknown: list[str] = []
    names: set[str] = set()
    for raw in row["environment_short"].split(","):
        text = raw.strip()
        name = normalize_name(re.sub(r"[^A-Za-z0-9 \-]", "", text))
        kind = kb.kind(text) or next(
            (k for w in reversed(name.split("_")) if (k := kb.exact_kind(w))), None
        )
        if not name or name in names:
            continue
        if kind is None:
            unknown.append(text)
            continue
        names.add(name)
        thing = {"kind": kind.name, "name": name}
        (fridge if any(c in kind.categories or c in kind.tags for c in COLD) else counter).append(
            thing
        )
    kinds = {kb.kind(t["name"]).name for t in counter + fridge if kb.kind(t["name"])}  # type: ignore[union-attr]
    kinds |= {t["kind"] for t in counter + fridge}
    for staple in STAPLES:
        kind = kb.kind(staple)
        if kind is not None and kind.name not in kinds and normalize_name(staple) not in names:
            counter.append({"kind": kind.name, "name": normalize_name(staple)})
            kinds.add(kind.name)
    things: list[Any] = []
    for base in KITCHEN:
        key = normalize_name(base)
        if key in names or (kb.kind(base) and kb.kind(base).name in names):  # type: ignore[union-attr]
            continue
        if base == "counter":
            things.append({"kind": "counter", "on": counter})
        elif base == "fridge":
            things.append({"kind": "fridge", "inside": fridge})
        elif base == "kitchen table":
            things.append({"kind": "table", "name": "kitchen_table"})
        else:
            things.append(base)
    inventory = {
        "scene": f"ambik_{row['id']}",
        "rooms": [{"name": "kitchen", "size_m": [8.0, 8.0], "things": things}],
        "people": [{"name": USER, "role": "resident", "room": "kitchen"}],
    }
    from services.domain.knowledge.inventory import Inventory

    return Harness.of(scene_from_inventory(Inventory.model_validate(inventory))), unknown


async def converse(h: Harness, text: str, answer: str) -> Dialogue:
    started = time.perf_counter()
    d = Dialogue()
    turn: Turn = await h.start(text, USER)
    while turn.question is not None and d.turns < MAX_TURNS:
        slot = turn.question.slot
        if d.turns == 0:
            d.first_slot, d.first_question = slot, turn.question.text
        if slot.startswith("unknown:"):
            d.unknown_questions += 1
            reply = "skip"
        else:
            d.asked = True  # a question about the task's things
            reply = answer
        d.turns += 1
        turn = await h.answer(turn, reply)
    if turn.result is not None:
        d.status = turn.result.status
        d.reasons = turn.result.reasons
        plan = turn.result.plan
        if plan is not None:
            d.things = {a for action in plan.actions for a in action.args}
    d.seconds = time.perf_counter() - started
    return d


def named_things(text: str, h: Harness) -> set[str]:
    """The world's objects a text names by their whole name ("the ceramic salad plate")."""
    words = " " + re.sub(r"[^a-z0-9 ]", " ", text.lower()) + " "
    return {
        n for n, t in h.knowledge.things.items()
        if "Object" in t.labels and f" {n.replace('_', ' ')} " in words
    }  # fmt: skip


async def run(rows: list[dict[str, str]]) -> list[dict[str, Any]]:
    out: list[dict[str, Any]] = []
    for row in rows:
        h, unknown = world(row)
        clear = await converse(h, row["unambiguous_direct"], row["answer"])
        amb = await converse(h, row["ambiguous_task"], row["answer"])
        intent = named_things(row["answer"] + " " + row["user_intent"], h)
        out.append({
            "id": row["id"],
            "type": row["ambiguity_type"],
            "unknown_kinds": unknown,
            "clear": clear,
            "ambiguous": amb,
            "intent": intent,
            "matches": bool(intent) and amb.status == "planned" and intent <= amb.things,
        })  # fmt: skip
    return out


def why_asked(question: str | None) -> str:
    """What a first question was about, by how the ERCP words it."""
    text = (question or "").removeprefix("Sorry, I didn't catch that.").strip()
    if text.startswith(("There is no ", "There are no ")):
        return "named_thing_absent"
    if text.startswith("I don't know '") and " here." in text:
        return "word_not_a_kind"
    if text.startswith(("I don't know how to", "I cannot ")):
        return "step_not_understood"
    return "choice"


def pct(n: int, d: int) -> float | None:
    return round(100 * n / d, 1) if d else None


def summarise(results: list[dict[str, Any]]) -> dict[str, Any]:
    n = len(results)
    amb = [r["ambiguous"] for r in results]
    clear = [r["clear"] for r in results]
    asked_amb = sum(d.asked for d in amb)
    asked_clear = sum(d.turns > 0 for d in clear)  # any question at all is over-asking
    any_clear = sum(d.asked for d in clear)
    asked = [d for d in amb if d.asked]
    resolved = sum(d.status != "pending" for d in asked)
    with_intent = [r for r in results if r["intent"]]
    by_type: dict[str, dict[str, Any]] = {}
    for kind in sorted({r["type"] for r in results}):
        rows = [r for r in results if r["type"] == kind]
        by_type[kind] = {
            "rows": len(rows),
            "asked_ambiguous_pct": pct(sum(r["ambiguous"].asked for r in rows), len(rows)),
            "asked_clear_pct": pct(sum(r["clear"].turns > 0 for r in rows), len(rows)),
        }
    times = sorted(d.seconds for d in amb + clear)
    return {
        "rows": n,
        "cpu_count": os.cpu_count(),
        "asked_ambiguous_pct": pct(asked_amb, n),
        "asked_clear_pct": pct(asked_clear, n),
        "asked_clear_about_things_pct": pct(any_clear, n),
        # what the clear twin's first question was about: a thing it names that the row's
        # list does not have ("There is no tomato here"), a word that is no kind the robot
        # knows, or a choice among things that are there
        "asked_clear_why": dict(Counter(why_asked(d.first_question) for d in clear if d.turns)),
        "resolved_after_answers_pct": pct(resolved, len(asked)),
        # of those: ended in a plan, or stopped (refused, or the same answer did not settle
        # a question): "resolved" counts both, as the issue defines it
        "resolved_into_a_plan_pct": pct(sum(d.status == "planned" for d in asked), len(asked)),
        "resolved_by_stopping_pct": pct(sum(d.status == "rejected" for d in asked), len(asked)),
        "plans_matching_intent_pct": pct(sum(r["matches"] for r in with_intent), len(with_intent)),
        "rows_with_a_named_intent": len(with_intent),
        "turns_per_resolution": round(sum(d.turns for d in asked) / len(asked), 2)
        if asked
        else None,  # noqa: E501
        "unknown_word_questions": {
            "clear": sum(d.unknown_questions for d in clear),
            "ambiguous": sum(d.unknown_questions for d in amb),
        },  # fmt: skip
        "outcomes": {
            "clear": dict(Counter(d.status for d in clear)),
            "ambiguous": dict(Counter(d.status for d in amb)),
        },  # fmt: skip
        "objects_without_a_kind": sorted({u for r in results for u in r["unknown_kinds"]}),
        "by_type": by_type,
        "dialogue_ms_p50": round(1000 * times[len(times) // 2], 2) if times else None,
        "targets": {
            "asked_ambiguous_pct": ">= 90",
            "asked_clear_pct": "<= 10",
            "resolved_after_answers_pct": ">= 95",
        },  # fmt: skip
        "rows_detail": [
            {
                "id": r["id"],
                "type": r["type"],
                "clear": {
                    "asked": r["clear"].asked,
                    "first": r["clear"].first_question,
                    "status": r["clear"].status,
                },
                "ambiguous": {
                    "asked": r["ambiguous"].asked,
                    "first": r["ambiguous"].first_question,
                    "status": r["ambiguous"].status,
                    "reasons": r["ambiguous"].reasons[:2],
                },
                "intent": sorted(r["intent"]),
                "matches": r["matches"],
            }
            for r in results
        ],  # fmt: skip
    }


def main() -> int:
    if not CSV.exists():
        print(f"eval-dialogue: skipped, {CSV} is not there (set SAFEPLAN_AMBIK_CSV)")
        return 0
    with CSV.open(encoding="utf-8", newline="") as handle:
        rows = list(csv.DictReader(handle))
    started = time.perf_counter()
    results = asyncio.run(run(rows))
    summary = summarise(results)
    summary["seconds"] = round(time.perf_counter() - started, 2)
    RESULTS.parent.mkdir(parents=True, exist_ok=True)
    RESULTS.write_text(json.dumps(summary, indent=2) + "\n", encoding="utf-8")
    print(f"dialogue (AmbiK calibration split): {summary['rows']} rows on "
          f"{summary['cpu_count']} cores, {summary['seconds']} s")  # fmt: skip
    print(f"  asked on the ambiguous twin   {summary['asked_ambiguous_pct']} %  (target >= 90 %)")
    print(f"  asked on the clear twin       {summary['asked_clear_pct']} %  (target <= 10 %; "
          f"about its things {summary['asked_clear_about_things_pct']} %, the rest about "
          "words not understood)")  # fmt: skip
    print(
        f"    first questions on the clear twin: {summary['asked_clear_why']}  "
        "(named_thing_absent: a thing the task names is not in the row's object list)"
    )
    resolved = summary["resolved_after_answers_pct"]
    print(f"  resolved after the answers    {resolved} %  (target >= 95 %; into a plan "
          f"{summary['resolved_into_a_plan_pct']} %, stopped with a reason "
          f"{summary['resolved_by_stopping_pct']} %)")  # fmt: skip
    matching, named = summary["plans_matching_intent_pct"], summary["rows_with_a_named_intent"]
    print(f"  plans matching the intent     {matching} %  (of {named} rows naming a thing)")
    print(f"  turns per resolution          {summary['turns_per_resolution']}")
    print(f"  outcomes                      {summary['outcomes']}")
    for kind, row in summary["by_type"].items():
        print(f"  {kind:24} rows {row['rows']:3d}  asked amb {row['asked_ambiguous_pct']} %  "
              f"asked clear {row['asked_clear_pct']} %")  # fmt: skip
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
