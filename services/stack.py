"""`python -m services.stack up`: the embedded database and every service, on loopback.

Starts FalkorDB (the falkordb-bin server, data under `--data-dir`), then each service
as a uvicorn child process on `--port-base + offset` (planner 0, ekg 1, validator 2,
bridge 3), waits for every `/healthz`, loads the scene, prints the URLs and stops
them all on SIGINT/SIGTERM. The services find each other through `SAFEPLAN_*_URL`,
which the stack sets. The integration tests start their stacks with the same classes.
"""

from __future__ import annotations

import contextlib
import os
import random
import signal
import socket
import sys
import time
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from types import FrameType, TracebackType
from typing import Annotated

import httpx
import typer

from services.core.errors import Unavailable
from services.core.settings import REPO_ROOT
from services.ekg.store.embedded import EmbeddedFalkorDB, ping
from services.processes import ChildProcess


@dataclass(frozen=True)
class ServiceSpec:
    """A service the stack can run: its ASGI app and its port offset."""

    name: str
    app: str
    offset: int


SERVICES: dict[str, ServiceSpec] = {
    spec.name: spec
    for spec in (
        ServiceSpec("ekg", "services.ekg.app:app", 1),
        ServiceSpec("validator", "services.validator.app:app", 2),
        ServiceSpec("planner", "services.planner.app:app", 0),
        ServiceSpec("bridge", "services.bridge.app:app", 3),
    )
}
"""Every service that exists, in start order (the EKG first: the others read it)."""

URL_VARIABLES = {
    "planner": ("SAFEPLAN_PLANNER_URL", 0),
    "ekg": ("SAFEPLAN_EKG_URL", 1),
    "validator": ("SAFEPLAN_VALIDATOR_URL", 2),
    "bridge": ("SAFEPLAN_BRIDGE_URL", 3),
}


def port_free(port: int, host: str = "127.0.0.1") -> bool:
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as sock:
        sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        try:
            sock.bind((host, port))
        except OSError:
            return False
    return True


def _listening_range() -> tuple[int, int]:
    """Ports to run test servers on: below the kernel's ephemeral range, which outgoing
    connections draw from (a port found free there can be taken by a client's
    connection before the server binds it)."""
    low = 32768
    with contextlib.suppress(OSError, ValueError):
        low = int(Path("/proc/sys/net/ipv4/ip_local_port_range").read_text().split()[0])
    low = max(low, 12000)
    return 10000, low


def free_port_base(count: int = 4) -> int:
    """A port with `count` free consecutive ports from it (for a stack in a test)."""
    start, stop = _listening_range()
    for _ in range(500):
        base = random.randrange(start, stop - count)
        if all(port_free(base + i) for i in range(count)):
            return base
    raise RuntimeError("no block of free ports found")


def free_port() -> int:
    """A free port to listen on (outside the ephemeral range, see `_listening_range`)."""
    return free_port_base(1)


@dataclass
class ServiceProcess(ChildProcess):
    """One service in a uvicorn child process: started, polled on /healthz, stopped."""

    name: str
    app: str
    port: int
    env: Mapping[str, str]
    log_path: Path

    @property
    def url(self) -> str:
        return f"http://127.0.0.1:{self.port}"

    def start(self) -> None:
        self.log_path.parent.mkdir(parents=True, exist_ok=True)
        command = [sys.executable, "-m", "uvicorn", self.app, "--host", "127.0.0.1"]
        command += ["--port", str(self.port), "--no-access-log", "--log-level", "warning"]
        with self.log_path.open("ab") as log:
            self.spawn(command, env=self.env, cwd=REPO_ROOT, output=log)

    def wait_healthy(self, timeout_s: float = 30.0) -> None:
        """Poll /healthz until 200; fail fast with the log when the process exits."""
        deadline = time.monotonic() + timeout_s
        last = "no answer"
        with httpx.Client(timeout=1.0) as client:
            while time.monotonic() < deadline:
                if self.process is None or self.process.poll() is not None:
                    code = self.process.returncode if self.process else None
                    raise Unavailable(f"{self.name} exited with {code}:\n{self.log_tail()}")
                try:
                    response = client.get(f"{self.url}/healthz")
                    if response.status_code == 200:
                        return
                    last = f"{response.status_code} {response.text[:200]}"
                except httpx.HTTPError as exc:
                    last = str(exc)
                time.sleep(0.05)
        raise Unavailable(
            f"{self.name} not healthy after {timeout_s} s ({last}):\n{self.log_tail()}"
        )


@dataclass
class Stack:
    """The embedded database and the services, as one unit."""

    port_base: int = 8000
    db_port: int = 6390
    data_dir: Path = REPO_ROOT / ".data"
    scene: str | None = "home"
    keep_graph: bool = False
    services: list[str] = field(default_factory=lambda: list(SERVICES))
    env: dict[str, str] = field(default_factory=dict)
    base_env: Mapping[str, str] | None = None
    """What the children inherit; None is this process's environment (tests pass one
    without the developer's `SAFEPLAN_*`)."""
    database: EmbeddedFalkorDB | None = None
    processes: dict[str, ServiceProcess] = field(default_factory=dict)

    @property
    def db_url(self) -> str:
        return f"redis://127.0.0.1:{self.db_port}"

    def url(self, service: str) -> str:
        return f"http://127.0.0.1:{self.port_base + URL_VARIABLES[service][1]}"

    def service_env(self) -> dict[str, str]:
        """The children's environment: every `SAFEPLAN_*` setting the stack was given
        (its environment, then `env`), except what the stack itself assigns: the
        database, the data folder and where each service listens."""
        env = dict(os.environ if self.base_env is None else self.base_env)
        env.update(self.env)
        env.update(
            SAFEPLAN_FALKORDB_URL=self.db_url,
            SAFEPLAN_EMBEDDED_DB="false",  # the stack owns the database
            SAFEPLAN_DATA_DIR=str(self.data_dir),
            PYTHONUNBUFFERED="1",
        )
        for service, (variable, _offset) in URL_VARIABLES.items():
            env[variable] = self.url(service)
        return env

    def start(self) -> Stack:
        self.data_dir.mkdir(parents=True, exist_ok=True)
        if not ping(self.db_url):
            self.database = EmbeddedFalkorDB(self.db_port, self.data_dir)
            self.database.start()
        env = self.service_env()
        try:
            for name in self.services:
                spec = SERVICES[name]
                proc = ServiceProcess(
                    name,
                    spec.app,
                    self.port_base + spec.offset,
                    env,
                    self.data_dir / "logs" / f"{name}.log",
                )
                self.processes[name] = proc
                proc.start()
            for proc in self.processes.values():
                proc.wait_healthy()
            if self.scene and "ekg" in self.processes:
                self.load_scene(self.scene)
        except BaseException:
            self.stop()
            raise
        return self

    @property
    def token(self) -> str | None:
        """The bearer token the services require (None: auth is off)."""
        return (self.service_env().get("SAFEPLAN_TOKEN") or "").strip() or None

    def load_scene(self, scene: str) -> None:
        headers = {"Authorization": f"Bearer {self.token}"} if self.token else {}
        with httpx.Client(base_url=self.url("ekg"), headers=headers, timeout=30.0) as client:
            if self.keep_graph and client.get("/healthz").json().get("scene"):
                return
            response = client.post("/ekg/scene", json={"name": scene})
            if response.status_code != 200:
                raise Unavailable(f"loading scene {scene!r} failed: {response.text}")

    def stop(self) -> None:
        for proc in reversed(list(self.processes.values())):
            proc.stop()
        if self.database is not None:
            self.database.stop()

    def dead(self) -> list[str]:
        return [name for name, proc in self.processes.items() if not proc.alive()]

    def __enter__(self) -> Stack:
        return self.start()

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        tb: TracebackType | None,
    ) -> None:
        self.stop()


cli = typer.Typer(add_completion=False, help="Run the safeplan stack on this machine.")


@cli.command()
def up(
    scene: Annotated[
        str, typer.Option(help="seed scene to load ('none' to load nothing)")
    ] = "home",
    port_base: Annotated[
        int, typer.Option(help="planner, ekg, validator, bridge on N..N+3")
    ] = 8000,
    db_port: Annotated[
        int, typer.Option(help="port of the embedded FalkorDB/Redis", envvar="SAFEPLAN_DB_PORT")
    ] = 6390,
    data_dir: Annotated[
        Path, typer.Option(help="where the database keeps its files", envvar="SAFEPLAN_DATA_DIR")
    ] = REPO_ROOT / ".data",
    keep: Annotated[bool, typer.Option(help="keep the graph if a scene is already loaded")] = False,
) -> None:
    """Start the embedded database and every service; Ctrl-C stops them all."""
    stack = Stack(
        port_base=port_base,
        db_port=db_port,
        data_dir=data_dir.resolve(),
        scene=None if scene == "none" else scene,
        keep_graph=keep,
    )
    stopping = False

    def on_signal(signum: int, _frame: FrameType | None) -> None:
        nonlocal stopping
        stopping = True

    signal.signal(signal.SIGINT, on_signal)
    signal.signal(signal.SIGTERM, on_signal)
    try:
        stack.start()
    except Unavailable as exc:
        typer.echo(f"the stack did not start: {exc}", err=True)
        raise typer.Exit(1) from exc
    typer.echo(f"falkordb   {stack.db_url}  (data in {stack.data_dir})")
    typer.echo(
        "auth       bearer token (SAFEPLAN_TOKEN): every route but /healthz and the docs"
        if stack.token
        else "auth       off: anyone on this machine can call every route (set SAFEPLAN_TOKEN)"
    )
    for name, proc in stack.processes.items():
        typer.echo(f"{name:<10} {proc.url}  (docs {proc.url}/docs, log {proc.log_path})")
    if stack.scene:
        typer.echo(f"scene      {stack.scene}")
    typer.echo("Ctrl-C stops everything.")
    code = 0
    try:
        while not stopping:
            if dead := stack.dead():
                for name in dead:
                    typer.echo(f"{name} exited:\n{stack.processes[name].log_tail()}", err=True)
                code = 1
                break
            time.sleep(0.2)
    finally:
        stack.stop()
        typer.echo("stopped.")
    raise typer.Exit(code)


@cli.command()
def urls(port_base: int = 8000) -> None:
    """Print the URL variables a stack on PORT_BASE sets."""
    for service, (variable, offset) in URL_VARIABLES.items():
        typer.echo(f"{variable}=http://127.0.0.1:{port_base + offset}  # {service}")


def main() -> None:
    cli()


if __name__ == "__main__":
    main()
