"""How a name is written in the EKG: what the planner grounds words onto and the
validator resolves a plan's arguments against."""

from __future__ import annotations

import re


def normalize_name(text: str) -> str:
    """`"Dining Table"` -> `dining_table`."""
    return re.sub(r"[\s\-]+", "_", text.strip().lower())
