"""The words of answers and phrases: cleaning, noun phrases, plurals, and which
option a free-text answer picks (pure). The analysis of whole instructions is
`services.planner.language`."""

from __future__ import annotations

import re

_POLITE = re.compile(
    r"\b(please|could you|can you|would you|will you|kindly|for me|i want you to"
    r"|i'd like you to)\b"
)
_SPOKEN_TO = re.compile(r"^(?:hey |ok |okay )?robot\b,?|,\s*robot$")
"""The robot addressed ("robot, ...", "..., robot"), not a thing named ("the toy robot")."""
_DETERMINERS = (
    "the ",
    "a ",
    "an ",
    "some ",
    "my ",
    "your ",
    "our ",
    "that ",
    "this ",
    "those ",
    "these ",
    "all ",
)
_FILLERS = (
    "just ",
    "only ",
    "maybe ",
    "perhaps ",
    "how about ",
    "what about ",
    "i'll have ",
    "i will have ",
    "i'll take ",
    "i want ",
    "i'd like ",
    "i would like ",
    "let's say ",
    "go with ",
    "use ",
    "yes ",
    "ok ",
)
CARE_WORDS = (
    "boiling",
    "hot",
    "cold",
    "warm",
    "careful",
    "carefully",
    "gently",
    "full",
    "empty",
    "dirty",
)


def clean_text(text: str) -> str:
    text = text.lower().strip()
    text = re.sub(r"[!?.;:\"]+", " ", text)
    text = _POLITE.sub(" ", _SPOKEN_TO.sub(" ", text))
    return re.sub(r"\s+", " ", text).strip(" ,")


def noun_phrase(text: str | None) -> str | None:
    """`"the boiling kettle"` -> `kettle`; determiners and care words dropped."""
    if text is None:
        return None
    phrase = text.strip(" ,")
    if f"{phrase} " in _DETERMINERS:
        return None
    changed = True
    while changed:
        changed = False
        for det in (*_DETERMINERS, *_FILLERS):
            if phrase.startswith(det):
                phrase = phrase[len(det) :]
                changed = True
        for word in CARE_WORDS:
            if phrase.startswith(word + " "):
                phrase = phrase[len(word) + 1 :]
                changed = True
    phrase = re.sub(r"\b(please|now|quickly)\b", "", phrase).strip(" ,")
    # "in a ceramic mug", "on the table": the place said with its preposition
    lead = re.match(
        r"(?:put (?:it|them) )?back (?:in|into|on|onto|to) "
        r"|(?:in|into|inside|on|onto|to|at|with|using|from|under|near|by) ",
        phrase,
    )  # ("back in the cabinet", "put it back on the shelf": where it goes)
    if lead is not None and lead.end() < len(phrase):
        return noun_phrase(phrase[lead.end() :])
    return phrase or None


def singular(word: str) -> str:
    """A plural noun's singular, for the usual English endings (toys -> toy, boxes -> box)."""
    for plural, single in (
        ("ies", "y"),
        ("ches", "ch"),
        ("shes", "sh"),
        ("sses", "ss"),
        ("xes", "x"),
    ):
        if word.endswith(plural) and len(word) > len(plural) + 1:
            return word[: -len(plural)] + single
    if word.endswith("s") and not word.endswith("ss") and len(word) > 3:
        return word[:-1]
    return word


def match_option(answer: str, options: list[str], by_word: bool = True) -> str | None:
    """The option a free-text answer picks: "coffee please" -> coffee, "the dining table"
    -> dining_table, "2" -> the second, "the dining one" -> dining_table (one word of
    one option's name, unless `by_word` is false); None when it picks none (or several)."""
    text = clean_text(answer)
    if text.isdigit() and 1 <= int(text) <= len(options):
        return options[int(text) - 1]
    phrase = noun_phrase(text) or text
    key = _key(phrase)
    keys = {_key(o): o for o in options}  # options may be names or labels with spaces
    tokens = re.findall(r"[a-z0-9]+", text)
    negated = {k for k, t in enumerate(tokens) if NEGATION.fullmatch(t)}

    def refused(option_key: str) -> bool:
        """Named right after a negation ("not the coffee", "anything but coffee")."""
        head = option_key.split("_")[0]
        return any(
            tokens[k] in (head, singular(head)) and negated & set(range(k - 3, k))
            for k in range(len(tokens))
        )

    if not negated:
        for option_key, option in keys.items():
            if key == option_key or singular(key) == option_key or key == singular(option_key):
                return option
    words = set(tokens) | {singular(w) for w in tokens}
    hits = [k for k in keys if set(k.split("_")) <= words and not refused(k)]
    # the most specific name said: "the ceramic salad plate" over "salad plate"
    hits = [k for k in hits if not any(set(k.split("_")) < set(o.split("_")) for o in hits)]
    if len(hits) == 1:
        return keys[hits[0]]
    if negated or not by_word:  # with a refusal in it, only a whole name said counts
        return None
    partial = [
        o for k, o in keys.items() if any(part in words for part in k.split("_") if len(part) > 2)
    ]
    return partial[0] if len(partial) == 1 else None


def _key(text: str) -> str:
    return re.sub(r"[\s\-]+", "_", text.strip().lower())


NEGATION = re.compile(r"\b(not|but|except|without|no|never|don't want|rather not)\b")
NONE_OF_THESE = re.compile(r"\b(none of (these|them|those)|neither|something else|other|nothing)\b")
ANY_OF_THESE = re.compile(
    r"\b(any|anything|whichever|whatever(?! is| are| that| which)|you choose|you decide|"
    r"you pick|up to you|your choice|surprise me|don't care|dont care|don't mind|dont mind|"
    r"doesn't matter|either)\b"
)


_REQUEST = re.compile(
    r"^\s*(?:(?:no|yes|ok|okay|sure)[,!.]?\s+)?(?:(?:the\s+)?(?:kitchen\s+)?robot\s+"
    r"(?:should|must|needs\s+to|has\s+to|will|can)|you\s+(?:should|must|need\s+to|have\s+to"
    r"|can|could)|i\s+(?:want|need|would\s+like|'d\s+like)\s+you\s+to|please)\s+",
    re.IGNORECASE,
)


def strip_request(text: str) -> str:
    """ "The robot should mix two eggs" -> "mix two eggs"; "You should use the chef's
    knife" -> "use the chef's knife" (an answer said as an instruction)."""
    while (m := _REQUEST.match(text)) is not None and m.end() < len(text):
        text = text[m.end() :]
    return text
