"""Faults injected into a running execution (the evaluation's, `ExecutionRequest.faults`):
an obstacle or a person appearing on the path ahead, the sensors going stale, the grasp
slipping, a door sticking. Each strikes once, `after_s` into the `nth` action of its
primitive; what the runner does about it is the runner's own (reroute, regrasp, try
the door again, or stop, saying why): nothing here helps it.
"""

from __future__ import annotations

import math
import time
from typing import Any

from services.bridge.execution.base import RunnerBase
from services.bridge.execution.model import ObstacleCommand
from services.contracts.bridge import FaultSpec

AHEAD_M = 1.4
"""An obstacle or a person appears this far ahead on the robot's path."""


class FaultInjection(RunnerBase):
    def __init__(self, *args: Any, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        self.arm()

    def arm(self) -> None:
        """The execution's faults, pending (its `faults` are set before the runner)."""
        self.pending_faults: list[FaultSpec] = list(self.ex.faults)
        self.seen_of: dict[str, int] = {}  # primitive -> how many actions of it started
        self.stale_since: float | None = None
        self.stale_until = math.inf
        self.stuck_for: float | None = None  # a door does not give this long, from its first push
        self.stuck_until = -math.inf
        self.fault_bodies: dict[str, float] = {}  # name -> when it goes (sim time)

    def action_begins(self, primitive: str) -> None:
        for fault in list(self.pending_faults):
            if self.seen_of.get(fault.during, 0) >= fault.nth:  # its action went by
                self.pending_faults.remove(fault)
                self.ex.faults_struck.append(
                    f"{fault.kind} during {fault.during} #{fault.nth}: did not strike "
                    "(no path ahead, nothing held)"
                )
        self.seen_of[primitive] = self.seen_of.get(primitive, 0) + 1

    def unstruck(self) -> None:
        """The execution ended with faults still waiting for their moment: say so."""
        for fault in self.pending_faults:
            self.ex.faults_struck.append(
                f"{fault.kind} during {fault.during} #{fault.nth}: did not strike "
                "(the execution ended first)"
            )
        self.pending_faults = []

    def strike_due(self) -> None:
        """Once per control step: strike the faults whose moment has come; clear the
        ones whose time is over."""
        for name, until in list(self.fault_bodies.items()):
            if self.t >= until:
                del self.fault_bodies[name]
                self.handle_fault_gone(name)
        if self.stale_since is not None and self.t >= self.stale_until:
            self.stale_since = None
        if not self.pending_faults or self.action is None:
            return
        for fault in list(self.pending_faults):
            if (
                self.action.primitive == fault.during
                and self.seen_of.get(fault.during, 0) == fault.nth
                and self.t - self.action_started >= fault.after_s
            ) and self.strike(fault):
                self.pending_faults.remove(fault)

    def strike(self, fault: FaultSpec) -> bool:
        """Strike it, if it can now (True); an obstacle waits for a path ahead, a slip
        for something held, while its action lasts."""
        lasts = math.inf if fault.lasts_s is None else fault.lasts_s
        struck = True
        if fault.kind in ("obstacle", "person"):
            struck = self._appear(fault.kind, lasts)
        elif fault.kind == "stale_sensor":
            self.stale_since, self.stale_until = self.t, self.t + lasts
        elif fault.kind == "slip":
            held = self.robot.holding
            struck = held is not None
            if held is not None:  # the fingers give: it slides out under its weight
                self.robot.finger_force_n = 0.0
                self.robot.finger_target = 0.09
        elif fault.kind == "stuck_door":
            self.stuck_for = lasts
        if struck:
            self.ex.faults_struck.append(f"{fault.kind} during {fault.during} #{fault.nth} "
                                         f"at {self.t:.2f} s")  # fmt: skip
            self.emit("fault", {"kind": fault.kind, "at_s": round(self.t, 3)})
        return struck

    def _appear(self, kind: str, lasts: float) -> bool:
        point = self._ahead(AHEAD_M)
        if point is None:
            return False
        name = f"fault_{kind}_{len(self.ex.faults_struck) + 1}"
        self.handle(
            ObstacleCommand(
                name=name,
                x=point[0],
                y=point[1],
                radius_m=0.25 if kind == "person" else 0.3,
                reported_at=time.perf_counter(),
                source="monitor",  # the robot's own perception sees it: not from the EKG
                kind="human" if kind == "person" else "obstacle",
            )
        )
        if math.isfinite(lasts):
            self.fault_bodies[name] = self.t + lasts
        return True

    def _ahead(self, distance: float) -> tuple[float, float] | None:
        """The point `distance` metres ahead along the path still to drive (or 60 % of
        the way, on a shorter one; none under a metre)."""
        here = (self.robot.x, self.robot.y)
        rest = [here, *self.remaining(self.ex.path)]
        total = sum(math.dist(a, b) for a, b in zip(rest, rest[1:], strict=False))
        if total < 1.0:
            return None
        left = min(distance, 0.6 * total)
        for a, b in zip(rest, rest[1:], strict=False):
            leg = math.dist(a, b)
            if leg >= left and leg > 0:
                f = left / leg
                return (a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1]))
            left -= leg
        return None  # the path ends nearer than that

    def sensors_stale_s(self) -> float:
        """How old the newest reading is (0 while the sensors answer)."""
        return 0.0 if self.stale_since is None else self.t - self.stale_since

    def door_stuck(self) -> bool:
        """Asked as a door is pushed: the stuck time counts from the first push."""
        if self.stuck_for is not None:
            self.stuck_until, self.stuck_for = self.t + self.stuck_for, None
        return self.t < self.stuck_until

    # the navigation's (a mixin above this one)
    def remaining(self, path: list[tuple[float, float]]) -> list[tuple[float, float]]:
        raise NotImplementedError

    def handle(self, item: object) -> None:
        raise NotImplementedError

    def handle_fault_gone(self, name: str) -> None:
        self.handle(
            ObstacleCommand(
                name=name, x=0.0, y=0.0, radius_m=0.0, reported_at=time.perf_counter(),
                source="monitor", cleared=True,
            )
        )  # fmt: skip
