"""Fixtures shared by every test: real embedded FalkorDB and real service processes."""

from __future__ import annotations

import contextlib
import os
import uuid
from collections.abc import AsyncIterator, Iterator
from pathlib import Path

import pytest
import redis.asyncio as aioredis

from services.ekg.client import EKGClient
from services.ekg.events import EventBus
from services.ekg.ingest import Ingestor
from services.ekg.store import GraphStore
from services.ekg.store.embedded import EmbeddedFalkorDB
from services.settings import Settings
from services.stack import SERVICES, ServiceProcess, Stack, free_port, free_port_base


@pytest.fixture(scope="session")
def falkordb(tmp_path_factory: pytest.TempPathFactory) -> Iterator[EmbeddedFalkorDB]:
    """A real embedded FalkorDB on its own port and directory, for store-level tests."""
    db = EmbeddedFalkorDB(free_port(), tmp_path_factory.mktemp("falkordb"))
    with db:
        yield db


def hermetic_environ() -> dict[str, str]:
    """This process's environment without the developer's `SAFEPLAN_*` settings: a test
    stack gets exactly the settings its test gives it."""
    return {k: v for k, v in os.environ.items() if not k.startswith("SAFEPLAN_")}


def start_stack(data_dir: Path, **kwargs: object) -> Stack:
    kwargs.setdefault("base_env", hermetic_environ())
    return Stack(
        port_base=free_port_base(),
        db_port=free_port(),
        data_dir=data_dir,
        **kwargs,  # type: ignore[arg-type]
    ).start()


@pytest.fixture(scope="session")
def stack(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Stack]:
    """The embedded stack (database + every service) with the home scene, for the session."""
    running = start_stack(tmp_path_factory.mktemp("stack"), scene="home")
    try:
        yield running
    finally:
        running.stop()


@pytest.fixture
def ekg_url(stack: Stack) -> str:
    return stack.url("ekg")


@pytest.fixture
async def ekg(ekg_url: str) -> AsyncIterator[EKGClient]:
    async with EKGClient(ekg_url, timeout_s=30.0) as client:
        yield client


@pytest.fixture
async def home(ekg: EKGClient) -> EKGClient:
    """The EKG with a freshly loaded home scene."""
    await ekg.load_scene("home")
    return ekg


@pytest.fixture
def sensor() -> str:
    """A sensor id no other test uses, so (sensor_id, seq) never collide across tests."""
    return f"/test/{uuid.uuid4().hex[:12]}"


def ingestor_for(store: GraphStore, redis: aioredis.Redis) -> Ingestor:
    """The EKG's ingest in this process, on a real store and Redis, under a key prefix
    of its own (default settings, no `.env`)."""
    prefix = f"safeplan:{uuid.uuid4().hex[:6]}:"
    settings = Settings(_env_file=None)  # type: ignore[call-arg]
    return Ingestor(store, redis, EventBus(redis, prefix, 1000), settings, prefix)


@contextlib.asynccontextmanager
async def ingest_on(store: GraphStore, redis_url: str) -> AsyncIterator[Ingestor]:
    """`ingestor_for` with a Redis connection of its own, closed afterwards."""
    redis = aioredis.Redis.from_url(redis_url, decode_responses=True)
    try:
        yield ingestor_for(store, redis)
    finally:
        await redis.aclose()


@contextlib.contextmanager
def running_service(name: str, env: dict[str, str], log: Path) -> Iterator[ServiceProcess]:
    """One service (`SERVICES[name]`) as its own process on a free port, ready, stopped
    afterwards; `env` is its whole environment."""
    process = ServiceProcess(name, SERVICES[name].app, free_port(), env, log)
    process.start()
    try:
        process.wait_ready()
        yield process
    finally:
        process.stop()
