"""The base of every service client: one httpx client, statuses mapped to errors once.

A client raises the same `SafeplanError` subclasses the service raised: `NotFound`
for 404, `InvalidInput` (with the field errors) for 422, `Unauthorized` for 401,
`Conflict` for 409, `Unavailable` for 503 and for a service that does not answer.
"""

from __future__ import annotations

from types import TracebackType
from typing import Any, Self

import httpx

from services.contracts.errors import (
    Conflict,
    InvalidInput,
    NotFound,
    SafeplanError,
    Unauthorized,
    Unavailable,
)
from services.contracts.wire import Readiness

_BY_STATUS: dict[int, type[SafeplanError]] = {
    401: Unauthorized,
    404: NotFound,
    409: Conflict,
    422: InvalidInput,
    503: Unavailable,
}


def raise_for_status(response: httpx.Response, service: str) -> None:
    """Map an error answer to the exception the service raised."""
    if response.status_code < 400:
        return
    try:
        body = response.json()
    except ValueError:
        body = {"message": response.text[:500]}
    message = body.get("message") if isinstance(body, dict) else None
    errors = body.get("errors") if isinstance(body, dict) else None
    cls = _BY_STATUS.get(response.status_code, SafeplanError)
    detail = body.get("detail") if isinstance(body, dict) else None
    error = cls(
        f"{service}: {message or response.reason_phrase}",
        errors=errors or [],
        detail=detail if isinstance(detail, dict) else None,
    )
    error.status = response.status_code
    raise error


class ServiceClient:
    """Async HTTP client of one safeplan service."""

    service = "service"

    def __init__(
        self,
        base_url: str,
        *,
        token: str | None = None,
        timeout_s: float = 5.0,
        transport: httpx.AsyncBaseTransport | None = None,
    ) -> None:
        headers = {"Authorization": f"Bearer {token}"} if token else {}
        self.base_url = base_url.rstrip("/")
        self.token = token
        self._http = httpx.AsyncClient(
            base_url=self.base_url, headers=headers, timeout=timeout_s, transport=transport
        )

    async def request(self, method: str, path: str, **kwargs: Any) -> Any:
        try:
            response = await self._http.request(method, path, **kwargs)
        except httpx.TimeoutException as exc:
            raise Unavailable(f"{self.service} at {self.base_url} timed out: {exc}") from exc
        except httpx.TransportError as exc:
            raise Unavailable(f"{self.service} at {self.base_url} did not answer: {exc}") from exc
        raise_for_status(response, self.service)
        if response.headers.get("content-type", "").startswith("application/json"):
            return response.json()
        return response.text

    async def ready(self) -> Readiness:
        """The service's `GET /readyz`; not ready (saying why) when it does not answer."""
        try:
            response = await self._http.get("/readyz")
            return Readiness.model_validate(response.json())
        except (httpx.HTTPError, ValueError) as exc:
            reason = f"{self.service} at {self.base_url} did not answer: {exc}"
            return Readiness(status="not_ready", checks={self.service: reason})

    async def aclose(self) -> None:
        await self._http.aclose()

    async def __aenter__(self) -> Self:
        return self

    async def __aexit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        tb: TracebackType | None,
    ) -> None:
        await self.aclose()
