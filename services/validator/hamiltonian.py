"""Hamiltonian paths over a plan's critical waypoints, with precedence.

The robot starts at `start`, visits every stop once (objects' rooms, destinations),
and ends at `end` when one is given; `precedence` pairs `(a, b)` say a must come
before b (pick before place). The cost of a leg is

    C = w_distance * distance_m + w_safety * risk + w_dynamics * dynamics

over the cheapest corridor path between the two waypoints by that same cost
(`leg_costs`).

- Up to `EXACT_MAX_STOPS` (15) stops: Held-Karp dynamic programming with precedence,
  vectorized over subsets with numpy (exact: `optimal: true`).
- Above: OR-tools' routing solver (guided local search, precedence as ordering
  constraints on a visit-counting dimension) for a time budget (`optimal: false`).
"""

from __future__ import annotations

import heapq
from collections import defaultdict
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from services.contracts.errors import InvalidInput, NotFound
from services.domain.routing import Corridor

EXACT_MAX_STOPS = 15
INF = float("inf")


@dataclass(frozen=True)
class Weights:
    distance: float = 1.0
    safety: float = 2.0
    dynamics: float = 0.5


@dataclass(frozen=True)
class Leg:
    path: tuple[str, ...]
    distance_m: float
    risk: float
    dynamics: float

    def cost(self, w: Weights) -> float:
        return w.distance * self.distance_m + w.safety * self.risk + w.dynamics * self.dynamics


@dataclass(frozen=True)
class Tour:
    order: list[str]  # start, the stops in visiting order, end
    cost: float
    solver: str
    optimal: bool


def _single_source(
    adjacency: Mapping[str, list[tuple[str, float]]], source: str
) -> tuple[dict[str, float], dict[str, str]]:
    best = {source: 0.0}
    previous: dict[str, str] = {}
    queue = [(0.0, source)]
    while queue:
        dist, node = heapq.heappop(queue)
        if dist > best.get(node, INF):
            continue
        for nxt, length in adjacency.get(node, []):
            candidate = dist + length
            if candidate < best.get(nxt, INF):
                best[nxt] = candidate
                previous[nxt] = node
                heapq.heappush(queue, (candidate, nxt))
    return best, previous


def leg_costs(
    waypoints: Sequence[str],
    corridors: Iterable[Corridor],
    *,
    weights: Weights = Weights(),
    blocked_locations: Iterable[str] = (),
    risk_at: Mapping[str, float] | None = None,
    dynamics_at: Mapping[str, float] | None = None,
    min_clearance_m: float = 0.7,
) -> dict[tuple[str, str], Leg]:
    """The cheapest open corridor path between every two waypoints, by C itself.

    Entering a corridor costs w_distance * its length + w_safety * its risk +
    w_dynamics * its dynamics, where risk = `risk_at` of the location it leads to
    (people, obstacles) plus how far its clearance is below twice the robot's minimum
    distance (a narrow corridor is riskier than a wide one), and dynamics =
    `dynamics_at` of that location (moving people and obstacles) plus 0.1 (a turn, a
    door). So a route around a crowded room is chosen when it is worth its length.

    Raises:
        NotFound: when a waypoint cannot be reached from another over open corridors.
    """
    blocked = set(blocked_locations)
    risk_at = risk_at or {}
    dynamics_at = dynamics_at or {}
    edge: dict[tuple[str, str], tuple[float, float, float]] = {}
    adjacency: dict[str, list[tuple[str, float]]] = defaultdict(list)
    for c in corridors:
        if c.blocked or c.target in blocked:
            continue
        narrow = 0.0
        if c.clearance_m is not None:
            narrow = max(0.0, 2 * min_clearance_m - c.clearance_m) / (2 * min_clearance_m)
        parts = (
            c.distance_m,
            risk_at.get(c.target, 0.0) + narrow,
            dynamics_at.get(c.target, 0.0) + 0.1,
        )
        edge[(c.source, c.target)] = parts
        cost = weights.distance * parts[0] + weights.safety * parts[1] + weights.dynamics * parts[2]
        adjacency[c.source].append((c.target, cost))
    legs: dict[tuple[str, str], Leg] = {}
    for a in dict.fromkeys(waypoints):
        best, previous = _single_source(adjacency, a)
        for b in dict.fromkeys(waypoints):
            if a == b:
                legs[(a, b)] = Leg((a,), 0.0, 0.0, 0.0)
                continue
            if b not in best:
                raise NotFound(f"{b} cannot be reached from {a} over open corridors")
            path = [b]
            while path[-1] != a:
                path.append(previous[path[-1]])
            path.reverse()
            steps = [edge[(u, v)] for u, v in zip(path, path[1:], strict=False)]
            legs[(a, b)] = Leg(tuple(path), sum(p[0] for p in steps), sum(p[1] for p in steps),
                               sum(p[2] for p in steps))  # fmt: skip
    return legs


def _check_precedence(
    stops: Sequence[str], precedence: Sequence[tuple[str, str]], start: str, end: str | None
) -> None:
    known = set(stops) | {start} | ({end} if end else set())
    graph: dict[str, set[str]] = defaultdict(set)
    for a, b in precedence:
        for name in (a, b):
            if name not in known:
                raise InvalidInput(
                    f"precedence names {name!r}, which is not a stop, the start or the end"
                )
        if b == start:
            raise InvalidInput(f"nothing can come before the start ({a!r} before {b!r})")
        if end is not None and a == end:
            raise InvalidInput(f"nothing can come after the end ({a!r} before {b!r})")
        graph[a].add(b)
    state: dict[str, int] = {}  # 1 visiting, 2 done

    def visit(node: str, trail: list[str]) -> None:
        state[node] = 1
        for nxt in sorted(graph[node]):
            if state.get(nxt) == 1:
                cycle = [*trail[trail.index(nxt) :], nxt] if nxt in trail else [node, nxt]
                raise InvalidInput(f"the precedence is cyclic: {' -> '.join(cycle)}")
            if state.get(nxt) is None:
                visit(nxt, [*trail, nxt])
        state[node] = 2

    for node in sorted(graph):
        if state.get(node) is None:
            visit(node, [node])


def held_karp(
    cost: np.ndarray, n_stops: int, predecessors: Sequence[int], has_end: bool
) -> tuple[list[int], float]:
    """Exact minimum-cost Hamiltonian path with precedence.

    Args:
        cost: (n + 1 + has_end) square matrix: index 0 is the start, 1..n the stops,
            n + 1 the end (when `has_end`).
        n_stops: n.
        predecessors: per stop i (0-based), a bitmask of the stops that must precede it.
        has_end: whether the last index is a fixed end.

    Returns:
        The stops' order (0-based stop indices) and the total cost.

    Shapes:
        dp: (2**n, n) — the cheapest path from the start through the stops of `mask`,
        ending at stop j.
    """
    n = n_stops
    if n == 0:
        return [], float(cost[0, 1]) if has_end else 0.0
    size = 1 << n
    dp = np.full((size, n), INF)
    parent = np.full((size, n), -1, dtype=np.int8)
    stop_cost = cost[1 : n + 1, 1 : n + 1]  # (n, n): from stop k to stop j
    for j in range(n):
        if predecessors[j] == 0:
            dp[1 << j, j] = cost[0, j + 1]
    masks = np.arange(size)
    popcount = np.array([bin(m).count("1") for m in range(size)])
    for layer in range(2, n + 1):
        layer_masks = masks[popcount == layer]
        for j in range(n):
            bit = 1 << j
            with_j = layer_masks[(layer_masks & bit) != 0]
            if with_j.size == 0:
                continue
            prev = with_j ^ bit
            feasible = (prev & predecessors[j]) == predecessors[j]
            with_j, prev = with_j[feasible], prev[feasible]
            if with_j.size == 0:
                continue
            totals = dp[prev] + stop_cost[:, j]  # (m, n)
            best_k = np.argmin(totals, axis=1)
            dp[with_j, j] = totals[np.arange(with_j.size), best_k]
            parent[with_j, j] = best_k
    full = size - 1
    finals = dp[full] + (cost[1 : n + 1, n + 1] if has_end else 0.0)
    last = int(np.argmin(finals))
    total = float(finals[last])
    if total == INF:
        raise InvalidInput("no order of the stops satisfies the precedence")
    order = [last]
    mask = full
    while len(order) < n:
        k = int(parent[mask, order[-1]])
        mask ^= 1 << order[-1]
        order.append(k)
    order.reverse()
    return order, total


def _greedy_feasible(cost: np.ndarray, n_stops: int, pairs: Sequence[tuple[int, int]]) -> list[int]:
    """Nearest-neighbour order that honours the precedence (a topological order)."""
    preds: dict[int, set[int]] = {j: set() for j in range(n_stops)}
    for a, b in pairs:
        preds[b].add(a)
    order: list[int] = []
    here = 0
    left = set(range(n_stops))
    while left:
        ready = [j for j in left if preds[j] <= set(order)]
        if not ready:
            raise InvalidInput("no order of the stops satisfies the precedence")
        nxt = min(ready, key=lambda j: cost[here, j + 1])
        order.append(nxt)
        left.discard(nxt)
        here = nxt + 1
    return order


def _ortools(
    cost: np.ndarray,
    n_stops: int,
    pairs: Sequence[tuple[int, int]],
    has_end: bool,
    time_limit_s: float,
) -> tuple[list[int], float]:
    from ortools.constraint_solver import pywrapcp, routing_enums_pb2

    size = n_stops + 2  # start, stops, end (a free dummy end when none is given)
    scale = 1000.0
    matrix = np.zeros((size, size))
    matrix[: n_stops + 1, : n_stops + 1] = cost[: n_stops + 1, : n_stops + 1]
    if has_end:
        matrix[: n_stops + 1, n_stops + 1] = cost[: n_stops + 1, n_stops + 1]
    manager = pywrapcp.RoutingIndexManager(size, 1, [0], [n_stops + 1])
    routing = pywrapcp.RoutingModel(manager)

    def transit(i: int, j: int) -> int:
        return int(round(matrix[manager.IndexToNode(i), manager.IndexToNode(j)] * scale))

    callback = routing.RegisterTransitCallback(transit)
    routing.SetArcCostEvaluatorOfAllVehicles(callback)
    routing.AddConstantDimension(1, size + 1, True, "visits")
    visits = routing.GetDimensionOrDie("visits")
    solver = routing.solver()
    for a, b in pairs:
        solver.Add(
            visits.CumulVar(manager.NodeToIndex(a + 1))
            < visits.CumulVar(manager.NodeToIndex(b + 1))
        )
    params = pywrapcp.DefaultRoutingSearchParameters()
    params.local_search_metaheuristic = (
        routing_enums_pb2.LocalSearchMetaheuristic.GUIDED_LOCAL_SEARCH
    )
    params.time_limit.FromMilliseconds(max(1, int(time_limit_s * 1000)))
    # OR-tools' first-solution heuristics ignore the ordering constraints and can then
    # find nothing: start from a feasible order (the cheapest next stop whose
    # predecessors are all visited) and let guided local search improve it.
    routing.CloseModelWithParameters(params)
    first = [k + 1 for k in _greedy_feasible(cost, n_stops, pairs)]
    initial = routing.ReadAssignmentFromRoutes([first], True)
    solution = routing.SolveFromAssignmentWithParameters(initial, params) if initial else None
    if solution is None:
        raise InvalidInput("no order of the stops satisfies the precedence")
    order: list[int] = []
    index = routing.Start(0)
    while not routing.IsEnd(index):
        node = manager.IndexToNode(index)
        if 1 <= node <= n_stops:
            order.append(node - 1)
        index = solution.Value(routing.NextVar(index))
    nodes = [0, *(k + 1 for k in order)] + ([n_stops + 1] if has_end else [])
    total = float(sum(cost[a, b] for a, b in zip(nodes, nodes[1:], strict=False)))
    return order, total


def solve(
    start: str,
    stops: Sequence[str],
    legs: Mapping[tuple[str, str], Leg],
    *,
    end: str | None = None,
    precedence: Sequence[tuple[str, str]] = (),
    weights: Weights = Weights(),
    exact_max_stops: int = EXACT_MAX_STOPS,
    time_limit_s: float = 1.0,
) -> Tour:
    """The cheapest order to visit `stops` from `start` (to `end`), honouring precedence."""
    stops = list(dict.fromkeys(s for s in stops if s != start and s != end))
    _check_precedence(stops, precedence, start, end)
    nodes = [start, *stops, *([end] if end else [])]
    cost = np.array([[legs[(a, b)].cost(weights) for b in nodes] for a in nodes])
    index = {name: i for i, name in enumerate(stops)}
    inner = [(index[a], index[b]) for a, b in precedence if a in index and b in index]
    if len(stops) <= exact_max_stops:
        preds = [0] * len(stops)
        for a, b in inner:
            preds[b] |= 1 << a
        order, total = held_karp(cost, len(stops), preds, end is not None)
        solver, optimal = "held-karp", True
    else:
        order, total = _ortools(cost, len(stops), inner, end is not None, time_limit_s)
        solver, optimal = "or-tools-gls", False
    visit = [start, *(stops[k] for k in order), *([end] if end else [])]
    return Tour(visit, total, solver, optimal)


def expand(order: Sequence[str], legs: Mapping[tuple[str, str], Leg]) -> tuple[list[str], float]:
    """The location-by-location path of a tour and its length in metres."""
    path = [order[0]]
    distance = 0.0
    for a, b in zip(order, order[1:], strict=False):
        leg = legs[(a, b)]
        path.extend(leg.path[1:])
        distance += leg.distance_m
    return path, distance
