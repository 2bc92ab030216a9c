"""The typed client of the validator service (the planner and the bridge use it)."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from services.contracts.plan import TaskPlan
from services.contracts.validator import (
    AttentionResponse,
    RouteReport,
    ValidationReport,
    ValidatorHealth,
)
from services.http.client import ServiceClient


class ValidatorClient(ServiceClient):
    """`async with ValidatorClient("http://127.0.0.1:8002") as v: await v.validate(plan)`."""

    service = "validator"

    async def health(self) -> ValidatorHealth:
        return ValidatorHealth.model_validate(await self.request("GET", "/healthz"))

    async def validate(self, plan: TaskPlan | dict[str, Any]) -> ValidationReport:
        body = {"plan": plan.model_dump(mode="json") if isinstance(plan, TaskPlan) else plan}
        return ValidationReport.model_validate(await self.request("POST", "/validate", json=body))

    async def route(self, request: dict[str, Any]) -> RouteReport:
        return RouteReport.model_validate(await self.request("POST", "/route", json=request))

    def route_sync(self, request: dict[str, Any]) -> RouteReport:
        """`route` from a thread (the bridge's executions ask it while the robot waits)."""
        return RouteReport.model_validate(self.request_sync("POST", "/route", json=request))

    async def attention(
        self,
        *,
        entities: Sequence[str] | None = None,
        plan: TaskPlan | dict[str, Any] | None = None,
    ) -> AttentionResponse:
        if plan is not None:
            body: dict[str, Any] = {
                "plan": plan.model_dump(mode="json") if isinstance(plan, TaskPlan) else plan
            }
        else:
            body = {"entities": list(entities or [])}
        return AttentionResponse.model_validate(await self.request("POST", "/attention", json=body))
