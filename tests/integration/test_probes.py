"""Readiness and supervision: `/readyz` only once the world is loaded, and a stack
that notices a dead child, restarts it and says so in every `/healthz`."""

from __future__ import annotations

import os
import signal
import time
from collections.abc import Callable, Iterator
from pathlib import Path

import httpx
import pytest

from services.ekg.store.embedded import EmbeddedFalkorDB
from services.stack import SERVICES, ServiceProcess, Stack, free_port
from tests.conftest import hermetic_environ, start_stack


def eventually(check: Callable[[], bool], timeout_s: float = 60.0) -> None:
    deadline = time.monotonic() + timeout_s
    while not check():
        assert time.monotonic() < deadline, "not within the time allowed"
        time.sleep(0.1)


def status_of(url: str) -> int:
    try:
        return httpx.get(url, timeout=2).status_code
    except httpx.HTTPError:
        return 0


@pytest.fixture
def late_database(tmp_path: Path) -> Iterator[tuple[ServiceProcess, ServiceProcess, int]]:
    """An EKG (and a validator on it) started before its database exists."""
    db_port = free_port()
    env = {
        **hermetic_environ(),
        "SAFEPLAN_FALKORDB_URL": f"redis://127.0.0.1:{db_port}",
        "SAFEPLAN_EMBEDDED_DB": "false",
        "SAFEPLAN_SCENE": "home",
    }
    ekg = ServiceProcess("ekg", SERVICES["ekg"].app, free_port(), env, tmp_path / "ekg.log")
    env["SAFEPLAN_EKG_URL"] = ekg.url
    validator = ServiceProcess(
        "validator", SERVICES["validator"].app, free_port(), env, tmp_path / "v.log"
    )
    ekg.start()
    validator.start()
    try:
        yield ekg, validator, db_port
    finally:
        validator.stop()
        ekg.stop()


def test_readyz_waits_for_the_scene(
    late_database: tuple[ServiceProcess, ServiceProcess, int], tmp_path: Path
) -> None:
    """`/healthz` answers before the scene is loaded; `/readyz` says 503 until it is,
    and the services that need the EKG follow it."""
    ekg, validator, db_port = late_database
    eventually(lambda: status_of(f"{ekg.url}/healthz") == 503)  # up, its store is not
    not_ready = httpx.get(f"{ekg.url}/readyz")
    assert not_ready.status_code == 503
    assert not_ready.json()["status"] == "not_ready"
    assert "not loaded yet" in not_ready.json()["checks"]["scene"]
    eventually(lambda: status_of(f"{validator.url}/healthz") in (200, 503))
    assert status_of(f"{validator.url}/readyz") == 503
    with EmbeddedFalkorDB(db_port, tmp_path / "db"):
        eventually(lambda: status_of(f"{ekg.url}/readyz") == 200)
        scene = httpx.get(f"{ekg.url}/ekg/scene").json()
        assert scene["scene"] == "home" and scene["nodes"] > 100  # ready: the world is in
        eventually(lambda: status_of(f"{validator.url}/readyz") == 200)
        ready = httpx.get(f"{validator.url}/readyz").json()
        assert ready == {"status": "ready", "checks": {"ekg": "ok"}}


def test_every_service_has_readyz(stack: Stack) -> None:
    for service in SERVICES:
        body = httpx.get(f"{stack.url(service)}/readyz").json()
        assert body["status"] == "ready", (service, body)
        assert body["checks"] and set(body["checks"].values()) == {"ok"}


@pytest.fixture
def supervised(tmp_path: Path) -> Iterator[Stack]:
    stack = start_stack(tmp_path, scene="home", services=["ekg", "validator"], supervise=True)
    try:
        yield stack
    finally:
        stack.stop()


def test_the_stack_restarts_a_dead_child_and_says_so(supervised: Stack) -> None:
    ekg = supervised.processes["ekg"]
    assert ekg.process is not None
    first_pid = ekg.process.pid
    os.kill(first_pid, signal.SIGKILL)

    def ekg_restarted() -> bool:
        try:
            body = httpx.get(f"{supervised.url('validator')}/healthz", timeout=2).json()
        except httpx.HTTPError:
            return False
        child = (body.get("supervisor") or {}).get("children", {}).get("ekg", {})
        return child.get("restarts") == 1 and child.get("state") == "running"

    eventually(ekg_restarted)
    health = httpx.get(f"{supervised.url('ekg')}/healthz").json()
    assert health["status"] == "ok" and health["scene"] == "home"
    child = health["supervisor"]["children"]["ekg"]
    assert child["last_exit_code"] == -9 and child["pid"] not in (None, first_pid)
    assert any("ekg exited with -9" in line for line in supervised.events)
    # the database too: restarted on its files, the graph is still there
    assert supervised.database is not None and supervised.database.process is not None
    os.kill(supervised.database.process.pid, signal.SIGKILL)
    eventually(
        lambda: (
            httpx.get(f"{supervised.url('ekg')}/healthz", timeout=2).json()["supervisor"][
                "children"
            ]["falkordb"]["restarts"]
            == 1
        )
    )
    eventually(lambda: status_of(f"{supervised.url('ekg')}/readyz") == 200)
    assert httpx.get(f"{supervised.url('ekg')}/ekg/scene").json()["scene"] == "home"
