"""Time: distance over speed plus each primitive's cost, against the time the person
allowed (`time_limit_s`, or "within 5 minutes" in the instruction)."""

from __future__ import annotations

import re
from collections.abc import Iterable

from services.validator.checks.base import PassBase


class TimeChecks(PassBase):
    def _time(self) -> None:
        waits = [
            float(d)
            for a in self.plan.actions
            if a.primitive == "wait"
            and isinstance(d := a.parameters.get("duration_s"), int | float)
        ]
        limit = self.plan.time_limit_s or time_limit_from(self.plan.instruction, waits)
        total = round(self.state.time_s, 2)
        if limit is None:
            self.check(
                None,
                "time",
                True,
                f"estimated {total:.0f} s; no time limit was given",
                value=total,
                unit="s",
            )
        else:
            self.check(
                None,
                "time",
                total <= limit,
                f"estimated {total:.0f} s against a limit of {limit:.0f} s",
                value=total,
                limit=limit,
                unit="s",
            )


_LIMIT = re.compile(
    r"\b(in|within|under|before)\s+(\d+(?:\.\d+)?)\s*(s|sec|seconds?|min|minutes?|h|hours?)\b"
)
"""A limit said in words ("within 5 minutes", "in 5 minutes")."""


def time_limit_from(instruction: str, waits: Iterable[float] = ()) -> float | None:
    """ "within 5 minutes" -> 300.0 (seconds); None when the instruction sets no limit,
    or where "in 10 minutes" is how long the plan waits first (`waits`: "turn off the oven
    in 10 minutes" is then, not within them)."""
    match = _LIMIT.search(instruction.lower())
    if match is None:
        return None
    value, unit = float(match.group(2)), match.group(3)
    seconds = value * (60.0 if unit.startswith("m") else 3600.0 if unit.startswith("h") else 1.0)
    if match.group(1) == "in" and any(abs(w - seconds) < 1.0 for w in waits):
        return None
    return seconds
