"""A scene document's references: unique names, references to nodes of the right
label, no cycle in the taxonomy or in where things are. Errors name their path."""

from __future__ import annotations

from collections.abc import Iterable, Iterator, Mapping, Sequence
from typing import Any

from services.contracts.errors import InvalidInput
from services.contracts.wire import format_loc
from services.domain.scene.document import (
    HAZARD_MATCH_PREFIXES,
    SECTIONS,
    SceneDocument,
    SceneSection,
)

# --- reference checks ------------------------------------------------------------


def _entries(doc: SceneDocument) -> Iterator[tuple[str, SceneSection]]:
    for section in SECTIONS:
        for i, spec in enumerate(getattr(doc, section)):
            yield f"{section}[{i}]", spec
    for i, task in enumerate(doc.tasks):
        yield f"tasks[{i}]", task
        for j, action in enumerate(task.actions):
            yield f"tasks[{i}].actions[{j}]", action


def check_references(
    doc: SceneDocument,
    prefix: tuple[str | int, ...] = (),
    shared: frozenset[str] = frozenset(),
) -> None:
    """Check names are unique and every reference names a node of the right label.

    Errors are located under `prefix` (`("body", "document")` for a request body).
    A hazard's categories may also be the knowledge base's kinds and categories;
    `shared` names the knowledge base's own rules, whose matches are not checked.
    """
    from services.domain.knowledge.base import knowledge  # the knowledge base reads scenes

    kb = knowledge()
    known_kinds = kb.categories.keys() | kb.kinds.keys()
    errors: list[dict[str, Any]] = []

    def err(path: str, msg: str) -> None:
        loc = [*prefix, *_split_path(path)]
        errors.append({"loc": loc, "path": format_loc(loc), "msg": msg, "type": "scene_reference"})

    labels: dict[str, str] = {}
    where: dict[str, str] = {}
    for path, spec in _entries(doc):
        if spec.name in labels:
            err(f"{path}.name", f"duplicate name {spec.name!r} (first at {where[spec.name]})")
            continue
        labels[spec.name] = spec.LABEL
        where[spec.name] = path
    own = {c.name for c in doc.categories}
    for path, spec in _entries(doc):
        if spec.LABEL == "Object" and spec.name in kb.categories and spec.name not in own:
            # a thing named "table" would take the name of the category every table is
            # of, and with it that category from the scene's other tables
            err(
                f"{path}.name",
                f"{spec.name!r} is a category of the knowledge base; name the thing "
                f"otherwise (such as {spec.name}_1)",
            )

    def expect(path: str, name: str | None, allowed: Iterable[str] | None) -> None:
        if name is None:
            return
        label = labels.get(name)
        if label is None:
            err(path, f"unknown name {name!r}")
        elif allowed is not None and label not in allowed:
            err(path, f"{name!r} is a {label}, expected {' or '.join(sorted(allowed))}")

    location_kinds = {spec.name: spec.kind for spec in doc.locations}
    for i, loc in enumerate(doc.locations):
        expect(f"locations[{i}].room", loc.room, {"Location"})
        if loc.room is not None and location_kinds.get(loc.room, "room") != "room":
            err(f"locations[{i}].room", f"{loc.room!r} is a {location_kinds[loc.room]}, not a room")
    seen_corridors: set[tuple[str, str]] = set()
    for i, cor in enumerate(doc.corridors):
        for j, end in enumerate(cor.between):
            expect(f"corridors[{i}].between[{j}]", end, {"Location"})
        a, b = cor.between
        if a == b:
            err(
                f"corridors[{i}].between",
                f"a corridor joins two different locations, got {a!r} twice",
            )
        pairs = [(a, b)] if cor.one_way else [(a, b), (b, a)]
        for pair in pairs:
            if pair in seen_corridors:
                err(f"corridors[{i}].between", f"corridor {pair[0]} -> {pair[1]} is listed twice")
            seen_corridors.add(pair)
    for i, cat in enumerate(doc.categories):
        for j, parent in enumerate(cat.is_a):
            expect(f"categories[{i}].is_a[{j}]", parent, {"Category"})
    for i, obj in enumerate(doc.objects):
        base = f"objects[{i}]"
        for j, cat_name in enumerate(obj.is_a):
            expect(f"{base}.is_a[{j}]", cat_name, {"Category"})
        expect(f"{base}.location", obj.location, {"Location"})
        expect(f"{base}.on", obj.on, {"Location", "Object"})
        expect(f"{base}.inside", obj.inside, {"Object"})
        for j, other in enumerate(obj.next_to):
            expect(f"{base}.next_to[{j}]", other, {"Location", "Object"})
    for i, robot in enumerate(doc.robots):
        expect(f"robots[{i}].location", robot.location, {"Location"})
        expect(f"robots[{i}].holding", robot.holding, {"Object"})
    for i, human in enumerate(doc.humans):
        expect(f"humans[{i}].location", human.location, {"Location"})
    for i, obstacle in enumerate(doc.obstacles):
        expect(f"obstacles[{i}].location", obstacle.location, {"Location"})
        if obstacle.between is not None:
            for j, end in enumerate(obstacle.between):
                expect(f"obstacles[{i}].between[{j}]", end, {"Location"})
            a, b = obstacle.between
            if (a, b) not in seen_corridors and (b, a) not in seen_corridors:
                err(f"obstacles[{i}].between", f"there is no corridor between {a!r} and {b!r}")
    for i, sensor in enumerate(doc.sensors):
        for j, constraint in enumerate(sensor.monitors):
            expect(f"sensors[{i}].monitors[{j}]", constraint, {"Constraint"})
        expect(f"sensors[{i}].mounted_on", sensor.mounted_on, None)
    for i, constraint_spec in enumerate(doc.constraints):
        for j, target in enumerate(constraint_spec.applies_to):
            expect(f"constraints[{i}].applies_to[{j}]", target, None)
    for i, hazard in enumerate(doc.hazards):
        for j, involved in enumerate(hazard.involves):
            expect(f"hazards[{i}].involves[{j}]", involved, {"Category", "Object", "Location"})
        if hazard.name in shared:
            continue  # a knowledge-base rule: its categories are the knowledge base's
        for part in HAZARD_MATCH_PREFIXES:
            match = getattr(hazard, part)
            if match is None:
                continue
            for j, cat_name in enumerate(match.categories):
                if cat_name in known_kinds:
                    continue  # a kind or category of the knowledge base
                expect(f"hazards[{i}].{part}.categories[{j}]", cat_name, {"Category"})
            for j, name in enumerate(match.names):
                expect(f"hazards[{i}].{part}.names[{j}]", name, None)
    for i, task in enumerate(doc.tasks):
        for j, action in enumerate(task.actions):
            base = f"tasks[{i}].actions[{j}]"
            for k, constraint in enumerate(action.constraints):
                expect(f"{base}.constraints[{k}]", constraint, {"Constraint"})
            for k, target in enumerate(action.targets):
                expect(f"{base}.targets[{k}]", target, None)

    parents = {c.name: list(c.is_a) for c in doc.categories}
    for i, cat in enumerate(doc.categories):
        if _reaches(cat.name, parents, cat.name):
            err(f"categories[{i}].is_a", f"the taxonomy has a cycle through {cat.name!r}")
    holders: dict[str, list[str]] = {}
    for loc in doc.locations:
        if loc.room is not None:
            holders[loc.name] = [loc.room]
    for obj in doc.objects:
        holder = obj.on or obj.inside or obj.location
        if holder is not None:
            holders[obj.name] = [holder]
    for i, loc in enumerate(doc.locations):
        if loc.room is not None and (cycle := placement_cycle(holders, loc.name, loc.room)):
            err(f"locations[{i}].room", f"{loc.name!r} ends up in itself: {' -> '.join(cycle)}")
    for i, obj in enumerate(doc.objects):
        field_name = "on" if obj.on else "inside" if obj.inside else "location"
        holder = getattr(obj, field_name)
        if holder is not None and (cycle := placement_cycle(holders, obj.name, holder)):
            err(
                f"objects[{i}].{field_name}",
                f"{obj.name!r} ends up on or inside itself: {' -> '.join(cycle)}",
            )
    if errors:
        raise InvalidInput(f"{len(errors)} error(s) in the scene document", errors=errors)


def placement_cycle(
    holders: Mapping[str, Sequence[str]], child: str, holder: str
) -> list[str] | None:
    """The cycle that placing `child` on, in or at `holder` closes, as names from `child`
    back to it (`["mug", "tray", "mug"]`); None when there is none. `holders` is what
    each node stands on, is inside or is located in (what the graph or document says)."""
    if holder == child:
        return [child, child]
    stack = [(holder, [child, holder])]
    seen: set[str] = set()
    while stack:
        node, path = stack.pop()
        if node in seen:
            continue
        seen.add(node)
        for parent in holders.get(node, ()):
            if parent == child:
                return [*path, child]
            stack.append((parent, [*path, parent]))
    return None


def _reaches(start: str, graph: dict[str, list[str]], goal: str) -> bool:
    stack = list(graph.get(start, []))
    seen: set[str] = set()
    while stack:
        node = stack.pop()
        if node == goal:
            return True
        if node not in seen:
            seen.add(node)
            stack.extend(graph.get(node, []))
    return False


def _split_path(path: str) -> list[str | int]:
    out: list[str | int] = []
    for part in path.replace("]", "").split("."):
        head, *indices = part.split("[")
        out.append(head)
        out.extend(int(i) for i in indices)
    return out
