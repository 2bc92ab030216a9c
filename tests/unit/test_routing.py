"""Shortest routes on hand-built corridor graphs whose answer can be checked by hand."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from services.contracts.errors import NotFound
from services.domain.routing import Corridor, shortest_route


def both(
    a: str, b: str, d: float, blocked: bool = False, obstacles: tuple[str, ...] = ()
) -> list[Corridor]:
    return [Corridor(a, b, d, blocked, obstacles), Corridor(b, a, d, blocked, obstacles)]


HOME = (
    both("kitchen", "dining", 4.0)
    + both("dining", "living", 5.0)
    + both("kitchen", "hall", 5.5)
    + both("hall", "living", 6.0)
)


def test_shortest_by_distance_not_hops() -> None:
    corridors = both("a", "b", 1.0) + both("b", "c", 1.0) + both("a", "c", 5.0)
    route = shortest_route(corridors, "a", "c")
    assert route.path == ["a", "b", "c"] and route.distance_m == 2.0 and route.hops == 2


def test_paper_path() -> None:
    assert shortest_route(HOME, "kitchen", "living").path == ["kitchen", "dining", "living"]


def test_blocked_corridor_is_avoided() -> None:
    corridors = [c for c in HOME if {c.source, c.target} != {"kitchen", "dining"}] + both(
        "kitchen", "dining", 4.0, blocked=True
    )
    route = shortest_route(corridors, "kitchen", "living")
    assert route.path == ["kitchen", "hall", "living"] and route.distance_m == 11.5


def test_blocked_location_is_not_passed_through() -> None:
    route = shortest_route(HOME, "kitchen", "living", blocked_locations={"dining"})
    assert route.path == ["kitchen", "hall", "living"]


def test_no_open_route_names_what_is_in_the_way() -> None:
    corridors = both("a", "b", 1.0, blocked=True, obstacles=("chair_7",))
    with pytest.raises(NotFound, match=r"corridor a -> b is blocked by chair_7"):
        shortest_route(corridors, "a", "b")


def test_not_connected_says_so() -> None:
    with pytest.raises(NotFound, match="not connected"):
        shortest_route(both("a", "b", 1.0), "a", "z")


def test_blocked_target_is_unreachable_but_a_blocked_start_can_be_left() -> None:
    with pytest.raises(NotFound, match="b is blocked"):
        shortest_route(both("a", "b", 1.0), "a", "b", blocked_locations={"b"})
    assert shortest_route(both("a", "b", 1.0), "a", "b", blocked_locations={"a"}).path == ["a", "b"]


@settings(max_examples=200, deadline=None)
@given(
    edges=st.lists(
        st.tuples(st.integers(0, 6), st.integers(0, 6), st.floats(0.1, 10.0), st.booleans()),
        min_size=1,
        max_size=25,
    ),
    blocked_nodes=st.sets(st.integers(1, 5), max_size=2),
)
def test_a_route_never_uses_anything_blocked(
    edges: list[tuple[int, int, float, bool]], blocked_nodes: set[int]
) -> None:
    corridors = [Corridor(f"n{a}", f"n{b}", d, blk) for a, b, d, blk in edges if a != b]
    blocked = {f"n{n}" for n in blocked_nodes}
    try:
        route = shortest_route(corridors, "n0", "n6", blocked)
    except NotFound:
        return
    by_pair = {}
    for c in corridors:
        if not c.blocked:
            by_pair[(c.source, c.target)] = min(
                c.distance_m, by_pair.get((c.source, c.target), 1e9)
            )
    steps = list(zip(route.path, route.path[1:], strict=False))
    assert all(step in by_pair for step in steps)
    assert not set(route.path[1:-1]) & blocked
    assert route.distance_m == pytest.approx(sum(by_pair[s] for s in steps))
