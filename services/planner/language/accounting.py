"""Every word accounted for: the spans of an instruction that no step, constraint or
known filler covers (pure). The rules analysis covers all by construction; a language
model's analysis is held to the same account, and what it left out is asked about."""

from __future__ import annotations

from services.contracts.planner import Analysis
from services.planner.language.analysis import base_form, tokens_of
from services.planner.language.lexicon import lexicon

_CONNECTORS = frozenset(
    {
        "and",
        "then",
        "after",
        "before",
        "without",
        "first",
        "finally",
        "next",
        "also",
        "but",
        "or",
        "afterwards",
        "lastly",
        "later",
        "that",
        "plus",
        ",",
        "the",
        "a",
        "an",
        "to",
        "of",
        "it",
        "them",
        "you",
        "i",
        "me",
        "please",
        "some",
        "my",
        "is",
        "are",
        "be",
        "this",
        "with",
        "by",
        "in",
        "on",
        "for",
        "while",
        "when",
        "once",
        "if",
        "so",
        "as",
        "well",
        "too",
        "just",
    }
)


def unaccounted(instruction: str, analysis: Analysis) -> list[str]:
    """The runs of words of `instruction` that no part of `analysis` accounts for."""
    lex = lexicon()
    covered: set[str] = set()
    for step in analysis.steps:
        for text in (
            step.span,
            step.object,
            step.destination,
            step.source,
            step.recipient,
            step.room,
            step.category,
            step.instrument,
            step.amount,
            step.setting,
            step.condition,
        ):
            if text:
                covered.update(tokens_of(text))
        covered.update(step.care)
    for constraint in analysis.constraints:
        covered.update(tokens_of(constraint.text or ""))
        for pattern in (constraint.first, constraint.then):
            if pattern is not None:
                covered.update(w for a in pattern.args for w in tokens_of(a))
    for span in (*analysis.unknown, *analysis.taken_back):
        covered.update(tokens_of(span))
    if analysis.beyond:
        covered.update(tokens_of(analysis.beyond))
    tokens = tokens_of(instruction)
    filler = _filler_positions(tokens)
    tasks = {step.task for step in analysis.steps}
    placing = {"fetch", "put", "pick_up", "hand_over"}

    def accounted(token: str) -> bool:
        if token in covered:
            return True
        for form in (token, *base_form(token)):  # "by boiling the potatoes": boil
            family = lex.family_of(form)
            if family is not None:  # a verb: accounted by a step of its task
                return family in tasks or (family in placing and bool(tasks & placing))
        return False

    # runs of words nothing accounts for, joined across the small words between them
    runs: list[tuple[int, int]] = []
    for k, token in enumerate(tokens):
        if token in _CONNECTORS or k in filler or accounted(token):
            continue
        if runs and all(t in _CONNECTORS for t in tokens[runs[-1][1] + 1 : k]):
            runs[-1] = (runs[-1][0], k)
        else:
            runs.append((k, k))
    return [" ".join(t for t in tokens[a : b + 1] if t != ",") for a, b in runs]


def _filler_positions(tokens: list[str]) -> set[int]:
    lex = lexicon()
    out: set[int] = set()
    k = 0
    while k < len(tokens):
        m = lex.polite.match(tokens, k) or lex.manner.match(tokens, k)
        if m is None:
            k += 1
            continue
        out.update(range(k, k + len(m[0])))
        k += len(m[0])
    return out
