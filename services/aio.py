"""asyncio helpers the services share."""

from __future__ import annotations

import asyncio
from collections.abc import Awaitable, Iterable
from typing import TypeVar

T = TypeVar("T")


async def gather_or_cancel(awaitables: Iterable[Awaitable[T]], limit: int | None = None) -> list[T]:
    """The results in order, at most `limit` running at once. When one fails the rest
    are cancelled (and awaited) before its error is raised: no work, connection or
    admission slot elsewhere is held for an answer nobody will read."""
    gate = asyncio.Semaphore(limit) if limit is not None else None

    async def gated(awaitable: Awaitable[T]) -> T:
        if gate is None:
            return await awaitable
        async with gate:
            return await awaitable

    tasks = [asyncio.ensure_future(gated(a)) for a in awaitables]
    try:
        return list(await asyncio.gather(*tasks))
    except BaseException:
        for task in tasks:
            task.cancel()
        await asyncio.gather(*tasks, return_exceptions=True)
        raise
