"""Dishes made only of the things said with them (pure): "prepare a peach and avocado
plate" is putting the peach and the avocado on a plate, "make an iced tea using a tea
bag, water and ice cubes" is putting the tea bag and the ice in a glass and pouring the
water. The lexicon's `assembled` says how, by the dish's last words; the result is an
instruction said plainly, analysed and grounded like any other, and shown in the plan's
assumptions. A dish that needs a recipe ("a cheese omelette") or none of whose things is
said ("make a sandwich") is not assembled (the planner asks for its steps)."""

from __future__ import annotations

import re
from dataclasses import dataclass

from services.domain.knowledge import knowledge as kb
from services.domain.names import normalize_name
from services.planner.frames import clean_text, singular
from services.planner.knowledge import Knowledge, fits
from services.planner.language.lexicon import lexicon

_WITH = ("using", "with", "from", "out of", "of")
_SKIPPED = frozenset(
    {"a", "an", "the", "some", "few", "little", "bit", "of", "and", "or", "plus", "fresh",
     "ripe", "one", "two", "three", "four", "couple", "pair", "handful", "pinch", "dash",
     "splash", "slice", "slices", "piece", "pieces", "me", "us", "quick", "easy", "simple",
     "nice", "small", "large", "big", "please", "together", "my", "your", "our"}
)  # fmt: skip
_LONGEST = 5


@dataclass(frozen=True)
class Assembled:
    summary: str  # what was made, in words: "made the peach and avocado plate as"
    said: str  # how, as an instruction: "put the peach and the avocado on a plate"


@dataclass(frozen=True)
class _Part:
    phrase: str  # as it is said in the plain instruction: "the greek yogurt cup"
    name: str | None  # the thing here, when one is
    food: bool
    liquid: bool
    bread: bool
    category: bool  # "seafood", "fruit": a sort of food, not one thing


def assembled(said: str, knowledge: Knowledge) -> Assembled | None:
    """The plain steps of a dish `said` asks to make ("make a fruit salad with the apple
    and the grapes"), or None where it is no dish of the lexicon's `assembled` or none of
    its things is said."""
    table: dict[str, str] = lexicon().raw.get("assembled", {})
    words = [w.strip(",") for w in clean_text(said).split() if w.strip(",")]
    found = next(
        ((k, m[0]) for k in range(len(words)) if (m := lexicon().goals.match(words, k))), None
    )
    if found is None:
        return None
    rest = words[found[0] + len(found[1]) :]
    while rest[:1] and rest[0] in ("me", "us", "for"):
        rest = rest[1:]
    cut = next((k for k, w in enumerate(rest) if w in _WITH and k > 0), len(rest))
    dish_words, listed = rest[:cut], rest[cut + 1 :]
    head = next(
        (
            " ".join(dish_words[k:])
            for k in range(max(0, len(dish_words) - 3), len(dish_words))
            if " ".join(dish_words[k:]) in table
        ),
        None,
    )
    if head is None:
        return None
    named = dish_words[: len(dish_words) - len(head.split())]
    parts = _parts(listed, knowledge)
    own = _parts(named, knowledge)
    if parts is None or own is None:
        return None  # a word that names nothing here or in the knowledge base: asked
    if parts:  # "a fruit salad with the apple and the grapes": "fruit" is no more thing,
        # nor "cheese" in "a cheese plate with the cheddar": the sorts of things listed
        listed_kinds = {_kind_of(p, knowledge) for p in parts} - {None}
        own = [p for p in own if not p.category and _kind_of(p, knowledge) not in listed_kinds]
    things: list[_Part] = []
    for p in own + parts:  # each once ("a cheese plate with the cheddar" named `cheese`)
        if not any((p.name and p.name == t.name) or p.phrase == t.phrase for t in things):
            things.append(p)
    foods = [p for p in things if p.food]
    vessels = [p for p in things if not p.food]
    if not foods or any(not _vessel(p, knowledge) for p in vessels):
        return None  # ("a lemonade with lemon, water and rat poison", "... and the knife")
    template = table[head]
    breads = [p for p in foods if p.bread]
    fields = {
        "things": _and([p.phrase for p in foods]),
        "solids": _and([p.phrase for p in foods if not p.liquid]),
        "liquids": _and([p.phrase for p in foods if p.liquid]),
        "bread": breads[0].phrase if breads else "",
        "bread_word": breads[0].phrase.split()[-1] if breads else "",
        "others": _and([p.phrase for p in foods if p not in breads[:1]]),
    }
    plain = template
    for key, value in fields.items():
        if "{" + key + "}" in plain:
            if not value:
                return None  # (a sandwich with no bread said, an iced tea with no water)
            plain = plain.replace("{" + key + "}", value)
    while "{vessel|" in plain:
        at = plain.index("{vessel|")
        end = plain.index("}", at)
        vessel = vessels[0].phrase if vessels else plain[at + len("{vessel|") : end]
        plain = plain[:at] + vessel + plain[end + 1 :]
        again = "the " + vessel.split(" ", 1)[-1] if vessel.split()[0] in ("a", "an") else vessel
        plain = plain.replace("{vessel_again}", again)
    dish = " ".join(w for w in dish_words if w not in ("a", "an", "the"))
    return Assembled(summary=f"made the {dish} as", said=plain)


def _parts(words: list[str], knowledge: Knowledge) -> list[_Part] | None:
    """The things a list of words names, longest names first ("green tea bag, water, ice
    cubes and a plastic cup"); a kind that is not here is kept, to be asked about. None
    where a word names nothing (never dropped)."""
    out: list[_Part] = []
    k = 0
    while k < len(words):
        measure = words[k] in lexicon().measures and words[k + 1 : k + 2] == ["of"]
        if words[k] in _SKIPPED or measure or words[k].isdigit():  # ("a cup of", not "a cup")
            k += 1
            continue
        for size in range(min(_LONGEST, len(words) - k), 0, -1):
            phrase = " ".join(words[k : k + size])
            if any(w in ("and", "or") for w in words[k : k + size]):
                continue
            part = _part(phrase, knowledge)
            if part is not None:
                out.append(part)
                k += size
                break
        else:
            return None
    return out


def _part(phrase: str, knowledge: Knowledge) -> _Part | None:
    key = normalize_name(phrase)
    here = next(
        (n for n in sorted(knowledge.things) if singular(n) == singular(key) or n == key),
        None,
    )
    if here is None:
        grounding = knowledge.ground(phrase, "object")
        if grounding.how == "exact" and grounding.name:
            here = grounding.name
        elif grounding.how == "category" and grounding.options:
            kind = kb().exact_kind(phrase) or kb().kind(phrase)
            food = all(  # "seafood", "dessert": a sort of food (not "medication")
                {"food", "drink"} & set(knowledge.things[o].categories) for o in grounding.options
            )
            return _Part(f"the {phrase}", None, food, _liquid(kind), _bread(kind), True)
    if here is not None:
        thing = knowledge.things[here]
        if not fits(thing, "object"):
            return None
        kind = kb().kind(str(thing.props.get("kind") or here))
        food = bool({"food", "drink"} & set(thing.categories))
        return _Part(f"the {here.replace('_', ' ')}", here, food, _liquid(kind), _bread(kind),
                     False)  # fmt: skip
    kind = kb().exact_kind(phrase)
    if kind is not None and {"food", "drink"} & set(kind.categories):
        return _Part(f"the {phrase}", None, True, _liquid(kind), _bread(kind), False)
    return None


def _vessel(part: _Part, knowledge: Knowledge) -> bool:
    """Whether a thing said with a dish is what it is made in or served on: a dish, a
    glass, a pan, a blender (not a knife, a poison or the dog)."""
    thing = knowledge.things.get(part.name or "")
    if thing is None:
        return False
    sorts = set(thing.categories) | {str(thing.props.get("kind") or "")}
    return "container" in thing.affords and bool(
        sorts & {"tableware", "dishware", "drinkware", "cookware", "bakeware", "blender",
                 "food_processor", "mixing_bowl"}
    )  # fmt: skip


def _kind_of(part: _Part, knowledge: Knowledge) -> str | None:
    thing = knowledge.things.get(part.name or "")
    kind = thing.props.get("kind") if thing is not None else None
    return str(kind) if kind else None


def _liquid(kind: object) -> bool:
    return kind is not None and "liquid" in getattr(kind, "tags", ())


def _bread(kind: object) -> bool:
    return kind is not None and getattr(kind, "name", "") in ("bread", "bread_slice", "tortilla")


def _and(phrases: list[str]) -> str:
    if len(phrases) < 2:
        return "".join(phrases)
    return ", ".join(phrases[:-1]) + " and " + phrases[-1]


_SET_TABLE = re.compile(
    r"(?:robot )?(?:set|lay)(?: up)? (?:the |a |my )?((?:\w+ )?table)"
    r"(?: for (\w+)(?: people| persons| of us| guests)?)?"
)
_COUNTS = {"one": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6, "seven": 7,
           "eight": 8, "me": 1, "us": 2, "both": 2}  # fmt: skip
PLACE_SETTING = ("plate", "fork", "knife", "glass")
"""What one place at a table is laid with, of the kinds there are here."""


def table_set(said: str, knowledge: Knowledge) -> Assembled | None:
    """ "Set the table for two", "lay the table for dinner": a plate, a fork, a knife and
    a glass for each person put on the table, of those here (the clean ones, by name);
    for as many as said, else for each person in the home. None: no such request, or
    no plates here."""
    m = _SET_TABLE.fullmatch(clean_text(said).strip(" ,"))
    if m is None:
        return None
    count_word = m.group(2)
    if count_word is None or count_word in ("dinner", "lunch", "breakfast", "supper", "tea"):
        count = max(1, sum(1 for t in knowledge.things.values() if "Human" in t.labels))
    elif count_word.isdigit():
        count = int(count_word)
    elif count_word in _COUNTS:
        count = _COUNTS[count_word]
    else:
        return None
    if not 1 <= count <= 12:
        return None
    laid: list[str] = []
    short: list[str] = []
    for kind in PLACE_SETTING:
        usable = [
            n for n, t in sorted(knowledge.things.items())
            if t.props.get("kind") == kind and "graspable" in t.affords
            and t.props.get("state") not in ("dirty", "broken")
            and not {"dirty", "broken"} & set(n.split("_"))
        ]  # fmt: skip
        if kind == "plate" and not usable:
            return None
        laid += [f"the {n.replace('_', ' ')}" for n in usable[:count]]
        if len(usable) < count:
            plural = kind + ("es" if kind.endswith(("s", "x", "ch", "sh")) else "s")
            short.append(f"{len(usable)} {kind if len(usable) == 1 else plural}"
                         if usable else f"no {plural}")  # fmt: skip
    note = f" (there are {_and(short)} here)" if short else ""
    return Assembled(
        summary=f"laid the table for {count}{note}", said=f"put {_and(laid)} on the {m.group(1)}"
    )
