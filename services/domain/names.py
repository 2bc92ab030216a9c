"""How a name is written in the EKG: what the planner grounds words onto and the
validator resolves a plan's arguments against."""

from __future__ import annotations

import re


def normalize_name(text: str) -> str:
    """`"Dining Table"` -> `dining_table`."""
    return re.sub(r"[\s\-]+", "_", text.strip().lower())


ROLES = {
    "baby": "infant", "newborn": "infant", "infant": "infant",
    "toddler": "toddler",
    "kid": "child", "boy": "child", "girl": "child", "child": "child",
    "schoolchild": "child",
    "elderly": "elderly", "senior": "elderly", "older adult": "elderly",
}  # fmt: skip
"""People's roles as the knowledge base's rules name them: a baby is an infant."""


def canonical_role(role: object) -> str:
    """`"Baby"` -> `infant`, `"kid"` -> `child`; any other role as written (lower case)."""
    text = str(role or "").strip().lower().replace("_", " ")
    return ROLES.get(text, text)
