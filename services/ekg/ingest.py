"""Observation ingest: dedupe, critical-first application, a stream for the rest.

`submit` checks a batch against the graph (one round of lookups), then one Lua script
sorts out the duplicates and queues the new non-critical observations on a Redis
stream, marking them seen in the same atomic step (what is queued is applied later by
the consumer; what is marked was queued). Critical observations (obstacles, people,
thresholds crossed) are applied before the answer and raise their events at once; they
count as seen only once they are applied, so a retry after a failure is applied again,
never taken for a duplicate (applying an observation twice changes nothing).

Dedup is scoped to the graph it protects: the seen sets are keyed by the scene's
`generation` (a new one at every scene load), so after a reset the same
`(sensor_id, seq)` is new again, and what was queued for a replaced graph is dropped.

The stream is drained in batches by `consume_forever` (a consumer group, so several
EKG replicas share the work and a crashed consumer's entries are claimed by another).
An observation the consumer cannot apply is tried again up to `ingest_max_attempts`
times, then moved to a dead-letter stream (`GET /ekg/ingest` counts them), so one
poison entry never stalls the rest.
"""

from __future__ import annotations

import asyncio
import math
import os
import socket
import time
from collections.abc import Sequence
from typing import Any

import orjson
import redis.asyncio as aioredis
import structlog
from prometheus_client import Counter, Histogram
from pydantic import TypeAdapter, ValidationError
from redis.exceptions import RedisError, ResponseError

from services.contracts.ekg import IngestResult, IngestStatus
from services.contracts.errors import InvalidInput, SafeplanError, Unavailable
from services.domain.observations import Observation, ObstacleObservation
from services.ekg.apply import (
    EntityFacts,
    Limits,
    check_batch,
    is_critical,
    names_to_apply,
    placement_targets,
    plan_writes,
    referenced_names,
)
from services.ekg.events import EventBus, stream_entries
from services.ekg.store import GraphStore
from services.settings import EKGSettings

log = structlog.get_logger(__name__)

OBSERVATIONS = Counter("safeplan_ekg_observations_total", "Observations by outcome", ["outcome"])
APPLY_SECONDS = Histogram(
    "safeplan_ekg_apply_seconds", "Time to apply one batch of observations", ["path"]
)

ENTRIES_PER_READ = 100
CLAIM_EVERY_S = 10.0
CLAIM_IDLE_MS = 30_000
DEAD_LETTERS_KEPT = 10_000
NO_SCENE = "none"  # the generation of a graph no scene was loaded into

_OBSERVATION_LIST: TypeAdapter[list[Observation]] = TypeAdapter(list[Observation])
_TRANSIENT = (Unavailable, RedisError, OSError)

# KEYS: stream, queued counter, duplicates counter. ARGV: ttl, generation, n, then per
# observation its seen-set key, its seq, 1 when critical, and its JSON (empty when
# critical). Flags: 0 duplicate, 1 queued (and marked seen), 2 to apply now (not marked:
# `_MARK_SEEN` marks it once it is applied).
_DEDUPE_ENQUEUE = """
local ttl = tonumber(ARGV[1])
local generation = ARGV[2]
local n = tonumber(ARGV[3])
local flags = {}
local batch = {}
local in_batch = {}
local dups = 0
for i = 0, n - 1 do
  local key = ARGV[4 + i * 4]
  local seq = ARGV[5 + i * 4]
  local critical = ARGV[6 + i * 4]
  local id = key .. ' ' .. seq
  if in_batch[id] or redis.call('SISMEMBER', key, seq) == 1 then
    flags[i + 1] = 0
    dups = dups + 1
  else
    in_batch[id] = true
    if critical == '1' then
      flags[i + 1] = 2
    else
      redis.call('SADD', key, seq)
      redis.call('EXPIRE', key, ttl)
      flags[i + 1] = 1
      batch[#batch + 1] = ARGV[7 + i * 4]
    end
  end
end
if #batch > 0 then
  redis.call('XADD', KEYS[1], '*', 'n', #batch, 'g', generation, 'a', 0,
             'o', '[' .. table.concat(batch, ',') .. ']')
  redis.call('INCRBY', KEYS[2], #batch)
end
if dups > 0 then
  redis.call('INCRBY', KEYS[3], dups)
end
return flags
"""

# ARGV: ttl, then pairs of seen-set key and seq.
_MARK_SEEN = """
local ttl = tonumber(ARGV[1])
for i = 2, #ARGV, 2 do
  redis.call('SADD', ARGV[i], ARGV[i + 1])
  redis.call('EXPIRE', ARGV[i], ttl)
end
return 1
"""


def check_stamps(observations: Sequence[Observation], now_s: float, max_skew_s: float) -> None:
    """Refuse stamps ahead of the server clock by more than `max_skew_s`: a stamp from
    the future would keep its sensor fresh for ever (the stale-sensor check reads it)."""
    errors = [
        {
            "loc": ["body", "observations", i, "stamp"],
            "path": f"observations[{i}].stamp",
            "msg": f"stamp {obs.stamp} is {obs.stamp - now_s:.3g} s ahead of the EKG's clock "
            f"({now_s:.3f}); at most {max_skew_s} s of clock skew is allowed",
            "type": "stamp_in_future",
        }
        for i, obs in enumerate(observations)
        if not math.isfinite(obs.stamp) or obs.stamp > now_s + max_skew_s
    ]
    if errors:
        raise InvalidInput(
            f"{len(errors)} observation(s) stamped in the future: {errors[0]['msg']}",
            errors=errors,
        )


class Ingestor:
    def __init__(
        self,
        store: GraphStore,
        redis: aioredis.Redis,
        events: EventBus,
        settings: EKGSettings,
        prefix: str,
    ) -> None:
        self.store = store
        self.redis = redis
        self.events = events
        self.settings = settings
        self.stream = f"{prefix}observations"
        self.dead_stream = f"{prefix}observations:dead"
        self.group = "ingest"
        self.consumer = f"{socket.gethostname()}-{os.getpid()}"
        self._seen_prefix = f"{prefix}seen:"
        self._queued_key = f"{prefix}ingest:queued"
        self._applied_key = f"{prefix}ingest:applied_total"
        self._duplicates_key = f"{prefix}ingest:duplicates_total"
        self._dead_key = f"{prefix}ingest:dead_letters_total"
        self._discarded_key = f"{prefix}ingest:discarded_total"
        self._dedupe = redis.register_script(_DEDUPE_ENQUEUE)
        self._mark_seen = redis.register_script(_MARK_SEEN)
        self._group_ready = False
        self._last_claim_s = float("-inf")

    def _seen_key(self, generation: str, sensor_id: str) -> str:
        return f"{self._seen_prefix}{generation}:{sensor_id}"

    # --- the request path ------------------------------------------------------

    async def generation(self) -> str:
        """The id of the graph now loaded: a new one at every scene load."""
        rows = await self.store.run("scene_meta")
        return str(rows[0].get("generation") or NO_SCENE) if rows else NO_SCENE

    async def _holders(self, names: set[str]) -> dict[str, list[str]]:
        holders: dict[str, list[str]] = {}
        if names:
            for row in await self.store.run("placement_holders", {"names": sorted(names)}):
                holders.setdefault(row["child"], []).append(row["holder"])
        return holders

    async def _facts(
        self, observations: Sequence[Observation]
    ) -> tuple[
        dict[str, EntityFacts],
        Limits,
        set[tuple[str, str]] | None,
        str,
        dict[str, list[str]],
    ]:
        facts, robots, generation, holders = await asyncio.gather(
            self._lookup(referenced_names(observations)),
            self.store.run("robots"),
            self.generation(),
            self._holders(placement_targets(observations)),
        )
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
        return facts, limits, corridors, generation, holders

    async def _lookup(self, names: set[str]) -> dict[str, EntityFacts]:
        if not names:
            return {}
        rows = await self.store.run("entities_lookup", {"names": sorted(names)})
        return {row["name"]: EntityFacts.from_row(row) for row in rows}

    async def submit(self, observations: Sequence[Observation]) -> IngestResult:
        """Check, dedupe, apply the critical ones now and queue the rest.

        Raises:
            InvalidInput: when any observation names what is not there, or is stamped in
                the future (nothing applied, nothing marked seen).
            Unavailable: when the graph or Redis does not answer; what was not applied
                is not marked seen, so the same request can simply be sent again.
        """
        check_stamps(observations, time.time(), self.settings.max_stamp_skew_s)
        facts, limits, corridors, generation, holders = await self._facts(observations)
        check_batch(observations, facts, corridors, holders)
        critical = [is_critical(o, facts, limits) for o in observations]
        args: list[Any] = [self.settings.dedup_ttl_s, generation, len(observations)]
        for obs, crit in zip(observations, critical, strict=True):
            args += [
                self._seen_key(generation, obs.sensor_id),
                obs.seq,
                1 if crit else 0,
                b"" if crit else _queued_json(obs),
            ]
        try:
            flags = await self._dedupe(
                keys=[self.stream, self._queued_key, self._duplicates_key], args=args
            )
            now = [o for o, f in zip(observations, flags, strict=True) if int(f) == 2]
            queued = sum(1 for f in flags if int(f) == 1)
            duplicates = sum(1 for f in flags if int(f) == 0)
            if now:
                with APPLY_SECONDS.labels("critical").time():
                    await self._apply(now, facts, [True] * len(now))
                await self._mark_applied(now, generation)
        except (RedisError, OSError) as exc:
            raise Unavailable(f"Redis did not answer: {exc}") from exc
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

    async def _mark_applied(self, observations: Sequence[Observation], generation: str) -> None:
        """Mark applied observations seen. If Redis fails here they are applied but not
        marked: a re-send applies them again, which changes nothing."""
        args: list[Any] = [self.settings.dedup_ttl_s]
        for obs in observations:
            args += [self._seen_key(generation, obs.sensor_id), obs.seq]
        try:
            await self._mark_seen(args=args)
            await self.redis.incrby(self._applied_key, len(observations))
        except (RedisError, OSError) as exc:
            log.warning("dedupe_mark_failed", count=len(observations), error=str(exc))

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
            pending, applied, duplicates, dead, discarded = await self.redis.mget(
                self._queued_key,
                self._applied_key,
                self._duplicates_key,
                self._dead_key,
                self._discarded_key,
            )
        except (RedisError, OSError) as exc:
            raise Unavailable(f"Redis did not answer: {exc}") from exc
        return IngestStatus(
            pending=max(0, int(pending or 0)),
            applied_total=int(applied or 0),
            duplicates_total=int(duplicates or 0),
            dead_letters=int(dead or 0),
            discarded_total=int(discarded or 0),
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
        """Apply what one read of the stream returns; return how many observations were
        applied. Entries queued for a graph since replaced are dropped; an observation
        that fails for a reason other than an unavailable store or Redis is queued again
        on its own, and dead-lettered after `ingest_max_attempts` tries."""
        await self._ensure_group()
        entries = await self._read_entries(block_ms)
        if not entries:
            return 0
        generation = await self.generation()
        batch: list[tuple[Observation, int]] = []  # with the attempts made so far
        discarded = 0
        # (what could not be applied, as JSON; attempts; the error; how many observations)
        dead: list[tuple[str, int, str, int]] = []
        for _entry_id, fields in entries:
            count = int(fields.get("n") or 0)
            queued_for = fields.get("g")  # entries queued before generations had none
            if queued_for is not None and queued_for != generation:
                discarded += count
                continue
            attempts = int(fields.get("a") or 0)
            try:
                parsed = _OBSERVATION_LIST.validate_json(fields.get("o", ""))
            except ValidationError as exc:
                dead.append((fields.get("o", ""), attempts + 1, f"unreadable entry: {exc}", count))
                continue
            batch.extend((obs, attempts) for obs in parsed)
        applied, retry = await self._apply_queued(batch)
        for obs, attempts, error in retry:
            if attempts + 1 >= self.settings.ingest_max_attempts:
                dead.append((_queued_json(obs).decode(), attempts + 1, error, 1))
        requeue = [
            (obs, attempts + 1)
            for obs, attempts, _error in retry
            if attempts + 1 < self.settings.ingest_max_attempts
        ]
        dead_count = sum(count for *_, count in dead)
        ids = [entry_id for entry_id, _ in entries]
        async with self.redis.pipeline(transaction=True) as pipe:
            for obs, attempts in requeue:
                pipe.xadd(
                    self.stream,
                    {
                        "n": 1,
                        "g": generation,
                        "a": attempts,
                        "o": b"[" + _queued_json(obs) + b"]",
                    },
                )
            for raw, attempts, error, _count in dead:
                pipe.xadd(
                    self.dead_stream,
                    {"o": raw, "attempts": attempts, "error": error[:2000], "at": time.time()},
                    maxlen=DEAD_LETTERS_KEPT,
                    approximate=True,
                )
            pipe.xack(self.stream, self.group, *ids)
            pipe.xdel(self.stream, *ids)
            pipe.decrby(self._queued_key, applied + dead_count + discarded)
            pipe.incrby(self._applied_key, applied)
            if dead:
                pipe.incrby(self._dead_key, dead_count)
            if discarded:
                pipe.incrby(self._discarded_key, discarded)
            await pipe.execute()
        for raw, attempts, error, _count in dead:
            log.error("ingest_dead_letter", attempts=attempts, error=error, observation=raw[:500])
        if discarded:
            log.info("ingest_discarded_for_replaced_graph", count=discarded)
        OBSERVATIONS.labels("applied").inc(applied)
        OBSERVATIONS.labels("dead_letter").inc(dead_count)
        OBSERVATIONS.labels("discarded").inc(discarded)
        return applied

    async def _apply_queued(
        self, batch: Sequence[tuple[Observation, int]]
    ) -> tuple[int, list[tuple[Observation, int, str]]]:
        """Apply queued observations in chunks; a chunk that fails for a reason of its
        own (not an unavailable store) is applied one observation at a time, so only
        the bad ones are left. Returns how many were applied and the failures."""
        applied = 0
        failed: list[tuple[Observation, int, str]] = []
        size = self.settings.ingest_batch_size
        for start in range(0, len(batch), size):
            chunk = batch[start : start + size]
            try:
                await self._apply_chunk([obs for obs, _ in chunk])
                applied += len(chunk)
                continue
            except _TRANSIENT:
                raise
            except Exception as exc:  # isolated below, one at a time
                if len(chunk) == 1:
                    failed.append((chunk[0][0], chunk[0][1], _describe(exc)))
                    continue
            for obs, attempts in chunk:
                try:
                    await self._apply_chunk([obs])
                    applied += 1
                except _TRANSIENT:
                    raise
                except Exception as exc:  # the observation's own failure
                    failed.append((obs, attempts, _describe(exc)))
        return applied, failed

    async def _apply_chunk(self, observations: list[Observation]) -> None:
        with APPLY_SECONDS.labels("queued").time():
            # checked at submit; only what plan_writes reads is looked up again
            facts = await self._lookup(names_to_apply(observations))
            await self._apply(observations, facts, [False] * len(observations))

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


def _queued_json(obs: Observation) -> bytes:
    """An observation as queued: what its sender set, and nothing it did not (a field
    read back as an explicit null would count as set, and clear the property)."""
    return orjson.dumps(obs.model_dump(mode="json", exclude_unset=True))


def _describe(exc: BaseException) -> str:
    message = exc.message if isinstance(exc, SafeplanError) else str(exc)
    return f"{type(exc).__name__}: {message}"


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
