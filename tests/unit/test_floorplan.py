"""The grid planner on tiny hand-made floor plans whose answers can be checked by eye."""

from __future__ import annotations

import math

import pytest

from services.bridge.floorplan import Band, Disc, FloorPlan, Rect, first_inside, path_length
from services.contracts.errors import NotFound

# two 4 x 4 rooms 6 m apart, joined by a 1 m wide corridor
ROOMS = {"a": Rect(0, 0, 4, 4), "b": Rect(6, 0, 4, 4)}
BAND = Band("a", "b", (1.5, 0.0), (4.5, 0.0), 1.0)


def plan(**kwargs: object) -> FloorPlan:
    return FloorPlan(dict(ROOMS), [BAND], **kwargs)  # type: ignore[arg-type]


def free(fp: FloorPlan, rooms: list[str], discs: list[Disc] = ()) -> object:  # type: ignore[assignment]
    return fp.free_cells(rooms, robot_radius_m=0.3, body_half_width_m=0.25, discs=discs)


def test_a_straight_corridor_gives_a_straight_path() -> None:
    fp = plan()
    path = fp.plan((0.0, 0.0), (6.0, 0.0), free(fp, ["a", "b"]))  # type: ignore[arg-type]
    assert path[0] == (0.0, 0.0) and path[-1] == (6.0, 0.0)
    assert path_length(path) == pytest.approx(6.0, abs=0.05)


def test_the_path_goes_around_furniture() -> None:
    fp = plan(footprints=[("table", Rect(0.0, 0.0, 1.0, 1.0))])
    path = fp.plan((-1.5, 0.0), (1.5, 0.0), free(fp, ["a"]))  # type: ignore[arg-type]
    assert path_length(path) > 3.0  # not through the table
    for (x0, y0), (x1, y1) in zip(path, path[1:], strict=False):
        for k in range(21):
            x, y = x0 + (x1 - x0) * k / 20, y0 + (y1 - y0) * k / 20
            assert not (abs(x) < 0.5 + 0.25 and abs(y) < 0.5 + 0.25), (x, y)


def test_rooms_off_the_route_are_not_driven_through() -> None:
    fp = plan()
    with pytest.raises(NotFound):
        fp.plan((0.0, 0.0), (6.0, 0.0), free(fp, ["a"]))  # type: ignore[arg-type]


def test_an_obstacle_in_the_corridor_blocks_it() -> None:
    fp = plan()
    blocked = free(fp, ["a", "b"], [Disc("chair", 3.0, 0.0, 0.3)])
    with pytest.raises(NotFound, match="no free path"):
        fp.plan((0.0, 0.0), (6.0, 0.0), blocked)  # type: ignore[arg-type]


def test_where_says_room_or_corridor() -> None:
    fp = plan()
    assert fp.where(0.5, 0.5) == ("a", None)
    assert fp.where(3.0, 0.1) == (None, ("a", "b"))
    assert fp.where(3.0, 3.0) == (None, None)


def test_first_inside_finds_where_a_path_enters_a_room() -> None:
    point = first_inside([(0.0, 0.0), (6.0, 0.0)], ROOMS["b"])
    assert point is not None and math.isclose(point[0], 4.3, abs_tol=0.11)
