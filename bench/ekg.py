"""EKG benchmark: observation ingest throughput and /ekg/subgraph latency.

For synthetic graphs of 1k, 10k and 100k nodes (rooms, furniture, objects with a
category taxonomy and NEXT_TO clutter, about 4 relationships a node) it starts the
real embedded FalkorDB and the real EKG service (uvicorn, one worker) and measures:

- ingest: batches of 1,000 non-critical observations (poses and temperatures of
  existing objects) POSTed back to back; throughput is counted until the background
  consumer has *applied* every one (`GET /ekg/ingest` pending = 0), not just accepted;
- critical ingest: obstacle observations, each applied before its answer;
- restart: the database is SIGKILLed and started again on its data; the time until
  it answers with the whole graph (its append-only file is compacted after loads);
- subgraph: `GET /ekg/subgraph?entities=<object>&hops=2` p50/p95 over HTTP (a
  keep-alive standard-library connection, as wrk would; httpx's figure beside), and the
  raw cost of the same Cypher: the same named queries with the same parameters, in
  the same order, on the same database, through the falkordb package's own client
  ("raw", parsed rows: what a caller of the database would otherwise write) and as
  bare round trips whose replies are not decoded ("bare", the floor).

Run: `make bench` (or `python bench/ekg.py --sizes 1000,10000`). Prints a table with
the machine's core count and writes bench/results/ekg.json. No number here is
asserted by a test: they are measurements.
"""

from __future__ import annotations

import argparse
import http.client
import json
import random
import statistics
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any
from urllib.parse import urlparse

import httpx
import redis

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from bench.report import finish, machine_info, percentile  # noqa: E402
from services.domain.scene import SceneDocument  # noqa: E402
from services.ekg.store.catalog import QueryCatalog  # noqa: E402
from services.ekg.store.embedded import EmbeddedFalkorDB, wait_for_rewrite  # noqa: E402
from services.ekg.store.falkordb import params_header  # noqa: E402
from services.stack import Stack, free_port, free_port_base  # noqa: E402

RESULTS = ROOT / "bench" / "results" / "ekg.json"
Runner = Callable[[str, dict[str, Any]], list[tuple[str, bool]]]
TARGETS = {"ingest_per_s": 5000.0, "subgraph_p50_ms_10k": 5.0, "subgraph_vs_raw": 2.0}


def synthetic_document(nodes: int, seed: int = 7) -> dict[str, Any]:
    """A building of about `nodes` nodes, with the fan-out of a real one at any size.

    1 room per 100 nodes with 4 surfaces each (about 20 objects a surface), one
    category per 25 objects in a 4-ary taxonomy (about 25 instances a category), one
    NEXT_TO to an earlier object: about 4 relationships a node whatever the size, so
    a 2-hop subgraph has about the same size at 1k and 100k nodes.
    """
    rng = random.Random(seed)
    rooms = max(2, nodes // 100)
    n_categories = max(8, nodes // 25)
    categories = [
        {"name": f"cat_{i}", "is_a": [f"cat_{(i - 1) // 4}"] if i else []}
        for i in range(n_categories)
    ]
    locations: list[dict[str, Any]] = []
    for r in range(rooms):
        locations.append(
            {"name": f"room_{r}", "kind": "room", "position": {"x": r * 5.0, "y": 0.0}}
        )
        for s in range(4):
            locations.append({"name": f"surface_{r}_{s}", "kind": "surface", "room": f"room_{r}"})
    corridors = [
        {"between": [f"room_{r}", f"room_{r + 1}"], "distance_m": 5.0, "clearance_m": 1.2}
        for r in range(rooms - 1)
    ]
    corridors += [
        {"between": [f"room_{r}", f"room_{r + 7}"], "distance_m": 30.0, "clearance_m": 1.0}
        for r in range(0, rooms - 7, 7)
    ]
    n_objects = max(1, nodes - len(locations) - len(categories) - 1)
    objects: list[dict[str, Any]] = []
    for i in range(n_objects):
        room = rng.randrange(rooms)
        obj: dict[str, Any] = {
            "name": f"obj_{i}",
            "is_a": [f"cat_{rng.randrange(n_categories // 4, n_categories)}"],
            "material": rng.choice(["ceramic", "glass", "plastic", "metal", "wood"]),
            "fragility": round(rng.random(), 2),
            "weight_kg": round(rng.uniform(0.05, 5.0), 2),
            "max_force_n": round(rng.uniform(5.0, 60.0), 1),
            "temperature_c": 22.0,
            "position": {"x": room * 5.0 + rng.random(), "y": rng.random()},
            "on": f"surface_{room}_{rng.randrange(4)}",
        }
        if i > 0:
            obj["next_to"] = [f"obj_{rng.randrange(i)}"]
        objects.append(obj)
    robot = {
        "name": "robot_1",
        "location": "room_0",
        "max_grip_force_n": 37.5,
        "max_velocity_mps": 0.8,
        "min_obstacle_distance_m": 0.7,
        "max_payload_kg": 5.0,
    }
    doc = {
        "scene": f"synthetic_{nodes}",
        "locations": locations,
        "corridors": corridors,
        "categories": categories,
        "objects": objects,
        "robots": [robot],
    }
    SceneDocument.model_validate(doc)
    return doc


def bench_ingest(
    client: httpx.Client, objects: int, total: int, batch: int, rng: random.Random
) -> dict[str, float]:
    sensor = f"/bench/{time.time_ns()}"
    batches = []
    for b in range(total // batch):
        rows = []
        for i in range(batch):
            seq = b * batch + i
            name = f"obj_{rng.randrange(objects)}"
            if seq % 2:
                rows.append(
                    {
                        "sensor_id": sensor,
                        "seq": seq,
                        "stamp": 1e9 + seq,
                        "kind": "object_pose",
                        "entity": name,
                        "attributes": {"x": rng.random(), "y": rng.random()},
                    }
                )
            else:
                rows.append(
                    {
                        "sensor_id": sensor,
                        "seq": seq,
                        "stamp": 1e9 + seq,
                        "kind": "temperature",
                        "entity": name,
                        "attributes": {"value_c": 20.0 + rng.random() * 10},
                    }
                )
        batches.append(json.dumps({"observations": rows}).encode())
    before = client.get("/ekg/ingest").json()["applied_total"]
    start = time.perf_counter()
    post_times = []
    for body in batches:
        t = time.perf_counter()
        response = client.post(
            "/ekg/observations", content=body, headers={"content-type": "application/json"}
        )
        post_times.append(time.perf_counter() - t)
        response.raise_for_status()
    accepted_s = time.perf_counter() - start
    while True:
        status = client.get("/ekg/ingest").json()
        if status["pending"] == 0 and status["applied_total"] - before >= total:
            break
        time.sleep(0.005)
    applied_s = time.perf_counter() - start
    return {
        "observations": total,
        "batch": batch,
        "accepted_per_s": total / accepted_s,
        "applied_per_s": total / applied_s,
        "post_p50_ms": percentile(post_times, 0.5) * 1000,
    }


def bench_critical(client: httpx.Client, rooms: int, count: int) -> dict[str, float]:
    sensor = f"/bench/critical/{time.time_ns()}"
    latencies = []
    for i in range(count):
        r = i % max(1, rooms - 1)
        body = {
            "observations": [
                {
                    "sensor_id": sensor,
                    "seq": i,
                    "stamp": 1e9 + i,
                    "kind": "obstacle",
                    "entity": f"box_{i % 10}",
                    "attributes": {"between": [f"room_{r}", f"room_{r + 1}"], "radius_m": 0.2},
                }
            ]
        }
        t = time.perf_counter()
        client.post("/ekg/observations", json=body).raise_for_status()
        latencies.append(time.perf_counter() - t)
    return {
        "count": count,
        "p50_ms": percentile(latencies, 0.5) * 1000,
        "p95_ms": percentile(latencies, 0.95) * 1000,
    }


def raw_subgraph(run: Runner, entity: str, hops: int) -> None:
    """The same named queries, in the same order, that GET /ekg/subgraph runs.

    `run(query, params)` executes one and returns `(neighbour, described)` pairs.
    """
    seen = {entity}
    known: set[str] = set()
    frontier = [entity]
    for _ in range(hops):
        if not frontier:
            break
        rows = run("neighbours", {"names": frontier, "known": sorted(known)})
        known.update(name for name, described in rows if described)
        frontier = list(dict.fromkeys(name for name, _ in rows if name not in seen))
        seen.update(frontier)
    if missing := sorted(seen - known):
        run("nodes_by_name", {"names": missing})


def official_client_runner(url: str, graph: str) -> Runner:
    """Queries through the falkordb package's own client, which parses each reply."""
    from falkordb import FalkorDB

    parsed = urlparse(url)
    g = FalkorDB(host=parsed.hostname, port=parsed.port).select_graph(graph)
    catalog = QueryCatalog("falkordb")

    def run(name: str, params: dict[str, Any]) -> list[tuple[str, bool]]:
        result = g.ro_query(catalog.get(name).text, params)
        if name != "neighbours":
            return []
        header = [h[1] for h in result.header]
        at, props = header.index("id"), header.index("node_properties")
        return [(row[at], row[props] is not None) for row in result.result_set]

    return run


def bare_runner(db: redis.Redis, graph: str) -> Runner:
    """Queries as bare round trips: the compact reply is read, not decoded."""
    catalog = QueryCatalog("falkordb")

    def run(name: str, params: dict[str, Any]) -> list[tuple[str, bool]]:
        text = params_header(params) + catalog.get(name).text
        reply = db.execute_command("GRAPH.RO_QUERY", graph, text, "--compact")
        if name != "neighbours" or len(reply) != 3:
            return []
        out = []
        for row in reply[1]:
            name_cell, props_cell = row[4][1], row[6]
            other = name_cell.decode() if isinstance(name_cell, bytes) else name_cell
            out.append((other, int(props_cell[0]) != 1))  # type 1 is null: already known
        return out

    return run


class LeanClient:
    """A keep-alive HTTP/1.1 connection from the standard library.

    It measures the service the way wrk or hey would: httpx spends about 0.7 ms of
    its own per request, which is the client's cost, not the service's (the httpx
    figures are reported beside these)."""

    def __init__(self, host: str, port: int) -> None:
        self._connection = http.client.HTTPConnection(host, port, timeout=30)

    def get(self, path: str) -> bytes:
        self._connection.request("GET", path)
        response = self._connection.getresponse()
        body = response.read()
        if response.status != 200:
            raise RuntimeError(f"GET {path}: {response.status} {body[:200]!r}")
        return body

    def close(self) -> None:
        self._connection.close()


def bench_subgraph(
    client: httpx.Client, db_url: str, objects: int, samples: int, rng: random.Random
) -> dict[str, float]:
    db = redis.Redis.from_url(db_url)
    official = official_client_runner(db_url, "ekg")
    bare = bare_runner(db, "ekg")
    entities = [f"obj_{rng.randrange(objects)}" for _ in range(samples)]
    for e in entities[:20]:  # warm every path (query cache, connections)
        client.get("/ekg/subgraph", params={"entities": e, "hops": 2}).raise_for_status()
        raw_subgraph(official, e, 2)
        raw_subgraph(bare, e, 2)
    lean = LeanClient(client.base_url.host or "127.0.0.1", client.base_url.port or 80)
    for e in entities[:20]:
        lean.get(f"/ekg/subgraph?entities={e}&hops=2")
    http_ms, httpx_ms, official_ms, bare_ms, sizes = [], [], [], [], []
    for e in entities:
        t = time.perf_counter()
        body = lean.get(f"/ekg/subgraph?entities={e}&hops=2")
        http_ms.append((time.perf_counter() - t) * 1000)
        sizes.append(len(json.loads(body)["nodes"]))
        t = time.perf_counter()
        client.get("/ekg/subgraph", params={"entities": e, "hops": 2}).raise_for_status()
        httpx_ms.append((time.perf_counter() - t) * 1000)
        t = time.perf_counter()
        raw_subgraph(official, e, 2)
        official_ms.append((time.perf_counter() - t) * 1000)
        t = time.perf_counter()
        raw_subgraph(bare, e, 2)
        bare_ms.append((time.perf_counter() - t) * 1000)
    db.close()
    lean.close()
    p50 = percentile(http_ms, 0.5)
    return {
        "samples": samples,
        "nodes_p50": statistics.median(sizes),
        "p50_ms": p50,
        "p95_ms": percentile(http_ms, 0.95),
        "httpx_p50_ms": percentile(httpx_ms, 0.5),
        "httpx_p95_ms": percentile(httpx_ms, 0.95),
        "raw_p50_ms": percentile(official_ms, 0.5),
        "raw_p95_ms": percentile(official_ms, 0.95),
        "bare_p50_ms": percentile(bare_ms, 0.5),
        "vs_raw_p50": p50 / percentile(official_ms, 0.5),
        "vs_bare_p50": p50 / percentile(bare_ms, 0.5),
    }


def bench_restart(stack: Stack) -> float:
    """Seconds from starting a SIGKILLed database until it answers with the graph loaded
    (the append-only file was compacted after the scene load, as the EKG does)."""
    wait_for_rewrite(stack.db_url, timeout_s=120)
    assert stack.database is not None
    stack.database.kill()
    restarted = EmbeddedFalkorDB(stack.db_port, stack.data_dir)
    start = time.perf_counter()
    restarted.start(timeout_s=600)
    elapsed = time.perf_counter() - start
    stack.database = restarted
    return elapsed


def run_size(nodes: int, args: argparse.Namespace) -> dict[str, Any]:
    rng = random.Random(nodes)
    doc = synthetic_document(nodes)
    with tempfile.TemporaryDirectory() as tmp:
        stack = Stack(
            port_base=free_port_base(), db_port=free_port(), data_dir=Path(tmp), scene=None
        )
        stack.start()
        try:
            with httpx.Client(base_url=stack.url("ekg"), timeout=300.0) as client:
                t = time.perf_counter()
                loaded = client.post("/ekg/scene", json={"document": doc})
                loaded.raise_for_status()
                load_s = time.perf_counter() - t
                info = loaded.json()
                objects = len(doc["objects"])
                result: dict[str, Any] = {
                    "nodes": info["nodes"],
                    "edges": info["edges"],
                    "scene_load_s": load_s,
                    "subgraph": bench_subgraph(client, stack.db_url, objects, args.samples, rng),
                    "ingest": bench_ingest(client, objects, args.observations, 1000, rng),
                    "critical": bench_critical(
                        client, len([loc for loc in doc["locations"] if loc["kind"] == "room"]), 200
                    ),
                }
            result["restart_s"] = bench_restart(stack)
        finally:
            stack.stop()
    return result


def main() -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--sizes", default="1000,10000,100000")
    parser.add_argument("--samples", type=int, default=300, help="subgraph requests per size")
    parser.add_argument(
        "--observations", type=int, default=50_000, help="ingest observations per size"
    )
    parser.add_argument("--out", type=Path, default=RESULTS)
    args = parser.parse_args()
    sizes = [int(s) for s in args.sizes.split(",")]
    machine = machine_info()
    cores, python = machine["cores"], machine["python"]
    print(
        f"safeplan EKG benchmark: {cores} cores, Python {python}, {machine['platform']}, "
        f"calibration loop {machine['cpu_calibration_s']:.3f} s"
    )
    runs = []
    for nodes in sizes:
        print(f"  {nodes:>7} nodes ...", flush=True)
        runs.append(run_size(nodes, args))
    header = (
        f"{'nodes':>7} {'edges':>7} | {'ingest applied/s':>16} {'accepted/s':>10} | "
        f"{'critical p50':>12} | {'subgraph p50':>12} {'p95':>7} {'httpx':>7} "
        f"{'raw p50':>8} {'x raw':>6} {'bare':>7} {'x bare':>6} {'size':>5} | {'restart':>8}"
    )
    print(header)
    print("-" * len(header))
    for r in runs:
        s, i, c = r["subgraph"], r["ingest"], r["critical"]
        print(
            f"{r['nodes']:>7} {r['edges']:>7} | "
            f"{i['applied_per_s']:>16,.0f} {i['accepted_per_s']:>10,.0f} | "
            f"{c['p50_ms']:>10.2f}ms | "
            f"{s['p50_ms']:>10.2f}ms {s['p95_ms']:>5.2f}ms {s['httpx_p50_ms']:>5.2f}ms "
            f"{s['raw_p50_ms']:>6.2f}ms "
            f"{s['vs_raw_p50']:>6.2f} {s['bare_p50_ms']:>5.2f}ms {s['vs_bare_p50']:>6.2f} "
            f"{s['nodes_p50']:>5.0f} | {r['restart_s'] * 1000:>6.0f}ms"
        )
    ten_k = next((r for r in runs if 9000 <= r["nodes"] <= 11000), None)
    verdicts = {
        "ingest_per_s >= 5000": all(
            r["ingest"]["applied_per_s"] >= TARGETS["ingest_per_s"] for r in runs
        ),
    }
    if ten_k:
        verdicts["subgraph p50 < 5 ms at 10k"] = (
            ten_k["subgraph"]["p50_ms"] < TARGETS["subgraph_p50_ms_10k"]
        )
        verdicts["subgraph <= 2x raw at 10k"] = (
            ten_k["subgraph"]["vs_raw_p50"] <= TARGETS["subgraph_vs_raw"]
        )
    finish(args.out, machine, TARGETS, verdicts, runs=runs)
    return 0


if __name__ == "__main__":
    sys.exit(main())
