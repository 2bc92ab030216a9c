"""The floor plan a robot drives on, and a grid planner over it (pure, no I/O).

A scene's rooms are rectangles and its corridors are bands between two points (the
simulation puts them at the rooms' doors) as wide as their `clearance_m`. The planner
works on an occupancy grid: the cells the validated route allows (the rooms it visits
and the corridors between them) minus the footprints of what stands on the floor, each
grown by the robot's radius, and minus obstacles and people grown by the robot's
radius plus the clearance it must keep.
A* (8-connected) finds the path, then line-of-sight shortcuts straighten it.
"""

from __future__ import annotations

import heapq
import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field

import numpy as np
import numpy.typing as npt

from services.contracts.errors import NotFound

Point = tuple[float, float]


@dataclass(frozen=True)
class Rect:
    """An axis-aligned rectangle: centre and full size, metres."""

    cx: float
    cy: float
    sx: float
    sy: float

    def contains(self, x: float, y: float, margin: float = 0.0) -> bool:
        return abs(x - self.cx) <= self.sx / 2 - margin and abs(y - self.cy) <= self.sy / 2 - margin


@dataclass(frozen=True)
class Band:
    """A corridor: the segment between two points, `width` metres wide."""

    a: str
    b: str
    start: Point
    end: Point
    width: float

    def distance_to_axis(self, x: float, y: float) -> float:
        return segment_distance((x, y), self.start, self.end)

    def contains(self, x: float, y: float, margin: float = 0.0) -> bool:
        return self.distance_to_axis(x, y) <= self.width / 2 - margin

    @property
    def middle(self) -> Point:
        return ((self.start[0] + self.end[0]) / 2, (self.start[1] + self.end[1]) / 2)


@dataclass(frozen=True)
class Disc:
    """Something round in the way: an obstacle or a person (centre, radius in m)."""

    name: str
    x: float
    y: float
    radius_m: float


@dataclass
class FloorPlan:
    rooms: dict[str, Rect]
    bands: list[Band]
    footprints: list[tuple[str, Rect]] = field(default_factory=list)  # what stands on the floor
    resolution_m: float = 0.1

    def __post_init__(self) -> None:
        xs = [r.cx - r.sx / 2 for r in self.rooms.values()] + [
            r.cx + r.sx / 2 for r in self.rooms.values()
        ]
        ys = [r.cy - r.sy / 2 for r in self.rooms.values()] + [
            r.cy + r.sy / 2 for r in self.rooms.values()
        ]
        self.origin = (min(xs) - 1.0, min(ys) - 1.0)
        self.shape = (
            int(math.ceil((max(xs) - min(xs) + 2.0) / self.resolution_m)) + 1,
            int(math.ceil((max(ys) - min(ys) + 2.0) / self.resolution_m)) + 1,
        )
        gx, gy = np.meshgrid(
            self.origin[0] + np.arange(self.shape[0]) * self.resolution_m,
            self.origin[1] + np.arange(self.shape[1]) * self.resolution_m,
            indexing="ij",
        )
        self._gx, self._gy = gx, gy

    def under_furniture(self, x: float, y: float, grow_m: float) -> bool:
        """Is the point on a footprint grown by `grow_m` (where the base cannot stand)?"""
        return any(r.contains(x, y, margin=-grow_m) for _, r in self.footprints)

    def band(self, a: str, b: str) -> Band | None:
        for band in self.bands:
            if {band.a, band.b} == {a, b}:
                return band
        return None

    def where(self, x: float, y: float) -> tuple[str | None, tuple[str, str] | None]:
        """(the smallest room containing the point, or the corridor it is in)."""
        rooms = [(r.sx * r.sy, n) for n, r in self.rooms.items() if r.contains(x, y)]
        if rooms:
            return min(rooms)[1], None
        for band in self.bands:
            if band.contains(x, y):
                return None, (band.a, band.b)
        return None, None

    # --- the grid -------------------------------------------------------------------

    def cell(self, p: Point) -> tuple[int, int]:
        i = int(round((p[0] - self.origin[0]) / self.resolution_m))
        j = int(round((p[1] - self.origin[1]) / self.resolution_m))
        return min(max(i, 0), self.shape[0] - 1), min(max(j, 0), self.shape[1] - 1)

    def point(self, c: tuple[int, int]) -> Point:
        return (
            self.origin[0] + c[0] * self.resolution_m,
            self.origin[1] + c[1] * self.resolution_m,
        )

    def free_cells(
        self,
        path_rooms: Sequence[str],
        *,
        robot_radius_m: float,
        body_half_width_m: float,
        discs: Iterable[Disc] = (),
        keep_away_m: float = 0.0,
        ignore: Iterable[str] = (),
        also: Iterable[Band] = (),
    ) -> npt.NDArray[np.bool_]:
        """Cells the robot's centre may be in while driving along `path_rooms` (and in
        the corridors `also`: the one it stands in, to leave it)."""
        gx, gy = self._gx, self._gy
        free = np.zeros(self.shape, dtype=bool)
        for name in path_rooms:
            r = self.rooms[name]
            free |= (np.abs(gx - r.cx) <= r.sx / 2 - body_half_width_m) & (
                np.abs(gy - r.cy) <= r.sy / 2 - body_half_width_m
            )
        legs = [self.band(a, b) for a, b in zip(path_rooms, path_rooms[1:], strict=False)]
        for band in [*legs, *also]:
            if band is None:
                continue
            half = max(band.width / 2 - body_half_width_m, self.resolution_m)
            (x0, y0), (x1, y1) = band.start, band.end
            dx, dy = x1 - x0, y1 - y0
            length2 = max(dx * dx + dy * dy, 1e-9)
            t = np.clip(((gx - x0) * dx + (gy - y0) * dy) / length2, 0.0, 1.0)
            free |= np.hypot(gx - (x0 + t * dx), gy - (y0 + t * dy)) <= half
        skip = set(ignore)
        for name, fp in self.footprints:
            if name in skip:
                continue
            free &= ~(
                (np.abs(gx - fp.cx) <= fp.sx / 2 + robot_radius_m)
                & (np.abs(gy - fp.cy) <= fp.sy / 2 + robot_radius_m)
            )
        for disc in discs:
            free &= (
                np.hypot(gx - disc.x, gy - disc.y) > disc.radius_m + robot_radius_m + keep_away_m
            )
        return free

    def plan(self, start: Point, goal: Point, free: npt.NDArray[np.bool_]) -> list[Point]:
        """Shortest 8-connected path from start to goal over free cells, straightened.

        The start cell and its neighbours count as free (the robot is where it is).
        Raises NotFound when the goal cannot be reached.
        """
        s, g = self.cell(start), self.cell(goal)
        if not free[g]:
            raise NotFound(f"the goal ({goal[0]:.2f}, {goal[1]:.2f}) is not free")
        free = free.copy()
        free[max(s[0] - 1, 0) : s[0] + 2, max(s[1] - 1, 0) : s[1] + 2] = True
        nx, ny = self.shape
        # flat indices (i * ny + j) and plain lists: the search is pure Python, keep it lean
        open_cells = free.ravel().tolist()
        gi, gj = g
        target = gi * ny + gj
        diagonal = math.sqrt(2)
        moves = [(ny, 1.0), (-ny, 1.0), (1, 1.0), (-1, 1.0)] + [
            (dx * ny + dy, diagonal) for dx in (-1, 1) for dy in (-1, 1)
        ]
        source = s[0] * ny + s[1]
        best = {source: 0.0}
        came: dict[int, int] = {}
        frontier = [(math.dist(s, g), source)]
        done = bytearray(nx * ny)
        found = False
        while frontier:
            _, c = heapq.heappop(frontier)
            if c == target:
                found = True
                break
            if done[c]:
                continue
            done[c] = 1
            base = best[c]
            ci, cj = divmod(c, ny)
            for step, w in moves:
                n = c + step
                ni, nj = divmod(n, ny)
                if not (0 <= n < nx * ny) or abs(nj - cj) > 1 or not open_cells[n]:
                    continue
                cost = base + w
                if cost < best.get(n, math.inf):
                    best[n] = cost
                    came[n] = c
                    di, dj = abs(ni - gi), abs(nj - gj)
                    # octile distance: exact on an empty 8-connected grid, so admissible
                    h = max(di, dj) + (diagonal - 1) * min(di, dj)
                    heapq.heappush(frontier, (cost + h, n))
        if not found:
            raise NotFound(
                f"no free path from ({start[0]:.2f}, {start[1]:.2f}) "
                f"to ({goal[0]:.2f}, {goal[1]:.2f})"
            )
        flat = [target]
        while flat[-1] != source:
            flat.append(came[flat[-1]])
        flat.reverse()
        cells = [divmod(c, ny) for c in flat]
        return [start, *[self.point(c) for c in self._shortcut(cells, free)[1:-1]], goal]

    def _shortcut(
        self, cells: list[tuple[int, int]], free: npt.NDArray[np.bool_]
    ) -> list[tuple[int, int]]:
        out = [cells[0]]
        i = 0
        while i < len(cells) - 1:
            j = len(cells) - 1
            while j > i + 1 and not self._visible(cells[i], cells[j], free):
                j -= 1
            out.append(cells[j])
            i = j
        return out

    @staticmethod
    def visible(a: tuple[int, int], b: tuple[int, int], free: npt.NDArray[np.bool_]) -> bool:
        """Is the straight line between two cells over free cells only?"""
        return FloorPlan._visible(a, b, free)

    @staticmethod
    def _visible(a: tuple[int, int], b: tuple[int, int], free: npt.NDArray[np.bool_]) -> bool:
        n = max(abs(b[0] - a[0]), abs(b[1] - a[1])) * 2
        for k in range(n + 1):
            t = k / n if n else 0.0
            c = (int(round(a[0] + t * (b[0] - a[0]))), int(round(a[1] + t * (b[1] - a[1]))))
            if not free[c]:
                return False
        return True


def segment_distance(p: Point, a: Point, b: Point) -> float:
    """The distance from `p` to the segment from `a` to `b`, metres."""
    dx, dy = b[0] - a[0], b[1] - a[1]
    length2 = dx * dx + dy * dy
    t = 0.0 if length2 == 0 else ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / length2
    t = max(0.0, min(1.0, t))
    return math.hypot(p[0] - (a[0] + t * dx), p[1] - (a[1] + t * dy))


def path_length(points: Sequence[Point]) -> float:
    return sum(math.dist(a, b) for a, b in zip(points, points[1:], strict=False))


def first_inside(points: Sequence[Point], rect: Rect, step_m: float = 0.1) -> Point | None:
    """The first point of a polyline inside a rectangle (to place an obstacle on a path)."""
    for a, b in zip(points, points[1:], strict=False):
        n = max(1, int(math.dist(a, b) / step_m))
        for k in range(n + 1):
            x = a[0] + (b[0] - a[0]) * k / n
            y = a[1] + (b[1] - a[1]) * k / n
            if rect.contains(x, y, margin=0.3):
                return (x, y)
    return None
