"""`python -m services.stack up`: the embedded database and every service, on loopback.

Starts FalkorDB (the falkordb-bin server, data under `--data-dir`), then each service
as a uvicorn child process on `--port-base + offset` (planner 0, ekg 1, validator 2,
bridge 3); the EKG loads the scene itself (`SAFEPLAN_SCENE`), and the stack waits for
every service's `/readyz` before it prints the URLs. Every `SAFEPLAN_*` setting the
stack is given reaches every child; the stack assigns only the database, the data
folder and the service URLs (`SAFEPLAN_*_URL`).

`up` supervises: a child that dies (the database or a service) is restarted with
backoff (1 s, 2 s, ... 30 s), logged, and reported in every service's `/healthz`
(`supervisor`); one that keeps dying (5 times within a minute) stops the stack. The
integration tests start their stacks with the same classes.
"""

from __future__ import annotations

import contextlib
import json
import os
import random
import signal
import socket
import sys
import threading
import time
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from types import FrameType, TracebackType
from typing import Annotated

import httpx
import typer

from services.contracts.errors import Unavailable
from services.ekg.store.embedded import EmbeddedFalkorDB, ping
from services.processes import ChildProcess
from services.settings import REPO_ROOT


@dataclass(frozen=True)
class ServiceSpec:
    """A service the stack can run: its ASGI app, its port offset and the setting that
    says how many worker processes serve it (one when it has none)."""

    name: str
    app: str
    offset: int
    workers_setting: str | None = None


SERVICES: dict[str, ServiceSpec] = {
    spec.name: spec
    for spec in (
        ServiceSpec("ekg", "services.ekg.app:app", 1),
        ServiceSpec("validator", "services.validator.app:app", 2, "SAFEPLAN_VALIDATOR_WORKERS"),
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
        spec = SERVICES.get(self.name)
        workers = self.env.get(spec.workers_setting, "") if spec and spec.workers_setting else ""
        if workers.strip() and int(workers) > 1:
            command += ["--workers", str(int(workers))]
        with self.log_path.open("ab") as log:
            self.spawn(command, env=self.env, cwd=REPO_ROOT, output=log)

    def wait_healthy(self, timeout_s: float = 30.0) -> None:
        """Poll /healthz until 200; fail fast with the log when the process exits."""
        self._wait_for("/healthz", timeout_s)

    def wait_ready(self, timeout_s: float = 60.0) -> None:
        """Poll /readyz until 200 (what it needs is there); fail fast with the log."""
        self._wait_for("/readyz", timeout_s)

    def wait_listening(self, timeout_s: float = 30.0) -> None:
        """Poll /healthz until it answers at all (its dependencies may still be down)."""
        self._wait_for("/healthz", timeout_s, any_status=True)

    def _wait_for(self, probe: str, timeout_s: float, any_status: bool = False) -> None:
        deadline = time.monotonic() + timeout_s
        last = "no answer"
        with httpx.Client(timeout=1.0) as client:
            while time.monotonic() < deadline:
                if self.process is None or self.process.poll() is not None:
                    code = self.process.returncode if self.process else None
                    raise Unavailable(f"{self.name} exited with {code}:\n{self.log_tail()}")
                try:
                    response = client.get(f"{self.url}{probe}")
                    if response.status_code == 200 or any_status:
                        return
                    last = f"{response.status_code} {response.text[:300]}"
                except httpx.HTTPError as exc:
                    last = str(exc)
                time.sleep(0.05)
        raise Unavailable(
            f"{self.name} not answering {probe} after {timeout_s} s ({last}):\n{self.log_tail()}"
        )


RESTART_BACKOFF_S = (1.0, 2.0, 4.0, 8.0, 16.0, 30.0)
CRASH_LOOP = (5, 60.0)  # this many deaths within this many seconds: give up
POLL_S = 0.2


@dataclass
class Child:
    """What the supervisor knows about one child."""

    process: ChildProcess
    restarts: int = 0
    deaths: list[float] = field(default_factory=list)
    last_exit_code: int | None = None
    last_exit_at: float | None = None
    started_at: float | None = None
    restart_at: float | None = None  # when a dead child is due to start again
    state: str = "running"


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
    supervise: bool = False
    """Restart a child that dies (`up` does); tests that kill children leave it off."""
    database: EmbeddedFalkorDB | None = None
    processes: dict[str, ServiceProcess] = field(default_factory=dict)
    children: dict[str, Child] = field(default_factory=dict)
    events: list[str] = field(default_factory=list)
    """What the supervisor did, one line each (also printed by `up`)."""
    failed: str | None = None
    _stopping: threading.Event = field(default_factory=threading.Event)
    _supervisor: threading.Thread | None = None
    _lock: threading.Lock = field(default_factory=threading.Lock)

    @property
    def db_url(self) -> str:
        return f"redis://127.0.0.1:{self.db_port}"

    @property
    def state_path(self) -> Path:
        return self.data_dir / "stack-state.json"

    def url(self, service: str) -> str:
        return f"http://127.0.0.1:{self.port_base + URL_VARIABLES[service][1]}"

    def service_env(self) -> dict[str, str]:
        """The children's environment: every `SAFEPLAN_*` setting the stack was given
        (its environment, then `env`), except what the stack itself assigns: the
        database, the data folder, where each service listens, the scene the EKG loads
        and the supervision file."""
        env = dict(os.environ if self.base_env is None else self.base_env)
        env.update(self.env)
        env.update(
            SAFEPLAN_FALKORDB_URL=self.db_url,
            SAFEPLAN_EMBEDDED_DB="false",  # the stack owns the database
            SAFEPLAN_DATA_DIR=str(self.data_dir),
            SAFEPLAN_SCENE=self.scene or "",
            SAFEPLAN_SCENE_ON_START="if_empty" if self.keep_graph else "replace",
            SAFEPLAN_SUPERVISOR_STATE=str(self.state_path) if self.supervise else "",
            PYTHONUNBUFFERED="1",
        )
        for service, (variable, _offset) in URL_VARIABLES.items():
            env[variable] = self.url(service)
        return env

    @property
    def token(self) -> str | None:
        """The bearer token the services require (None: auth is off)."""
        return (self.service_env().get("SAFEPLAN_TOKEN") or "").strip() or None

    def start(self) -> Stack:
        self.data_dir.mkdir(parents=True, exist_ok=True)
        if not ping(self.db_url):
            self.database = EmbeddedFalkorDB(self.db_port, self.data_dir)
            self.database.start()
            self.children["falkordb"] = Child(self.database, started_at=time.time())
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
                self.children[name] = Child(proc, started_at=time.time())
                proc.start()
            self.write_state()
            for proc in self.processes.values():
                proc.wait_ready()
        except BaseException:
            self.stop()
            raise
        if self.supervise:
            self._supervisor = threading.Thread(
                target=self._watch, name="stack-supervisor", daemon=True
            )
            self._supervisor.start()
        return self

    # --- supervision -----------------------------------------------------------------

    def _watch(self) -> None:
        while not self._stopping.wait(POLL_S):
            with self._lock:
                for name, child in self.children.items():
                    self._look_after(name, child)
                    if self.failed:
                        return

    def _look_after(self, name: str, child: Child) -> None:
        now = time.time()
        if child.state == "running" and not child.process.alive():
            process = child.process.process
            child.last_exit_code = process.returncode if process is not None else None
            child.last_exit_at = now
            child.deaths = [t for t in child.deaths if now - t < CRASH_LOOP[1]] + [now]
            if len(child.deaths) >= CRASH_LOOP[0]:
                child.state = "failed"
                self.failed = (
                    f"{name} died {len(child.deaths)} times within {CRASH_LOOP[1]:.0f} s "
                    f"(last exit {child.last_exit_code}): giving up"
                )
                self._say(self.failed)
                self.write_state()
                return
            delay = RESTART_BACKOFF_S[min(len(child.deaths) - 1, len(RESTART_BACKOFF_S) - 1)]
            child.state, child.restart_at = "restarting", now + delay
            self._say(
                f"{name} exited with {child.last_exit_code}; restarting in {delay:.0f} s "
                f"(restart {child.restarts + 1})"
            )
            self.write_state()
        elif (
            child.state == "restarting" and child.restart_at is not None and now >= child.restart_at
        ):
            try:
                self._restart(name, child)
            except Unavailable as exc:
                child.restart_at = now + RESTART_BACKOFF_S[-1]
                self._say(f"{name} did not start again: {exc.message.splitlines()[0]}")
                return
            child.restarts += 1
            child.state, child.started_at, child.restart_at = "running", time.time(), None
            pid = child.process.process.pid if child.process.process is not None else None
            self._say(f"{name} restarted (pid {pid})")
            self.write_state()

    def _restart(self, name: str, child: Child) -> None:
        if isinstance(child.process, EmbeddedFalkorDB):
            child.process.start()  # the same port and files: the services reconnect
            return
        assert isinstance(child.process, ServiceProcess)
        if name == "ekg":
            # the graph is there: a restart must not wipe what was observed since
            child.process.env = {**child.process.env, "SAFEPLAN_SCENE_ON_START": "if_empty"}
        child.process.start()
        child.process.wait_listening()

    def _say(self, line: str) -> None:
        stamped = f"{time.strftime('%H:%M:%S')} {line}"
        self.events.append(stamped)
        print(f"stack: {stamped}", file=sys.stderr, flush=True)

    def write_state(self) -> None:
        """What every service's /healthz reports under `supervisor` (atomic rename)."""
        if not self.supervise:
            return
        children = {
            name: {
                "state": child.state,
                "pid": child.process.process.pid
                if child.process.process is not None and child.state == "running"
                else None,
                "restarts": child.restarts,
                "last_exit_code": child.last_exit_code,
                "last_exit_at": child.last_exit_at,
                "started_at": child.started_at if child.state == "running" else None,
            }
            for name, child in self.children.items()
        }
        tmp = self.state_path.with_suffix(".tmp")
        tmp.write_text(json.dumps({"children": children, "updated_at": time.time()}))
        tmp.replace(self.state_path)

    # --- the rest ----------------------------------------------------------------------

    def stop(self) -> None:
        self._stopping.set()
        if self._supervisor is not None and self._supervisor is not threading.current_thread():
            self._supervisor.join(timeout=10)
        with self._lock:
            for proc in reversed(list(self.processes.values())):
                proc.stop()
            if self.database is not None:
                self.database.stop()
            for child in self.children.values():
                child.state = "stopped"
        with contextlib.suppress(OSError):
            self.write_state()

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
    keep: Annotated[
        bool, typer.Option(help="keep the graph if a scene is already loaded (no reset)")
    ] = False,
) -> None:
    """Start the embedded database and every service; Ctrl-C stops them all.

    A child that dies is restarted (see the module's docstring); the stack exits 1 when
    one keeps dying."""
    stack = Stack(
        port_base=port_base,
        db_port=db_port,
        data_dir=data_dir.resolve(),
        scene=None if scene == "none" else scene,
        keep_graph=keep,
        supervise=True,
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
        "auth       bearer token (SAFEPLAN_TOKEN): every route but /healthz, /readyz and the docs"
        if stack.token
        else "auth       off: anyone on this machine can call every route (set SAFEPLAN_TOKEN)"
    )
    for name, proc in stack.processes.items():
        typer.echo(f"{name:<10} {proc.url}  (docs {proc.url}/docs, log {proc.log_path})")
    if stack.scene:
        typer.echo(f"scene      {stack.scene}" + (" (kept)" if keep else ""))
    typer.echo("supervised: a child that dies is restarted; every /healthz reports it")
    typer.echo("Ctrl-C stops everything.")
    code = 0
    try:
        while not stopping:
            if stack.failed:
                typer.echo(f"the stack stops: {stack.failed}", err=True)
                code = 1
                break
            time.sleep(POLL_S)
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
