"""The embedded FalkorDB: the `redis-server` and `falkordb.so` of the falkordb-bin wheel.

Started as a child process on loopback with its data under `<data_dir>/falkordb`
(append-only file on, fsync every second), so a fresh machine needs no database
install. It is also the Redis of streams and sessions. It is a `ChildProcess`: it dies
with its parent, so a crashed test run leaves no server behind.
"""

from __future__ import annotations

import time
from pathlib import Path
from types import TracebackType
from urllib.parse import urlparse

import redis
from redis.exceptions import BusyLoadingError, RedisError

from services.contracts.errors import Unavailable
from services.processes import ChildProcess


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


def wait_for_rewrite(url: str, timeout_s: float = 30.0) -> None:
    """Wait until no append-only-file rewrite is running or scheduled at `url`, so what
    was written is in the compacted file (a kill now loses nothing and restarts fast)."""
    client = redis.Redis.from_url(url)
    try:
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            info = client.info("persistence")
            if not info["aof_rewrite_in_progress"] and not info["aof_rewrite_scheduled"]:
                return
            time.sleep(0.05)
    finally:
        client.close()
    raise Unavailable(
        f"the append-only file at {url} was still being rewritten after {timeout_s} s"
    )


def port_of(url: str) -> int:
    return urlparse(url).port or 6379


class EmbeddedFalkorDB(ChildProcess):
    """One `redis-server --loadmodule falkordb.so` child process."""

    def __init__(self, port: int, data_dir: Path, host: str = "127.0.0.1") -> None:
        self.host = host
        self.port = port
        self.data_dir = Path(data_dir) / "falkordb"
        self.log_path = self.data_dir / "server.log"

    @property
    def url(self) -> str:
        return f"redis://{self.host}:{self.port}"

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
            # The append-only file replays every GRAPH.QUERY on start: compact it once it
            # has grown by half and by 4 MB (Redis defaults: double and 64 MB), so a restart
            # after an ingest burst loads a snapshot, not the whole burst.
            "--auto-aof-rewrite-min-size",
            "4mb",
            "--auto-aof-rewrite-percentage",
            "50",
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
        self.spawn(self.command())
        deadline = time.monotonic() + timeout_s
        client = redis.Redis(host=self.host, port=self.port, socket_connect_timeout=0.5)
        try:
            while time.monotonic() < deadline:
                if not self.alive():
                    assert self.process is not None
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
