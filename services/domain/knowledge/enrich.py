"""A scene with the knowledge base folded in: what every world knows by default.

`with_knowledge(doc)` gives each object of a known kind what its kind says and its
author left unset (material, fragility, weight, a safe grip force, temperature, tags,
affordances, categories), adds the knowledge base's categories the scene lacks, and
the shared hazard rules the scene does not override (a scene hazard of the same name
wins). What it adds is marked `source: knowledge` in the graph and left out when the
graph is exported as a document, so an exported scene reloads to the same graph.
"""

from __future__ import annotations

from dataclasses import dataclass

from services.domain.knowledge.base import Kind, KnowledgeBase, knowledge
from services.domain.scene.document import CategorySpec, HazardSpec, ObjectSpec, SceneDocument


@dataclass(frozen=True)
class Enriched:
    document: SceneDocument
    added: frozenset[str]  # the names of the nodes the knowledge base added


def object_kind(spec: ObjectSpec, kb: KnowledgeBase | None = None) -> Kind | None:
    kb = kb or knowledge()
    if spec.kind is not None:
        return kb.kinds.get(spec.kind) or kb.kind(spec.kind)
    return kb.kind_of(spec.name, spec.is_a)


_MATERIALS: dict[str, tuple[str, float]] = {
    "glass": ("glass", 0.9),
    "crystal": ("glass", 0.95),
    "ceramic": ("ceramic", 0.6),
    "porcelain": ("porcelain", 0.7),
    "china": ("porcelain", 0.7),
    "stoneware": ("ceramic", 0.5),
    "earthenware": ("ceramic", 0.6),
    "plastic": ("plastic", 0.1),
    "metal": ("metal", 0.05),
    "steel": ("steel", 0.05),
    "stainless": ("steel", 0.05),
    "iron": ("iron", 0.05),
    "aluminium": ("aluminium", 0.05),
    "aluminum": ("aluminium", 0.05),
    "copper": ("metal", 0.05),
    "tin": ("metal", 0.05),
    "wooden": ("wood", 0.1),
    "wood": ("wood", 0.1),
    "bamboo": ("wood", 0.1),
    "paper": ("paper", 0.1),
    "cardboard": ("cardboard", 0.1),
    "silicone": ("plastic", 0.05),
}
"""Material words of names, with the fragility of a thing made of it."""
_PACKED_IN = frozenset({"bottle", "jar", "can", "carton", "tub", "container", "tin"})


def named_material(name: str, kind: Kind) -> tuple[str, float] | None:
    """The material a thing's name says, before its head noun ("metal_bowl"); not
    for a liquid or food unless named with what holds it ("glass_milk_bottle", not
    "glass_cleaner" or "glass_noodles")."""
    words = [w for w in name.lower().split("_") if not w.isdigit()]
    if len(words) < 2:
        return None
    eaten = {"food", "drink"} & set(kind.categories) or "liquid" in kind.tags
    if eaten and words[-1] not in _PACKED_IN:
        return None
    return next((_MATERIALS[w] for w in words[:-1] if w in _MATERIALS), None)


def _with_kind(spec: ObjectSpec, kind: Kind, categories: set[str], reached: set[str]) -> ObjectSpec:
    props = kind.properties
    update: dict[str, object] = {"kind": kind.name}
    for field_name, key in (
        ("material", "material"),
        ("fragility", "fragility"),
        ("max_force_n", "force_n"),
        ("temperature_c", "temperature_c"),
        ("max_temperature_c", "max_temperature_c"),
        ("max_tilt_deg", "max_tilt_deg"),
        # not size_m: the simulation grips across a body's wider side, so a book given
        # its real 25 x 18 cm would no longer fit the fingers (a scene's own size wins)
    ):
        if getattr(spec, field_name) is None and props.get(key) is not None:
            update[field_name] = props[key]
    named = named_material(spec.name, kind)
    if named is not None and spec.material is None and named[0] != props.get("material"):
        # "the metal bowl", "the glass milk bottle": what its name says it is made of
        update["material"] = named[0]
        if spec.fragility is None:
            update["fragility"] = named[1]
    if spec.weight_kg is None and kind.typical_weight_kg is not None:
        update["weight_kg"] = kind.typical_weight_kg
    if spec.temperature_c is None and "temperature_c" not in update:
        update["temperature_c"] = 22.0  # room temperature
    affords = sorted(set(spec.affords) | kind.affords)
    update["affords"] = affords
    update["tags"] = sorted(set(spec.tags) | kind.tags)
    is_a = list(spec.is_a)
    for parent in kind.parents:  # unless the scene's own taxonomy already leads there
        if parent in categories and parent not in is_a and parent not in reached:
            is_a.append(parent)
    update["is_a"] = is_a
    return spec.model_copy(update=update)


def with_knowledge(doc: SceneDocument, kb: KnowledgeBase | None = None) -> Enriched:
    """The document with the knowledge base's defaults, categories and rules."""
    kb = kb or knowledge()
    taken = {
        spec.name
        for section in ("locations", "objects", "robots", "humans", "obstacles", "sensors",
                        "constraints", "hazards", "categories")
        for spec in getattr(doc, section)
    }  # fmt: skip
    own_categories = {c.name for c in doc.categories}
    # the knowledge base's categories whose names the scene leaves free
    usable = {name for name in kb.categories if name not in taken or name in own_categories}
    parents = {c.name: list(c.is_a) for c in doc.categories}

    def reached(names: list[str]) -> set[str]:
        seen: set[str] = set()
        frontier = list(names)
        while frontier:
            name = frontier.pop()
            if name not in seen:
                seen.add(name)
                frontier += parents.get(name, [])
                if name not in parents and name in kb.categories:
                    frontier += kb.chain(name)
        return seen

    objects = []
    for spec in doc.objects:
        kind = object_kind(spec, kb)
        objects.append(
            _with_kind(spec, kind, usable, reached(spec.is_a)) if kind is not None else spec
        )
    wanted: set[str] = set()
    for spec in objects:
        for parent in spec.is_a:
            if parent in usable and parent not in own_categories:
                wanted |= {parent, *kb.chain(parent)}
    added_categories = [
        CategorySpec(
            name=name,
            description=kb.categories[name].description,
            is_a=[p for p in kb.categories[name].is_a if p in usable],
        )
        for name in sorted(wanted)
        if name not in own_categories
    ]
    own_hazards = {h.name for h in doc.hazards}
    added_hazards = [
        HazardSpec.model_validate(rule.model_dump(exclude={"examples"}, by_alias=True))
        for rule in kb.rules
        if rule.name not in own_hazards and rule.name not in taken
    ]
    for hazard in added_hazards:
        hazard.involves = [name for name in hazard.involves if name in taken or name in wanted]
    document = doc.model_copy(
        update={
            "objects": objects,
            "categories": [*doc.categories, *added_categories],
            "hazards": [*doc.hazards, *added_hazards],
        }
    )
    added = frozenset(c.name for c in added_categories) | {h.name for h in added_hazards}
    return Enriched(document, added)
