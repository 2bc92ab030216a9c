"""Change events: one Redis stream per graph, fanned out to WebSocket subscribers.

Any EKG replica publishes (a Lua script numbers each event with `INCR` and appends it
with `XADD`, atomically); every replica reads the stream once and hands each event to
its own subscribers, so a client sees every change whichever replica made it.
"""

from __future__ import annotations

import asyncio
import contextlib
from collections.abc import AsyncIterator, Sequence
from typing import Any

import orjson
import redis.asyncio as aioredis
import structlog
from redis.exceptions import RedisError

log = structlog.get_logger(__name__)

_PUBLISH = """
local out = {}
for i = 1, #ARGV - 1 do
  local seq = redis.call('INCR', KEYS[2])
  redis.call('XADD', KEYS[1], 'MAXLEN', '~', ARGV[#ARGV], '*', 'seq', seq, 'e', ARGV[i])
  out[i] = seq
end
return out
"""

SUBSCRIBER_QUEUE = 10_000


def stream_entries(reply: Any) -> list[tuple[str, dict[str, str]]]:
    """`(id, fields)` of an XREAD/XREADGROUP reply, in RESP2 (list) or RESP3 (dict) form."""
    if not reply:
        return []
    streams = reply.items() if isinstance(reply, dict) else reply
    out: list[tuple[str, dict[str, str]]] = []
    for _name, entries in streams:
        for entry in entries:
            if entry and entry[1]:
                out.append((entry[0], entry[1]))
    return out


class Subscription:
    """The events one WebSocket client receives; `lagged` when it fell too far behind."""

    def __init__(self) -> None:
        self.queue: asyncio.Queue[dict[str, Any]] = asyncio.Queue(SUBSCRIBER_QUEUE)
        self.lagged = False


class EventBus:
    def __init__(self, redis: aioredis.Redis, prefix: str, maxlen: int) -> None:
        self._redis = redis
        self.stream = f"{prefix}events"
        self._seq_key = f"{prefix}events:seq"
        self._maxlen = maxlen
        self._publish = redis.register_script(_PUBLISH)
        self._subscribers: set[Subscription] = set()

    async def publish(self, events: Sequence[dict[str, Any]]) -> list[int]:
        """Append events (without `seq`); return the sequence numbers they got."""
        if not events:
            return []
        payloads = [orjson.dumps(e) for e in events]
        result = await self._publish(
            keys=[self.stream, self._seq_key], args=[*payloads, self._maxlen]
        )
        return [int(s) for s in result]

    @contextlib.asynccontextmanager
    async def subscribe(self) -> AsyncIterator[Subscription]:
        sub = Subscription()
        self._subscribers.add(sub)
        try:
            yield sub
        finally:
            self._subscribers.discard(sub)

    async def run(self) -> None:
        """Read the stream from now on and fan events out, until cancelled."""
        last_id = "$"
        while True:
            try:
                replies = await self._redis.xread({self.stream: last_id}, count=1000, block=1000)
            except asyncio.CancelledError:
                raise
            except (RedisError, OSError) as exc:
                log.warning("event_stream_unreadable", error=str(exc))
                await asyncio.sleep(0.5)
                continue
            for entry_id, fields in stream_entries(replies):
                last_id = entry_id
                event = orjson.loads(fields["e"])
                event["seq"] = int(fields["seq"])
                self._dispatch(event)

    def _dispatch(self, event: dict[str, Any]) -> None:
        for sub in list(self._subscribers):
            try:
                sub.queue.put_nowait(event)
            except asyncio.QueueFull:
                sub.lagged = True
