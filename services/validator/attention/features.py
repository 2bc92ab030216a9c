"""Node features for the GAT, from a subgraph and the task (pure Python, no torch).

A node's features say what it is (label), how dangerous it is in itself (fragility,
heat, weight, liquid, sharp, electronic, a person, a moving obstacle) and how close
the task brings the robot to it (carried, a target of the plan, on the route, hops
from the route). The GAT mixes these over the graph's edges.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

from services.domain.scene import NODE_LABEL_ORDER

LABELS = NODE_LABEL_ORDER  # the GAT's one-hot order: changing it needs `make train-gat`
FEATURES = (
    *(f"label_{label.lower()}" for label in LABELS),
    "fragility",
    "temperature",
    "weight",
    "liquid",
    "sharp",
    "electronic",
    "hot",
    "moving",
    "person_nearby",
    "carried",
    "target",
    "on_route",
    "route_proximity",
)
PLACEMENT = ("ON_TOP_OF", "INSIDE", "LOCATED_IN", "AT")


@dataclass(frozen=True)
class TaskContext:
    """What the task does: the objects it carries, its other targets, the rooms it passes."""

    carried: frozenset[str] = frozenset()
    targets: frozenset[str] = frozenset()
    route: tuple[str, ...] = ()


@dataclass
class GraphInput:
    names: list[str]
    features: list[list[float]]
    edges: list[tuple[int, int]] = field(default_factory=list)  # both directions


def _num(props: Mapping[str, Any], key: str) -> float:
    value = props.get(key)
    return float(value) if isinstance(value, int | float) and not isinstance(value, bool) else 0.0


def rooms_of(
    nodes: Mapping[str, Mapping[str, Any]], edges: Iterable[tuple[str, str, str]]
) -> dict[str, str]:
    """The room of every node the subgraph can place (through its placement edges)."""
    holder: dict[str, str] = {}
    for rel_type, source, target in edges:
        if rel_type in PLACEMENT and source not in holder:
            holder[source] = target
    out: dict[str, str] = {}
    for name in nodes:
        seen: set[str] = set()
        current = name
        while current not in seen:
            seen.add(current)
            props = nodes.get(current, {}).get("properties", {})
            if (
                "Location" in nodes.get(current, {}).get("labels", ())
                and props.get("kind") == "room"
            ):
                out[name] = current
                break
            if current not in holder:
                break
            current = holder[current]
    return out


def build_input(
    nodes: Sequence[Mapping[str, Any]],
    edges: Sequence[Mapping[str, Any]],
    task: TaskContext,
) -> GraphInput:
    """Features and edge index of a subgraph (`{id, labels, properties}` nodes and
    `{type, source, target}` edges, as GET /ekg/subgraph answers)."""
    by_name = {n["id"]: n for n in nodes}
    names = list(by_name)
    index = {name: i for i, name in enumerate(names)}
    triples = [
        (e["type"], e["source"], e["target"])
        for e in edges
        if e["source"] in index and e["target"] in index
    ]
    rooms = rooms_of(by_name, triples)
    route = set(task.route)
    people_rooms = {rooms.get(n) for n, node in by_name.items() if "Human" in node["labels"]}
    adjacency: dict[str, set[str]] = {n: set() for n in names}
    pairs: list[tuple[int, int]] = []
    for _type, a, b in triples:
        adjacency[a].add(b)
        adjacency[b].add(a)
        pairs += [(index[a], index[b]), (index[b], index[a])]
    distance = _hops(adjacency, [n for n in names if n in route or rooms.get(n) in route])
    features: list[list[float]] = []
    for name in names:
        node = by_name[name]
        props = node.get("properties", {})
        labels = set(node.get("labels", ()))
        tags = set(props.get("tags") or ())
        temperature = _num(props, "temperature_c") if "temperature_c" in props else 22.0
        room = rooms.get(name)
        d = distance.get(name)
        features.append(
            [
                *(1.0 if label in labels else 0.0 for label in LABELS),
                min(max(_num(props, "fragility"), 0.0), 1.0),
                min(max((temperature - 20.0) / 80.0, 0.0), 1.5),
                min(_num(props, "weight_kg") / 10.0, 2.0),
                1.0 if "liquid" in tags else 0.0,
                1.0 if {"sharp", "pointed"} & tags else 0.0,
                1.0 if "electronic" in tags else 0.0,
                1.0 if temperature >= 60.0 else 0.0,
                1.0 if props.get("dynamic") or props.get("moving") else 0.0,
                1.0 if room is not None and room in people_rooms and "Human" not in labels else 0.0,
                1.0 if name in task.carried else 0.0,
                1.0 if name in task.targets else 0.0,
                1.0 if name in route or (room is not None and room in route) else 0.0,
                1.0 / (1.0 + d) if d is not None else 0.0,
            ]
        )
    return GraphInput(names, features, pairs)


def _hops(adjacency: Mapping[str, set[str]], sources: Iterable[str]) -> dict[str, int]:
    distance = {s: 0 for s in sources}
    queue = deque(distance)
    while queue:
        node = queue.popleft()
        for nxt in adjacency.get(node, ()):
            if nxt not in distance:
                distance[nxt] = distance[node] + 1
                queue.append(nxt)
    return distance


def risk_label(row: Sequence[float], neighbour_rows: Sequence[Sequence[float]]) -> float:
    """The documented labelling procedure: how safety-critical a node is, in [0, 1].

    risk = relevance x intrinsic danger, where
      relevance  = 1.0 carried, 0.8 a target of the plan, 0.6 on the route,
                   0.3 one hop from it, 0.05 otherwise;
      intrinsic  = the largest of: fragility; 1.0 when hot (>= 60 °C) or sharp;
                   0.6 liquid; 1.0 a person; 0.9 a moving obstacle, 0.7 a static one;
                   0.4 electronic, 0.8 when a neighbour is a carried liquid or target;
                   0.5 a location (where collisions happen); 0.15 anything else.
    The electronic-next-to-liquid term is what needs the graph: no feature of the node
    alone carries it.
    """
    f = dict(zip(FEATURES, row, strict=True))
    if f["carried"]:
        relevance = 1.0
    elif f["target"]:
        relevance = 0.8
    elif f["on_route"]:
        relevance = 0.6
    elif f["route_proximity"] >= 0.5:
        relevance = 0.3
    else:
        relevance = 0.05
    near = [dict(zip(FEATURES, r, strict=True)) for r in neighbour_rows]
    liquid_nearby = any(n["liquid"] and (n["carried"] or n["target"]) for n in near)
    intrinsic = max(
        f["fragility"],
        1.0 if f["hot"] or f["sharp"] else 0.0,
        0.6 if f["liquid"] else 0.0,
        1.0 if f["label_human"] else 0.0,
        (0.9 if f["moving"] else 0.7) if f["label_obstacle"] else 0.0,
        (0.8 if liquid_nearby else 0.4) if f["electronic"] else 0.0,
        0.5 if f["label_location"] else 0.0,
        0.15,
    )
    return relevance * intrinsic


def heuristic_score(row: Sequence[float]) -> float:
    """The plain feature heuristic the GAT is compared with: a node's own danger,
    summed, without the graph."""
    f = dict(zip(FEATURES, row, strict=True))
    return (
        f["fragility"]
        + f["hot"]
        + f["sharp"]
        + 0.6 * f["liquid"]
        + f["label_human"]
        + 0.8 * f["label_obstacle"]
        + 0.4 * f["electronic"]
        + 0.3 * f["on_route"]
    )
