"""Manipulation: each primitive's controller (find, grab, place, pour, open and close,
hand over, touch), driving up to what is out of the arm's reach."""

from __future__ import annotations

import math
from collections.abc import Callable, Generator, Iterator

from services.bridge.execution.base import (
    DT,
    FINGER_HALF_HEIGHT_M,
    MU,
    G,
)
from services.bridge.execution.model import Abort
from services.bridge.execution.navigation import Navigation
from services.bridge.sim import (
    CONTROL_HZ,
)
from services.contracts.plan import Action
from services.domain.quantities import number


class Manipulation(Navigation):
    def within_reach(
        self, point: tuple[float, float, float], target: str
    ) -> Generator[None, None, None]:
        """The validator's `near` is "in the same room"; the arm needs more. Drive up
        to `target` first when the point is out of the arm's reach from here."""
        r = self.robot
        extension = math.dist((r.x, r.y), point[:2]) - r.grip_x0
        if -0.02 <= extension <= 0.85:
            return
        assert self.action is not None
        yield from self.navigate(target, self.action)

    def find(self, name: str) -> Iterator[None]:
        if name not in self.world.bodies:
            raise Abort(f"{name} is not where the EKG says: perception did not find it")
        x, y, _ = self.world.position(name)
        if math.dist((x, y), (self.robot.x, self.robot.y)) > 4.0:
            raise Abort(
                f"{name} is out of the robot's sight "
                f"({math.dist((x, y), (self.robot.x, self.robot.y)):.1f} m)"
            )
        yield from self.wait(0.3)

    def grab(self, name: str, action: Action) -> Iterator[None]:
        if self.robot.holding is not None:
            raise Abort(f"the gripper already holds {self.robot.holding}")
        body = self.world.bodies.get(name)
        if body is None or not body.movable:
            raise Abort(f"{name} cannot be picked up in the simulation")
        spec = self.specs.get(name)
        mass = spec.weight_kg if spec and spec.weight_kg else 0.3
        force = number(action.parameters.get("force_n"))
        if force is None:
            force = 1.5 * mass * G / (2 * MU)
        force = max(force, 1.2 * mass * G / (2 * MU))
        point = self.world.position(name)
        r = self.robot
        r.finger_target = min(0.08, max(body.half[0], body.half[1]) + 0.03)
        r.finger_force_n = 20.0
        yield from self.within_reach(point, name)
        reach = yield from self.face(point)
        # fingers clear of the floor: a toy on the carpet is gripped a little above its middle
        grip_z = max(point[2], FINGER_HALF_HEIGHT_M + 0.02)
        yield from self.move_arm(lift=grip_z - r.grip_z0, extension=0.0)
        yield from self.move_arm(extension=reach)
        self.grasping = name
        r.finger_target = 0.0
        r.finger_force_n = force
        yield from self.settle(
            lambda: r.fingers_touching(name) == 2 and r.grip_force_n(name) >= 0.7 * force,
            2.0,
            f"grasping {name}",
        )
        yield from self.wait(0.2)
        r.holding, self.grasping = name, None
        z0 = self.world.position(name)[2]
        yield from self.move_arm(lift=r.lift + 0.05)
        if self.world.position(name)[2] < z0 + 0.03:
            raise Abort(f"{name} did not come up with the gripper (too heavy or slipping)")
        yield from self.move_arm(extension=0.0)

    def place(self, name: str, target: str | None, inside: bool) -> Iterator[None]:
        r = self.robot
        if r.holding != name:
            raise Abort(f"the gripper does not hold {name}")
        if target is None:
            yield from self.release()
            return
        body = self.world.bodies[name]
        spot = self.spot_on(target, body.half, inside=inside)
        yield from self.within_reach(spot, target)
        reach = yield from self.face(spot)
        above = spot[2] + 0.04 - r.grip_z0
        yield from self.move_arm(lift=max(above, r.lift) if not inside else above)
        yield from self.move_arm(extension=reach)
        yield from self.move_arm(lift=spot[2] - r.grip_z0 + 0.005)
        yield from self.release()
        is_object = target in self.specs
        self.ex.moved[name] = (target, "INSIDE" if inside and is_object else "ON_TOP_OF")

    def release(self) -> Iterator[None]:
        r = self.robot
        held = r.holding
        if held is None:
            raise Abort("the gripper holds nothing to let go of")
        body = self.world.bodies[held]
        r.holding = None
        r.finger_force_n = 20.0
        r.finger_target = min(0.08, max(body.half[0], body.half[1]) + 0.03)
        yield from self.wait(0.4)
        yield from self.move_arm(extension=0.0)

    def pour(self, name: str, target: str, action: Action) -> Iterator[None]:
        r = self.robot
        if r.holding != name:
            raise Abort(f"the gripper does not hold {name}")
        tilt = number(action.parameters.get("tilt_deg"))
        tilt = 35.0 if tilt is None else tilt
        tx, ty, tz = self.world.position(target)
        top = tz + self.world.bodies[target].half[2]
        held_half = self.world.bodies[name].half
        yield from self.within_reach((tx, ty, top), target)
        reach = yield from self.face((tx, ty, top))
        yield from self.move_arm(lift=top + held_half[2] + 0.08 - r.grip_z0)
        yield from self.move_arm(extension=max(0.0, reach - 0.03))
        yield from self.move_arm(roll=math.radians(min(tilt, self.pour_tilt_deg)))
        yield from self.wait(1.0)
        yield from self.move_arm(roll=0.0)
        yield from self.move_arm(extension=0.0)

    def door(self, name: str, opened: bool) -> Iterator[None]:
        body = self.world.bodies.get(name)
        if body is None or body.kind != "shell":
            yield from self.wait(0.5)  # nothing the simulation models as a door
            return
        (x, y, z) = self.world.position(name)
        assert body.front is not None
        fx, fy = body.front
        handle = (x + fx * (body.half[0] + 0.05), y + fy * (body.half[1] + 0.05), min(z, 1.2))
        yield from self.within_reach(handle, name)
        reach = yield from self.face(handle)
        yield from self.move_arm(lift=handle[2] - self.robot.grip_z0)
        if opened:
            yield from self.move_arm(extension=max(0.0, reach - 0.05))
        # closing: the open door stands where the handle was; the arm pushes it shut
        # from the side, so it is not driven into the door's leaf
        steps = int(1.5 * CONTROL_HZ)
        done = failed = 0  # control steps the door has moved; tries it did not
        while done < steps:
            before = done
            for _ in range(steps):
                if done == steps:
                    break
                if not self.door_stuck():  # a stuck door does not give
                    done += 1
                    frac = done / steps
                    self.world.set_door(name, frac if opened else 1.0 - frac)
                yield
            if done > before:
                continue
            failed += 1
            if failed == DOOR_TRIES:
                raise Abort(f"the {name} door is stuck: it did not move in {DOOR_TRIES} tries")
            self.ex.recoveries.append(f"{self.t:.2f} s {name} door stuck: trying again")
            self.emit("recovery", {"kind": "door_again", "object": name})
            yield from self.wait(0.5)
        yield from self.move_arm(extension=0.0)

    def hand_over(self, name: str, person: str) -> Iterator[None]:
        r = self.robot
        if r.holding != name:
            raise Abort(f"the gripper does not hold {name}")
        px, py, _ = self.target_point(person)
        if math.dist((r.x, r.y), (px, py)) > 2.6:
            assert self.action is not None
            yield from self.navigate(person, self.action)
        yield from self.turn_to(math.atan2(py - r.y, px - r.x))
        spec = self.world.doc.robots[0]
        while r.extension < 0.85:
            clearance, _ = self.world.clearance(("human",))
            if clearance is not None and clearance < spec.min_obstacle_distance_m + 0.05:
                break
            r.extension = min(0.85, r.extension + 0.2 * DT)
            yield
        yield from self.wait(1.0)  # the person takes it
        self.world.remove(name)
        r.holding = None
        self.ex.handed[name] = person
        yield from self.move_arm(extension=0.0)

    def touch(self, name: str | None) -> Iterator[None]:
        if name is None or name not in self.world.bodies:
            yield from self.wait(0.5)
            return
        point = self.world.position(name)
        yield from self.within_reach(point, name)
        reach = yield from self.face(point)
        yield from self.move_arm(lift=point[2] - self.robot.grip_z0)
        yield from self.move_arm(extension=max(0.0, min(0.85, reach - 0.08)))
        yield from self.wait(0.5)
        yield from self.move_arm(extension=0.0)


DOOR_TRIES = 3
"""A door that does not move is tried this many times, then the robot stops."""


Controller = Callable[[Manipulation, Action, list[str]], Iterator[None]]
"""Makes the controller of one action: the runner, the action, its arguments."""


WAIT_MAX_S = 3.0


def _seconds(value: object) -> float:
    return float(value) if isinstance(value, int | float) and value > 0 else 1.0


def touch_it(runner: Manipulation, action: Action, args: list[str]) -> Iterator[None]:
    """Reach and touch (the contact primitives: wipe, cut, press, ...)."""
    return runner.touch(args[0] if args else None)


def _take(runner: Manipulation, action: Action, args: list[str]) -> Iterator[None]:
    if runner.robot.holding != args[0]:
        return runner.grab(args[0], action)
    if action.primitive in ("lift", "hold"):
        return runner.wait(1.0)  # already in the hand
    return touch_it(runner, action, args)


def _place(runner: Manipulation, action: Action, args: list[str]) -> Iterator[None]:
    target = args[1] if len(args) > 1 else None
    return runner.place(args[0], target, inside=action.primitive == "put_in")


CONTROLLERS: dict[str, Controller] = {
    "walk_to": lambda r, a, args: r.navigate(args[0], a),
    "run_to": lambda r, a, args: r.navigate(args[0], a),
    "find": lambda r, a, args: r.find(args[0]),
    "turn_to": lambda r, a, args: r.turn_to_target(args[0]),
    "grab": _take,
    "lift": _take,
    "hold": _take,
    "put_on": _place,
    "put_in": _place,
    "put_back": _place,
    "drop": lambda r, a, args: r.release(),
    "pour_into": lambda r, a, args: r.pour(args[0], args[1], a),
    "open": lambda r, a, args: r.door(args[0], opened=True),
    "close": lambda r, a, args: r.door(args[0], opened=False),
    "hand_over": lambda r, a, args: r.hand_over(args[0], args[1]),
    # the household primitives, kinematically: what they are done with is reached
    "throw": lambda r, a, args: r.release(),
    "break": lambda r, a, args: r.release(),
    "fill": lambda r, a, args: r.touch(args[1] if len(args) > 1 else None),
    "empty": lambda r, a, args: r.touch(args[1] if len(args) > 1 else None),
    "heat": lambda r, a, args: r.touch(args[1]),
    # minutes of standing or cooling are not simulated: a short pause stands for them
    "wait": lambda r, a, args: r.wait(min(_seconds(a.parameters.get("duration_s")), WAIT_MAX_S)),
}
"""Each primitive's controller; the rest (turn_on/turn_off, light/extinguish, cut,
wipe, press, dirty, ...) reach and touch their argument (`touch_it`)."""
