"""`python -m services.stack up` as a user runs it: its settings reach every service."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import httpx
import pytest
from websockets.exceptions import ConnectionClosed
from websockets.sync.client import connect

from services.stack import REPO_ROOT, URL_VARIABLES, free_port, free_port_base
from tests.conftest import hermetic_environ

TOKEN = "s3cret"
OPEN_PATHS = {"/healthz", "/readyz", "/openapi.json", "/docs", "/redoc", "/docs/oauth2-redirect"}


@dataclass
class RunningStack:
    process: subprocess.Popen[bytes]
    port_base: int
    output: Path
    bag_dir: Path

    def url(self, service: str) -> str:
        return f"http://127.0.0.1:{self.port_base + URL_VARIABLES[service][1]}"

    def banner(self) -> str:
        return self.output.read_text(errors="replace")


def start_cli_stack(tmp_path: Path, env: dict[str, str]) -> RunningStack:
    port_base = free_port_base()
    output = tmp_path / "stack.out"
    command = [sys.executable, "-m", "services.stack", "up", "--scene", "home"]
    command += ["--port-base", str(port_base), "--db-port", str(free_port())]
    command += ["--data-dir", str(tmp_path / "data")]
    with output.open("wb") as out:
        process = subprocess.Popen(
            command, env={**hermetic_environ(), **env}, cwd=REPO_ROOT, stdout=out, stderr=out
        )
    stack = RunningStack(process, port_base, output, Path(env.get("SAFEPLAN_BAG_DIR", tmp_path)))
    deadline = time.monotonic() + 120
    while "Ctrl-C stops everything." not in stack.banner():
        if process.poll() is not None or time.monotonic() > deadline:
            process.kill()
            raise AssertionError(f"the stack did not start:\n{stack.banner()}")
        time.sleep(0.2)
    return stack


@pytest.fixture(scope="module")
def secured_cli(tmp_path_factory: pytest.TempPathFactory) -> Iterator[RunningStack]:
    tmp = tmp_path_factory.mktemp("cli-stack")
    (tmp / "bags").mkdir()
    env = {"SAFEPLAN_TOKEN": TOKEN, "SAFEPLAN_BAG_DIR": str(tmp / "bags")}
    stack = start_cli_stack(tmp, env)
    try:
        yield stack
    finally:
        stack.process.terminate()
        stack.process.wait(30)


def filled(path: str) -> str:
    """A route's path with every `{parameter}` filled by a well-formed value."""
    parts = [("x1" if p.startswith("{") else p) for p in path.split("/")]
    return "/".join(parts)


def test_stack_passes_token_to_services(secured_cli: RunningStack) -> None:
    """Every route of every service refuses a request without the token, but the
    health and readiness probes and the docs; with the token, they answer."""
    assert "auth       bearer token" in secured_cli.banner()
    checked = 0
    for service in URL_VARIABLES:
        base = secured_cli.url(service)
        spec = httpx.get(f"{base}/openapi.json").json()
        for path, operations in spec["paths"].items():
            for method in operations:
                response = httpx.request(method.upper(), f"{base}{filled(path)}", timeout=10)
                if path in OPEN_PATHS:
                    assert response.status_code != 401, (service, method, path)
                    continue
                assert response.status_code == 401, (service, method, path, response.text)
                checked += 1
        for path in spec.get("x-websockets", {}):
            ws = base.replace("http://", "ws://") + path
            with pytest.raises(ConnectionClosed) as closed, connect(ws) as socket:
                socket.recv(timeout=10)
            assert closed.value.rcvd is not None and closed.value.rcvd.code == 4401, path
        health = httpx.get(f"{base}/healthz", timeout=10)
        assert health.json()["status"] == "ok", (service, health.text)  # reached its peers
    assert checked >= 30  # every service's routes, not an empty list


def test_stack_passes_bag_dir_to_the_bridge(secured_cli: RunningStack, tmp_path: Path) -> None:
    outside = tmp_path / "elsewhere.bag"
    outside.write_bytes(b"not a bag")
    response = httpx.post(
        f"{secured_cli.url('bridge')}/bridge/replays",
        json={"bag": str(outside)},
        headers={"Authorization": f"Bearer {TOKEN}"},
    )
    assert response.status_code == 422, response.text
    assert "outside the bag folder" in response.json()["message"]


def test_stack_says_when_auth_is_off_and_restarts_a_dead_service(tmp_path: Path) -> None:
    stack = start_cli_stack(tmp_path, {"SAFEPLAN_TOKEN": ""})
    try:
        assert "auth       off" in stack.banner()
        assert httpx.get(f"{stack.url('ekg')}/ekg/scene").json()["scene"] == "home"
        health = httpx.get(f"{stack.url('planner')}/healthz").json()
        ekg_pid = health["supervisor"]["children"]["ekg"]["pid"]
        os.kill(ekg_pid, signal.SIGKILL)  # what `kill -9` of the EKG does
        deadline = time.monotonic() + 60
        while "ekg restarted" not in stack.banner():
            assert time.monotonic() < deadline, stack.banner()
            time.sleep(0.2)
        assert "ekg exited with -9; restarting in 1 s" in stack.banner()
        assert stack.process.poll() is None  # the stack goes on
        while httpx.get(f"{stack.url('planner')}/readyz").status_code != 200:
            assert time.monotonic() < deadline
            time.sleep(0.2)
        child = httpx.get(f"{stack.url('bridge')}/healthz").json()["supervisor"]["children"]
        assert child["ekg"]["restarts"] == 1 and child["ekg"]["last_exit_code"] == -9
    finally:
        stack.process.terminate()
        stack.process.wait(30)
