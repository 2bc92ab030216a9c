"""The base of every service client: one httpx client, error answers mapped once.

A client raises the same `SafeplanError` subclass the service raised, found by the
error code of the body (`services.contracts.errors.error_class`): `NotFound`,
`InvalidInput` with the field errors, `Unauthorized`, `Conflict`, `Overloaded` (with
its Retry-After), `Unavailable`, also for a service that does not answer.
"""

from __future__ import annotations

import threading
from types import TracebackType
from typing import Any, Self, TypeVar

import httpx
from pydantic import BaseModel, ValidationError

from services.contracts.errors import Unavailable, error_class
from services.contracts.wire import Readiness
from services.http.auth import bearer

M = TypeVar("M", bound=BaseModel)


def raise_for_status(response: httpx.Response, service: str) -> None:
    """Map an error answer to the exception the service raised."""
    if response.status_code < 400:
        return
    try:
        body = response.json()
    except ValueError:
        body = {"message": response.text[:500]}
    if not isinstance(body, dict):
        body = {}
    message = body.get("message")
    detail = body.get("detail")
    cls = error_class(body.get("error"), response.status_code)
    retry_after = response.headers.get("retry-after")
    error = cls(
        f"{service}: {message or response.reason_phrase}",
        errors=body.get("errors") or [],
        detail=detail if isinstance(detail, dict) else None,
        retry_after_s=float(retry_after) if retry_after and retry_after.isdigit() else None,
    )
    error.status = response.status_code
    raise error


class ServiceClient:
    """HTTP client of one safeplan service: async, and sync for code in threads (each
    thread its own connection: a caller in a thread never queues behind the event loop).

    `close_sync` ends the calling thread's connection; `aclose` ends the async one and
    every thread's still open (a pool's threads are not the ones that close)."""

    service = "service"

    def __init__(
        self,
        base_url: str,
        *,
        token: str | None = None,
        timeout_s: float = 5.0,
        transport: httpx.AsyncBaseTransport | None = None,
    ) -> None:
        headers = bearer(token)
        self.base_url = base_url.rstrip("/")
        self.token = token
        self.timeout_s = timeout_s
        self._http = httpx.AsyncClient(
            base_url=self.base_url, headers=headers, timeout=timeout_s, transport=transport
        )
        self._threads = threading.local()
        self._sync_lock = threading.Lock()
        self._sync_clients: set[httpx.Client] = set()

    async def request(self, method: str, path: str, **kwargs: Any) -> Any:
        try:
            response = await self._http.request(method, path, **kwargs)
        except httpx.HTTPError as exc:
            raise self._unreachable(exc) from exc
        return self._answer(response)

    async def request_model(self, method: str, path: str, model: type[M], **kwargs: Any) -> M:
        """`request`, the answer parsed straight from its bytes into `model` (pydantic's
        own JSON parser: the big answers of the hot paths)."""
        try:
            response = await self._http.request(method, path, **kwargs)
        except httpx.HTTPError as exc:
            raise self._unreachable(exc) from exc
        raise_for_status(response, self.service)
        try:
            return model.model_validate_json(response.content)
        except ValidationError as exc:  # another version, or a broken answer: not ours to judge
            raise Unavailable(
                f"{self.service} at {self.base_url} answered {path} with a body that is not "
                f"a {model.__name__}: {exc.error_count()} error(s), first: {exc.errors()[0]['msg']}"
            ) from exc

    def request_sync(self, method: str, path: str, **kwargs: Any) -> Any:
        """`request`, blocking, on this thread's own connection (`close_sync` ends it)."""
        http: httpx.Client | None = getattr(self._threads, "http", None)
        if http is None:
            http = self._threads.http = httpx.Client(
                base_url=self.base_url, headers=bearer(self.token), timeout=self.timeout_s
            )
            with self._sync_lock:
                self._sync_clients.add(http)
        try:
            response = http.request(method, path, **kwargs)
        except httpx.HTTPError as exc:
            raise self._unreachable(exc) from exc
        return self._answer(response)

    def close_sync(self) -> None:
        """Close the calling thread's connection (a thread that is done with it)."""
        http: httpx.Client | None = getattr(self._threads, "http", None)
        if http is not None:
            del self._threads.http
            with self._sync_lock:
                self._sync_clients.discard(http)
            http.close()

    def _unreachable(self, exc: httpx.HTTPError) -> Unavailable:
        if isinstance(exc, httpx.TimeoutException):
            return Unavailable(f"{self.service} at {self.base_url} timed out: {exc}")
        return Unavailable(f"{self.service} at {self.base_url} did not answer: {exc}")

    def _answer(self, response: httpx.Response) -> Any:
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
        with self._sync_lock:
            left, self._sync_clients = self._sync_clients, set()
        for http in left:
            http.close()

    async def __aenter__(self) -> Self:
        return self

    async def __aexit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        tb: TracebackType | None,
    ) -> None:
        await self.aclose()
