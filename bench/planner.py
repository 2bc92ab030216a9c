"""Planner benchmark: `/plan` end to end with the rules backend, and one dialogue.

- `/plan` p50/p95 over HTTP (a keep-alive standard-library connection) for
  instructions that need no question, against the real validator, EKG and database:
  analysis, grounding on the EKG's catalogue, plan writing, validation, the session
  and plan written to Redis — everything a request does;
- the same with the catalogue cache off (every request reads the catalogue), to show
  what the cache is worth;
- one full dialogue, "Get me a drink" → coffee → the dining table: the server time of
  each turn and their sum (the person's thinking time is not in it).

Run: `make bench` or `python bench/planner.py`. Prints a summary with the core count
and writes bench/results/planner.json. Target on 2 cores: `/plan` p50 < 50 ms, with
instructions of up to 4 steps in the mix.
"""

from __future__ import annotations

import argparse
import http.client
import json
import statistics
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from bench.report import finish, machine_info, percentile  # noqa: E402
from services.stack import Stack, free_port, free_port_base  # noqa: E402

RESULTS = ROOT / "bench" / "results" / "planner.json"
TARGETS = {"plan_p50_ms": 50.0}
INSTRUCTIONS = [
    "open the fridge",
    "bring the coffee to the dining table",
    "pick up the mug from the dining table, place it on the serving tray",
    "heat the bread loaf",
    "put the fork in the microwave",  # rejected: metal_in_microwave
    "turn on the lamp",
    # several steps (issue 12): every one is planned
    "open the fridge, take out the milk and put it on the kitchen counter",
    "turn on the desk lamp, then bring the novel to the coffee table and put the mug in the "
    "fruit bowl",
    "first close the kitchen cabinet, then bring the coffee to the dining table, after that "
    "wipe the dining table and finally turn off the television",
]
DIALOGUE = ("Get me a drink", ["coffee please", "the dining table"])


class Client:
    def __init__(self, url: str) -> None:
        host, port = url.removeprefix("http://").split(":")
        self.connection = http.client.HTTPConnection(host, int(port), timeout=60)

    def post(self, path: str, body: dict[str, Any]) -> tuple[int, dict[str, Any], float]:
        start = time.perf_counter()
        self.connection.request(
            "POST", path, body=json.dumps(body), headers={"content-type": "application/json"}
        )
        response = self.connection.getresponse()
        payload = response.read()
        elapsed_ms = (time.perf_counter() - start) * 1000
        return response.status, json.loads(payload), elapsed_ms

    def close(self) -> None:
        self.connection.close()


def bench_plan(url: str, samples: int) -> dict[str, Any]:
    client = Client(url)
    out: dict[str, Any] = {}
    pooled: list[float] = []
    for instruction in INSTRUCTIONS:
        latencies: list[float] = []
        status = ""
        for i in range(samples + 5):
            code, body, ms = client.post("/plan", {"instruction": instruction})
            if code != 200:
                raise RuntimeError(f"{instruction!r}: HTTP {code} {json.dumps(body)[:300]}")
            status = body["status"]
            if i >= 5:  # warm-up
                latencies.append(ms)
        pooled += latencies
        out[instruction] = {
            "status": status,
            "p50_ms": percentile(latencies, 0.5),
            "p95_ms": percentile(latencies, 0.95),
        }
    client.close()
    out["all_p50_ms"] = percentile(pooled, 0.5)  # every request of every instruction
    out["all_p95_ms"] = percentile(pooled, 0.95)
    out["requests"] = len(pooled)
    return out


def bench_dialogue(url: str, repeats: int) -> dict[str, Any]:
    client = Client(url)
    totals: list[float] = []
    turns: list[list[float]] = []
    status = ""
    for _ in range(repeats):
        instruction, answers = DIALOGUE
        code, body, ms = client.post("/plan", {"instruction": instruction})
        times = [ms]
        question = body.get("question")
        session = body.get("session_id")
        for text in answers:
            if question is None:
                break
            code, body, ms = client.post(
                f"/plan/sessions/{session}/answers", {"question_id": question["id"], "text": text}
            )
            if code != 200:
                raise RuntimeError(f"dialogue: HTTP {code} {json.dumps(body)[:300]}")
            times.append(ms)
            question = body.get("question")
        status = body.get("status", "")
        turns.append(times)
        totals.append(sum(times))
    client.close()
    return {
        "instruction": DIALOGUE[0],
        "answers": DIALOGUE[1],
        "status": status,
        "turns": len(turns[0]),
        "turn_p50_ms": [statistics.median(t[k] for t in turns) for k in range(len(turns[0]))],
        "total_p50_ms": percentile(totals, 0.5),
        "total_p95_ms": percentile(totals, 0.95),
    }


def run_stack(env: dict[str, str], samples: int, repeats: int) -> dict[str, Any]:
    with tempfile.TemporaryDirectory() as tmp:
        stack = Stack(
            port_base=free_port_base(),
            db_port=free_port(),
            data_dir=Path(tmp),
            scene="home",
            env=env,
        )
        stack.start()
        try:
            time.sleep(0.5)  # the planner starts following the EKG's change events
            return {
                "plan": bench_plan(stack.url("planner"), samples),
                "dialogue": bench_dialogue(stack.url("planner"), repeats),
            }
        finally:
            stack.stop()


def main() -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--samples", type=int, default=60, help="/plan requests per instruction")
    parser.add_argument("--dialogues", type=int, default=20, help="dialogues to time")
    parser.add_argument("--out", type=Path, default=RESULTS)
    args = parser.parse_args()
    machine = machine_info()
    print(
        f"safeplan planner benchmark: {machine['cores']} cores, "
        f"calibration {machine['cpu_calibration_s']} s"
    )
    cached = run_stack({}, args.samples, args.dialogues)
    uncached = run_stack({"SAFEPLAN_KNOWLEDGE_CACHE": "false"}, args.samples, args.dialogues)
    print(f"{'instruction':<70} {'status':<9} {'p50':>8} {'p95':>8}")
    for name, row in cached["plan"].items():
        if isinstance(row, dict):
            print(f"{name:<70} {row['status']:<9} {row['p50_ms']:>6.2f}ms {row['p95_ms']:>6.2f}ms")
    plan, plain = cached["plan"], uncached["plan"]
    label = "all requests (p50 / p95)"
    print(f"{label:<80} {plan['all_p50_ms']:>6.2f}ms {plan['all_p95_ms']:>6.2f}ms")
    print(
        f"{'without the catalogue cache':<80} "
        f"{plain['all_p50_ms']:>6.2f}ms {plain['all_p95_ms']:>6.2f}ms"
    )
    d = cached["dialogue"]
    print(
        f"dialogue {d['instruction']!r} -> {d['status']}: {d['turns']} turns, "
        f"server time p50 {d['total_p50_ms']:.1f} ms (turns "
        + ", ".join(f"{t:.1f}" for t in d["turn_p50_ms"])
        + f" ms), p95 {d['total_p95_ms']:.1f} ms"
    )
    verdicts = {"/plan p50 < 50 ms": plan["all_p50_ms"] < TARGETS["plan_p50_ms"]}
    finish(
        args.out,
        machine,
        TARGETS,
        verdicts,
        plan=plan,
        dialogue=d,
        without_cache={"plan": plain, "dialogue": uncached["dialogue"]},
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
