"""Navigation: the validator's room route, then a free path on the floor plan; halt at
once when something is in the way, ask for a route from where the robot stands, resume
once the EKG has what it saw, or abort saying why. And what the inbox brings in."""

from __future__ import annotations

import math
import queue
import threading
import time
from collections.abc import Generator, Iterator, Sequence
from typing import Any

from services.bridge.execution.base import (
    ACCEL_MPS2,
    BACK_OFF_MPS,
    DT,
    EKG_WAIT_S,
    NAV_LIFT_M,
    wrap_angle,
)
from services.bridge.execution.model import Abort, ObstacleCommand
from services.bridge.execution.monitoring import Monitoring
from services.bridge.floorplan import Disc, Rect, first_inside, segment_distance
from services.bridge.sim import (
    BODY_HALF_WIDTH_M,
    CONTROL_HZ,
    ROBOT_RADIUS_M,
    SWEEP_RADIUS_M,
    Body,
    SimWorld,
)
from services.contracts.bridge import (
    Reroute,
)
from services.contracts.errors import NotFound
from services.contracts.plan import Action
from services.domain.limits import NEAR_PEOPLE_MPS

PERSON_WAIT_S = 3.0
"""How long a robot halted before a person waits for them to step aside."""


class Navigation(Monitoring):
    def take_inbox(self) -> None:
        while True:
            try:
                item = self.ex.inbox.get_nowait()
            except queue.Empty:
                return
            self.handle(item)

    def handle(self, item: Any) -> None:
        if item == "cancel":
            self.cancelled = True
        elif isinstance(item, ObstacleCommand) and item.unknown:
            self.fresh.append(item)
            self.force_halt = self.world_changed = True
        elif isinstance(item, ObstacleCommand) and item.cleared:
            body = self.world.bodies.get(item.name)
            self.seen.pop(item.name, None)
            if body is not None and body.kind in ("human", "obstacle"):
                self.world.remove(item.name)
                self.world_changed = True  # the way may be free again: look
        elif isinstance(item, ObstacleCommand):
            body = self.world.bodies.get(item.name)
            if body is not None and body.kind in ("human", "obstacle"):  # it moved
                self.world.client.resetBasePositionAndOrientation(
                    body.id, (item.x, item.y, body.half[2]), (0, 0, 0, 1)
                )
            elif body is None:
                height = 1.7 if item.kind == "human" else 0.8
                self.world.add_cylinder(item.name, item.kind, item.x, item.y, item.radius_m, height)
            if item.kind == "obstacle":
                self.seen[item.name] = item
            if self.in_the_way(item):  # elsewhere it is in the world, and that is all
                self.fresh = [c for c in self.fresh if c.name != item.name] + [item]
                self.world_changed = True

    def in_the_way(self, item: ObstacleCommand) -> bool:
        """Near the robot or the path ahead, by the clearance the robot must keep."""
        spec = self.world.doc.robots[0]
        reach = item.radius_m + spec.min_obstacle_distance_m + ROBOT_RADIUS_M + 0.3
        here = (self.robot.x, self.robot.y)
        if math.dist(here, (item.x, item.y)) <= reach + SWEEP_RADIUS_M:
            return True
        rest = [here, *self.remaining(self.ex.path)]
        for a, b in zip(rest, rest[1:], strict=False):
            if segment_distance((item.x, item.y), a, b) <= reach:
                return True
        return False

    def target_point(self, name: str) -> tuple[float, float, float]:
        world = self.world
        if name in world.floor.rooms:
            r = world.floor.rooms[name]
            return (r.cx, r.cy, 0.0)
        body = world.bodies.get(name)
        if body is None:
            human = next((h for h in world.doc.humans if h.name == name), None)
            if human is not None and human.position is not None:
                return (human.position.x, human.position.y, 1.0)
            raise Abort(f"{name} is not in the simulated world")
        if body.kind == "surface":
            return self.spot_on(name, (0.05, 0.05, 0.05))
        return world.position(name)

    def spot_on(
        self, name: str, half: tuple[float, float, float], inside: bool = False
    ) -> tuple[float, float, float]:
        """A free place on top of (or inside) `name` for a thing of half size `half`."""
        if name in self.spots:
            return self.spots[name]
        world = self.world
        body = world.bodies[name]
        (x0, y0, z0), (x1, y1, z1) = world.client.getAABB(body.id)
        if inside and body.kind == "shell":
            cx, cy, _ = world.position(name)
            spot = (cx, cy, z0 + 0.02 + half[2])
            self.spots[name] = spot
            return spot
        others = []
        for b in world.bodies.values():
            if b.kind in ("object", "shell") and b.name not in (self.robot.holding, name):
                (a0, a1, a2), (b0, b1, b2) = world.client.getAABB(b.id)
                if a2 <= z1 + 0.3 and b2 >= z1 - 0.01:
                    others.append((a0, a1, b0, b1))
        rx, ry, _ = self.robot.pose()
        best: tuple[float, float] | None = None
        step = 0.05
        nx, ny = int((x1 - x0) / step), int((y1 - y0) / step)
        candidates = []
        for i in range(nx + 1):
            for j in range(ny + 1):
                x, y = x0 + i * step, y0 + j * step
                if not (
                    x0 + half[0] + 0.02 <= x <= x1 - half[0] - 0.02
                    and y0 + half[1] + 0.02 <= y <= y1 - half[1] - 0.02
                ):
                    continue
                if any(
                    a0 - half[0] - 0.03 < x < b0 + half[0] + 0.03
                    and a1 - half[1] - 0.03 < y < b1 + half[1] + 0.03
                    for a0, a1, b0, b1 in others
                ):
                    continue
                candidates.append((math.dist((x, y), (rx, ry)), (x, y)))
        if candidates:
            best = min(candidates)[1]
        if best is None:
            raise Abort(f"no free place on {name}")
        spot = (best[0], best[1], z1 + half[2] + 0.01)
        self.spots[name] = spot
        return spot

    def approach(
        self, point: tuple[float, float, float], target: str, grid: Any = None
    ) -> tuple[float, float, float]:
        """A base pose (x, y, yaw) from which the gripper reaches `point`; `grid`: the
        free cells already worked out for a route that ends in the target's room."""
        world = self.world
        body = world.bodies.get(target)
        room = self.room_at(point[0], point[1]) if target not in world.floor.rooms else target
        if target in world.floor.rooms:
            free = self.free([room])
            goal = self.nearest_free(free, (point[0], point[1]))
            return (goal[0], goal[1], self.robot.pose()[2])
        free = grid if grid is not None else self.free([room])
        container = self.container_of(target)
        fronts: list[float]
        shell = body if body is not None and body.kind == "shell" else container
        if shell is not None and shell.front is not None:
            fronts = [math.atan2(-shell.front[1], -shell.front[0])]
        else:
            # square to the object's faces first: fingers on faces, not on corners
            fronts = [k * math.pi / 2 for k in range(4)] + [
                k * math.pi / 8 for k in range(16) if k % 4
            ]
        best: tuple[float, tuple[float, float, float]] | None = None
        x0 = self.robot.grip_x0
        person = body is not None and body.kind == "human"
        # a person is approached to where the clearance allows; the arm does the rest
        first, count = (1.0, 40) if person else (x0, 18)
        for heading in fronts:
            for k in range(count):
                d = first + k * 0.05
                bx, by = point[0] - d * math.cos(heading), point[1] - d * math.sin(heading)
                c = world.floor.cell((bx, by))
                tip = (bx + (x0 + 0.06) * math.cos(heading), by + (x0 + 0.06) * math.sin(heading))
                if free[c] and not self.tip_blocked(tip, point[2], target):
                    # a face-on pose is preferred unless a diagonal one is much nearer
                    cost = d + (0.0 if heading % (math.pi / 2) < 1e-9 else 0.3)
                    if best is None or cost < best[0]:
                        best = (cost, (bx, by, heading))
                    break
        if best is None:
            raise Abort(f"no place to stand within reach of {target}")
        return best[1]

    def tip_blocked(self, tip: tuple[float, float], z: float, target: str) -> bool:
        """Would the retracted gripper, going from the driving height to `z`, hit
        something standing there (a shelf above the table it reaches over)?"""
        low = min(z, NAV_LIFT_M) - 0.03
        own = self.world.bodies.get(target)
        reach_into = own is not None and own.kind == "shell"  # through its open side
        for name, rect in self.world.floor.footprints:
            if (name == target and not reach_into) or self.world.tops.get(name, 0.0) <= low:
                continue
            if rect.contains(tip[0], tip[1], margin=-0.04):
                return True
        return False

    def container_of(self, name: str) -> Body | None:
        spec = self.specs.get(name)
        if spec is not None and spec.inside is not None:
            return self.world.bodies.get(spec.inside)
        return None

    def free(self, rooms: list[str], ignore: tuple[str, ...] = ()) -> Any:
        """Where the base may drive along `rooms`: around furniture, and away from people
        and obstacles by the clearance it must keep. Where it is already nearer than
        that (an obstacle appeared next to it), it may move away but not closer."""
        spec = self.world.doc.robots[0]
        keep = spec.min_obstacle_distance_m + 0.05
        extra = 0.0  # the base's corners are nearest when driving past
        discs = []
        for d in self.world.discs():
            near = math.dist((self.robot.x, self.robot.y), (d.x, d.y)) - ROBOT_RADIUS_M - extra
            allowed = min(d.radius_m + keep, max(near - 0.02, d.radius_m))
            discs.append(Disc(d.name, d.x, d.y, allowed + extra))
        return self.world.floor.free_cells(
            rooms,
            robot_radius_m=ROBOT_RADIUS_M,
            body_half_width_m=BODY_HALF_WIDTH_M,
            discs=discs,
            keep_away_m=0.0,
            ignore=ignore,
            also=[b for b in self.world.floor.bands if b.contains(self.robot.x, self.robot.y)],
        )

    def nearest_free(self, free: Any, p: tuple[float, float]) -> tuple[float, float]:
        import numpy as np

        idx = np.argwhere(free)
        if len(idx) == 0:
            raise Abort("no free floor left")
        c = self.world.floor.cell(p)
        k = int(np.argmin(((idx - np.array(c)) ** 2).sum(axis=1)))
        return self.world.floor.point((int(idx[k][0]), int(idx[k][1])))

    def back_off(self) -> Generator[None, None, None]:
        """Reverse away from what stands in front before turning: the gripper and what
        it holds sweep a circle wider than the base."""
        r = self.robot
        reach = SWEEP_RADIUS_M + 0.15
        nearest = min(
            (_rect_distance(rect, (r.x, r.y)) for _, rect in self.world.floor.footprints),
            default=math.inf,
        )
        if nearest >= reach - ROBOT_RADIUS_M + BODY_HALF_WIDTH_M:
            return
        back = min(0.5, reach - nearest)
        hx, hy = -math.cos(r.yaw), -math.sin(r.yaw)
        goal = (r.x + hx * back, r.y + hy * back)
        if not self.free([self.room_at(r.x, r.y)])[self.world.floor.cell(goal)]:
            return
        assert self.action is not None
        speed = min(BACK_OFF_MPS, self.limits().max_velocity_mps)  # never over the validated
        travelled = 0.0
        while travelled < back:
            step = min(speed * DT, back - travelled)
            r.x += hx * step
            r.y += hy * step
            travelled += step
            yield

    def room_route(self, start: str, goal: str, avoid: list[list[str]] | None = None) -> list[str]:
        if start == goal:
            return [start]
        path = self.hooks.route(start, goal, avoid or [])
        if path is None:
            raise Abort(f"no open route from {start} to {goal}")
        return path

    def navigate(self, target: str, action: Action) -> Generator[None, None, None]:
        yield from self.move_arm(extension=0.0, roll=0.0)
        yield from self.back_off()
        yield from self.move_arm(lift=NAV_LIFT_M)
        point = self.target_point(target)
        x, y, _ = self.robot.pose()
        goal_room = (
            self.room_at(point[0], point[1]) if target not in self.world.floor.rooms else target
        )
        route = self.room_route(self.room_at(x, y), goal_room)
        self.ex.route_path = route
        # this plan takes in everything reported so far: nothing is left to look at
        self.fresh, self.force_halt = [], False
        pose = self.approach(point, target)
        try:
            path = self.world.floor.plan((x, y), (pose[0], pose[1]), self.free(route))
        except NotFound as exc:
            route, path, pose = yield from self.reroute(
                route, goal_room, (point, target), exc.message, None
            )
        limit = self.limits().max_velocity_mps
        # the validator slows a robot in a room with a person; every route gets the same,
        # whoever is there now (a person may have come in since the plan was validated)
        vmax = min(limit, self.near_people_cap(route))
        while True:
            self.confirm()
            self.world_changed = False
            self.ex.path = list(path)
            arrived = yield from self.follow(path, vmax)
            if arrived:
                break
            halt_at = self.halted_at  # when follow() stopped the robot
            command = self.fresh[-1] if self.fresh else None
            reason = (
                f"{command.name} in the way"
                if command and not command.unknown
                else f"a change the bridge could not place ({command.name})"
                if command
                else "an obstacle or a person too close"
            )
            route, path, pose = yield from self.reroute(
                route, goal_room, (point, target), reason, command, halt_at
            )
            vmax = min(limit, self.near_people_cap(route))
        yield from self.turn_to(pose[2])

    def confirm(self, also: Sequence[ObstacleCommand] = ()) -> None:
        """Drive only once the EKG has every obstacle this robot reported: the world
        model others plan on must agree with the one it drives by."""
        for seen in [*self.seen.values(), *also]:
            if seen.source != "injected" or seen.name in self.confirmed:
                continue
            if not self.wait_for(seen.ekg_ready, EKG_WAIT_S) or not seen.ekg_ok:
                raise Abort(f"the EKG did not take {seen.name}; not moving without it")
            self.confirmed.add(seen.name)

    def wait_for(self, event: threading.Event, timeout_s: float) -> bool:
        """Wait for `event` with the robot halted, still taking the inbox (a cancel)."""
        deadline = time.perf_counter() + timeout_s
        while not event.wait(0.05):
            self.take_inbox()
            if self.cancelled:
                raise Abort("cancelled")
            if time.perf_counter() > deadline:
                return False
        return True

    def wait_out(self, people: list[str]) -> Generator[None, None, bool]:
        """Halted before people in the way: give them PERSON_WAIT_S to step aside (a
        person in a doorway usually does) before driving around them; True if they did."""
        for _ in range(int(PERSON_WAIT_S * CONTROL_HZ)):
            self.robot_stop()
            if not any(p in self.world.bodies and self.in_the_way_named(p) for p in people):
                return True
            yield
        return False

    def in_the_way_named(self, name: str) -> bool:
        x, y, _ = self.world.position(name)
        probe = ObstacleCommand(name, x, y, self.world.bodies[name].half[0], 0.0, kind="human")
        return self.in_the_way(probe)

    def near_people_cap(self, route: list[str]) -> float:
        """NEAR_PEOPLE_MPS when a person is in a room of `route`, else no cap."""
        for disc in self.world.discs():
            if self.world.bodies[disc.name].kind != "human":
                continue
            room, _ = self.world.floor.where(disc.x, disc.y)
            if room in route:
                return NEAR_PEOPLE_MPS
        return math.inf

    def reroute(
        self,
        route: list[str],
        goal_room: str,
        goal: tuple[tuple[float, float, float], str],
        reason: str,
        command: ObstacleCommand | None,
        halt_at: float | None = None,
    ) -> Generator[
        None, None, tuple[list[str], list[tuple[float, float]], tuple[float, float, float]]
    ]:
        """Halted: the validator's route from here and a free path along it, or abort."""
        ex = self.ex
        ex.state = "halted"
        if halt_at is None:  # no path from the start: halted before it moved
            halt_at = time.perf_counter()
            self.halted_wall = time.time()
        hx, hy, _ = self.robot.pose()
        self.emit("halt", {"reason": reason, "route": route, "at": [round(hx, 3), round(hy, 3)]})
        x, y, _ = self.robot.pose()
        here = self.room_at(x, y)
        # what the robot saw goes with the question: the validator must not route
        # through it even before the EKG has applied the observation
        avoid = [c.between for c in self.seen.values() if c.between is not None]
        looked_at, self.fresh, self.force_halt = self.fresh, [], False
        people = [c.name for c in looked_at if c.kind == "human" and not c.cleared]
        if people and (yield from self.wait_out(people)):
            ex.recoveries.append(f"{self.t:.2f} s waited for {', '.join(people)} to pass")
            self.emit("recovery", {"kind": "waited", "for": people})
            x, y, _ = self.robot.pose()
        new_route: list[str] | None = None
        path: list[tuple[float, float]] = []
        why = f"no route leads from {here} to {goal_room}"
        decided: float | None = None
        decided_wall: float | None = None
        pose = (x, y, 0.0)
        try:
            proposed = self.room_route(here, goal_room, avoid)
            decided = time.perf_counter()
            decided_wall = time.time()
            grid = self.free(proposed)
            pose = self.approach(*goal, grid=grid)  # where to stand may have changed too
            path = self.world.floor.plan((x, y), (pose[0], pose[1]), grid)
            new_route = proposed
        except Abort as exc:
            why = str(exc)
        except NotFound as exc:
            why = f"the validator's route {' -> '.join(proposed)} has no free way ({exc.message})"
        planned = time.perf_counter()
        origin = command.reported_at if command is not None else halt_at
        entry = Reroute(
            at_s=round(self.t, 3),
            action_id=ex.action_id,
            reason=reason,
            old_path=list(route),
            new_path=new_route,
            halt_ms=round(max(0.0, halt_at - origin) * 1e3, 3),
            decision_ms=round(((decided or planned) - origin) * 1e3, 3),
            path_ms=round((planned - origin) * 1e3, 3),
            source=command.source if command is not None else "monitor",
            halted_at=round(self.halted_wall, 6),
            decided_at=None if decided_wall is None else round(decided_wall, 6),
        )
        ex.reroutes.append(entry)
        if new_route is None:
            raise Abort(f"{reason}, and {why}")
        self.confirm(looked_at)
        # the simulation stood still while the world was asked: do not race to catch up
        self.wall0 += time.perf_counter() - halt_at
        self.emit("reroute", entry.model_dump())
        self.emit("resume", {"route": new_route})
        ex.route_path = new_route
        ex.state = "running"
        yield
        return new_route, path, pose

    def follow(self, path: list[tuple[float, float]], vmax: float) -> Generator[None, None, bool]:
        """Drive along `path`; False when halted because the way is no longer free."""
        r = self.robot
        self.speed = 0.0
        for index, (wx, wy) in enumerate(path[1:], start=1):
            self.waypoint = index
            while True:
                if self.world_changed:
                    # stop first, think second: a brief pause costs nothing
                    self.world_changed = False
                    self.robot_stop()
                    self.halted_at = time.perf_counter()
                    self.halted_wall = time.time()
                    if self.force_halt or not self.path_free(path):
                        return False
                    self.fresh = []  # looked at: the way is still free
                    vmax = min(vmax, self.near_people_cap(self.ex.route_path))
                x, y = r.x, r.y
                dist = math.dist((x, y), (wx, wy))
                if dist < 0.02:
                    break
                heading = math.atan2(wy - y, wx - x)
                err = wrap_angle(heading - r.yaw)
                self.steer(err)
                if abs(err) > 0.15:
                    self.speed = max(0.0, self.speed - ACCEL_MPS2 * DT)
                else:
                    target = min(vmax * 0.95, math.sqrt(2 * ACCEL_MPS2 * max(dist, 0.0)))
                    self.speed = min(target, self.speed + ACCEL_MPS2 * DT)
                step = min(self.speed * DT, dist)
                r.x += step * math.cos(heading)
                r.y += step * math.sin(heading)
                yield
        self.speed = 0.0
        yield from self.wait(0.2)
        return True

    def path_free(self, path: list[tuple[float, float]]) -> bool:
        """Is the rest of `path` still free? The same grid and line test the planner
        used, on the world as it is now (the cells around the robot count as free)."""
        floor = self.world.floor
        grid = self.free(self.ex.route_path or [self.room_at(self.robot.x, self.robot.y)])
        here = floor.cell((self.robot.x, self.robot.y))
        grid[max(here[0] - 1, 0) : here[0] + 2, max(here[1] - 1, 0) : here[1] + 2] = True
        rest = [(self.robot.x, self.robot.y), *self.remaining(path)]
        for a, b in zip(rest, rest[1:], strict=False):
            if not floor.visible(floor.cell(a), floor.cell(b), grid):
                return False
        return True

    def remaining(self, path: list[tuple[float, float]]) -> list[tuple[float, float]]:
        """The waypoints of `path` still ahead of the robot."""
        return path[min(self.waypoint, len(path) - 1) :] if path else []

    def turn_to_target(self, name: str) -> Iterator[None]:
        px, py, _ = self.target_point(name)
        yield from self.turn_to(math.atan2(py - self.robot.y, px - self.robot.x))


def _rect_distance(rect: Rect, p: tuple[float, float]) -> float:
    dx = max(abs(p[0] - rect.cx) - rect.sx / 2, 0.0)
    dy = max(abs(p[1] - rect.cy) - rect.sy / 2, 0.0)
    return math.hypot(dx, dy)


def obstacle_point(
    world: SimWorld,
    *,
    location: str | None,
    between: list[str] | None,
    position: list[float] | None,
    path: list[tuple[float, float]] | None = None,
) -> tuple[float, float, list[str] | None, str | None]:
    """Where an obstacle goes, and where the EKG should be told it is (a corridor or a room)."""
    floor = world.floor
    if position is not None:
        x, y = position
    elif between is not None:
        band = floor.band(between[0], between[1])
        if band is None:
            raise NotFound(f"no corridor between {between[0]} and {between[1]}")
        x, y = band.middle
    else:
        assert location is not None
        rect = floor.rooms.get(location)
        if rect is None:
            raise NotFound(f"no room named {location}")
        point = first_inside(path, rect) if path else None
        x, y = point if point is not None else (rect.cx, rect.cy)
    room, band_pair = floor.where(x, y)
    if band_pair is not None:
        return x, y, list(band_pair), None
    if room is None:
        raise NotFound(f"({x:.2f}, {y:.2f}) is on no floor of the scene")
    return x, y, None, room
