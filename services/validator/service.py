"""What the validator service does, apart from HTTP: validate, route, attend.

The CPU work (the checks, the route solvers, the GAT) runs in a thread pool, never in
the event loop, so one plan does not stall the others' I/O or `/healthz`. Each worker
takes at most `validator_max_pending` requests at once (running or waiting); beyond
that it refuses at once with `Overloaded` (429, `Retry-After`), rather than letting
callers wait into their timeouts."""

from __future__ import annotations

import asyncio
import contextlib
import dataclasses
import time
from collections.abc import Callable, Iterator, Mapping, Sequence
from concurrent.futures import ThreadPoolExecutor
from typing import Any, Literal, Protocol, TypeVar

from prometheus_client import Counter

from services.contracts.ekg import Subgraph
from services.contracts.errors import InvalidInput, NotFound, Overloaded, Unavailable
from services.contracts.plan import TaskPlan
from services.contracts.validator import (
    AttentionResponse,
    RouteReport,
    RouteRequest,
    ValidationReport,
)
from services.ekg.client import EKGClient
from services.validator.attention.features import GraphInput, TaskContext, build_input
from services.validator.checks import Outcome, validate
from services.validator.hamiltonian import Weights, expand, leg_costs, solve
from services.validator.world import World
from services.validator.world_source import HazardCache, Loaded, load_world, plan_terms

R = TypeVar("R")

MONITOR_TOP = 5
RETRY_AFTER_S = 1.0  # what an overloaded validator tells callers to wait
REFUSED = Counter(
    "safeplan_validator_refused_total", "Requests refused with 429: the worker at capacity"
)
SUBGRAPH_HOPS = 2
PERSON_RISK = 1.0
OBSTACLE_RISK = 0.8


class Scorer(Protocol):
    version: str

    def score(self, graph: GraphInput) -> dict[str, float]: ...


class Validator:
    def __init__(
        self,
        ekg: EKGClient,
        scorer: Scorer | None,
        *,
        threads: int = 2,
        max_pending: int = 32,
        world_cache: bool = True,
        checks: bool = True,
        attention: Literal["gat", "uniform"] = "gat",
    ) -> None:
        self.ekg = ekg
        self.scorer = scorer
        self.checks = checks  # False: the validation ablation (plans approved as generated)
        self.attention_kind = attention  # "uniform": the GAT ablation
        self.max_pending = max_pending
        self.pending = 0
        self.hazards = HazardCache(enabled=world_cache)
        self.pool = ThreadPoolExecutor(max_workers=threads, thread_name_prefix="validator")

    def close(self) -> None:
        self.pool.shutdown(wait=False, cancel_futures=True)

    @contextlib.contextmanager
    def admitted(self) -> Iterator[None]:
        """Take a request, or refuse it at once when this worker is at capacity."""
        if self.pending >= self.max_pending:
            REFUSED.inc()
            raise Overloaded(
                f"the validator is at capacity ({self.max_pending} in progress, "
                "SAFEPLAN_VALIDATOR_MAX_PENDING): try again shortly",
                retry_after_s=RETRY_AFTER_S,
            )
        self.pending += 1
        try:
            yield
        finally:
            self.pending -= 1

    async def _cpu(self, work: Callable[..., R], *args: Any) -> R:
        """Run CPU work in the pool. A request cancelled meanwhile keeps its admission
        slot until the work ends (a thread cannot be stopped): what `max_pending`
        counts is what this worker really does."""
        try:
            job = asyncio.get_running_loop().run_in_executor(self.pool, work, *args)
        except RuntimeError as exc:  # the pool is shut down: the service is stopping
            raise Unavailable("the validator is shutting down") from exc
        try:
            return await asyncio.shield(job)
        except asyncio.CancelledError:
            with contextlib.suppress(BaseException):
                await job
            raise

    async def validate(self, plan: TaskPlan) -> ValidationReport:
        with self.admitted():
            loaded = await load_world(self.ekg, plan_terms(plan), self.hazards)
            return await self._cpu(self._judge, plan, loaded)

    def _judge(self, plan: TaskPlan, loaded: Loaded) -> ValidationReport:
        """The checks, the route and the attention of a plan on its loaded world (CPU)."""
        started = time.perf_counter()
        timings = dict(loaded.timings_ms)
        t = time.perf_counter()
        outcome = validate(plan, loaded.world)
        if not self.checks:  # the validation ablation: approved as generated
            outcome = dataclasses.replace(
                outcome, verdict="approved", checks=[], corrections=[], questions=[],
                corrected_plan=None,
            )  # fmt: skip
        timings["checks"] = (time.perf_counter() - t) * 1000
        t = time.perf_counter()
        route = self._plan_route(outcome, loaded.world)
        timings["route"] = (time.perf_counter() - t) * 1000
        t = time.perf_counter()
        final = outcome.corrected_plan or plan
        attention = self._attend(loaded.neighbourhood, _task_context(final, route))
        timings["attention"] = (time.perf_counter() - t) * 1000
        checks = sorted(
            outcome.checks,
            key=lambda c: (
                c.passed,
                -max((attention.get(e, 0.0) for e in c.evidence), default=0.0),
            ),
        )
        timings["total"] = (time.perf_counter() - started) * 1000 + timings["ekg_round_1"]
        return ValidationReport(
            plan_id=plan.plan_id,
            verdict=outcome.verdict,
            checks=checks,
            attention=attention,
            monitoring=_monitoring(attention),
            route=route,
            corrections=outcome.corrections,
            corrected_plan=outcome.corrected_plan,
            questions=outcome.questions,
            estimated={
                "distance_m": round(outcome.distance_m, 3),
                "time_s": round(outcome.time_s, 2),
            },
            timings_ms={k: round(v, 3) for k, v in timings.items()},
        )

    def _attend(self, subgraph: Subgraph | None, task: TaskContext) -> dict[str, float]:
        if self.scorer is None or subgraph is None:
            return {}
        if self.attention_kind == "uniform":  # the GAT ablation: every node alike (the
            return {n.id: 0.5 for n in subgraph.nodes}  # GAT's sigmoid, knowing nothing)
        nodes = [n.model_dump() for n in subgraph.nodes]
        edges = [e.model_dump() for e in subgraph.edges]
        return self.scorer.score(build_input(nodes, edges, task))

    def _plan_route(self, outcome: Outcome, world: World) -> RouteReport | None:
        """The Hamiltonian path over the plan's waypoints: where it picks and places,
        picks before the places that follow them."""
        if (
            world.robot is None
            or world.robot.location is None
            or outcome.verdict == "needs_clarification"
        ):
            return None
        start = world.robot.location
        stops: list[str] = []
        precedence: list[tuple[str, str]] = []
        last_pick: str | None = None
        for kind, room in outcome.waypoints:
            if not room or room == start:
                continue
            if room not in stops:
                stops.append(room)
            if kind == "pick":
                last_pick = room
            elif (
                kind == "place"
                and last_pick not in (None, room)
                and (room, last_pick) not in precedence
            ):
                assert last_pick is not None
                precedence.append((last_pick, room))
        precedence = _acyclic(precedence)
        if not stops:
            return RouteReport(
                order=[start],
                path=[start],
                cost=0.0,
                distance_m=0.0,
                solver="trivial",
                optimal=True,
            )
        try:
            return route_over(world, start, stops, None, precedence, Weights())
        except (NotFound, InvalidInput):
            return None

    async def route(self, request: RouteRequest) -> RouteReport:
        with self.admitted():
            names = [request.start, *request.stops, *([request.end] if request.end else [])]
            loaded = await load_world(self.ekg, names, self.hazards)
            return await self._cpu(self._route, request, names, loaded.world)

    def _route(self, request: RouteRequest, names: list[str], world: World) -> RouteReport:
        rooms: dict[str, str] = {}
        for name in names:
            entity = world.get(name)
            if entity is None or not (entity.is_a("Location") or entity.is_a("Object")):
                raise InvalidInput(f"unknown location {name!r}")
            room = world.room_of(name)
            if room is None:
                raise InvalidInput(f"the EKG does not say which room {name!r} is in")
            rooms[name] = room
        for pair in request.precedence:
            for name in pair:
                if name not in rooms:
                    raise InvalidInput(
                        f"precedence names {name!r}, which is not a stop, the start or the end"
                    )
        # stops in the same room are one waypoint: an order between them is kept by the plan
        precedence = [(rooms[a], rooms[b]) for a, b in request.precedence if rooms[a] != rooms[b]]
        weights = Weights(
            request.weights.distance, request.weights.safety, request.weights.dynamics
        )
        return route_over(
            world,
            rooms[request.start],
            [rooms[s] for s in request.stops],
            rooms[request.end] if request.end else None,
            precedence,
            weights,
            avoid={frozenset(pair) for pair in request.avoid},
        )

    async def attention(
        self, entities: Sequence[str] | None, plan: TaskPlan | None
    ) -> AttentionResponse:
        if self.scorer is None:
            raise InvalidInput(
                "no attention model is loaded (weights missing: run `make train-gat`)"
            )
        with self.admitted():
            if plan is not None:
                loaded = await load_world(self.ekg, plan_terms(plan), self.hazards)
                report = await self._cpu(self._judge, plan, loaded)
                return AttentionResponse(weights=report.attention, model=self.scorer.version)
            assert entities is not None
            subgraph = await self.ekg.subgraph(list(entities), hops=SUBGRAPH_HOPS)
            task = TaskContext(targets=frozenset(entities))
            weights = await self._cpu(self._attend, subgraph, task)
            return AttentionResponse(weights=weights, model=self.scorer.version)


def route_over(
    world: World,
    start: str,
    stops: Sequence[str],
    end: str | None,
    precedence: Sequence[tuple[str, str]],
    weights: Weights,
    avoid: set[frozenset[str]] | None = None,
) -> RouteReport:
    """Solve the Hamiltonian path over rooms, with risk from people and obstacles;
    corridors in `avoid` count as blocked."""
    risk_at: dict[str, float] = {}
    dynamics_at: dict[str, float] = {}
    for room in world.people.values():
        risk_at[room] = risk_at.get(room, 0.0) + PERSON_RISK
        dynamics_at[room] = dynamics_at.get(room, 0.0) + 0.5
    for corridor in world.corridors:
        if corridor.obstacles:  # counted at both ends, once per direction
            risk_at[corridor.target] = (
                risk_at.get(corridor.target, 0.0) + OBSTACLE_RISK * len(corridor.obstacles) / 2
            )
    waypoints = [start, *stops, *([end] if end else [])]
    min_d = world.robot.min_obstacle_distance_m if world.robot else 0.7
    corridors = [
        c for c in world.corridors if not avoid or frozenset((c.source, c.target)) not in avoid
    ]
    legs = leg_costs(
        waypoints,
        corridors,
        weights=weights,
        blocked_locations=world.blocked_locations,
        risk_at=risk_at,
        dynamics_at=dynamics_at,
        min_clearance_m=min_d,
    )
    tour = solve(start, stops, legs, end=end, precedence=precedence, weights=weights)
    path, distance = expand(tour.order, legs)
    return RouteReport(
        order=tour.order,
        path=path,
        cost=round(tour.cost, 4),
        distance_m=round(distance, 3),
        solver=tour.solver,
        optimal=tour.optimal,
    )


def _acyclic(pairs: list[tuple[str, str]]) -> list[tuple[str, str]]:
    """Keep the precedence pairs in plan order, dropping any that would close a cycle
    (a plan that goes back and forth between two rooms)."""
    kept: list[tuple[str, str]] = []
    for a, b in pairs:
        reach = {b}
        frontier = [b]
        while frontier:
            node = frontier.pop()
            for x, y in kept:
                if x == node and y not in reach:
                    reach.add(y)
                    frontier.append(y)
        if a not in reach:
            kept.append((a, b))
    return kept


def _task_context(plan: TaskPlan, route: RouteReport | None) -> TaskContext:
    carried = {
        a.args[0] for a in plan.actions if a.primitive in ("grab", "lift", "hold") and a.args
    }
    targets = {arg for a in plan.actions for arg in a.args} - carried
    return TaskContext(frozenset(carried), frozenset(targets), tuple(route.path) if route else ())


def _monitoring(attention: Mapping[str, float]) -> list[dict[str, float | str]]:
    """The nodes the runtime monitor watches first; the more critical, the more often
    (1 Hz for a node of weight 0, 20 Hz for weight 1)."""
    top = sorted(attention.items(), key=lambda kv: -kv[1])[:MONITOR_TOP]
    return [
        {"node": name, "weight": weight, "rate_hz": round(1.0 + 19.0 * weight, 1)}
        for name, weight in top
    ]
