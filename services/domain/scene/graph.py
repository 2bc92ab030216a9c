"""A scene document to graph rows and back: `compile_scene` gives the node and edge
rows the EKG loads with parameterized `UNWIND` queries; `decompile_scene` turns rows
read back from the graph into the same document, so a loaded graph can be exported,
edited and loaded again. Pure: no I/O, no Cypher."""

from __future__ import annotations

import json
from collections import defaultdict
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from typing import Any

from services.contracts.wire import PropertyValue
from services.domain.scene.document import (
    HAZARD_MATCH_PREFIXES,
    KNOWLEDGE_SOURCE,
    SECTION_BY_LABEL,
    SECTIONS,
    ActionSpec,
    HazardMatch,
    HazardSpec,
    LocationSpec,
    Position,
    SceneDocument,
    SceneSection,
    TaskSpec,
)
from services.domain.scene.references import check_references

# --- graph rows --------------------------------------------------------------------


@dataclass(frozen=True)
class GraphNode:
    """A node as the store loads it: its name, one label, its properties."""

    name: str
    label: str
    properties: dict[str, PropertyValue]

    def row(self) -> dict[str, Any]:
        return {"label": self.label, "properties": {"name": self.name, **self.properties}}


@dataclass(frozen=True)
class GraphEdge:
    """A directed relationship between two named nodes."""

    type: str
    source: str
    target: str
    properties: dict[str, PropertyValue] = field(default_factory=dict)

    def row(self) -> dict[str, Any]:
        return {
            "type": self.type,
            "source": self.source,
            "target": self.target,
            "properties": self.properties,
        }


@dataclass
class CompiledScene:
    """A scene as rows: what the loader's `UNWIND` queries receive."""

    name: str
    description: str | None
    nodes: list[GraphNode]
    edges: list[GraphEdge]

    def signature(self) -> tuple[frozenset[Any], frozenset[Any]]:
        """An order-independent fingerprint: equal for equal graphs."""
        nodes = frozenset((n.name, n.label, _freeze(n.properties)) for n in self.nodes)
        edges = frozenset((e.type, e.source, e.target, _freeze(e.properties)) for e in self.edges)
        return nodes, edges


def _freeze(props: dict[str, Any]) -> frozenset[tuple[str, Any]]:
    return frozenset((k, tuple(v) if isinstance(v, list) else v) for k, v in props.items())


# Corridor edge properties the loader derives; a document never sets them.
DERIVED_CORRIDOR_PROPS = ("clearance_m", "blocked", "obstacles")


def _node_properties(spec: SceneSection) -> dict[str, PropertyValue]:
    """The node properties of a section entry: every field but names and relations."""
    props: dict[str, PropertyValue] = {}
    skip = set(spec.RELATIONS) | {"name", "actions", "observed"}
    for key, value in spec:
        if key in skip or value is None or value == []:
            continue
        if isinstance(value, Position):
            props.update(x=value.x, y=value.y)
            if value.z is not None:
                props["z"] = value.z
            if value.laid_out:
                props["laid_out"] = True
        elif isinstance(spec, HazardSpec) and key in HAZARD_PARTS:
            # a rule's matches are nested: one JSON text per part
            props[f"{key}_json"] = json.dumps(
                _plain_part(value), sort_keys=True, separators=(",", ":")
            )
        else:
            props[key] = value
    if isinstance(spec, LocationSpec):
        # `blocked`/`clearance_m` on the node are derived by the loader from the
        # document's values (kept as closed/base_clearance_m) and the obstacles.
        props.pop("blocked", None)
        props.pop("clearance_m", None)
        props["closed"] = spec.blocked
        if spec.clearance_m is not None:
            props["base_clearance_m"] = spec.clearance_m
    for key, value in spec.observed.items():
        props.setdefault(key, value)
    return props


def _relation_targets(value: Any) -> list[str]:
    if value is None:
        return []
    if isinstance(value, list):
        return [str(v) for v in value]
    return [str(value)]


def _plain_part(value: Any) -> Any:
    if isinstance(value, list):
        return [_plain_part(v) for v in value]
    return value.model_dump(mode="json", exclude_defaults=True)


def compile_scene(doc: SceneDocument, *, knowledge: bool = True) -> CompiledScene:
    """Validate the document's references and turn it into node and edge rows, with
    the household knowledge base folded in (`services.domain.knowledge.enrich`; off
    with `knowledge=False`).

    Raises:
        InvalidInput: with one error per bad reference, located by its path
            (`objects[3].on`), when names repeat, references dangle or taxonomy and
            containment form cycles.
    """
    added: frozenset[str] = frozenset()
    if knowledge:
        from services.domain.knowledge.enrich import with_knowledge

        enriched = with_knowledge(doc)
        doc, added = enriched.document, enriched.added
    check_references(doc, shared=added)
    nodes: list[GraphNode] = []
    edges: list[GraphEdge] = []
    for section, _cls in SECTIONS.items():
        for spec in getattr(doc, section):
            props = _node_properties(spec)
            if spec.name in added:
                props["source"] = KNOWLEDGE_SOURCE
            nodes.append(GraphNode(spec.name, spec.LABEL, props))
            relations = {**spec.RELATIONS, **spec.DERIVED_RELATIONS} if spec.linked() else {}
            for fname, rel_type in relations.items():
                for target in _relation_targets(getattr(spec, fname)):
                    edges.append(GraphEdge(rel_type, spec.name, target))
    for corridor in doc.corridors:
        a, b = corridor.between
        corridor_props: dict[str, PropertyValue] = {
            "distance_m": corridor.distance_m,
            "base_clearance_m": corridor.clearance_m,
            "closed": corridor.blocked,
            "door": corridor.door,
            "one_way": corridor.one_way,
        }
        if corridor.floor_type is not None:
            corridor_props["floor_type"] = corridor.floor_type
        edges.append(GraphEdge("CONNECTED_TO", a, b, dict(corridor_props)))
        if not corridor.one_way:
            edges.append(GraphEdge("CONNECTED_TO", b, a, dict(corridor_props)))
    for task in doc.tasks:
        nodes.append(GraphNode(task.name, "Task", _node_properties(task)))
        previous: str | None = None
        for order, action in enumerate(task.actions):
            props = _node_properties(action)
            props.update(order=order, task=task.name)
            nodes.append(GraphNode(action.name, "Action", props))
            edges.append(GraphEdge("HAS_ACTION", task.name, action.name))
            for fname, rel_type in action.RELATIONS.items():
                for target in _relation_targets(getattr(action, fname)):
                    edges.append(GraphEdge(rel_type, action.name, target))
            if previous is not None:
                edges.append(GraphEdge("NEXT_ACTION", previous, action.name))
            previous = action.name
    return CompiledScene(doc.scene, doc.description, nodes, edges)


# --- back from the graph ---------------------------------------------------------


def decompile_scene(
    name: str,
    description: str | None,
    nodes: Iterable[tuple[str, list[str], dict[str, Any]]],
    edges: Iterable[tuple[str, str, str, dict[str, Any]]],
) -> SceneDocument:
    """Rebuild a scene document from graph rows (the inverse of `compile_scene`).

    Nodes whose label no section owns (an `Execution` trace) are left out: a scene
    document describes the world, not its history.
    """
    nodes = list(nodes)
    shared = {name for name, _labels, props in nodes if props.get("source") == KNOWLEDGE_SOURCE}
    out_edges: dict[str, dict[str, list[str]]] = defaultdict(lambda: defaultdict(list))
    corridors: dict[tuple[str, str], dict[str, Any]] = {}
    for rel_type, source, target, props in edges:
        if target in shared or source in shared:
            continue  # the knowledge base's categories and rules come back on load
        if rel_type == "CONNECTED_TO":
            corridors[(source, target)] = props
        else:
            out_edges[source][rel_type].append(target)

    sections: dict[str, list[dict[str, Any]]] = defaultdict(list)
    tasks: dict[str, dict[str, Any]] = {}
    actions: list[tuple[str, int, dict[str, Any]]] = []
    for node_name, labels, props in nodes:
        label = next(
            (lbl for lbl in labels if lbl in SECTION_BY_LABEL or lbl in ("Task", "Action")), None
        )
        if label is None or props.get("source") == KNOWLEDGE_SOURCE:
            continue  # the knowledge base adds these again on every load
        if label == "Task":
            tasks[node_name] = _spec_fields(TaskSpec, node_name, props, out_edges[node_name])
        elif label == "Action":
            entry = _spec_fields(ActionSpec, node_name, props, out_edges[node_name])
            actions.append((str(props.get("task", "")), int(props.get("order", 0)), entry))
        else:
            cls = SECTIONS[SECTION_BY_LABEL[label]]
            sections[SECTION_BY_LABEL[label]].append(
                _spec_fields(cls, node_name, props, out_edges[node_name])
            )
    for task_name, _order, entry in sorted(actions, key=lambda a: (a[0], a[1])):
        if task_name in tasks:
            tasks[task_name].setdefault("actions", []).append(entry)

    corridor_docs: list[dict[str, Any]] = []
    done: set[tuple[str, str]] = set()
    for (a, b), props in sorted(corridors.items()):
        if (a, b) in done:
            continue
        done.add((a, b))
        reverse = corridors.get((b, a))
        one_way = not (reverse is not None and not props.get("one_way", False))
        if not one_way:
            done.add((b, a))
        corridor: dict[str, Any] = {
            "between": [a, b],
            "distance_m": props["distance_m"],
            "clearance_m": props["base_clearance_m"],
            "blocked": bool(props.get("closed", False)),
            "one_way": one_way,
            "door": bool(props.get("door", False)),
        }
        if props.get("floor_type") is not None:
            corridor["floor_type"] = props["floor_type"]
        corridor_docs.append(corridor)

    raw: dict[str, Any] = {"scene": name, "corridors": corridor_docs, "tasks": list(tasks.values())}
    if description is not None:
        raw["description"] = description
    for key in SECTIONS:
        raw[key] = sorted(sections.get(key, []), key=lambda e: str(e["name"]))
    return SceneDocument.model_validate(raw)


HAZARD_PARTS = ("object", "target", "unless", "context")
"""A hazard rule's nested parts, each stored as one JSON text (`object_json`, ...)."""


def _is_part_key(key: str) -> bool:
    """`object_json`, and the flat `object_match`, `object_tags`, ... of older graphs."""
    return "_" in key and key.split("_", 1)[0] in HAZARD_PARTS


def hazard_parts(props: Mapping[str, Any]) -> dict[str, Any]:
    """A `Hazard` node's matches as plain data: its JSON parts, or (graphs written
    before parts were nested) the flat `object_match`/`object_tags`/... properties."""
    out: dict[str, Any] = {}
    for part in HAZARD_PARTS:
        text = props.get(f"{part}_json")
        if isinstance(text, str):
            out[part] = json.loads(text)
        elif part in HAZARD_MATCH_PREFIXES and props.get(f"{part}_match"):
            prefix = f"{part}_"
            out[part] = {
                k[len(prefix) :]: v
                for k, v in props.items()
                if k.startswith(prefix) and k[len(prefix) :] in HazardMatch.model_fields
            }
    return out


def _spec_fields(
    cls: type[SceneSection], node_name: str, props: dict[str, Any], rels: dict[str, list[str]]
) -> dict[str, Any]:
    fields = cls.model_fields
    entry: dict[str, Any] = {"name": node_name}
    consumed = {"name", *cls.DERIVED_PROPERTIES}
    for key, value in props.items():
        if key in fields and key not in cls.RELATIONS and key != "observed":
            entry[key] = value
            consumed.add(key)
    if {"x", "y"} <= props.keys() and "position" in fields:
        entry["position"] = {"x": props["x"], "y": props["y"]}
        if props.get("laid_out"):
            entry["position"]["laid_out"] = True
        if props.get("z") is not None:
            entry["position"]["z"] = props["z"]
        consumed |= {"x", "y", "z"}
    if cls is LocationSpec:
        entry["blocked"] = bool(props.get("closed", False))
        if props.get("base_clearance_m") is not None:
            entry["clearance_m"] = props["base_clearance_m"]
        else:
            entry.pop("clearance_m", None)
    if cls is HazardSpec:
        for part, value in hazard_parts(props).items():
            entry[part] = value
        consumed |= {k for k in props if _is_part_key(k)}
    observed = {k: v for k, v in props.items() if k not in consumed and v is not None}
    if observed:
        entry["observed"] = dict(sorted(observed.items()))
    for fname, rel_type in cls.RELATIONS.items():
        targets = sorted(rels.get(rel_type, []))
        annotation = str(fields[fname].annotation)
        if annotation.startswith("list"):
            entry[fname] = targets
        elif targets:
            entry[fname] = targets[0]
    return entry
