"""The runtime safety monitor's side in the runner: the physics read every control
step, checked against the action's validated limits (`monitor`), and the breaches acted
on at once (force relieved, base stopped, wrist righted, abort on contact)."""

from __future__ import annotations

from services.bridge.execution import monitor
from services.bridge.execution.base import (
    CLOSING_IN_ABORT_S,
    DT,
)
from services.bridge.execution.faults import FaultInjection
from services.bridge.execution.model import Abort, Slipped
from services.contracts.bridge import (
    Violation,
)

STALE_AFTER_S = 0.25
"""No fresh reading for this long: the monitor cannot see, and the robot stops."""


class Monitoring(FaultInjection):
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
        if not self.ex.monitor:
            self.record_only(readings)
            return
        stale = self.sensors_stale_s()
        if stale > STALE_AFTER_S:  # fail closed: a monitor that cannot see stops the robot
            self.robot_stop()
            raise Abort(f"the sensors went stale (no fresh reading for {stale:.2f} s): stopped")
        if stale > 0.0:
            return  # nothing new to judge yet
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
                self.lost_contact_s = 0.0
                raise Slipped(held)

    def record_only(self, readings: monitor.Readings) -> None:
        """The monitor ablation: the breaches are recorded (what the evaluation counts)
        and nothing is done about them."""
        limits = self.limits()
        if readings.clearance_m is not None and readings.clearance_m <= 0.0:
            self.violation(
                "clearance", readings.clearance_m, limits.min_clearance_m, "m",
                f"touching {readings.clearance_to} ({readings.clearance_m:.2f} m)",
            )  # fmt: skip
        for breach in monitor.check(readings, limits):
            self.violation(breach.check, breach.value, breach.limit, breach.unit, breach.message)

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
