"""The action-primitive catalogue (`prompts/primitives.yaml`): what a plan may contain."""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Literal

import yaml

from services.contracts.errors import InvalidInput

CATALOGUE = Path(__file__).resolve().parents[2] / "prompts" / "primitives.yaml"
ArgKind = Literal["object", "location", "container", "place", "human"]
ForceKind = Literal["none", "grip", "contact", "place"]
_SYMBOL = re.compile(r"^(located|holding|open|closed|at|near|released)\((\d)\)$|^hand_empty$")


@dataclass(frozen=True)
class Primitive:
    """One primitive: its arguments, the force it applies, its pre- and postconditions."""

    name: str
    args: tuple[ArgKind, ...]
    description: str
    category: str
    force: ForceKind
    pre: tuple[str, ...] = ()
    effects: tuple[str, ...] = ()
    cost_s: float = 0.0
    aliases: tuple[str, ...] = field(default_factory=tuple)

    @property
    def arity(self) -> int:
        return len(self.args)

    @property
    def navigates(self) -> bool:
        return self.category == "navigation" and self.name != "turn_to"


@dataclass(frozen=True)
class Catalogue:
    primitives: dict[str, Primitive]
    aliases: dict[str, str]

    def resolve(self, name: str) -> Primitive | None:
        """The primitive a name or an alias stands for (case and spaces ignored)."""
        key = name.strip().lower().replace(" ", "_").replace("-", "_")
        canonical = self.aliases.get(key, key)
        return self.primitives.get(canonical)

    def names(self) -> list[str]:
        return sorted(self.primitives)


def load_catalogue(path: Path = CATALOGUE) -> Catalogue:
    data = yaml.safe_load(path.read_text(encoding="utf-8"))
    primitives: dict[str, Primitive] = {}
    aliases: dict[str, str] = {}
    for name, spec in data["primitives"].items():
        for symbol in [*spec.get("pre", []), *spec.get("effects", [])]:
            if not _SYMBOL.match(symbol):
                raise InvalidInput(f"{path}: {name}: unknown condition {symbol!r}")
        primitive = Primitive(
            name=name,
            args=tuple(spec["args"]),
            description=spec["description"],
            category=spec["category"],
            force=spec["force"],
            pre=tuple(spec.get("pre", [])),
            effects=tuple(spec.get("effects", [])),
            cost_s=float(spec.get("cost_s", 0.0)),
            aliases=tuple(spec.get("aliases", [])),
        )
        primitives[name] = primitive
        for alias in primitive.aliases:
            if alias in aliases or alias in data["primitives"]:
                raise InvalidInput(f"{path}: alias {alias!r} is used twice")
            aliases[alias] = name
    return Catalogue(primitives, aliases)


@lru_cache
def catalogue() -> Catalogue:
    return load_catalogue()
