"""The embedded FalkorDB: the `redis-server` and `falkordb.so` of the falkordb-bin wheel.

Started as a child process on loopback with its data under `<data_dir>/falkordb`
(append-only file on, fsync every second), so a fresh machine needs no database
install. It is also the Redis of streams and sessions. The child gets SIGTERM if its
parent dies (Linux), so a crashed test run leaves no server behind.
"""

from __future__ import annotations

import ctypes
import os
import signal
import subprocess
import sys
import time
from pathlib import Path
from types import TracebackType
from urllib.parse import urlparse

import redis
from redis.exceptions import BusyLoadingError, RedisError

from services.core.errors import Unavailable


def _die_with_parent() -> None:  # pragma: no cover - runs in the child
    if sys.platform.startswith("linux"):
        libc = ctypes.CDLL("libc.so.6", use_errno=True)
        libc.prctl(1, signal.SIGTERM)  # PR_SET_PDEATHSIG


def ping(url: str, timeout_s: float = 0.5) -> bool:
    """True when a Redis server answers PING at `url` (and is done loading)."""
    try:
        client = redis.Redis.from_url(
            url, socket_timeout=timeout_s, socket_connect_timeout=timeout_s
        )
        try:
            return bool(client.ping())
        finally:
            client.close()
    except (RedisError, OSError):
        return False


def port_of(url: str) -> int:
    return urlparse(url).port or 6379


class EmbeddedFalkorDB:
    """One `redis-server --loadmodule falkordb.so` child process."""

    def __init__(self, port: int, data_dir: Path, host: str = "127.0.0.1") -> None:
        self.host = host
        self.port = port
        self.data_dir = Path(data_dir) / "falkordb"
        self.process: subprocess.Popen[bytes] | None = None

    @property
    def url(self) -> str:
        return f"redis://{self.host}:{self.port}"

    @property
    def log_path(self) -> Path:
        return self.data_dir / "server.log"

    def command(self) -> list[str]:
        import falkordb_bin

        return [
            str(falkordb_bin.get_redis_server()),
            "--bind",
            self.host,
            "--port",
            str(self.port),
            "--loadmodule",
            str(falkordb_bin.get_falkordb_module()),
            "--dir",
            str(self.data_dir),
            "--appendonly",
            "yes",
            "--appendfsync",
            "everysec",
            "--save",
            "",
            "--protected-mode",
            "yes",
            "--daemonize",
            "no",
            "--logfile",
            str(self.log_path),
        ]

    def start(self, timeout_s: float = 20.0) -> str:
        """Start the server and wait until it answers PING; return its URL.

        Raises:
            Unavailable: when the port is taken by something that is not answering,
                or the server exits or does not load its data within `timeout_s`.
        """
        self.data_dir.mkdir(parents=True, exist_ok=True)
        self.process = subprocess.Popen(
            self.command(),
            stdin=subprocess.DEVNULL,
            stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL,
            preexec_fn=_die_with_parent,  # noqa: PLW1509 - only sets the death signal
        )
        deadline = time.monotonic() + timeout_s
        client = redis.Redis(host=self.host, port=self.port, socket_connect_timeout=0.5)
        try:
            while time.monotonic() < deadline:
                if self.process.poll() is not None:
                    raise Unavailable(
                        f"embedded FalkorDB exited with {self.process.returncode} on port "
                        f"{self.port}: {self.log_tail()}"
                    )
                try:
                    if client.ping():
                        return self.url
                except BusyLoadingError:
                    pass  # replaying the append-only file
                except (RedisError, OSError):
                    pass
                time.sleep(0.02)
        finally:
            client.close()
        self.stop()
        raise Unavailable(f"embedded FalkorDB did not answer on port {self.port} in {timeout_s} s")

    def stop(self, timeout_s: float = 10.0) -> None:
        """SIGTERM (the server flushes its append-only file), then SIGKILL if it hangs."""
        if self.process is None or self.process.poll() is not None:
            return
        self.process.terminate()
        try:
            self.process.wait(timeout_s)
        except subprocess.TimeoutExpired:
            self.process.kill()
            self.process.wait()

    def kill(self) -> None:
        """SIGKILL: the crash a restart must survive (tests use it)."""
        if self.process is not None and self.process.poll() is None:
            os.kill(self.process.pid, signal.SIGKILL)
            self.process.wait()

    def log_tail(self, lines: int = 20) -> str:
        try:
            return "\n".join(self.log_path.read_text(errors="replace").splitlines()[-lines:])
        except OSError:
            return "(no log)"

    def __enter__(self) -> EmbeddedFalkorDB:
        self.start()
        return self

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        tb: TracebackType | None,
    ) -> None:
        self.stop()
