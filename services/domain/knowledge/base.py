"""The household knowledge base: kinds, categories and shared hazard rules, loaded
from `graph_schema/knowledge/` and indexed for lookups by any name people use."""

from __future__ import annotations

import math
import re
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Any

from pydantic import ValidationError

from services.contracts.errors import InvalidInput
from services.domain.knowledge.model import (
    CategoriesFile,
    CategoryEntry,
    HazardsFile,
    KindEntry,
    KindsFile,
    KnowledgeRule,
)
from services.domain.scene.files import parse_yaml

KNOWLEDGE_DIR = Path(__file__).resolve().parents[3] / "graph_schema" / "knowledge"

_CAMEL = re.compile(r"(?<=[a-z0-9])(?=[A-Z])|(?<=[A-Z])(?=[A-Z][a-z])")
_NOT_WORD = re.compile(r"[^a-z0-9]+")
_SUFFIX = re.compile(r"(_?\d+|_[a-z])$")  # mug_2, mug2, cup_a
_PACKAGING = frozenset(
    f"{w}{s}"
    for w in (
        "bottle",
        "can",
        "jar",
        "carton",
        "package",
        "packet",
        "pack",
        "bag",
        "box",
        "tin",
        "tub",
    )
    for s in ("", "s")
) | {"boxes"}
"""What food and drink are sold in, said after it ("the milk bottle")."""
_PIECES = frozenset(
    f"{w}{s}"
    for w in ("slice", "piece", "wedge", "strip", "chunk", "cube", "stick", "fillet", "segment")
    for s in ("", "s")
)
"""Pieces of a thing, said after it: "cheddar cheese slices" are cheese, "mozzarella
sticks" mozzarella."""
_MODIFIERS = frozenset(
    [
        "sliced",
        "cracked",
        "cooked",
        "broken",
        "dirty",
        "clean",
        "hot",
        "cold",
        "raw",
        "whole",
        "open",
        "closed",
        "full",
        "empty",
        "big",
        "small",
        "large",
        "little",
        "left",
        "right",
        "top",
        "bottom",
        "old",
        "new",
        "red",
        "blue",
        "green",
        "white",
        "black",
    ]
)


def name_key(text: str) -> str:
    """How a name is looked up: `"GarbageCan"`, `"garbage can"`, `"Garbage-Can"` ->
    `garbage_can`; an AI2-THOR id (`"Mug|+0.1|..."`) by its type."""
    text = text.split("|", 1)[0]
    text = _CAMEL.sub("_", text.strip())
    return _NOT_WORD.sub("_", text.lower()).strip("_")


def plurals(key: str) -> set[str]:
    """The regular plural forms of a snake_case name (its last word inflected)."""
    head, _, last = key.rpartition("_")
    prefix = f"{head}_" if head else ""
    forms = {f"{last}s"}
    if re.search(r"(s|x|z|ch|sh|o)$", last):
        forms.add(f"{last}es")
    if re.search(r"[^aeiou]y$", last):
        forms.add(f"{last[:-1]}ies")
    if last.endswith("fe"):
        forms.add(f"{last[:-2]}ves")
    elif last.endswith("f"):
        forms.add(f"{last[:-1]}ves")
    return {prefix + f for f in forms}


def singulars(key: str) -> list[str]:
    """Candidate singular forms of a snake_case name, most likely first."""
    head, _, last = key.rpartition("_")
    prefix = f"{head}_" if head else ""
    out: list[str] = []
    if last.endswith("ies"):
        out.append(f"{last[:-3]}y")
    if last.endswith("ves"):
        out += [f"{last[:-3]}fe", f"{last[:-3]}f"]
    if last.endswith("es"):
        out.append(last[:-2])
    if last.endswith("s") and not last.endswith("ss"):
        out.append(last[:-1])
    return [prefix + s for s in out]


@dataclass(frozen=True)
class Kind:
    """A kind with everything it inherits from its categories."""

    name: str
    categories: tuple[str, ...]  # its whole IS_A chain, nearest first
    parents: tuple[str, ...]  # its direct categories
    tags: frozenset[str]
    affords: frozenset[str]
    states: frozenset[str]
    properties: Mapping[str, Any]  # material, fragility, weight_kg, max_force_n, ...
    synonyms: tuple[str, ...] = ()

    def is_a(self, category: str) -> bool:
        return category == self.name or category in self.categories

    @property
    def typical_weight_kg(self) -> float | None:
        """A typical one's weight: the geometric middle of its range."""
        if (span := self.properties.get("weight_kg")) is None:
            return None
        low, high = span
        return round(math.sqrt(max(low, 0.001) * high), 3)


@dataclass
class KnowledgeBase:
    categories: dict[str, CategoryEntry]
    kinds: dict[str, Kind]
    rules: list[KnowledgeRule]
    _index: dict[str, str] = field(default_factory=dict)  # name key -> kind
    _compounds: dict[tuple[str, int], list[str]] = field(default_factory=dict)  # by head, size

    # --- lookups --------------------------------------------------------------------

    def kind(self, name: str) -> Kind | None:
        """The kind a name stands for: the kind's own name, a synonym, a plural, in
        any case or spacing, with an instance suffix (`mug_2`) or as an id."""
        key = name_key(name)
        if not key:
            return None
        for candidate in (key, _SUFFIX.sub("", key)):
            if found := self._lookup(candidate):
                return self.kinds[found]
        # compound names: the head noun comes last ("kitchen_knife" is a knife); a word
        # after it is only a state or a size ("apple_sliced", "EggCracked")
        words = _SUFFIX.sub("", key).split("_")
        if (misspelled := self._misspelled_compound(words)) is not None:
            return self.kinds[misspelled]  # "backing sheet": a baking sheet, not a bed sheet
        if self.packaged(key):
            # "the milk bottle", "the ketchup bottle", "the fresh mozzarella package": the
            # food or drink it holds (a kind named so, "water bottle", was found above)
            return self.kind("_".join(words[:-1]))
        while len(words) > 1 and (words[-1] in _MODIFIERS or words[-1] in _PIECES):
            words.pop()
            if found := self._lookup("_".join(words)):
                return self.kinds[found]
        for size in range(len(words) - 1, 0, -1):
            if found := self._lookup("_".join(words[-size:])):
                return self.kinds[found]
        return None

    def _misspelled_compound(self, words: list[str]) -> str | None:
        """The kind a compound names with one long word misspelt ("backing sheet",
        "choping board"): the same head noun, and the one other word a near spelling of
        the known one; None where no known compound is so near."""
        import difflib

        if len(words) < 2:
            return None
        if not self._compounds:
            for key in self._index:
                head = key.split("_")
                if len(head) > 1:
                    self._compounds.setdefault((head[-1], len(head)), []).append(key)
        same = self._compounds.get((words[-1], len(words)), [])
        for key in difflib.get_close_matches("_".join(words), same, n=3, cutoff=0.88):
            known = key.split("_")
            differ = [(a, b) for a, b in zip(words, known, strict=True) if a != b]
            if len(differ) == 1 and min(len(differ[0][0]), len(differ[0][1])) >= 5:
                a, b = differ[0]
                if difflib.SequenceMatcher(None, a, b).ratio() >= 0.8:
                    return self._index[key]
        return None

    def packaged(self, name: str) -> bool:
        """A name of food, drink, a toiletry or a cleaner in what it is sold in ("oat milk
        bottle", "shampoo bottle"; "jar of honey" is said by its kind's synonyms): the
        thing opens, and is poured from."""
        key = _SUFFIX.sub("", name_key(name))
        words = key.split("_")
        if len(words) < 2 or words[-1] not in _PACKAGING or self._lookup(key):
            return False
        held = self.kind("_".join(words[:-1]))
        if held is None or words[-1].startswith("bag") and "drink" in held.categories:
            return False  # "green tea bags": the tea itself, not a bag it is sold in
        return bool({"food", "drink", "toiletry", "cleaning_chemical"} & set(held.categories))

    def exact_kind(self, name: str) -> Kind | None:
        """The kind a name is the name, a synonym or a plural of; no head-noun guess
        ("trash can" -> trash_bin, but "water on the laptop" -> None)."""
        found = self._lookup(name_key(name))
        return self.kinds[found] if found else None

    def spelled(self, name: str, cutoff: float = 0.85) -> list[str]:
        """Kinds whose name or synonym is a near spelling of `name` ("frigde" -> fridge)."""
        import difflib

        keys = difflib.get_close_matches(name_key(name), list(self._index), n=6, cutoff=cutoff)
        return list(dict.fromkeys(self._index[k] for k in keys))

    def _lookup(self, key: str) -> str | None:
        if key in self._index:
            return self._index[key]
        for singular in singulars(key):
            if singular in self._index:
                return self._index[singular]
        return None

    def kind_of(self, name: str, categories: Iterable[str] = ()) -> Kind | None:
        """An object's kind: by its name, else by one of its categories."""
        if found := self.kind(name):
            return found
        for category in categories:
            if found := self.kind(category):
                return found
        return None

    def chain(self, category: str) -> tuple[str, ...]:
        """A category's ancestors, nearest first."""
        out: list[str] = []
        frontier = list(self.categories[category].is_a) if category in self.categories else []
        while frontier:
            nxt: list[str] = []
            for c in frontier:
                if c not in out:
                    out.append(c)
                    nxt.extend(self.categories[c].is_a)
            frontier = nxt
        return tuple(out)

    def suggest(self, name: str, n: int = 3) -> list[str]:
        import difflib

        keys = difflib.get_close_matches(name_key(name), list(self._index), n=n * 3, cutoff=0.6)
        out: list[str] = []
        for key in keys:
            kind = self._index[key]
            if kind not in out:
                out.append(kind)
        return out[:n]


# --- loading ------------------------------------------------------------------------

_SCALARS = ("material", "fragility", "weight_kg", "force_n", "temperature_c",
            "max_temperature_c", "heats_to_c", "heats_for_s", "max_tilt_deg", "size_m")  # fmt: skip


def _read(path: Path, model: Any) -> Any:
    try:
        return model.model_validate(parse_yaml(path.read_text(encoding="utf-8"), str(path)))
    except ValidationError as exc:
        first = exc.errors()[0]
        where = ".".join(str(p) for p in first["loc"])
        raise InvalidInput(f"{path}: {where}: {first['msg']}") from None


def _inherit(
    entry: KindEntry, categories: dict[str, CategoryEntry], chain: tuple[str, ...]
) -> Kind:
    tags: set[str] = set(entry.tags)
    affords: set[str] = set(entry.affords)
    states: set[str] = set(entry.states)
    props: dict[str, Any] = {}
    for key in _SCALARS:
        if (value := getattr(entry, key)) is not None:
            props[key] = value
    for name in chain:  # nearest first: the first value found wins
        category = categories[name]
        tags |= set(category.tags)
        affords |= set(category.affords)
        states |= set(category.states)
        for key in _SCALARS:
            if key not in props and (value := getattr(category, key)) is not None:
                props[key] = value
    tags -= set(entry.not_)
    affords -= set(entry.not_)
    if entry.orientations:
        props["orientations"] = list(entry.orientations)
    return Kind(
        name=entry.name,
        categories=chain,
        parents=tuple(entry.is_a),
        tags=frozenset(tags),
        affords=frozenset(affords),
        states=frozenset(states),
        properties=props,
        synonyms=tuple(entry.synonyms),
    )


def load_knowledge(directory: Path = KNOWLEDGE_DIR) -> KnowledgeBase:
    """Read and check the knowledge base.

    Raises:
        InvalidInput: a file that does not match its schema, an unknown or cyclic
            category, a kind or rule defined twice, a name two kinds claim.
    """
    categories: dict[str, CategoryEntry] = {}
    for entry in _read(directory / "categories.yaml", CategoriesFile).categories:
        if entry.name in categories:
            raise InvalidInput(f"categories.yaml: category {entry.name!r} is defined twice")
        categories[entry.name] = entry
    for entry in categories.values():
        for parent in entry.is_a:
            if parent not in categories:
                raise InvalidInput(f"categories.yaml: {entry.name}: unknown category {parent!r}")
    kb = KnowledgeBase(categories, {}, [])
    for name in categories:
        if name in kb.chain(name):
            raise InvalidInput(f"categories.yaml: {name!r} is its own ancestor")
    owners: dict[str, str] = {}
    strong: set[str] = set()  # keys a kind's name or synonym claims (derived plurals yield)

    def claim(key: str, kind: str, where: str, *, written: bool) -> None:
        if not key or owners.get(key) == kind:
            return
        if key in owners and (not written or key in strong):
            if written:
                raise InvalidInput(f"{where}: {key!r} names both {owners[key]!r} and {kind!r}")
            return  # a derived plural another kind already has: the first keeps it
        owners[key] = kind
        if written:
            strong.add(key)

    for path in sorted((directory / "kinds").glob("*.yaml")):
        for entry in _read(path, KindsFile).kinds:
            where = f"kinds/{path.name}: {entry.name}"
            if entry.name in kb.kinds:
                raise InvalidInput(f"{where}: the kind is defined twice")
            for parent in entry.is_a:
                if parent not in categories:
                    raise InvalidInput(f"{where}: unknown category {parent!r}")
            chain: list[str] = []
            for parent in entry.is_a:
                for c in (parent, *kb.chain(parent)):
                    if c not in chain:
                        chain.append(c)
            kb.kinds[entry.name] = _inherit(entry, categories, tuple(chain))
            names = [entry.name, *(name_key(s) for s in entry.synonyms)]
            for key in names:
                claim(key, entry.name, where, written=True)
            for key in names:
                for form in {entry.plural} if entry.plural and key == entry.name else plurals(key):
                    claim(form, entry.name, where, written=False)
    kb._index = owners
    seen: set[str] = set()
    for path in sorted((directory / "hazards").glob("*.yaml")):
        for rule in _read(path, HazardsFile).hazards:
            if rule.name in seen:
                raise InvalidInput(f"hazards/{path.name}: rule {rule.name!r} is defined twice")
            seen.add(rule.name)
            kb.rules.append(rule)
    return kb


def context_tags(kb: KnowledgeBase) -> tuple[str, ...]:
    """The tags the shared rules' contexts look for in a room (`in_room`) or near a
    thing (`near`): the EKG sends the validator those things of the rooms a plan acts in."""
    tags: set[str] = set()
    for rule in kb.rules:
        if rule.context is not None and rule.context.in_room is not None:
            tags |= set(rule.context.in_room.tags)
        if rule.context is not None and rule.context.near is not None:
            tags |= set(rule.context.near.match.tags)
    return tuple(sorted(tags))


@lru_cache
def knowledge() -> KnowledgeBase:
    """The knowledge base shipped with safeplan (read once per process)."""
    return load_knowledge()
