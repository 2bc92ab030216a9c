"""What an execution is: its plan and report, its progress and trace, the commands its
runner takes from other threads (obstacles, a cancel) and the hooks it reports through."""

from __future__ import annotations

import math
import queue
import threading
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from services.bridge.sim import (
    SimWorld,
)
from services.contracts.bridge import (
    ActionRecord,
    ExecutionMetrics,
    ExecutionState,
    ExecutionStatus,
    FaultSpec,
    Reroute,
    Telemetry,
    Violation,
)
from services.contracts.plan import TaskPlan
from services.contracts.validator import ValidationReport


class Slipped(Exception):
    """The held thing slipped out of the gripper: the runner may grasp it again."""

    def __init__(self, name: str) -> None:
        super().__init__(f"{name} slipped out of the gripper")
        self.name = name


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
    faults: list[FaultSpec] = field(default_factory=list)
    faults_struck: list[str] = field(default_factory=list)
    recoveries: list[str] = field(default_factory=list)
    states: dict[str, str] = field(default_factory=dict)  # thing -> on/off/open/closed
    handed: dict[str, str] = field(default_factory=dict)  # thing -> the person who has it
    monitor: bool = True  # False: the monitor ablation (readings recorded, never acted on)

    def end_state(self) -> dict[str, dict[str, str]]:
        out: dict[str, dict[str, str]] = {}
        for thing, (target, relation) in self.moved.items():
            out.setdefault(thing, {})["inside" if relation == "INSIDE" else "on"] = target
        for thing, state in self.states.items():
            out.setdefault(thing, {})["state"] = state
        for thing, person in self.handed.items():
            out.setdefault(thing, {})["held_by"] = person
        return out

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
            faults_struck=list(self.faults_struck),
            recoveries=list(self.recoveries),
            end_state=self.end_state(),
            trace_recorded=self.trace_recorded,
            outcomes_reported=self.outcomes_reported,
        )
