"""gather_or_cancel: results in order, a bound on how many run, the rest cancelled on
the first failure."""

from __future__ import annotations

import asyncio

import pytest

from services.aio import gather_or_cancel


async def test_results_come_in_order_with_at_most_limit_running() -> None:
    running = peak = 0

    async def job(k: int) -> int:
        nonlocal running, peak
        running += 1
        peak = max(peak, running)
        await asyncio.sleep(0.01 * (5 - k))
        running -= 1
        return k

    assert await gather_or_cancel((job(k) for k in range(5)), limit=2) == [0, 1, 2, 3, 4]
    assert peak == 2
    assert await gather_or_cancel([]) == []


async def test_the_first_failure_cancels_the_rest() -> None:
    cancelled: list[int] = []

    async def slow(k: int) -> int:
        try:
            await asyncio.sleep(30)
        except asyncio.CancelledError:
            cancelled.append(k)
            raise
        return k

    async def fails() -> int:
        await asyncio.sleep(0)
        raise ValueError("no")

    with pytest.raises(ValueError, match="no"):
        await gather_or_cancel([slow(0), fails(), slow(2)])
    assert sorted(cancelled) == [0, 2]
