"""Bag replay into the EKG: read with `rosbags` (no ROS install), convert, post in batches.

A replay runs as an asyncio task. Reading and deserialising happen in a worker thread
a chunk at a time, so the event loop keeps serving; observations go to
`POST /ekg/observations` in batches, paced by the recorded stamps (`rate`) or as fast
as the EKG takes them (`rate: 0`). A batch the EKG refuses is re-sent one observation
at a time, so one bad message costs only itself and is reported with its topic and seq.
"""

from __future__ import annotations

import asyncio
import contextlib
import time
import uuid
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import structlog
from rosbags.highlevel import AnyReader
from rosbags.interfaces import Connection

from services.bridge.messages import BagFormat, Context, Room, to_observation, typestore
from services.contracts.bridge import ReplayError, ReplayRequest, ReplayState, ReplayStatus
from services.contracts.errors import InvalidInput, SafeplanError, Unavailable
from services.contracts.wire import invalid_field
from services.ekg.client import EKGClient

log = structlog.get_logger(__name__)
BATCH = 500
CHUNK = 1000
MAX_ERRORS = 50
KEEP_FINISHED = 200  # finished replays kept for their status
SEND_AHEAD_S = 0.02  # paced replays send what is due within this much


@dataclass(frozen=True)
class BagInfo:
    path: Path  # resolved once: what every pass reads, whatever a link points at later
    fmt: BagFormat
    topics: dict[str, int]  # messages per topic
    msgtypes: dict[str, str]
    start_s: float
    end_s: float
    identity: tuple[tuple[str, int, int, int, int], ...] = ()


SEQ_PER_BAG = 1_000_000  # messages a topic may have in one bag (one pass)


def seq_base(start_s: float) -> int:
    """The first `seq` of a bag's messages: its start time in ms, times SEQ_PER_BAG.

    `seq` is the message's index on its topic plus this, so replaying the same bag
    again is idempotent (the EKG drops every observation as a duplicate) while two
    recordings on the same topics do not collide (unless they start in the same
    millisecond, or a topic has over SEQ_PER_BAG messages); a looped pass counts as a
    later bag.
    """
    return int(round(start_s * 1000)) * SEQ_PER_BAG


def bag_identity(path: Path) -> tuple[tuple[str, int, int, int, int], ...]:
    """What the bag is on disk, not following links: its file (or a ROS 2 bag's folder
    and files) by device, inode, size and modification time."""
    entries = [path, *sorted(path.iterdir())] if path.is_dir() else [path]
    out = []
    for entry in entries:
        st = entry.lstat()
        out.append((entry.name, st.st_dev, st.st_ino, st.st_size, st.st_mtime_ns))
    return tuple(out)


def inspect_bag(raw: str, root: Path | None = None) -> BagInfo:
    """Open a bag to check it is one; InvalidInput (on `bag`) says what is wrong.

    The path is resolved here, once: every pass of a replay reads what it resolved to
    (a link swapped later is not followed) and checks it is still the same file."""
    path = Path(raw).expanduser()
    if not path.exists():
        raise invalid_field(f"bag {raw!r} does not exist", "bag")
    resolved = path.resolve(strict=True)
    if root is not None:
        inside = root.resolve()
        parts = [resolved, *(resolved.iterdir() if resolved.is_dir() else ())]
        if not all(p.resolve().is_relative_to(inside) for p in parts):
            raise invalid_field(f"bag {raw!r} is outside the bag folder {str(root)!r}", "bag")
    fmt: BagFormat = "ros2" if resolved.is_dir() else "ros1"
    try:
        identity = bag_identity(resolved)
        with AnyReader([resolved], default_typestore=typestore(fmt)) as reader:
            topics = {c.topic: 0 for c in reader.connections}
            msgtypes = {c.topic: c.msgtype for c in reader.connections}
            for c in reader.connections:
                topics[c.topic] += c.msgcount
            return BagInfo(
                resolved,
                fmt,
                topics,
                msgtypes,
                reader.start_time * 1e-9,
                reader.end_time * 1e-9,
                identity,
            )
    except Exception as exc:  # rosbags raises a different error per format and fault
        raise invalid_field(f"{raw!r} is not a readable bag: {exc}", "bag") from exc


@dataclass
class Replay:
    """One replay's progress; `status()` is what `GET /bridge/replays/{id}` answers."""

    request: ReplayRequest
    info: BagInfo
    id: str = field(default_factory=lambda: f"replay-{uuid.uuid4().hex[:12]}")
    state: ReplayState = "running"
    messages_sent: int = 0
    observations_sent: int = 0
    duplicates: int = 0
    rejected: int = 0
    skipped_topics: dict[str, int] = field(default_factory=dict)
    passes: int = 0
    position: int = 0
    errors: list[ReplayError] = field(default_factory=list)
    started_at: float = field(default_factory=time.time)
    finished_at: float | None = None
    task: asyncio.Task[None] | None = None

    @property
    def topics(self) -> list[str]:
        wanted = self.request.topics
        return [t for t in self.info.topics if wanted is None or t in wanted]

    @property
    def messages_total(self) -> int:
        return sum(self.info.topics[t] for t in self.topics)

    def status(self) -> ReplayStatus:
        total = self.messages_total
        return ReplayStatus(
            replay_id=self.id,
            bag=str(self.info.path),
            state=self.state,
            messages_total=total,
            messages_sent=self.messages_sent,
            observations_sent=self.observations_sent,
            duplicates=self.duplicates,
            rejected=self.rejected,
            skipped=sum(self.skipped_topics.values()),
            skipped_topics=dict(self.skipped_topics),
            passes=self.passes,
            progress=1.0 if self.state == "done" else (self.position / total if total else 1.0),
            errors=list(self.errors),
            started_at=self.started_at,
            finished_at=self.finished_at,
        )

    def error(self, topic: str, seq: int, message: str) -> None:
        if len(self.errors) < MAX_ERRORS:
            self.errors.append(ReplayError(topic=topic, seq=seq, message=message))

    # --- running ------------------------------------------------------------------

    def _read(
        self, ctx: Context, pass_index: int
    ) -> Iterator[tuple[float, str, dict[str, Any] | None]]:
        """(recorded stamp, topic, observation or None) for every message, in order."""
        fmt = self.info.fmt
        offset_s = pass_index * (self.info.end_s - self.info.start_s + 1.0)
        base = seq_base(self.info.start_s + offset_s)
        try:
            same = bag_identity(self.info.path) == self.info.identity
        except OSError:
            same = False
        if not same:
            raise SafeplanError(
                f"the bag {str(self.info.path)!r} changed on disk since the replay started "
                f"(pass {pass_index + 1}): not reading what was not inspected"
            )
        with AnyReader([self.info.path], default_typestore=typestore(fmt)) as reader:
            conns: list[Connection] = [c for c in reader.connections if c.topic in self.topics]
            counters: dict[str, int] = {}
            for conn, stamp_ns, raw in reader.messages(connections=conns):
                seq = counters.get(conn.topic, 0)
                counters[conn.topic] = seq + 1
                stamp_s = stamp_ns * 1e-9
                obs: dict[str, Any] | None = None
                try:
                    msg = reader.deserialize(raw, conn.msgtype)
                    obs = to_observation(
                        conn.msgtype,
                        msg,
                        conn.topic,
                        base + seq,
                        ctx,
                    )
                except Exception as exc:  # a corrupt message: report it, go on
                    obs = {"error": f"cannot decode {conn.msgtype}: {exc}", "seq": base + seq}
                if obs is not None and "stamp" in obs:
                    obs["stamp"] += offset_s
                yield stamp_s + offset_s, conn.topic, obs

    async def run(self, ekg: EKGClient, ctx: Context) -> None:
        try:
            while True:
                await self._one_pass(ekg, ctx)
                self.passes += 1
                if not self.request.loop:
                    break
                self.position = 0
            self.state = "done"
        except asyncio.CancelledError:
            self.state = "cancelled"
            raise
        except SafeplanError as exc:
            self.state = "failed"
            self.error("", -1, exc.message)
            log.warning("replay failed", replay=self.id, error=exc.message)
        except Exception as exc:  # the bag broke mid-way: fail the replay, say why
            self.state = "failed"
            self.error("", -1, f"{type(exc).__name__}: {exc}")
            log.exception("replay failed", replay=self.id)
        finally:
            self.finished_at = time.time()

    async def _one_pass(self, ekg: EKGClient, ctx: Context) -> None:
        rate = self.request.rate
        messages = self._read(ctx, self.passes)
        wall0 = time.monotonic()
        first: float | None = None
        batch: list[dict[str, Any]] = []
        done = False
        while not done:
            chunk = await asyncio.to_thread(_take, messages, CHUNK)
            done = len(chunk) < CHUNK
            for stamp_s, topic, obs in chunk:
                first = stamp_s if first is None else first
                if rate > 0:
                    due = wall0 + (stamp_s - first) / rate
                    if due - time.monotonic() > SEND_AHEAD_S:
                        await self._send(ekg, batch)
                        batch = []
                        await asyncio.sleep(max(0.0, due - time.monotonic()))
                self.messages_sent += 1
                self.position += 1
                if obs is None:
                    self.skipped_topics[topic] = self.skipped_topics.get(topic, 0) + 1
                elif "error" in obs:
                    self.rejected += 1
                    self.error(topic, int(obs["seq"]), str(obs["error"]))
                else:
                    if self.request.restamp:
                        obs["stamp"] = time.time()
                    batch.append(obs)
                if len(batch) >= BATCH:
                    await self._send(ekg, batch)
                    batch = []
        await self._send(ekg, batch)

    async def _send(self, ekg: EKGClient, batch: list[dict[str, Any]]) -> None:
        if not batch:
            return
        try:
            result = await _with_retries(ekg, batch)
        except InvalidInput:
            for obs in batch:  # find the culprits, keep the rest
                try:
                    one = await _with_retries(ekg, [obs])
                except InvalidInput as exc:
                    self.rejected += 1
                    detail = "; ".join(str(e.get("msg", "")) for e in exc.errors) or exc.message
                    self.error(str(obs["sensor_id"]), int(obs["seq"]), detail)
                else:
                    self.observations_sent += one.accepted
                    self.duplicates += one.duplicates
            return
        self.observations_sent += result.accepted
        self.duplicates += result.duplicates


def _take(messages: Iterator[Any], n: int) -> list[Any]:
    out = []
    for item in messages:
        out.append(item)
        if len(out) >= n:
            break
    return out


async def _with_retries(ekg: EKGClient, batch: list[dict[str, Any]]) -> Any:
    """The EKG may restart under a replay: three tries, then the replay fails."""
    for delay in (0.2, 0.5, 1.0):
        try:
            return await ekg.observe(batch)
        except Unavailable:
            await asyncio.sleep(delay)
    return await ekg.observe(batch)


async def replay_context(ekg: EKGClient) -> Context:
    """The robot's name and the rooms' rectangles, read once from the EKG's scene."""
    doc = await ekg.scene_document()
    rooms = [
        Room(loc.name, loc.position.x, loc.position.y, loc.size_m[0], loc.size_m[1])
        for loc in doc.locations
        if loc.kind in ("room", "area") and loc.position is not None and loc.size_m is not None
    ]
    robot = doc.robots[0].name if doc.robots else None
    return Context(robot=robot, rooms=rooms)


class Replays:
    """The bridge's replays, by id (kept in memory: a replay belongs to its process)."""

    def __init__(self, ekg: EKGClient, bag_root: Path | None) -> None:
        self.ekg = ekg
        self.bag_root = bag_root
        self.by_id: dict[str, Replay] = {}

    async def start(self, request: ReplayRequest) -> Replay:
        info = await asyncio.to_thread(inspect_bag, request.bag, self.bag_root)
        if request.topics is not None:
            missing = [t for t in request.topics if t not in info.topics]
            if missing:
                raise invalid_field(
                    f"the bag has no topic {', '.join(missing)}; it has {', '.join(info.topics)}",
                    "topics",
                )
        ctx = await replay_context(self.ekg)
        finished = [r for r in self.by_id.values() if r.state != "running"]
        for old in finished[: max(0, len(finished) - KEEP_FINISHED)]:
            del self.by_id[old.id]
        replay = Replay(request, info)
        replay.task = asyncio.create_task(replay.run(self.ekg, ctx), name=replay.id)
        self.by_id[replay.id] = replay
        return replay

    async def cancel(self, replay: Replay) -> None:
        if replay.task is not None and not replay.task.done():
            replay.task.cancel()
            with contextlib.suppress(asyncio.CancelledError):
                await replay.task

    async def close(self) -> None:
        for replay in self.by_id.values():
            await self.cancel(replay)
