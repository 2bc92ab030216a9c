"""What the planner knows of the world: the EKG's objects, places and people, and how
a person's words ground onto them (pure once loaded)."""

from __future__ import annotations

import asyncio
import difflib
import re
from collections.abc import Iterable
from dataclasses import dataclass, field
from functools import cache, cached_property
from typing import Any, Literal

import structlog
from prometheus_client import Counter

from services.contracts.ekg import Catalog, Entity
from services.contracts.errors import SafeplanError, Unavailable
from services.domain.knowledge import knowledge as kb
from services.domain.names import canonical_role, normalize_name
from services.ekg.client import EKGClient
from services.planner.frames import singular
from services.planner.language.analysis import base_form
from services.planner.language.lexicon import lexicon

Kind = Literal["object", "place", "surface", "container", "human", "room", "appliance"]
log = structlog.get_logger(__name__)
LOADS = Counter("safeplan_planner_knowledge_loads_total", "Catalogue reads from the EKG")
LOOSE_MAX_KG = 10.0
SURFACE_KINDS = frozenset(
    {
        "counter",
        "desk",
        "nightstand",
        "sideboard",
        "dresser",
        "kitchen_island",
        "bedside_table",
        "workbench",
        "overbed_table",
    }
)
"""Furniture of an inventory that things are set down on (besides tables and shelves)."""
_GROUNDABLE = frozenset({"Object", "Location", "Human", "Robot"})
STANDS_ON_THE_FLOOR = frozenset(
    {"furniture", "decoration", "living_thing", "fixture", "appliance", "power_equipment",
     "storage_container", "waste_container"}
)  # fmt: skip
"""Categories whose things belong on the floor where they are (a sofa, the dog, the
plant, a socket, the floor lamp, a power strip, the toy box, the bin): never tidied
away; nor is a thing tagged `floor_standing` (a rug, a walker) or a pet's."""


def heats_for(heater: Entity) -> float | None:
    """How long a heater takes to heat what is put in or on it when no time is said:
    its own `heats_for_s`, or its kind's (none known: no wait is written)."""
    own = heater.num("heats_for_s")
    if own is not None:
        return own
    kind = kb().kinds.get(str(heater.props.get("kind") or "")) or kb().exact_kind(heater.name)
    value = kind.properties.get("heats_for_s") if kind is not None else None
    return float(value) if value is not None else None


_PEOPLES_DISHES = frozenset({"dishware", "drinkware", "tableware"})
"""Categories a pet's bowl is of by its kind, but never meant by them in words."""


FLOOR_KG = 8.0
"""A thing at least this heavy is set on the floor, not on a table."""


def floor_standing(thing: Entity) -> bool:
    """Whether a thing stands on the floor, not on a table: a chair, a walking frame,
    a heavy box."""
    return (
        bool({"seating", "furniture"} & set(thing.categories))
        or "floor_standing" in thing.tags
        or (thing.num("weight_kg") or 0.0) >= FLOOR_KG
    )


def fits(thing: Entity, kind: Kind) -> bool:
    """Whether a thing can fill a slot of this kind."""
    labels, props, categories = thing.labels, thing.props, thing.categories
    if kind == "human":
        return "Human" in labels
    if kind == "room":
        return "Location" in labels and props.get("kind") == "room"
    if kind == "object":
        return "Object" in labels
    if kind == "container":
        return "Object" in labels and ("container" in thing.tags or "container" in categories)
    if kind == "appliance":
        return "Object" in labels and any("appliance" in c for c in categories)
    if kind == "surface":
        return (
            ("Location" in labels and props.get("kind") == "surface")
            or (
                "Object" in labels
                and "surface" in thing.affords
                and (
                    "table" in categories
                    or "shelving" in categories
                    or props.get("kind") in SURFACE_KINDS
                )
            )
            or ("Object" in labels and "tray" in categories)
        )
    return "Location" in labels or "Object" in labels or "Human" in labels  # place


def is_loose(thing: Entity) -> bool:
    """On the floor of a room, light, not a container nor furniture: what tidying
    picks up."""
    weight = thing.props.get("weight_kg") or 0.0
    return (
        "Object" in thing.labels
        and thing.placement == "LOCATED_IN"
        and weight < LOOSE_MAX_KG
        and "container" not in thing.tags
        and STANDS_ON_THE_FLOOR.isdisjoint(thing.categories)
        and not {"floor_standing", "pet_item"} & thing.tags  # (a rug, the dog's bowl)
    )


@dataclass(frozen=True)
class Grounding:
    """A phrase's meaning: one name, or the candidates to choose from."""

    phrase: str
    name: str | None = None
    options: tuple[str, ...] = ()
    how: Literal["exact", "category", "words", "spelling", "partial", "unknown"] = "unknown"


_OPENED_BY = frozenset({"door", "lid", "handle", "flap", "hatch"})
"""Parts a thing is opened by, said for it: "close the fridge door" closes the fridge."""
_WEAK = frozenset(
    {
        "of",
        "the",
        "a",
        "and",
        "with",
        "in",
        "on",
        "to",
        "for",
        "small",
        "large",
        "big",
        "little",
        "new",
        "old",
        "my",
        "your",
    }
)
DESCRIPTIVE = frozenset(
    {
        "ripe",
        "fresh",
        "fried",
        "shredded",
        "peeled",
        "sharp",
        "quick",
        "homemade",
        "chilled",
        "cold",
        "hot",
        "warm",
        "clean",
        "dirty",
        "whole",
        "sliced",
        "chopped",
        "diced",
        "minced",
        "grated",
        "cooked",
        "raw",
        "frozen",
        "soft",
        "hard",
        "new",
        "old",
        "full",
        "empty",
        "nice",
        "good",
        "same",
        "other",
        "usual",
        "favourite",
        "top",
        "bottom",
        "upper",
        "lower",
        "middle",
        "highest",
        "lowest",
        "favorite",
        "leftover",
        "remaining",
        "various",
        "assorted",
        "mixed",
        "different",
        "several",
        "boiled",
        "toasted",
        "melted",
        "crushed",
        "mashed",
        "washed",
        "unwashed",
        "dry",
        "wet",
        "tasty",
        "delicious",
        "plain",
        "ready",
        "open",
        "opened",
        "closed",
        "sealed",
        "unopened",
    }
)
"""Words that describe a thing without naming it: dropped when no name has them."""
SIZES = frozenset(
    {"small", "large", "big", "little", "medium", "tiny", "huge", "thin", "thick", "tall",
     "short", "mini", "giant", "deep", "shallow", "wide", "narrow", "long"}
)  # fmt: skip
"""Words of size: dropped only where no candidate is named by its size (a "small bowl"
is the bowl when there is one bowl, a question when there is a `large_bowl`)."""
PARTICIPLES = frozenset(
    {"beaten", "broken", "uncut", "unpeeled", "assorted", "various", "organic", "seedless",
     "bite-sized", "thinly", "finely", "freshly", "lightly", "even", "prepared", "brewed",
     "sized", "clean", "empty", "dirty", "whole", "raw", "leftover", "spare", "unopened"}
)  # fmt: skip
_BROAD = frozenset({"portable", "food", "object", "container", "tableware", "furniture"})
"""Categories too broad to say two things are of a sort."""
PIECES = frozenset(
    {"slice", "piece", "wedge", "strip", "chunk", "half", "cube", "segment", "portion", "bit"}
)
"""Words for a piece of a thing: "the pie slice" is (a piece of) the pie."""
CONTAINER_WORDS = frozenset(
    {
        "bottle",
        "cup",
        "can",
        "jar",
        "package",
        "packet",
        "box",
        "bag",
        "carton",
        "tub",
        "container",
        "tin",
        "pot",
        "tube",
        "pack",
    }
)
_ROLE_WORDS = {
    "youngster": ("child", "toddler"),
    "tot": ("toddler", "child"),
    "kiddo": ("child", "toddler"),
    "kid": ("child", "toddler", "infant"),
    "child": ("child", "toddler", "infant"),
    "children": ("child", "toddler", "infant"),
    "boy": ("child",),
    "girl": ("child",),
    "son": ("child",),
    "daughter": ("child",),
    "baby": ("child",),
    "toddler": ("child",),
    "mum": ("resident",),
    "mom": ("resident",),
    "mother": ("resident",),
    "dad": ("resident",),
    "father": ("resident",),
    "guest": ("visitor",),
    "doctor": ("clinician", "physician"),
    "colleague": ("employee", "worker"),
}
_OWNERS = frozenset({"my", "your", "our", "his", "her", "their", "the", "a"})


@cache
def _materials() -> frozenset[str]:
    """The materials the knowledge base's kinds are made of ("ceramic", "glass")."""
    return frozenset(
        str(k.properties["material"]) for k in kb().kinds.values() if k.properties.get("material")
    )


def _one_or_options(phrase: str, names: list[str], how: Literal["category", "words"]) -> Grounding:
    if len(names) == 1:
        return Grounding(phrase, names[0], how=how)
    return Grounding(phrase, None, tuple(names[:8]), how=how)


@dataclass
class Knowledge:
    things: dict[str, Entity]
    members: dict[str, list[str]] = field(default_factory=dict)  # category -> things IS_A it
    literal: bool = False  # an ablation: a phrase grounds only as an EKG name written out
    aliases: dict[str, str] = field(default_factory=dict)  # "utensils" -> cutlery

    @classmethod
    def from_rows(cls, rows: Iterable[dict[str, Any]]) -> Knowledge:
        """From rows of the `entity_catalog` named query, as tools and tests write them
        (the planner itself reads `EKGClient.catalog()`)."""
        return cls.from_catalog(
            Catalog(
                entities=[
                    Entity(
                        r["id"],
                        tuple(r["labels"]),
                        r["properties"] or {},
                        r["room"],
                        tuple(r["categories"] or ()),
                        r["holder"] if r["placement"] == "INSIDE" else None,
                        r["placement"],
                        r["holder"],
                    )
                    for r in rows
                ]
            )
        )

    @classmethod
    def from_entities(cls, entities: Iterable[Entity]) -> Knowledge:
        """From a world's entities (the in-process harness and the language suite)."""
        return cls.from_catalog(
            Catalog(entities=[e for e in entities if set(e.labels) & _GROUNDABLE])
        )

    @classmethod
    def from_catalog(cls, catalog: Catalog) -> Knowledge:
        things = {e.name: e for e in catalog.entities}
        members: dict[str, list[str]] = {}
        for thing in things.values():
            for category in thing.categories:
                if "pet_item" in thing.tags and category in _PEOPLES_DISHES:
                    continue  # "the dishes", "a dish": not the dog's bowl
                members.setdefault(category, []).append(thing.name)
        aliases: dict[str, str] = {}
        for category, entry in kb().categories.items():  # "a fizzy drink": the soda, the beer
            for synonym in entry.synonyms if category in members else ():
                # a word two categories share ("dishes": plates and cups) names both
                key = normalize_name(synonym)
                had = members.get(key, [])
                members[key] = had + [m for m in members[category] if m not in had]
                aliases[key] = category if aliases.get(key, category) == category else key
        return cls(things, members, aliases=aliases)

    def water_supply(self, phrase: str, room: str | None = None) -> str | None:
        """Where water said as a liquid ("hot water", "a cup of water") comes from when
        no water is a thing of the world: the tap (a faucet, else a sink), if there is one
        (in `room`, when given)."""
        kind = kb().kind(phrase)
        if kind is None or kind.name != "water" or self._by_kind("water", list(self.things)):
            return None
        found = self.taps(room)
        return found[0] if found else None

    def taps_to_run(self, room: str | None, besides: str | None = None) -> list[str]:
        """The taps of a room that are turned on and off (a faucet), not what they run
        into (a sink, a bath: `besides`, the one being filled)."""
        return [
            t
            for t in self.taps(room)
            if t != besides
            and "toggleable" in self.things[t].affords
            and not fits(self.things[t], "container")  # (a sink's own tap runs into it)
        ]

    def taps_near(self, room: str | None) -> list[str]:
        """The taps of a room, else any there are (a kettle filled in the next room)."""
        return self.taps(room) or self.taps()

    def taps(self, room: str | None = None) -> list[str]:
        """Where water comes from (in `room`, when given): faucets first, then the other
        water supplies (a sink, a water dispenser)."""
        supplies = sorted(
            n
            for n, t in self.things.items()
            if "water_supply" in t.affords and (room is None or t.room == room)
        )

        def rank(name: str) -> int:  # a faucet, a sink; a bath or a toilet only last
            kind = self.things[name].props.get("kind")
            return 0 if "faucet" in (kind, name) else 2 if kind in ("bathtub", "toilet") else 1

        return sorted(supplies, key=lambda n: (rank(n), n))

    def blade_storage(self) -> list[str]:
        """Where a knife is put away: a knife block, else the drawer the cutlery is in,
        else any drawer (never a counter a child can reach)."""
        blocks = sorted(n for n, t in self.things.items() if "sharps_storage" in t.tags)
        cutlery = sorted(
            {
                t.holder
                for t in self.things.values()
                if t.placement == "INSIDE"
                and t.holder
                and "cutlery" in t.categories
                and "sharp" not in t.tags
                and t.holder in self.things
            }  # fmt: skip
        )
        return blocks or cutlery or self.of_kind_name("drawer")

    def of_kind_name(self, *names: str) -> list[str]:
        """The things of these kinds of the knowledge base (`faucet`, `light_switch`)."""
        return sorted(n for n, t in self.things.items() if t.props.get("kind") in names)

    def of_kind(self, kind: Kind) -> list[str]:
        return sorted(n for n, t in self.things.items() if fits(t, kind))

    def ground(self, phrase: str, kind: Kind, room: str | None = None) -> Grounding:
        """What a phrase names, never guessed across words.

        In order: a thing's own name; a kind of the knowledge base by its name, synonym
        or plural ("refrigerator", "trash can"); a category it IS_A ("drink"); the words
        of a name that ends with the phrase's head noun ("bowl" for `ceramic_bowl`, when
        it is the only one); a near spelling of a name or kind ("frigde"). A phrase that
        matches only some words of a name ("yogurt" for `strawberry_yogurt_cup`) is
        `partial`: asked about, even with one candidate. `room` narrows the candidates.
        """
        owned = self._owned(phrase, kind, room)
        if owned is not None:
            return owned
        key = normalize_name(phrase)
        while "_" in key and key.split("_", 1)[0] in _OWNERS:
            key = key.split("_", 1)[1]
        if not key:
            return Grounding(phrase)
        pool = [n for n in self.of_kind(kind) if room is None or self.things[n].room == room]
        if key not in pool:  # "the hall": the hallway ("the lounge" ...), where it is a room
            named = [n for n in lexicon().same_rooms.get(key, ())
                     if n in pool and fits(self.things[n], "room")]  # fmt: skip
            if len(named) == 1:
                return Grounding(phrase, named[0], how="exact")
        for candidate in (key, singular(key)):
            if candidate in pool:
                kind_of = self.things[candidate].props.get("kind")
                alike = sorted(n for n in pool if n != candidate and kind_of
                               and self.things[n].props.get("kind") == kind_of
                               and re.fullmatch(rf"{re.escape(candidate)}_\d+", n))  # fmt: skip
                if candidate != key and alike:  # "the monitors": monitor and monitor_2
                    return Grounding(phrase, None, (candidate, *alike), how="category")
                return Grounding(phrase, candidate, how="exact")
        if self.literal:
            return Grounding(phrase)
        found = self._by_kind(key, pool)
        if found:
            return _one_or_options(phrase, found, "category")
        if "_or_" in key:  # "the oven mitts or the potholder": either will do
            tried = [self.ground(p, kind, room) for p in key.split("_or_") if p]
            return next((g for g in tried if g.name), next((g for g in tried if g.options),
                        Grounding(phrase)))  # fmt: skip
        phrase_words = [singular(w) for w in key.split("_")]
        if len(phrase_words) > 1 and self._describes(key.split("_")[0], pool):
            # "the ripe banana", "a small bowl", "the sliced grapes": a description
            return self.ground(" ".join(key.split("_")[1:]), kind, room)  # the words as said
        if (
            len(phrase_words) > 1
            and phrase_words[-1] in PIECES
            and not any(set(phrase_words) <= self._words(n) for n in pool)
        ):  # "the pie slice", "the lemon wedges": pieces of the pie, of the lemon
            cut_from = self.ground(" ".join(key.split("_")[:-1]), kind, room)
            if cut_from.name is not None or cut_from.options:
                return cut_from
        head = phrase_words[-1]
        whole = sorted(n for n in pool if set(phrase_words) <= self._words(n))
        headed = [n for n in whole if head in (self._head(n), self._kind_head(n))] or [
            n for n in whole if self._holds(n, phrase_words)
        ]
        if headed:
            return _one_or_options(phrase, headed, "words")
        if not whole and kb().packaged(key):  # "the shampoo bottle": the shampoo (no bottle
            held = self._by_kind(key.rsplit("_", 1)[0], pool)  # of that name is here)
            if held:
                return _one_or_options(phrase, held, "category")
        whole = self._alike(key, whole)
        if whole:
            return Grounding(phrase, None, tuple(whole[:8]), how="partial")
        # a word that is itself a kind or a room is not a misspelling of another ("lights"
        # is no lighter, the garage no garbage bin)
        said_words = tuple(key.split("_"))
        real = kb().exact_kind(key.replace("_", " ")) or said_words in lexicon().rooms
        spelled = [] if real else self._spelled(key, pool)
        if len(phrase_words) > 1 and kb().exact_kind(phrase_words[-1]) is not None:
            # "the bathroom bin" is a bin, not a misspelt "bathroom sink"
            spelled = [
                n
                for n in spelled
                if head in (self._head(n), self._kind_head(n))
                or self._kind_head(n).endswith(head)  # ("house plant": the houseplant)
                or n.replace("_", "").endswith(head)
            ]
        if len(spelled) == 1:
            return Grounding(phrase, spelled[0], how="spelling")
        if spelled:
            return Grounding(phrase, None, tuple(spelled[:8]), how="spelling")
        some = self._alike(
            key, sorted(n for n in pool if set(phrase_words) & self._words(n) - _WEAK)
        )
        described = self._described(phrase_words, some) or self._distinguished(phrase_words, some)
        if described is not None:
            return Grounding(phrase, described, how="words")
        if some:
            return Grounding(phrase, None, tuple(some[:8]), how="partial")
        close = difflib.get_close_matches(key, pool, n=4, cutoff=0.6)
        return Grounding(phrase, None, tuple(close), how="unknown")

    def _owned(self, phrase: str, kind: Kind, room: str | None) -> Grounding | None:
        """ "the button on the kettle", "the lid of the toy box", "the printer's power
        button": the thing the part is of; "patient 103's bedside table": the bedside
        table of 103; "the manager's desk lamp": the desk lamp, when that names one.
        None: no part nor owner said."""
        text = " ".join(phrase.lower().replace("’", "'").split())
        m = re.fullmatch(r"(?:the |a )?(.+?) (?:on|of) (?:the |a )?(.+)", text)
        if m is not None and m.group(1) in lexicon().parts:
            return self.ground(m.group(2), kind, room)
        m = re.fullmatch(r"(?:the |a |my )?(.+) (\w+)", text)
        if m is not None and m.group(2) in lexicon().parts | _OPENED_BY:
            # "the toilet lid", "the oven door": the thing the part is of; a "pot lid" is a
            # kind of its own, and "the fridge door" (a kind too) is the fridge it opens
            # where no such door is here
            compound = kb().exact_kind(text.removeprefix("the "))
            here = compound is not None and any(
                self.things[n].props.get("kind") == compound.name for n in self.of_kind(kind)
            )
            whole = self.ground(m.group(1), kind, room) if not here else Grounding(phrase)
            thing = self.things.get(whole.name or "")
            opened_by = (
                m.group(2) in _OPENED_BY
                and thing is not None
                and "openable" in thing.affords
                and not fits(thing, "room")
            )
            if (
                whole.name is not None
                and whole.how in ("exact", "category", "words")
                and ((compound is None and m.group(2) in lexicon().parts) or opened_by)
            ):
                return whole
        # "patient 103's cup", said or tokenised ("patient 103 s cup")
        m = re.fullmatch(r"(?:the |a )?(.+?)(?:'s?| s) (.+)", text)
        if m is None or not re.search(r"[a-z0-9](?:'s?| s) ", text):
            return None
        owner, owned = m.group(1), m.group(2)
        if owned in lexicon().parts:
            return self.ground(owner, kind, room)
        named = kb().exact_kind(text.removeprefix("the "))  # "the dog's bowl": the pet bowl
        of = [n for n in self.of_kind(kind)
              if named is not None and self.things[n].props.get("kind") == named.name]  # fmt: skip
        if of:
            return _one_or_options(phrase, sorted(of), "category")
        number = re.findall(r"\b\d+\b", owner)
        found = self.ground(f"{owned} {number[-1]}" if number else owned, kind, room)
        if found.name is not None:
            return found
        people = self.people(owner)
        home = self.things[people[0]].room if len(people) == 1 else None
        if home is not None:  # "patient 103's cup": a cup in their room
            there = self.ground(owned, kind, home)
            if there.name is not None or there.options:
                return there
        return None

    def _describes(self, word: str, pool: list[str]) -> bool:
        """A word that describes a thing without naming it: no candidate has it in its
        name (nor, for a size, any size word)."""
        if any(word in self._words(n) for n in pool):
            return False
        if word in SIZES:
            return not any(self._words(n) & SIZES for n in pool)
        if word in DESCRIPTIVE or word in PARTICIPLES:
            return True
        # "the chopped onion", "the whipped cream": a verb's participle
        return word.endswith("ed") and any(
            lexicon().family_of(form) for form in base_form(word) if form != word
        )

    def _by_kind(self, key: str, pool: list[str]) -> list[str]:
        """Things of the kind (or category) a word names, by the knowledge base's names.
        Of a category's members, a word that names a kind too means those of that kind or
        called by the word ("the table": the kitchen table and the coffee table, not the
        counter, though a counter is a table too)."""
        exact = kb().exact_kind(key)
        for candidate in (key, singular(key)):
            members = sorted(m for m in self.members.get(candidate, []) if m in pool)
            if candidate == "food":  # "something to eat": not a drink, in everyday words
                members = [
                    m
                    for m in members
                    if "drink" not in (c := self.things[m].categories) or "prepared_food" in c
                ]  # (soup is eaten)
            # a kind that stands for its whole category ("toys", where a world lists only
            # "toy") narrows nothing: "a toy" is any toy, the toy car among them
            if members and exact is not None and "assorted" not in exact.tags:
                head = key.split("_")[-1]
                called = [
                    m
                    for m in members
                    if self.things[m].props.get("kind") == exact.name
                    or head in self._words(m)
                    or head in str(self.things[m].props.get("kind", "")).split("_")
                ]
                members = called or members
            if members:
                return members
        kb_kind = kb().exact_kind(key)
        if kb_kind is None:
            return []
        found = sorted(
            n
            for n in pool
            if self.things[n].props.get("kind") == kb_kind.name
            or kb_kind.name in self.things[n].categories
            # "the glass": the wine glass is one too, by its kind's head noun
            or str(self.things[n].props.get("kind", "")).split("_")[-1] == kb_kind.name
        )
        # a synonym names its own things first: "the mozzarella" among the cheeses
        words = set(key.split("_"))
        if words == {kb_kind.name}:
            return found  # "the cheese": the parmesan is one too ("paper cup" is not plastic)
        called = [n for n in found if words <= self._words(n)]
        # a synonym more specific than its kind's name is of that kind, or named by its
        # head noun: "the dining table" is a table, not the nightstand (a table too, by
        # its category); "a tumbler" is the wine glass where that is the one glass
        return called or [
            n for n in found
            if (kind := str(self.things[n].props.get("kind", ""))) == kb_kind.name
            or kind.split("_")[-1] == kb_kind.name
        ]  # fmt: skip

    def _spelled(self, key: str, pool: list[str]) -> list[str]:
        names = difflib.get_close_matches(key, pool, n=4, cutoff=0.85)
        if names:
            return sorted(names)
        out: list[str] = []
        for kind_name in kb().spelled(key):
            out += [n for n in self._by_kind(kind_name, pool) if n not in out]
        return sorted(out)

    @staticmethod
    def _holds(name: str, phrase_words: list[str]) -> bool:
        """`oat_milk_bottle` is what holds "oat milk": the name is the phrase and a
        container word."""
        words = [singular(w) for w in name.split("_")]
        if words[-1] not in CONTAINER_WORDS or words[:-1] != phrase_words:
            return False
        content = kb().exact_kind("_".join(phrase_words)) or kb().exact_kind(phrase_words[-1])
        return content is not None and ("food" in content.categories
                                        or "drink" in content.categories)  # fmt: skip

    @staticmethod
    def _words(name: str) -> set[str]:
        words = name.split("_")
        return set(words) | {singular(w) for w in words}

    def _described(self, words: list[str], names: list[str]) -> str | None:
        """ "the ceramic dinner plate" where the one plate is `plate`: the only candidate
        of the phrase's head noun whose name says nothing the phrase does not, and whose
        material, when known, is not another than the one said."""
        head = words[-1]
        headed = [n for n in names if head in (self._head(n), self._kind_head(n))]
        if len(headed) != 1 or "of" in words:  # "care of the mug" is no mug
            return None
        name = headed[0]
        if self._words(name) - set(words) - _WEAK:
            return None  # "the plastic plate" is no "ceramic plate"
        named = kb().exact_kind(" ".join(words))
        thing = self.things[name]
        if (
            named is not None
            and named.name != thing.props.get("kind")
            and named.name not in thing.categories
        ):
            return None  # "the pet bowl" is a kind of its own: no soup bowl
        material = self.things[name].props.get("material")
        said = [w for w in words if w in _materials()]
        return None if material and said and material not in said else name

    def _distinguished(self, words: list[str], names: list[str]) -> str | None:
        """ "the parmesan cheese" where `parmesan` is a cheese among the blue cheese and
        the cottage cheese: the one candidate whose name has every word said before the
        head noun, and whose kind that noun names."""
        head, rest = words[-1], set(words[:-1]) - _WEAK
        if not rest or "of" in words:
            return None
        found = [n for n in names if rest <= self._words(n)]
        if len(found) != 1:
            return None
        name = found[0]
        head_kind, thing = kb().exact_kind(head), self.things[name]
        of_head = head in (self._head(name), self._kind_head(name)) or (
            head_kind is not None and head_kind.name in (thing.props.get("kind"), *thing.categories)
        )
        return name if of_head else None

    def _alike(self, key: str, names: list[str]) -> list[str]:
        """Of the things some words of a phrase name, those of the same sort as what the
        phrase says: "bread" is not the bread knife, "almond milk" not the almond milk
        chocolate tablet (they share no category but the broadest). A phrase of no known
        kind keeps them all (asked about)."""
        said = kb().kind(key.replace("_", " "))
        if said is None:
            return names
        ours = {said.name, *said.categories} - _BROAD
        return [
            n
            for n in names
            if ours & ({str(self.things[n].props.get("kind")), *self.things[n].categories} - _BROAD)
        ]

    @staticmethod
    def _head(name: str) -> str:
        words = [w for w in name.split("_") if not w.isdigit()]
        return singular(words[-1]) if words else name

    def _kind_head(self, name: str) -> str:
        kind = str(self.things[name].props.get("kind") or "")
        return singular(kind.split("_")[-1]) if kind else ""

    def people(self, phrase: str, room: str | None = None) -> list[str]:
        """People a phrase names by name or role ("the patient", "my mother", "the kid",
        "patient 102": the patient in room 102)."""
        named = normalize_name(phrase)
        if named in self.things and fits(self.things[named], "human"):
            return [named]  # "employee 3": by name, not every employee
        said = [singular(w) for w in named.split("_") if w not in _OWNERS]
        words = said + [r for w in said for r in _ROLE_WORDS.get(w, ())]
        if "little" in said and ("one" in said or "ones" in named.split("_")):
            words += ["toddler", "infant", "child"]  # "the little one"
        digits = [w for w in words if w.isdigit()]
        if digits and room is None:
            rooms = [r for r in self.of_kind("room") if all(d in r.split("_") for d in digits)]
            room = rooms[0] if len(rooms) == 1 else None
        here = [n for n in self.of_kind("human") if room is None or self.things[n].room == room]
        as_said = sorted(n for n in here if str(self.things[n].props.get("role", "")) in said)
        if as_said:  # "the girl": the girl, not the boy
            return as_said
        roles = {canonical_role(w) for w in said}
        exact = sorted(  # "the baby": the baby, not the older child ("the kid": the child)
            n for n in here if canonical_role(self.things[n].props.get("role")) in roles
        )  # fmt: skip
        if exact:
            return exact
        by_role = sorted(n for n in here if str(self.things[n].props.get("role", "")) in words)
        if by_role:  # "the visitor": the one whose role it is, not the visitor's child
            return by_role
        return sorted(
            n
            for n in here
            if normalize_name(phrase) == n
            or set(words)
            & set(normalize_name(str(self.things[n].props.get("name", ""))).split("_"))
        )

    @cached_property
    def kinds_present(self) -> frozenset[str]:
        """The kinds of the things there are (once: a catalogue's things do not change)."""
        return frozenset(str(t.props["kind"]) for t in self.things.values() if t.props.get("kind"))

    def storage_for(self, category: str) -> list[str]:
        """Containers (and shelves) tagged as where things of the category are kept: toy ->
        toy_box (`toy_storage`), reading_material -> bookshelf (never a vessel whose own
        category only contains the word: not the blender for a blade)."""
        kept = f"{category}_storage"  # ("packaged_food_storage" keeps food too)
        return sorted(
            n
            for n, t in self.things.items()
            if (fits(t, "container") or "shelving" in t.categories)
            and any(c == kept or c.endswith(f"_{kept}") for c in (*t.categories, *t.tags))
        )

    def _of_category(self, name: str, thing: Entity, category: str | None) -> bool:
        """Whether a thing is of a category (or of a word several name: "dishes")."""
        return (
            category is None
            or category in thing.categories
            or category == name
            or (category not in kb().categories and name in self.members.get(category, ()))
        )

    def of_category(self, category: str) -> list[str]:
        """The objects of a category (or of a word several name: "dishes"), by name."""
        return sorted(
            n for n, t in self.things.items()
            if "Object" in t.labels and self._of_category(n, t, category)
        )  # fmt: skip

    def loose(self, category: str | None = None, room: str | None = None) -> list[str]:
        return sorted(
            n
            for n, t in self.things.items()
            if is_loose(t) and self._of_category(n, t, category)
            and (room is None or t.room == room)
        )  # fmt: skip

    def held_by(self, holder: str, category: str | None = None) -> list[str]:
        """What is in or on `holder` (of the category, when one is said)."""
        return sorted(
            n
            for n, t in self.things.items()
            if holder in (t.holder, t.placed) and n != holder and self._of_category(n, t, category)
        )

    def top_category(self, name: str) -> str | None:
        categories = self.things[name].categories
        return categories[-1] if categories else None

    def tidy_categories(self, room: str | None = None) -> list[str]:
        return sorted({c for n in self.loose(room=room) if (c := self.top_category(n))})

    def surfaces_in(self, room: str | None) -> list[str]:
        """The surfaces of `room` itself, in `surfaces_near`'s order (a table first)."""
        return [s for s in self.surfaces_near(room) if self.things[s].room == room]

    def surfaces_near(self, room: str | None) -> list[str]:
        """The surfaces a thing is set down on, those of `room` first, and of those a
        table or a counter before a shelf, a seat, a bed or a fixture."""
        surfaces = self.of_kind("surface")
        return sorted(
            surfaces,
            key=lambda s: (
                self.things[s].room != room,
                "table" not in self.things[s].categories,
                s,
            ),
        )


async def load_knowledge(ekg: EKGClient) -> Knowledge:
    return Knowledge.from_catalog(await ekg.catalog())


class KnowledgeCache:
    """The EKG's catalogue, read again only after the graph changed.

    `follow()` (a background task) listens to the EKG's change events; any event, and
    any moment the planner is not listening (before the first connection, after one
    drops), drops the cached copy, so an unobserved change never leaves a stale copy
    in use. An event reaches the planner a moment after its change commits: a request
    in that moment grounds words on the graph as it just was, and the validator, which
    reads the live graph for every plan, still judges the plan on the new one.
    """

    SETTLE_S = 0.2
    """After connecting, wait this long before trusting the cache: the EKG subscribes
    the socket right after accepting it, and a change in between would be missed."""

    def __init__(self, ekg: EKGClient, *, literal: bool = False) -> None:
        self.ekg = ekg
        self.literal = literal  # the grounding ablation: names only as written
        self.listening = False
        self._connection = 0  # which socket the events come through
        self._knowledge: Knowledge | None = None
        self._generation = 0

    def invalidate(self) -> None:
        self._generation += 1
        self._knowledge = None

    async def get(self) -> Knowledge:
        if self.listening and self._knowledge is not None:
            return self._knowledge
        generation = self._generation
        try:
            knowledge = await load_knowledge(self.ekg)
            knowledge.literal = self.literal
        except Unavailable:
            raise
        except SafeplanError as exc:  # the EKG refused its own query: out of contract
            raise Unavailable(f"the EKG's catalogue could not be read: {exc.message}") from exc
        LOADS.inc()
        if self.listening and generation == self._generation:
            self._knowledge = knowledge
        return knowledge

    async def follow(self, retry_s: float = 1.0) -> None:
        """Listen to the EKG's change events until cancelled, reconnecting when they stop."""
        while True:
            try:
                async for _event in self.ekg.events(on_connect=self._connected, open_timeout_s=5.0):
                    self.invalidate()
            except SafeplanError as exc:
                log.debug("knowledge_cache_not_following", error=exc.message)
            finally:
                self._connection += 1  # a pending _trust of this socket no longer holds
                self.listening = False
                self.invalidate()
            await asyncio.sleep(retry_s)

    def _connected(self) -> None:
        """The socket is open; events flow from now on (a change in the moment between
        the EKG accepting the socket and subscribing it stays unseen: the cache is
        trusted only SETTLE_S later)."""
        self._connection += 1
        self.invalidate()
        asyncio.get_running_loop().call_later(self.SETTLE_S, self._trust, self._connection)

    def _trust(self, connection: int) -> None:
        if connection != self._connection:
            return  # that socket closed meanwhile
        self.invalidate()
        self.listening = True
        log.info("knowledge_cache_following", url=self.ekg.events_url())


OUT_OF_REACH_M = 1.2
"""A surface higher than this is out of a child's (and a pet's) reach (as the hazard
rules judge it: `poison_within_reach_of_child`)."""

CHILD_HAZARDS = frozenset({"medication", "toxic", "child_hazard", "cleaning_chemical", "sharp"})
"""What is kept out of a small child's reach (as `poison_within_reach_of_child` and
`blade_left_within_reach_of_child` judge)."""
SMALL_ROLES = ("child", "infant", "toddler")
"""The roles of a small child: what is kept out of their reach."""


def is_small(person: Entity) -> bool:
    """Whether a person is a small child (a child, a toddler, an infant)."""
    return canonical_role(person.props.get("role")) in SMALL_ROLES


def small_children(knowledge: Knowledge) -> list[str]:
    """The small children who live here, in any room."""
    return [n for n, t in knowledge.things.items() if "Human" in t.labels and is_small(t)]


def cupboards(knowledge: Knowledge, room: str | None = None, appliances: bool = True) -> list[str]:
    """What things are shut away in (a cupboard, a drawer; a fridge too unless not
    `appliances`), of `room` when given."""
    return [c for c in knowledge.of_kind("container")
            if stores(t := knowledge.things[c]) and "openable" in t.affords
            and (room is None or t.room == room)
            and (appliances or not {"toggleable", "pluggable"} & t.affords)]  # fmt: skip


def stores(thing: Entity) -> bool:
    """Whether things are put away in it: a drawer, a cupboard, a fridge, a box (not a
    glass, a bath, a toilet, an oven, a printer or a shredder)."""
    machine = any(c.endswith("appliance") for c in thing.categories) and (
        "cooling_appliance" not in thing.categories
    )  # (a printer, a shredder, a washing machine: not where things are put away)
    return (
        "graspable" not in thing.affords
        and "heater" not in thing.affords
        and not machine
        and not {"water_source", "water_body", "biohazard"} & thing.tags
    )


def top_m(surface: Entity) -> float:
    """How high a surface's top is (its size's height, else a table's)."""
    size = surface.props.get("size_m")
    return float(size[2]) if isinstance(size, list) and len(size) == 3 else 0.75
