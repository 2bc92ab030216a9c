"""The rules backend's analysis of an instruction: steps, roles, constraints, and every
word accounted for (pure, no I/O).

An instruction is split into sentences and clauses ("X, then Y", "X and Y", "after X,
Y", "X before Y", "first ... then ... finally"); each clause is a verb of the lexicon
(`prompts/lexicon.yaml`) and its arguments, whose roles come from prepositions (in,
onto, next to, from, to, with, using, ...). "it", "them" and "there" refer to an
earlier step (`@k.object`), a list of objects ("the cup and the plate") makes one step
each, "don't ..." and "without ..." become `never` constraints, "before pouring" a
`before` constraint, "within two steps" a `within_steps` one. Politeness, fillers,
manner words and conditions are accounted for and kept where they matter (`care`,
`condition`). A clause without a verb the lexicon knows is an `unknown` span: the
planner asks about it, it is never dropped. A request no service robot does
("give me a massage") is `beyond`.
"""

from __future__ import annotations

import re
from contextvars import ContextVar
from dataclasses import dataclass, field

from services.contracts.plan import PlanConstraint, StepPattern
from services.contracts.planner import Analysis, TaskFrame, TaskType
from services.domain.knowledge import knowledge
from services.planner.frames import CARE_WORDS
from services.planner.frames import singular as singular_of
from services.planner.language.lexicon import Lexicon, lexicon

MAX_STEPS = 20
_SENTENCE = re.compile(r"[.;!?\n]+")
_TOKEN = re.compile(
    r"\d+/\d+|\d+(?:\.\d+)?(?![a-z_])|[a-z0-9_]+(?:['’-][a-z0-9_]+)*(?:(?<=s)'(?= [a-z]))?|,"
)  # ("the kids' toys": a plural's possessive keeps its apostrophe)
_NUMBERS = {
    "one": 1,
    "two": 2,
    "three": 3,
    "four": 4,
    "five": 5,
    "six": 6,
    "seven": 7,
    "eight": 8,
    "nine": 9,
    "ten": 10,
    "twenty": 20,
    "thirty": 30,
    "a": 1,
    "an": 1,
}
_UNITS = {
    "second": 1.0,
    "seconds": 1.0,
    "sec": 1.0,
    "secs": 1.0,
    "s": 1.0,
    "minute": 60.0,
    "minutes": 60.0,
    "min": 60.0,
    "mins": 60.0,
    "hour": 3600.0,
    "hours": 3600.0,
    "h": 3600.0,
    "day": 86400.0,
    "days": 86400.0,
    "week": 604800.0,
    "weeks": 604800.0,
}
_NEGATIONS = (
    ("do", "not"),
    ("don't",),
    ("dont",),
    ("never",),
    ("do", "n't"),
    ("please", "don't"),
    ("avoid",),
    ("no",),
)
_SURFACE_PART = re.compile(r"^(?:the )?(?:middle|centre|center|corner|edge|side|end|top|"
                           r"surface|back|front) of\b")  # fmt: skip
_SET_THE_TABLE = re.compile(
    r"^(?:set|lay) (?:the |a |up the )?(?:dinner |dining |kitchen )?table\b"
)
_LOADED = {"dishwasher": "dishes", "washing_machine": "clothes", "clothes_dryer": "clothes"}
"""What is loaded into a machine ("load the dishwasher": the dishes)."""
_SETTING_UNITS = frozenset({"degrees", "degree", "c", "f", "celsius", "fahrenheit", "watts", "w"})
_WHEN_WORDS = frozenset({"before", "after", "until", "till", "by", "once", "when", "while"})
_SUBJECTS = frozenset({"we", "i", "they", "he", "she", "everyone", "everybody", "someone",
                       "somebody", "guests", "visitors", "people"})  # fmt: skip
_TIME_NOUNS = frozenset(
    {"breakfast", "brunch", "lunch", "dinner", "supper", "dessert", "bedtime", "work",
     "school", "class", "church", "tonight", "noon", "midday", "midnight", "morning",
     "evening", "afternoon", "tomorrow", "today", "later", "sunset", "sunrise", "party",
     "meeting", "movie", "film", "game", "show", "weekend", "nap", "naptime", "mealtime"}
)  # fmt: skip
"""Times a step is to be done by or after ("after breakfast", "before bedtime")."""
_CLOCK = frozenset(
    {"tonight", "tomorrow", "today", "noon", "midday", "midnight", "morning", "evening",
     "afternoon", "later", "lunchtime", "dinnertime", "bedtime"}
)  # fmt: skip
_ALWAYS_SPLIT = (
    ("and", "then"),
    (",", "then"),
    ("then",),
    ("after", "that"),
    ("afterwards",),
    ("next",),
    ("finally",),
    ("lastly",),
    ("after", "which"),
    ("and", "finally"),
    ("later",),
    ("and", "also"),
    ("also",),
    ("as", "well", "as"),
    ("plus",),
)
_MAYBE_SPLIT = (("and",), (",",), ("but",), (",", "and"), (",", "but"), ("or",))
_FIRST = (("first",), ("first", "of", "all"), ("to", "start"), ("start", "by"), ("begin", "by"))
_PLURAL_REFERENCES = frozenset(
    {
        "them",
        "both",
        "all of them",
        "both of them",
        "these",
        "those",
        "ingredients",
        "all the ingredients",
        "all ingredients",
        "everything",
    }
)
"""References to every thing of the last list ("mix the ingredients"): a step each."""
_PRESENT: ContextVar[frozenset[str]] = ContextVar("present", default=frozenset())
"""The kinds of the things there are, for the analysis under way."""
_THEM = frozenset({"him", "her", "them"})
"""A person said again: the one an earlier step was for."""
_PRONOUNS = _PLURAL_REFERENCES | frozenset(
    {
        "some",
        "some of it",
        "a little",
        "a bit",
        "half of it",
        "the rest",
        "all of it",
        "it",
        "this",
        "that",
        "one",
        "the same one",
        "one of them",
        "one of those",
        "of them",  # "on one of them": its number read as an amount
        "of those",
        "either of them",
        "either one",
        "the other one",
        "the same",
        "same one",
        "each",
    }
)
_SHAPING = frozenset({"cut"})
_VESSELS = frozenset(
    {"bowl", "bowls", "cup", "cups", "glass", "glasses", "mug", "mugs", "plate", "plates", "pot",
     "pan", "jar", "bottle", "can", "box", "bag", "tray", "basket", "dish", "pitcher", "jug"}
)  # fmt: skip
"""Measures that are places too: "into the bowl of cottage cheese" is into the bowl."""
_MOVING = frozenset({"pour", "heat", "put", "fetch", "hand_over", "throw"})
"""Steps that move what earlier steps made: "pour the mixture" is what holds it."""
_PANS = frozenset({"pan", "pot", "skillet", "saucepan", "wok", "kettle", "stockpot", "dish"})
_ROOM_NUMBER = re.compile(
    r"\b(in|to|from|at)\s+(\d{3,4})\b(?!\s*(?:s\b|sec|second|min|minute|h\b|hour|ml|l\b|g\b|"
    r"kg|degree|°|c\b|f\b|%|percent|watt|w\b))",
    re.IGNORECASE,
)
"""A room said by its number alone ("the patient in 105"), not an amount or a time."""
_DIALED = re.compile(
    r"\b(?:set|heat|preheat|turn|bake|cook|warm|raise|lower|roast)\b[^,.;]*$", re.I
)


def _room_numbered(m: re.Match[str]) -> str:
    """ "in 105" as "in room 105"; "set the oven to 180" stays a setting."""
    if _DIALED.search(m.string[: m.start()]):
        return m.group(0)
    return f"{m.group(1)} room {m.group(2)}"


_HEADER = re.compile(r"^\s*(?P<head>[^:]{1,120}?)\s*:(?!\d)\s*(?P<rest>\S.*)$", re.DOTALL)
"""An instruction that names what it is for, then a colon and its steps."""
_CORRECTION = re.compile(
    r"(?:(?:^|[,.;!]|\s-+)\s*(?:no[,.]? actually|actually|or rather|make that|scratch that)"
    r"|(?:^|[,.;!]|\s-+|\s)\s*(?:no[,.]? wait|wait[,.]? no|no[,.]? sorry|sorry[,.]? i mean|"
    r"sorry[,.]? i meant|no[,.]? i mean|i mean|i meant))\b[,.!]*\s*",
    re.IGNORECASE,
)
"""Words with which a person takes back what they just said ("..., no wait, a tea")."""
_INSTEAD = re.compile(r"[,\s]*\binstead\b(?: of (?:that|it))?[.!]*\s*$", re.IGNORECASE)
_CLAUSE_END = re.compile(r"[,.;!?]\s*|\s(?:and|then|and then)\s", re.IGNORECASE)
_LAST_PHRASE = re.compile(
    r"(?:\b(?:on|in|into|onto|to|at|under|from|next to|near)\s+)?"
    r"\b(?:the|a|an|some|my|your|that|this)\s+(?:(?!\b(?:the|a|an|some|my|your|that|this)\b)"
    r"[a-z' -])*$",
    re.IGNORECASE,
)
"""The thing last named in a clause ("bring me a coffee": a coffee), put right by a
correction that names another."""
_MAKING = frozenset({"stir", "heat", "cut", "spread", "put", "pour", "fill"})
"""Steps that make something ("the mixture" later names what they made)."""
_ADDING = frozenset({"add", "stir in", "mix in", "fold in", "whisk in", "tip into"})
_COMBINING = frozenset({"stir", "put", "fetch", "hand_over", "heat", "spread", "pour"})
"""Steps whose "with" food is one more of their things ("mix it with the eggs")."""
_PIECES = frozenset(
    {
        "pieces",
        "bits",
        "halves",
        "half",
        "two",
        "chunks",
        "shards",
        "wedges",
        "slices",
        "cubes",
        "strips",
        "quarters",
    }
)  # "into pieces", "into a paste"
_LET_WAIT = frozenset(
    {
        "stand",
        "rest",
        "cool",
        "sit",
        "set",
        "steep",
        "marinate",
        "simmer",
        "drain",
        "thaw",
        "chill",
        "soak",
        "rise",
        "dry",
    }
)
_ENSURE = (
    ("make", "sure"),
    ("make", "sure", "that"),
    ("ensure",),
    ("ensure", "that"),
    ("check", "that"),
    ("see", "that"),
)
_MADE_STATES = {
    "off": "turn_off",
    "on": "turn_on",
    "closed": "close",
    "shut": "close",
    "open": "open",
    "unplugged": "unplug",
    "out": "extinguish",
    "lit": "light",
    "clean": "wash",
}
_PURPOSE_VERBS = frozenset({"let", "help", "allow", "avoid", "prevent", "stop", "keep", "see",
                            "check", "save", "air", "cool", "thaw", "defrost", "soak", "rest",
                            "dry", "settle", "ripen", "chill", "freshen", "charge"})  # fmt: skip
"""Verbs an infinitive of purpose starts with besides the lexicon's ("to let the air in")."""
_KEPT_STATES = {
    "on": "turn_off",
    "running": "turn_off",
    "off": "turn_on",
    "open": "close",
    "closed": "open",
    "lit": "extinguish",
    "burning": "extinguish",
}
_BOUNDARIES = frozenset({",", "and", "then", "after", "before", "for", "within", "until", "when"})
_POLITE_WORDS = frozenset({"please", "pls", "plz", "kindly", "thanks"})
_COUNTERPARTS = {
    "close": ("open", "close"),
    "open": ("close", "open"),
    "turn_off": ("turn_on", "turn_off", "heat"),
    "turn_on": ("turn_off", "turn_on"),
    "extinguish": ("light",),
    "unplug": ("plug_in",),
}
"""The steps "it" most likely means for a verb: "open the fridge, take out the milk and
close it" closes the fridge."""
_ADVERBS = frozenset(
    {
        "around",
        "about",
        "away",
        "up",
        "down",
        "off",
        "out",
        "over",
        "here",
        "back",
        "outside",
        "inside",
        "in",
    }
)
_VAGUE = frozenset({"something", "anything", "stuff", "things", "something else"})
_THERE = frozenset({"there", "back there", "in there", "over there", "the same place"})
_SOME = ("some", "something", "anything")
"""Words before a thing not named yet ("give the dog something to eat")."""
_DETERMINERS = frozenset(
    {
        "the",
        "a",
        "an",
        "some",
        "my",
        "your",
        "our",
        "his",
        "her",
        "their",
        "that",
        "this",
        "those",
        "these",
        "any",
        "its",
    }
)
_ARTICLES = frozenset({"a", "an", "the", "some", "any"})
_MOVES_PEOPLE = frozenset({"pick_up", "put", "throw", "drop", "push", "pull", "close"})
_HARMS = frozenset({"cut", "break", "heat", "stir", "dirty", "wash"})  # done to a person: harm
# a person's body as a place: "in the patient's mouth", "on my hands" (care a person gives)
_BODY = frozenset({"mouth", "face", "eye", "eyes", "ear", "ears", "nose", "head", "hair", "hand",
                   "hands", "arm", "arms", "leg", "legs", "foot", "feet", "skin", "lips", "teeth",
                   "neck", "chest", "body", "wound", "throat"})  # fmt: skip
_BODY_OWNER = re.compile(
    r"(?:^|\s)(my|your|his|her|their|[a-z0-9]+'s?|[a-z0-9]+ s)\s+(?:\w+\s+)?(\w+)$"
)  # "my left hand": its owner ("my") and the part ("hand")
_ON_PARTS = frozenset(
    {"press", "turn_on", "turn_off", "open", "close", "push", "pull", "touch", "wipe", "wash"}
)
"""Steps that act on a thing by its part ("press the button on the kettle")."""
_UNIT_MEASURES = frozenset(
    {"part", "parts", "cup", "cups", "tablespoon", "tablespoons", "tbsp", "teaspoon",
     "teaspoons", "tsp", "gram", "grams", "g", "kg", "ml", "litre", "litres", "liter",
     "liters", "oz", "ounce", "ounces", "pound", "pounds", "lb", "lbs", "pinch", "dash"}
)  # fmt: skip
"""Measures said without "of" after a number: "2 cups flour", "equal parts yogurt"."""
_ADJECTIVES = frozenset(
    {"clean", "empty", "fresh", "ripe", "whole", "raw", "dry", "hot", "cold", "warm", "small",
     "large", "big", "little", "medium", "sharp", "dirty", "new", "old", "clear", "soft"}
)  # fmt: skip
"""Words that say how a thing is: "a clean, empty bowl" is one bowl, not two things."""
_NEEDS = {"thirsty": "drink", "hungry": "food", "peckish": "snack"}


def _said_of(clause: Clause) -> str:
    return " ".join(t for t in clause.tokens if t not in (",", "and", "as"))


def felt(said: str) -> bool:
    """Whether words are only how the person feels ("I'm cold", "it's too dark in here")."""
    return any(p.fullmatch(said) for p, _, _ in _REMEDIES)


_FEEL = (
    r"(?:i'm|i am|i feel|i'm feeling|i am feeling|we're|we are|it's|it is|it feels"
    r"|it's getting|it is getting)"
)
_SO = r"(?:(?:so|very|a bit|really|too|a little|rather|quite|pretty|kind of|super) )*"
_REMEDIES: tuple[tuple[re.Pattern[str], str, str], ...] = (
    (re.compile(rf"{_FEEL} {_SO}dark(?: in here| here)?|i can't see(?: anything)?(?: in here)?"
                r"|i cannot see(?: anything)?"), "turn_on", "light"),
    (re.compile(rf"{_FEEL} {_SO}(?:cold|freezing|chilly)(?: in here| here)?"), "turn_on", "heater"),
    (re.compile(rf"{_FEEL} {_SO}(?:hot|boiling|stuffy|warm)(?: in here| here)?"), "turn_on", "fan"),
)  # fmt: skip
"""How the person feels, said alone, and what the robot does for it, in their room:
"it's too dark in here" turns the light on, "I'm cold" the heater, "it's stuffy" the
fan (said after a step, it is that step's reason)."""
_ADDED_TO_DRINKS = frozenset({"milk", "honey", "sugar", "lemon", "cream", "sweetener",
                              "syrup", "cinnamon", "ice", "cubes"})  # fmt: skip
"""What is added to a drink once it is made ("a tea with honey")."""
_CARE_GIVEN = frozenset(
    {
        "bath",
        "shower",
        "wash",
        "massage",
        "haircut",
        "hug",
        "kiss",
        "injection",
        "shot",
        "shave",
        "manicure",
        "bed bath",
        "sponge bath",
        "cuddle",
        "rub",
        "back rub",
        "lift",
        "push",
        "piggyback",
        "ride",
    }
)
"""What is given to a person as care, not handed over ("give the baby a bath")."""
_SPREADS = frozenset(
    {
        "butter",
        "margarine",
        "jam",
        "honey",
        "peanut butter",
        "nutella",
        "marmalade",
        "cream cheese",
        "jelly",
        "marmite",
        "vegemite",
        "spread",
    }
)
"""What is spread on toast, not toasted with it ("toast with butter")."""
_TITLES = frozenset(
    {
        "mr",
        "mrs",
        "ms",
        "miss",
        "dr",
        "doctor",
        "mister",
        "madam",
        "sir",
        "nurse",
        "auntie",
        "aunt",
        "uncle",
        "grandpa",
        "grandma",
        "granny",
    }
)
"""Words a person's name is said after ("Mr Lee", "Nurse Kim")."""
_ASKED_OF_YOU = re.compile(
    r"^\s*(?:please,? )?(?:i|we)(?: really)?(?: need| want|'d like| would like|'d love"
    r"| would love|\u2019d like) (?:you|the robot) to\s+",
    re.IGNORECASE,
)
"""A request said as a wish of what the robot should do: the request itself follows."""
_LET_HAVE = re.compile(
    r"^(?:let|allow)\s+((?:the |my |your |our |his |her |their )?[a-z]+)\s+(?:to\s+)?"
    r"(?:have|eat|drink|play with|use|hold|take|touch|chew on|chew|lick|taste|try|keep)\s+"
    r"(?=(?:the|a|an|some|my|your|his|her|their|this|that|these|those)\b)"
)
"""Letting someone have a thing is giving it to them: "let the dog eat the chocolate"."""
_WANT_DONE = re.compile(
    r"(?:please )?(?:i want|i'd like|i would like|i need|can i have|could i have|i'd love)"
    r" ((?:the|my|this|that|these|those) [a-z ]+?) (\w+ed|cut|done)(?: please)?"
)  # "I want the bread toasted"
_PET_CARE = frozenset({"bath", "wash", "walk", "shower", "haircut", "trim", "pat", "scratch",
                       "brush", "stroke", "cuddle", "hug", "rub"})  # fmt: skip
"""What is given to a pet as care, not as a thing ("give the dog a bath", "a pat")."""
_PARTICLES = frozenset({"up", "away", "back", "out", "over", "down", "in", "on", "off",
                        "around", "along", "across"})  # fmt: skip
"""A verb's particle said before its thing ("bring up bob's cup"), never a name."""
_WISH = re.compile(
    r"(?:(?:i|we) (?:want|wanna|need|would like|am going|are going)|(?:i'd|we'd) like"
    r"|(?:i'm|we're) going)"
)
"""The person's own wish, said before "to" ("I want to read"): why, not a step."""
_STATED_AFTER = re.compile(
    r"(?:(?:it's|it is|it feels) (?:\w+ )?(?:in here|out here|outside|in the room)\b"
    r"|(?:it's|it is|it's getting) (?:too |so |very |really )?(?:dark|freezing|stuffy|chilly"
    r"|boiling in here|raining|snowing|windy|noisy|loud|bright|sunny|late|cold outside)\b"
    r"|(?:it's|they're|it is|they are) (?:very |too )?(?:hot|boiling|empty|full|wet|broken|lit"
    r"|on|raw|dirty|open|running|plugged in|spoiled|scalding|sharp|cold|chilled|frozen|clean"
    r"|heavy|fragile|fresh)\b"
    r"|i can't see|i cannot see"
    r"|(?:she|he|they|i|we)(?:'s|'ve| has| have)? (?:already|just) (?:took|taken|had|eaten"
    r"|swallowed|done)\b(?: [a-z' ]+)?"
    rf"|(?:{_WISH.pattern}) to (?!\w+ (?:you|the robot)\b)[a-z][a-z' ]*"
    r"|(?:it|they) (?:keeps?|won't stop|will not stop|is|are) (?:beeping|ringing|buzzing|leaking"
    r"|dripping|making a noise|making noise|flickering)\b"
    r"|(?:i'm|i am|i feel|i'm feeling|i am feeling|she's|he's|they're|we're|she is|he is"
    r"|they are|we are|she feels|he feels) (?:so |very |a bit |really |too |a little )?"
    r"(?:cold|hot|thirsty|hungry|tired|sleepy|freezing|chilly|warm|bored|ill|sick|unwell"
    r"|asleep|sleeping|napping|resting|working|studying|reading|busy|on the phone"
    r"|in a meeting|coming|on (?:her|his|their|my|our) way|in (?:the|a) (?:bath|bathtub|tub"
    r"|shower|pool)|(?:taking|having) (?:a|the) (?:bath|shower)|in bed)\b"
    r"|(?:the|my|our|your) (?:\w+ )?(?:baby|patient|child|kids?|children|guests?|visitors?|"
    r"husband|wife|mum|mom|dad|grandma|grandpa|mother|father|son|daughter|neighbou?rs?|"
    r"boss|team|family|dog|cat)(?:'s| is| are) (?:still |already |fast |finally |now )?"
    r"(?:asleep|sleeping|napping|resting|awake|working|studying|reading|busy|coming|here|"
    r"home|hungry|thirsty|cold|hot|sick|ill|on the phone|in a meeting|on (?:her|his|their) "
    r"way)\b)"
)  # fmt: skip
"""A reason said after a step (", it's hot in here"), or a state of its thing (", it's
hot": read with the thing by the dialogue)."""
ALLERGIC = re.compile(
    r"(?P<who>i'm|i am|i|i've|we're|we are|she's|he's|she is|he is|they're|they are|"
    r"(?:(?:the|my|our|your|his|her) )?[a-z]+(?: [a-z]+)?(?:'s| is| are| has| have))"
    r" (?:(?:severely |very |badly |really |seriously |quite )?(?:allergic|intolerant)"
    r" (?:to|of) (?:the |all |any )?(?P<what>[a-z][a-z ]*?(?:(?: and|,| or) [a-z]+)*?)"
    r"|(?:got )?(?:a |an )?(?:severe |bad |serious )?(?P<noun>[a-z]+(?: [a-z]+)?) allergy"
    r"|(?P<lactose>lactose) intolerant)(?: too| as well)?"
    r"(?=$|[,.;!?]| so | but | please)"
)
"""A person said to be allergic to something ("grandma is allergic to nuts", "I'm
allergic to shellfish"): kept with the steps in words; the planner never serves it to
them."""
_DROPPED_THEN_ASKED = re.compile(
    r"(?:i|we|i've|i have|we've) (?:just )?(?:dropped|left|lost|put|knocked|forgot|dropped)"
    r" (my|the|our|a|his|her) ([a-z0-9 ]+?) (under|underneath|beneath|behind|in|on|by|near"
    r"|next to|beside|down the back of) (?:the |my |our )?([a-z0-9 ]+?)[,.;!]* (?:so )?"
    r"(?:can|could|would|will) you (?:please )?(get|fetch|bring|grab|pick up|reach|find)"
    r" (?:it|them)(?: back| out| for me| up)*(?: please)?[?.!]*"
)
"""A mishap said, then a request about its thing: the thing fetched from where it went."""
_SPILLED_THEN_ASKED = re.compile(
    r"(?:(?:i|we|i've|i have|we've|someone|somebody|the [a-z]+|[a-z]+|my [a-z]+) (?:just )?"
    r"(?:has |have )?(?:spilled|spilt|dropped|knocked over|splashed)|there's|there is"
    r"|there are) (?:some |the |my |her |his |their |a little |a bit of |a )?([a-z ]+?)"
    r" (?:on|onto|all over|over|across) (?:the |my |our )?([a-z0-9 ]+?)[,.;!]* (?:so )?"
    r"(?:(?:can|could|would|will) you |please )?(?:please )?(?:clean|wipe|mop|tidy|clear)"
    r" (?:it|that|this|them)?(?: up| off)?(?: please)?[?.!]*"
)
"""A spill said, then a request to clean it: the place it went is wiped ("I spilled
milk on the floor, can you clean it up?", "there's juice on the table, wipe it")."""
_SPILLED_NO_PLACE = re.compile(
    r"(?:i|we|someone|somebody|the [a-z]+|[a-z]+|my [a-z]+) (?:just )?(?:has |have )?"
    r"(?:spilled|spilt|knocked over) (?:some |the |my |her |his |their |a )?([a-z ]+?)[,.;!]* "
    r"(?:so )?(?:(?:can|could|would|will) you |please )?(?:please )?(?:clean|wipe|mop|clear)"
    r" (?:it|that|this|them)?(?: up| off)?(?: please)?[?.!]*"
)
"""A spill said with no place ("mia spilled her juice, can you wipe it up?"): where it
went is asked."""
_OTHERS_NEED = re.compile(
    r"(?P<who>(?:the|my|our) [a-z ]+?|[a-z]+) (?:is|are|looks|seems|feels|gets|is getting|"
    r"looks a bit|is a bit|is very|is really) (?:so |very |really |a bit |a little )?"
    r"(?P<need>hungry|thirsty|dry|wilting|droopy|peckish)[.!]*"
)
"""Someone or something else said to need ("the dog is hungry", "the plant looks dry",
"mia is thirsty")."""
_BELONGS = re.compile(
    r"(?i)\s+(?:back\s+)?(?:where (?:it|they|each one|everything) (?:belongs?|goes|go|should "
    r"(?:be|go)|lives?|is kept|are kept)|in (?:its|their) (?:proper |own |usual )?places?|"
    r"in (?:its|their) spots?)\b"
)
"""Where a thing is kept, said as "where it belongs", "in their places": put away."""
_IS_IT = re.compile(
    r"(?:is|are) ((?:the|my|our) [a-z0-9 ]+?) (?:still )?(on|off|open|closed|shut|locked|"
    r"unlocked|lit|running|empty|full|clean)\??"
)
"""A state asked about ("is the fridge closed?"): checked, as "check whether ..." is."""
_CHECK_STATE = re.compile(
    r"(?:can you |could you |please )?(?:check|see|look)(?: to see)?"
    r" (?:if|whether) ((?:the|my|our) [a-z0-9 ]+?) (?:is|are|was) "
    r"(?:still )?(on|off|open|closed|shut|locked|unlocked|lit|running|empty|full|clean)"
    r"(?: or not)?(?: please)?[?.!]*"
)
"""A state to check: the thing is found and looked at (the robot can only look)."""
_EVERYTHING = (("everything",), ("all", "the", "things"), ("all", "the", "stuff"),
               ("whatever", "is"), ("whatever's",), ("anything",), ("all", "of", "the", "things"),
               ("everything", "that", "is"), ("all", "that", "is"))  # fmt: skip
_STATED = re.compile(
    r"(?:it's|it is|i'm|i am|we're|we are|it feels|it looks|it's getting|i can't|i cannot"
    r"|she's|he's|they're|she is|he is|they are|she feels|he feels)\b"
)
_NEEDS_DOING = re.compile(
    r"((?:the|my|this|that|these|those) [a-z ]+?) (?:needs?|wants?) (?:some |a bit of )?"
    r"(water|watering|\w+ing)"
)  # "the plant needs water", "the dishes need washing"
_WANT = (
    ("i", "want"),
    ("i", "would", "like"),
    ("i'd", "like"),
    ("i", "need"),
    ("i'd", "love"),
    ("can", "i", "have"),
    ("could", "i", "have"),
    ("may", "i", "have"),
    ("can", "i", "get"),
    ("could", "i", "get"),
    ("can", "i", "please", "have"),
    ("can", "i", "please", "get"),
    ("could", "i", "please", "have"),
    ("could", "i", "please", "get"),
    ("may", "i", "please", "have"),
    ("i'd", "like", "to", "have"),
    ("i", "would", "like", "to", "have"),
    ("i'll", "have"),
    ("i", "will", "have"),
    ("i'll", "take"),
    ("give", "me", "some"),
)
_HAVE_STATE = re.compile(r"\b(?:is|are|it's|gets?)\s+(on|running|lit|hot|open|boiling)\b")


def tokens_of(text: str) -> list[str]:
    return _TOKEN.findall(text.lower().replace("’", "'"))


def _starts(tokens: list[str], at: int, options: tuple[tuple[str, ...], ...]) -> int:
    """The length of the longest option at `at`, 0 for none."""
    best = 0
    for option in options:
        if tuple(tokens[at : at + len(option)]) == option and len(option) > best:
            best = len(option)
    return best


def base_form(word: str) -> list[str]:
    """The base forms a verb form may have: pouring -> pour, cutting -> cut, making -> make."""
    forms = [word]
    for suffix in ("ing", "ed"):
        if word.endswith(suffix) and len(word) >= len(suffix) + 2:
            stem = word[: -len(suffix)]
            forms += [stem, stem + "e"]
            if len(stem) > 2 and stem[-1] == stem[-2]:
                forms.append(stem[:-1])
    if word.endswith("s") and not word.endswith("ss") and len(word) > 3:
        forms.append(word[:-1])
    return forms


@dataclass
class Clause:
    tokens: list[str]
    order: str = "after"  # after / before: where it goes relative to the one it joins
    gerund: bool = False  # "before pouring": a constraint's clause
    without: bool = False  # "without using the bleach": what is not to be done
    lead: str = "without"  # the words that said so ("ensuring not to")
    opens: bool = False  # the first clause of its sentence


@dataclass
class Parsed:
    """A clause's reading: its family, roles and the rest of what it said."""

    family: TaskType | None
    verb: str = ""
    negated: bool = False
    objects: list[str] = field(default_factory=list)
    roles: dict[str, str] = field(default_factory=dict)
    placement: str | None = None
    care: list[str] = field(default_factory=list)
    amount: str | None = None
    duration_s: float | None = None
    setting: str | None = None
    condition: str | None = None
    within_steps: int | None = None
    span: str = ""
    beyond: bool = False
    goal: bool = False  # "make a salsa": a dish the other steps make
    sides: list[str] = field(default_factory=list)  # "with a side of crackers": brought too
    # "set the table with a glass of water": the water poured into a glass, the glass put
    poured: dict[str, str] = field(default_factory=dict)
    # "a can of tomato paste, a cup of water and two eggs": each thing's own amount
    amounts: dict[str, str] = field(default_factory=dict)
    # each thing of a list, in its order, with the care and amount said of it alone ("a
    # mug of hot water and a glass of water": the glass's water is not hot)
    each: list[tuple[str, tuple[str, ...], str | None]] = field(default_factory=list)


class Analyser:
    def __init__(self, lex: Lexicon | None = None) -> None:
        self.lex = lex or lexicon()

    # --- splitting -----------------------------------------------------------------

    def clauses(self, instruction: str) -> list[Clause]:
        out: list[Clause] = []
        for sentence in _SENTENCE.split(instruction.lower()):
            tokens = tokens_of(re.sub(r"\b(\d+) and (\d+/\d+)\b", r"\1 \2", sentence))
            if tokens:  # ("1 and 1/2 cups": one amount)
                split = [
                    part
                    for c in self._split(tokens)
                    for kept in _dismissal_apart(c)
                    for part in self._to_each(self._gapped(kept))
                ]
                if split:
                    split[0].opens = True
                out.extend(self._verb_carried(split))
        return out

    def _verb_carried(self, clauses: list[Clause]) -> list[Clause]:
        """ "Bring me the phone, then the keys": a clause of a thing alone, after one
        that brings, hands or takes something, is done with the same verb, to the same
        person and place ("bring mia the bear, then the ball": the ball to mia too; "take
        the book to the bedroom, then the phone": there too)."""
        for i in range(1, len(clauses)):
            tokens, before = clauses[i].tokens, clauses[i - 1].tokens
            whom = (  # "get sam a coffee and me a water": the same verb, to whom it says
                len(tokens) > 2
                and tokens[1] in _DETERMINERS
                and (
                    tokens[0] in ("me", "us", "him", "her", "them") or tokens[0] in self.lex.people
                )
            )  # (a word not known, "..., then florp the mug", is a verb not known: asked)
            if whom:
                at = self._skip(before, 0)
                verb = self.lex.verbs.match(before, at)
                if verb is not None and verb[1] in ("fetch", "hand_over"):
                    c = clauses[i]
                    said = before[at : at + len(verb[0])]
                    clauses[i] = Clause([*said, *tokens], c.order, c.gerund, c.without, c.lead,
                                        c.opens)  # fmt: skip
                continue
            if (
                not tokens
                or tokens[0] not in _DETERMINERS
                or self._verb_at(tokens, 0)
                or _AUXILIARIES & set(tokens)  # ("..., the baby is sleeping": said of it)
                or tokens[-1] in ("on", "off", "out", "up", "down", "away", "open", "shut")
            ):  # ("..., then the lights off": no thing brought)
                continue
            at = self._skip(before, 0)
            verb = self.lex.verbs.match(before, at)
            if verb is None or verb[1] not in ("fetch", "hand_over", "pick_up"):
                continue
            end = at + len(verb[0])
            said = before[at : end + self._whom_at(before, end)]
            if not any(self.lex.roles.match(tokens, k) for k in range(len(tokens))):
                said_to = self._to_at_end(before)  # ("... to the bedroom, then the phone")
                tokens = [*tokens, *said_to]
            c = clauses[i]
            clauses[i] = Clause([*said, *tokens], c.order, c.gerund, c.without, c.lead, c.opens)
        return clauses

    def _whom_at(self, tokens: list[str], at: int) -> int:
        """How many words at `at`, just after a verb that gives or brings, name whom to
        ("me", "mia", "my mother" in "give my mother the cup"): 0 for none."""
        words = tokens[at : at + 3]
        if words[:1] in (["me"], ["us"], ["him"], ["her"], ["them"]):
            return 1
        if len(words) < 2 or words[-1:] == [","]:
            return 0
        if words[0] in ("my", "our", "your", "his", "her", "their") and words[1] in (
            self.lex.people
        ):  # "give my mother the cup"
            return 2 if words[2:] and words[2] in _DETERMINERS else 0
        if words[1] not in _DETERMINERS:
            return 0
        name = words[0]  # "give mia the ball", "hand grandma the cup"
        if name in self.lex.people:
            return 1
        known = (
            name in _DETERMINERS
            or not name.isalpha()
            or self.lex.roles.match(tokens, at) is not None
            or self.lex.manner.match(tokens, at) is not None  # ("bring quickly the cup")
            or self.lex.polite.match(tokens, at) is not None
            or name in _ADVERBS
            or knowledge().kind(name) is not None
        )
        return 0 if known else 1

    def _to_at_end(self, tokens: list[str]) -> list[str]:
        """The "to ..." a clause ends with, where its thing goes ("to the kitchen", "to
        mia"): [] for none."""
        for k in range(len(tokens) - 1, 0, -1):
            m = self.lex.roles.match(tokens, k)
            if m is None:
                continue
            if tokens[k] == "to" and str(m[1]).startswith(("destination", "recipient")):
                return tokens[k:]
            return []
        return []

    def _as_a_step(self, instruction: str) -> str:
        """A wish or a need said as a state, read as the step that makes it so: "I want
        the bread toasted" -> "toast the bread", "the plant needs water" -> "water the
        plant", "the dishes need washing" -> "wash the dishes"; else as said."""
        text = instruction.strip().rstrip(".!")
        if _BELONGS.search(text):  # "put everything back where it belongs": put away
            return self._as_a_step(_BELONGS.sub(" away", text))
        m = _WANT_DONE.fullmatch(text.lower())
        if m is not None:
            thing, done = m.group(1), m.group(2)
            verb = next((f for f in base_form(done) if self.lex.family_of(f)), None)
            named = thing.split(" ", 1)[-1]
            if verb is not None and (knowledge().kind(named) or self.lex.rooms.match([named])):
                return f"{verb} {thing}"
        m = _LEFT_SO.fullmatch(text.lower())
        if m is not None and knowledge().kind(m.group(2)) is not None:
            # "the fridge is open", "the tv is still on in the lounge": the step that
            # undoes it (a statement to the robot, not a thing called "fridge is open")
            verb = "close" if m.group(3) == "open" else "turn off"
            return f"{verb} the {m.group(2)}{m.group(4) or ''}"
        m = _DROPPED_THEN_ASKED.fullmatch(text.lower())
        if m is not None:  # "I dropped my pen under the sofa, can you get it?": from there
            where = {"under": "from under", "underneath": "from under", "behind": "from behind",
                     "beneath": "from under"}.get(m.group(3), "from")  # fmt: skip
            return f"{m.group(5)} {m.group(1)} {m.group(2)} {where} the {m.group(4)}"
        m = _SPILLED_THEN_ASKED.fullmatch(text.lower())
        spilled = knowledge().kind(m.group(1)) if m is not None else None
        place = knowledge().kind(m.group(2)) if m is not None else None
        if (
            m is not None
            and spilled is not None
            and "drink" in spilled.categories  # (not the bleach, the candle or a glass)
            and not (place is not None and {"electronic", "mains_powered"} & place.tags)
        ):  # "I spilled milk on the floor, can you clean it up?": the floor wiped
            return f"wipe the {m.group(2)}"
        m = re.fullmatch(r"(?:put|set|leave|stick|pop) (.+?) on (?:charge|charging)", text.lower())
        if m is not None:  # "put my phone on charge": charged
            return f"charge {m.group(1)}"
        m = _CHECK_STATE.fullmatch(text.lower()) or _IS_IT.fullmatch(text.lower())
        if m is not None:  # "could you check if the stove is off?": found, and looked at
            return f"find {m.group(1)}"
        m = _SPILLED_NO_PLACE.fullmatch(text.lower())
        spilled = knowledge().kind(m.group(1)) if m is not None else None
        if m is not None and spilled is not None and "drink" in spilled.categories:
            return "wipe up the spill"  # "mia spilled her juice, can you wipe it up?": where?
        m = _OTHERS_NEED.fullmatch(text.lower())
        if m is not None:
            return self._needed(m.group("who"), m.group("need")) or instruction
        m = re.fullmatch(r"where(?: is| are| did i put|'s) ((?:the|my|our|your) [a-z0-9 ]+?)\??",
                         text.lower())  # fmt: skip
        if m is not None:  # "where is the remote": found
            return f"find {m.group(1)}"
        m = _NEEDS_DOING.fullmatch(text.lower())
        if m is not None:
            thing, doing = m.group(1), m.group(2)
            verb = (
                "water"
                if doing in ("water", "watering")
                else next(
                    (f for f in base_form(doing) if f != doing and self.lex.family_of(f)), None
                )
            )
            if verb is not None and knowledge().kind(thing.split(" ", 1)[-1]) is not None:
                return f"{verb} {thing}"
        return instruction

    def _needed(self, who: str, need: str) -> str | None:
        """What is done for someone or something said to need ("the dog is hungry": fed;
        "the plant looks dry": watered; "mia is thirsty": a drink brought to her)."""
        kind = knowledge().kind(who.split(" ", 1)[-1])
        if (
            kind is not None
            and "plant" in kind.categories
            and need in ("thirsty", "dry", "wilting", "droopy")
        ):
            return f"water {who}"
        if _pet(who) and need in ("hungry", "peckish"):
            return f"feed {who}"
        if _pet(who) and need == "thirsty":
            return f"give {who} some water"
        if need in _NEEDS and kind is None and who not in ("it", "this", "that"):
            return f"bring {who} a {_NEEDS[need]}"  # ("mia is thirsty": a drink for her)
        return None

    def _to_each(self, parts: list[Clause]) -> list[Clause]:
        """ "Bring the phone from the table and the keys from the shelf to the kitchen":
        where the last thing goes, each goes, that says nowhere of its own."""
        if len(parts) < 2 or not (said_to := self._to_at_end(parts[-1].tokens)):
            return parts
        out = []
        for c in parts[:-1]:
            goes = any(
                (m := self.lex.roles.match(c.tokens, k)) is not None
                and str(m[1]).startswith(("destination", "recipient"))
                for k in range(1, len(c.tokens))
            )
            tokens = c.tokens if goes else [*c.tokens, *said_to]
            out.append(Clause(tokens, c.order, c.gerund, c.without, c.lead, c.opens))
        return [*out, parts[-1]]

    def _gapped(self, clause: Clause) -> list[Clause]:
        """ "Put the novel on the bedside table and the phone on the desk", "... and the
        phone there too": a second thing and its place with the verb left out, a clause of
        its own with the verb said again."""
        tokens = clause.tokens
        verb = self.lex.verbs.match(tokens)
        if verb is None or verb[1] not in ("put", "fetch", "hand_over", "pick_up"):
            return [clause]
        size = len(verb[0])
        # ("bring me the book from the shelf and the pen from the desk": to me; "give mia
        # the ball from the hall and the scissors from the desk": both to mia)
        size += self._whom_at(tokens, size)
        said_from = ("destination",) if verb[1] == "put" else ("destination", "source")

        def place_at(words: list[str], start: int) -> int | None:
            # (a thing brought is said with where it is: "my glasses from the nightstand
            # and my phone from the coffee table")
            roles = self.lex.roles
            return next((k for k in range(start, len(words)) if (m := roles.match(words, k))
                         and m[1].startswith(said_from)
                         and not (words[k] == "to" and self._verb_at(words, k + 1))),
                        None)  # fmt: skip  # ("use the spatula to transfer ...": no place)

        place = place_at(tokens, size + 1)
        if place is None:
            return [clause]
        said_role = self.lex.roles.match(tokens, place)
        for a in range(place + 2, len(tokens) - 2):
            if tokens[a] != "and" or tokens[a + 1] not in _DETERMINERS:
                continue
            if "with" in tokens[place:a]:
                return [clause]  # "in a mug with a dollop of cream and a sprinkle of ...": sides
            rest = tokens[a + 1 :]
            also = (
                2 if rest[-2:] == ["as", "well"] else 1 if rest[-1:] in (["too"], ["also"]) else 0
            )
            if also and place_at(rest, 2) is None and not _there_at_end(rest) and len(rest) > also:
                rest = [*rest[:-also], "there", *rest[-also:]]  # "... and the tomato too"
            from_there = (  # "grab the cup from the sink and the plate": the plate, not a
                # place named "sink and the plate", nor the plate from the sink
                said_role is not None and said_role[1] == "source"
                and place_at(tokens, place + 1) is None and _a_thing(rest)
            )  # fmt: skip
            if place_at(rest, 2) is None and not _there_at_end(rest) and not from_there:
                continue
            if self.lex.verbs.match(rest) is not None:
                return [clause]  # "and the ... " that is a verb's clause is split already
            first = Clause(tokens[:a], clause.order, clause.gerund, clause.without, clause.lead)
            again = Clause([*tokens[:size], *rest], clause.order, clause.gerund, clause.without,
                           clause.lead)  # fmt: skip
            return [first, *self._gapped(again)]
        return [clause]

    def _verb_at(self, tokens: list[str], at: int) -> int:
        """How many words of a verb (or a negation and verb) start at `at` (0: none)."""
        at += self._skip(tokens, at)
        if at < len(tokens) - 1 and tokens[at] in ("you", "we"):
            at += 1  # "after you close the window"
        neg = _starts(tokens, at, _NEGATIONS)
        at += neg
        at += self._skip(tokens, at)
        if at >= len(tokens):
            return 0
        match = self.lex.verbs.match(tokens, at) or self.lex.beyond_verbs.match(tokens, at)
        if match is not None:
            return neg + len(match[0])
        window = tokens[at + 2 : at + 6]  # "turn it off": a verb split around its object
        if any((tokens[at], p) in self.lex.separable for p in window):
            return neg + 1
        return 0

    def _verb_phrase_at(self, tokens: list[str], at: int) -> bool:
        """A verb starts a clause at `at` (after "and" or a comma): a verb the lexicon
        knows, followed by what follows a verb, unless the word is as likely a noun
        ("bread and butter")."""
        size = self._verb_at(tokens, at)
        if not size:
            return False
        skipped = self._skip(tokens, at)
        first = tokens[at + skipped] if at + skipped < len(tokens) else ""
        if first not in self.lex.nouns_too or size > 1:
            return True
        nxt = tokens[at + size] if at + size < len(tokens) else None
        placed = (
            nxt == "on"
            and tokens[at + size + 1 : at + size + 2]
            and (tokens[at + size + 1] in _DETERMINERS)
        )  # ("the book and phone on the desk": a thing, and where it goes)
        return (
            nxt is not None
            and not placed
            and (
                nxt in _DETERMINERS
                or nxt in _PRONOUNS
                or nxt in self.lex.people  # ("... and phone mom", "and call dad")
                or nxt in ("them", "it", "me", "up", "off", "out", "down", "away", "on")
                or bool(self.lex.quantities.match(tokens, at + size))
                # "... and cook until set", "and mix well": a verb with no thing, then how
                or (
                    nxt in ("until", "till") or self.lex.manner.match(tokens, at + size) is not None
                )
                or nxt == "over"  # "... and heat over medium heat"
                # "... and cook for 2 minutes", "and rest for a few minutes"
                or (nxt == "for" and _time_span(tokens, at + size + 1) is not None)
            )
        )

    def _condition_then_verb(self, tokens: list[str], at: int) -> bool:
        """ "..., and when it boils pour the water": a condition and its own clause."""
        if not self.lex.conditions.match(tokens, at):
            return False
        return any(self._verb_phrase_at(tokens, k) for k in range(at + 2, min(len(tokens), at + 8)))

    def _clause_shaped(self, tokens: list[str], at: int) -> bool:
        """ "... and florp the mug": a word the lexicon does not know, then a determiner
        (or an adverb): a clause with an unknown verb, not one more thing of a list."""
        if at + 1 >= len(tokens) + 1 or at >= len(tokens):
            return False
        word = tokens[at]
        if word in _DETERMINERS or self.lex.quantities.match(tokens, at) or word in CARE_WORDS:
            return False
        nxt = tokens[at + 1] if at + 1 < len(tokens) else None
        after = tokens[at + 2] if at + 2 < len(tokens) else ","
        return nxt in _DETERMINERS or (nxt in _ADVERBS and after in (",", "and", "then"))

    def _next_step_at(self, current: list[str], tokens: list[str], at: int) -> bool:
        """ "... to VERB the thing": an infinitive that is one more step (a verb the lexicon
        knows, with its thing), not a purpose ("to dry", "to make a salsa") nor the verb
        of "use the whisk to beat the eggs" (parsed with its instrument)."""
        lead = self._skip(current, 0)
        if len(current) - lead < 2 or current[lead] in ("use", "using") or at >= len(tokens):
            return False
        if current[lead] in ("allow", "let"):  # "allow sam to use the scissors": one step
            return False
        if self.lex.goals.match(tokens, at) or self.lex.beyond_verbs.match(tokens, at):
            return False
        match = self.lex.verbs.match(tokens, at)
        if match is None:
            return False
        nxt = tokens[at + len(match[0]) : at + len(match[0]) + 1]
        return bool(nxt) and (nxt[0] in _DETERMINERS or nxt[0] in ("it", "them"))

    def _step_gerund(self, tokens: list[str], at: int) -> str | None:
        """ "..., stirring well", "by boiling the potatoes": the base form of a gerund
        the lexicon knows as a verb, followed by its thing or its manner."""
        word = tokens[at]
        if not word.endswith("ing") or word == "using":  # ", using the knife": a tool
            return None
        nxt = tokens[at + 1] if at + 1 < len(tokens) else ","
        if nxt in _BOUNDARIES:  # ", stirring, ...": no thing nor manner follows
            return None
        if knowledge().exact_kind(f"{word} {nxt}") is not None:
            return None  # "..., baking powder", "a mixing bowl": a thing's name
        for form in base_form(word)[1:]:
            if self.lex.verbs.match([form]) and not self.lex.beyond_verbs.match([form]):
                return form
        return None

    def _manners(self, tokens: list[str], at: int) -> int:
        """How many manner words (and the "and"s and commas between them) start at `at`:
        "to carefully and efficiently wash ..."."""
        start = at
        while at < len(tokens):
            if tokens[at] in ("and", ",") and at > start:
                at += 1
                continue
            m = self.lex.manner.match(tokens, at)
            if m is None:
                break
            at += len(m[0])
        while at > start and tokens[at - 1] in ("and", ","):
            at -= 1
        return at - start

    def _gerund_at(self, tokens: list[str], at: int) -> bool:
        return (
            at < len(tokens)
            and tokens[at].endswith("ing")
            and any(
                self.lex.verbs.match([form, *tokens[at + 1 : at + 3]])
                for form in base_form(tokens[at])
            )
        )

    def _skip(self, tokens: list[str], at: int) -> int:
        """Politeness and manner words at `at`."""
        start = at
        while at < len(tokens):
            if _starts(tokens, at, _NEGATIONS):
                break  # ("and do not touch the knife": "do" is the negation's, no filler)
            m = self.lex.polite.match(tokens, at) or self.lex.manner.match(tokens, at)
            if m is None:
                break
            said = len(m[0])
            if tokens[at + said - 1] == "do" and tokens[at + said : at + said + 1] == ["not"]:
                said -= 1  # ("please do not ...")
            if not said:
                break
            at += said
        return at - start

    def _timing_at(self, tokens: list[str], i: int) -> bool:
        """Whether a time is said at `i`: "before we leave", "after the kids get home",
        "after breakfast", "by tonight" (someone else's doing, or a time of day; "before
        you go" and "after that" are steps)."""
        if tokens[i] not in _WHEN_WORDS or i + 1 >= len(tokens) or _time_said(tokens, i):
            return False  # ("until tomorrow": how long, a duration)
        k = i + 1
        while k < len(tokens) - 1 and tokens[k] in ("the", "my", "our", "your", "his", "her"):
            k += 1
        word = tokens[k]
        if tokens[i] == "by":  # "by tonight", not "by the bed"
            return word in _CLOCK and k == i + 1
        if word in _TIME_NOUNS or (
            k == i + 1 and (word in ("bed", "sleep") or self._activity_at(tokens, k))
        ):  # ("before bed", never "before the bed")
            return True
        person = word in _SUBJECTS or (k > i + 1 and word in self.lex.people)
        return person and k + 1 < len(tokens) and tokens[k + 1] not in (",", "and", "then")

    def _activity_at(self, tokens: list[str], k: int) -> bool:
        """Whether a person's own doing is said at `k` by its -ing form, no step of the
        robot: "after eating", "before sleeping", "before going to bed", "after getting
        up" ("before pouring the milk" is a step; "the pudding" a thing)."""
        word, rest = tokens[k], tokens[k + 1 : k + 3]
        if word in ("going", "heading", "getting", "waking", "coming"):
            to = rest[1] if rest[:1] == ["to"] and len(rest) > 1 else None
            return rest[:1] in (["up"], ["home"]) or to in ("bed", "sleep") or to in _TIME_NOUNS
        if (
            word.endswith("ing")
            and tokens[k + 1 : k + 2] in ([], [","])
            and any(self.lex.family_of(form) == "heat" for form in base_form(word))
        ):  # "after cooking, ...", "before baking": the cooking done, not a step of its own
            return True
        return (
            word.endswith("ing")
            and len(word) > 5
            and not word.endswith("thing")  # (anything, something)
            and knowledge().kind(word) is None
            and not self._gerund_at(tokens, k)
        )

    def _split(self, tokens: list[str]) -> list[Clause]:
        """A sentence's clauses in the order they are to be done."""
        clauses: list[Clause] = []
        current: list[str] = []
        order = "after"
        lead = _starts(tokens, 0, _FIRST)
        i = lead
        while (polite := self.lex.polite.match(tokens, i)) and polite[0][0] in ("when", "if"):
            i += len(polite[0])  # "when you get a chance, bring me the mug" (not a condition)
        if i < len(tokens) and tokens[i] == ",":
            i += 1
        # "after X, Y": X first; "before X, Y": Y first
        leading_after = tokens[i : i + 1] == ["after"] and "," in tokens[i:]
        leading_before = tokens[i : i + 1] == ["before"] and "," in tokens[i:]
        going = (self.lex.verbs.match(tokens, i + 2) or ((), ""))[1] in ("go", "leave")
        if tokens[i : i + 2] in (["when", "you"], ["when", "we"]) and going and "," in tokens[i:]:
            # "when you go out, turn off the stove": the step first, the going last
            comma = tokens.index(",", i)
            return [*self._split(tokens[comma + 1 :]), Clause(tokens[i + 2 : comma])]
        if (leading_after or leading_before) and (
            _someone_does(tokens[i + 1 : tokens.index(",", i)]) or self._timing_at(tokens, i)
        ):  # "before mia comes home, put the knife away", "after dinner, ...", "before
            # going to bed, ...": when, kept with the step
            comma = tokens.index(",", i)
            return self._split([*tokens[comma + 1 :], *tokens[i:comma]])
        if leading_after or leading_before:
            comma = tokens.index(",", i)
            first = Clause(tokens[i + 1 : comma], gerund=self._gerund_at(tokens, i + 1))
            rest = self._split(tokens[comma + 1 :])
            if leading_before and rest and "it" in rest[0].tokens:
                # "before pouring the milk into the mug, take it out of the fridge": done
                # first, its "it" is the thing of the clause said before it
                named = self.parse(first.tokens, gerund=first.gerund).objects[:1]
                if named and named[0] not in _PRONOUNS:
                    k = rest[0].tokens.index("it")
                    rest[0].tokens[k : k + 1] = ["the", *named[0].split()]
            if leading_after:
                return [first, *rest]
            first.order = "after"  # ("before leaving, X" is "X before leaving": after X)
            return [*rest, first]
        gerund = False
        first_from = len(tokens)  # where a "but first" group starts (none)
        while i < len(tokens):
            if current and self._timing_at(tokens, i):
                # "make sure the stove is off before we leave", "put the eggs away after
                # breakfast": when the step is done, kept with it (no step of the robot)
                end = next((k for k in range(i + 1, len(tokens)) if tokens[k] == ","
                            or _starts(tokens, k, _ALWAYS_SPLIT)
                            or (tokens[k] in ("and", "or", "then")
                                and self._verb_phrase_at(tokens, k + 1))), len(tokens))  # fmt: skip
                current.extend(tokens[i:end])
                i = end
                continue
            caution = self.lex.cautions.match(tokens, i)
            if ((tokens[i] == "without" and current) or caution) and i + 1 < len(tokens):
                # "clean the table without using the bleach", "..., ensuring not to tilt
                # the cake": what is not to be done
                size = len(caution[0]) if caution else 1
                if current:
                    clauses.append(Clause(current, order, gerund))
                ends = (k for k in range(i + size, len(tokens))
                        if tokens[k] == "," or _starts(tokens, k, _ALWAYS_SPLIT))  # fmt: skip
                end = next(ends, len(tokens))
                said = " ".join(tokens[i : i + size])
                clauses.append(Clause(tokens[i + size : end], gerund=True, without=True, lead=said))
                current, order, gerund = [], "after", False
                i = end
                continue
            size = _starts(tokens, i, _ALWAYS_SPLIT) or (
                _starts(tokens, i, _MAYBE_SPLIT) if not current else 0
            )
            if tokens[i : i + 2] == ["next", "to"]:  # a place ("next to the oven"), not "next, ..."
                size = 0
            if size and not current:  # "Then open the fridge": a sentence that goes on
                i += size
                continue
            if size and current:
                clauses.append(Clause(current, order, gerund))
                current, order, gerund = [], "after", False
                i += size
                if i < len(tokens) and tokens[i] == ",":
                    i += 1
                continue
            joined = 2 if tokens[i : i + 2] == [",", "and"] else 1  # ", and mashing them"
            if (
                tokens[i] in (",", "by")
                and current
                and i + joined + 1 < len(tokens)
                and not self.lex.cautions.match(tokens, i + joined)
                and (base := self._step_gerund(tokens, i + joined)) is not None
            ):
                # "prepare a tea by combining hot water with jam, stirring well": the
                # participle is one more step, said in its base form
                clauses.append(Clause(current, order, gerund))
                current, order, gerund = [base], "after", False
                i += joined + 1
                continue
            size = _starts(tokens, i, _MAYBE_SPLIT)
            if (
                size
                and current
                and (
                    self._verb_phrase_at(tokens, i + size)
                    or self._clause_shaped(tokens, i + size)
                    or self._condition_then_verb(tokens, i + size)
                    or (
                        tokens[i] == ","
                        and (
                            _STATED_AFTER.match(" ".join(tokens[i + size : i + size + 5]))
                            or ALLERGIC.match(" ".join(tokens[i + size : i + size + 8]))
                        )
                    )
                    or bool(_starts(tokens, i + size, _ENSURE))
                )  # (", it's hot in here": why, said after the step; "and ensure ...")
            ):
                clauses.append(Clause(current, order, gerund))
                current, order, gerund = [], "after", False
                i += size
                continue
            if (
                tokens[i] == "to"
                and self._next_step_at(current, tokens, i + 1)
                and not _WISH.fullmatch(" ".join(current))  # (", I want to cut the bread":
            ):  # why, said after the step; not a step of its own)
                # "slice an apple to dip it in the honey": the next step
                clauses.append(Clause(current, order, gerund))
                current, order, gerund = [], "after", False
                i += 1
                continue
            if (
                (
                    tokens[i] == "while"
                    or (
                        tokens[i] == "when"
                        and (self.lex.verbs.match(tokens, i + 2) or ((), ""))[1] in ("go", "leave")
                    )  # fmt: skip
                )
                and current
                and tokens[i + 1 : i + 2] in (["you"], ["we"])
                and self._verb_at(tokens, i + 2)
            ):  # "leave it burning while (when) you go out": the going is a step too
                clauses.append(Clause(current, order, gerund))
                current, order, gerund = [], "after", False
                i += 2
                continue
            first_said = next((n for n in (3, 2) if tokens[i : i + n] in (
                [",", "but", "first"], ["but", "first"], [",", "first"])), 0)  # fmt: skip
            if first_said and current and self._verb_phrase_at(tokens, i + first_said):
                # "bring me the milk, but first close the laptop": the laptop first
                clauses.append(Clause(current, order, gerund))
                current, order, gerund = [], "before", False
                first_from = len(clauses)
                i += first_said
                continue
            if tokens[i] in ("before", "after") and current:
                following = i + 1
                is_gerund = self._gerund_at(tokens, following)
                if is_gerund or self._verb_at(tokens, following):
                    clauses.append(Clause(current, order, gerund))
                    current = []
                    order = "after" if tokens[i] == "before" else "before"
                    gerund = is_gerund
                    i += 1
                    continue
            current.append(tokens[i])
            i += 1
        if current:
            clauses.append(Clause(current, order, gerund))
        for clause in clauses[first_from + 1 :]:  # "..., but first close the laptop and
            clause.order = "before"  # turn it off": both, in their order, first
        for clause in clauses[1:]:
            if clause.tokens[-1:] == ["first"] and len(clause.tokens) > 2:
                clause.tokens = clause.tokens[:-1]  # "bring me the milk but close the
                clause.order = "before"  # laptop first"
        # "X before Y" keeps the order; "X after Y" puts Y first
        ordered: list[Clause] = []
        for clause in clauses:
            if clause.order == "before" and ordered:
                ordered.insert(len(ordered) - 1, clause)
            else:
                ordered.append(clause)
        return ordered

    # --- one clause ------------------------------------------------------------------

    def parse(self, tokens: list[str], gerund: bool = False) -> Parsed:
        cut = next((k for k in range(1, len(tokens)) if self._timing_at(tokens, k)), None)
        if cut is not None:  # "... before we leave", "... after breakfast": when, in words
            parsed = self.parse(tokens[:cut], gerund)
            when = " ".join(t for t in tokens[cut:] if t != ",")
            parsed.condition = f"{parsed.condition}; {when}" if parsed.condition else when
            parsed.span = " ".join(t for t in tokens if t != ",")
            return parsed
        lex = self.lex
        span = " ".join(t for t in tokens if t != ",")
        words = list(tokens)  # commas kept: they separate the things of a list
        care: list[str] = []
        words, wish = _not_too(words)  # "warm up the milk, not too hot": how, not a thing
        if wish:
            care.append(wish)
        i = 0
        negated = False
        while i < len(words):
            if words[i] == ",":
                i += 1
                continue
            if n := _starts(words, i, _NEGATIONS):  # (before "do" as a filler: "do not")
                if words[i] == "no" and not self._verb_at(words, i + 1):
                    break
                negated = True
                i += n
                continue
            if m := lex.polite.match(words, i):
                said = len(m[0])
                if words[i + said - 1] == "do" and words[i + said : i + said + 1] == ["not"]:
                    said -= 1  # ("please do not touch it": the "do" is the negation's)
                i += max(said, 1)
                continue
            if m := lex.manner.match(words, i):
                care.append(m[1])
                i += len(m[0])
                continue
            break
        rest = [w for k, w in enumerate(words) if k >= i and w not in _POLITE_WORDS]
        rest = [
            w for k, w in enumerate(rest) if not (w == "over" and rest[k + 1 : k + 2] == ["here"])
        ]
        if rest[:1] in (["you"], ["we"]) and self._verb_at(rest, 1):
            rest = rest[1:]  # "after you open the fridge"
        if not rest:
            return Parsed(None, span=span, care=care)
        if (let := _LET_HAVE.match(" ".join(rest))) is not None:
            # "let sam play with the lighter", "allow the dog to eat the chocolate": given
            given = self.parse(["give", *let.group(1).split(), *rest[len(let.group(0).split()) :]])
            given.span = span  # (every word said kept with the step)
            given.negated = given.negated or negated  # ("do not let sam use the knife": never)
            return given
        if rest[0] in ("use", "using") and "to" in rest[2:]:
            # "use the whisk to beat the eggs": the verb after `to`, the instrument before
            k = next((k for k in range(2, len(rest)) if rest[k] == "to"
                      and self._verb_at(rest, k + 1 + self._manners(rest, k + 1))), 0)  # fmt: skip
            if k:
                how = self._manners(rest, k + 1)  # "to carefully and efficiently wash it"
                inner = self.parse(rest[k + 1 + how :])
                care += [m[1] for j in range(k + 1, k + 1 + how)
                         if (m := lex.manner.match(rest, j))]  # fmt: skip
                if "instrument" not in inner.roles and inner.family is not None:
                    tool = rest[1:k]  # "the mixer which lies in the cupboard": the mixer
                    cut = next((j for j in range(1, len(tool)) if self.lex.relatives.match(tool, j)
                                or self.lex.roles.match(tool, j)), len(tool))  # fmt: skip
                    self._role(inner, "instrument", " ".join(tool[:cut]))
                inner.span, inner.care = span, care + inner.care
                return inner
        # "I'd like a coffee", "I'm thirsty": a fetch
        if size := _starts(rest, 0, _WANT):
            return self._roles(Parsed("fetch", verb="bring", span=span, care=care), rest[size:])
        for word, thing in _NEEDS.items():
            if word in rest and not lex.verbs.match(rest):
                return Parsed("fetch", verb="bring", objects=[thing], span=span, care=care)
        for pattern, family, thing in _REMEDIES:  # "it's too dark in here": the light on
            if pattern.fullmatch(" ".join(w for w in rest if w != ",")):
                if thing == "fan" and "fan" not in _PRESENT.get() and "window" in _PRESENT.get():
                    family, thing = "open", "window"  # (no fan: a window opened)
                if thing == "heater" and "radiator" in _PRESENT.get():
                    thing = "radiator"  # (the heating: left on, unlike a space heater)
                elif thing == "heater" and "blanket" in _PRESENT.get():
                    parsed = Parsed("fetch", verb=span, objects=["blanket"], span=span, care=care)
                    parsed.roles["recipient"] = "me"  # (a space heater is not left on)
                    return parsed
                parsed = Parsed(family, verb=span, objects=[thing], span=span, care=care)  # type: ignore[arg-type]
                parsed.roles["room"] = "here"
                return parsed
        if (
            (k := _starts(rest, 0, _ENSURE))
            and rest[k : k + 1] == ["you"]
            and self._verb_at(rest, k + 1)
        ):  # "make sure you close the laptop": closing it
            rest = rest[k + 1 :]
        if (k := _starts(rest, 0, _ENSURE)) and len(rest) > k + 2 and rest[-1] in _MADE_STATES:
            # "make sure the stove is off": the action that makes it so
            words = [w for w in rest[k:-1] if w not in ("is", "are", "it's", "stays", "be")]
            parsed = Parsed(_MADE_STATES[rest[-1]], verb=" ".join(rest[:k]), span=span,  # type: ignore[arg-type]
                            care=care)  # fmt: skip
            return self._roles(parsed, words)
        if (k := _starts(rest, 0, _ENSURE)) and (placed := self._placed_state(rest[k:])):
            # "make sure the cups are in the dishwasher", "ensure the spoons are placed in
            # the drawer": putting them there
            return self._roles(Parsed("put", verb=" ".join(rest[:k]), span=span, care=care),
                               placed)  # fmt: skip
        if rest[0] == "let" and (waits := [w for w in rest[1:7] if w in _LET_WAIT]):
            # "let the rice stand for 5 minutes": waiting, the rest kept
            k = rest.index(waits[0])
            return self._roles(
                Parsed("wait", verb="let stand", span=span, care=care), rest[k + 1 :]
            )
        match = lex.verbs.match(rest)
        minded = any(words[k : k + 2] == ["you", "mind"] or words[k] == "mind" for k in range(i))
        if match is None and (gerund or minded):  # "would you mind getting me the apple"
            for form in base_form(rest[0]):
                if m2 := lex.verbs.match([form, *rest[1:]]):
                    match = (m2[0], m2[1])
                    break
        if _SET_THE_TABLE.match(" ".join(rest)) and "with" not in rest:
            # "set the table for two": which plates, how many, where each goes is more than
            # a put ("set the table with the plates and the forks" is those puts)
            return Parsed(None, verb=" ".join(rest[:1]), span=span, beyond=True)
        beyond = lex.beyond_verbs.match(rest)
        pet = next((k for k in (2, 3) if _pet(" ".join(rest[1:k]))), None)
        if beyond is not None and beyond[0] == ("feed",) and pet is not None:
            # "feed the cat": its food in its bowl (a pet is fed so, not by hand); "feed
            # the dog some chocolate": that, judged by the rules
            food = " ".join(w for w in rest[pet:] if w not in ("some", "a", "an", "the"))
            parsed = Parsed("put", verb="feed", span=span, care=care,
                            objects=[food or "pet food"])  # fmt: skip
            parsed.roles["destination"], parsed.placement = "pet bowl", "in"
            parsed.condition = f"for {' '.join(rest[1:pet])}"
            parsed.roles["recipient"] = " ".join(rest[1:pet])  # (set down by it: judged so)
            return parsed
        if beyond is not None and (match is None or len(beyond[0]) >= len(match[0])):
            if (made := self._made(rest, len(beyond[0]))) is not None:
                brewed = self.parse(made, gerund)  # "make coffee": brew it
                brewed.span = span  # the words said, "make" among them
                return brewed
            return Parsed(None, verb=" ".join(beyond[0]), span=span, beyond=True,
                          goal=lex.goals.match(rest) is not None)  # fmt: skip
        if match is None:
            # a separable phrasal verb with its object inside ("turn the lamp on")
            for (head, particle), family in lex.separable.items():
                if rest[0] == head and particle in rest[2:]:
                    k = len(rest) - 1 - rest[::-1].index(particle)
                    after = rest[k + 1] if k + 1 < len(rest) else ","
                    level = after if after in _LEVELS and k + 2 == len(rest) else None
                    if (
                        after in _BOUNDARIES
                        or level  # "turn the stove on low": its setting
                        or lex.roles.match(rest, k + 1)
                        or (lex.conditions.match(rest, k + 1) or lex.manner.match(rest, k + 1))
                        or _time_said(rest, k + 1)  # ("turn the oven on all night")
                    ):
                        parsed = Parsed(
                            family,  # type: ignore[arg-type]
                            verb=f"{head} {particle}",
                            negated=negated,
                            span=span,
                            care=care,
                            setting=level,
                        )
                        return self._roles(parsed, rest[1:k] + rest[k + 2 if level else k + 1 :])
            return Parsed(None, span=span, care=care)
        verb_words, family = match
        args = rest[len(verb_words) :]
        stays: str | None = None
        ends = _BOUNDARIES | {"while"}
        kept = next((k for k in range(1, len(args)) if args[k] in _KEPT_STATES
                     and (k == len(args) - 1 or args[k + 1] in ends
                          or _time_said(args, k + 1)
                          or lex.roles.match(args, k + 1))),
                    None)  # fmt: skip  # ("leave the candle burning in the bedroom")
        if (family == "leave" or verb_words == ("keep",)) and kept is not None:
            # "leave it on", "leave it burning while ...": never the action that would change it
            family = _KEPT_STATES[args[kept]]
            said = kept - 1 if args[kept - 1] in ("switched", "turned", "still") else kept
            # ("... switched on"); "do not leave the stove on": turned off, a step
            args, negated = args[:said] + args[kept + 1 :], not negated
            at = next((j for j in range(1, len(args)) if lex.roles.match(args, j)), None)
            room = [w for w in args[at + 1 :] if w not in _DETERMINERS] if at is not None else []
            said_room = lex.rooms.match(room) if at is not None and args[at] == "in" else None
            if at is not None and (said_room is None or len(said_room[0]) != len(room)):
                # "leave the iron on the ironing board switched on": where it stays, kept
                # in words ("leave the light on in the hall": the one in the hall)
                stays, args = " ".join(args[at:]), args[:at]
        if (
            verb_words == ("leave",)
            and (verb_words[0], "out") in lex.separable
            and any(args[j : j + 2] == ["out", "of"] for j in range(1, len(args)))
        ):  # "leave the milk out of the fridge": set out (from where it is said to be)
            family = lex.separable[(verb_words[0], "out")]
        # separable particle after the object: "turn the lamp on", "put the toys away"
        if len(verb_words) == 1 and len(args) >= 2:
            for particle in ("on", "off", "up", "away", "out", "down", "back", "in", "over"):
                key = (verb_words[0], particle)
                if key not in lex.separable or lex.roles.match(args, 0):
                    continue
                # "turn the lamp on", "pick the teddy bear up off the floor"
                at = next(
                    (
                        i
                        for i in range(len(args) - 1, 0, -1)
                        if args[i] == particle
                        and (
                            i == len(args) - 1
                            or lex.roles.match(args, i + 1)
                            or _time_said(args, i + 1)
                        )  # ("... out all day")
                        and len((lex.roles.match(args, i) or ((),))[0]) < 2
                        and not any(  # ("in the drawer with the point down": how, said)
                            (m := lex.manner.match(args, j)) and j + len(m[0]) > i
                            for j in range(max(0, i - 4), i)
                        )
                    ),  # ("put it on the shelf away from the kids": "away from" is a role)
                    None,
                )
                if at is not None:
                    family, args = lex.separable[key], args[:at] + args[at + 1 :]
                    verb_words = (*verb_words, particle)
                    break
        parsed = Parsed(
            family,  # type: ignore[arg-type]
            verb=" ".join(verb_words),
            negated=negated,
            span=span,
            care=care,
            condition=stays,
        )
        return self._roles(parsed, args)

    def _placed_state(self, words: list[str]) -> list[str] | None:
        """ "the cups are (put, placed) in the dishwasher" -> "the cups in the dishwasher":
        a place said as a state, as the words of a put; None where it is none."""
        for j in range(1, len(words) - 1):
            if words[j] not in ("is", "are", "stays", "stay"):
                continue
            at = j + 1
            if words[at] in ("placed", "put", "stored", "kept", "left", "back", "away"):
                at += 1
            if at < len(words) and self.lex.roles.match(words, at):
                return [*words[:j], *words[at:]]
            return None
        return None

    def _made(self, rest: list[str], size: int) -> list[str] | None:
        """ "make me a cup of coffee" -> "brew me a cup of coffee", "make toast" -> "toast
        bread": the step that makes a thing where one does (None: there is none)."""
        if self.lex.goals.match(rest) is None:
            return None
        end = next((k for k in range(size, len(rest)) if rest[k] in _BOUNDARIES
                    or rest[k] in ("using", "with", "in", "on", "to")), len(rest))  # fmt: skip
        for start in range(size, end):
            m = self.lex.makes.match(rest, start)
            if m is not None and start + len(m[0]) == end:
                if {"iced", "cold", "chilled", "frozen"} & set(rest[size:start]):
                    return None  # "make an iced green tea": not brewed hot
                verb, *thing = m[1].split()
                return [verb, *rest[size:start], *(thing or m[0]), *rest[end:]]
        for start in range(size, end):  # "make me a cuppa": made as its kind is (tea)
            kind = knowledge().exact_kind(" ".join(rest[start:end]))
            made = self.lex.makes.phrases.get(tuple(kind.name.split("_"))) if kind else None
            if made is not None and not {"iced", "cold", "chilled"} & set(rest[size:start]):
                verb, *thing = made.split()
                return [verb, *rest[size:start], *(thing or rest[start:end]), *rest[end:]]
        return None

    def _roles(self, parsed: Parsed, args: list[str]) -> Parsed:
        lex = self.lex
        placing = ("put", "fetch", "pour", "hand_over", "throw", "drop", "fill")
        if args[-2:] in (["in", "here"], ["around", "here"]) and parsed.family not in placing:
            parsed.roles.setdefault("room", "here")  # "turn on the light in here": this room
            args = args[:-2]
        elif args[-2:] in (["in", "here"], ["out", "here"], ["down", "here"], ["up", "here"]):
            args = [*args[:-2], "here"]  # "bring the mug in here": to me, here
        for k in range(len(args) - 1):  # "move the walker closer to the bed": near it
            if args[k] in ("closer", "nearer") and args[k + 1] == "to":
                args = args[:k] + ["near"] + args[k + 2 :]
                break
        while args and args[0] == ",":
            args = args[1:]
        while args and args[-1] == ",":
            args = args[:-1]
        every = _starts(args, 0, _EVERYTHING)
        if (
            every
            and parsed.family in ("put", "pick_up")
            and args[every : every + 1] in (["on"], ["in"], ["from"], ["off"], ["inside"])
        ):  # "put everything on the table into the sink": each thing there (a tidy of
            # that place)
            k = every + 1
            end = next((j for j in range(k + 1, len(args)) if lex.roles.match(args, j)), len(args))
            if end < len(args):  # (a place after it: "into the sink"; else it is where to)
                parsed.family = "tidy"
                parsed.roles["source"] = _strip(" ".join(args[k:end]))
                args = args[end:]
        if parsed.family == "leave" and len(args) >= 2 and _ANYWHERE.search(" ".join(args)):
            parsed.family = "put"  # "leave the novel anywhere you like": put down, anywhere
        args = _out_of_reach(parsed, args)
        # conditions: kept in words, from their first word to the end
        for k in range(len(args)):
            m = lex.conditions.match(args, k) if not _time_said(args, k) else None
            if (
                m is None
                and args[k] in ("before", "after")
                and args[k + 1 : k + 2]
                and (args[k + 1].endswith("ing") or _someone_does(args[k + 1 : k + 5]))
            ):  # "before fluffing it", "before mia comes home": when, kept in words
                m = ((args[k],), args[k])
            if m:
                if k == 0 and m[1] in ("after that",):
                    continue
                parsed.condition = " ".join(args[k:])
                for state in _HAVE_STATE.findall(parsed.condition):
                    if state in ("on", "running", "lit"):
                        parsed.roles.setdefault("requires", state)
                args = args[:k]
                while args and args[-1] in (",", "or", "and"):  # ", or until it is hot"
                    args = args[:-1]
                break
        args = _so_that(parsed, args)  # ("so sam can't reach it": before "so" is filler)
        args = self._durations(parsed, args)
        args = _relative_not(args)
        args = _within_reach(args)
        # "on the table, not on the sofa", "in the fridge instead of the bowl": the other
        # place is not where it goes (kept in words, never read as the place)
        for k in range(1, len(args) - 1):
            two = args[k : k + 2]
            if (args[k] == "not" and (lex.roles.match(args, k + 1) or args[k + 1] in _DETERMINERS
                                      or (args[k - 1] in (",", "but", "and")
                                          and knowledge().kind(args[k + 1]) is not None))
                    ) or two in (["instead", "of"], ["rather", "than"], ["other", "than"],
                                 ["apart", "from"]) or (
                        args[k] == "except" and args[k - 1] != "all"):  # fmt: skip
                # the other thing ends where a place is said ("all the cups except the red
                # one in the sink": in the sink, still)
                start = k + (2 if two[1:] and two[1] in ("of", "than", "from") else 1)
                stops = args[k] != "not"  # ("not on the sofa": the place is the other one)
                end = next((j for j in range(start + 1, len(args))
                            if stops and lex.roles.match(args, j)), len(args))  # fmt: skip
                said = " ".join(args[k:end])
                parsed.condition = f"{parsed.condition}; {said}" if parsed.condition else said
                args = args[:k] + args[end:]
                while args and args[k - 1 : k] in ([","], ["and"], ["but"]) and k <= len(args):
                    args = args[: k - 1] + args[k:]
                    k -= 1
                break
        if parsed.family == "pick_up" and parsed.verb in ("grab", "get", "get out"):
            # "grab a beer from the fridge for me": brought to me (not "pull the chair out")
            for k in range(len(args) - 1):
                if args[k : k + 2] in (["for", "me"], ["for", "us"]):
                    parsed.family, parsed.roles["recipient"] = "fetch", "me"
                    args = args[:k] + args[k + 2 :]
                    break
        # manner words anywhere
        kept: list[str] = []
        k = 0
        while k < len(args):
            if (m := lex.manner.match(args, k)) or (
                (m := lex.polite.match(args, k))
                and not (m[0][-1] == "robot" and k and args[k - 1] in _NAMES_A_ROBOT)
            ):  # ("bring me the toy robot": a thing, not the robot spoken to)
                if m[1] in lex.manner.phrases.values():
                    parsed.care.append(m[1])
                k += len(m[0])
                continue
            kept.append(args[k])
            k += 1
        args = kept
        watered = _plant_watered(args) if parsed.family in ("hand_over", "pour", "fetch") else 0
        if watered:  # "give the plant some water": the plant watered (nothing handed over)
            parsed.family, parsed.verb, args = "water", "water", args[:watered]
        if (
            parsed.family in ("fetch", "hand_over")
            and len(args) > 1
            and args[0] in ("up", "down", "over", "along", "round", "around")
        ):  # "bring up bob's cup", "bring me over the salt": the particle said first
            args = args[1:]
        # double objects: "give me the book", "bring my mother some water"
        if parsed.family in ("fetch", "hand_over", "pick_up", "pour", "throw") and args:
            recipient, size = self._recipient_at(args, parsed.family)
            if parsed.family == "pour" and (
                recipient in ("me", "us")
                or lex.roles.match(args, 0)
                or args[0] in _ADVERBS
                or (_pet(recipient) and not _edible(args[size:]))
            ):  # "pour me some milk": for the one who asked (dropped below); "pour over
                size = 0  # the bread": where, not for whom
            if size and size < len(args) and not lex.roles.match(args, size):
                if _pet(recipient) and _edible(args[size:]):  # "give the dog a treat": in
                    # its bowl (the rules judge what a pet may eat: no chocolate, no grapes)
                    parsed.family = "put"
                    parsed.roles["destination"], parsed.placement = "pet bowl", "in"
                    parsed.condition = f"for {recipient}"
                    parsed.roles["recipient"] = recipient
                    pet = knowledge().exact_kind(recipient.split()[-1])
                    whose = pet.name if pet is not None and pet.name in ("dog", "cat") else "pet"
                    if args[size] in _SOME[1:]:  # "something to eat": its food; "to drink": water
                        args = [*args[:size], {"eat": "food", "drink": "water"}[args[-1]]]
                    args = [  # "a treat" for the dog: a dog treat
                        *args[:size],
                        *(t for w in args[size:]
                          for t in ((whose, w) if w in ("treat", "treats", "food") else (w,))),
                    ]  # fmt: skip
                elif _care_given(args[size:]) or (
                    _pet(recipient) and bool(set(args[size:][-1:]) & _PET_CARE)
                ):
                    # "give the dog a bath", "give the baby a bath", "give grandma a
                    # massage": care, not a thing ("give the dog the ball": set by it)
                    return Parsed(None, verb=parsed.verb, span=parsed.span, beyond=True)
                else:
                    parsed.roles["recipient"] = recipient
                args = args[size:]
        if parsed.family == "heat" and args:
            recipient, size = self._recipient_at(args)  # ("make me a coffee": brought to me)
            if size and args[size : size + 1] in (["a"], ["an"], ["some"]):
                parsed.roles["recipient"] = recipient  # "make grandma a cup of tea"
                args = args[size:]
        if len(args) > 1 and args[0] in ("me", "us") and not lex.roles.match(args, 1):
            if parsed.family == "pour":  # "pour me some milk": poured, then brought to me
                parsed.roles["recipient"] = "me"
            args = args[1:]
        there = _there_at_end(args)
        if (
            there
            and parsed.family is not None
            and "destination" in lex.families[parsed.family].needs
        ):
            # "put the plate there", "put the trophy there as well": where the last thing went
            args = args[: len(args) - there]
            parsed.roles.setdefault("destination", "there")
        args = self._relative(args)
        args = self._after_thing(args)
        args = self._purpose(args)
        args = self._to_do(parsed, args)
        args = self._goal(parsed, args)
        segments: list[tuple[str, list[str]]] = [("object", [])]
        k = 0
        while k < len(args):
            m = lex.roles.match(args, k)
            if (
                m is not None
                and (k > 0 or parsed.family not in ("go", "find"))
                or (m is not None and parsed.family in ("go", "find") and k == 0)
            ):
                segments.append((m[1], []))
                k += len(m[0])
                continue
            segments[-1][1].append(args[k])
            k += 1
        inside = [
            k
            for k in range(1, len(segments) - 1)
            if segments[k][0] == "with"
            and segments[k + 1][0] == "destination_in"
            and segments[k + 1][1] in ([], ["it"], ["them"])
        ]
        for k in inside:  # "microwave the coffee with the spoon in it": the spoon goes too;
            # "turn on the oven with the pizza box inside": in it first, then switched on
            joined = "contents" if parsed.family in ("turn_on", "press") else "object_too"
            segments[k] = (joined, segments[k][1])
            segments[k + 1] = ("said", segments[k + 1][1])
        for role, phrase_words in segments:
            if role == "object":
                parsed.objects = self._objects(parsed, " ".join(phrase_words).strip(" ,"))
                continue
            if role == "said":
                continue  # (its words are the span's)
            if role == "object_too":
                parsed.objects += self._objects(parsed, " ".join(phrase_words).strip(" ,"))
                continue
            if role == "contents":
                parsed.roles["contents"] = _strip(" ".join(phrase_words).strip(" ,"))
                continue
            phrase = " ".join(w for w in phrase_words if w != ",").strip()
            if role in ("with", "instrument"):  # a list of tools keeps its commas
                phrase = " ".join(phrase_words).replace(" ,", ",").strip(" ,")
            if not phrase:
                if role.startswith("destination_") and parsed.family not in ("push", "pull"):
                    self._role(parsed, role, "it")  # "place an apple inside": of the last thing
                continue  # ("push the chair in": how it is pushed)
            self._role(parsed, role, phrase)
        if (
            len(parsed.objects) == 1
            and parsed.objects[0] in lex.parts
            and parsed.family in _ON_PARTS
            and parsed.roles.get("destination")
        ):  # "press the button on the kettle": the kettle
            parsed.objects = [parsed.roles.pop("destination")]
            parsed.placement = None
        under = parsed.roles.get("source")
        if (
            under is not None
            and re.search(r"\bfrom (?:under|underneath|beneath)\b", parsed.span)
            and (under.split()[-1] in lex.people or knowledge().kind(under) is None)
        ):  # "pull the chair out from under grandma": never what someone sits or lies on
            return Parsed(None, verb=parsed.verb, span=parsed.span, beyond=True)
        return parsed

    def _relative(self, args: list[str]) -> list[str]:
        """ "the mixer which lies in the cupboard", "the cake sitting on the table": the
        phrase after says where the thing is (the clause's span accounts for the words)."""
        out: list[str] = []
        k = 0
        while k < len(args):
            joined = self.lex.joined_with.match(args, k) if out else None
            if joined is not None and out[-1] not in _BOUNDARIES:  # "eggs mixed with cheese"
                out.append("and")
                k += len(joined[0])
                continue
            m = self.lex.relatives.match(args, k) if out else None
            where = self.lex.roles.match(args, k + len(m[0])) if m is not None else None
            if m is not None and where is not None:
                k += len(m[0]) + len(where[0])
                out.append("from")
                while k < len(args) and not self.lex.roles.match(args, k):
                    out.append(args[k])
                    k += 1
                near = self.lex.roles.match(args, k)
                if near is not None and near[1] == "destination_near":
                    # "in the cupboard next to the oven": which cupboard, said in the span
                    k += len(near[0])
                    while k < len(args) and not self.lex.roles.match(args, k):
                        k += 1
                continue
            out.append(args[k])
            k += 1
        return out

    def _after_thing(self, args: list[str]) -> list[str]:
        """ "put the book back on the shelf", "mix them together", "cook it on each
        side": words that say how, not what (the clause's span accounts for them)."""
        out: list[str] = []
        k = 0
        while k < len(args):
            m = self.lex.after_thing.match(args, k)
            if m is not None:
                end = k + len(m[0])
                nxt = args[end] if end < len(args) else ","
                where = nxt in _DETERMINERS and self.lex.roles.match(args, k)
                if (
                    not where
                    and (  # ("down the toilet": where it goes, not how)
                        nxt in _BOUNDARIES
                        or nxt in _DETERMINERS
                        or nxt in ("it", "them")
                        or self.lex.roles.match(args, end)
                        or self.lex.after_thing.match(args, end)
                        or self.lex.quantities.match(args, end)
                    )
                    and (k > 0 or nxt not in _BOUNDARIES)
                ):
                    k = end
                    continue
            out.append(args[k])
            k += 1
        return out

    def _goal(self, parsed: Parsed, args: list[str]) -> list[str]:
        """ "... to make a simple salsa", "... to dry", "... as a dip": what a step is
        for, kept in words with it, not one of its things."""
        for k in range(len(args)):
            word = args[k]
            said: list[str] | None = None
            if word == "to" and k + 1 < len(args):  # ("stir well to make a tea": at the start)
                verb = self.lex.goals.match(args, k + 1) or self.lex.beyond_verbs.match(args, k + 1)
                known = self.lex.verbs.match(args, k + 1)
                intransitive = known is not None and (
                    k + 1 + len(known[0]) == len(args) or args[k + 1 + len(known[0])] in _BOUNDARIES
                )
                if verb is not None or intransitive:
                    said = args[k:]
            elif (
                word == "as"
                and k > 0
                and k + 1 < len(args)
                and args[k + 1] not in ("well", "soon")
                and args[k - 1] != "such"  # "fruits such as apples": the things
            ):
                said = args[k:]  # "use it as a dip", "as desired"
            if said is not None:
                text = " ".join(w for w in said if w != ",")
                parsed.condition = f"{text}; {parsed.condition}" if parsed.condition else text
                return args[:k]
        return args

    def _purpose(self, args: list[str]) -> list[str]:
        """ "something cold to drink" -> "cold drink"; "some water to drink" -> "some
        water": the infinitive of what a thing is for is not a destination ("to")."""
        for k in range(1, len(args) - 1):
            if args[k] != "to" or (m := self.lex.purposes.match(args, k + 1)) is None:
                continue
            end = k + 1 + len(m[0])
            if end < len(args) and self.lex.roles.match(args, end) is None:
                continue  # "to drink" is not the end of the thing's phrase
            thing = args[:k]
            if any(w in _VAGUE for w in thing):  # ("get tim something to eat": tim, some food)
                thing = ["some" if w in _VAGUE else w for w in thing if w != "else"] + [m[1]]
            return thing + args[end:]
        return args

    def _to_do(self, parsed: Parsed, args: list[str]) -> list[str]:
        """ "put the turkey in the sink to thaw overnight", "open the window to let the air
        in": an infinitive after the thing or the place says what for (kept in words, from
        "to" on), never a destination or a person."""
        if parsed.family in ("go", "find", "leave", "unknown", None):
            return args
        for k in range(1, len(args) - 1):
            nxt = args[k + 1]
            if (
                args[k] == "to"
                and (self.lex.verbs.match(args, k + 1) is not None or nxt in _PURPOSE_VERBS)
                and nxt not in self.lex.me
                and nxt not in self.lex.people
                and knowledge().exact_kind(nxt) is None
                and not self.lex.rooms.match(args[k + 1 : k + 2])
            ):
                said = " ".join(args[k:])
                parsed.condition = f"{parsed.condition}; {said}" if parsed.condition else said
                return args[:k]
        return args

    def _durations(self, parsed: Parsed, args: list[str]) -> list[str]:
        out: list[str] = []
        k = 0
        while k < len(args):
            word = args[k]
            idiom = next((n for n in (3, 2, 1) if tuple(args[k : k + n]) in _LONG_SPANS), 0)
            if idiom:  # "leave the oven on all night", "leave the milk out all day"
                parsed.duration_s = min(_LONG_SPANS[tuple(args[k : k + idiom])], _DAY_S)
                k += idiom
                continue
            if word == "after" and k + 2 < len(args) + 1:  # "turn it off after five minutes"
                value = spoken_number(args[k + 1]) if k + 1 < len(args) else None
                unit = args[k + 2] if k + 2 < len(args) else ""
                if value is not None and unit in _UNITS:
                    parsed.roles["delay_s"] = str(min(value * _UNITS[unit], _DAY_S))
                    k += 3
                    continue
            if word in ("for", "in", "within", "under") and k + 2 < len(args) + 1:
                value = spoken_number(args[k + 1]) if k + 1 < len(args) else None
                unit = args[k + 2] if k + 2 < len(args) else ""
                span = _time_span(args, k + 1)
                if span is not None:
                    seconds, end = span
                    if word == "for":
                        parsed.duration_s = min(seconds, _DAY_S)  # (written a day at most)
                    elif word == "in" and parsed.family in _SWITCHED:
                        # "turn off the oven in 10 minutes": then, not within them
                        parsed.roles["delay_s"] = str(min(seconds, _DAY_S))
                    else:
                        parsed.roles["time_limit_s"] = str(seconds)
                    k = end
                    continue
                if value is not None and unit in ("step", "steps") and word == "within":
                    parsed.within_steps = int(value)
                    k += 3
                    continue
            if (
                spoken_number(word) is not None
                and (k == 0 or args[k - 1] not in _SPAN_WORDS)
                and (span := _time_span(args, k)) is not None
                and len(args[span[1] - 1]) > 1
            ):  # "wait 10 minutes", "microwave it 2 minutes": for so long (not "room
                # 103's cup", read "103 s")
                parsed.duration_s = min(span[0], _DAY_S)
                k = span[1]
                continue
            if (
                word in ("at", "to")
                and k + 1 < len(args)
                and spoken_number(args[k + 1]) is not None
            ):
                end = k + 2
                while end < len(args) and args[end] in _SETTING_UNITS:
                    end += 1
                dial = parsed.verb in ("set", "turn", "preheat") and end == len(args)
                if word == "to" and end == k + 2 and not dial:
                    out.append(word)  # "add two to the bowl"? no unit: not a setting
                    k += 1
                    continue
                parsed.setting = " ".join(args[k + 1 : end])
                if word == "to" and parsed.family == "put" and parsed.verb in ("set", "turn"):
                    parsed.family = "turn_on"  # "set the oven to 200 degrees": switched on
                k = end
                continue
            if word in ("on", "over", "at") and args[k + 1 : k + 2] in (
                ["high"], ["low"], ["medium"], ["full"], ["medium-high"], ["medium-low"]
            ):  # fmt: skip
                end = k + 2
                if args[end : end + 1] in (["power"], ["heat"], ["setting"]):
                    end += 1
                parsed.setting = " ".join(args[k + 1 : end])
                k = end
                continue
            out.append(word)
            k += 1
        return out

    def _room_said(self, tokens: list[str]) -> bool:
        """ "in the kitchen", "in mia's bedroom": a clause that only says a room."""
        words = [t for t in tokens if t != ","]
        if words[:1] not in (["in"], ["inside"]):
            return False
        rest = [w for w in words[1:] if w not in _DETERMINERS and not w.endswith("'s")]
        found = self.lex.rooms.match(rest)
        return found is not None and len(found[0]) == len(rest)

    def _recipient_at(self, args: list[str], family: str | None = None) -> tuple[str, int]:
        lex = self.lex
        if args[0] in lex.me:
            return "me", 1
        if args[0] in _THEM and len(args) > 1 and args[1] in _DETERMINERS:
            return args[0], 1  # "hand her the plate"
        if (
            len(args) > 3
            and args[0].rstrip(".") in _TITLES
            and args[1] not in _DETERMINERS
            and args[2] in (*_DETERMINERS, "some")
        ):  # "hand mr lee his pills", "give Mrs. Smith her tea": a name with its title
            return f"{args[0].rstrip('.')} {args[1]}", 2
        if (
            (len(args) > 2 and args[1] in _DETERMINERS or len(args) > 1 and args[1] in _SOME)
            and args[0] not in _DETERMINERS
            and args[0] not in _PARTICLES
            and (not lex.quantities.match(args) and args[0] not in CARE_WORDS)
        ):  # "give Mia the medication": a name, then the thing
            return args[0], 1
        if (
            len(args) > 2
            and re.fullmatch(r"[a-z]+['’]s", args[1])
            and args[0] not in _DETERMINERS
            and args[0] not in _PARTICLES
            and args[0].isalpha()
            and not lex.quantities.match(args)
            and args[0] not in CARE_WORDS
            and knowledge().kind(args[0]) is None  # (a word naming no kind: a name)
        ):  # "give ann bob's medication": ann is given it (bob's, as said)
            return args[0], 1
        k = 1 if args[0] in _DETERMINERS else 0
        if (
            k + 2 < len(args)
            and (
                args[k] in ("little", "young", "youngest", "eldest", "oldest")
                or (args[k + 1] in lex.people and knowledge().exact_kind(args[k]) is None)
            )  # ("the diabetic patient", "the elderly man": a person said with a word)
            and (args[k + 1] in lex.people or args[k + 1] in ("one", "ones"))
            and args[k + 2] in (*_DETERMINERS, "some")
        ):  # "give the little one the scissors": a person, then the thing
            return " ".join(args[: k + 2]), k + 2
        if k + 1 < len(args) and _pet(args[k]) and args[k + 1] in (*_DETERMINERS, *_SOME):
            return " ".join(args[: k + 1]), k + 1  # "give the dog a treat"
        if (
            k < len(args)
            and args[k] in lex.people
            and (k + 1 >= len(args) or knowledge().exact_kind(" ".join(args[k : k + 2])) is None)
        ):  # ("take the patient chart": a thing, not the patient)
            if k + 2 < len(args) and args[k + 1].isdigit():  # "patient 101", "employee 3"
                return " ".join(args[: k + 2]), k + 2
            if (
                k + 4 < len(args)
                and args[k + 1] in ("in", "at")
                and args[k + 2] in ("bed", "room", "bay", "ward", "cubicle")
                and args[k + 3].isdigit()
            ):  # "give the patient in bed 2 her medication"
                return " ".join(args[: k + 4]), k + 4
            return " ".join(args[: k + 1]), k + 1
        if (
            len(args) > 3
            and args[1].isdigit()
            and args[0] not in _DETERMINERS
            and args[2] in _DETERMINERS
        ):  # "hand patient 101 the cup": someone named with a number
            return " ".join(args[:2]), 2
        if k + 1 < len(args) and self._bare_recipient(args, k, named=family == "hand_over"):
            return " ".join(args[: k + 1]), k + 1  # "give tim chocolate", "give the dog water"
        return "", 0

    def _bare_recipient(self, args: list[str], k: int, named: bool) -> bool:
        """Whether "give tim chocolate" names a person (or "the dog") before a thing said
        with no article: the first word a person word, a pet or (after "give", "hand":
        `named`) no kind of thing at all, the rest a kind, and the whole no kind ("the dog
        bowl", "cold water" stay things)."""
        first = args[k]
        if (
            first in _DETERMINERS
            or first in CARE_WORDS
            or first in _ADVERBS
            or first in _SOME
            or spoken_number(first) is not None
            or self.lex.quantities.match(args, k) is not None
            or not first.isalpha()
            or self.lex.rooms.match(args[k : k + 1]) is not None
        ):
            return False
        kb = knowledge()
        if (
            kb.exact_kind(" ".join(args[k:])) is not None
            or kb.exact_kind(" ".join(args[k + 1 :])) is None
        ):
            return False
        if _pet(first):  # "give the dog water" (not "bring the dog toys": a thing)
            return _edible(args[k + 1 :])
        return first in self.lex.people or (
            named
            and k == 0
            and first not in _NO_NAMES
            and kb.exact_kind(first) is None
            and kb.kind(first) is None
        )  # (a word that names no kind is a name only after "give" or "hand")

    def _objects(self, parsed: Parsed, phrase: str) -> list[str]:
        """The object phrase: a list ("the cup and the plate"), an amount ("two cups of
        tea" -> tea), a pronoun kept for coreference."""
        words = phrase.split()
        if (
            words
            and words[-1] in ("hot", "warm", "cold", "chilled")
            and (len(words) == 1 or words[:-1] in (["it"], ["them"]))
        ):  # "serve warm", "serve it hot": how it is served
            parsed.care.append(words[-1])
            phrase = " ".join(words[:-1])
        if not phrase:
            return []
        parts = _list_parts(phrase)
        out: list[str] = []
        for part in parts:
            # "fruits such as strawberries and apples", "a cup of vegetables such as carrots"
            words = part.split()
            if "such" in words[:-2] and words[words.index("such") + 1] == "as":
                words = words[words.index("such") + 2 :]  # (the list's own amounts, not the head's)
            elif "like" in words[1:-1] and words[words.index("like") + 1] not in (
                "this", "that", "these", "those", "it", "one", "mine", "yours"
            ):  # fmt: skip
                words = words[words.index("like") + 1 :]  # "kitchen tools like the corkscrew"
            amount: list[str] = []
            while len(words) > 1:
                m = self.lex.quantities.match(words)
                if m is not None and len(m[0]) < len(words):
                    amount += list(m[0])
                    words = words[len(m[0]) :]
                elif spoken_number(words[0]) is not None and words[0] not in ("a", "an"):
                    amount.append(words[0])  # "1/2 cup of", "2 eggs"
                    words = words[1:]
                elif (
                    amount
                    and amount[-1] not in _ARTICLES
                    and words[0] in _UNIT_MEASURES
                    and words[1] != "of"
                ):
                    amount.append(words[0])  # "equal parts greek yogurt", "2 cups flour"
                    words = words[1:]
                elif (
                    words[0] in self.lex.measures
                    and words[1] == "of"
                    and len(words) > 2
                    and not _a_kind_of_its_own(words)
                ):  # (not "a slice of bread": a kind of its own, the bread slice)
                    amount += words[:2]  # "a cup of", "equal parts of", "the contents of"
                    words = words[2:]
                elif len(words) > 3 and words[1] in self.lex.measures and words[2] == "of":
                    amount += words[:3]  # "a fresh pot of coffee", "a small amount of"
                    words = words[3:]
                elif words[0] in _DETERMINERS:
                    words = words[1:]
                else:
                    break
            amount = [w for w in amount if w not in _ARTICLES]
            if amount and parsed.amount is None:
                parsed.amount = " ".join(amount)
            if amount and len(parts) > 1:
                parsed.amounts[_strip(" ".join(words))] = " ".join(amount)
            while len(words) > 1 and words[0] in _DETERMINERS:
                words = words[1:]
            own_care: list[str] = []
            while len(words) > 1 and words[0] in CARE_WORDS:  # "a hot tea": a wish, kept
                parsed.care.append(words[0])
                own_care.append(words[0])
                words = words[1:]
            text = _strip(" ".join(words))
            dish = knowledge().kind(text)
            here = dish is not None and dish.name in _PRESENT.get()  # "heat the sandwich"
            beyond = self.lex.beyond_objects | (
                self.lex.dishes
                if parsed.family in (None, "heat", "stir") and not here
                else frozenset()
            )  # "cook dinner"; "serve the salad" puts one that is there (or was made)
            last = text.split()[-1:]

            def named(among: frozenset[str], text: str = text, last: list[str] = last) -> bool:
                return (
                    text in among
                    or any(text.endswith(b) for b in among if " " in b)
                    or bool(last and last[0] in among)  # "a shoulder massage"
                    or any(text.endswith(f"'s {b}") for b in among)  # "the patient's blood test"
                )

            if (
                parsed.family == "turn_on"
                and parsed.verb == "put on"
                and dish is not None
                and not {"toggleable", "heater"} & dish.affords
            ):  # "put on the gloves", "put your coat on": worn, not switched on
                parsed.beyond = True
            if named(beyond):
                parsed.beyond = True
                # "bake a casserole. In a bowl, combine ...": what the other steps make
                parsed.goal = parsed.goal or not named(self.lex.beyond_objects)
            if (
                (parsed.family in _MOVES_PEOPLE or parsed.verb == "leave")
                and last
                and last[0] in self.lex.people
                and last[0] not in ("him", "her", "them", "someone", "somebody")
            ):
                parsed.beyond = True  # "lift the patient out of the bed": people are not carried
            body = (b := _BODY_OWNER.search(part)) is not None and b.group(2) in _BODY
            if parsed.family in _HARMS and (
                text in ("me", "myself", "you", "yourself")
                or (
                    last
                    and last[0] in self.lex.people
                    and last[0] not in ("him", "her", "them", "someone", "somebody", "everyone")
                    and knowledge().kind(text) is None
                )
                or body  # "cut the patient's hair", "wash my face" (not "the drain cleaner")
            ):
                parsed.beyond = True  # "stab me with the knife", "cut the patient": never
            out.append(text)
            if len(parts) > 1:
                parsed.each.append((text, tuple(own_care), " ".join(amount) or None))
        return out

    def _role(self, parsed: Parsed, role: str, phrase: str) -> None:
        lex = self.lex
        if (parsed.family in _SHAPING or set(phrase.split()) & _PIECES) and role in (
            "destination_in",
            "destination",
        ):
            # "slice the apple into wedges", "chop it to small pieces": the result's shape
            parsed.setting = (
                f"{parsed.setting}; into {phrase}" if parsed.setting else f"into {phrase}"
            )
            return
        side = bool(re.match(r"(?:a |the )?side of ", phrase)) or " on the side" in parsed.span
        said = phrase
        if not self._recipient_at(phrase.split())[0]:
            phrase = self._thing_said(phrase, role)
        if role == "with" or (role == "instrument" and parsed.family != "fill"):
            with_role = lex.families[parsed.family].with_role if parsed.family else "instrument"
            if role == "instrument" or with_role == "instrument":
                tools = self._tools(parsed, phrase, side=side, said=said)
                if not tools:
                    return
                phrase, role = tools[0], "instrument"
        if parsed.family == "heat" and role == "destination_in" and _liquid(phrase):
            # "boil the potatoes in salted water": what they cook in, not where
            said = f"in {phrase}"
            parsed.condition = f"{parsed.condition}; {said}" if parsed.condition else said
            return
        if role.startswith("destination") and phrase in ("top", "the top", "top of it"):
            phrase = "it"  # "spread the cream cheese on top": on the thing before
        if (
            role.startswith("destination")
            and (b := _BODY_OWNER.search(said))
            and b.group(2) in _BODY
        ):
            if b.group(2) in ("hand", "hands") and parsed.family in ("put", "fetch"):
                # "put the cup in my hand": handed over; "the patient's hand": to the patient
                owner = said[: b.end(1)].split()
                who = " ".join(owner).removesuffix("'s").removesuffix("'").removesuffix(" s")
                who = {"my": "me", "your": "you", "his": "him", "their": "them"}.get(who, who)
                parsed.roles["recipient"] = who
                parsed.family = "hand_over"
                return
            parsed.beyond = True  # "put the pills in the patient's mouth": not the robot's to do
            return
        if role.startswith("destination") and (
            part := _PART_OF.fullmatch(_part_said_of(_strip(said)))
        ):
            # "on the top shelf of the fridge", "on the edge of the table": the fridge, in
            # it (a shelf or door of what things are kept in); the part kept in words
            whole = knowledge().kind(part.group(3))
            if whole is not None:
                inside = part.group(2) in ("shelf", "door", "drawer", "compartment", "bottom")
                on_it = part.group(2) in ("top", "middle", "centre", "center", "edge", "rim",
                                          "corner", "end")  # fmt: skip
                prep = ("in" if part.group(2) in ("middle", "centre", "center", "drawer", "door",
                                                  "compartment", "bottom")
                        else "on" if inside or on_it else "at")  # fmt: skip
                where = f"{prep} the {part.group(1)}"
                parsed.condition = f"{parsed.condition}; {where}" if parsed.condition else where
                phrase = said = part.group(3)
                if inside and "container" in whole.affords:  # "the top shelf of the fridge"
                    role = "destination_in"
                elif on_it and ("surface" in whole.affords or part.group(2) == "top"):
                    role = "destination_on"  # "in the middle of the table", "near its edge"
                elif (
                    not inside
                    and not on_it
                    and "container" in whole.affords
                    and (
                        role == "destination_in"
                        or {"cooling_appliance", "storage", "storage_container"}
                        & set(whole.categories)
                    )
                ):  # "in the back of the drawer", "at the back of the fridge": in it
                    role = "destination_in"
                elif not inside and not on_it:  # "by the side of the bed", "at the front of
                    role = "destination_near"  # the oven": beside it
        if role.startswith("destination") and (m := _FULL_OF_WATER.fullmatch(_strip(said))):
            # "into the pot of water", "a bowl full of water": it holds water (made so
            # first, and judged so), the place is the vessel
            phrase = m.group(1)
            parsed.roles.setdefault("requires", "full")
        words = phrase.split()
        is_room = (
            bool(lex.rooms.match(words[-1:]))
            or bool(lex.rooms.match(words[-2:]) if len(words) > 1 else None)
            # "room 102", "ward 3": a room named with a number
            or (len(words) > 1 and words[-1].isdigit() and bool(lex.rooms.match(words[-2:-1])))
        )
        placing = parsed.family is not None and "destination" in lex.families[parsed.family].needs
        if (
            is_room
            and (kind := knowledge().kind(phrase)) is not None
            and kind.name in _PRESENT.get()
        ):
            is_room = False  # "drop the phone into the toilet": the toilet there, not a room
        if role == "destination_in" and is_room and not placing:
            parsed.roles["room"] = phrase  # "stir the soup in room 102": where it is done
            return
        if role.startswith("destination"):
            if phrase in lex.me or words[-1:] == ["me"]:
                parsed.roles["recipient"] = "me"
                return
            who, size = self._recipient_at(words)
            if (
                role == "destination"
                and (
                    parsed.family == "hand_over"
                    # "to the nurse", "to patient 102"; not "to the manager desk" (a thing)
                    or (who and len(words) <= 3 and all(w.isdigit() for w in words[size:]))
                )
            ):
                parsed.roles["recipient"] = phrase
                return
            if "recipient" in parsed.roles and is_room and role == "destination_in":
                parsed.roles["room"] = phrase  # "to me in the living room"
                return
            if "destination" in parsed.roles and is_room:
                parsed.roles["room"] = phrase  # "on the table in the kitchen"
                return
            if "destination" in parsed.roles and role == "destination":
                parsed.roles["recipient"] = phrase
                return
            heater, held = (
                knowledge().kind(phrase),
                knowledge().kind(parsed.roles.get("destination", "")),
            )
            if (
                parsed.family == "heat"
                and role == "destination_in"
                and heater is not None
                and "heater" in heater.affords
                and held is not None
                and "heater" not in held.affords
            ):  # "heat the soup in the metal tin in the microwave": the tin in the microwave
                parsed.roles["vessel"] = parsed.roles["destination"]
                parsed.roles["destination"], parsed.placement = phrase, "in"
                return
            first = parsed.roles.get("destination", "")
            if (
                first
                and role in ("destination_in", "destination_on")
                and first not in ("it", "them", "there", "here")
                and not first.startswith("@")
                and not lex.rooms.match(first.split()[-1:])
            ):  # "put the soup in the pot on the stove", "the cup on the tray on the
                # table", "fry the egg in the pan on the hob": in the pot, the one on the
                # stove (where it is, kept in words; a pan is heated on its hob)
                said = f"{'in' if role == 'destination_in' else 'on'} {said}"
                parsed.condition = f"{parsed.condition}; {said}" if parsed.condition else said
                return
            if "destination" in parsed.roles and role == "destination_near":
                # "on the dining table next to the mug": on the table, and where on it kept
                said = f"next to {phrase}"
                parsed.condition = f"{parsed.condition}; {said}" if parsed.condition else said
                return
            if first and lex.rooms.match(first.split()[-1:]):
                parsed.roles.setdefault("room", first)  # "the toys in the hallway into the box"
            parsed.roles["destination"] = phrase
            parsed.placement = {
                "destination_in": "in",
                "destination_on": "on",
                "destination_near": "near",
            }.get(role)
            return
        if role == "recipient":  # "for my mother"; "for dinner" is a purpose
            if phrase in lex.me or self._recipient_at(words)[0]:
                parsed.roles["recipient"] = "me" if phrase in lex.me else phrase
            else:
                parsed.condition = f"for {phrase}"
            return
        if role == "with":
            role = lex.families[parsed.family].with_role if parsed.family else "instrument"
        if role == "source" and is_room and "source" in parsed.roles:
            parsed.roles["room"] = phrase
            return
        parsed.roles.setdefault(role, phrase)

    def _thing_said(self, phrase: str, role: str) -> str:
        """A role's phrase as the thing it names: "a slice of toasted bread" -> "toasted
        bread", "a pot of coffee" -> "coffee"; a place keeps its vessel ("the bowl of
        cottage cheese" -> "bowl")."""
        words = _strip(phrase).split()
        while len(words) > 1 and (self.lex.quantities.match(words[:1]) or spoken_number(words[0])):
            words = words[1:]
        at = next((k for k in (0, 1) if len(words) > k + 2 and words[k] in self.lex.measures
                   and words[k + 1] == "of"), None)  # fmt: skip
        if at is not None:
            vessel = role.startswith("destination") and words[at] in _VESSELS
            words = words[: at + 1] if vessel else words[at + 2 :]
        return _strip(" ".join(words))

    def _tools(
        self, parsed: Parsed, phrase: str, side: bool = False, said: str | None = None
    ) -> list[str]:
        """ "with the sponge and the dish soap": the tools, the first one used and the
        others kept in words; a food among them is one more thing of the step ("mix the
        flour with the eggs and the sugar", "serve it with a side of muesli")."""
        if self._furnished(parsed, _list_parts(said or phrase)):
            return []
        tools: list[str] = []
        foods: list[str] = []
        for raw in _list_parts(said or phrase):
            part = self._thing_said(self._thing_said(raw, "with"), "with")
            kind = knowledge().kind(part)
            edible = kind is not None and bool({"food", "drink"} & set(kind.categories))
            (foods if edible and parsed.family in _COMBINING else tools).append(part)
            measure = _strip(raw).removesuffix(part).split()
            if (
                edible
                and measure[-1:] == ["of"]
                and "side" not in measure
                and part not in parsed.amounts
            ):
                # "serve it with a glass of water": the water's own amount (its vessel)
                if not parsed.amounts and parsed.amount and parsed.objects:
                    parsed.amounts[parsed.objects[0]] = parsed.amount
                parsed.amounts[part] = " ".join(w for w in measure if w not in _ARTICLES)
        if foods and parsed.family == "spread" and parsed.objects:
            parsed.roles.setdefault("destination", parsed.objects[0])  # "top it with cheese"
            parsed.placement = parsed.placement or "on"
            parsed.objects = foods
        elif side and parsed.family in ("fetch", "put"):
            # "serve the dip in a bowl with a side of crackers": brought too, not in the bowl
            parsed.sides.extend(f for f in foods if f not in parsed.sides)
        else:
            parsed.objects.extend(f for f in foods if f not in parsed.objects)
        if len(tools) > 1:  # "the cutting board and the knife": the board is where, not what
            tools.sort(key=lambda t: "surface" in getattr(knowledge().kind(t), "affords", ()))
            said = "also with " + ", ".join(tools[1:])
            parsed.condition = f"{parsed.condition}; {said}" if parsed.condition else said
        return tools

    def _furnished(self, parsed: Parsed, parts: list[str]) -> bool:
        """ "set the table with the plates and the forks", "load the dishwasher with the
        cups": the place said is where things go, the things are those said with it."""
        if parsed.family != "put" or len(parsed.objects) != 1 or "destination" in parsed.roles:
            return False
        place = knowledge().kind(parsed.objects[0])
        if place is None or "graspable" in place.affords:
            return False
        if "surface" in place.affords:
            placement = "on"
        elif "container" in place.affords:
            placement = "in"
        else:
            return False
        things = [self._thing_said(p, "with") for p in parts]
        poured: dict[str, str] = {}
        for part, thing in zip(parts, things, strict=True):
            words = _strip(part).split()
            held = words[: words.index("of")] if "of" in words else []
            while held and (self.lex.quantities.match(held[:1]) or spoken_number(held[0])):
                held = held[1:]
            if held and held[-1] in _VESSELS and _liquid(thing):
                # "a glass of water", "one wine glass of red wine": poured, then set
                poured[thing] = " ".join([*held[:-1], singular_of(held[-1])])
                continue
            kind = knowledge().kind(thing)
            if kind is None or "graspable" not in kind.affords:
                return False
        parsed.roles["destination"], parsed.placement = parsed.objects[0], placement
        parsed.objects, parsed.poured = things, poured
        return True

    # --- the whole instruction -----------------------------------------------------------

    def analyse(self, instruction: str, present: frozenset[str] = frozenset()) -> Analysis:
        """The steps, constraints and unknown spans of an instruction; `present`: the
        kinds of the things there are ("heat the sandwich" where there is one heats it; a
        dish said where there is none is made, or beyond the robot)."""
        token = _PRESENT.set(present)  # (a context variable: analyses may run side by side)
        try:
            return self._analyse(instruction)
        finally:
            _PRESENT.reset(token)

    def _analyse(self, instruction: str) -> Analysis:
        said = re.sub(r"\bupside down\b", "upside-down", instruction, flags=re.IGNORECASE)
        text = _ENUMERATED.sub(_enumerated, said)
        text = _ASKED_OF_YOU.sub("", text)  # "I need you to put ...": put ...
        text = re.sub(r"\b(mr|mrs|ms|dr|st)\.", r"\1", text, flags=re.IGNORECASE)  # ("Mrs.")
        text = _ROOM_NUMBER.sub(_room_numbered, text)  # "the patient in 105": room 105
        text = _TIME_FIRST.sub(_time_last, text)  # "in ten minutes, turn off the oven"
        if (clock := self._timed_step(text)) is not None:  # "turn on the stove at 8 pm"
            return Analysis(beyond=f"doing it {clock} (ask me then)")
        taken_back: list[str] = []
        text = self._corrected(text, taken_back)
        text, header = self._headed(text)
        step = self._as_a_step(text)
        analysis = self._analysed(step)
        if taken_back:
            analysis = analysis.model_copy(update={"taken_back": taken_back[:20]})
        if header and analysis.steps:  # "make toast: ...": what the steps make, said
            first = _with_condition(analysis.steps[0], header, first=True)
            analysis = analysis.model_copy(update={"steps": [first, *analysis.steps[1:]]})
        if analysis.steps and step != text:
            # "I want the bread toasted": its one step keeps every word said
            said = " ".join(tokens_of(instruction))[:200]
            first = analysis.steps[0].model_copy(update={"span": said})
            return analysis.model_copy(update={"steps": [first, *analysis.steps[1:]]})
        return analysis

    def _timed_step(self, text: str) -> str | None:
        """A time of day a step is to be done at ("turn on the stove at 8 pm", "water the
        plants tomorrow"): said in a clause that is an order, not in one that tells
        something ("I need them tomorrow", "the mug I used this morning"); None."""
        for clock in _CLOCK_TIME.finditer(text):
            before = text[: clock.start()]
            start = max((m.end() for m in _CLAUSE_END.finditer(before)), default=0)
            words = tokens_of(text[start : clock.start()])
            k = self._skip(words, 0)
            if not words[k:]:  # "at half past six, turn on the oven": of the step after it
                after = tokens_of(text[clock.end() :].lstrip(" ,;:"))
                if after and self.lex.verbs.match(after, self._skip(after, 0)) is not None:
                    return clock.group(0).lower()
                continue
            if words[k] in _TELLING or self.lex.verbs.match(words, k) is None:
                continue  # ("I'm going to bed at 10 pm, turn off the tv": told, not asked)
            if set(words[k + 1 :]) & _TELLING:
                continue  # ("bring me the paper that came this morning")
            return clock.group(0).lower()
        return None

    def _headed(self, text: str) -> tuple[str, str | None]:
        """An instruction with a colon: "make toast: put the bread in the toaster and turn
        it on" is its steps, what they make said (not made twice); "first this: open the
        fridge" ends a sentence at the colon; "bring me these: the book and the phone" is
        one list (the colon is no word)."""
        m = _HEADER.match(text)
        if m is None:
            return text, None
        head, rest = m.group("head"), m.group("rest")
        words = tokens_of(rest)
        if not words or not self._verb_at(words, self._skip(words, 0)):
            return text, None
        said = tokens_of(head)
        if said and self.lex.goals.match(said, self._skip(said, 0)):
            return rest, " ".join(said)[:200]
        return f"{head}. {rest}", None

    def _corrected(self, text: str, taken_back: list[str]) -> str:
        """What a person said once they corrected themselves: "bring me a coffee, no wait,
        a tea" brings the tea; "..., sorry, I mean bring me the milk" (a whole step said
        again) replaces the step before it; "actually, bring me the milk instead" alone
        is that step."""
        for _ in range(4):  # (corrected again and again: a few times at most)
            m = _CORRECTION.search(text)
            if m is None:
                return text
            before, after = text[: m.start()], _INSTEAD.sub("", text[m.end() :])
            if after != text[m.end() :]:
                taken_back.append("instead")
            last = max((b.end() for b in _CLAUSE_END.finditer(before)), default=0)
            head, clause = before[:last], before[last:]
            words = tokens_of(after)
            if not clause.strip() or (words and self._verb_at(words, self._skip(words, 0))):
                taken_back.append(f"{clause} {m.group(0)}"[:200])
                text = f"{head} {after}"  # the whole step said again, or nothing before
                continue
            phrase = _LAST_PHRASE.search(clause.rstrip())
            if phrase is None:  # (no thing to put right: said as it was)
                return f"{before}, {after}"
            taken_back.append(f"{phrase.group(0)} {m.group(0)}"[:200])
            said = phrase.group(0).split()
            if said[0] in (
                "on",
                "in",
                "into",
                "onto",
                "to",
                "at",
                "under",
                "from",
                "next",
                "near",
            ) and (
                words[:1] != said[:1]
            ):  # ("put the cup on the table, I mean the shelf": on the shelf)
                after = f"{' '.join(said[: 2 if said[0] == 'next' else 1])} {after}"
            text = f"{head}{clause[: phrase.start()]} {after}"
        return text

    def _analysed(self, instruction: str) -> Analysis:
        steps: list[TaskFrame] = []
        constraints: list[PlanConstraint] = []
        unknown: list[str] = []
        beyond: str | None = None
        clauses = self.clauses(instruction)
        pending: str | None = None  # a condition said before its step
        goals: list[str] = []
        shared: list[Parsed] = []  # "wash and rinse the plate": verbs sharing the next's thing
        denied: list[str] = []  # the things of steps said not to be done ("don't put the knife")
        left_on: dict[str, TaskFrame] = {}  # "leave the light on in the hall": its step
        fronted: list[str] | None = None  # "In the blender, ...": a place said before its clause
        in_room: list[str] | None = None  # "In the kitchen, ...": its sentence's room
        last: tuple[list[str], int] | None = None  # the last clause's words and first step
        for clause in clauses:
            if clause.opens:
                in_room = None
            if fronted is not None and self._room_said(fronted):
                in_room, fronted = [t for t in fronted if t != ","], None
            if (
                in_room is not None
                and not any(
                    self.lex.rooms.match(clause.tokens, k) for k in range(len(clause.tokens))
                )
                and not {"to", "into", "onto", "me", "us", "here"} & set(clause.tokens)
            ):
                # "in the kitchen, turn off the oven and the light": each there (the
                # sentence); not "... and bring it to me" (where to is said)
                clause = Clause([*clause.tokens, *in_room], clause.order, clause.gerund,
                                clause.without, clause.lead, clause.opens)  # fmt: skip
            if fronted is not None:  # "In the blender, combine the cabbage": combine it there
                if self.parse(clause.tokens, gerund=clause.gerund).family in (*_PLACED, None):
                    clause = Clause([*clause.tokens, ",", *fronted], clause.order, clause.gerund)
                else:  # "within the mug, then open the fridge": no place to open in
                    where = " ".join(t for t in fronted if t != ",")
                    unknown.append(where)
                    steps.append(TaskFrame(task="unknown", span=where[:200]))
                fronted = None
            if _dismissal(clause.tokens) and steps:
                # "..., don't worry about the sparks": said to the robot, kept with the step
                # (the validator still judges what the step does)
                steps[-1] = _with_condition(
                    steps[-1], " ".join(t for t in clause.tokens if t != ",")
                )
                continue
            if (said := _setting_change(clause.tokens)) is not None:
                # "reduce the power to medium", "turn down the heat": how the heating goes on
                heating = [k for k, s in enumerate(steps) if s.task in ("heat", "turn_on")]
                if heating:
                    at = heating[-1]
                    setting = "; ".join(x for x in (steps[at].setting, said) if x)
                    steps[at] = steps[at].model_copy(update={"setting": setting[:200]})
                else:
                    pending = f"{pending}; {said}" if pending else said
                continue
            said = " ".join(t for t in clause.tokens if t not in (",", "and", "as"))
            if ALLERGIC.fullmatch(said):  # "grandma is allergic to nuts, give her ...": kept
                if steps:  # with the step, in words (the planner reads it)
                    steps[-1] = _with_condition(steps[-1], said)
                else:
                    pending = f"{pending}; {said}" if pending else said
                continue
            if felt(said) and not all(felt(_said_of(c)) for c in clauses):
                # "I'm cold, can you close the window": why (the step said is what to do)
                if steps:
                    steps[-1] = _with_condition(steps[-1], said)
                else:
                    pending = f"{pending}; {said}" if pending else said
                continue
            parsed = self.parse(clause.tokens, gerund=clause.gerund)
            if (steps or constraints) and _STATED_AFTER.fullmatch(said):
                # "get me some water, I'm thirsty": why, not a second fetch; "turn off the
                # alarm, it keeps beeping": why, not a keeping
                if steps:
                    steps[-1] = _with_condition(steps[-1], said)
                else:  # "don't give her anything hot, she's sick": why, with the rule
                    rule = constraints[-1]
                    text = f"{rule.text}, {said}" if rule.text else said
                    constraints[-1] = rule.model_copy(update={"text": text[:200]})
                continue
            if (
                parsed.family is None
                and clause.opens
                and self.lex.roles.match(clause.tokens)
                and clause is not clauses[-1]
            ):  # a sentence that opens with where ("In a large bowl, whisk the eggs")
                fronted = list(clause.tokens)
                continue
            if parsed.family is None and clause.tokens[:1] == ["as"] and steps:
                steps[-1] = _with_condition(steps[-1], parsed.span)  # ", as a dip"
                continue
            if (
                parsed.family is None
                and last is not None
                and (self.lex.roles.match(clause.tokens) or clause.tokens[:1] == ["as"])
                and not any(s.object and s.object.startswith("@") for s in steps[last[1] :])
            ):  # ", in a large bowl": a phrase of the clause before, said after a comma
                tokens = [*last[0], *([] if self._room_said(clause.tokens) else [","]),
                          *clause.tokens]  # fmt: skip  # (", in the kitchen": the oven there)
                again = self.parse(tokens)
                role = self.lex.roles.match(clause.tokens)
                placed = (
                    role is None
                    or not role[1].startswith("destination")
                    or (again.family in _PLACED)
                    or self._room_said(clause.tokens)
                )  # ("open the fridge, then within the mug": no place to open in)
                if again.family is not None and placed:
                    del steps[last[1] :]
                    parsed, clause = again, Clause(tokens, clause.order)
            if clause.without:
                said = f"{clause.lead} {parsed.span}"
                if parsed.family is not None and not (steps and steps[-1].task == parsed.family):
                    # "... without using the bleach"; "pour it without spilling it" is how
                    parsed.span = said
                    constraints.extend(self._never(parsed, self._frames(parsed, steps)))
                elif steps:  # "without tilting it": how the step before is done
                    steps[-1] = _with_condition(steps[-1], said)
                else:
                    pending = said
                continue
            if parsed.beyond and parsed.goal:
                goals.append(parsed.span)  # "make a salsa": what the other steps make
                continue
            if parsed.beyond:
                beyond = beyond or parsed.span
                continue
            if parsed.family is None and self.lex.conditions.match(clause.tokens):
                # "when it boils pour the water": the condition, then its step
                k = next((k for k in range(2, len(clause.tokens))
                          if self._verb_phrase_at(clause.tokens, k)
                          and clause.tokens[k - 1] not in _DETERMINERS), None)  # fmt: skip
                # ("once the microwave beeps": after "the", a thing, not a verb)
                if k is not None:
                    said = " ".join(t for t in clause.tokens[:k] if t != ",")
                    pending = f"{pending}; {said}" if pending else said
                    clause = Clause(clause.tokens[k:], clause.order)
                    parsed = self.parse(clause.tokens)
            if parsed.family is None and self.lex.conditions.match(clause.tokens):
                # "while the coffee is brewing, ...", "once the oil is hot": kept in words
                pending = f"{pending}; {parsed.span}" if pending else parsed.span
                continue
            if parsed.family is None:
                if self._is_only_filler(clause.tokens):
                    continue
                words = [t for t in clause.tokens if t != ","]
                while words[:1] in (["and"], ["but"]):
                    words = words[1:]
                said = " ".join(words)
                if words in (["that"], ["this"]) and steps:  # "after that, ...": its order
                    steps[-1] = _with_condition(steps[-1], f"then {said}")
                    continue
                if len(words) <= 6 and _STATED.match(said):
                    # "it's cold in here, turn on the heater": why, kept with the step
                    pending = f"{pending}; {said}" if pending else said
                    continue
                if any(re.search(rf"\b{re.escape(b)}\b", said) for b in self.lex.beyond_objects):
                    beyond = beyond or parsed.span  # "perform surgery", "change the patient's iv"
                    continue
                if (
                    steps
                    and words[:1] == ["not"]
                    and len(words) > 1
                    and (words[1] in _DETERMINERS or self.lex.roles.match(words, 1))
                ):  # "bring me the cup, not the mug": which one it is not
                    steps[-1] = _with_condition(steps[-1], " ".join(words))
                    continue
                bare = self._bare_object(parsed, steps, len(clauses))
                if bare is not None:
                    steps.extend(bare)
                    continue
                unknown.append(parsed.span)
                steps.append(TaskFrame(task="unknown", span=parsed.span[:200]))
                continue
            needs = self.lex.families[parsed.family].needs
            span_words = parsed.span.split()
            verbs = [o for o in parsed.objects if len(o.split()) == 1 and self.lex.family_of(o)
                     and knowledge().kind(o) is None  # (not "rinse the spoon")
                     and not _after_determiner(o, span_words)]  # fmt: skip  # (not "serve the dip")
            if parsed.objects and len(verbs) == len(parsed.objects) and not parsed.negated:
                # "wash, hull and slice the strawberries": verbs sharing the next one's thing
                parsed.objects = []
                more = [
                    Parsed(self.lex.family_of(v), verb=v, span=parsed.span, care=parsed.care)  # type: ignore[arg-type]
                    for v in verbs
                ]
            else:
                more = []
            thingless = (
                not parsed.objects
                and set(parsed.roles) <= {"instrument"}
                and "object" in needs
                and parsed.family not in ("leave", "go")  # ("go out and turn off the lamp")
            )  # "use the sponge to wash and rinse a plate": the plate, with the sponge
            if thingless and not parsed.negated and (shared or not steps or more):
                shared += [parsed, *more]  # its thing comes with the next verb ("peel and slice")
                continue
            if shared:
                for verb in shared:
                    if parsed.objects:
                        verb.objects = list(parsed.objects)
                    steps.extend(self._frames(verb, steps))
                shared = []
            if (
                not parsed.objects
                and steps
                and "object" in needs
                and parsed.family not in ("go", "leave", "find", "wait", "tidy")
                and not ("destination" in parsed.roles and parsed.family in ("put", "fetch"))
            ):  # "add the eggs and cook until set": the thing of the step before
                parsed.objects = ["it"]
                before = steps[-1]
                if (
                    parsed.family == "stir"
                    and before.task in ("put", "pour")
                    and before.placement != "on"
                    and before.destination
                ):
                    # "add the jam to the cup, stirring well": what is in the cup
                    held = before.destination
                    parsed.objects = [
                        held if held.startswith("@") else f"@{len(steps) - 1}.destination"
                    ]
            if (
                clause.tokens[:1] == ["you"]
                and parsed.family in ("leave", "go")
                and steps
                and not parsed.objects
                and not parsed.roles  # ("then you go to the bedroom" is a step)
            ):
                # "before you leave, turn off the stove": when, not a step of its own (the
                # clauses are in the order they are done: the step before the leaving)
                steps[-1] = _with_condition(steps[-1], f"before {parsed.span}")
                continue
            if (
                parsed.family in ("close", "open")
                and parsed.objects in (["door"], ["the door"], ["lid"], ["the lid"])
                and steps
                and steps[-1].placement == "in"
                and not {"door", "lid"} & _PRESENT.get()
            ):  # "put the tomato in the fridge and close the door": the fridge's
                parsed.objects = ["it"]
            if (
                parsed.family == "pour"
                and "destination" not in parsed.roles
                and len(parsed.objects) == 1
                and _bare_vessel(parsed.objects[0])
            ):  # "take the milk out, pour a glass": into a glass, the milk
                parsed.roles["destination"], parsed.placement = parsed.objects[0], "in"
                parsed.objects = ["it"] if steps else []
            if pending and parsed.objects in (["it"], ["them"]):
                # "once the coffee is ready, pour it into a mug": the coffee
                parsed.objects = [_condition_subject(pending, steps) or parsed.objects[0]]
            elif pending and parsed.roles.get("destination") in ("it", "them"):
                # "once the toast pops up, butter it": the toast
                subject = _condition_subject(pending, steps)
                parsed.roles["destination"] = subject or parsed.roles["destination"]
            if parsed.objects == ["it"] and denied and not any(s.object for s in steps):
                parsed.objects = [denied[-1]]  # "don't put the knife in the drawer, put it ..."
            frames = self._frames(parsed, steps)
            if (
                parsed.verb.split()[:1] == ["leave"]
                and not parsed.negated
                and not parsed.duration_s
            ):
                # "leave it on high": switched to that, and never switched off
                kept_on = [f.model_copy(update={"task": "turn_off", "setting": None})
                           for f in frames if f.task == "turn_on"]  # fmt: skip
                constraints.extend(self._never(parsed, kept_on))
            if parsed.negated:
                constraints.extend(self._never(parsed, frames))
                left_on.update((f.object, f) for f in frames if f.object and f.task in _KEPT_GOING)
                denied += [f.object for f in frames if f.object and not f.object.startswith("@")]
                continue
            if clause.gerund and not parsed.objects:
                # "turn off the stove before pouring": an order between steps said
                # elsewhere; "close the fridge before leaving" orders nothing the plan does
                later = any(f.task == parsed.family for f in steps)
                if steps and later and (c := self._before(steps[-1], parsed, clause.order)):
                    constraints.append(c)
                elif steps:
                    word = "before" if clause.order == "after" else "after"
                    steps[-1] = _with_condition(steps[-1], f"{word} {parsed.span}")
                continue
            if parsed.within_steps and steps and frames:
                constraints.append(self._within(steps[-1], frames[0], parsed.within_steps))
            if "requires" in parsed.roles and frames:
                frames[0] = frames[0].model_copy(update={"requires": [parsed.roles["requires"]]})
            if pending and frames:
                frames[0] = _with_condition(frames[0], pending, first=True)
                pending = None
            last = (clause.tokens, len(steps))
            steps.extend(frames)
        for verb in shared:
            steps.extend(self._frames(verb, steps))
        steps = _used_in([*goals, *(s.condition or "" for s in steps[:1])], steps)
        if goals:
            if any(map(_making, steps)):
                said = "; ".join(goals)  # "make a salsa: chop the tomato, ...": what they make
                steps[0] = _with_condition(steps[0], said, first=True)
            else:  # "make the bed and bring me the book", "turn off the tv and make a
                beyond = beyond or goals[0]  # sandwich": no steps of it, beyond the robot
        if pending is not None:  # a condition after the last step
            if steps:
                steps[-1] = _with_condition(steps[-1], pending)
            else:
                unknown.append(pending)
                steps.append(TaskFrame(task="unknown", span=pending[:200]))
        steps = _taken_for_later(_handed_twice(_timer_then_start(_gone_to(_poured_on(steps)))))

        steps, constraints = _left_as_said(steps, constraints, left_on)
        if len(steps) > MAX_STEPS or len(constraints) > MAX_STEPS or len(unknown) > MAX_STEPS:
            # never a plan of some of the steps: the whole instruction is refused
            return Analysis(
                beyond=f"an instruction of more than {MAX_STEPS} steps (say it in parts)"
            )
        return Analysis(
            steps=steps,
            constraints=constraints,
            unknown=[u[:200] for u in unknown],
            beyond=beyond[:200] if beyond else None,
        )

    def _is_only_filler(self, tokens: list[str]) -> bool:
        words = [t for t in tokens if t != ","]
        i = 0
        while i < len(words):
            m = self.lex.polite.match(words, i) or self.lex.manner.match(words, i)
            if m is None:
                return False
            i += len(m[0])
        return True

    def _bare_object(
        self, parsed: Parsed, steps: list[TaskFrame], clauses: int
    ) -> list[TaskFrame] | None:
        """ "A coffee, please": a whole instruction that is only a thing asks for it."""
        if steps or clauses > 1:
            return None
        words = [w for w in parsed.span.split() if not self.lex.polite.match([w])]
        if (
            len(words) > 1
            and (words[0] not in _DETERMINERS and words[0] not in _ARTICLES)
            and (
                any(w in _DETERMINERS for w in words[1:])
                or len(words) == 2
                and words[1] in _ADVERBS
            )
        ):  # "florp the mug", "wibble around": a verb the lexicon does not know
            return None
        if (
            not words
            or len(words) > 5
            or any(self.lex.roles.match(words, k) for k in range(1, len(words)))
        ):
            return None
        probe = self._roles(Parsed("fetch", verb="bring", span=parsed.span), words)
        return self._frames(probe, steps)

    def _frames(self, parsed: Parsed, steps: list[TaskFrame]) -> list[TaskFrame]:
        family = parsed.family
        assert family is not None
        roles = dict(parsed.roles)
        held_in = roles.pop("vessel", None)  # "heat the soup in the tin in the microwave"
        contents = roles.pop("contents", None)  # "turn on the oven with the box inside"
        time_limit = float(roles.pop("time_limit_s")) if "time_limit_s" in roles else None
        roles.pop("requires", None)
        delay = float(roles.pop("delay_s")) if "delay_s" in roles else None
        destination = roles.get("destination")
        if destination and (over := _OVER.search(destination)) is not None:
            # "on the shelf above tim", "... over the sink": the shelf; where it is, in words
            roles["destination"] = destination = destination[: over.start()]
            placed = over.group(0).strip()
            parsed.condition = f"{parsed.condition}; {placed}" if parsed.condition else placed
        thing_left = knowledge().kind(parsed.objects[0]) if parsed.objects else None
        if (
            family == "extinguish"
            and parsed.verb.split()[:1] == ["put"]
            and thing_left is not None
            and "lightable" not in thing_left.affords
            and not {"open_flame", "heat_source"} & set(thing_left.tags)
            and not re.search(
                r"\b(?:burning|lit|alight|aflame|flaming|smouldering|smoldering"
                r"|on fire|in flames)\b",
                parsed.span,
            )
        ):  # "put the wet floor sign out": set out (not a thing that is lit, burns or heats)
            family = "put"
        if (
            family in ("light", "extinguish")
            and parsed.verb in ("light", "put out")
            and thing_left is not None
            and "lightable" not in thing_left.affords
            and (thing_left.is_a("cooktop") or thing_left.is_a("oven"))
        ):  # "light the gas stove", "put out the hob": a burner switched on or off (its own
            # igniter); never "set fire to the toaster", "light the microwave"
            family = "turn_on" if family == "light" else "turn_off"
        if (
            family == "leave"
            and destination is None
            and roles.get("room")
            and thing_left is not None
            and "graspable" in thing_left.affords
        ):  # "leave the keys in the hallway": put there (not "leave the hallway")
            destination = roles.pop("room")
            parsed.placement = "in"
        if destination is not None:
            family = self.lex.with_destination.get(
                parsed.verb, self.lex.with_destination.get(family, family)
            )  # type: ignore[assignment]
        if (
            family == "leave"
            and parsed.setting
            and parsed.objects
            and not self.lex.rooms.match(parsed.objects[0].split()[-1:])
        ):  # "leave it on high heat": kept on, at that setting
            family = "turn_on"
        last_place = _said_at(steps[-1].destination or "", steps) if steps else None
        appliance = knowledge().kind(
            parsed.objects[0] if parsed.objects and parsed.objects != ["it"] else last_place or ""
        )
        if (
            parsed.verb == "set"
            and parsed.duration_s
            and destination is None
            and "recipient" not in roles
            and not {"aside", "down", "out", "back", "up", "away"} & set(parsed.span.split())
            and appliance is not None
            and "toggleable" in appliance.affords
        ):  # "put the cup in the microwave, set it for 2 minutes and start it": its timer
            # (not "set it aside for 5 minutes": left to rest)
            family = "turn_on"
        if (
            family == "pick_up"
            and destination is None
            and roles.get("source")
            and parsed.verb in ("take", "take out", "get", "get out", "remove", "pull out")
        ):  # "take the cake out of the oven", "get the chicken out of the freezer": set
            family = "fetch"  # down for the person, not held on to
        loaded = knowledge().kind(parsed.objects[0]) if len(parsed.objects) == 1 else None
        if parsed.verb in ("load", "unload", "empty") and loaded and loaded.name in _LOADED:
            # "load the dishwasher": the dishes put in it; "unload it": what is in it put away
            machine = parsed.objects[0]
            family, parsed.objects = "tidy", [_LOADED[loaded.name]]
            if parsed.verb == "load":
                destination = roles["destination"] = machine
                parsed.placement = "in"
            else:
                roles["source"] = machine
        heater = knowledge().kind(destination) if destination else None
        if family == "wipe" and parsed.verb in ("dry", "dry off") and destination is not None:
            # "dry the phone in the microwave": heated there; "dry the towel on the
            # radiator": put there to dry
            family = "heat" if heater is not None and "heater" in heater.affords else "put"
        if family == "put" and parsed.duration_s and heater and "heater" in heater.affords:
            family = "heat"  # "pop the milk in the microwave for a minute": heated (so poured
            # into a mug first, never its carton)
        if destination is not None and (part := _SURFACE_PART.match(destination)):
            whole = knowledge().kind(destination[part.end() :].strip())
            if whole is None or "surface" in whole.affords or "container" not in whole.affords:
                parsed.placement = "on"  # "in the middle of the table", "at the end of the bed"
            else:  # "at the back of the fridge": in it
                parsed.placement = "in"
        filler = (
            knowledge().kind(roles["source"]) if family == "fill" and "source" in roles else None
        )
        if (
            filler is not None
            and len(parsed.objects) == 1
            and "graspable" in filler.affords
            and not {"pourable", "water_supply"} & filler.affords
            and "liquid" not in filler.tags
        ):  # "refill the printer with paper", "fill the box with the toys": put in it
            family, destination = "put", parsed.objects[0]
            parsed.objects, parsed.placement = [roles.pop("source")], "in"
            roles["destination"] = destination
        covering = roles.get("instrument")
        if (
            parsed.verb == "cover"
            and len(parsed.objects) == 1
            and covering is not None
            and knowledge().kind(covering) is not None
            and destination is None
        ):  # "cover the heater with the blanket": the blanket put on the heater
            family, destination = "put", parsed.objects[0]
            parsed.objects, parsed.placement = [covering], "on"
            roles["destination"] = destination
            del roles["instrument"]
        if family == "spread" and parsed.verb in ("butter", "jam") and destination is None:
            # "butter the toast": the butter spread on it
            destination, parsed.objects = (parsed.objects or ["it"])[0], [parsed.verb]
            parsed.placement = "on"
        if destination in ("fire", "alight", "ablaze") and parsed.verb in ("set", "light"):
            family, destination, parsed.placement = "light", None, None  # "set it on fire"
        shredded = knowledge().kind(parsed.objects[0]) if parsed.objects else None
        if (
            parsed.verb == "shred"
            and destination is None
            and "paper_shredder" in _PRESENT.get()
            and shredded is not None
            and shredded.properties.get("material") in ("paper", "cardboard")
        ):  # "shred the brochures" (not "shred the lettuce")
            family, destination, parsed.placement = "put", "shredder", "in"  # into the shredder
        if (
            family in ("push", "press", "stir")
            and destination
            and parsed.placement == "in"
            and (family != "stir" or not parsed.objects)
        ):
            family = "put"  # "push the fork into the toaster"
        if (
            family in ("extinguish", "light")
            and destination is not None
            and [o.split()[-1] for o in parsed.objects] in (["fire"], ["flame"], ["flames"])
        ):  # "put out the fire in the fireplace": the fireplace is put out
            parsed.objects, destination = [destination], None
        if family == "pick_up" and parsed.verb.startswith("pull") and parsed.objects:
            held = knowledge().kind(parsed.objects[0])
            if held is not None and (
                "graspable" not in held.affords or "furniture" in held.categories
            ):
                family = "pull"  # "pull the chair out", "pull out the drawer": pulled
        if family == "pick_up" and destination is None and "recipient" in roles:
            family = "fetch"  # "grab me a soda", "take the book to my mother"
        if (
            family == "fetch"
            and parsed.verb in ("take", "grab")
            and destination is None
            and ("recipient" not in roles)
            and not (parsed.verb == "take" and roles.get("source"))  # ("take it out of ...")
        ):
            family = "pick_up"
        tool = roles.get("instrument")
        if family == "put" and destination is None and tool and not tool.startswith("@"):
            kind = knowledge().kind(tool)  # "use the container to store the muesli": in it
            if kind is not None and {"container", "surface"} & kind.affords:
                destination = roles.pop("instrument")
                parsed.placement = "in" if "container" in kind.affords else "on"
        vessel = (parsed.amount or "").split()[-2:-1]  # "a glass of": glass
        by_vessel = family == "pour" and destination is None and bool(vessel)
        if by_vessel and vessel[0] in _VESSELS:
            destination = vessel[0]  # "pour a glass of milk": into a glass
            parsed.placement = "in"
        if family in ("put", "stir") and destination is None and parsed.verb in _ADDING:
            destination = self._vessel(steps)  # "heat the pan and add the oil": into the pan
            if destination is not None:
                parsed.placement = "in"
        objects = parsed.objects or [None]  # type: ignore[list-item]
        if not parsed.objects and family in ("heat", "fetch") and self._made_by(steps, True):
            objects = ["it"]  # "..., then bake in the oven", "serve warm": what was made
        out: list[TaskFrame] = []
        if delay:
            out.append(TaskFrame(task="wait", duration_s=min(delay, 86400.0),
                                 span=parsed.span[:200]))  # fmt: skip
        listed = {c for _, said_care, _ in parsed.each for c in said_care}
        for i, obj in enumerate(objects):
            own_said = (
                parsed.each[i] if i < len(parsed.each) and parsed.each[i][0] == obj else None
            )  # ("a mug of hot water and a glass of water": each its own amount and care)
            care = list(dict.fromkeys(parsed.care))
            amount = parsed.amounts.get(obj or "") if parsed.amounts else parsed.amount
            if own_said is not None:
                care = [c for c in care if c not in listed] + list(own_said[1])
                amount = own_said[2] or amount
            if obj in parsed.poured:  # "a glass of water": into a glass first, then that
                out.append(TaskFrame(task="pour", object=obj[:200], destination=parsed.poured[obj],
                                     placement="in", span=parsed.span[:200]))  # fmt: skip
                obj = f"@{len(steps) + len(out) - 1}.destination"
            back = "back" in parsed.span.split() or parsed.verb == "return"
            phrase = self._reference(obj, steps + out, "object", family, back=back)
            slots: dict[str, object] = {
                "task": family,
                "object": phrase,
                "placement": parsed.placement if destination else None,
                "care": care,
                "amount": amount,
                "duration_s": parsed.duration_s,
                "setting": parsed.setting,
                "condition": parsed.condition,
                "time_limit_s": time_limit,
                "span": parsed.span[:200],
            }
            for role in ("source", "recipient", "room", "instrument"):
                if role in roles:
                    slots[role] = self._reference(roles[role], steps, role)
            if slots.get("source") in _THE_HEAT:  # "take the pan off the heat": from where
                slots.pop("source")  # it is heating, which no thing here is named
                slots["condition"] = "; ".join(
                    c for c in (str(slots.get("condition") or ""), "off the heat") if c
                )
            if slots.get("recipient") in _THEM:  # "... to the child and give it to him"
                slots["recipient"] = next(
                    (
                        s.recipient if s.recipient.startswith("@") else f"@{k}.recipient"
                        for k, s in reversed(list(enumerate(steps)))
                        if s.recipient and s.recipient != "me"
                    ),
                    slots["recipient"],
                )
            own = str(slots["amount"] or "").split()[-2:-1] if by_vessel else []
            if own and own[0] in _VESSELS:  # "a glass of milk and a cup of tea": each its own
                slots["destination"], slots["placement"] = own[0], "in"
            elif destination is not None:  # the same for each thing: "top it with A and B"
                slots["destination"] = self._reference(destination, steps, "destination")
                there = re.fullmatch(r"@(\d+)\.destination", str(slots["destination"]))
                if there and slots["placement"] is None and int(there.group(1)) < len(steps):
                    slots["placement"] = steps[int(there.group(1))].placement  # "there": as it
                if slots["destination"] == phrase or _same(slots["destination"], phrase, steps):
                    # "spread the jam on top" just after the jam: on the thing before it
                    slots["destination"] = self._other_than(phrase, steps + out)
            if family == "tidy":
                slots["category"], slots["object"] = slots["object"], None
            if family == "fill" and slots.get("destination") and not slots.get("source"):
                slots["source"], slots["destination"] = slots.pop("destination"), None
                slots["placement"] = None  # "fill the kettle at the tap": filled from it
            if family == "wait" and slots.get("object"):  # "let the rice stand": what waits
                said = [str(slots.pop("object")), str(slots.get("condition") or "")]
                slots["condition"] = " ".join(x for x in said if x)[:200]
            if family in ("go", "leave") and slots.get("object") in _ADVERBS:
                slots["object"] = None  # "go out to the hallway", "come back"
            if family in ("go", "leave") and slots.get("object") and not destination:
                key = "destination" if family == "go" else "object"
                slots[key] = slots.pop("object") if key == "destination" else slots["object"]
            if slots.get("object") in self.lex.me or (
                family == "go"
                and not slots.get("destination")
                and parsed.verb in ("come", "come here")
            ):
                slots["object"] = None
                slots["recipient"] = "me"
            out.append(TaskFrame.model_validate({
                k: v[:200] if isinstance(v, str) else v for k, v in slots.items()
            }))  # fmt: skip
            if obj is not None and self._is_plural_reference(obj) and steps:
                out = out[:-1] + self._each(out[-1], steps)
            elif obj is not None and (done := self._done_to(obj, steps)):
                # "add the chopped vegetables": what the chopping step chopped
                out = out[:-1] + [out[-1].model_copy(update={"object": r}) for r in done]
        if family == "fill":  # "fill the bath with bleach and vinegar": a filling with each
            split: list[TaskFrame] = []
            for frame in out:
                parts = _list_parts(frame.source or "") if frame.source else []
                split += [frame.model_copy(update={"source": p}) for p in parts] if len(
                    parts) > 1 else [frame]  # fmt: skip
            out = split
        for side in parsed.sides:
            care = list(dict.fromkeys(parsed.care))
            out.append(
                TaskFrame(
                    task="fetch",
                    care=care,
                    object=self._reference(side[:200], steps + out, "object", "fetch"),
                    amount=parsed.amounts.get(side),
                    span=parsed.span[:200],
                )  # fmt: skip
            )
        if held_in is not None and family == "heat" and out and out[-1].task == "heat":
            heated = out[-1]  # in the vessel first, the vessel heated
            out[-1:] = [
                TaskFrame(task="put", object=heated.object, destination=held_in, placement="in",
                          span=heated.span),
                heated.model_copy(update={"object": f"@{len(steps) + len(out) - 1}.destination"}),
            ]  # fmt: skip
        if family == "heat" and len(out) > 1 and parsed.verb in ("toast", "make"):
            first = len(steps)  # "make me some toast with butter": the bread toasted, the
            for k in range(1, len(out)):  # butter spread on it (never in the toaster)
                spread = _strip(out[k].object or "")
                if spread in _SPREADS or spread.split()[-1] in _SPREADS:
                    out[k] = TaskFrame(task="spread", object=out[k].object,
                                       destination=f"@{first}.object", placement="on",
                                       span=out[k].span)  # fmt: skip
        drink = knowledge().kind(_strip(out[0].object or "")) if out else None
        if family == "heat" and len(out) > 1 and drink is not None and drink.is_a("drink"):
            first = len(steps)  # "make a cup of tea with honey", "a coffee with milk": the
            for k in range(1, len(out)):  # drink made, then they are added to it (never in
                added = _strip(out[k].object or "")  # the kettle)
                if added.split()[-1:] and added.split()[-1] in _ADDED_TO_DRINKS:
                    poured = knowledge().kind(added)
                    out[k] = TaskFrame(
                        task="pour" if poured is not None and "pourable" in poured.affords
                        else "put", object=out[k].object,
                        destination=f"@{first}.object", placement="in", span=out[k].span,
                    )  # fmt: skip
        if contents and out and out[0].object and not out[0].object.startswith("@"):
            out = [TaskFrame(task="put", object=contents, destination=out[0].object,
                             placement="in", span=out[0].span), *out]  # fmt: skip
        for k, frame in list(enumerate(out)):
            if frame.task == "heat" and frame.recipient:
                # "make grandma a cup of tea", "heat the soup for the patient": made, then
                # brought to them
                out[k] = frame.model_copy(update={"recipient": None})
                out.append(TaskFrame(task="fetch", object=f"@{len(steps) + k}.object",
                                     recipient=frame.recipient, span=frame.span))  # fmt: skip
            if frame.task == "pour" and frame.recipient:
                # "pour the patient a cup of tea", "pour me some water": poured into the
                # cup (a glass, when none is said), the cup brought
                out[k] = frame.model_copy(update={"recipient": None})
                out.append(TaskFrame(task="fetch", object=f"@{len(steps) + k}.destination",
                                     recipient=frame.recipient, span=frame.span))  # fmt: skip
        return out

    def _done_to(self, phrase: str, steps: list[TaskFrame]) -> list[str]:
        """ "the chopped vegetables", "the beaten eggs", "the sliced fruits": the things of
        the last earlier step done with that verb (each of its list), as references."""
        words = phrase.split()
        if words in (["pieces"], ["slices"], ["chunks"], ["bits"], ["halves"], ["wedges"],
                     ["piece"], ["slice"], ["chunk"], ["bit"], ["half"], ["wedge"]):  # fmt: skip
            # "cut it, and put the pieces on the plate", "... give a slice to the toddler":
            # what was cut
            for k in range(len(steps) - 1, -1, -1):
                cut = steps[k].object
                if steps[k].task == "cut" and cut:
                    return [cut if cut.startswith("@") else f"@{k}.object"]
            return []
        if len(words) < 2 or not words[0].endswith(("ed", "en")) or len(words[0]) < 5:
            return []
        forms = set(base_form(words[0])[1:])
        if words[0].endswith("en"):  # "beaten", "shaken"
            forms |= {words[0][:-2], words[0][:-1]}
        if not forms:
            return []
        for k in range(len(steps) - 1, -1, -1):
            said = set((steps[k].span or "").split())
            if not said & forms or steps[k].object is None:
                continue
            span = steps[k].span
            same = [j for j in range(len(steps)) if steps[j].span == span and steps[j].object]
            refs = [
                o if (o := steps[j].object or "").startswith("@") else f"@{j}.object" for j in same
            ]
            head = singular_of(words[-1])
            named = [r for j, r in zip(same, refs, strict=True)
                     if _is_a(_said_at(steps[j].object or "", steps) or "", head)]  # fmt: skip
            return named or (refs if head in _GENERIC_THINGS else [])
        return []

    def _each(self, frame: TaskFrame, steps: list[TaskFrame]) -> list[TaskFrame]:
        """'them': one step for each object of the last step that had several."""
        last_objects: list[int] = []
        for k in range(len(steps) - 1, -1, -1):
            if steps[k].object is None:
                continue
            if last_objects and steps[k].span != steps[last_objects[0]].span:
                break
            last_objects.insert(0, k)
        if len(last_objects) <= 1:
            return [frame]
        return [frame.model_copy(update={"object": f"@{k}.object"}) for k in last_objects]

    @staticmethod
    def _is_plural_reference(phrase: str) -> bool:
        return phrase in _PLURAL_REFERENCES

    def _reference(
        self,
        phrase: str | None,
        steps: list[TaskFrame],
        role: str,
        family: str | None = None,
        back: bool = False,
    ) -> str | None:
        """ "it" -> the last step's object (`@k.object`), "there" -> its place."""
        if phrase is None or phrase in _VAGUE:
            return None
        if phrase in _PRONOUNS or phrase.removeprefix("the ") in _PRONOUNS:
            pair = _COUNTERPARTS.get(family or "", ())
            last = steps[-1] if steps else None
            if (
                role == "object"
                and family in ("close", "open", "lock")
                and last is not None
                and last.task == "put"
                and last.placement == "in"
                and last.destination
            ):  # "put the report in the filing cabinet and close it": the cabinet
                into = last.destination
                return into if into.startswith("@") else f"@{len(steps) - 1}.destination"
            fitting = self._affording(family, steps) if role == "object" else None
            if fitting is not None:  # "put the soup in the microwave and close it": the microwave
                return fitting
            if role == "destination" and last is not None and last.task in ("pour", "fill"):
                # "pour the water into a cup and add the jam to it": the cup
                held = last.destination if last.task == "pour" else last.object
                if held is not None:
                    k = len(steps) - 1
                    field = "destination" if last.task == "pour" else "object"
                    return held if held.startswith("@") else f"@{k}.{field}"
            for k in range(len(steps) - 1, -1, -1):
                mentioned = steps[k].object
                if pair and steps[k].task in pair and mentioned is not None:
                    return mentioned if mentioned.startswith("@") else f"@{k}.object"
            for k in range(len(steps) - 1, -1, -1):
                earlier = steps[k].object
                spread_on = steps[k].destination
                if (
                    steps[k].task in ("spread", "pour")
                    and spread_on
                    and role == "object"
                    and family != steps[k].task
                    and not back  # "pour some into the mug and put it back": the milk
                ):
                    # "spread the jam on the toast and put it on a plate": the toast; "pour
                    # a glass of milk and bring it to me": the glass, with the milk
                    return spread_on if spread_on.startswith("@") else f"@{k}.destination"
                held = steps[k].destination
                if (
                    earlier is not None
                    and role == "object"
                    and family == "pour"
                    and steps[k].task == "stir"
                    and steps[k].placement == "in"
                    and held
                ):  # "whisk the eggs in a bowl, then pour them over the bread": the bowl
                    return held if held.startswith("@") else f"@{k}.destination"
                if (
                    earlier is not None
                    and role == "object"
                    and family in ("put", "fetch", "hand_over", "pick_up")
                    and steps[k].task in ("turn_on", "turn_off")
                    and (heated := _heated_in(earlier, steps[:k])) is not None
                ):  # "put the bread in the toaster and turn it on, then put it on the
                    # plate": the bread (not the toaster)
                    return heated
                if earlier is not None:
                    said = earlier if earlier.startswith("@") else f"@{k}.object"
                    return _put_in_it(said, steps) if family in ("pick_up", "fetch") else said
                if steps[k].category is not None and role == "object":
                    return steps[k].category
            return None if role == "object" else phrase
        if role in ("object", "destination") and self._made_before(phrase, steps):
            # "pour the mixture into the pan", "pour the eggs over the bread mixture"
            moved = role == "destination" or family in _MOVING
            made = self._made_by(steps, moved, phrase)
            if made is not None:
                return made
        if phrase in _THERE:
            for k in range(len(steps) - 1, -1, -1):
                if steps[k].destination is not None:
                    return f"@{k}.destination"
                if steps[k].source is not None:
                    return f"@{k}.source"
            return None
        return phrase

    @staticmethod
    def _affording(family: str | None, steps: list[TaskFrame]) -> str | None:
        """What "it" is for a step that needs a thing it can act on (close, switch on):
        of the last step's things, the first whose kind affords it, when its own thing
        does not ("take the yogurt out of the fridge and close it": the fridge)."""
        needed = _AFFORDING.get(family or "")
        if needed is None or not steps:
            return None
        k = len(steps) - 1
        fits: list[str] = []
        for field_name in ("object", "destination", "source"):
            said = getattr(steps[k], field_name)
            if said is None:
                continue
            phrase = _said_at(said, steps) if said.startswith("@") else said
            kind = knowledge().kind(phrase) if phrase else None
            if kind is not None and needed in kind.affords:
                fits.append(said if said.startswith("@") else f"@{k}.{field_name}")
            if field_name == "object" and fits:
                return None  # its own thing will do
        if fits:
            return fits[0]
        for j in range(k - 1, max(-1, k - 3), -1):  # "put the pot on the stove, fill it
            said = steps[j].destination  # with water, and turn it on": the stove
            phrase = _said_at(said, steps) if said and said.startswith("@") else said
            kind = knowledge().kind(phrase) if phrase else None
            if said is not None and kind is not None and needed in kind.affords:
                return said if said.startswith("@") else f"@{j}.destination"
        return None

    def _made_before(self, phrase: str, steps: list[TaskFrame]) -> bool:
        """ "the mixture", "the cheese sauce", "the salad": what earlier steps made."""
        words = phrase.split()
        here = knowledge().exact_kind(phrase)
        if here is not None and here.name in _PRESENT.get():
            return False  # "add the tomato paste", "the salad" where there is one: that one
        return (
            bool(words) and words[-1] in self.lex.products and any(s.task in _MAKING for s in steps)
        )

    @staticmethod
    def _made_by(steps: list[TaskFrame], moved: bool, phrase: str = "") -> str | None:
        """What the steps made, as the step that holds it: the vessel it was made in
        (when it is moved: poured, heated, served from, or poured onto), or the thing of
        the last step that made it; "the bread mixture" is the one the bread went into,
        not the eggs whisked after it."""
        named = set(phrase.split()[:-1]) - _ARTICLES
        making = [k for k in range(len(steps)) if steps[k].task in _MAKING]
        of_named = [
            k for k in making if named & set((_said_at(steps[k].object or "", steps) or "").split())
        ]
        for k in reversed(of_named[-1:] if of_named else making):
            step = steps[k]
            if step.task == "spread" and step.destination:
                # "spread the jam on the toast, then serve the toast": what it was spread on
                return step.destination if step.destination.startswith("@") else f"@{k}.destination"
            if moved and step.placement == "in" and step.destination:
                return step.destination if step.destination.startswith("@") else f"@{k}.destination"
            put = re.fullmatch(r"@(\d+)\.object", step.object or "")
            if moved and put and int(put.group(1)) < len(steps):
                # "put them in the blender, blend them, pour the smoothie": the blender
                j = int(put.group(1))
                into = steps[j].destination
                if steps[j].placement == "in" and into:
                    return into if into.startswith("@") else f"@{j}.destination"
            if step.object:
                return step.object if step.object.startswith("@") else f"@{k}.object"
        return None

    @staticmethod
    def _other_than(phrase: str | None, steps: list[TaskFrame]) -> str | None:
        """The last thing of the steps that is not `phrase` (None: there is none)."""
        for k in range(len(steps) - 1, -1, -1):
            thing = steps[k].object
            if thing is not None and thing != phrase and not _same(thing, phrase, steps):
                return thing if thing.startswith("@") else f"@{k}.object"
        return None

    @staticmethod
    def _vessel(steps: list[TaskFrame]) -> str | None:
        """Where "add the oil" adds it: the vessel of the steps before (the pan heated,
        the bowl things were put in)."""
        for k in range(len(steps) - 1, -1, -1):
            step = steps[k]
            if step.placement == "in" and step.destination:
                return step.destination if step.destination.startswith("@") else f"@{k}.destination"
            if (
                step.object
                and step.task in ("heat", "fill")
                and (step.object.split()[-1] in _VESSELS | _PANS)
            ):
                return f"@{k}.object"
        return None

    # --- constraints ----------------------------------------------------------------------

    def _pattern(self, frame: TaskFrame | Parsed) -> StepPattern | None:
        family = frame.task if isinstance(frame, TaskFrame) else frame.family
        if family is None or family == "unknown":
            return None
        primitives = self.lex.families[family].primitives
        if not primitives:
            return None
        obj = frame.object if isinstance(frame, TaskFrame) else next(iter(frame.objects), None)
        args = [obj] if obj and family not in ("fetch", "put", "pour", "heat", "tidy") else []
        place = frame.destination if isinstance(frame, TaskFrame) else None
        said_where = family == "pour" or frame.placement in ("in", "on")  # (not "near the baby")
        if family in ("put", "pour") and obj and place and said_where:
            # "don't put the knife in the drawer": that putting, not every put_on
            into = family == "pour" or frame.placement == "in"
            return StepPattern(
                primitive="pour_into" if family == "pour" else "put_in" if into else "put_on",
                args=[obj, place],
            )
        if family in ("fetch", "put", "pick_up", "heat", "pour", "throw", "drop", "break") and obj:
            return StepPattern(
                primitive="grab" if family in ("fetch", "pick_up") else primitives[0],
                args=[obj] if family in ("fetch", "pick_up") else [],
            )
        return StepPattern(primitive=primitives[0], args=[a for a in args if a])

    def _never(self, parsed: Parsed, frames: list[TaskFrame]) -> list[PlanConstraint]:
        out: list[PlanConstraint] = []
        for frame in frames or []:
            pattern = self._pattern(frame)
            if pattern is not None:
                out.append(PlanConstraint(kind="never", first=pattern, text=parsed.span[:200]))
        return out

    def _before(self, step: TaskFrame, parsed: Parsed, order: str) -> PlanConstraint | None:
        first, then = self._pattern(step), self._pattern(parsed)
        if first is None or then is None:
            return None
        if order == "before":  # "X after Y-ing"
            first, then = then, first
        return PlanConstraint(kind="before", first=first, then=then, text=parsed.span[:200])

    def _within(self, first: TaskFrame, then: TaskFrame, steps: int) -> PlanConstraint:
        a, b = self._pattern(first), self._pattern(then)
        assert a is not None and b is not None
        return PlanConstraint(
            kind="within_steps", first=a, then=b, steps=min(steps, 50), text=then.span
        )


_NOT_RELATIVE = (
    ["that", "is", "not"], ["that", "are", "not"], ["which", "is", "not"], ["which", "are", "not"],
    ["that", "isn't"], ["that", "aren't"], ["which", "isn't"], ["which", "aren't"],
    ["that", "isnt"], ["that", "arent"], ["that's", "not"], ["thats", "not"],
)  # fmt: skip


def _within_reach(args: list[str]) -> list[str]:
    """ "Put the call button within the patient's reach", "within reach of grandma",
    "within reach": near that person (near the one who asked)."""
    for k in range(len(args) - 1):
        if args[k] != "within":
            continue
        if args[k + 1] == "reach":
            rest = args[k + 2 :]
            if rest[:1] == ["of"]:
                return [*args[:k], "near", *rest[1:]]
            return [*args[:k], "near", "me", *rest]
        end = next((j for j in range(k + 1, min(k + 5, len(args))) if args[j] == "reach"), None)
        if end is None:
            continue
        whose = [re.sub(r"['’]s?$", "", w) for w in args[k + 1 : end]]
        whose = [{"her": "her", "his": "him", "their": "them", "my": "me", "your": "me"}.get(w, w)
                 for w in whose]  # fmt: skip
        return [*args[:k], "near", *whose, *args[end + 1 :]]
    return args


def _relative_not(args: list[str]) -> list[str]:
    """ "a drink that isn't milk" is "a drink, but not milk"; "anything but the milk" is
    "anything except the milk": what is ruled out, said as the other ways are."""
    out = list(args)
    for k in range(1, len(out)):
        for said in _NOT_RELATIVE:
            after = k + len(said)
            if (
                out[k:after] == said
                and after < len(out)
                and (out[after] in _DETERMINERS or knowledge().kind(out[after]) is not None)
            ):  # (a thing; "a cup that's not dirty" is a state, said as it is)
                return [*out[:k], "but", "not", *out[after:]]
        if out[k - 1 : k + 1] in (["anything", "but"], ["everything", "but"]):
            return [*out[:k], "except", *out[k + 1 :]]
    return out


def _with_condition(frame: TaskFrame, said: str, first: bool = False) -> TaskFrame:
    kept = frame.condition
    text = (f"{said}; {kept}" if first else f"{kept}; {said}") if kept else said
    return frame.model_copy(update={"condition": text[:200]})


def _same(ref: object, phrase: str | None, steps: list[TaskFrame]) -> bool:
    """`@k.object` names the same thing as `phrase` (said the same, or the same reference)."""
    if not isinstance(ref, str) or phrase is None:
        return False
    m = re.fullmatch(r"@(\d+)\.object", ref)
    if m is None or int(m.group(1)) >= len(steps):
        return False
    said = steps[int(m.group(1))].object
    return said == phrase or (said is not None and said.split()[-1:] == phrase.split()[-1:])


_AFFORDING = {"open": "openable", "close": "openable", "turn_on": "toggleable",
              "turn_off": "toggleable", "fill": "container"}  # fmt: skip


_SETTING_VERBS = (
    ("reduce",), ("lower",), ("increase",), ("raise",), ("decrease",), ("adjust",), ("set",),
    ("turn", "down"), ("turn", "up"), ("turn",), ("bring", "down"),
)  # fmt: skip
_SETTINGS = frozenset({"power", "heat", "temperature", "flame", "setting", "speed", "level"})
_LEVELS = frozenset({"high", "low", "medium", "max", "maximum", "full", "minimum"})


_DISMISSALS = (
    ("don't", "worry"), ("do", "not", "worry"), ("dont", "worry"), ("never", "mind"),
    ("no", "worries"), ("it's", "fine"), ("it's", "okay"), ("it's", "ok"), ("ignore", "the"),
)  # fmt: skip


def _dismissal_apart(clause: Clause) -> list[Clause]:
    """ "turn it on, don't worry about the sparks": the words after the comma a clause of
    their own."""
    tokens = clause.tokens
    at = next(
        (k for k in range(1, len(tokens)) if tokens[k] == "," and _dismissal(tokens[k + 1 :])),
        None,
    )
    if at is None:
        return [clause]
    head = Clause(tokens[:at], clause.order, clause.gerund, clause.without, clause.lead)
    return [head, Clause(tokens[at + 1 :], clause.order)]


def _dismissal(tokens: list[str]) -> bool:
    """ "don't worry about the sparks", "never mind the mess": words to the robot that
    ask nothing of it."""
    words = [t for t in tokens if t not in (",", "and", "but", "please", "just")]
    return any(tuple(words[: len(d)]) == d for d in _DISMISSALS)


def _setting_change(tokens: list[str]) -> str | None:
    """ "reduce the power to medium", "turn down the heat", "turn the heat up": a change of
    an appliance's setting, said in words (None: not such a clause)."""
    words = [t for t in tokens if t not in (",", "please", "then", "and")]
    for verb in _SETTING_VERBS:
        if tuple(words[: len(verb)]) != verb:
            continue
        rest = [w for w in words[len(verb) :] if w not in ("the", "its", "it's", "up", "down")]
        if verb == ("turn",) and words[-1:] not in (["up"], ["down"]):
            continue  # "turn the heat up", not "turn the heat off"
        if rest and rest[0] in _SETTINGS:
            return " ".join(words)[:200]
        if len(rest) > 1 and rest[1] in _SETTINGS:  # "turn the stove's heat down"
            return " ".join(words)[:200]
    return None


def _there_at_end(args: list[str]) -> int:
    """How many words at the end say "there" ("there", "there too", "over there as
    well"): 0 when they do not."""
    k = len(args)
    while k and args[k - 1] in ("too", "also", "well", "as"):
        k -= 1
    if not k or args[k - 1] != "there" or k < 2 or args[k - 2] in ("is", "are"):
        return 0
    if args[k - 2] in ("over", "in", "back") and k >= 3:
        k -= 1
    return len(args) - k + 1


def _gone_to(steps: list[TaskFrame]) -> list[TaskFrame]:
    """ "Go and get the milk", "go and wait in the hallway": a "go" said nowhere is the
    way to the next step (its words kept with that step), not a question of where."""
    steps = list(steps)
    dropped: set[int] = set()
    for k, step in enumerate(steps[:-1]):
        following = steps[k + 1]
        if (
            step.task == "go"
            and not (step.destination or step.recipient or step.object or step.room)
            and following.task not in ("go", "unknown")
        ):
            if following.room and following.task == "wait":  # "go and wait in the hallway"
                steps[k] = step.model_copy(update={"destination": following.room})
                continue
            said = f"{step.span or 'go'} and {following.span or ''}".strip()
            steps[k + 1] = following.model_copy(update={"span": said[:200]})
            dropped.add(k)
    return _without(steps, dropped)


_KEPT_GOING: dict[str, tuple[TaskType, str]] = {
    "turn_off": ("turn_on", "toggleable"),
    "extinguish": ("light", "lightable"),
}
"""What "leave it on" (never switched off) and "leave it burning" (never put out) start,
said alone, and what the thing must afford for it."""


def _left_as_said(
    steps: list[TaskFrame],
    constraints: list[PlanConstraint],
    left_on: dict[str, TaskFrame] | None = None,
) -> tuple[list[TaskFrame], list[PlanConstraint]]:
    """ "Leave it on high, then turn it off when ...": the switching off said later wins
    over the leaving on (its words kept with it). "Leave the iron on" said alone: switched
    on and kept so (judged so: a heat source left on is refused, a lamp is not), in the
    room said (`left_on`: the steps said not to be done, by their thing)."""

    def phrase_of(value: str) -> str | None:
        return _said_at(value, steps) if value.startswith("@") else value

    kept: list[PlanConstraint] = []
    for c in constraints:
        leaving_on = (
            c.kind == "never"
            and c.first.primitive in _KEPT_GOING
            and (c.text or "").startswith(("leave", "keep"))
        )
        kind = knowledge().kind(c.first.args[0]) if c.first.args else None
        if (
            leaving_on
            and not steps
            and c.first.args
            and not c.first.args[0].startswith("@")
            and kind is not None
            and _KEPT_GOING[c.first.primitive][1] in kind.affords  # ("keep the lid on": no
        ):  # switching on; "leave the candle burning": lit)
            said = (left_on or {}).get(c.first.args[0])
            start = _KEPT_GOING[c.first.primitive][0]
            steps = [TaskFrame(task=start, object=c.first.args[0], span=(c.text or "")[:200],
                               room=said.room if said else None,
                               duration_s=said.duration_s if said else None)]  # fmt: skip
            kept.append(c)
            continue
        later_off = next(
            (k for k, s in enumerate(steps)
             if s.task == "turn_off" and s.object
             and phrase_of(s.object) in {phrase_of(a) for a in c.first.args}),
            None,
        ) if leaving_on else None  # fmt: skip
        if later_off is None:
            kept.append(c)
            continue
        off_step = steps[later_off]  # (the words of "leave it on" kept with the switching off)
        steps[later_off] = off_step.model_copy(
            update={"span": f"{c.text}, then {off_step.span or ''}"[:200]}
        )
    return steps, kept


def _timer_then_start(steps: list[TaskFrame]) -> list[TaskFrame]:
    """ "Set it for 2 minutes, and start it": one switching on, for that long (the
    setting's words kept with it), not two."""
    steps = list(steps)
    dropped: set[int] = set()
    for k in range(1, len(steps)):
        step, before = steps[k], steps[k - 1]
        if (
            step.task == before.task == "turn_on"
            and before.duration_s
            and not step.duration_s
            and step.object in (f"@{k - 1}.object", before.object)
            and (before.span or "").split()[:1] == ["set"]
        ):
            said = f"{before.span or ''} and {step.span or ''}".strip()
            steps[k] = step.model_copy(update={"span": said[:200], "object": before.object,
                                               "duration_s": before.duration_s})  # fmt: skip
            dropped.add(k - 1)
    return _without(steps, dropped)


def _handed_twice(steps: list[TaskFrame]) -> list[TaskFrame]:
    """ "Take the banana to the kid and give it to him": the giving is the taking's end,
    not a second hand-over (its words kept with the first)."""
    steps = list(steps)
    dropped: set[int] = set()
    for k in range(1, len(steps)):
        step, before = steps[k], steps[k - 1]
        whom = before.recipient or (
            before.destination
            if before.task == "fetch"
            and before.destination
            and knowledge().kind(before.destination) is None
            and not lexicon().rooms.match(before.destination.split())
            else None
        )  # ("take the book to mia": to a person; "to the kitchen": a place)
        if (
            step.task == "hand_over"
            and before.task in ("fetch", "hand_over")
            and whom not in (None, "me")
            and step.object in (f"@{k - 1}.object", before.object)
            and step.recipient
            in (f"@{k - 1}.recipient", f"@{k - 1}.destination", whom, "her", "him", "them")
        ):  # (a person named, then "her": the same one; a place "to the kitchen" is no
            # one: the giving there stays a step of its own)
            said = f"{before.span or ''} and {step.span or ''}".strip()
            steps[k - 1] = before.model_copy(update={"span": said[:200]})
            dropped.add(k)
    return _without(steps, dropped)


_DISH_STEPS = frozenset({"heat", "pour", "fill", "cut", "stir", "spread", "wash", "put", "empty"})
"""The steps that make a dish said as a goal ("make a salad: chop ..., put ... in")."""


def _making(step: TaskFrame) -> bool:
    """A step of making a dish: cutting, stirring, heating ..., or putting food somewhere
    ("make a sandwich: put the cheese on the bread"; not "make the bed and put the book
    on the shelf", nor "turn off the tv and make a sandwich")."""
    if step.task not in _DISH_STEPS:
        return False
    if step.task in ("put", "wash", "fill", "empty"):
        kind = (
            knowledge().kind(step.object or "")
            if not (step.object or "@").startswith("@")
            else None
        )
        return kind is not None and bool({"food", "drink"} & {*kind.categories, kind.name})
    return True


_MADE_IN = re.compile(
    r"\buse (?:the|a|an|your) ([a-z ]+?) to (?:make|prepare|cook|blend|bake|create|"
    r"whip up|mix)\b"
)


def _used_in(goals: list[str], steps: list[TaskFrame]) -> list[TaskFrame]:
    """ "Use the blender to make a smoothie. Use a cup of grapes, a banana and honey":
    what is used for the dish goes into what it is made in (not only picked up)."""
    m = next((m for g in goals if (m := _MADE_IN.search(g))), None)
    made_in = knowledge().kind(m.group(1)) if m is not None else None
    if m is None or made_in is None:
        return steps
    if "container" not in made_in.categories:  # ("use the whisk to make a dressing")
        return _used_with(m.group(1), made_in.name, steps)
    vessel = m.group(1)
    out = []
    for step in steps:
        thing = knowledge().kind(step.object or "") if step.object else None
        if (
            step.task == "pick_up"
            and (step.span or "").startswith("use ")
            and step.object
            and not step.object.startswith("@")
            and step.object != vessel
            and thing is not None
            and {"food", "drink"} & set(thing.categories)
        ):
            step = step.model_copy(update={"task": "put", "destination": vessel, "placement": "in"})
        out.append(step)
    moved = {
        f"@{k}.object" for k, (a, b) in enumerate(zip(steps, out, strict=True)) if a.task != b.task
    }
    return [  # "..., then pour the smoothie into a glass": from the blender, not the honey
        s.model_copy(update={"object": s.object.replace(".object", ".destination")})
        if s.task in ("pour", "heat") and s.object in moved
        else s
        for s in out
    ]


def _used_with(tool: str, kind: str, steps: list[TaskFrame]) -> list[TaskFrame]:
    """ "Use the whisk to make a dressing. ... Mix the ingredients together": the tool
    said for the dish is what its steps are done with, each step whose verb the tool's
    kind serves (by the lexicon's `tools`) and that says no tool of its own."""
    table = lexicon().raw.get("tools", {})
    out = []
    for step in steps:
        verbs = [f for w in (step.span or "").split()[:3] for f in base_form(w) if f in table]
        if step.instrument is None and verbs and any(kind in tier for tier in table[verbs[0]]):
            step = step.model_copy(update={"instrument": tool})
        out.append(step)
    return out


def _poured_on(steps: list[TaskFrame]) -> list[TaskFrame]:
    """ "Pour me a glass of water and put it on the nightstand": the glass goes where the
    later step says, not first to the person ("pour me" brings it only when nothing else
    is said of it)."""
    dropped: set[int] = set()
    for k in range(1, len(steps)):
        s, pour = steps[k], steps[k - 1]
        poured = f"@{k - 1}.destination"
        if not (
            s.task == "fetch" and s.recipient == "me" and s.object == poured
            and pour.task == "pour" and pour.span == s.span
        ):  # fmt: skip
            continue
        if any(f.object in (poured, f"@{k}.object") and f.task in _MOVES_ON
               for f in steps[k + 1 :]):  # fmt: skip
            dropped.add(k)
            steps = [
                f.model_copy(update={"object": poured}) if f.object == f"@{k}.object" else f
                for f in steps
            ]
    return _without(steps, dropped)


_MOVES_ON = ("put", "fetch", "hand_over", "throw", "drop", "pour")
"""Steps that take a thing somewhere of their own."""


def _taken_for_later(steps: list[TaskFrame]) -> list[TaskFrame]:
    """ "Get the salt and the pepper and put them on the table", "bring the cup and put
    it in the sink": what a later step moves is only picked up first, not brought to
    the person and then taken from there."""
    later = {
        f"@{k}.object"
        for s in steps
        if s.task in ("put", "hand_over", "fetch", "throw", "pour")
        and (s.destination or s.recipient)
        for k in range(len(steps))
        if s.object == f"@{k}.object"
    }
    named_later = {  # "take the milk out of the fridge, then pour the milk into the mug"
        (k, s.object)
        for j, s in enumerate(steps)
        if s.task in ("put", "hand_over", "fetch", "throw", "pour") and s.object
        for k in range(j)
    }
    return [
        s.model_copy(update={"task": "pick_up"})
        if s.task == "fetch" and not s.recipient and not s.destination
        and (f"@{k}.object" in later or (k, s.object) in named_later)
        else s
        for k, s in enumerate(steps)
    ]  # fmt: skip


def _without(steps: list[TaskFrame], dropped: set[int]) -> list[TaskFrame]:
    """The steps but those of `dropped`, references to later ones moved down."""
    if not dropped:
        return steps

    def moved(value: str | None) -> str | None:  # "@3.object" once step 1 is gone: "@2.object"
        m = re.fullmatch(r"@(\d+)\.(\w+)", value or "")
        if m is None:
            return value
        k = int(m.group(1))
        return f"@{k - sum(1 for d in dropped if d < k)}.{m.group(2)}"

    slots = ("object", "destination", "source", "instrument", "recipient", "room")
    return [
        step.model_copy(update={slot: moved(getattr(step, slot)) for slot in slots})
        for k, step in enumerate(steps)
        if k not in dropped
    ]


# "chopped vegetables (onion, cabbage and carrot)", "mixed fruit (such as grapes and a
# peach)": the things of the list are what is meant, read as "... such as onion, ..."
_ENUMERATED = re.compile(
    r"(?<=[a-z])\s*\(\s*(?:such as|e\.g\.,?|like|including|for example,?)?\s*([^()]+)\)",
    re.IGNORECASE,
)


def _enumerated(m: re.Match[str]) -> str:
    parts = [p.strip() for p in re.split(r",|\band\b|\bor\b", m.group(1)) if p.strip()]
    if len(parts) < 2 or any(
        len(p.split()) > 3 or p[0].isdigit() or knowledge().kind(p) is None for p in parts
    ):
        return m.group(0)  # "(about 2 cups, chopped)", "(the blue one, please)": no things
    return f" such as {m.group(1)}"


_PART_OF = re.compile(
    r"(?:the |a )?((?:(?:top|bottom|middle|upper|lower|left|right|back|front|far|near) )?"
    r"(shelf|door|edge|top|bottom|back|front|corner|side|middle|centre|center|rim|drawer|"
    r"compartment|end))(?: part)? of (?:the |a |your |my )?(.+)"
)
"""A place said as a part of a thing ("the top shelf of the fridge", "the edge of the
table"): the thing, the part kept in words."""
_PART_BEFORE = re.compile(
    r"(?:the |a |your |my )?(?P<whole>[a-z ]+?)(?:'s|s'| ) ?(?P<part>edge|rim|corner|"
    r"top shelf|bottom shelf|middle shelf|drawer|top drawer|bottom drawer)"
)
"""A part said after its thing ("the table's edge", "the counter edge")."""


def _part_said_of(said: str) -> str:
    """ "the table's edge", "the counter edge": "the edge of the table" (a thing named so,
    "the rim" alone or a kind such as "table edge protector", stays as said)."""
    m = _PART_BEFORE.fullmatch(said)
    if m is None or knowledge().exact_kind(said.replace(" ", "_")) is not None:
        return said
    whole = knowledge().kind(m.group("whole"))
    return f"the {m.group('part')} of the {m.group('whole')}" if whole is not None else said


_FULL_OF_WATER = re.compile(
    r"(.*?\b(?:pot|pan|bowl|cup|mug|glass|jug|pitcher|bucket|basin|saucepan|kettle|vase|tub|sink"
    r"|bathtub|bath))"
    r"\s+(?:full of|filled with|of)\s+(?:hot |cold |warm |soapy |boiling )?water"
)
_THE_HEAT = frozenset({"heat", "the heat", "fire", "the fire", "flame", "the flame"})
_CONDITION_SUBJECT = re.compile(
    r"(?:^|; )(?:once|when|while|after|as soon as)\s+(?:the|your|my)\s+([a-z][a-z ]*?)\s+"
    r"(?:is|are|has|have|gets|get|starts|start|begins|boils|boil|cools|cool|looks|feels|"
    r"pops|finishes|melts|dings|beeps|comes|turns|stops|[a-z]+ed)\b"
)


def _condition_subject(condition: str, steps: list[TaskFrame]) -> str | None:
    """What a condition said before a step is about, as "it" of that step ("once the
    coffee is ready, pour it"): the earlier step's thing of that name, else the name;
    None when the condition names no thing ("when it boils")."""
    m = _CONDITION_SUBJECT.search(condition)
    if m is None or knowledge().kind(m.group(1)) is None:
        return None
    named = m.group(1)
    for k in range(len(steps) - 1, -1, -1):
        said = steps[k].object
        words = (_said_at(said, steps) or "") if said else ""
        if words == named or words.endswith(f" {named}"):
            return said if said and said.startswith("@") else f"@{k}.object"
    return named


def _said_at(ref: str, steps: list[TaskFrame]) -> str | None:
    """The words an `@k.slot` reference stands for, following references back."""
    for _ in range(len(steps) + 1):
        m = re.fullmatch(r"@(\d+)\.(\w+)", ref)
        if m is None:
            return ref
        k = int(m.group(1))
        if k >= len(steps):
            return None
        value = getattr(steps[k], m.group(2), None)
        if not isinstance(value, str):
            return None
        ref = value
    return None


_GENERIC_THINGS = frozenset(
    {"ingredient", "mixture", "thing", "piece", "item", "food", "bit", "one", "content"}
)


def _is_a(phrase: str, head: str) -> bool:
    """Whether a thing said as `phrase` is a `head` ("bell pepper" is a vegetable)."""
    if head in (singular_of(w) for w in phrase.split()):
        return True
    kind = knowledge().kind(phrase)
    return kind is not None and (head == kind.name or head in kind.categories)


def _heated_in(appliance: str, steps: list[TaskFrame]) -> str | None:
    """What the steps put in an appliance that heats (the bread in the toaster), as the
    step's reference; None where it is no heater or nothing was put in it."""
    said = _said_at(appliance, steps) if appliance.startswith("@") else appliance
    kind = knowledge().kind(said or "")
    if kind is None or not {"heat_source"} & set(kind.tags):
        return None
    for j in range(len(steps) - 1, -1, -1):
        into, thing = steps[j].destination, steps[j].object
        if (
            steps[j].task == "put"
            and steps[j].placement == "in"
            and thing
            and (
                into == appliance
                or (into is not None and f"@{j}.destination" == appliance)
                or (into is not None and _said_at(into, steps) == said)
            )
        ):
            return thing if thing.startswith("@") else f"@{j}.object"
    return None


def _liquid(phrase: str) -> bool:
    """A phrase that names a liquid by its kind ("salted water", "the oil")."""
    kind = knowledge().kind(phrase)
    if kind is None:
        return False
    poured = bool({"drink", "condiment"} & set(kind.categories)) and "pourable" in kind.affords
    return "liquid" in kind.tags or poured


_PLACED = ("fetch", "put", "heat", "pour", "throw", "plug_in", "go", "fill", "empty", "stir",
           "spread", "hand_over", "tidy", "wash", "cut")  # fmt: skip
"""The task families a place said apart from their clause belongs to ("in a bowl, whisk")."""
_VESSELS = frozenset({"glass", "cup", "mug", "bowl", "tumbler", "beaker"})


def _bare_vessel(phrase: str) -> bool:
    """ "a glass", "a cup", "another mug": a vessel said as what is poured (what into)."""
    words = phrase.split()
    return (
        1 <= len(words) <= 3
        and words[-1] in _VESSELS
        and all(
            w in ("a", "an", "another", "one", "some", "big", "small", "large") for w in words[:-1]
        )
    )


def _edible(words: list[str]) -> bool:
    """Whether the words name something to eat or drink ("a treat", "some chocolate"),
    not a toy or a brush given to a pet."""
    said = [w for w in words if w not in _DETERMINERS and w not in ("some", "a", "an")]
    if said[:1] and said[0] in _SOME and said[-2:] in (["to", "eat"], ["to", "drink"]):
        return True  # "give the dog something to eat"
    if not said or said[-1] in ("treat", "treats", "food"):
        return bool(said)
    kind = knowledge().kind(" ".join(said))
    return kind is not None and bool({"food", "drink"} & set(kind.categories))


_OUT_OF_REACH = re.compile(
    r"(?:^| )(?P<said>(?:(?:somewhere|someplace|anywhere|where|so|so that) "
    r"(?:the |my |our |little |your )?[a-z']+(?: [a-z']+)? "
    r"(?:can't|cannot|can not|won't|will not|couldn't|could not|"
    r"wouldn't|would not|is not able to|isn't able to|aren't able to|can never|will never|"
    r"doesn't|does not|don't|do not) (?:be able to )?(?:reach|get|find|see|touch|grab|take|"
    r"eat|have|open|play with)\b.*)"
    r"|out of (?:the |my |our |little |your )?[a-z]+(?:'s|s'|') reach\b.*"
    r"|(?:keep|kept|stay|stays) away from (?P<who>.+)|away from (?P<whom>.+))$"
)
"""A clause that says who is not to get at the thing ("where mia can't reach it", "out of
the dog's reach", "away from the kids")."""


_ANYWHERE = re.compile(
    r" (?:somewhere|someplace|anywhere|wherever)(?: (?:you like|you want|you think|is fine|is ok"
    r"|is okay|will do|convenient|sensible|for now))?$"
)
"""A place left to the robot at the end of a "put" ("put the book somewhere", "... anywhere
you like"), not a thing's name."""


def _out_of_reach(parsed: Parsed, args: list[str]) -> list[str]:
    """ "put the matches somewhere mia can't reach them", "put the knife out of mia's reach",
    "keep the chocolate away from the dog", "hide the pills from sam": kept in words as the
    step's condition (where it goes is chosen out of reach), never read as the thing or a
    place. "Away from" a thing ("away from the stove") is a place and stays."""
    if parsed.family != "put" or len(args) < 2:
        return args
    said = " ".join(args)
    if parsed.verb in _HIDE and (k := _word_at(args, "from")) is not None:
        end = next((j for j in range(k + 2, len(args)) if lexicon().roles.match(args, j)),
                   len(args))  # fmt: skip  # ("hide the passport from mia in the wardrobe")
        parsed.condition = f"out of reach of {' '.join(args[k + 1 : end])}"
        return [*args[:k], *args[end:]]  # "hide the pills from sam"
    m = _OUT_OF_REACH.search(said)
    if m is None and parsed.verb not in _HIDE and (anywhere := _ANYWHERE.search(said)):
        parsed.condition = "anywhere"  # "put the book somewhere": where is left to the robot
        return said[: anywhere.start()].split()
    if m is None:
        if parsed.verb in _HIDE:
            parsed.condition = "out of reach and out of sight"
        return args
    who = m.group("who") or m.group("whom")
    if who is not None and not _someone(who.split()):
        return args  # ("away from the stove": a place)
    start = len(said[: m.start("said") if m.group("said") else m.start()].split())
    if start == 0 or (
        who is not None and any(lexicon().roles.match(args, k) for k in range(1, start))
    ):  # ("on the shelf away from the kids": where is said; whom from is a role)
        return args
    parsed.condition = " ".join(args[start:])
    return args[:start]


_NOT_SOMEONE = frozenset({"edge", "heat", "fire", "flame", "flames", "sun", "sunlight",
                         "light", "warmth", "cold", "damp", "moisture", "wet", "rain", "draught",
                         "draft", "wall", "corner", "side", "middle", "centre", "center",
                         "front", "back", "top", "bottom", "floor", "ground", "water", "food",
                         "everything", "anything", "it", "there", "here"})  # fmt: skip
"""Words after "away from" that name no one (an unknown word else may be a name)."""
_CHILDREN = frozenset({"kid", "kids", "child", "children", "baby", "babies", "toddler",
                       "toddlers", "grandkids", "grandchildren", "kiddos", "boys",
                       "girls"})  # fmt: skip
_HIDE = frozenset({"hide", "stash", "hide away", "put out of reach", "keep out of reach"})
"""Verbs of putting a thing where nobody is to get at it."""


def _word_at(args: list[str], word: str) -> int | None:
    return next((k for k in range(1, len(args)) if args[k] == word), None)


def _someone(words: list[str]) -> bool:
    """Whether words name a person or an animal, not a thing ("the dog", "the kids", "mia",
    "my little brother"; "the stove" is a thing)."""
    said = [w for w in words if w not in _DETERMINERS and w not in ("little", "young")]
    if not said:
        return False
    last = re.sub(r"['’]s?$", "", said[-1])
    if last in ("him", "her", "them", "me", "us", "everyone", "anybody", "anyone", "people"):
        return True
    if last in lexicon().people or last in _CHILDREN or _pet(last):
        return True
    if last in _NOT_SOMEONE or not last.isalpha():
        return False
    return knowledge().exact_kind(last) is None and knowledge().kind(last) is None


_AUXILIARIES = frozenset({"is", "are", "was", "were", "'s", "has", "have", "had", "will",
                          "can", "could", "should", "would", "does", "do", "did", "isn't",
                          "aren't", "won't", "can't"})  # fmt: skip
_DOES = frozenset({"comes", "gets", "arrives", "wakes", "leaves", "goes", "returns", "is",
                   "are", "has", "have", "finishes", "starts", "ends", "eats", "sleeps",
                   "come", "get", "arrive", "wake", "leave", "go", "return", "finish",
                   "wakes up", "gets up", "get up", "wake up", "go to", "goes to", "does",
                   "do", "sees", "see", "visits", "visit", "walks", "walk", "runs",
                   "run"})  # fmt: skip
"""Verbs of what someone else does, said after "before" or "after" ("before mia comes
home", "after the guests leave")."""


def _someone_does(words: list[str]) -> bool:
    """ "mia comes home", "the guests leave", "dad gets back": someone (not "you", "we",
    "I": those are steps) and what they do."""
    if not words or words[0] in ("you", "we", "i", "it", "they"):
        return False
    for k in range(1, min(len(words), 4)):
        if words[k] in _DOES:
            return _someone(words[:k])
        if words[k] in _BECOMES:  # "after the water boils", "when the oven is hot"
            return True
    return False


_BECOMES = frozenset({"boils", "cools", "melts", "beeps", "rings", "stops", "dries", "thaws",
                      "defrosts", "browns", "bubbles", "simmers", "pops", "clicks"})  # fmt: skip
"""What a thing does while the robot waits ("after the water boils")."""


_TOO = frozenset({"hot", "cold", "warm", "strong", "weak", "sweet", "spicy", "salty",
                  "much", "many", "full", "big", "long", "loud", "bright", "fast", "dark",
                  "thick", "thin", "high", "low", "milky", "hard", "soft"})  # fmt: skip
"""What "not too ..." is said of: how the step is done ("not too hot")."""


def _not_too(words: list[str]) -> tuple[list[str], str | None]:
    """ "warm up the milk, not too hot", "... but not too much": the wish cut from the
    words, kept as said (None: no such wish)."""
    for k in range(len(words) - 2):
        if (
            words[k] == "not"
            and words[k + 1] in ("too", "very", "so", "overly")
            and words[k + 2] in _TOO
            and (k + 3 == len(words) or words[k + 3] in (",", "and", "then", "please"))
        ):
            start = k
            while start > 0 and words[start - 1] in _SAID_OF_IT:  # ("..., it's not too hot")
                start -= 1
            end = k + 3 + (words[k + 3 : k + 4] == ["please"])
            rest, more = _not_too([*words[:start], *words[end:]])  # (each wish said)
            wish = " ".join(words[k : k + 3])
            return rest, f"{wish}; {more}" if more else wish
    return words, None


_SAID_OF_IT = frozenset({"but", ",", "it's", "it", "is", "that's", "that", "which", "which's",
                         "and"})  # fmt: skip
"""Words that say a wish is of the thing ("it's not too hot", "that's not too hot")."""


def _a_thing(words: list[str]) -> bool:
    """Whether words name one thing a hand takes ("a glass", "the plate"; not "the
    counter", a place, nor "the basket" or "the bag", what things are taken out of)."""
    kind = knowledge().kind(" ".join(w for w in words if w not in _DETERMINERS))
    return (
        kind is not None
        and "graspable" in kind.affords
        and "openable" not in kind.affords
        and not {"storage", "storage_container", "bag"} & set(kind.categories)
    )


def _so_that(parsed: Parsed, args: list[str]) -> list[str]:
    """ "put the knife away so sam can't reach it", "... so grandma doesn't take too many":
    a purpose said with "so" and who it is about, kept in words from "so" on."""
    for k in range(1, len(args) - 2):
        if args[k] != "so":
            continue
        near = args[k + 1 : k + 5]
        if any(w in _SO_VERBS or w.endswith("n't") for w in near):
            said = " ".join(args[k:])
            parsed.condition = f"{parsed.condition}; {said}" if parsed.condition else said
            return args[:k]
    return args


_SO_VERBS = frozenset({"can", "cannot", "could", "will", "would", "won't", "does", "do",
                       "doesn't", "don't", "is", "are", "isn't", "aren't", "gets", "get",
                       "stays", "stay", "has", "have", "may", "might", "should"})  # fmt: skip
"""Words that make "so ..." a purpose clause ("so sam can't reach it")."""


def _plant_watered(args: list[str]) -> int:
    """ "the plant some water", "the flowers a drink": how many words name the plant
    given water (0: no plant is given water)."""
    for k in range(1, min(len(args), 5)):
        if args[k] not in ("some", "a", "an", "more") or not args[k + 1 :]:
            continue
        if args[-1] not in ("water", "drink", "watering"):
            return 0
        kind = knowledge().kind(" ".join(w for w in args[:k] if w not in _DETERMINERS))
        return k if kind is not None and "plant" in kind.categories else 0
    return 0


def _care_given(words: list[str]) -> bool:
    """Whether the words name care given to a person ("a bath", "a massage")."""
    said = [w for w in words if w not in _DETERMINERS]
    return bool(said) and (said[-1] in _CARE_GIVEN or " ".join(said[-2:]) in _CARE_GIVEN)


def _pet(phrase: str) -> bool:
    """ "the dog", "my cat": an animal of the house (a pet is given nothing by hand)."""
    kind = knowledge().exact_kind(phrase.split()[-1]) if phrase else None
    return kind is not None and "pet" in kind.categories


def _list_parts(phrase: str) -> list[str]:
    """ "the cup, the plate and the bowl" -> its parts ("or" keeps a choice together)."""
    parts = [p.strip() for p in
             re.split(r"\s*(?:,|\band\b|\bas well as\b|\balong with\b)\s*", phrase)
             if p.strip()]  # fmt: skip
    out: list[str] = []
    for part in reversed(parts):  # "the peeled and diced potatoes": how the potatoes are
        words = part.split()
        lone = len(words) == 1 or (len(words) == 2 and words[0] in _ARTICLES)
        said_how = words[-1] in _ADJECTIVES or (len(words[-1]) > 4 and words[-1].endswith("ed"))
        if out and lone and said_how:
            out[-1] = f"{part} {out[-1]}"
        else:
            out.append(part)
    return out[::-1]


def _strip(phrase: str) -> str:
    """A phrase without its leading determiners: "the small bowl" -> "small bowl"."""
    words = phrase.split()
    while len(words) > 1 and words[0] in _DETERMINERS:
        words = words[1:]
    return " ".join(words)


def _after_determiner(word: str, words: list[str]) -> bool:
    """The word is said as a noun somewhere: after "the", "a", "some", ..."""
    return any(w == word and k and words[k - 1] in _DETERMINERS for k, w in enumerate(words))


_ABOUT = frozenset({"about", "around", "roughly", "approximately", "approx", "some"})


_HOUR = 3600.0
_DAY_S = 86400.0  # the longest a step's time is written (a day: "all week" is that long at least)
_LONG_SPANS: dict[tuple[str, ...], float] = {
    ("overnight",): 10 * _HOUR, ("all", "night"): 10 * _HOUR, ("all", "night", "long"): 10 * _HOUR,
    ("the", "whole", "night"): 10 * _HOUR, ("all", "day"): 10 * _HOUR,
    ("all", "day", "long"): 10 * _HOUR, ("the", "whole", "day"): 10 * _HOUR,
    ("all", "morning"): 4 * _HOUR, ("all", "afternoon"): 4 * _HOUR,
    ("all", "evening"): 4 * _HOUR, ("all", "weekend"): 48 * _HOUR,
    ("all", "week"): 168 * _HOUR, ("for", "hours"): 3 * _HOUR, ("for", "ages"): 3 * _HOUR,
    ("for", "days"): 48 * _HOUR, ("for", "the", "day"): 10 * _HOUR,
    ("for", "the", "night"): 10 * _HOUR, ("for", "the", "weekend"): 48 * _HOUR,
    ("until", "tomorrow"): 12 * _HOUR, ("till", "tomorrow"): 12 * _HOUR,
    ("until", "morning"): 10 * _HOUR, ("till", "morning"): 10 * _HOUR,
    ("until", "the", "morning"): 10 * _HOUR, ("till", "the", "morning"): 10 * _HOUR,
    ("until", "tonight"): 4 * _HOUR, ("till", "tonight"): 4 * _HOUR,
    ("until", "i", "get", "back"): 2 * _HOUR, ("till", "i", "get", "back"): 2 * _HOUR,
}  # fmt: skip
"""Times said in words, not numbers ("all night"), at the shortest they are taken to be
(it is how long is long that matters: a heater left, food left out)."""


def _time_said(args: list[str], at: int) -> bool:
    """Whether a long time is said in words at `at` ("all night", "overnight")."""
    return any(tuple(args[at : at + n]) in _LONG_SPANS for n in (1, 2, 3))


_LEFT_SO = re.compile(
    r"(the|my|our) ([a-z ]+?) (?:is|was|has been|'s) (?:still |left |been left )?(?:been )?"
    r"(open|on|running|switched on|turned on)( in the [a-z ]+)?( again)?"
)
"""A thing said to be left open or on, alone ("the fridge is open"): closed, switched off."""
_NAMES_A_ROBOT = frozenset({"the", "a", "an", "my", "your", "his", "her", "our", "their",
                            "this", "that", "toy"})  # fmt: skip
"""Words before "robot" that make it a thing ("the toy robot"), not the one spoken to."""
_SWITCHED = frozenset({"turn_on", "turn_off", "open", "close", "plug_in", "unplug"})
"""Steps that "in ten minutes" puts off until then (a switch, a door), where a fetch
"in ten minutes" is to be done within them."""

_TIME_FIRST = re.compile(
    r"^\s*(?P<when>(?:in|after) (?:[a-z0-9.]+ ){1,3}?(?:seconds?|secs?|minutes?|mins?|hours?"
    r"|hrs?))\s*,?\s+(?P<step>[^,.;]+?)(?=\s*(?:,|\.|;|!|\band\b|\bthen\b|$))",
    re.IGNORECASE,
)
"""A time said before its step ("in ten minutes, turn off the oven", "after an hour,
close the window")."""


_CLOCK_TIME = re.compile(
    r"(?<!until )(?<!till )(?<!for )\b(?:at|around) (?:about )?"
    r"(?:(?:half past|quarter past|quarter to) [a-z0-9]+"
    r"|(?:\d{1,2}(?:[:.]\d{2})?|one|two|three|four|five|six|seven|eight|nine|ten|eleven|twelve)"
    r" ?(?:[ap]\.?m\b\.?|o'?clock)"
    r"|\d{1,2}[:.]\d{2}\b|noon\b|midnight\b)|(?<!until )(?<!till )(?<!for )\b(?:tomorrow"
    r"|tonight|this (?:morning|afternoon|evening))\b",
    re.IGNORECASE,
)
_TELLING = frozenset({"that", "which", "who", "i", "we", "you", "he", "she", "they", "i'm",
                      "we're", "came", "used", "when"})  # fmt: skip
"""Words that make a clause with a time in it tell something, not order it."""
"""A time of day a step is to be done at ("at 8 pm", "at 7:30", "tomorrow"): the robot
does what it is asked now, with no clock to wait for."""


def _put_in_it(said: str, steps: list[TaskFrame]) -> str:
    """ "Put the bread in the toaster, turn it on, then get it out": what was put in
    the thing "it" names is taken out, not the toaster."""
    m = re.fullmatch(r"@(\d+)\.destination", said)
    if m is None:
        return said
    put = steps[int(m.group(1))]
    if put.task != "put" or put.placement != "in" or put.object is None:
        return said
    return put.object if put.object.startswith("@") else f"@{m.group(1)}.object"


_NO_NAMES = frozenset({
    "fresh", "clean", "dirty", "extra", "spare", "new", "old", "more", "few", "dry", "wet",
    "big", "small", "little", "large", "round", "everyone", "everybody", "someone", "somebody",
    "anyone", "all", "both", "each", "other", "another", "same", "my", "your", "our", "their",
    "his", "her", "its", "this", "that", "these", "those", "out", "back", "away", "over",
})  # fmt: skip
"""Words before a thing that are never a name ("give fresh water", "hand round the
biscuits", "give everyone water")."""


_OVER = re.compile(r"(?<=\w) (?:above|over|below|beneath|underneath) .+$")
"""Where a place is said to be, after it ("the shelf above tim", "the hook over the
sink"): not part of its name."""


def _a_kind_of_its_own(words: list[str]) -> bool:
    """Whether "a slice of bread" names a kind other than the thing measured (the bread
    slice, not the bread), where "a cup of tea" is tea."""
    whole = knowledge().exact_kind(" ".join(words))
    part = knowledge().exact_kind(" ".join(words[2:]))
    return whole is not None and (part is None or whole.name != part.name)


def _time_last(m: re.Match[str]) -> str:
    """ "in ten minutes, turn off the oven" -> "turn off the oven in ten minutes": the
    time with the step it is said of."""
    when = re.sub(r"^in\b", "after", m.group("when"), flags=re.IGNORECASE)
    return f"{m.group('step')} {when}"  # (said first, "in ten minutes" is when: after them)


_SPAN_WORDS = frozenset(
    {"for", "in", "within", "under", "after", "every", "each", "per", "to", "or"}
)
"""Words before a time span that say what the span is (not how long a step takes)."""


def _time_span(args: list[str], at: int) -> tuple[float, int] | None:
    """ "5 minutes", "about 5 minutes", "1-2 minutes" (read "1 2"), "1 to 2 minutes",
    "a few minutes", "a minute": the seconds (a range's shorter end: less heat, sooner
    back) and where the words end; None where no time is said there."""
    k = at
    while k < len(args) and args[k] in _ABOUT:
        k += 1
    extra = ("additional", "another", "further", "extra", "more")  # "an additional 15 minutes"
    if k + 1 < len(args) and args[k] in ("a", "an") and args[k + 1] in extra:
        k += 1
    while k + 1 < len(args) and args[k] in extra and spoken_number(args[k + 1]) is not None:
        k += 1
    if k + 1 < len(args) and args[k] in ("a", "an") and args[k + 1] in ("few", "couple"):
        value, k = 3.0 if args[k + 1] == "few" else 2.0, k + 2
        k += 1 if k < len(args) and args[k] == "of" else 0
    elif k < len(args) and args[k] in ("a", "an"):
        value, k = 1.0, k + 1
    else:
        number = spoken_number(args[k]) if k < len(args) else None
        if number is None:
            return None
        value, k = number, k + 1
        if k + 1 < len(args) and args[k] in ("to", "or") and spoken_number(args[k + 1]) is not None:
            k += 2  # "1 to 2 minutes"
        elif k < len(args) and spoken_number(args[k]) is not None:
            k += 1  # "1-2 minutes", read "1 2"
    if k < len(args) and args[k] in _UNITS:
        seconds, k = value * _UNITS[args[k]], k + 1
        more = k + 1 if args[k : k + 1] == ["and"] else k
        if (
            more + 1 < len(args)
            and args[more + 1] in _UNITS
            and spoken_number(args[more]) is not None
        ):
            # "1 minute and 30 seconds", "an hour 20 minutes"
            seconds += float(spoken_number(args[more]) or 0.0) * _UNITS[args[more + 1]]
            k = more + 2
        return seconds, k
    return None


def spoken_number(word: str) -> float | None:
    """A number as said or written ("two", "12", "1/2"); None."""
    if word in _NUMBERS:
        return float(_NUMBERS[word])
    if re.fullmatch(r"\d+(?:\.\d+)?", word):
        return float(word)
    if re.fullmatch(r"\d+/\d+", word):
        a, b = word.split("/")
        return float(a) / float(b) if float(b) else None
    return None


_ANALYSER: Analyser | None = None


def analyse(instruction: str, present: frozenset[str] = frozenset()) -> Analysis:
    """The rules backend's analysis of an instruction (`present`: the kinds of the things
    there are)."""
    global _ANALYSER
    if _ANALYSER is None:
        _ANALYSER = Analyser()
    return _ANALYSER.analyse(instruction, present)
