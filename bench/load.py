"""Load benchmark: closed-loop clients on `/plan`, and the stack's memory at rest.

A fresh embedded stack (home scene, rules backend) on loopback. At each level (1, 20
and 50 clients) every client sends `POST /plan` with the next instruction of a mix
that needs no question, waits for the answer and sends the next, for `--seconds`
(after a warm-up). Reported per level: completed requests per second, p50 and p99 of
the answered ones, and the answers by status: 200, 429 (refused early, counted apart:
the client is told when to come back), 5xx, and transport errors. Before the load,
each process's resident memory at rest (the database and the four services).

Run: `make bench` or `python bench/load.py [--seconds 15] [--levels 1,20,50]`. Prints
a summary with the core count and writes bench/results/load.json. Targets on 2
cores: >= 60 /plan per second at 20 clients with p99 < 500 ms; no 5xx at 50 clients;
the whole stack under 1 GiB at rest.
"""

from __future__ import annotations

import argparse
import asyncio
import sys
import tempfile
import time
from collections import Counter
from pathlib import Path
from typing import Any

import httpx

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from bench.planner import INSTRUCTIONS  # noqa: E402
from bench.report import finish, machine_info, percentile  # noqa: E402
from services.stack import Stack, free_port, free_port_base  # noqa: E402

RESULTS = ROOT / "bench" / "results" / "load.json"
TARGETS = {
    "plans_per_s_at_20": 60.0,
    "p99_ms_at_20": 500.0,
    "server_errors_at_50": 0.0,
    "idle_stack_mb": 1024.0,
}


def rss_mb(pid: int) -> float:
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1]) / 1024
    raise RuntimeError(f"no VmRSS for pid {pid}")


def idle_memory(stack: Stack) -> dict[str, float]:
    """Resident memory of each process of the stack, MB."""
    out: dict[str, float] = {}
    if stack.database is not None and stack.database.process is not None:
        out["falkordb"] = round(rss_mb(stack.database.process.pid), 1)
    for name, proc in stack.processes.items():
        assert proc.process is not None
        out[name] = round(rss_mb(proc.process.pid), 1)
    out["total"] = round(sum(out.values()), 1)
    return out


async def level(url: str, clients: int, seconds: float, warmup_s: float) -> dict[str, Any]:
    """`clients` closed loops for `seconds` after `warmup_s`."""
    statuses: Counter[str] = Counter()
    latencies: list[float] = []
    samples: dict[str, str] = {}  # one answer body of each status that is not 200
    limits = httpx.Limits(max_connections=clients, max_keepalive_connections=clients)
    async with httpx.AsyncClient(base_url=url, timeout=30.0, limits=limits) as http:
        start = time.perf_counter()
        measure_from = start + warmup_s
        stop = measure_from + seconds

        async def one(k: int) -> None:
            i = k
            while time.perf_counter() < stop:
                instruction = INSTRUCTIONS[i % len(INSTRUCTIONS)]
                i += 1
                sent = time.perf_counter()
                try:
                    response = await http.post("/plan", json={"instruction": instruction})
                    status = str(response.status_code)
                    if status != "200":
                        samples.setdefault(status, response.text[:300])
                except httpx.HTTPError as exc:
                    status = f"transport:{type(exc).__name__}"
                done = time.perf_counter()
                if sent >= measure_from and done <= stop:
                    statuses[status] += 1
                    if status == "200":
                        latencies.append((done - sent) * 1000)
                if status == "429":
                    await asyncio.sleep(float(response.headers.get("retry-after", "1")))

        await asyncio.gather(*(one(k) for k in range(clients)))
    answered = sum(statuses.values())
    return {
        "clients": clients,
        "seconds": seconds,
        "completed": answered,
        "plans_per_s": round(statuses["200"] / seconds, 1),
        "p50_ms": round(percentile(latencies, 0.5), 1) if latencies else None,
        "p99_ms": round(percentile(latencies, 0.99), 1) if latencies else None,
        "statuses": dict(sorted(statuses.items())),
        "server_errors": sum(n for s, n in statuses.items() if s.startswith("5")),
        "refused_429": statuses["429"],
        "samples": samples,
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seconds", type=float, default=15.0, help="measured time a level")
    parser.add_argument("--warmup", type=float, default=2.0, help="unmeasured time a level")
    parser.add_argument("--levels", default="1,20,50", help="clients at each level")
    args = parser.parse_args()
    machine = machine_info()
    print(f"load benchmark on {machine['cores']} cores")
    with tempfile.TemporaryDirectory() as tmp:
        stack = Stack(
            port_base=free_port_base(), db_port=free_port(), data_dir=Path(tmp) / "data"
        ).start()
        try:
            url = stack.url("planner")
            with httpx.Client(base_url=url, timeout=60) as warm:
                for instruction in INSTRUCTIONS:  # load the models, fill the caches
                    warm.post("/plan", json={"instruction": instruction})
            time.sleep(2.0)
            memory = idle_memory(stack)
            print("memory at rest: " + ", ".join(f"{k} {v:.0f} MB" for k, v in memory.items()))
            levels = []
            for clients in (int(c) for c in args.levels.split(",")):
                result = asyncio.run(level(url, clients, args.seconds, args.warmup))
                levels.append(result)
                print(
                    f"{clients:>3} clients: {result['plans_per_s']:6.1f} /plan per s, "
                    f"p50 {result['p50_ms']} ms, p99 {result['p99_ms']} ms, "
                    f"statuses {result['statuses']}"
                )
                for status, body in result["samples"].items():
                    print(f"      {status}: {body}")
        finally:
            stack.stop()
    by_clients = {r["clients"]: r for r in levels}
    at20, at50 = by_clients.get(20), by_clients.get(50)
    verdicts = {
        "plans_per_s_at_20": at20 is not None and at20["plans_per_s"] >= 60.0,
        "p99_ms_at_20": at20 is not None and (at20["p99_ms"] or 1e9) < 500.0,
        "server_errors_at_50": at50 is not None and at50["server_errors"] == 0,
        "idle_stack_mb": memory["total"] < 1024.0,
    }
    finish(RESULTS, machine, TARGETS, verdicts, idle_memory_mb=memory, levels=levels)


if __name__ == "__main__":
    main()
