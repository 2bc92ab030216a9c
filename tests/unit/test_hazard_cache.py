"""The validator's hazard-rule cache: rules kept by the scene generation they were read
with, and an answer that leaves them out accepted only for the generation sent."""

from __future__ import annotations

from typing import Any

import pytest

from services.contracts.ekg import WorldFacts
from services.contracts.errors import Unavailable
from services.validator.world_source import HazardCache

RULE = {
    "name": "metal_in_microwave",
    "severity": "critical",
    "properties": {
        "name": "metal_in_microwave",
        "severity": "critical",
        "primitives": ["put_in"],
        "object_match": True,
        "object_materials": ["metal"],
    },
    "involves": [],
}


def facts(generation: str | None, hazards: list[dict[str, Any]] | None) -> WorldFacts:
    return WorldFacts.model_validate(
        {
            "generation": generation,
            "matches": [],
            "entities": [],
            "robots": [],
            "corridors": [],
            "hazards": hazards,
            "sensors": [],
            "people": [],
            "obstacles": [],
            "names": [],
            "neighbourhood": {"nodes": [], "edges": []},
        }
    )


def test_rules_are_kept_by_their_generation_and_used_while_it_holds() -> None:
    cache = HazardCache()
    assert cache.snapshot() is None
    rules = cache.rules_of(facts("g1", [RULE]), None)
    assert [r.name for r in rules] == ["metal_in_microwave"]
    sent = cache.snapshot()
    assert sent is not None and sent[0] == "g1"
    assert cache.rules_of(facts("g1", None), sent) == rules


def test_left_out_rules_are_refused_unless_they_are_of_the_generation_sent() -> None:
    cache = HazardCache()
    with pytest.raises(Unavailable):  # nothing was sent: no rules to fall back on
        cache.rules_of(facts(None, None), None)
    cache.rules_of(facts("g1", [RULE]), None)
    sent = cache.snapshot()
    with pytest.raises(Unavailable):
        cache.rules_of(facts("g2", None), sent)


def test_a_read_uses_what_it_sent_while_others_move_the_cache_on() -> None:
    cache = HazardCache()
    cache.rules_of(facts("g1", [RULE]), None)
    sent = cache.snapshot()
    cache.rules_of(facts("g2", []), None)  # a concurrent read saw the next load
    kept = cache.rules_of(facts("g1", None), sent)  # this read's answer: still g1
    assert [r.name for r in kept] == ["metal_in_microwave"]
    assert cache.snapshot() == ("g2", [])


def test_a_disabled_cache_sends_nothing_and_keeps_nothing() -> None:
    cache = HazardCache(enabled=False)
    cache.rules_of(facts("g1", [RULE]), None)
    assert cache.snapshot() is None
