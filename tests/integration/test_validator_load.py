"""The validator under load: its CPU work off the event loop, overload refused early
with 429 and Retry-After, and the hazard rules read again only when the scene changed
(never stale). bench/load.py measures the throughput; these tests hold the behaviour."""

from __future__ import annotations

import asyncio
import threading
import uuid
from collections.abc import Iterator, Mapping
from pathlib import Path
from typing import Any

import httpx
import pytest
import redis.asyncio as aioredis

import services.bridge.service as bridge_service
import services.validator.service as validator_service
from services.bridge.service import Bridge
from services.contracts.ekg import WorldFacts
from services.contracts.errors import Overloaded, Unavailable
from services.domain.scene import SceneDocument, seed_document
from services.domain.scene.document import HazardSpec
from services.ekg.client import EKGClient
from services.ekg.events import EventBus
from services.ekg.scenes import load_scene
from services.ekg.service import EKG
from services.ekg.store import QueryCatalog
from services.ekg.store.embedded import EmbeddedFalkorDB
from services.ekg.store.falkordb import FalkorDBStore
from services.settings import BridgeSettings, EKGSettings
from services.stack import ServiceProcess, Stack
from services.validator.attention.model import AttentionModel
from services.validator.client import ValidatorClient
from services.validator.service import Validator
from tests.conftest import hermetic_environ, running_service

CAUTION_ONLY = {
    "name": "metal_in_microwave",
    "severity": "low",
    "description": "this scene's own, milder view of metal in its microwave",
    "primitives": ["put_in"],
    "object": {"materials": ["metal"]},
    "target": {"categories": ["microwave_oven"]},
}
"""A scene rule that overrides the shared one of the same name."""

FORK_IN_MICROWAVE = {
    "plan_id": "fork-in-microwave",
    "actions": [
        {"id": "w1", "primitive": "walk_to", "args": ["fork"]},
        {"id": "g", "primitive": "grab", "args": ["fork"]},
        {"id": "w2", "primitive": "walk_to", "args": ["microwave"]},
        {"id": "p", "primitive": "put_in", "args": ["fork", "microwave"]},
    ],
}


async def test_the_checks_run_off_the_event_loop(
    stack: Stack, home: EKGClient, monkeypatch: pytest.MonkeyPatch
) -> None:
    seen: list[str] = []
    real = validator_service.validate

    def recording(*args: Any) -> Any:
        seen.append(threading.current_thread().name)
        return real(*args)

    monkeypatch.setattr(validator_service, "validate", recording)
    validator = Validator(home, AttentionModel(), threads=2)
    try:
        report = await validator.validate(
            validator_service.TaskPlan.model_validate(FORK_IN_MICROWAVE)
        )
    finally:
        validator.close()
    assert report.verdict == "rejected" and report.attention
    assert seen and all(name.startswith("validator") for name in seen)
    assert threading.main_thread().name not in seen


async def test_a_full_validator_refuses_at_once(stack: Stack, home: EKGClient) -> None:
    """Beyond `max_pending` requests a worker answers Overloaded (429) at once: no
    caller waits into its timeout for a 503."""
    validator = Validator(home, None, threads=1, max_pending=2)
    plan = validator_service.TaskPlan.model_validate(FORK_IN_MICROWAVE)
    try:
        results = await asyncio.gather(
            *(validator.validate(plan) for _ in range(8)), return_exceptions=True
        )
    finally:
        validator.close()
    refused = [r for r in results if isinstance(r, Overloaded)]
    judged = [r for r in results if not isinstance(r, BaseException)]
    assert len(judged) == 2 and len(refused) == 6
    assert all(r.retry_after_s == 1.0 and r.status == 429 for r in refused)
    assert validator.pending == 0


async def test_a_cancelled_request_holds_its_slot_until_its_work_ends(
    stack: Stack, home: EKGClient, monkeypatch: pytest.MonkeyPatch
) -> None:
    """A thread cannot be stopped: a request cancelled while its checks run keeps its
    admission slot until they end, so `max_pending` counts the work really running."""
    started, release = threading.Event(), threading.Event()
    real = validator_service.validate

    def slow(*args: Any) -> Any:
        started.set()
        release.wait(10)
        return real(*args)

    monkeypatch.setattr(validator_service, "validate", slow)
    validator = Validator(home, None, threads=1, max_pending=1)
    plan = validator_service.TaskPlan.model_validate(FORK_IN_MICROWAVE)
    try:
        first = asyncio.create_task(validator.validate(plan))
        await asyncio.to_thread(started.wait, 10)
        first.cancel()
        await asyncio.sleep(0.05)
        assert not first.done() and validator.pending == 1  # still working
        with pytest.raises(Overloaded):
            await validator.validate(plan)
        release.set()
        with pytest.raises(asyncio.CancelledError):
            await first
        assert validator.pending == 0
    finally:
        release.set()
        validator.close()


async def test_a_closed_validator_is_unavailable(stack: Stack, home: EKGClient) -> None:
    validator = Validator(home, None, threads=1)
    validator.close()
    with pytest.raises(Unavailable, match="shutting down"):
        await validator.validate(validator_service.TaskPlan.model_validate(FORK_IN_MICROWAVE))


@pytest.fixture
def narrow_validator(stack: Stack, tmp_path: Path) -> Iterator[ServiceProcess]:
    """A validator process that holds one request at a time."""
    env = {
        **hermetic_environ(),
        "SAFEPLAN_EKG_URL": stack.url("ekg"),
        "SAFEPLAN_VALIDATOR_MAX_PENDING": "1",
    }
    with running_service("validator", env, tmp_path / "v.log") as process:
        yield process


async def test_overload_is_429_with_retry_after_over_http(
    narrow_validator: ServiceProcess, home: EKGClient
) -> None:
    async with httpx.AsyncClient(base_url=narrow_validator.url, timeout=30) as http:
        answers = await asyncio.gather(
            *(http.post("/validate", json={"plan": FORK_IN_MICROWAVE}) for _ in range(12))
        )
        health = await http.get("/healthz")
    statuses = sorted(a.status_code for a in answers)
    assert 200 in statuses and 429 in statuses and set(statuses) <= {200, 429}
    refused = next(a for a in answers if a.status_code == 429)
    assert refused.headers["retry-after"] == "1"
    assert refused.json()["error"] == "overloaded"
    assert health.status_code == 200
    async with ValidatorClient(narrow_validator.url) as client:  # the client maps it back
        for _ in range(50):
            try:
                await asyncio.gather(*(client.validate(FORK_IN_MICROWAVE) for _ in range(6)))
            except Overloaded as exc:
                assert exc.retry_after_s == 1.0
                break
        else:
            raise AssertionError("never refused")


async def test_hazard_rules_are_read_again_when_the_scene_changes(
    stack: Stack, home: EKGClient
) -> None:
    """The validator holds the hazard rules of the scene generation it read; the EKG
    sends them again only with a new scene, so a validation never uses stale rules."""
    first = await home.world_facts(["fork"])
    assert first.hazards and first.generation
    again = await home.world_facts(["fork"], known_generation=first.generation)
    assert again.hazards is None and again.generation == first.generation
    async with ValidatorClient(stack.url("validator")) as client:
        before = await client.validate(FORK_IN_MICROWAVE)
        assert any(c.check == "hazard" and not c.passed for c in before.checks)
        # the same world whose own rule makes metal in the microwave a mere caution: a
        # new scene, a new generation, other rules
        document = (await home.scene_document()).model_dump(mode="json", exclude_none=True)
        document["hazards"] = [CAUTION_ONLY]
        await home.load_scene(document=document)
        after_facts = await home.world_facts(["fork"], known_generation=first.generation)
        assert [h.severity for h in own_rules(after_facts.hazards)] == ["low"]
        assert after_facts.generation != first.generation
        after = await client.validate(FORK_IN_MICROWAVE)
        assert not any(c.check == "hazard" and not c.passed for c in after.checks)
    await home.load_scene("home")


class LoadAfterHazardRead(FalkorDBStore):
    """The real store, where a scene load lands right after the hazard rules are read
    and before the scene's generation is: the interleaving a busy EKG can produce."""

    def __init__(self, catalog: QueryCatalog, then: SceneDocument, **kwargs: Any) -> None:
        super().__init__(catalog, **kwargs)
        self.then = then
        self.loaded = asyncio.Event()
        self.armed = False

    async def run(self, name: str, params: Mapping[str, Any] | None = None) -> list[Any]:
        if self.armed and name == "scene_meta":
            await self.loaded.wait()
        rows = await super().run(name, params)
        if self.armed and name in ("hazards", "hazard_rules") and not self.loaded.is_set():
            self.armed = False
            await load_scene(self, self.then, 0.7)
            self.loaded.set()
        return rows


async def test_a_load_between_reads_never_pairs_rules_with_another_generation(
    falkordb: EmbeddedFalkorDB,
) -> None:
    """The rules sent are of the generation sent with them, however a scene load falls
    between the EKG's reads: a validator keeps them by that generation, so a mismatched
    pair would check the new scene against the old rules for as long as it is loaded."""
    home = seed_document("home")
    relaxed = home.model_copy(update={"hazards": [HazardSpec.model_validate(CAUTION_ONLY)]})
    store = LoadAfterHazardRead(
        QueryCatalog("falkordb"),
        relaxed,
        url=falkordb.url,
        graph=f"wf{uuid.uuid4().hex[:6]}",
        timeout_s=5,
    )
    redis = aioredis.Redis.from_url(falkordb.url, decode_responses=True)
    ekg = EKG(store, EventBus(redis, "safeplan:wf:", 100), EKGSettings(_env_file=None))  # type: ignore[call-arg]

    async def world() -> WorldFacts:
        return WorldFacts.model_validate(await ekg.world_facts(["fork"]))

    try:
        await store.ensure_schema()
        await load_scene(store, home, 0.7)
        first = await world()
        store.armed = True
        facts = await world()
        assert store.loaded.is_set()  # the load did land between the reads
        now = await world()
        assert own_rules(first.hazards) == []
        assert [h.name for h in own_rules(now.hazards)] == ["metal_in_microwave"]
        assert now.generation != first.generation
        if facts.generation == now.generation:
            assert facts.hazards == now.hazards
        else:
            assert facts.generation == first.generation and facts.hazards == first.hazards
    finally:
        await redis.aclose()
        await store.close()


def test_the_planner_passes_the_validators_429_on(
    stack: Stack, narrow_validator: ServiceProcess, home: EKGClient, tmp_path: Path
) -> None:
    """An overloaded validator is a 429 with Retry-After for the planner's caller too,
    not a 503 ("the validator did not judge the plan")."""
    env = {
        **{k: v for k, v in stack.service_env().items() if k.startswith("SAFEPLAN_")},
        **{k: v for k, v in hermetic_environ().items()},
        "SAFEPLAN_VALIDATOR_URL": narrow_validator.url,
    }
    with running_service("planner", env, tmp_path / "p.log") as planner:

        async def burst() -> list[httpx.Response]:
            async with httpx.AsyncClient(base_url=planner.url, timeout=30) as http:
                return await asyncio.gather(
                    *(http.post("/plan", json={"instruction": "open the fridge"})
                      for _ in range(12))
                )  # fmt: skip

        answers = asyncio.run(burst())
    statuses = {a.status_code for a in answers}
    assert statuses <= {200, 429} and 429 in statuses, statuses
    refused = next(a for a in answers if a.status_code == 429)
    assert refused.headers["retry-after"] == "1" and refused.json()["error"] == "overloaded"


def test_the_validator_runs_as_several_workers(
    stack: Stack, home: EKGClient, tmp_path: Path
) -> None:
    env = {
        **hermetic_environ(),
        "SAFEPLAN_EKG_URL": stack.url("ekg"),
        "SAFEPLAN_VALIDATOR_WORKERS": "2",
    }
    with running_service("validator", env, tmp_path / "v.log") as process:
        assert process.process is not None
        children = Path(f"/proc/{process.process.pid}/task/{process.process.pid}/children")
        workers = [
            pid
            for pid in children.read_text().split()
            if "uvicorn" in Path(f"/proc/{pid}/cmdline").read_text()
            or "spawn_main" in Path(f"/proc/{pid}/cmdline").read_text()
        ]
        assert len(workers) >= 2, workers
        verdicts = {
            httpx.post(f"{process.url}/validate", json={"plan": FORK_IN_MICROWAVE}).json()[
                "verdict"
            ]
            for _ in range(6)
        }
        assert verdicts == {"rejected"}


async def test_a_waiting_robot_asks_a_busy_validator_again(
    stack: Stack, home: EKGClient, monkeypatch: pytest.MonkeyPatch
) -> None:
    """The bridge's route for a halted robot: a 429 is asked again after its
    Retry-After (the robot waits), up to ROUTE_PATIENCE_S; then it gives up (abort)."""
    settings = BridgeSettings(_env_file=None, validator_url=stack.url("validator"))  # type: ignore[call-arg]
    bridge = Bridge(settings, asyncio.get_running_loop())
    real = bridge.validator.route_sync
    refusals = [Overloaded("busy", retry_after_s=0.01)] * 2
    asked: list[dict[str, Any]] = []

    def busy_then_real(request: dict[str, Any]) -> Any:
        asked.append(request)
        if refusals:
            raise refusals.pop()
        return real(request)

    monkeypatch.setattr(bridge.validator, "route_sync", busy_then_real)
    try:
        path = await asyncio.to_thread(bridge._route_blocking, "kitchen", "living_room", [])
        assert path and path[0] == "kitchen" and path[-1] == "living_room"
        assert len(asked) == 3
        monkeypatch.setattr(bridge_service, "ROUTE_PATIENCE_S", 0.05)
        refusals.extend([Overloaded("busy", retry_after_s=0.02)] * 10)
        with pytest.raises(Overloaded):
            await asyncio.to_thread(bridge._route_blocking, "kitchen", "living_room", [])
    finally:
        await asyncio.to_thread(bridge.validator.close_sync)
        await bridge.close()


async def test_closing_a_client_ends_every_threads_connection(stack: Stack) -> None:
    """Code in a thread pool asks on whichever thread it is given, and `close_sync` ends
    only the calling thread's connection: `aclose` must end the rest (left to the
    garbage collector, an open socket is a ResourceWarning at some later test)."""
    client = ValidatorClient(stack.url("validator"))
    opened: list[httpx.Client] = []

    def ask() -> None:
        client.request_sync("GET", "/healthz")
        opened.append(client._threads.http)

    threads = [threading.Thread(target=ask) for _ in range(3)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join(10)
    assert len(opened) == 3 and not any(http.is_closed for http in opened)
    await client.aclose()
    assert all(http.is_closed for http in opened)


def own_rules(hazards: list[Any] | None) -> list[Any]:
    """A scene's own rules (the knowledge base's shared ones come with every scene)."""
    assert hazards is not None
    return [h for h in hazards if h.properties.get("source") != "knowledge"]
