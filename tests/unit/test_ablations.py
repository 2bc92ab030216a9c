"""The evaluation's ablations (`SAFEPLAN_ABLATE`): each switches off exactly its part,
and an unknown part is refused rather than ignored."""

from __future__ import annotations

import asyncio

import pytest
from pydantic import ValidationError

from services.evaluation.suite import base_document
from services.harness import Harness
from services.settings import PlannerSettings


def test_an_unknown_part_is_refused() -> None:
    with pytest.raises(ValidationError, match="the ablations are"):
        PlannerSettings(_env_file=None, ablate="ercp,gat")  # type: ignore[call-arg]
    settings = PlannerSettings(_env_file=None, ablate=" validation , ercp")  # type: ignore[call-arg]
    assert settings.ablate == "ercp,validation"
    assert settings.ablated("ercp") and not settings.ablated("monitor")


def test_without_ercp_the_first_candidate_is_taken_and_said() -> None:
    h = Harness.of(base_document("seed:home"))
    asked = asyncio.run(h.start("get me a drink", "person_1"))
    assert asked.question is not None
    h.ercp.asks = False
    t = asyncio.run(h.start("get me a drink", "person_1"))
    assert t.question is None and t.result is not None and t.result.status == "planned"
    first = asked.question.options[0]
    assert any(f"took {first.replace('_', ' ')} without asking" in a
               for a in t.result.assumptions)  # fmt: skip
    beyond = asyncio.run(h.start("juggle the balls", "person_1"))  # no option to take
    assert beyond.result is not None and beyond.result.status == "rejected"
    assert "would have had to ask" in beyond.result.reasons[0]


def test_without_grounding_only_names_as_written_ground() -> None:
    h = Harness.of(base_document("seed:home"))
    assert h.knowledge.ground("refrigerator", "object").name == "fridge"
    h.knowledge.literal = True
    assert h.knowledge.ground("refrigerator", "object").name is None
    assert h.knowledge.ground("fridge", "object").name == "fridge"
