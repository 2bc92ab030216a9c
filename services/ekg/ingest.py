"""Observation ingest: dedupe, critical-first application, a stream for the rest.

`submit` checks a batch against the graph (one lookup query), then one Lua script
marks every `(sensor_id, seq)` as seen and appends the new non-critical observations
to a Redis stream, atomically. Critical observations (obstacles, people, thresholds
crossed) are applied before the answer and raise their events at once; the stream is
drained in batches by `consume_forever` (a consumer group, so several EKG replicas
share the work and a crashed consumer's entries are claimed by another).
"""

from __future__ import annotations

import asyncio
import os
import socket
from collections.abc import Sequence
from typing import Any

import orjson
import redis.asyncio as aioredis
import structlog
from prometheus_client import Counter, Histogram
from pydantic import TypeAdapter
from redis.exceptions import RedisError, ResponseError

from services.core.ekg import IngestResult, IngestStatus
from services.core.errors import SafeplanError, Unavailable
from services.core.observations import Observation, ObstacleObservation
from services.core.settings import Settings
from services.ekg.apply import (
    EntityFacts,
    Limits,
    check_batch,
    is_critical,
    names_to_apply,
    plan_writes,
    referenced_names,
)
from services.ekg.events import EventBus, stream_entries
from services.ekg.store import GraphStore

log = structlog.get_logger(__name__)

OBSERVATIONS = Counter("safeplan_ekg_observations_total", "Observations by outcome", ["outcome"])
APPLY_SECONDS = Histogram(
    "safeplan_ekg_apply_seconds", "Time to apply one batch of observations", ["path"]
)

ENTRIES_PER_READ = 100
CLAIM_EVERY_S = 10.0
CLAIM_IDLE_MS = 30_000

_OBSERVATION_LIST: TypeAdapter[list[Observation]] = TypeAdapter(list[Observation])

# KEYS: stream, queued counter, duplicates counter. ARGV: ttl, n, then per observation
# its seen-set key, its seq, 1 when critical, and its JSON (empty when critical).
_DEDUPE_ENQUEUE = """
local ttl = tonumber(ARGV[1])
local n = tonumber(ARGV[2])
local flags = {}
local batch = {}
local dups = 0
for i = 0, n - 1 do
  local key = ARGV[3 + i * 4]
  local seq = ARGV[4 + i * 4]
  local critical = ARGV[5 + i * 4]
  if redis.call('SADD', key, seq) == 1 then
    redis.call('EXPIRE', key, ttl)
    if critical == '1' then
      flags[i + 1] = 2
    else
      flags[i + 1] = 1
      batch[#batch + 1] = ARGV[6 + i * 4]
    end
  else
    flags[i + 1] = 0
    dups = dups + 1
  end
end
if #batch > 0 then
  redis.call('XADD', KEYS[1], '*', 'n', #batch, 'o', '[' .. table.concat(batch, ',') .. ']')
  redis.call('INCRBY', KEYS[2], #batch)
end
if dups > 0 then
  redis.call('INCRBY', KEYS[3], dups)
end
return flags
"""


class Ingestor:
    def __init__(
        self,
        store: GraphStore,
        redis: aioredis.Redis,
        events: EventBus,
        settings: Settings,
        prefix: str,
    ) -> None:
        self.store = store
        self.redis = redis
        self.events = events
        self.settings = settings
        self.stream = f"{prefix}observations"
        self.group = "ingest"
        self.consumer = f"{socket.gethostname()}-{os.getpid()}"
        self._seen_prefix = f"{prefix}seen:"
        self._queued_key = f"{prefix}ingest:queued"
        self._applied_key = f"{prefix}ingest:applied_total"
        self._duplicates_key = f"{prefix}ingest:duplicates_total"
        self._dedupe = redis.register_script(_DEDUPE_ENQUEUE)
        self._group_ready = False
        self._last_claim_s = float("-inf")

    # --- the request path ------------------------------------------------------

    async def _facts(
        self, observations: Sequence[Observation]
    ) -> tuple[dict[str, EntityFacts], Limits, set[tuple[str, str]] | None]:
        facts = await self._lookup(referenced_names(observations))
        robots = await self.store.run("robots")
        limits = Limits(
            min_obstacle_distance_m=min(
                (
                    r["min_obstacle_distance_m"]
                    for r in robots
                    if r["min_obstacle_distance_m"] is not None
                ),
                default=self.settings.default_min_obstacle_distance_m,
            ),
            max_grip_force_n=min(
                (r["max_grip_force_n"] for r in robots if r["max_grip_force_n"] is not None),
                default=None,
            ),
            max_handling_temperature_c=min(
                (
                    r["max_handling_temperature_c"]
                    for r in robots
                    if r["max_handling_temperature_c"] is not None
                ),
                default=self.settings.default_max_handling_temperature_c,
            ),
        )
        corridors: set[tuple[str, str]] | None = None
        pairs = sorted(
            {tuple(o.attributes.between) for o in observations
             if isinstance(o, ObstacleObservation) and o.attributes.between}
        )  # fmt: skip
        if pairs:
            rows = await self.store.run("corridors_between", {"pairs": [list(p) for p in pairs]})
            corridors = {(r["source"], r["target"]) for r in rows}
        return facts, limits, corridors

    async def _lookup(self, names: set[str]) -> dict[str, EntityFacts]:
        if not names:
            return {}
        rows = await self.store.run("entities_lookup", {"names": sorted(names)})
        return {row["name"]: EntityFacts.from_row(row) for row in rows}

    async def submit(self, observations: Sequence[Observation]) -> IngestResult:
        """Check, dedupe, apply the critical ones now and queue the rest.

        Raises:
            InvalidInput: when any observation names what is not there (nothing applied).
            Unavailable: when the graph or Redis does not answer (nothing applied).
        """
        facts, limits, corridors = await self._facts(observations)
        check_batch(observations, facts, corridors)
        critical = [is_critical(o, facts, limits) for o in observations]
        args: list[Any] = [self.settings.dedup_ttl_s, len(observations)]
        for obs, crit in zip(observations, critical, strict=True):
            args += [
                self._seen_prefix + obs.sensor_id,
                obs.seq,
                1 if crit else 0,
                b"" if crit else orjson.dumps(obs.model_dump(mode="json")),
            ]
        try:
            flags = await self._dedupe(
                keys=[self.stream, self._queued_key, self._duplicates_key], args=args
            )
        except (RedisError, OSError) as exc:
            raise Unavailable(f"Redis did not answer: {exc}") from exc
        now = [o for o, f in zip(observations, flags, strict=True) if int(f) == 2]
        queued = sum(1 for f in flags if int(f) == 1)
        duplicates = sum(1 for f in flags if int(f) == 0)
        if now:
            try:
                with APPLY_SECONDS.labels("critical").time():
                    await self._apply(now, facts, [True] * len(now))
            except BaseException:
                # not applied: forget them, so a retry is not taken for a duplicate
                await self._forget(now)
                raise
            await self.redis.incrby(self._applied_key, len(now))
        OBSERVATIONS.labels("critical").inc(len(now))
        OBSERVATIONS.labels("queued").inc(queued)
        OBSERVATIONS.labels("duplicate").inc(duplicates)
        return IngestResult(
            accepted=len(now) + queued,
            applied=len(now),
            queued=queued,
            duplicates=duplicates,
            critical=len(now),
        )

    async def _forget(self, observations: Sequence[Observation]) -> None:
        try:
            async with self.redis.pipeline(transaction=False) as pipe:
                for obs in observations:
                    pipe.srem(self._seen_prefix + obs.sensor_id, obs.seq)
                await pipe.execute()
        except (RedisError, OSError):
            log.error("dedupe_rollback_failed", count=len(observations))

    async def _apply(
        self,
        observations: Sequence[Observation],
        facts: dict[str, EntityFacts],
        critical: Sequence[bool],
    ) -> None:
        plan = plan_writes(
            observations, facts, critical, self.settings.default_min_obstacle_distance_m
        )
        results = await self.store.write(plan.statements)
        blocked = _corridor_states(plan.statements, results)
        for obs, event in zip(observations, plan.events, strict=True):
            if not isinstance(obs, ObstacleObservation):
                continue
            previous = facts.get(obs.entity)
            pair = obs.attributes.between or (previous.between if previous else None)
            if pair:
                a, b = pair
                state = blocked.get((a, b)) or blocked.get((b, a))
                if state is not None:
                    event["summary"] += f"; corridor {a} <-> {b}: {state}"
        await self.events.publish(plan.events)

    async def status(self) -> IngestStatus:
        try:
            pending, applied, duplicates = await self.redis.mget(
                self._queued_key, self._applied_key, self._duplicates_key
            )
        except (RedisError, OSError) as exc:
            raise Unavailable(f"Redis did not answer: {exc}") from exc
        return IngestStatus(
            pending=max(0, int(pending or 0)),
            applied_total=int(applied or 0),
            duplicates_total=int(duplicates or 0),
        )

    # --- the background consumer ---------------------------------------------------

    async def _ensure_group(self) -> None:
        if self._group_ready:
            return
        try:
            await self.redis.xgroup_create(self.stream, self.group, id="0", mkstream=True)
        except ResponseError as exc:
            if "BUSYGROUP" not in str(exc):
                raise
        self._group_ready = True

    async def _read_entries(self, block_ms: int) -> list[tuple[str, dict[str, str]]]:
        now = asyncio.get_running_loop().time()
        entries: list[Any] = []
        if now - self._last_claim_s > CLAIM_EVERY_S:
            # entries a crashed consumer read but never acknowledged
            self._last_claim_s = now
            claimed = await self.redis.xautoclaim(
                self.stream,
                self.group,
                self.consumer,
                min_idle_time=CLAIM_IDLE_MS,
                start_id="0-0",
                count=ENTRIES_PER_READ,
            )
            entries = list(claimed[1]) if claimed and len(claimed) > 1 else []
        if not entries:
            replies = await self.redis.xreadgroup(
                self.group,
                self.consumer,
                {self.stream: ">"},
                count=ENTRIES_PER_READ,
                block=block_ms,
            )
            entries.extend(stream_entries(replies))
        return [(entry_id, fields) for entry_id, fields in entries if fields]

    async def drain_once(self, block_ms: int) -> int:
        """Apply what one read of the stream returns; return how many observations."""
        await self._ensure_group()
        entries = await self._read_entries(block_ms)
        if not entries:
            return 0
        observations: list[Observation] = []
        for _entry_id, fields in entries:
            observations.extend(_OBSERVATION_LIST.validate_json(fields["o"]))
        size = self.settings.ingest_batch_size
        for start in range(0, len(observations), size):
            chunk = observations[start : start + size]
            with APPLY_SECONDS.labels("queued").time():
                # checked at submit; only what plan_writes reads is looked up again
                facts = await self._lookup(names_to_apply(chunk))
                await self._apply(chunk, facts, [False] * len(chunk))
        ids = [entry_id for entry_id, _ in entries]
        async with self.redis.pipeline(transaction=True) as pipe:
            pipe.xack(self.stream, self.group, *ids)
            pipe.xdel(self.stream, *ids)
            pipe.decrby(self._queued_key, len(observations))
            pipe.incrby(self._applied_key, len(observations))
            await pipe.execute()
        OBSERVATIONS.labels("applied").inc(len(observations))
        return len(observations)

    async def consume_forever(self) -> None:
        backoff_s = 0.1
        while True:
            try:
                await self.drain_once(self.settings.ingest_block_ms)
                backoff_s = 0.1
            except asyncio.CancelledError:
                raise
            except (SafeplanError, RedisError, OSError) as exc:
                log.warning("ingest_consumer_retry", error=str(exc), backoff_s=backoff_s)
                self._group_ready = False
                await asyncio.sleep(backoff_s)
                backoff_s = min(backoff_s * 2, 5.0)


def _corridor_states(
    statements: Sequence[Any], results: Sequence[Sequence[dict[str, Any]]]
) -> dict[tuple[str, str], str]:
    out: dict[tuple[str, str], str] = {}
    for statement, rows in zip(statements, results, strict=True):
        if statement.query != "recompute_corridors":
            continue
        for row in rows:
            clearance = row["clearance_m"]
            state = "blocked" if row["blocked"] else "open"
            out[(row["source"], row["target"])] = (
                f"clearance {clearance:.2f} m (min {row['min_distance_m']:.2f} m), {state}"
            )
    return out
