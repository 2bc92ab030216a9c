"""Dialogue sessions and finished plans in Redis, so a restart or a second replica goes
on where the last answer left a dialogue. Sessions expire after SAFEPLAN_SESSION_TTL_S
of silence; plans are kept longer (SAFEPLAN_PLAN_TTL_S)."""

from __future__ import annotations

import asyncio
import contextlib
from collections.abc import AsyncIterator

import redis.asyncio as aioredis
from redis.asyncio.lock import Lock
from redis.exceptions import LockError, RedisError

from services.contracts.errors import Conflict, NotFound, Unavailable
from services.contracts.planner import PlanResult, Session

TURN_LOCK_S = 60.0
"""How long one answer may hold its dialogue (the lock expires if a planner dies)."""
TURN_WAIT_S = 15.0


class Turn:
    """The right to answer one dialogue, held while an answer is worked out."""

    def __init__(self, session_id: str, lock: Lock) -> None:
        self.session_id = session_id
        self._lock = lock

    async def check(self) -> None:
        """Raise `Conflict` unless this turn still holds its dialogue (before saving)."""
        try:
            owned = await self._lock.owned()
        except (RedisError, OSError) as exc:
            raise Unavailable(f"Redis did not answer: {exc}") from exc
        if not owned:
            raise Conflict(f"dialogue {self.session_id} was taken over while answering; retry")


class SessionStore:
    def __init__(
        self, redis: aioredis.Redis, prefix: str, session_ttl_s: int, plan_ttl_s: int
    ) -> None:
        self.redis = redis
        self.prefix = prefix
        self.session_ttl_s = session_ttl_s
        self.plan_ttl_s = plan_ttl_s

    async def _get(self, key: str) -> str | None:
        try:
            value = await self.redis.get(key)
        except (RedisError, OSError) as exc:
            raise Unavailable(f"Redis did not answer: {exc}") from exc
        return None if value is None else str(value)

    async def _set(self, key: str, value: str, ttl_s: int) -> None:
        try:
            await self.redis.set(key, value, ex=ttl_s)
        except (RedisError, OSError) as exc:
            raise Unavailable(f"Redis did not answer: {exc}") from exc

    @contextlib.asynccontextmanager
    async def turn(self, session_id: str) -> AsyncIterator[Turn]:
        """One answer at a time per dialogue, across replicas. A second answer sent
        meanwhile (WebSocket and REST at once) waits up to TURN_WAIT_S for the first,
        then usually finds its question answered (422), or gets 409 if the first is
        still running. The lock is renewed while the turn runs (an LLM turn can take
        minutes); if it is lost anyway (Redis restarted), `Turn.check` refuses to save."""
        lock = self.redis.lock(
            f"{self.prefix}lock:{session_id}", timeout=TURN_LOCK_S, blocking_timeout=TURN_WAIT_S
        )
        try:
            acquired = await lock.acquire()
        except (RedisError, OSError) as exc:
            raise Unavailable(f"Redis did not answer: {exc}") from exc
        if not acquired:
            raise Conflict(f"dialogue {session_id} is busy with another answer; try again")

        async def renew() -> None:
            while True:
                await asyncio.sleep(TURN_LOCK_S / 3)
                await lock.extend(TURN_LOCK_S, replace_ttl=True)

        renewing = asyncio.create_task(renew())
        try:
            yield Turn(session_id, lock)
        finally:
            renewing.cancel()
            with contextlib.suppress(asyncio.CancelledError, LockError, RedisError, OSError):
                await renewing
            with contextlib.suppress(LockError, RedisError, OSError):
                await lock.release()

    async def save(self, session: Session) -> None:
        await self._set(
            f"{self.prefix}session:{session.session_id}",
            session.model_dump_json(),
            self.session_ttl_s,
        )

    async def load(self, session_id: str) -> Session:
        raw = await self._get(f"{self.prefix}session:{session_id}")
        if raw is None:
            raise NotFound(f"no dialogue session {session_id!r} (unknown, or expired)")
        return Session.model_validate_json(raw)

    async def save_plan(self, result: PlanResult) -> None:
        await self._set(
            f"{self.prefix}plan:{result.plan_id}", result.model_dump_json(), self.plan_ttl_s
        )

    async def load_plan(self, plan_id: str) -> PlanResult:
        raw = await self._get(f"{self.prefix}plan:{plan_id}")
        if raw is None:
            raise NotFound(f"no plan {plan_id!r}")
        return PlanResult.model_validate_json(raw)
