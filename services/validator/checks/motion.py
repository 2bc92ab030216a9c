"""Motion: where the robot starts (clear of people and obstacles), reachability over
open corridors, clearance on the route and the speed near people."""

from __future__ import annotations

import math

from services.contracts.ekg import Entity
from services.contracts.errors import NotFound
from services.contracts.plan import Action
from services.domain.limits import (
    NEAR_PEOPLE_MPS,
)
from services.domain.primitives import Primitive
from services.domain.routing import shortest_route
from services.validator.checks.base import PassBase, velocity_of


class MotionChecks(PassBase):
    def _start_pose(self) -> None:
        """The robot must not start inside a person or an obstacle the EKG knows of; one
        nearer than the clearance makes the robot leave at the near-people speed."""
        robot = self.world.robot
        assert robot is not None
        if robot.position is None:
            here = [o.name for o in self.world.obstructions if o.room == robot.location]
            if here:
                self.check(
                    None,
                    "collision",
                    False,
                    f"the EKG does not say where {robot.name} stands in {robot.location}, "
                    f"and {', '.join(here)} {'is' if len(here) == 1 else 'are'} there: its "
                    "clearance at the start is unknown",
                    evidence=here,
                )
            return
        x, y = robot.position
        close: list[tuple[float, str]] = []
        for other in self.world.obstructions:
            gap = other.gap_m(robot)
            assert gap is not None
            if gap < 0.0:
                self.check(
                    None,
                    "collision",
                    False,
                    f"{robot.name} at ({x:.2f}, {y:.2f}) overlaps the {other.kind} "
                    f"{other.name} (gap {gap:.2f} m): it cannot move without touching it",
                    value=gap,
                    limit=0.0,
                    unit="m",
                    evidence=[other.name],
                )
            elif gap < robot.min_obstacle_distance_m:
                close.append((gap, other.name))
        if close:
            gap, name = min(close)
            self._leave_slowly = (
                f"{robot.name} starts {gap:.2f} m from {name}, under its "
                f"{robot.min_obstacle_distance_m:.2f} m clearance: at most {NEAR_PEOPLE_MPS} m/s"
            )
            self.check(
                None,
                "collision",
                True,
                self._leave_slowly,
                value=gap,
                limit=robot.min_obstacle_distance_m,
                unit="m",
                evidence=[n for _, n in sorted(close)],
            )

    def _navigate(self, action: Action, primitive: Primitive, target: Entity) -> None:
        robot = self.world.robot
        assert robot is not None
        room = self.world.room_of(target.name)
        if room is None or self.state.room is None:
            where = "the robot" if self.state.room is None else target.name
            self.check(action, "reachability", False, f"the EKG does not say where {where} is")
            return
        try:
            route = shortest_route(
                self.world.corridors, self.state.room, room, self.world.blocked_locations
            )
        except NotFound as exc:
            self.check(action, "reachability", False, exc.message, evidence=[self.state.room, room])
            return
        self.check(
            action,
            "reachability",
            True,
            f"{room} is reachable: {' -> '.join(route.path)}",
            value=route.distance_m,
            unit="m",
            evidence=route.path,
        )
        planned = action.parameters.get("route")
        if isinstance(planned, list) and [str(p) for p in planned] != route.path:
            action.parameters["route"] = route.path
            self.correct(
                action,
                "parameters.route",
                planned,
                route.path,
                "the planned route is not the shortest open one (a corridor may be blocked)",
            )
        by_pair = {(c.source, c.target): c for c in self.world.corridors}
        clearances = [
            c for a, b in zip(route.path, route.path[1:], strict=False)
            if (c := by_pair[(a, b)].clearance_m) is not None
        ]  # fmt: skip
        narrowest = min(clearances, default=None)
        people = self.world.people_in(route.path)
        evidence = [f"{p} in {self.world.people[p]}" for p in people]
        if narrowest is not None:
            ok = narrowest >= robot.min_obstacle_distance_m
            self.check(
                action,
                "collision",
                ok,
                f"narrowest clearance on the route {narrowest:.2f} m "
                f"{'>=' if ok else '<'} {robot.min_obstacle_distance_m:.2f} m",
                value=narrowest,
                limit=robot.min_obstacle_distance_m,
                unit="m",
                evidence=evidence or route.path,
            )
        else:
            self.check(
                action, "collision", True, "no corridor on the route (same room)", evidence=evidence
            )
        self._speed(action, primitive, people, robot.max_velocity_mps)
        self._sensors(action, "collision", ("clearance", "velocity", "proximity"))
        # distance: corridors, plus the last stretch to the target's position in its room
        distance = route.distance_m
        if target.position is not None and self.state.position is not None and route.hops == 0:
            distance += math.dist(self.state.position, target.position)
        velocity = velocity_of(action) or robot.max_velocity_mps
        self.state.distance_m += distance
        self.state.time_s += distance / max(velocity, 0.05)
        self.state.room = room
        self.state.position = target.position or self.state.position
        self.waypoints.append(("visit", room))

    def _speed(
        self, action: Action, primitive: Primitive, people: list[str], max_mps: float
    ) -> None:
        slow, self._leave_slowly = self._leave_slowly, None  # the first move only
        limit = NEAR_PEOPLE_MPS if people or slow else max_mps
        reason = (
            f"{', '.join(people)} on the route: at most {NEAR_PEOPLE_MPS} m/s"
            if people
            else slow
            if slow
            else (f"the robot's max_velocity_mps is {max_mps}")
        )
        velocity = velocity_of(action)
        if primitive.name == "run_to" and velocity is None:
            velocity = max_mps
        if velocity is not None and velocity > limit + 1e-9:
            action.safety["max_velocity_mps"] = limit
            for key in ("velocity_mps", "max_velocity_mps"):
                if key in action.parameters:
                    action.parameters[key] = limit
            self.correct(action, "safety.max_velocity_mps", velocity, limit, reason)
        elif (people or slow) and velocity is None:
            action.safety["max_velocity_mps"] = limit
            self.correct(action, "safety.max_velocity_mps", None, limit, reason)
