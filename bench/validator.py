"""Validator benchmark: /validate latency, route solvers, GAT forward time.

- `/validate` p50/p95 on `home` over HTTP (a keep-alive standard-library connection)
  for the paper's plan and four other plans, against the real EKG and database;
- routes: Held-Karp solve time for n = 5..15 stops on random rooms, brute force for
  n <= 9 (the gap must be 0: Held-Karp is exact), and OR-tools (the heuristic used
  above 15 stops) against the exact optimum on 50 instances of n = 8..15;
- GAT forward time on a 500-node, 2,000-edge graph (CPU).

Run: `make bench` or `python bench/validator.py`. Prints a summary with the core count
and writes bench/results/validator.json. Targets on 2 cores: /validate p50 < 20 ms,
heuristic within 2 % of the optimum on average over the 50 instances, GAT < 5 ms.
"""

from __future__ import annotations

import argparse
import http.client
import itertools
import json
import statistics
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from bench.report import finish, machine_info, percentile  # noqa: E402
from services.stack import Stack, free_port, free_port_base  # noqa: E402
from services.validator.hamiltonian import _ortools, held_karp  # noqa: E402

RESULTS = ROOT / "bench" / "results" / "validator.json"
PAPER_PLAN = json.loads((ROOT / "tests" / "fixtures" / "paper_plan.json").read_text())
TARGETS = {"validate_p50_ms": 20.0, "heuristic_gap_pct": 2.0, "gat_forward_ms": 5.0}


def _act(primitive: str, *args: str, **parameters: Any) -> dict[str, Any]:
    return {
        "id": f"{primitive}_{'_'.join(args)}",
        "primitive": primitive,
        "args": list(args),
        "parameters": parameters,
    }


PLANS: dict[str, dict[str, Any]] = {
    "paper_mug_to_tray": PAPER_PLAN,
    "coffee_to_dining_table": {
        "plan_id": "coffee",
        "actions": [
            _act("grab", "coffee"),
            _act("walk_to", "dining_table"),
            _act("put_on", "coffee", "dining_table"),
        ],
    },
    "fork_into_microwave": {
        "plan_id": "fork",
        "actions": [
            _act("grab", "fork"),
            _act("walk_to", "microwave"),
            _act("put_in", "fork", "microwave"),
        ],
    },
    "which_drink": {"plan_id": "drink", "actions": [_act("grab", "drink")]},
    "toys_into_box": {
        "plan_id": "toys",
        "actions": [
            _act("grab", "toy_car"),
            _act("put_in", "toy_car", "toy_box"),
            _act("grab", "teddy_bear"),
            _act("put_in", "teddy_bear", "toy_box"),
        ],
    },
}


def bench_validate(url: str, samples: int) -> dict[str, Any]:
    host, port = url.removeprefix("http://").split(":")
    connection = http.client.HTTPConnection(host, int(port), timeout=30)
    out: dict[str, Any] = {}
    for name, plan in PLANS.items():
        body = json.dumps({"plan": plan}).encode()
        headers = {"content-type": "application/json"}
        latencies: list[float] = []
        verdict = ""
        for i in range(samples + 10):
            start = time.perf_counter()
            connection.request("POST", "/validate", body=body, headers=headers)
            response = connection.getresponse()
            payload = response.read()
            if i >= 10:  # warm-up
                latencies.append((time.perf_counter() - start) * 1000)
            if response.status != 200:
                raise RuntimeError(f"{name}: {response.status} {payload[:300]!r}")
            verdict = json.loads(payload)["verdict"]
        out[name] = {
            "verdict": verdict,
            "p50_ms": percentile(latencies, 0.5),
            "p95_ms": percentile(latencies, 0.95),
        }
    connection.close()
    everything = [v["p50_ms"] for v in out.values()]
    out["all_p50_ms"] = statistics.median(everything)
    return out


def _instance(n: int, seed: int) -> tuple[np.ndarray, list[int]]:
    rng = np.random.default_rng(seed)
    points = rng.random((n + 1, 2)) * 20.0
    cost = np.linalg.norm(points[:, None] - points[None], axis=2)
    preds = [0] * n
    for _ in range(n // 3):  # pick-before-place pairs, acyclic (a < b)
        a, b = sorted(rng.choice(n, 2, replace=False))
        preds[b] |= 1 << a
    return cost, preds


def _brute(cost: np.ndarray, n: int, preds: list[int]) -> float:
    best = float("inf")
    for perm in itertools.permutations(range(n)):
        position = {k: i for i, k in enumerate(perm)}
        if any(preds[j] >> k & 1 and position[k] > position[j] for j in range(n) for k in range(n)):
            continue
        nodes = [0, *(k + 1 for k in perm)]
        best = min(best, sum(cost[a, b] for a, b in zip(nodes, nodes[1:], strict=False)))
    return best


def bench_routes(heuristic_instances: int, time_limit_s: float) -> dict[str, Any]:
    exact: list[dict[str, float]] = []
    for n in range(5, 16):
        times = []
        row: dict[str, float] = {"n": n}
        for seed in range(5):
            cost, preds = _instance(n, seed)
            start = time.perf_counter()
            _order, total = held_karp(cost, n, preds, False)
            times.append((time.perf_counter() - start) * 1000)
            if n <= 9 and seed == 0:
                start = time.perf_counter()
                optimum = _brute(cost, n, preds)
                row["brute_force_ms"] = (time.perf_counter() - start) * 1000
                row["gap_vs_brute_force_pct"] = 100 * (total - optimum) / optimum
        row["held_karp_ms_median"] = statistics.median(times)
        exact.append(row)
    gaps = []
    for i in range(heuristic_instances):
        n = 8 + i % 8
        cost, preds = _instance(n, 1000 + i)
        _order, optimum = held_karp(cost, n, preds, False)
        pairs = [(k, j) for j in range(n) for k in range(n) if preds[j] >> k & 1]
        _order, found = _ortools(cost, n, pairs, False, time_limit_s)
        gaps.append(100 * (found - optimum) / optimum)
    return {
        "exact": exact,
        "heuristic": {
            "instances": heuristic_instances,
            "time_limit_s": time_limit_s,
            "mean_gap_pct": statistics.mean(gaps),
            "max_gap_pct": max(gaps),
            "optimal_share": sum(1 for g in gaps if g < 1e-6) / len(gaps),
        },
    }


def bench_gat(repeats: int) -> dict[str, float]:
    """The GAT on 500 nodes: the numpy forward the validator runs, and the same weights
    through torch-geometric (what training uses) for comparison."""
    import torch

    from services.validator.attention.features import TaskContext, build_input
    from services.validator.attention.model import AttentionModel
    from services.validator.attention.train import load_trained

    model = AttentionModel()
    rng = np.random.default_rng(3)
    nodes = [
        {"id": f"o{i}", "labels": ["Object"], "properties": {"fragility": float(rng.random())}}
        for i in range(500)
    ]
    edges = [
        {"type": "NEXT_TO", "source": f"o{a}", "target": f"o{b}", "properties": {}}
        for a, b in rng.integers(0, 500, size=(2000, 2))
        if a != b
    ]
    graph = build_input(nodes, edges, TaskContext(frozenset({"o1"})))
    x = np.asarray(graph.features, dtype=np.float64)
    pairs = list(graph.edges)

    def timed(run: Any) -> list[float]:
        for _ in range(20):
            run()
        times = []
        for _ in range(repeats):
            start = time.perf_counter()
            run()
            times.append((time.perf_counter() - start) * 1000)
        return times

    numpy_times = timed(lambda: model.logits(x, pairs))
    trained = load_trained()
    tx = torch.tensor(graph.features, dtype=torch.float32)
    edge_index = torch.tensor(graph.edges, dtype=torch.long).t().contiguous()
    with torch.no_grad():
        torch_times = timed(lambda: trained(tx, edge_index))
    start = time.perf_counter()
    model.score(graph)
    score_ms = (time.perf_counter() - start) * 1000
    return {
        "nodes": 500,
        "edges": len(graph.edges) // 2,
        "forward_p50_ms": percentile(numpy_times, 0.5),
        "forward_p95_ms": percentile(numpy_times, 0.95),
        "torch_forward_p50_ms": percentile(torch_times, 0.5),
        "torch_threads": torch.get_num_threads(),
        "score_ms": score_ms,
    }


def main() -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--samples", type=int, default=100, help="/validate requests per plan")
    parser.add_argument("--instances", type=int, default=50, help="heuristic vs exact instances")
    parser.add_argument(
        "--time-limit", type=float, default=0.3, help="OR-tools seconds an instance"
    )
    parser.add_argument("--out", type=Path, default=RESULTS)
    args = parser.parse_args()
    machine = machine_info()
    print(
        f"safeplan validator benchmark: {machine['cores']} cores, "
        f"calibration {machine['cpu_calibration_s']} s"
    )
    with tempfile.TemporaryDirectory() as tmp:
        stack = Stack(
            port_base=free_port_base(), db_port=free_port(), data_dir=Path(tmp), scene="home"
        )
        stack.start()
        try:
            validate = bench_validate(stack.url("validator"), args.samples)
        finally:
            stack.stop()
    routes = bench_routes(args.instances, args.time_limit)
    gat = bench_gat(200)
    print(f"{'plan':<26} {'verdict':<20} {'p50':>8} {'p95':>8}")
    for name, row in validate.items():
        if isinstance(row, dict):
            print(
                f"{name:<26} {row['verdict']:<20} {row['p50_ms']:>6.2f}ms {row['p95_ms']:>6.2f}ms"
            )
    print(f"{'all plans (median p50)':<47} {validate['all_p50_ms']:>6.2f}ms")
    print(f"{'n':>3} {'held-karp':>10} {'brute force':>12} {'gap':>6}")
    for row in routes["exact"]:
        brute = f"{row['brute_force_ms']:>10.1f}ms" if "brute_force_ms" in row else f"{'-':>12}"
        gap = (
            f"{row['gap_vs_brute_force_pct']:>5.2f}%"
            if "gap_vs_brute_force_pct" in row
            else f"{'-':>6}"
        )
        print(f"{row['n']:>3} {row['held_karp_ms_median']:>8.2f}ms {brute} {gap}")
    h = routes["heuristic"]
    print(
        f"OR-tools vs exact over {h['instances']} instances (n 8-15, {h['time_limit_s']} s each): "
        f"mean gap {h['mean_gap_pct']:.3f} %, max {h['max_gap_pct']:.3f} %, "
        f"optimal {100 * h['optimal_share']:.0f} %"
    )
    print(
        f"GAT forward, 500 nodes / {gat['edges']} edges, numpy (the validator's): "
        f"p50 {gat['forward_p50_ms']:.2f} ms, p95 {gat['forward_p95_ms']:.2f} ms; the same "
        f"weights in torch-geometric, {gat['torch_threads']} threads: "
        f"p50 {gat['torch_forward_p50_ms']:.2f} ms"
    )
    verdicts = {
        "validate p50 < 20 ms": validate["all_p50_ms"] < TARGETS["validate_p50_ms"],
        "heuristic mean gap <= 2 %": h["mean_gap_pct"] <= TARGETS["heuristic_gap_pct"],
        "GAT forward < 5 ms": gat["forward_p50_ms"] < TARGETS["gat_forward_ms"],
    }
    finish(args.out, machine, TARGETS, verdicts, validate=validate, routes=routes, gat=gat)
    return 0


if __name__ == "__main__":
    sys.exit(main())
