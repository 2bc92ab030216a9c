"""Plan execution on the simulated robot, under the runtime safety monitor.

An `Execution` runs in its own thread with its own `SimWorld`. Each action of the
plan maps to a controller: a generator that sets the robot's commands and yields once
per control step (60 Hz; four 240 Hz physics steps). Between steps the runner reads
the physics, runs the monitor against the action's validated limits, takes commands
from the inbox (an injected obstacle, a critical EKG event, a cancel) and publishes
telemetry. Navigation follows the validator's room route on the floor plan; when an
obstacle or a person is in the way it halts at once, asks the validator for a route
from where it stands with the corridor it saw avoided, and resumes on the new route
once the EKG has the obstacle too, or aborts, saying why.
"""

from __future__ import annotations

import math
import queue
import threading
import time
from collections.abc import Callable, Generator, Iterator, Sequence
from dataclasses import dataclass, field
from typing import Any, Literal

import structlog

from services.bridge import monitor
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
    ActionRecord,
    ExecutionMetrics,
    ExecutionState,
    ExecutionStatus,
    Reroute,
    Telemetry,
    Violation,
)
from services.contracts.errors import NotFound, SafeplanError
from services.contracts.plan import Action, TaskPlan
from services.contracts.validator import ValidationReport
from services.domain.limits import NEAR_PEOPLE_MPS
from services.domain.quantities import number

log = structlog.get_logger(__name__)
DT = 1.0 / CONTROL_HZ
ACCEL_MPS2 = 0.8
YAW_RATE = 0.8  # rad/s
YAW_ACCEL = 1.5  # rad/s²
TELEMETRY_EVERY = CONTROL_HZ // 10  # 10 Hz of simulated time
EKG_WAIT_S = 6.0  # for the EKG's answer on an obstacle (its HTTP timeout is 5 s)
CLOSING_IN_ABORT_S = 0.5  # under the clearance and still closing in for this long: abort
BACK_OFF_MPS = 0.2  # reversing away from furniture before a turn
POUR_TILT_DEG = 45.0  # V_pour's tilt limit when the scene has no pour_tilt_limit
FINGER_HALF_HEIGHT_M = 0.025
NAV_LIFT_M = 1.1  # the gripper drives above tables, counters and chairs
MU = 1.0  # friction assumed between fingers and objects when a plan gives no force
G = 9.81


class Abort(Exception):
    """The execution cannot go on safely; the message says why."""


@dataclass
class ObstacleCommand:
    name: str
    x: float
    y: float
    radius_m: float
    reported_at: float  # perf_counter when the bridge heard of it
    source: str = "injected"
    between: list[str] | None = None  # the corridor it is in, when it is in one
    cleared: bool = False  # it is gone: take it out of the world
    unknown: bool = False  # an event the bridge could not resolve: halt and ask
    kind: str = "obstacle"  # or "human"
    ekg_ready: threading.Event = field(default_factory=threading.Event)
    ekg_ok: bool = True  # the EKG has it (an injected one: once its answer says so)

    def __post_init__(self) -> None:
        if self.source != "injected" or self.cleared:  # from the EKG: the EKG has it
            self.ekg_ready.set()


@dataclass
class Hooks:
    """What the runner needs of the outside world (blocking calls, thread-safe)."""

    route: Callable[[str, str, list[list[str]]], list[str] | None]
    publish: Callable[[Telemetry], None]
    finished: Callable[[Execution], None]


@dataclass
class Execution:
    id: str
    plan: TaskPlan
    report: ValidationReport
    time_scale: float
    state: ExecutionState = "starting"
    step: int = 0
    action_id: str | None = None
    violations: list[Violation] = field(default_factory=list)
    reroutes: list[Reroute] = field(default_factory=list)
    actions: list[ActionRecord] = field(default_factory=list)
    reason: str | None = None
    trace_recorded: bool = False
    outcomes_reported: bool = False
    inbox: queue.SimpleQueue[Any] = field(default_factory=queue.SimpleQueue)
    route_path: list[str] = field(default_factory=list)
    moved: dict[str, tuple[str, str]] = field(default_factory=dict)  # object -> (on/in, type)
    path: list[tuple[float, float]] = field(default_factory=list)  # the base's planned path
    started_at: float = 0.0
    final_pose: tuple[float, float, str, str | None] | None = None  # x, y, room, holding
    metrics: dict[str, float] = field(
        default_factory=lambda: {
            "max_grip_force_n": 0.0,
            "min_clearance_m": math.inf,
            "max_tilt_deg": 0.0,
            "max_velocity_mps": 0.0,
            "duration_s": 0.0,
            "distance_m": 0.0,
            "steps": 0,
            "wall_s": 0.0,
        }
    )
    world: SimWorld | None = None
    thread: threading.Thread | None = None

    @property
    def finished(self) -> bool:
        return self.state in ("succeeded", "aborted", "failed")

    def status(self) -> ExecutionStatus:
        m = self.metrics
        return ExecutionStatus(
            execution_id=self.id,
            plan_id=self.plan.plan_id,
            state=self.state,
            action_id=self.action_id,
            step=self.step,
            actions_total=len(self.plan.actions),
            verdict=self.report.verdict,
            violations=list(self.violations),
            reroutes=list(self.reroutes),
            actions=list(self.actions),
            metrics=ExecutionMetrics(
                max_grip_force_n=round(m["max_grip_force_n"], 3),
                min_clearance_m=None
                if math.isinf(m["min_clearance_m"])
                else round(m["min_clearance_m"], 3),
                max_tilt_deg=round(m["max_tilt_deg"], 2),
                max_velocity_mps=round(m["max_velocity_mps"], 3),
                duration_s=round(m["duration_s"], 3),
                distance_m=round(m["distance_m"], 3),
                steps=int(m["steps"]),
                wall_s=round(m["wall_s"], 3),
            ),
            reason=self.reason,
            trace_recorded=self.trace_recorded,
            outcomes_reported=self.outcomes_reported,
        )


class Runner:
    """Runs one execution's actions in its thread."""

    def __init__(
        self, execution: Execution, world: SimWorld, hooks: Hooks, max_sim_s: float = 900.0
    ) -> None:
        self.ex = execution
        self.max_sim_s = max_sim_s
        self.world = world
        self.robot = world.robot
        self.hooks = hooks
        spec = world.doc.robots[0]
        self.robot_limits = {
            "max_grip_force_n": spec.max_grip_force_n,
            "max_velocity_mps": spec.max_velocity_mps,
            "min_obstacle_distance_m": spec.min_obstacle_distance_m,
        }
        self.specs = {o.name: o for o in world.doc.objects}
        self.held_props: dict[str, dict[str, Any]] = {}
        pour = next((c for c in world.doc.constraints if c.name == "pour_tilt_limit"), None)
        self.pour_tilt_deg = (
            pour.max_value if pour is not None and pour.max_value is not None else POUR_TILT_DEG
        )
        self.t = 0.0
        self.ticks = 0
        self.wall0 = time.perf_counter()
        self.action: Action | None = None
        self.grasping: str | None = None
        self.world_changed = False
        self.seen: dict[str, ObstacleCommand] = {}  # obstacles by name: routes avoid them
        self.fresh: list[ObstacleCommand] = []  # what changed since the last look
        self.force_halt = False
        self.confirmed: set[str] = set()  # injected obstacles the EKG has applied
        self.last_violation: dict[str, float] = {}
        self.lost_contact_s = 0.0
        self.cancelled = False
        self.spots: dict[str, tuple[float, float, float]] = {}
        self.last_xy = self.robot.pose()[:2]
        self.yaw_rate = 0.0
        self.speed = 0.0
        self.last_clearance: float | None = None
        self.closing_in_s = 0.0
        self.waypoint = 0
        self.halted_at = 0.0
        self.halted_wall = 0.0
        self.action_started = 0.0
        self.last_state_at = 0.0

    # --- the loop -------------------------------------------------------------------------

    def run(self) -> None:
        ex = self.ex
        ex.state = "running"
        self.emit("started", {"plan_id": ex.plan.plan_id, "actions": len(ex.plan.actions)})
        try:
            for i, action in enumerate(ex.plan.actions):
                ex.step, ex.action_id, self.action = i, action.id, action
                self.action_started = self.t
                self.emit(
                    "action",
                    {"action_id": action.id, "primitive": action.primitive, "args": action.args},
                )
                self.drive(self.controller(action))
                self.record(action, "succeeded")
            ex.state = "succeeded"
            self.emit("done", {"state": "succeeded"})
        except Abort as exc:
            self.fail(str(exc), "aborted")
        except SafeplanError as exc:
            self.fail(exc.message, "aborted")
        except Exception as exc:  # a controller bug must not leave the robot "running"
            log.exception("execution failed", execution=ex.id)
            self.fail(f"{type(exc).__name__}: {exc}", "failed")
        finally:
            ex.action_id = None if ex.state == "succeeded" else ex.action_id
            ex.metrics["wall_s"] = time.perf_counter() - self.wall0
            x, y, _ = self.robot.pose()
            try:
                room = self.room_at(x, y)
            except Abort:
                room = ""
            ex.final_pose = (round(x, 3), round(y, 3), room, self.robot.holding) if room else None
            self.hooks.finished(ex)

    def fail(self, reason: str, state: ExecutionState) -> None:
        ex = self.ex
        self.robot_stop()
        ex.state, ex.reason = state, reason
        if self.action is not None:
            self.record(self.action, "failed", reason)
            done = {a.action_id for a in ex.actions}
            for a in ex.plan.actions:
                if a.id not in done:
                    self.record(a, "skipped", started_s=self.t)
        self.emit("abort", {"reason": reason, "state": state})

    def record(
        self,
        action: Action,
        outcome: Literal["succeeded", "failed", "skipped"],
        message: str = "",
        started_s: float | None = None,
    ) -> None:
        self.ex.actions.append(
            ActionRecord(
                action_id=action.id,
                primitive=action.primitive,
                args=list(action.args),
                outcome=outcome,
                started_s=round(self.action_started if started_s is None else started_s, 3),
                ended_s=round(self.t, 3),
                message=message,
            )
        )

    def drive(self, controller: Iterator[None]) -> None:
        for _ in controller:
            self.tick()

    def tick(self) -> None:
        """One control step: physics, readings, monitor, inbox, telemetry, pacing."""
        self.world.step()
        self.t += DT
        self.ticks += 1
        ex = self.ex
        m = ex.metrics
        m["steps"] += 4
        m["duration_s"] = self.t
        x, y, _ = self.robot.pose()
        m["distance_m"] += math.dist((x, y), self.last_xy)
        self.last_xy = (x, y)
        readings = self.read(self.robot.odometry_mps)
        m["max_grip_force_n"] = max(m["max_grip_force_n"], readings.grip_force_n)
        if readings.clearance_m is not None:
            m["min_clearance_m"] = min(m["min_clearance_m"], readings.clearance_m)
        if readings.tilt_deg is not None and self.robot.holding is not None:
            m["max_tilt_deg"] = max(m["max_tilt_deg"], readings.tilt_deg)
        m["max_velocity_mps"] = max(m["max_velocity_mps"], readings.velocity_mps)
        self.watch(readings)
        self.take_inbox()
        now = time.perf_counter()
        # 10 Hz of simulated time, and never under 10 Hz of wall time (slow motion)
        if self.ticks % TELEMETRY_EVERY == 0 or now - self.last_state_at >= 0.1:
            self.last_state_at = now
            self.emit(
                "state",
                {
                    "action_id": ex.action_id,
                    "robot": self.robot.state(),
                    "readings": {
                        "grip_force_n": round(readings.grip_force_n, 3),
                        "clearance_m": None
                        if readings.clearance_m is None
                        else round(readings.clearance_m, 3),
                        "clearance_to": readings.clearance_to,
                        "tilt_deg": None
                        if readings.tilt_deg is None
                        else round(readings.tilt_deg, 2),
                        "velocity_mps": round(readings.velocity_mps, 3),
                    },
                    "route": ex.route_path,
                },
            )
        if ex.time_scale > 0:
            # ahead of the wall clock: wait, but wake for the inbox (an obstacle must not
            # wait for the next control step to halt the robot)
            lag = self.wall0 + self.t / ex.time_scale - time.perf_counter()
            while lag > 0:
                try:
                    self.handle(self.ex.inbox.get(timeout=lag))
                except queue.Empty:
                    break
                if self.world_changed or self.cancelled:
                    break
                lag = self.wall0 + self.t / ex.time_scale - time.perf_counter()
        if self.cancelled:
            raise Abort("cancelled")
        limit = min(self.max_sim_s, ex.plan.time_limit_s or math.inf)
        if self.t > limit:
            raise Abort(f"still running after {limit:.0f} s of simulated time")

    def read(self, velocity_mps: float) -> monitor.Readings:
        """The monitor's readings; the velocity is the base's odometry over the step."""
        held = self.robot.holding or self.grasping
        clearance, to = self.world.clearance()
        tilt = self.world.tilt_deg(self.robot.holding) if self.robot.holding else None
        return monitor.Readings(
            grip_force_n=self.robot.grip_force_n(held),
            clearance_m=clearance,
            clearance_to=to,
            tilt_deg=tilt,
            velocity_mps=velocity_mps,
        )

    def limits(self) -> monitor.Limits:
        assert self.action is not None
        held_name = self.robot.holding or self.grasping
        held = None
        if held_name is not None and held_name in self.specs:
            # once per object, not per control step: the monitor reads it 60 times a second
            held = self.held_props.get(held_name)
            if held is None:
                held = self.held_props[held_name] = self.specs[held_name].model_dump()
        return monitor.limits_for(
            self.action, robot=self.robot_limits, held=held, pour_tilt_deg=self.pour_tilt_deg
        )

    def watch(self, readings: monitor.Readings) -> None:
        limits = self.limits()
        if readings.clearance_m is not None and readings.clearance_m <= 0.0:
            # in contact with a person or an obstacle (or one reported where the robot
            # stands): any motion pushes it; stop, and stay stopped
            self.robot_stop()
            self.violation(
                "clearance",
                readings.clearance_m,
                limits.min_clearance_m,
                "m",
                f"touching {readings.clearance_to} ({readings.clearance_m:.2f} m)",
            )
            raise Abort(
                f"touching {readings.clearance_to} (clearance {readings.clearance_m:.2f} m): "
                "the robot does not move while in contact"
            )
        for breach in monitor.check(readings, limits):
            self.violation(breach.check, breach.value, breach.limit, breach.unit, breach.message)
            if breach.check == "force":
                # relieve at once: the fingers' motors back to under the limit
                self.robot.finger_force_n = min(
                    self.robot.finger_force_n, 0.9 * limits.max_grip_force_n
                )
            elif breach.check == "velocity":
                self.robot_stop()
            elif breach.check == "tilt":
                self.robot.roll = 0.0
            elif breach.check == "clearance" and self.closing_in(readings):
                self.robot_stop()  # moving away from it is what the planner does next
                self.world_changed = True
        breached = (
            readings.clearance_m is not None and readings.clearance_m < limits.min_clearance_m
        )
        if breached and self.closing_in(readings):
            self.closing_in_s += DT
            if self.closing_in_s > CLOSING_IN_ABORT_S:
                raise Abort(
                    f"{readings.clearance_m:.2f} m from {readings.clearance_to} and still "
                    f"closing in: under the {limits.min_clearance_m:.2f} m clearance"
                )
        else:
            self.closing_in_s = 0.0
        self.last_clearance = readings.clearance_m
        held = self.robot.holding
        if held is not None:
            touching = self.robot.fingers_touching(held)
            self.lost_contact_s = 0.0 if touching else self.lost_contact_s + DT
            if self.lost_contact_s > 0.25:
                self.violation("drop", None, None, None, f"{held} slipped out of the gripper")
                self.robot.holding = None
                raise Abort(f"{held} slipped out of the gripper")

    def closing_in(self, readings: monitor.Readings) -> bool:
        """Driving nearer than a step ago: the base moves (turning in place does not
        count: a square base's corner sweeps a little nearer and back) and the
        clearance shrinks by more than the physics' jitter."""
        last = self.last_clearance
        now = readings.clearance_m
        if last is None or now is None:
            return last is None and now is not None
        return self.robot.odometry_mps > 0.02 and now < last - 1e-4

    def violation(
        self, check: str, value: float | None, limit: float | None, unit: str | None, message: str
    ) -> None:
        key = f"{check}:{self.ex.action_id}"
        if self.t - self.last_violation.get(key, -1.0) < 0.5:
            return
        self.last_violation[key] = self.t
        v = Violation(
            at_s=round(self.t, 3),
            action_id=self.ex.action_id,
            check=check,
            value=None if value is None else round(value, 3),
            limit=limit,
            unit=unit,
            message=message,
        )
        self.ex.violations.append(v)
        self.emit("violation", v.model_dump())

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

    def emit(self, kind: str, data: dict[str, Any]) -> None:
        self.hooks.publish(
            Telemetry(type=kind, execution_id=self.ex.id, t_s=round(self.t, 3), data=data)
        )

    def robot_stop(self) -> None:
        x, y, yaw = self.robot.pose()
        self.robot.x, self.robot.y = x, y
        self.speed = 0.0

    # --- controllers --------------------------------------------------------------------

    def controller(self, action: Action) -> Iterator[None]:
        name = action.primitive
        args = list(action.args)
        if name in ("walk_to", "run_to"):
            return self.navigate(args[0], action)
        if name == "find":
            return self.find(args[0])
        if name == "turn_to":
            return self.turn_to_target(args[0])
        if name in ("grab", "lift", "hold") and self.robot.holding != args[0]:
            return self.grab(args[0], action)
        if name in ("lift", "hold"):
            return self.wait(1.0)
        if name in ("put_on", "put_in", "put_back"):
            return self.place(args[0], args[1] if len(args) > 1 else None, inside=name == "put_in")
        if name == "drop":
            return self.release()
        if name == "pour_into":
            return self.pour(args[0], args[1], action)
        if name in ("open", "close"):
            return self.door(args[0], opened=name == "open")
        if name == "hand_over":
            return self.hand_over(args[0], args[1])
        return self.touch(args[0] if args else None)

    def wait(self, seconds: float) -> Iterator[None]:
        for _ in range(int(seconds * CONTROL_HZ)):
            yield

    def settle(self, until: Callable[[], bool], timeout_s: float, what: str) -> Iterator[None]:
        for _ in range(int(timeout_s * CONTROL_HZ)):
            if until():
                return
            yield
        raise Abort(f"{what} did not happen within {timeout_s:.1f} s")

    def joints_at(self, tol: float = 0.01) -> bool:
        r = self.robot
        return (
            abs(r.joint("lift") - r.lift) < tol
            and abs(r.joint("arm_extension") - r.extension) < tol
            and abs(r.joint("wrist_roll") - r.roll) < 0.03
        )

    def move_arm(
        self, lift: float | None = None, extension: float | None = None, roll: float | None = None
    ) -> Iterator[None]:
        r = self.robot
        if lift is not None:
            r.lift = min(max(lift, 0.02), 1.55)
        if extension is not None:
            if extension < -0.02 or extension > 0.87:
                raise Abort(
                    f"out of reach: the arm would have to extend {extension:.2f} m (0..0.85)"
                )
            r.extension = min(max(extension, 0.0), 0.85)
        if roll is not None:
            r.roll = roll
        yield from self.settle(self.joints_at, 6.0, "the arm's move")

    # navigation -----------------------------------------------------------------------

    def room_at(self, x: float, y: float) -> str:
        room, band = self.world.floor.where(x, y)
        if room is not None:
            return room
        if band is not None:
            # in a corridor: the end the robot is closer to
            a, b = band
            ra, rb = self.world.floor.rooms[a], self.world.floor.rooms[b]
            return (
                a if math.dist((x, y), (ra.cx, ra.cy)) <= math.dist((x, y), (rb.cx, rb.cy)) else b
            )
        raise Abort(f"the robot at ({x:.2f}, {y:.2f}) is in no room of the floor plan")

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
                err = _wrap(heading - r.yaw)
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

    def steer(self, err: float) -> None:
        """Turn toward a heading error (rad) with the yaw rate and its change limited:
        a jerk of the base is a jerk on what the gripper holds."""
        # the fastest rate from which the turn can still stop at the heading
        stop_rate = math.sqrt(2 * YAW_ACCEL * abs(err))
        want = math.copysign(min(YAW_RATE, stop_rate, abs(err) / DT), err)
        delta = max(-YAW_ACCEL * DT, min(YAW_ACCEL * DT, want - self.yaw_rate))
        self.yaw_rate += delta
        self.robot.yaw += self.yaw_rate * DT

    def turn_to(self, yaw: float) -> Iterator[None]:
        r = self.robot
        while abs(_wrap(yaw - r.yaw)) > 0.01 or abs(self.yaw_rate) > 0.05:
            self.steer(_wrap(yaw - r.yaw))
            yield
        self.yaw_rate = 0.0
        yield from self.wait(0.2)

    def turn_to_target(self, name: str) -> Iterator[None]:
        px, py, _ = self.target_point(name)
        yield from self.turn_to(math.atan2(py - self.robot.y, px - self.robot.x))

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

    def face(self, point: tuple[float, float, float]) -> Generator[None, None, float]:
        """Turn to the point; the arm's extension that reaches it."""
        r = self.robot
        yield from self.turn_to(math.atan2(point[1] - r.y, point[0] - r.x))
        return math.dist((r.x, r.y), point[:2]) - r.grip_x0

    # manipulation ----------------------------------------------------------------------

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
        yield from self.move_arm(extension=max(0.0, reach - 0.05))
        for k in range(int(1.5 * CONTROL_HZ)):
            frac = (k + 1) / (1.5 * CONTROL_HZ)
            self.world.set_door(name, frac if opened else 1.0 - frac)
            yield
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


def _rect_distance(rect: Rect, p: tuple[float, float]) -> float:
    dx = max(abs(p[0] - rect.cx) - rect.sx / 2, 0.0)
    dy = max(abs(p[1] - rect.cy) - rect.sy / 2, 0.0)
    return math.hypot(dx, dy)


def _wrap(a: float) -> float:
    return (a + math.pi) % (2 * math.pi) - math.pi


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
