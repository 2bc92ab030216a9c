"""The runner's state and the motions everything else is made of: telemetry, stopping,
waiting, the arm's joints, turning in place."""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Generator, Iterator
from typing import Any, Literal

import structlog

from services.bridge.execution.model import Abort, Execution, Hooks, ObstacleCommand
from services.bridge.sim import (
    CONTROL_HZ,
    SimWorld,
)
from services.contracts.bridge import (
    ActionRecord,
    Telemetry,
)
from services.contracts.plan import Action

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


class RunnerBase:
    """One execution's state in its thread: the world, the robot, what it saw and did."""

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

    def emit(self, kind: str, data: dict[str, Any]) -> None:
        self.hooks.publish(
            Telemetry(type=kind, execution_id=self.ex.id, t_s=round(self.t, 3), data=data)
        )

    def robot_stop(self) -> None:
        x, y, yaw = self.robot.pose()
        self.robot.x, self.robot.y = x, y
        self.speed = 0.0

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
        while abs(wrap_angle(yaw - r.yaw)) > 0.01 or abs(self.yaw_rate) > 0.05:
            self.steer(wrap_angle(yaw - r.yaw))
            yield
        self.yaw_rate = 0.0
        yield from self.wait(0.2)

    def face(self, point: tuple[float, float, float]) -> Generator[None, None, float]:
        """Turn to the point; the arm's extension that reaches it."""
        r = self.robot
        yield from self.turn_to(math.atan2(point[1] - r.y, point[0] - r.x))
        return math.dist((r.x, r.y), point[:2]) - r.grip_x0


def wrap_angle(a: float) -> float:
    """An angle in radians brought into [-pi, pi)."""
    return (a + math.pi) % (2 * math.pi) - math.pi
