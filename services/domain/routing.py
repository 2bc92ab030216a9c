"""Shortest routes over the corridor graph, by distance, avoiding blocked passages."""

from __future__ import annotations

import heapq
from collections import defaultdict
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from typing import Any

from services.contracts.errors import NotFound


@dataclass(frozen=True)
class Corridor:
    """A directed `CONNECTED_TO` edge as routing sees it."""

    source: str
    target: str
    distance_m: float
    blocked: bool = False
    obstacles: tuple[str, ...] = field(default_factory=tuple)
    clearance_m: float | None = None

    @classmethod
    def from_row(cls, row: Mapping[str, Any]) -> Corridor:
        """A row of the `corridors` named query."""
        return cls(
            row["source"], row["target"], float(row["distance_m"]), bool(row["blocked"]),
            tuple(row["obstacles"] or ()), row.get("clearance_m"),
        )  # fmt: skip


@dataclass(frozen=True)
class Route:
    path: list[str]
    distance_m: float

    @property
    def hops(self) -> int:
        return len(self.path) - 1


def _dijkstra(
    adjacency: dict[str, list[tuple[str, float]]], source: str, target: str
) -> Route | None:
    best: dict[str, float] = {source: 0.0}
    previous: dict[str, str] = {}
    queue: list[tuple[float, str]] = [(0.0, source)]
    while queue:
        dist, node = heapq.heappop(queue)
        if node == target:
            path = [target]
            while path[-1] != source:
                path.append(previous[path[-1]])
            return Route(path[::-1], dist)
        if dist > best.get(node, float("inf")):
            continue
        for nxt, length in adjacency.get(node, []):
            candidate = dist + length
            if candidate < best.get(nxt, float("inf")):
                best[nxt] = candidate
                previous[nxt] = node
                heapq.heappush(queue, (candidate, nxt))
    return None


def shortest_route(
    corridors: Iterable[Corridor],
    source: str,
    target: str,
    blocked_locations: Iterable[str] = (),
) -> Route:
    """The shortest route by distance that uses no blocked corridor and passes through
    no blocked location (the start may be blocked: the robot can always leave).

    Raises:
        NotFound: when no such route exists, saying whether the two are not connected
            at all or which blocked corridors and locations are in the way.
    """
    corridors = list(corridors)
    blocked_at = set(blocked_locations)
    if source == target:
        return Route([source], 0.0)
    if target in blocked_at:
        raise NotFound(f"{target} is blocked: no route can end there")
    open_adj: dict[str, list[tuple[str, float]]] = defaultdict(list)
    all_adj: dict[str, list[tuple[str, float]]] = defaultdict(list)
    for c in corridors:
        all_adj[c.source].append((c.target, c.distance_m))
        if not c.blocked and c.target not in blocked_at:
            open_adj[c.source].append((c.target, c.distance_m))
    route = _dijkstra(open_adj, source, target)
    if route is not None:
        return route
    unblocked = _dijkstra(all_adj, source, target)
    if unblocked is None:
        raise NotFound(f"{source} and {target} are not connected by any corridor")
    in_the_way: list[str] = []
    by_pair = {(c.source, c.target): c for c in corridors}
    for a, b in zip(unblocked.path, unblocked.path[1:], strict=False):
        corridor = by_pair[(a, b)]
        if corridor.blocked:
            why = f" by {', '.join(corridor.obstacles)}" if corridor.obstacles else ""
            in_the_way.append(f"corridor {a} -> {b} is blocked{why}")
        if b in blocked_at and b != target:
            in_the_way.append(f"location {b} is blocked")
    raise NotFound(
        f"no open route from {source} to {target}: every route is blocked ({'; '.join(in_the_way)})"
    )
