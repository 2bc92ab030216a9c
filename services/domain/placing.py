"""What one thing can be set down on: the planner asks again rather than plan it, the
validator refuses a plan that does it.

A place, a person, a surface, a container (a plate, a pot under its lid) or a dock
bears what is put on it. Any other object bears it only if it stands steady under it:
not a drink (a mug on the cup of coffee, a milk carton on it), not food out of its
packet unless what is set on it is food too (a slice of cheese on the bread, never a
cup), and, unless it is
furniture, a fixture, an appliance or heavy, not a base taller than 1.5 times its
narrowest side (a bottle topples). What weighs under 100 g (a cap, a cork, a candle on a
cake) rests on anything. Sizes are the thing's own, else its kind's typical ones; with a
size unknown nothing is refused on size.
"""

from __future__ import annotations

from services.contracts.ekg import Entity
from services.domain.knowledge.base import knowledge

BEARS = frozenset({"surface", "container", "dock"})
"""What a thing affords that makes it somewhere to set things down."""
TALL_RATIO = 1.5
"""A base taller than this many times its narrowest side tips over under a load."""
STEADY_KG = 10.0
"""What weighs this much stands steady under anything the robot can carry."""
LIGHT_KG = 0.1
"""What weighs less than this (a cap, a cork, a candle, a sheet of foil) rests on anything."""


def size_of(entity: Entity) -> tuple[float, float, float] | None:
    """Its size in metres (x, y, z): its own, else its kind's typical one; None."""
    size = entity.props.get("size_m")
    if not isinstance(size, list | tuple) and entity.is_a("Object"):
        kind = knowledge().kind(str(entity.props.get("kind") or entity.name))
        size = kind.properties.get("size_m") if kind is not None else None
    if not isinstance(size, list | tuple) or len(size) != 3:
        return None
    try:
        x, y, z = (float(v) for v in size)
    except (TypeError, ValueError):
        return None
    return (x, y, z) if min(x, y, z) > 0 else None


def _standing(entity: Entity) -> bool:
    """Furniture, a fixture, an appliance or anything of 10 kg and more: it stands on
    the floor under what is put on it (a radiator, a washing machine, a chest)."""
    kind = knowledge().kind(str(entity.props.get("kind") or entity.name))
    sorts = {*entity.categories, *(kind.categories if kind is not None else ())}
    heavy = (entity.num("weight_kg") or 0.0) >= STEADY_KG
    return (
        heavy
        or bool(sorts & {"furniture", "fixture", "appliance"})
        or any(s.endswith("appliance") for s in sorts)
    )


def _bare_food(entity: Entity) -> bool:
    """Food out of any packet (the bread, a cake, an apple), not a box or a tin of it."""
    kind = knowledge().kind(str(entity.props.get("kind") or entity.name))
    material = entity.props.get("material") or (
        kind.properties.get("material") if kind is not None else None
    )
    return "food" in entity.tags and material == "food"


def _decorates(entity: Entity) -> bool:
    """A candle, a cake topper: what is set on food to decorate it."""
    kind = knowledge().kind(str(entity.props.get("kind") or entity.name))
    sorts = {*entity.categories, *(kind.categories if kind is not None else ())}
    name = kind.name if kind is not None else str(entity.props.get("kind") or "")
    return "candle" in name or "decoration" in sorts


def wont_bear(support: Entity, load: Entity | None) -> str | None:
    """Why `load` would not stay on `support` ("the milk is 0.20 m tall on a 0.07 m
    base: the mug would topple it"), or None when it bears it or nothing is known
    against it."""
    if load is not None and load.name == support.name:
        return f"the {load.name.replace('_', ' ')} cannot be set down on itself"
    if not support.is_a("Object") or support.is_container or BEARS & support.affords:
        return None
    what = load.name.replace("_", " ") if load is not None else "it"
    there = support.name.replace("_", " ")
    light = load is not None and (load.num("weight_kg") or 1.0) < LIGHT_KG
    if "liquid" in support.tags and not support.is_container and not light:
        return f"the {there} is a drink, not somewhere to set the {what} down"
    if (
        _bare_food(support)
        and load is not None
        and "food" not in load.tags
        and not light
        and not _decorates(load)
    ):  # a cup on the bread, a pan on the cake: it squashes it and is not eaten off
        # (a candle on the cake is what it is for)
        return f"the {there} is food, not somewhere to set the {what} down"
    base = size_of(support)
    if base is None or _standing(support) or light:
        return None
    narrowest = min(base[0], base[1])
    if base[2] > TALL_RATIO * narrowest:
        return (
            f"the {there} is {base[2]:.2f} m tall on a {narrowest:.2f} m base: "
            f"the {what} set on it would topple it"
        )
    return None
