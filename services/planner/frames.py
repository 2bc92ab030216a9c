"""What a person asked for: the task family and its slots (pure, no I/O).

ERCP's first step: an instruction becomes a `TaskFrame` (fetch, hand over, put,
tidy, heat, pour, open, close, turn on/off) whose slots (object, source,
destination, recipient, room, category, constraints) hold phrases until grounding
in the EKG replaces them with node names. `analyse` is the rules backend's parser;
an LLM backend fills the same frame.
"""

from __future__ import annotations

import re
from typing import Literal

from services.contracts.planner import TaskFrame, TaskType

_POLITE = re.compile(
    r"\b(please|could you|can you|would you|will you|kindly|for me|i want you to"
    r"|i'd like you to|robot)\b"
)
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
_LIMIT = re.compile(
    r"\b(?:in|within|under)\s+(\d+(?:\.\d+)?)\s*(seconds?|secs?|s|minutes?|mins?|min|hours?|h)\b"
)

# (pattern, task): named groups are slots; the first pattern that matches wins.
_PATTERNS: list[tuple[re.Pattern[str], TaskType]] = [
    (re.compile(r"^pick up (?P<object>.+?)(?: from (?P<source>.+?))?,? (?:and )?"
                r"(?:place|put|set) it (?P<prep>on top of|onto|on|into|inside|in) "
                r"(?P<destination>.+)$"), "put"),
    (re.compile(r"^(?:hand|give|pass) (?P<object>.+?) to (?P<recipient>.+)$"), "hand_over"),
    (re.compile(r"^(?:hand|give|pass) (?P<recipient>me|us|(?!(?:the|a|an|my|some|that|this)\b)"
                r"[a-z_0-9]+) (?P<object>.+)$"), "hand_over"),
    (re.compile(r"^(?:get|bring|fetch|grab) (?P<recipient>me|us) (?P<object>.+?)"
                r"(?: from (?P<source>.+?))?(?: (?:to|on|onto) (?P<destination>.+))?$"), "fetch"),
    (re.compile(r"^(?:i want|i would like|i'd like|can i have|could i have|may i have) "
                r"(?P<object>.+?)(?: from (?P<source>.+?))?$"), "fetch"),
    (re.compile(r"^(?:get|bring|fetch|take|carry) (?P<object>.+?)(?: from (?P<source>.+?))? "
                r"(?:to|onto|on) (?P<destination>.+)$"), "fetch"),
    (re.compile(r"^(?:get|bring|fetch) (?P<object>.+?)(?: from (?P<source>.+?))?$"), "fetch"),
    (re.compile(r"^(?:put|place|move|set|store) (?P<object>.+?) "
                r"(?P<prep>on top of|onto|on|into|inside|in) (?P<destination>.+)$"), "put"),
    (re.compile(r"^put (?:away )?(?P<object>.+?)(?: away)?$"), "put"),
    (re.compile(r"^(?:clean up|tidy up|tidy|clear up|pick up) (?P<what>.*)$"), "tidy"),
    (re.compile(r"^(?:clean|tidy)$"), "tidy"),
    (re.compile(r"^(?:heat|warm|reheat)(?: up)? (?P<object>.+?)(?: in (?P<destination>.+))?$"),
     "heat"),
    (re.compile(r"^pour (?P<object>.+?) (?:into|in|in to) (?P<destination>.+)$"), "pour"),
    (re.compile(r"^(?:turn|switch) on (?P<object>.+)$"), "turn_on"),
    (re.compile(r"^(?:turn|switch) off (?P<object>.+)$"), "turn_off"),
    (re.compile(r"^(?:turn|switch) (?P<object>.+?) on$"), "turn_on"),
    (re.compile(r"^(?:turn|switch) (?P<object>.+?) off$"), "turn_off"),
    (re.compile(r"^open (?P<object>.+)$"), "open"),
    (re.compile(r"^(?:close|shut) (?P<object>.+)$"), "close"),
]  # fmt: skip


def clean_text(text: str) -> str:
    text = text.lower().strip()
    text = re.sub(r"[!?.;:\"]+", " ", text)
    text = _POLITE.sub(" ", text)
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


def analyse(instruction: str) -> TaskFrame:
    """The rules backend's analysis: the task family and the slot phrases of an instruction."""
    text = clean_text(instruction)
    care = [w for w in CARE_WORDS if re.search(rf"\b{w}\b", text)]
    limit = None
    if m := _LIMIT.search(text):
        value, unit = float(m.group(1)), m.group(2)
        limit = value * (60.0 if unit.startswith("m") else 3600.0 if unit.startswith("h") else 1.0)
        text = (text[: m.start()] + text[m.end() :]).strip()
    for pattern, task in _PATTERNS:
        match = pattern.match(text)
        if match is None:
            continue
        groups = {k: v for k, v in match.groupdict().items() if v}
        frame = TaskFrame(task=task, care=care, time_limit_s=limit)
        prep = groups.get("prep", "")
        placement: Literal["on", "in"] | None = None
        if prep:
            placement = "in" if prep in ("in", "into", "inside") else "on"
        if task == "tidy":
            what = noun_phrase(groups.get("what"))
            if what in (
                None,
                "room",
                "the room",
                "up",
                "everything",
                "this room",
                "house",
                "the house",
            ):
                what = None
            return frame.model_copy(update={"category": what})
        recipient = groups.get("recipient")
        if (
            task in ("fetch", "hand_over")
            and recipient in (None, "me", "us")
            and "destination" not in groups
        ):
            recipient = "me" if task == "hand_over" or recipient else recipient
        return frame.model_copy(update={
            "object": _definite(groups.get("object")),
            "source": _definite(groups.get("source")),
            "destination": _definite(groups.get("destination")),
            "placement": placement,
            "recipient": recipient if recipient in (None, "me", "us") else noun_phrase(recipient),
        })  # fmt: skip
    return TaskFrame(task="unknown", care=care, time_limit_s=limit)


_VAGUE = frozenset({"something", "anything", "it", "that", "this", "stuff", "things", "one"})


def _definite(text: str | None) -> str | None:
    """A slot's noun phrase, or None for words that name nothing ("open something")."""
    phrase = noun_phrase(text)
    return None if phrase in _VAGUE else phrase


def match_option(answer: str, options: list[str]) -> str | None:
    """The option a free-text answer picks: "coffee please" -> coffee, "the dining table"
    -> dining_table, "2" -> the second; None when it picks none (or several)."""
    text = clean_text(answer)
    if text.isdigit() and 1 <= int(text) <= len(options):
        return options[int(text) - 1]
    if NEGATION.search(text):  # "not the coffee", "anything but coffee": never a pick
        return None
    phrase = noun_phrase(text) or text
    key = _key(phrase)
    keys = {_key(o): o for o in options}  # options may be names or labels with spaces
    for option_key, option in keys.items():
        if key == option_key or singular(key) == option_key or key == singular(option_key):
            return option
    words = set(re.findall(r"[a-z0-9]+", text)) | {
        singular(w) for w in re.findall(r"[a-z0-9]+", text)
    }
    hits = [o for k, o in keys.items() if set(k.split("_")) <= words]
    if len(hits) == 1:
        return hits[0]
    partial = [
        o for k, o in keys.items() if any(part in words for part in k.split("_") if len(part) > 2)
    ]
    return partial[0] if len(partial) == 1 else None


def _key(text: str) -> str:
    return re.sub(r"[\s\-]+", "_", text.strip().lower())


NEGATION = re.compile(r"\b(not|but|except|without|no|never|don't want|rather not)\b")
NONE_OF_THESE = re.compile(r"\b(none of (these|them|those)|neither|something else|other|nothing)\b")
ANY_OF_THESE = re.compile(
    r"\b(any|anything|whichever|you choose|don't care|dont care|doesn't matter|either)\b"
)
