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
_SYMBOL = re.compile(
    r"^(located|holding|open|closed|at|near|released)\((\d)\)$|^hand_empty$"
    r"|^(set|unset)\((\d)=([a-z_]+)\)$|^(into|onto)\((\d)>(\d)\)$|^toggle\((\d)\)$"
)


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
    required: int | None = None  # how many arguments must be given (None: all)
    affords: tuple[frozenset[str], ...] = ()  # per argument: any of these will do

    @property
    def arity(self) -> int:
        return len(self.args)

    @property
    def min_arity(self) -> int:
        return self.arity if self.required is None else self.required

    def signature(self) -> str:
        """`fill(container, place?)`."""
        kinds = [k if i < self.min_arity else f"{k}?" for i, k in enumerate(self.args)]
        return f"{self.name}({', '.join(kinds)})"

    def affordances(self, index: int) -> frozenset[str]:
        return self.affords[index] if index < len(self.affords) else frozenset()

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
        kinds = [str(k) for k in spec["args"]]
        optional = [k.endswith("?") for k in kinds]
        if any(optional) and optional != sorted(optional):
            raise InvalidInput(f"{path}: {name}: optional arguments come last")
        affords = spec.get("affords", [])
        if len(affords) > len(kinds):
            raise InvalidInput(f"{path}: {name}: affords names more arguments than it takes")
        primitive = Primitive(
            name=name,
            args=tuple(k.rstrip("?") for k in kinds),  # type: ignore[misc]
            required=optional.index(True) if any(optional) else None,
            affords=tuple(frozenset(a) for a in affords),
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
