"""Hamiltonian paths with precedence: exact against brute force, the hospital round."""

from __future__ import annotations

import itertools
from collections import Counter
from functools import cache

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from services.contracts.errors import InvalidInput
from services.domain.routing import Corridor
from services.domain.scene import compile_scene, seed_document
from services.validator.hamiltonian import Weights, expand, held_karp, leg_costs, solve
from services.validator.service import route_over
from services.validator.world import World, world_from_scene


def brute_force(cost: np.ndarray, n: int, preds: list[int], has_end: bool) -> float:
    best = float("inf")
    for perm in itertools.permutations(range(n)):
        position = {k: i for i, k in enumerate(perm)}
        if any(preds[j] >> k & 1 and position[k] > position[j] for j in range(n) for k in range(n)):
            continue
        nodes = [0, *(k + 1 for k in perm), *([n + 1] if has_end else [])]
        best = min(best, sum(cost[a, b] for a, b in zip(nodes, nodes[1:], strict=False)))
    return best


@settings(max_examples=60, deadline=None)
@given(
    n=st.integers(0, 7),
    seed=st.integers(0, 10_000),
    has_end=st.booleans(),
    n_pairs=st.integers(0, 4),
)
def test_held_karp_equals_brute_force(n: int, seed: int, has_end: bool, n_pairs: int) -> None:
    rng = np.random.default_rng(seed)
    points = rng.random((n + 2, 2)) * 10
    cost = np.linalg.norm(points[:, None] - points[None], axis=2)
    preds = [0] * n
    for _ in range(n_pairs if n >= 2 else 0):  # a < b keeps the precedence acyclic
        a, b = sorted(rng.choice(n, 2, replace=False))
        preds[b] |= 1 << a
    order, total = held_karp(cost, n, preds, has_end)
    assert sorted(order) == list(range(n))
    assert total == pytest.approx(brute_force(cost, n, preds, has_end))
    position = {k: i for i, k in enumerate(order)}
    assert all(position[k] < position[j] for j in range(n) for k in range(n) if preds[j] >> k & 1)


def line(*names: str) -> list[Corridor]:
    out = []
    for a, b in zip(names, names[1:], strict=False):
        out += [Corridor(a, b, 1.0), Corridor(b, a, 1.0)]
    return out


def test_precedence_is_honoured_even_when_it_costs() -> None:
    corridors = line("s", "a", "b", "c")
    legs = leg_costs(["s", "a", "b", "c"], corridors)
    free = solve("s", ["c", "a", "b"], legs)
    assert free.order == ["s", "a", "b", "c"] and free.optimal and free.solver == "held-karp"
    constrained = solve("s", ["a", "b", "c"], legs, precedence=[("c", "a")])
    assert constrained.order.index("c") < constrained.order.index("a")
    assert constrained.cost > free.cost


def test_cyclic_or_impossible_precedence_is_refused() -> None:
    legs = leg_costs(["s", "a", "b"], line("s", "a", "b"))
    with pytest.raises(InvalidInput, match="cyclic"):
        solve("s", ["a", "b"], legs, precedence=[("a", "b"), ("b", "a")])
    with pytest.raises(InvalidInput, match="before the start"):
        solve("s", ["a", "b"], legs, precedence=[("a", "s")])
    with pytest.raises(InvalidInput, match="not a stop"):
        solve("s", ["a"], legs, precedence=[("a", "zzz")])


def test_risk_moves_the_route_when_it_is_worth_its_length() -> None:
    # s-a-t is 2 m through a crowded a; s-b-c-t is 3 m around it
    corridors = line("s", "a", "t") + line("s", "b", "c", "t")
    careful = leg_costs(["s", "t"], corridors, risk_at={"a": 1.0}, weights=Weights(1.0, 2.0, 0.0))
    assert careful[("s", "t")].path == ("s", "b", "c", "t")  # 3 < 2 + 2*1
    hasty = leg_costs(["s", "t"], corridors, risk_at={"a": 1.0}, weights=Weights(1.0, 0.5, 0.0))
    assert hasty[("s", "t")].path == ("s", "a", "t")  # 2 + 0.5*1 < 3
    assert expand(["s", "t"], careful) == (["s", "b", "c", "t"], 3.0)


def test_above_fifteen_stops_the_heuristic_runs() -> None:
    names = [f"r{i}" for i in range(18)]
    corridors = line("s", *names)
    legs = leg_costs(["s", *names], corridors)
    tour = solve("s", list(reversed(names)), legs, time_limit_s=0.5)
    assert (tour.solver, tour.optimal) == ("or-tools-gls", False)
    assert tour.order == ["s", *names] and tour.cost == pytest.approx(18 * (1.0 + 0.5 * 0.1))


@cache
def hospital() -> World:
    return world_from_scene(compile_scene(seed_document("hospital")))


def test_hospital_delivery_round_over_rooms_101_to_105() -> None:
    world = hospital()
    rooms = ["room_105", "room_101", "room_103", "room_102", "room_104"]
    start = world.robot.location if world.robot else "nurse_station"
    report = route_over(world, start, rooms, start, [], Weights())
    assert report.solver == "held-karp" and report.optimal
    assert sorted(report.order[1:-1]) == sorted(rooms)
    assert report.order[0] == report.order[-1] == start
    # exhaustive check: no other order is cheaper under the same leg costs
    crowd = Counter(world.people.values())  # risk 1.0 and dynamics 0.5 a person
    risk = {room: 1.0 * n for room, n in crowd.items()}
    dynamics = {room: 0.5 * n for room, n in crowd.items()}
    legs = leg_costs(
        [start, *rooms],
        world.corridors,
        blocked_locations=world.blocked_locations,
        risk_at=risk,
        dynamics_at=dynamics,
    )
    best = min(
        sum(legs[(a, b)].cost(Weights()) for a, b in zip(order, order[1:], strict=False))
        for perm in itertools.permutations(rooms)
        for order in [(start, *perm, start)]
    )
    assert report.cost == pytest.approx(best)
    assert report.distance_m > 0 and report.path[0] == start


def test_hospital_round_with_precedence() -> None:
    world = hospital()
    start = world.robot.location if world.robot else "nurse_station"
    report = route_over(
        world, start, ["room_101", "room_105"], None, [("room_105", "room_101")], Weights()
    )
    assert report.order.index("room_105") < report.order.index("room_101")
