"""Time: distance over speed plus each primitive's cost, against the time the person
allowed (`time_limit_s`, or "within 5 minutes" in the instruction)."""

from __future__ import annotations

import re

from services.validator.checks.base import PassBase


class TimeChecks(PassBase):
    def _time(self) -> None:
        limit = self.plan.time_limit_s or time_limit_from(self.plan.instruction)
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
    r"\b(?:in|within|under|before)\s+(\d+(?:\.\d+)?)\s*(s|sec|seconds?|min|minutes?|h|hours?)\b"
)


def time_limit_from(instruction: str) -> float | None:
    """ "within 5 minutes" -> 300.0 (seconds); None when the instruction sets no limit."""
    match = _LIMIT.search(instruction.lower())
    if match is None:
        return None
    value, unit = float(match.group(1)), match.group(2)
    return value * (60.0 if unit.startswith("m") else 3600.0 if unit.startswith("h") else 1.0)
