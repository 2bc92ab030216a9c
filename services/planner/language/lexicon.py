"""The planner's vocabulary (`prompts/lexicon.yaml`), loaded once and indexed for the
grammar: phrases as word tuples, longest first."""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cache
from pathlib import Path
from typing import Any

import yaml

from services.settings import REPO_ROOT

LEXICON = REPO_ROOT / "prompts" / "lexicon.yaml"
Words = tuple[str, ...]


def words_of(text: str) -> Words:
    return tuple(text.split())


@dataclass(frozen=True)
class Family:
    name: str
    needs: tuple[str, ...]
    says: str
    primitives: tuple[str, ...]
    with_role: str = "instrument"


@dataclass(frozen=True)
class PhraseSet:
    """Phrases as word tuples, for a longest-match at a position."""

    phrases: dict[Words, str]
    longest: int

    @classmethod
    def of(cls, mapping: dict[str, str]) -> PhraseSet:
        phrases = {words_of(k): v for k, v in mapping.items()}
        return cls(phrases, max((len(p) for p in phrases), default=0))

    def match(self, tokens: list[str] | tuple[str, ...], at: int = 0) -> tuple[Words, str] | None:
        for size in range(min(self.longest, len(tokens) - at), 0, -1):
            key = tuple(tokens[at : at + size])
            if key in self.phrases:
                return key, self.phrases[key]
        return None

    def __contains__(self, words: object) -> bool:
        return words in self.phrases


@dataclass(frozen=True)
class Lexicon:
    families: dict[str, Family]
    verbs: PhraseSet  # phrase -> family
    separable: dict[tuple[str, str], str]  # ("turn", "on") -> family: "turn the lamp on"
    roles: PhraseSet  # preposition -> role
    polite: PhraseSet
    conditions: PhraseSet
    manner: PhraseSet
    quantities: PhraseSet
    measures: frozenset[str]
    me: frozenset[str]
    people: frozenset[str]
    rooms: PhraseSet
    same_rooms: dict[str, tuple[str, ...]]  # "hall" -> the other words for that room
    beyond_verbs: PhraseSet
    beyond_objects: frozenset[str]
    dishes: frozenset[str]  # beyond to cook or mix; a thing to serve when there
    nouns_too: frozenset[str]
    purposes: PhraseSet  # "to drink" after "something": the thing it is for ("drink")
    goals: PhraseSet  # "make a salsa": a dish the steps said with it make
    makes: PhraseSet  # "make coffee" -> "brew": the words of the step that makes it
    products: frozenset[str]  # "the mixture": what an earlier step made
    after_thing: PhraseSet  # "put the book back": how, after the thing
    cautions: PhraseSet  # "ensuring not to": what follows is how not to do the step
    relatives: PhraseSet  # "the mixer which lies in the cupboard": where, not a name
    joined_with: PhraseSet  # "eggs mixed with cheese": one more thing, as "and"
    parts: frozenset[str]  # "the button on the kettle": the kettle
    with_destination: dict[str, str]
    clean_by_kind: dict[str, str]
    raw: dict[str, Any] = field(repr=False, default_factory=dict)

    def family_of(self, verb: str) -> str | None:
        return self.verbs.phrases.get(words_of(verb))

    def capabilities(self) -> list[str]:
        """What the robot can do, in words, for "I can ..." answers."""
        seen: list[str] = []
        for family in self.families.values():
            if family.says not in seen:
                seen.append(family.says)
        return seen


def _flat(items: list[str]) -> dict[str, str]:
    return {str(i): str(i) for i in items}


def _same(groups: list[list[str]], path: Path) -> dict[str, tuple[str, ...]]:
    """Each room word, by its name key, with the others of its group."""
    out: dict[str, tuple[str, ...]] = {}
    for group in groups:
        keys = [str(w).lower().replace(" ", "_") for w in group]
        for key in keys:
            if key in out:
                raise ValueError(f"{path.name}: {key!r} is in two groups of same_rooms")
            out[key] = tuple(k for k in keys if k != key)
    return out


@cache
def lexicon(path: Path = LEXICON) -> Lexicon:
    raw = yaml.safe_load(path.read_text(encoding="utf-8"))
    bad = [k for k in raw.get("roles", {}) if not isinstance(k, str)]
    if bad:  # YAML 1.1 reads `on:` and `off:` as booleans
        raise ValueError(f"{path.name}: quote the prepositions {bad} under roles")
    families = {
        name: Family(
            name,
            tuple(spec.get("needs", ())),
            spec["says"],
            tuple(spec.get("primitives", ())),
            spec.get("with", "instrument"),
        )
        for name, spec in raw["families"].items()
    }
    verbs: dict[str, str] = {}
    for family, phrases in raw["verbs"].items():
        if family not in families:
            raise ValueError(f"{path.name}: verbs of an unknown family {family!r}")
        for phrase in phrases:
            if str(phrase) in verbs:
                raise ValueError(f"{path.name}: {phrase!r} is a verb of two families")
            verbs[str(phrase)] = family
    separable = {
        (w[0], w[-1]): family
        for phrase, family in verbs.items()
        if len(w := words_of(phrase)) == 2
        and w[1] in {"on", "off", "up", "away", "out", "down", "back", "in", "over"}
    }
    for family, phrases in raw.get("split_verbs", {}).items():
        if family not in families:
            raise ValueError(f"{path.name}: split_verbs of an unknown family {family!r}")
        separable |= {(w[0], w[-1]): family for w in map(words_of, phrases)}
    return Lexicon(
        families=families,
        verbs=PhraseSet.of(verbs),
        separable=separable,
        roles=PhraseSet.of({str(k): str(v) for k, v in raw["roles"].items()}),
        polite=PhraseSet.of(_flat(raw["polite"])),
        conditions=PhraseSet.of(_flat(raw["conditions"])),
        manner=PhraseSet.of(_flat(raw["manner"])),
        quantities=PhraseSet.of(_flat([str(q) for q in raw["quantities"]])),
        measures=frozenset(str(m) for m in raw["measures"]),
        me=frozenset(raw["me"]),
        people=frozenset(raw["people"]),
        rooms=PhraseSet.of(
            _flat([*raw["rooms"], *(w for g in raw.get("same_rooms", []) for w in g)])
        ),
        same_rooms=_same(raw.get("same_rooms", []), path),
        beyond_verbs=PhraseSet.of(_flat(raw["beyond"]["verbs"])),
        beyond_objects=frozenset(raw["beyond"]["objects"]),
        dishes=frozenset(raw["beyond"].get("dishes", ())),
        nouns_too=frozenset(str(w) for w in raw.get("nouns_too", ())),
        purposes=PhraseSet.of({str(k): str(v) for k, v in raw.get("purposes", {}).items()}),
        goals=PhraseSet.of(_flat(raw.get("goals", []))),
        makes=PhraseSet.of({str(k): str(v) for k, v in raw.get("makes", {}).items()}),
        products=frozenset(str(p) for p in raw.get("products", ())),
        after_thing=PhraseSet.of(_flat(raw.get("after_thing", []))),
        cautions=PhraseSet.of(_flat(raw.get("cautions", []))),
        relatives=PhraseSet.of(_flat(raw.get("relatives", []))),
        joined_with=PhraseSet.of(_flat(raw.get("joined_with", []))),
        parts=frozenset(str(p) for p in raw.get("parts", ())),
        with_destination=dict(raw["with_destination"]),
        clean_by_kind=dict(raw["clean_by_kind"]),
        raw=raw,
    )
