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
import time
from collections.abc import Iterator

from services.bridge.execution.base import (
    DT,
    TELEMETRY_EVERY,
    log,
)
from services.bridge.execution.manipulation import CONTROLLERS, Manipulation, touch_it
from services.bridge.execution.model import Abort, Slipped
from services.contracts.bridge import (
    ExecutionState,
)
from services.contracts.errors import SafeplanError
from services.contracts.plan import Action

MAX_REGRASPS = 2
EFFECTS = {
    "turn_on": "on", "switch_on": "on", "light": "on", "turn_off": "off", "switch_off": "off",
    "extinguish": "off", "open": "open", "close": "closed",
}  # fmt: skip
"""What a primitive done leaves its first argument in (the end state's `state`)."""


class Runner(Manipulation):
    """Runs one execution's actions in its thread."""

    def run(self) -> None:
        ex = self.ex
        ex.state = "running"
        self.emit("started", {"plan_id": ex.plan.plan_id, "actions": len(ex.plan.actions)})
        try:
            for i, action in enumerate(ex.plan.actions):
                ex.step, ex.action_id, self.action = i, action.id, action
                self.action_started = self.t
                self.action_begins(action.primitive)
                self.emit(
                    "action",
                    {"action_id": action.id, "primitive": action.primitive, "args": action.args},
                )
                self.run_action(action)
                self.record(action, "succeeded")
                if action.primitive in EFFECTS and action.args:
                    ex.states[action.args[0]] = EFFECTS[action.primitive]
            ex.state = "succeeded"
            self.emit("done", {"state": "succeeded"})
        except (Abort, Slipped) as exc:
            self.fail(str(exc), "aborted")
        except SafeplanError as exc:
            self.fail(exc.message, "aborted")
        except Exception as exc:  # a controller bug must not leave the robot "running"
            log.exception("execution failed", execution=ex.id)
            self.fail(f"{type(exc).__name__}: {exc}", "failed")
        finally:
            self.unstruck()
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

    def run_action(self, action: Action) -> None:
        """The action's controller; when what it carries slips, grasp it again (up to
        MAX_REGRASPS) and do the action again from where the robot is."""
        for attempt in range(MAX_REGRASPS + 1):
            try:
                self.drive(self.controller(action))
                return
            except Slipped as slip:
                if attempt == MAX_REGRASPS or self.robot.holding is not None:
                    raise Abort(f"{slip}, {attempt + 1} times: stopped") from slip
                self.robot_stop()
                self.ex.recoveries.append(f"{self.t:.2f} s regrasp {slip.name}: {slip}")
                self.emit("recovery", {"kind": "regrasp", "object": slip.name})
                self.drive(self.find(slip.name))
                self.drive(self.grab(slip.name, action))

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
        self.strike_due()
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

    def controller(self, action: Action) -> Iterator[None]:
        """The controller of the action's primitive: the table's, else reach and touch."""
        make = CONTROLLERS.get(action.primitive, touch_it)
        return make(self, action, list(action.args))
