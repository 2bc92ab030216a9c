"""Bridge benchmark: bag replay throughput, simulation speed, obstacle-to-halt latency.

- replay: a ROS 2 (mcap) bag of the sample story repeated (~10k messages) replayed at
  `rate: 0` through `POST /bridge/replays` into the real EKG: messages/s and
  observations/s, and the same bag read and converted without the EKG;
- simulation: the paper's mug plan in PyBullet in this process (no HTTP): physics
  steps/s, control steps/s and the real-time factor; and through the service;
- halt and reroute: a robot driving from the kitchen to the living room gets an
  obstacle in the kitchen - dining room corridor, (a) injected through
  `POST /bridge/executions/{id}/obstacles` and (b) seen by someone else and posted to
  the EKG (the bridge hears the critical change event). Server-side figures from the
  execution's `reroutes[]`: to the halt, to the validator's new room route (the
  decision) and to the new path on the floor; for (b) measured from the moment the
  observation is posted to the EKG, so the EKG's own latency is in them.

- telemetry memory: rounds of 500 telemetry WebSockets (half following a finished
  execution's events, half the live feed) against the bridge: its resident memory
  after each round. A leak grows every round alike; allocator high water levels off.

Run: `make bench` or `python bench/bridge.py [--runs N]`. Prints a summary with the
core count and writes bench/results/bridge.json. Target: the decision p50 < 20 ms
(the paper reroutes in 0.5 s).
"""

from __future__ import annotations

import argparse
import asyncio
import json
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

import httpx
from websockets.sync.client import connect

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from bench.report import finish, machine_info, percentile  # noqa: E402
from services.bridge.messages import Context, to_observation, typestore  # noqa: E402
from services.bridge.samplebag import messages, story_of  # noqa: E402
from services.stack import Stack, free_port, free_port_base  # noqa: E402

RESULTS = ROOT / "bench" / "results" / "bridge.json"
TARGETS = {"decision_p50_ms": 20.0}
DRIVE = {
    "plan_id": "bench-drive",
    "actions": [{"id": "walk_to_1", "primitive": "walk_to", "args": ["living_room"]}],
}


def big_bag(folder: Path, copies: int) -> tuple[Path, int]:
    """The sample story `copies` times over, back to back, in one ROS 2 mcap bag."""
    from rosbags.rosbag2 import StoragePlugin, Writer

    store = typestore("ros2")
    story = story_of("home")
    path = folder / "big_bag"
    count = 0
    with Writer(path, version=9, storage_plugin=StoragePlugin.MCAP) as writer:
        conns: dict[str, Any] = {}
        t0 = time.time() - copies * 13.0
        for k in range(copies):
            for topic, msgtype, stamp, msg in messages(story, "ros2", t0 + k * 13.0):
                if topic not in conns:
                    conns[topic] = writer.add_connection(topic, msgtype, typestore=store)
                writer.write(conns[topic], int(stamp * 1e9), store.serialize_cdr(msg, msgtype))
                count += 1
    return path, count


def read_only(bag: Path) -> float:
    """Messages/s read and converted, no EKG."""
    from rosbags.highlevel import AnyReader

    start = time.perf_counter()
    n = 0
    with AnyReader([bag], default_typestore=typestore("ros2")) as reader:
        for i, (conn, _stamp, raw) in enumerate(reader.messages()):
            msg = reader.deserialize(raw, conn.msgtype)
            to_observation(conn.msgtype, msg, conn.topic, i, Context(robot="robot_1"))
            n += 1
    return n / (time.perf_counter() - start)


def replay(bridge: httpx.Client, bag: Path) -> dict[str, Any]:
    replay_id = bridge.post("/bridge/replays", json={"bag": str(bag), "rate": 0}).json()[
        "replay_id"
    ]
    while True:
        status = bridge.get(f"/bridge/replays/{replay_id}").json()
        if status["state"] != "running":
            break
        time.sleep(0.05)
    wall = status["finished_at"] - status["started_at"]
    return {
        "state": status["state"],
        "messages": status["messages_sent"],
        "observations": status["observations_sent"],
        "wall_s": round(wall, 3),
        "messages_per_s": round(status["messages_sent"] / wall, 1),
        "observations_per_s": round(status["observations_sent"] / wall, 1),
    }


def simulate() -> dict[str, Any]:
    """The mug plan in this process: what PyBullet and the monitor cost."""
    from tests.unit.test_sim import act, run

    ex, world, _ = run(
        [
            act(1, "walk_to", "mug"),
            act(2, "find", "mug"),
            act(3, "grab", "mug", force_n=5.15),
            act(4, "walk_to", "serving_tray"),
            act(5, "put_on", "mug", "serving_tray"),
        ]
    )
    world.close()
    m = ex.metrics
    return {
        "state": ex.state,
        "simulated_s": round(m["duration_s"], 2),
        "wall_s": round(m["wall_s"], 3),
        "physics_steps_per_s": round(m["steps"] / m["wall_s"], 0),
        "control_steps_per_s": round(m["steps"] / 4 / m["wall_s"], 0),
        "real_time_factor": round(m["duration_s"] / m["wall_s"], 1),
    }


def one_reroute(
    stack: Stack, bridge: httpx.Client, ekg: httpx.Client, k: int, via_ekg: bool
) -> dict[str, Any] | None:
    ekg.post("/ekg/scene", json={"name": "home"}).raise_for_status()
    started = bridge.post("/bridge/executions", json={"plan": DRIVE, "time_scale": 2})
    execution_id = started.json()["execution_id"]
    url = stack.url("bridge").replace("http://", "ws://")
    posted_at = None
    with connect(f"{url}/bridge/telemetry?execution_id={execution_id}") as socket:
        for raw in socket:
            message = json.loads(raw)
            data = message["data"]
            if (
                posted_at is None
                and message["type"] == "state"
                and data["robot"]["velocity_mps"] > 0.1
            ):
                posted_at = time.time()
                name = f"bench_obstacle_{k}"
                if via_ekg:
                    ekg.post(
                        "/ekg/observations",
                        json={
                            "observations": [
                                {
                                    "sensor_id": "/bench/perception",
                                    "seq": int(posted_at * 1e6),
                                    "stamp": posted_at,
                                    "kind": "obstacle",
                                    "entity": name,
                                    "attributes": {
                                        "between": ["kitchen", "dining_room"],
                                        "radius_m": 0.3,
                                    },
                                }
                            ]
                        },
                    ).raise_for_status()
                else:
                    bridge.post(
                        f"/bridge/executions/{execution_id}/obstacles",
                        json={"between": ["kitchen", "dining_room"], "radius_m": 0.3, "name": name},
                    ).raise_for_status()
            if message["type"] in ("reroute", "abort"):
                break
    status = bridge.delete(f"/bridge/executions/{execution_id}").json()
    if not status["reroutes"] or posted_at is None:
        return None
    entry = status["reroutes"][0]
    if via_ekg:  # from the post to the EKG, across processes on one machine's clock
        return {
            "halt_ms": (entry["halted_at"] - posted_at) * 1000,
            "decision_ms": ((entry["decided_at"] or entry["halted_at"]) - posted_at) * 1000,
            "path_ms": entry["path_ms"]
            - entry["decision_ms"]
            + ((entry["decided_at"] or entry["halted_at"]) - posted_at) * 1000,
            "new_path": entry["new_path"],
        }
    return {
        "halt_ms": entry["halt_ms"],
        "decision_ms": entry["decision_ms"],
        "path_ms": entry["path_ms"],
        "new_path": entry["new_path"],
    }


def summary(samples: list[dict[str, Any]]) -> dict[str, Any]:
    out: dict[str, Any] = {"runs": len(samples)}
    for key in ("halt_ms", "decision_ms", "path_ms"):
        values = [s[key] for s in samples]
        out[f"{key}_p50"] = round(percentile(values, 0.5), 2)
        out[f"{key}_p95"] = round(percentile(values, 0.95), 2)
    out["rerouted"] = sum(
        1 for s in samples if s["new_path"] == ["kitchen", "hallway", "living_room"]
    )
    return out


def rss_mb(pid: int) -> float:
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1]) / 1024
    raise RuntimeError(f"no VmRSS for pid {pid}")


def telemetry_memory(stack: Stack, bridge: httpx.Client, rounds: int, sockets: int) -> Any:
    """The bridge's RSS after each round of `sockets` telemetry WebSockets."""
    from websockets.asyncio.client import connect as aconnect

    process = stack.processes["bridge"].process
    assert process is not None
    plan = {"plan_id": "bench-telemetry", "actions": DRIVE["actions"]}
    execution_id = bridge.post("/bridge/executions", json={"plan": plan, "time_scale": 0}).json()[
        "execution_id"
    ]
    while bridge.get(f"/bridge/executions/{execution_id}").json()["state"] == "running":
        time.sleep(0.1)
    base = stack.url("bridge").replace("http://", "ws://") + "/bridge/telemetry"

    async def one_round() -> None:
        gate = asyncio.Semaphore(200)

        async def one(i: int) -> None:
            async with gate:
                url = f"{base}?execution_id={execution_id}" if i % 2 else base
                async with aconnect(url, open_timeout=120) as socket:
                    if i % 2:
                        async for _ in socket:  # the events so far, then 1000
                            pass
                    else:
                        await asyncio.sleep(0.2)

        await asyncio.gather(*(one(i) for i in range(sockets)))

    before = rss_mb(process.pid)
    after = []
    for _ in range(rounds):
        asyncio.run(one_round())
        time.sleep(1.0)
        after.append(round(rss_mb(process.pid), 1))
    half = rounds // 2
    return {
        "sockets_per_round": sockets,
        "rss_mb_before": round(before, 1),
        "rss_mb_after_each_round": after,
        "growth_first_half_mb": round(after[half - 1] - before, 1),
        "growth_second_half_mb": round(after[-1] - after[half - 1], 1),
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=15, help="reroutes per source")
    parser.add_argument("--copies", type=int, default=30, help="story copies in the big bag")
    parser.add_argument("--memory-rounds", type=int, default=10, help="telemetry rounds")
    args = parser.parse_args()
    machine = machine_info()
    print(f"bridge benchmark on {machine['cores']} cores")
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        bag, count = big_bag(folder, args.copies)
        offline = read_only(bag)
        stack = Stack(
            port_base=free_port_base(), db_port=free_port(), data_dir=folder / "data"
        ).start()
        try:
            with (
                httpx.Client(base_url=stack.url("bridge"), timeout=120) as bridge,
                httpx.Client(base_url=stack.url("ekg"), timeout=60) as ekg,
            ):
                replayed = replay(bridge, bag)
                print(
                    f"replay: {replayed['messages']} messages in {replayed['wall_s']} s: "
                    f"{replayed['messages_per_s']:.0f} messages/s, "
                    f"{replayed['observations_per_s']:.0f} observations/s into the EKG "
                    f"(read and convert only: {offline:.0f} messages/s)"
                )
                sim = simulate()
                print(
                    f"simulation: {sim['physics_steps_per_s']:.0f} physics steps/s, "
                    f"{sim['control_steps_per_s']:.0f} monitored control steps/s, "
                    f"{sim['real_time_factor']}x real time ({sim['state']})"
                )
                results: dict[str, Any] = {}
                for source, via_ekg in (("injected", False), ("ekg_event", True)):
                    samples = []
                    for k in range(args.runs):
                        sample = one_reroute(
                            stack, bridge, ekg, k + (1000 if via_ekg else 0), via_ekg
                        )
                        if sample is not None:
                            samples.append(sample)
                    results[source] = summary(samples)
                    r = results[source]
                    print(
                        f"{source}: halt p50 {r['halt_ms_p50']} / p95 {r['halt_ms_p95']} ms, "
                        f"new route p50 {r['decision_ms_p50']} / p95 {r['decision_ms_p95']} ms, "
                        f"new path p50 {r['path_ms_p50']} / p95 {r['path_ms_p95']} ms "
                        f"({r['rerouted']}/{r['runs']} rerouted via the hallway)"
                    )
                memory = telemetry_memory(stack, bridge, args.memory_rounds, 500)
                print(
                    f"telemetry memory: {memory['rss_mb_before']} MB, then after each round of "
                    f"{memory['sockets_per_round']} sockets {memory['rss_mb_after_each_round']} "
                    f"MB (first half +{memory['growth_first_half_mb']} MB, second half "
                    f"+{memory['growth_second_half_mb']} MB)"
                )
        finally:
            stack.stop()
    decision = results["injected"]["decision_ms_p50"]
    finish(
        RESULTS,
        machine,
        TARGETS,
        {"decision_p50_ms": decision < TARGETS["decision_p50_ms"]},
        replay={**replayed, "bag_messages": count, "read_convert_messages_per_s": round(offline)},
        simulation=sim,
        reroute=results,
        telemetry_memory=memory,
    )


if __name__ == "__main__":
    main()
