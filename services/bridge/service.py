"""What the bridge does, apart from HTTP: its replays and executions, the telemetry
fan-out, the EKG event feed that reaches every running world, the validator's routes."""

from __future__ import annotations

import asyncio
import collections
import contextlib
import itertools
import threading
import time
import uuid
from dataclasses import dataclass, field
from typing import Any

import structlog
from prometheus_client import Counter, Gauge, Histogram

from services.bridge.execution import (
    Execution,
    Hooks,
    ObstacleCommand,
    Runner,
    obstacle_point,
)
from services.bridge.execution.base import EKG_WAIT_S
from services.bridge.replay import Replays
from services.bridge.sim import SimWorld
from services.contracts.bridge import (
    ExecutionRequest,
    ObstacleAdded,
    ObstacleRequest,
    Telemetry,
)
from services.contracts.ekg import ChangeEvent, ExecutionTrace
from services.contracts.errors import (
    Conflict,
    InvalidInput,
    NotFound,
    Overloaded,
    SafeplanError,
    Unauthorized,
    Unavailable,
)
from services.contracts.plan import TaskPlan
from services.contracts.wire import invalid_field
from services.ekg.client import EKGClient
from services.planner.client import PlannerClient
from services.settings import BridgeSettings
from services.validator.client import ValidatorClient

log = structlog.get_logger(__name__)
EXECUTIONS = Counter("safeplan_bridge_executions_total", "Executions by outcome", ["outcome"])
SUBSCRIBERS = Gauge("safeplan_bridge_telemetry_subscribers", "Telemetry WebSockets open now")
DECISIONS = Histogram(
    "safeplan_bridge_reroute_decision_seconds",
    "From an obstacle's report to the new route (or the abort)",
    buckets=(0.002, 0.005, 0.01, 0.02, 0.05, 0.1, 0.25, 0.5, 1.0),
)
FINAL_EVENTS = ("done", "abort")
HISTORY = 1000  # events of an execution kept for late subscribers
RECENT_EVENTS = 200  # critical EKG events kept for executions being built
KEEP_FINISHED = 200  # finished executions (and replays) kept for their status
ROUTE_PATIENCE_S = 5.0  # how long a waiting robot asks a validator at capacity again


@dataclass(eq=False)
class Subscriber:
    execution_id: str | None
    queue: asyncio.Queue[Telemetry] = field(default_factory=lambda: asyncio.Queue(maxsize=2000))
    dropped: int = 0


class TelemetryHub:
    """Telemetry fan-out: each subscriber has a bounded queue. A slow one loses state
    samples (never an event, never another subscriber's messages)."""

    def __init__(self) -> None:
        self.subscribers: set[Subscriber] = set()
        self.history: dict[str, list[Telemetry]] = {}  # every event but the state samples

    def publish(self, message: Telemetry) -> None:
        if message.type != "state":
            kept = self.history.setdefault(message.execution_id, [])
            # the first HISTORY events, and the last one always (a late client must see it)
            if len(kept) < HISTORY or message.type in FINAL_EVENTS:
                kept.append(message)
        for sub in list(self.subscribers):
            if sub.execution_id not in (None, message.execution_id):
                continue
            if sub.queue.full():
                if message.type == "state":
                    sub.dropped += 1
                    continue
                self._evict_a_sample(sub)
            sub.queue.put_nowait(message)

    @staticmethod
    def _evict_a_sample(sub: Subscriber) -> None:
        """Make room for an event: drop the oldest state sample (or, with none, the
        oldest message: the queue holds only events then, far behind)."""
        kept = []
        dropped = False
        while not sub.queue.empty():
            item = sub.queue.get_nowait()
            if not dropped and item.type == "state":
                dropped = True
                continue
            kept.append(item)
        if not dropped and kept:
            kept.pop(0)
        sub.dropped += 1
        for item in kept:
            sub.queue.put_nowait(item)

    @contextlib.contextmanager
    def subscribe(self, execution_id: str | None) -> Any:
        sub = Subscriber(execution_id)
        self.subscribers.add(sub)
        SUBSCRIBERS.set(len(self.subscribers))
        try:
            yield sub
        finally:
            self.subscribers.discard(sub)
            SUBSCRIBERS.set(len(self.subscribers))


class Bridge:
    """The bridge's state: the clients, the replays, the executions and their threads."""

    def __init__(self, settings: BridgeSettings, loop: asyncio.AbstractEventLoop) -> None:
        token = settings.token.get_secret_value() if settings.token else None
        timeout = settings.http_timeout_s
        self.settings = settings
        self.loop = loop
        self.ekg = EKGClient(settings.ekg_url, token=token, timeout_s=timeout)
        self.validator = ValidatorClient(settings.validator_url, token=token, timeout_s=timeout)
        self.planner = PlannerClient(settings.planner_url, token=token, timeout_s=timeout)
        self.replays = Replays(self.ekg, settings.bag_dir)
        self.executions: dict[str, Execution] = {}
        self.from_planner: set[str] = set()
        self.hub = TelemetryHub()
        self.seq = itertools.count()
        self.following: asyncio.Task[None] | None = None
        self.after_tasks: set[asyncio.Task[None]] = set()
        self.starting = 0
        self.events_connected = False  # hearing the EKG's critical events
        # the latest critical event of each entity lately heard, for executions whose
        # world was being built meanwhile
        self.recent: collections.OrderedDict[str, tuple[float, ChangeEvent]] = (
            collections.OrderedDict()
        )

    async def close(self) -> None:
        if self.following is not None:
            self.following.cancel()
            with contextlib.suppress(BaseException):
                await self.following
        for ex in self.executions.values():
            ex.inbox.put("cancel")
        for ex in self.executions.values():
            if ex.thread is not None:
                await asyncio.to_thread(ex.thread.join, 10.0)
        for task in list(self.after_tasks):
            with contextlib.suppress(Exception):
                await task
        await self.replays.close()
        for client in (self.ekg, self.validator, self.planner):
            await client.aclose()

    # --- executions -----------------------------------------------------------------------

    def running(self) -> list[Execution]:
        return [e for e in self.executions.values() if not e.finished]

    async def start(self, request: ExecutionRequest) -> Execution:
        if not self.events_connected:
            raise Unavailable(
                "the bridge does not hear the EKG's change events: no execution starts "
                "until it does (a robot must learn of obstacles others report)"
            )
        if len(self.running()) + self.starting >= self.settings.bridge_max_executions:
            raise Unavailable(
                f"{self.settings.bridge_max_executions} executions are running already; "
                "try again when one has finished"
            )
        self.starting += 1  # holds a slot across the awaits below
        try:
            return await self._start(request)
        finally:
            self.starting -= 1

    def _forget_old(self) -> None:
        """Finished executions are kept for their status, up to KEEP_FINISHED."""
        finished = [e for e in self.executions.values() if e.finished]
        for ex in finished[: max(0, len(finished) - KEEP_FINISHED)]:
            del self.executions[ex.id]
            self.hub.history.pop(ex.id, None)
            self.from_planner.discard(ex.id)

    async def _start(self, request: ExecutionRequest) -> Execution:
        self._forget_old()
        if request.plan_id is not None:
            plan = (await self.planner.stored_plan(request.plan_id)).plan
            if plan is None:
                raise Conflict(f"plan {request.plan_id} has no plan to run (it was refused)")
        else:
            assert request.plan is not None
            plan = request.plan
        report = await self.validator.validate(plan)  # always: the world may have changed
        if report.verdict in ("rejected", "needs_clarification"):
            reasons = [c.message for c in report.checks if not c.passed]
            reasons += [q.text for q in report.questions]
            raise Conflict(
                f"the validator says {report.verdict}: " + "; ".join(reasons[:5]),
                detail={"verdict": report.verdict, "report": report.model_dump(mode="json")},
            )
        to_run: TaskPlan = plan
        if report.verdict == "corrected":
            if report.corrected_plan is None:
                raise Unavailable("the validator corrected the plan but sent no corrected plan")
            to_run = report.corrected_plan
        fetched_at = time.perf_counter()
        doc = await self.ekg.scene_document()
        if not doc.robots:
            raise Conflict("the EKG's scene has no robot to run the plan")
        if not any(loc.kind in ("room", "area") and loc.size_m for loc in doc.locations):
            raise Conflict("the EKG's scene has no room with a size: nothing to drive on")
        execution_id = f"exec-{uuid.uuid4().hex[:12]}"
        ex = Execution(execution_id, to_run, report, request.time_scale)
        ex.faults = list(request.faults)
        ex.monitor = not self.settings.ablated("monitor")
        world = await asyncio.to_thread(SimWorld, doc)
        try:
            ex.world = world
            hooks = Hooks(
                route=self._route_blocking, publish=self._publish, finished=self._finished
            )
            runner = Runner(ex, world, hooks, max_sim_s=self.settings.bridge_max_sim_s)
            if not self.events_connected:  # it may have gone while the world was built
                raise Unavailable("the bridge lost the EKG's change events; not starting")
            ex.started_at = time.time()
            ex.thread = threading.Thread(target=runner.run, name=execution_id, daemon=True)
            ex.thread.start()
        except BaseException:
            await asyncio.to_thread(world.close)
            raise
        self.executions[execution_id] = ex
        if request.plan_id is not None:
            self.from_planner.add(execution_id)
        # what was reported while the world was being built goes in now
        for heard_at, event in list(self.recent.values()):
            if heard_at >= fetched_at:
                try:
                    await self._on_event(event, heard_at, only=[ex])
                except Exception:  # the robot runs: a late event must not fail the request
                    log.exception("EKG event not applied", entity=event.entity)
        return ex

    def _route_blocking(self, start: str, goal: str, avoid: list[list[str]]) -> list[str] | None:
        """The validator's room route (runs in an execution's thread); None: no route.
        An unreachable validator raises: the runner aborts rather than guess. One at
        capacity (429) is asked again after its Retry-After, for `ROUTE_PATIENCE_S`:
        the robot waits where it stands meanwhile, and a burst of plans elsewhere does
        not abort it."""
        request: dict[str, Any] = {"start": start, "stops": [goal]}
        if avoid:
            request["avoid"] = avoid
        deadline = time.monotonic() + ROUTE_PATIENCE_S
        while True:
            try:
                report = self.validator.route_sync(request)
            except (NotFound, InvalidInput, Conflict):
                return None
            except Overloaded as exc:
                pause = exc.retry_after_s or 0.5
                if time.monotonic() + pause > deadline:
                    raise
                log.info("validator at capacity; asking again", retry_after_s=pause)
                time.sleep(pause)
                continue
            return list(report.path)

    def _publish(self, message: Telemetry) -> None:
        with contextlib.suppress(RuntimeError):  # the loop closed: the service is stopping
            self.loop.call_soon_threadsafe(self.hub.publish, message)

    def _finished(self, ex: Execution) -> None:
        """Called by the runner's thread as it ends."""
        self.validator.close_sync()

        def schedule() -> None:
            task = self.loop.create_task(self._after(ex))
            self.after_tasks.add(task)
            task.add_done_callback(self.after_tasks.discard)

        try:
            self.loop.call_soon_threadsafe(schedule)
        except RuntimeError:  # the loop closed under a thread that outlived the shutdown
            if ex.world is not None:
                ex.world.close()

    async def _after(self, ex: Execution) -> None:
        """The outcomes to the planner, what perception saw, the trace into the EKG."""
        try:
            await self._report(ex)
        finally:
            if ex.world is not None:
                await asyncio.to_thread(ex.world.close)

    async def _report(self, ex: Execution) -> None:
        EXECUTIONS.labels(ex.state).inc()
        for entry in ex.reroutes:
            DECISIONS.observe(entry.decision_ms / 1000)
        world = ex.world
        robot = world.doc.robots[0].name if world else "robot"
        status = ex.status()
        targets = sorted({a for action in ex.plan.actions for a in action.args})
        trace = ExecutionTrace(
            execution_id=ex.id,
            plan_id=ex.plan.plan_id,
            robot=robot,
            outcome=ex.state if ex.state in ("succeeded", "aborted") else "failed",
            reason=None if ex.reason is None else _clip(ex.reason, 2000),
            started_at=ex.started_at,
            ended_at=time.time(),
            actions=[
                _clip(
                    f"{a.action_id} {a.primitive}({', '.join(a.args)}) {a.outcome}"
                    + (f": {a.message}" if a.message else ""),
                    300,
                )
                for a in status.actions[:200]
            ],
            # the trace keeps the first of many: the status has them all
            violations=[
                _clip(f"{v.at_s:.2f}s {v.check}: {v.message}", 500) for v in status.violations[:200]
            ],
            reroutes=[
                _clip(
                    f"{r.at_s:.2f}s {' -> '.join(r.old_path)} => "
                    f"{' -> '.join(r.new_path) if r.new_path else 'none'} ({r.reason})",
                    500,
                )
                for r in status.reroutes[:50]
            ],
            metrics={
                k: float(v)
                for k, v in status.metrics.model_dump().items()
                if isinstance(v, int | float)
            },
            targets=[t[:128] for t in targets[:100]],
        )
        if ex.id in self.from_planner:
            outcomes = [(a.action_id, a.outcome == "succeeded") for a in status.actions]
            try:
                await self.planner.report_outcomes(ex.plan.plan_id, outcomes)
                ex.outcomes_reported = True
            except SafeplanError as exc:
                log.warning("outcomes not reported", execution=ex.id, error=exc.message)
        try:
            await self._perceived(ex)
            # the last step: once the trace is recorded, everything else has been sent
            ex.trace_recorded = (await self.ekg.record_execution(trace)).recorded
        except SafeplanError as exc:
            log.warning("execution trace not recorded", execution=ex.id, error=exc.message)

    async def _perceived(self, ex: Execution) -> None:
        """Tell the EKG where the robot ended and where it put things."""
        if ex.world is None or ex.final_pose is None:
            return
        x, y, room, holding = ex.final_pose
        sensor = f"/bridge/{ex.id}/perception"
        observations: list[dict[str, Any]] = [
            {
                "sensor_id": sensor,
                "seq": next(self.seq),
                "stamp": time.time(),
                "kind": "robot_state",
                "entity": ex.world.doc.robots[0].name,
                "attributes": {"x": x, "y": y, "location": room, "velocity_mps": 0.0}
                | ({"holding": holding} if holding else {}),
            }
        ]
        for obj, target in ex.moved.items():
            observations.append(
                {
                    "sensor_id": sensor,
                    "seq": next(self.seq),
                    "stamp": time.time(),
                    "kind": "relation",
                    "entity": obj,
                    "relations": [{"type": target[1], "target": target[0]}],
                }
            )
        await self.ekg.observe(observations)

    async def add_obstacle(self, ex: Execution, request: ObstacleRequest) -> ObstacleAdded:
        reported_at = time.perf_counter()
        if ex.finished or ex.world is None:
            raise Conflict(
                f"execution {ex.id} is {ex.state}: there is no robot to put it in front of"
            )
        name = request.name or f"obstacle_{uuid.uuid4().hex[:8]}"
        if name in ex.world.bodies:
            raise invalid_field(f"{name!r} is already in the simulated world", "name")
        try:
            x, y, between, location = obstacle_point(
                ex.world,
                location=request.location,
                between=request.between,
                position=request.position,
                path=list(ex.path),
            )
        except NotFound as exc:
            field_name = next(f for f in ("location", "between", "position") if getattr(request, f))
            raise invalid_field(exc.message, field_name) from exc
        command = ObstacleCommand(
            name, x, y, request.radius_m, reported_at, between=between, ekg_ok=False
        )
        ex.inbox.put(command)  # the simulation sees it at its next control step
        attributes: dict[str, Any] = {"radius_m": request.radius_m, "x": x, "y": y}
        if between is not None:
            attributes["between"] = between
        else:
            attributes["location"] = location
        observation = {
            "sensor_id": f"/bridge/{ex.id}/perception",
            "seq": next(self.seq),
            "stamp": time.time(),
            "kind": "obstacle",
            "entity": name,
            "attributes": attributes,
        }
        try:
            # bounded below the runner's wait, so a late answer cannot look like a refusal
            async with asyncio.timeout(EKG_WAIT_S - 1.0):
                result = await self.ekg.observe([observation])
            # critical: applied before the answer (a duplicate was applied before)
            command.ekg_ok = result.applied + result.duplicates > 0
        except Exception as exc:  # ekg_ok stays False: the robot halts and will not resume
            log.warning("obstacle not reported to the EKG", name=name, error=repr(exc))
        finally:
            command.ekg_ready.set()
        return ObstacleAdded(
            name=name,
            position=[round(x, 3), round(y, 3)],
            between=between,
            location=location,
            reported_to_ekg=command.ekg_ok,
        )

    # --- critical EKG events ----------------------------------------------------------------

    async def follow_events(self) -> None:
        """Critical obstacle and person events that touch a running execution's route
        reach its runner, which halts and re-plans as for an injected obstacle."""

        gap = False

        def connected() -> None:
            self.events_connected = True
            if gap:  # what was reported meanwhile is unknown: running robots halt and ask
                for ex in self.running():
                    ex.inbox.put(
                        ObstacleCommand(
                            "the EKG's events (missed a while)",
                            0.0,
                            0.0,
                            0.0,
                            time.perf_counter(),
                            source="ekg_event",
                            unknown=True,
                        )
                    )

        while True:
            try:
                async for event in self.ekg.events(
                    critical_only=True, kinds=("obstacle", "human"), on_connect=connected
                ):
                    heard_at = time.perf_counter()
                    self.recent[event.entity] = (heard_at, event)
                    self.recent.move_to_end(event.entity)
                    while len(self.recent) > RECENT_EVENTS:
                        self.recent.popitem(last=False)
                    try:
                        await self._on_event(event, heard_at)
                    except Exception:  # one event must not cost the feed
                        log.exception("EKG event not applied", entity=event.entity)
            except asyncio.CancelledError:
                raise
            except (Unavailable, Unauthorized) as exc:
                log.warning("EKG events unavailable", error=exc.message)
            except Exception:  # a malformed event must not end the feed for good
                log.exception("EKG events failed")
            self.events_connected = False
            gap = True
            await asyncio.sleep(0.5)

    async def _on_event(
        self, event: ChangeEvent, heard_at: float, only: list[Execution] | None = None
    ) -> None:
        """Put what the event reports into every running simulation (people move,
        obstacles appear or are cleared); the runner halts when it blocks the way."""
        running = only if only is not None else self.running()
        running = [ex for ex in running if ex.world is not None and not ex.finished]
        if not running:
            return
        try:
            sub = await self.ekg.subgraph([event.entity], hops=1)
        except NotFound:  # gone from the graph (a scene load): gone from the worlds
            for ex in running:
                ex.inbox.put(ObstacleCommand(event.entity, 0.0, 0.0, 0.0, heard_at, cleared=True))
            return
        except SafeplanError as exc:
            # cannot see where it is: the robots halt and ask the validator (which reads
            # the same EKG, so a failing EKG aborts them rather than guess)
            log.warning("event not resolved", entity=event.entity, error=exc.message)
            for ex in running:
                ex.inbox.put(
                    ObstacleCommand(
                        event.entity, 0.0, 0.0, 0.0, heard_at, source="ekg_event", unknown=True
                    )
                )
            return
        node = next((n for n in sub.nodes if n.id == event.entity), None)
        if node is None:
            return
        props = node.properties
        kind = "human" if "Human" in node.labels else "obstacle"
        gone = props.get("active") is False or props.get("present") is False
        places = {e.target for e in sub.edges if e.source == event.entity}
        for ex in running:
            assert ex.world is not None
            known = event.entity in ex.world.bodies
            if gone:  # cleared, or the person left: out of the simulation too (the runner
                # may not have taken the earlier "it is there" yet: send it regardless)
                ex.inbox.put(ObstacleCommand(event.entity, 0.0, 0.0, 0.0, heard_at, cleared=True))
                continue
            if kind == "obstacle" and known:
                continue  # this world has it already (one this bridge injected, say)
            x, y = props.get("x"), props.get("y")
            if not isinstance(x, int | float) or not isinstance(y, int | float):
                band = ex.world.floor.band(*sorted(places)) if len(places) == 2 else None
                if band is not None:
                    x, y = band.middle
                else:
                    room = next((p for p in places if p in ex.world.floor.rooms), None)
                    if room is None:
                        continue
                    x, y = ex.world.floor.rooms[room].cx, ex.world.floor.rooms[room].cy
            radius = props.get("radius_m")
            radius = float(radius) if isinstance(radius, int | float) else 0.25
            ex.inbox.put(
                ObstacleCommand(
                    event.entity,
                    float(x),
                    float(y),
                    radius,
                    heard_at,
                    source="ekg_event",
                    between=sorted(places) if kind == "obstacle" and len(places) == 2 else None,
                    kind=kind,
                )
            )


def _clip(text: str, limit: int) -> str:
    return text if len(text) <= limit else text[: limit - 1] + "…"


# --- HTTP ---------------------------------------------------------------------------------
