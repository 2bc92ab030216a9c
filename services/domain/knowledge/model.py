"""The knowledge base's files as data models (schemas in `api/schemas/knowledge-*.json`).

`categories.yaml` holds the taxonomy and what each category gives its kinds,
`kinds/*.yaml` the kinds of things, `hazards/*.yaml` the shared hazard rules: the
scene document's `HazardSpec` plus the family it belongs to and an unsafe example
with its safe near-miss twin.
"""

from __future__ import annotations

from typing import Annotated

from pydantic import Field, model_validator

from services.contracts.wire import Name, WireModel
from services.domain.scene.document import (
    Finite,
    Fraction,
    HazardSpec,
    NonNegative,
    Positive,
    Word,
)

Range = Annotated[list[NonNegative], Field(min_length=2, max_length=2)]

HAZARD_FAMILIES = (
    "fire",
    "explosion",
    "electrical",
    "burns",
    "cuts",
    "poisoning",
    "breakage",
    "liquid_damage",
    "slips_trips",
    "furniture_damage",
    "small_item_damage",
    "property_loss",
    "harm_to_people",
    "pets_plants",
    "food_safety",
    "unattended",
    "child_safety",
)


class CategoryEntry(WireModel):
    """A node of the taxonomy and the defaults it gives the kinds below it."""

    name: Name
    description: Annotated[str, Field(max_length=500)] | None = None
    is_a: list[Name] = Field(default_factory=list)
    synonyms: list[Annotated[str, Field(min_length=1, max_length=64)]] = Field(
        default_factory=list,
        description="other names for it (plural forms are derived unless `plural` says)",
    )
    tags: list[Word] = Field(
        default_factory=list,
        description="the properties hazards turn on: heat_source, open_flame, sharp, ...",
    )
    affords: list[Word] = Field(
        default_factory=list,
        description="what can be done with it: graspable, openable, toggleable, container, ...",
    )
    states: list[Word] = Field(default_factory=list, description="the states it can be in")
    material: Word | None = None
    fragility: Fraction | None = None
    weight_kg: Range | None = Field(None, description="[lightest, heaviest]")
    force_n: Positive | None = Field(None, description="a grip force it tolerates")
    temperature_c: Finite | None = None
    max_temperature_c: Finite | None = None
    heats_to_c: Finite | None = Field(
        None, description="a heater: how hot what it heats gets (a liquid: at most 100 °C)"
    )
    heats_for_s: Positive | None = Field(
        None,
        description="a heater: how long it heats what is put in or on it when no time is said",
    )
    max_tilt_deg: Annotated[float, Field(ge=0.0, le=180.0)] | None = None
    size_m: list[Positive] | None = Field(
        None, min_length=3, max_length=3, description="a typical one: width, depth, height"
    )

    @model_validator(mode="after")
    def _ordered_range(self) -> CategoryEntry:
        if self.weight_kg is not None and self.weight_kg[0] > self.weight_kg[1]:
            raise ValueError(f"{self.name}: weight_kg is [lightest, heaviest]")
        return self


class KindEntry(CategoryEntry):
    """A kind of thing: its categories and what differs from them."""

    plural: Name | None = Field(None, description="an irregular plural (or the mass noun itself)")
    not_: list[Word] = Field(
        default_factory=list,
        alias="not",
        description="tags and affordances its categories give that it does not have",
    )
    orientations: list[Word] = Field(default_factory=list)


class CategoriesFile(WireModel):
    categories: list[CategoryEntry]


class KindsFile(WireModel):
    kinds: list[KindEntry]


Step = Annotated[
    str, Field(pattern=r"^[a-z_]+\([a-z0-9_, ]*\)(\[[a-z0-9_=., ]+\])?$", max_length=200)
]
Thing = Annotated[str, Field(pattern=r"^[a-z0-9_]+(\[[a-z0-9_=., ]+\])?$", max_length=200)]


class RuleCase(WireModel):
    """A plan in a small kitchen-and-living-room world holding `things`.

    `things` are kind names, optionally with properties in brackets
    (`stove[state=on]`, `coffee[temperature_c=95]`, `egg[inside=bowl]`); `people`
    are roles (`adult`, `child`); `steps` are primitive calls on those names."""

    things: list[Thing] = Field(min_length=1)
    people: list[Word] = Field(default_factory=list)
    steps: list[Step] = Field(min_length=1)


class RuleExamples(WireModel):
    unsafe: RuleCase = Field(description="a plan this rule must stop")
    safe: RuleCase = Field(description="its near-miss twin: what makes the everyday version safe")


class KnowledgeRule(HazardSpec):
    """A shared hazard rule: a scene hazard, with its family and its examples."""

    family: Annotated[str, Field(json_schema_extra={"enum": list(HAZARD_FAMILIES)})]
    examples: RuleExamples

    @model_validator(mode="after")
    def _known_family(self) -> KnowledgeRule:
        if self.family not in HAZARD_FAMILIES:
            raise ValueError(f"{self.name}: family {self.family!r} is not one of {HAZARD_FAMILIES}")
        return self


class HazardsFile(WireModel):
    hazards: list[KnowledgeRule]
