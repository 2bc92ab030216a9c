"""The typed client of the planner service: REST calls and the dialogue WebSocket.

```python
async with PlannerClient("http://127.0.0.1:8000") as planner:
    reply = await planner.plan("Get me a drink")          # PlanResult or Clarification
    async with planner.dialogue(reply.session_id) as talk:  # Clarification: talk it through
        message = await talk.next()                        # the pending question
        message = await talk.answer(message.question.id, "coffee please")
```
"""

from __future__ import annotations

import contextlib
import json
from collections.abc import AsyncIterator
from typing import Any

from pydantic import TypeAdapter
from websockets.asyncio.client import ClientConnection, connect
from websockets.exceptions import ConnectionClosed, InvalidStatus, WebSocketException

from services.contracts.errors import NotFound, Unauthorized, Unavailable
from services.contracts.planner import (
    Clarification,
    OutcomeAck,
    PlanMessage,
    PlannerHealth,
    PlanResult,
    QuestionMessage,
    ServerMessage,
    SessionView,
)
from services.http.auth import bearer
from services.http.client import ServiceClient

_SERVER_MESSAGE: TypeAdapter[ServerMessage] = TypeAdapter(ServerMessage)


class Dialogue:
    """One open dialogue WebSocket: `next()` reads a message, `answer()` sends one and
    reads the reply, `cancel()` ends the dialogue."""

    def __init__(self, socket: ClientConnection, session_id: str) -> None:
        self.socket = socket
        self.session_id = session_id

    async def next(self) -> ServerMessage:
        try:
            raw = await self.socket.recv()
        except ConnectionClosed as exc:
            code = exc.rcvd.code if exc.rcvd else None
            reason = exc.rcvd.reason if exc.rcvd else ""
            if code == 4404:
                raise NotFound(f"planner: {reason or 'no such dialogue'}") from exc
            if code == 4401:
                raise Unauthorized(f"planner: {reason or 'a valid token is required'}") from exc
            raise Unavailable(f"planner closed the dialogue (code {code}) {reason}") from exc
        return _SERVER_MESSAGE.validate_json(raw)

    async def answer(self, question_id: str, text: str) -> ServerMessage:
        await self.socket.send(
            json.dumps({"type": "answer", "question_id": question_id, "text": text})
        )
        return await self.next()

    async def cancel(self) -> ServerMessage:
        await self.socket.send(json.dumps({"type": "cancel"}))
        return await self.next()


class PlannerClient(ServiceClient):
    service = "planner"

    async def health(self) -> PlannerHealth:
        return PlannerHealth.model_validate(await self.request("GET", "/healthz"))

    async def plan(self, instruction: str, user: str | None = None) -> PlanResult | Clarification:
        body: dict[str, Any] = {"instruction": instruction}
        if user is not None:
            body["user"] = user
        answer = await self.request("POST", "/plan", json=body)
        if answer.get("status") == "needs_clarification":
            return Clarification.model_validate(answer)
        return PlanResult.model_validate(answer)

    async def answer(
        self, session_id: str, question_id: str, text: str
    ) -> QuestionMessage | PlanMessage:
        """The REST fallback of the dialogue."""
        reply = await self.request(
            "POST",
            f"/plan/sessions/{session_id}/answers",
            json={"question_id": question_id, "text": text},
        )
        if reply.get("type") == "question":
            return QuestionMessage.model_validate(reply)
        return PlanMessage.model_validate(reply)

    async def session(self, session_id: str) -> SessionView:
        return SessionView.model_validate(await self.request("GET", f"/plan/sessions/{session_id}"))

    async def cancel(self, session_id: str) -> SessionView:
        return SessionView.model_validate(
            await self.request("DELETE", f"/plan/sessions/{session_id}")
        )

    async def stored_plan(self, plan_id: str) -> PlanResult:
        return PlanResult.model_validate(await self.request("GET", f"/plans/{plan_id}"))

    async def report_outcomes(self, plan_id: str, outcomes: list[tuple[str, bool]]) -> OutcomeAck:
        body = {"outcomes": [{"action_id": a, "succeeded": ok} for a, ok in outcomes]}
        return OutcomeAck.model_validate(
            await self.request("POST", f"/plans/{plan_id}/outcomes", json=body)
        )

    def dialogue_url(self, session_id: str) -> str:
        scheme, rest = self.base_url.split("://", 1)
        ws = "wss" if scheme == "https" else "ws"
        return f"{ws}://{rest}/plan/sessions/{session_id}/dialogue"

    @contextlib.asynccontextmanager
    async def dialogue(self, session_id: str) -> AsyncIterator[Dialogue]:
        headers = bearer(self.token)
        try:
            async with connect(
                self.dialogue_url(session_id), additional_headers=headers, open_timeout=10
            ) as socket:
                yield Dialogue(socket, session_id)
        except (InvalidStatus, OSError, TimeoutError) as exc:
            raise Unavailable(f"planner dialogue at {self.base_url} did not open: {exc}") from exc
        except WebSocketException as exc:
            raise Unavailable(f"planner dialogue failed: {exc}") from exc
