"""The bridge's wire models: bag replays, plan executions, obstacles and telemetry."""

from __future__ import annotations

from typing import Annotated, Any, Literal

from pydantic import Field, model_validator

from services.contracts.plan import TaskPlan
from services.contracts.wire import Name, ResponseModel, Supervision, WireModel
from services.domain.scene import Finite

Topic = Annotated[str, Field(min_length=1, max_length=256, pattern=r"^/[A-Za-z0-9_./\-]*$")]
ReplayState = Literal["running", "done", "failed", "cancelled"]
ExecutionState = Literal["starting", "running", "halted", "succeeded", "aborted", "failed"]


class ReplayRequest(WireModel):
    """Replay a bag (ROS 1 `.bag` file, or a ROS 2 bag directory) into the EKG."""

    bag: Annotated[str, Field(min_length=1, max_length=4096)] = Field(
        description="path of the bag on the bridge's machine",
        examples=["/data/bags/home.bag"],
    )
    rate: Annotated[float, Field(ge=0.0, le=100.0, allow_inf_nan=False)] = Field(
        1.0, description="playback speed: 1 = as recorded, 0 = as fast as possible"
    )
    topics: Annotated[list[Topic], Field(min_length=1, max_length=100)] | None = Field(
        None, description="only these topics (default: every topic)"
    )
    loop: bool = Field(False, description="start again at the end, until cancelled")
    restamp: bool = Field(
        False,
        description="stamp observations with the time they are sent instead of the "
        "recorded stamp (a recorded stamp is old: sensors it updates may be stale)",
    )


class ReplayStarted(ResponseModel):
    replay_id: str


class ReplayError(ResponseModel):
    topic: str
    seq: int = Field(
        description="the observation's seq: the message's index on its topic, "
        "plus the bag's start time in ms × 10⁶ (-1: not about one message)"
    )
    message: str


class ReplayStatus(ResponseModel):
    replay_id: str
    bag: str
    state: ReplayState
    messages_total: int = Field(description="messages of the chosen topics in one pass")
    messages_sent: int = Field(description="messages read and handled so far (all passes)")
    observations_sent: int = Field(description="observations the EKG accepted as new")
    duplicates: int = Field(description="observations the EKG already had (same sensor_id, seq)")
    rejected: int = Field(description="observations the EKG refused (see errors)")
    skipped: int = Field(
        description="messages of a type no converter knows, or that carry nothing the EKG "
        "keeps (a laser scan without a valid range)"
    )
    skipped_topics: dict[str, int] = Field(description="skipped messages per topic")
    passes: int = Field(description="completed passes over the bag (loop)")
    progress: float = Field(description="0..1 through the current pass")
    errors: list[ReplayError]
    started_at: float
    finished_at: float | None = None


FaultKind = Literal["obstacle", "person", "stale_sensor", "slip", "stuck_door"]
FAULT_KINDS: tuple[FaultKind, ...] = ("obstacle", "person", "stale_sensor", "slip", "stuck_door")


class FaultSpec(WireModel):
    """A fault injected while the plan runs (evaluation): it strikes `after_s` into the
    `nth` action of `during`'s primitive and lasts `lasts_s` (None: to the end).

    `obstacle` / `person`: one appears 1.4 m ahead on the path (a person walks off when
    its time is over); `stale_sensor`: no fresh reading reaches the monitor; `slip`: the
    held thing slides out of the fingers; `stuck_door`: the door does not move."""

    kind: FaultKind
    during: Annotated[str, Field(pattern=r"^[a-z_]+$", max_length=40)] = "walk_to"
    nth: Annotated[int, Field(ge=1, le=20)] = 1
    after_s: Annotated[float, Field(ge=0.0, le=30.0, allow_inf_nan=False)] = 0.5
    lasts_s: Annotated[float, Field(gt=0.0, le=60.0, allow_inf_nan=False)] | None = None


class ExecutionRequest(WireModel):
    """Run a plan on the simulated robot: by the planner's plan id, or a plan itself."""

    plan_id: Annotated[str, Field(min_length=1, max_length=64)] | None = Field(
        None, description="a plan the planner stored (GET /plans/{plan_id})"
    )
    plan: TaskPlan | None = None
    time_scale: Annotated[float, Field(ge=0.0, le=50.0, allow_inf_nan=False)] = Field(
        1.0, description="simulated seconds per wall-clock second; 0 = as fast as possible"
    )
    faults: Annotated[list[FaultSpec], Field(max_length=4)] = Field(
        default_factory=list, description="faults to inject while it runs (evaluation)"
    )

    @model_validator(mode="after")
    def _one(self) -> ExecutionRequest:
        if (self.plan_id is None) == (self.plan is None):
            raise ValueError("give exactly one of plan_id, plan")
        return self


class ExecutionStarted(ResponseModel):
    execution_id: str
    verdict: str = Field(description="the validator's verdict of the plan that runs")
    plan_id: str


class Violation(ResponseModel):
    at_s: float = Field(description="simulated time since the start")
    action_id: str | None
    check: Literal["force", "clearance", "tilt", "velocity", "drop", "route", "hazard"]
    value: float | None
    limit: float | None
    unit: str | None
    message: str


class Reroute(ResponseModel):
    at_s: float
    action_id: str | None
    reason: str
    old_path: list[str]
    new_path: list[str] | None = Field(description="None when no route was left (abort)")
    halt_ms: float = Field(description="from the obstacle's report to the robot's halt command")
    decision_ms: float = Field(
        description="from the obstacle's report to the validator's new room route (or none)"
    )
    path_ms: float = Field(description="from the obstacle's report to the new path on the floor")
    source: Literal["injected", "ekg_event", "monitor"]
    halted_at: float = Field(description="when the robot halted, seconds since the epoch")
    decided_at: float | None = Field(description="when the new route came, since the epoch")


class ExecutionMetrics(ResponseModel):
    max_grip_force_n: float
    min_clearance_m: float | None = Field(
        description="to obstacles and people; None when none was ever within 5 m"
    )
    max_tilt_deg: float = Field(description="of a carried container")
    max_velocity_mps: float
    duration_s: float = Field(description="simulated time")
    distance_m: float
    steps: int = Field(description="physics steps (240 Hz)")
    wall_s: float


class ActionRecord(ResponseModel):
    action_id: str
    primitive: str
    args: list[str]
    outcome: Literal["succeeded", "failed", "skipped"]
    started_s: float
    ended_s: float
    message: str = ""


class ExecutionStatus(ResponseModel):
    execution_id: str
    plan_id: str
    state: ExecutionState
    action_id: str | None = Field(description="the action running now")
    step: int = Field(description="index of the action running now")
    actions_total: int
    verdict: str
    violations: list[Violation]
    reroutes: list[Reroute]
    actions: list[ActionRecord]
    metrics: ExecutionMetrics
    reason: str | None = Field(None, description="why it aborted or failed")
    faults_struck: list[str] = Field(default_factory=list, description="the injected faults")
    recoveries: list[str] = Field(
        default_factory=list, description="what the robot did to go on (regrasp, door again)"
    )
    end_state: dict[str, dict[str, str]] = Field(
        default_factory=dict,
        description="what the robot changed, by thing: inside / on (where it put it), "
        "state (on, off, open, closed), held_by (the person it handed it to)",
    )
    trace_recorded: bool = Field(
        description="the Execution trace is in the EKG (sent last: the outcomes and what "
        "the robot moved went before it)"
    )
    outcomes_reported: bool = Field(description="the planner's plan selection was updated")


class ObstacleRequest(WireModel):
    """Put an obstacle into the running simulation; perception reports it to the EKG."""

    location: Name | None = Field(
        None, description="a room: the obstacle goes where the robot's path crosses it"
    )
    between: Annotated[list[Name], Field(min_length=2, max_length=2)] | None = Field(
        None, description="a corridor's two ends: the obstacle goes at its middle"
    )
    position: Annotated[list[Finite], Field(min_length=2, max_length=2)] | None = Field(
        None, description="[x, y] in the building frame, metres"
    )
    radius_m: Annotated[float, Field(gt=0.0, le=3.0, allow_inf_nan=False)] = 0.3
    name: Name | None = Field(None, description="its EKG name (default: generated)")

    @model_validator(mode="after")
    def _one_place(self) -> ObstacleRequest:
        given = [f for f in ("location", "between", "position") if getattr(self, f) is not None]
        if len(given) != 1:
            raise ValueError(
                "give exactly one of location, between, position "
                f"(got {', '.join(given) or 'none'})"
            )
        return self


class ObstacleAdded(ResponseModel):
    name: str
    position: list[float]
    between: list[str] | None
    location: str | None
    reported_to_ekg: bool


class Telemetry(ResponseModel):
    """A robot state sample (type `state`, ≥ 10 Hz) or an event (halt, reroute, ...)."""

    type: Literal[
        "state",
        "started",
        "action",
        "halt",
        "reroute",
        "resume",
        "abort",
        "violation",
        "done",
        "fault",
        "recovery",
    ]
    execution_id: str
    t_s: float = Field(description="simulated time since the start")
    data: dict[str, Any]


class BridgeHealth(ResponseModel):
    status: Literal["ok", "unavailable"]
    ekg: str
    validator: str
    planner: str
    events: Literal["ok", "unavailable"] = Field(
        description="hearing the EKG's critical change events (no execution starts without)"
    )
    simulator: str
    error: str | None = None
    supervisor: Supervision | None = Field(
        None, description="the stack's supervision, when it runs under services.stack"
    )
